//! nav2's own published trees, imported with nav2's node models by the
//! build script, checked, compiled over this crate's nodes and stub leaves,
//! and ticked through a simulated navigation: the goal reached, a planner
//! failure answered by the recovery branch, `RoundRobin` cycling its
//! recoveries on successive failures, `RateController` ticking its child at
//! its rate on a `ManualClock`.
//!
//! The trees are not part of this repository: the build script reads them
//! from `$BT_NAV2_TREES` or `../../shared/nav2`. Without them these tests
//! are reported as ignored, with the reason.

#[cfg(not(nav2_trees))]
#[test]
#[ignore = "nav2's trees were not found (set BT_NAV2_TREES to a folder with nav2_tree_nodes.xml and its trees)"]
fn nav2_trees() {}

/// What the stub leaves return and what they were asked, per leaf ID: a
/// script the tests fill before ticking.
#[cfg(nav2_trees)]
mod stub {
    use bt::Status;
    use std::cell::RefCell;
    use std::collections::{BTreeMap, VecDeque};

    #[derive(Default)]
    struct Script {
        plans: BTreeMap<&'static str, VecDeque<Status>>,
        defaults: BTreeMap<&'static str, Status>,
        log: Vec<&'static str>,
    }

    thread_local! {
        static SCRIPT: RefCell<Script> = RefCell::new(Script::default());
        static CLOCK: RefCell<bt::ManualClock> = const { RefCell::new(bt::ManualClock::new()) };
    }

    /// Starts a scenario: no plans, an empty log, the clock at zero.
    pub fn reset() {
        SCRIPT.with(|s| *s.borrow_mut() = Script::default());
        CLOCK.with(|c| *c.borrow_mut() = bt::ManualClock::new());
    }

    /// What leaf `id` returns once the planned statuses are used.
    pub fn always(id: &'static str, status: Status) {
        SCRIPT.with(|s| s.borrow_mut().defaults.insert(id, status));
    }

    /// The statuses leaf `id` returns on its next ticks, before its default.
    pub fn plan(id: &'static str, statuses: &[Status]) {
        SCRIPT.with(|s| s.borrow_mut().plans.entry(id).or_default().extend(statuses));
    }

    /// The leaves ticked since the last call, in order, those in `skip` left out.
    pub fn take(skip: &[&str]) -> Vec<&'static str> {
        SCRIPT
            .with(|s| std::mem::take(&mut s.borrow_mut().log))
            .into_iter()
            .filter(|l| !skip.contains(l))
            .collect()
    }

    pub fn advance_ms(ms: u64) {
        CLOCK.with(|c| c.borrow_mut().advance_ms(ms));
    }

    pub fn now() -> core::time::Duration {
        CLOCK.with(|c| bt::Clock::now(&*c.borrow()))
    }

    fn next(id: &'static str) -> Status {
        SCRIPT.with(|s| {
            let mut s = s.borrow_mut();
            s.log.push(id);
            let planned = s.plans.get_mut(id).and_then(VecDeque::pop_front);
            planned
                .or_else(|| s.defaults.get(id).copied())
                .unwrap_or(Status::Success)
        })
    }

    /// A stub action.
    pub fn action(id: &'static str) -> Status {
        next(id)
    }

    /// A stub condition: true when its planned status is `Success`.
    pub fn condition(id: &'static str) -> bool {
        next(id) == Status::Success
    }
}

#[cfg(nav2_trees)]
use bt::Status::{self, Failure as F, Running as R, Success as S};

/// The context every imported tree's blackboard implements: the clock the
/// rate controller reads.
#[cfg(nav2_trees)]
macro_rules! clocked {
    () => {
        impl bt::Clock for Blackboard {
            fn now(&self) -> core::time::Duration {
                crate::stub::now()
            }
        }
    };
}

/// Ticks `tree` once a `ms`, up to `limit` ticks, until it completes.
#[cfg(nav2_trees)]
fn run<T: bt::Tree<B>, B>(tree: &mut T, bb: &mut B, ms: u64, limit: usize) -> (Status, usize) {
    for i in 1..=limit {
        stub::advance_ms(ms);
        let s = tree.tick(bb);
        if s != Status::Running {
            return (s, i);
        }
    }
    (Status::Running, limit)
}

#[cfg(nav2_tree_navigate_w_replanning_time)]
mod replanning_time {
    // The generated constructor traits (these nodes' own `new` builds
    // them), and the `.clone()` import writes of keys of types it cannot
    // know are `Copy`.
    #![allow(dead_code, clippy::clone_on_copy)]
    use super::*;
    pub use bt_navigation::TrackingFeedback;
    pub use bt_navigation::{Path, PipelineSequence, PoseStamped, RateController};
    include!(concat!(
        env!("OUT_DIR"),
        "/nav2/navigate_w_replanning_time.rs"
    ));
    clocked!();

    // RateController(hz = 1) in a PipelineSequence: the planner is ticked
    // on the first tick, then once a second, while FollowPath runs on every
    // tick until the goal is reached.
    #[test]
    fn replans_at_one_hertz_until_the_goal() {
        stub::reset();
        stub::plan("FollowPath", &[R; 24]);
        let mut tree = NavigateWithReplanningTime::new();
        let mut bb = Blackboard::default();
        let (status, ticks) = run(&mut tree, &mut bb, 100, 100);
        assert_eq!((status, ticks), (S, 25));
        let log = stub::take(&["ControllerSelector", "PlannerSelector"]);
        let plans = log.iter().filter(|l| **l == "ComputePathToPose").count();
        // Ticks at 0.1 s .. 2.5 s: plans at 0.1, 1.1 and 2.1 s.
        assert_eq!(plans, 3, "{log:?}");
        assert_eq!(log.iter().filter(|l| **l == "FollowPath").count(), 25);
        assert_eq!(log[..2], ["ComputePathToPose", "FollowPath"]);
    }
}

#[cfg(nav2_tree_navigate_to_pose_w_replanning_and_recovery)]
mod replanning_and_recovery {
    #![allow(dead_code, clippy::clone_on_copy)]
    use super::*;
    pub use bt_navigation::{Goals, Path, PipelineSequence, PoseStamped, RateController};
    pub use bt_navigation::{RecoveryNode, RoundRobin, TrackingFeedback};
    include!(concat!(
        env!("OUT_DIR"),
        "/nav2/navigate_to_pose_w_replanning_and_recovery.rs"
    ));
    clocked!();

    /// The selectors and the checks that pass on a clear run: left out of
    /// the logs the tests compare.
    const QUIET: &[&str] = &[
        "ProgressCheckerSelector",
        "GoalCheckerSelector",
        "PathHandlerSelector",
        "ControllerSelector",
        "PlannerSelector",
        "GlobalUpdatedGoal",
        "IsGoalNearby",
        "TruncatePathLocal",
        "ValidatePath",
    ];

    fn start() -> (NavigateToPoseWReplanningAndRecovery, Blackboard) {
        stub::reset();
        // A new goal has arrived (GlobalUpdatedGoal), so the inverter
        // fails the path check and the planner plans.
        stub::always("GlobalUpdatedGoal", S);
        (
            NavigateToPoseWReplanningAndRecovery::new(),
            Blackboard::default(),
        )
    }

    // The goal reached: plan, follow, succeed; no recovery is ticked.
    #[test]
    fn reaches_the_goal() {
        let (mut tree, mut bb) = start();
        stub::plan("FollowPath", &[R, R, S]);
        assert_eq!(run(&mut tree, &mut bb, 100, 50), (S, 3));
        assert_eq!(
            stub::take(QUIET),
            [
                "ComputePathToPose",
                "FollowPath",
                "FollowPath",
                "FollowPath"
            ]
        );
    }

    // A planner failure is answered by its recovery branch (would a planner
    // recovery help? then clear the global costmap) and the planner is
    // ticked again within the same tick.
    #[test]
    fn a_planner_failure_clears_the_global_costmap_and_replans() {
        let (mut tree, mut bb) = start();
        stub::plan("ComputePathToPose", &[F, S]);
        stub::plan("FollowPath", &[S]);
        assert_eq!(run(&mut tree, &mut bb, 100, 50), (S, 1));
        assert_eq!(
            stub::take(QUIET),
            [
                "ComputePathToPose",
                "WouldAPlannerRecoveryHelp",
                "ClearEntireCostmap",
                "ComputePathToPose",
                "FollowPath"
            ]
        );
    }

    // FollowPath keeps failing: its own recovery (clear the local costmap)
    // does not help, so the navigation's recovery branch runs RoundRobin,
    // which gives each successive failure the next recovery: clearing both
    // costmaps, spin, wait, back up. The recoveries finish at once here, so
    // all of it happens in one tick. The tree leaves RoundRobin's
    // `wrap_around` at its default, false: nav2's RoundRobin then fails
    // when its last child succeeds, and that failure ends the navigation
    // with retries left, as it does in nav2.
    #[test]
    fn round_robin_cycles_the_recoveries_on_successive_failures() {
        let (mut tree, mut bb) = start();
        stub::always("FollowPath", F);
        stub::always("GoalUpdated", F);
        stub::advance_ms(100);
        assert_eq!(tree.tick(&mut bb), F);
        // What each round of the navigation's recovery ran: the leaves
        // after `GoalUpdated`, up to the next attempt of the navigation.
        let mut rounds: Vec<Vec<&str>> = Vec::new();
        let mut open = false;
        for leaf in stub::take(QUIET) {
            match leaf {
                "GoalUpdated" => {
                    rounds.push(Vec::new());
                    open = true;
                }
                "ComputePathToPose" | "FollowPath" => open = false,
                _ if open => rounds.last_mut().unwrap().push(leaf),
                _ => {}
            }
        }
        assert_eq!(
            rounds,
            [
                vec!["ClearEntireCostmap", "ClearEntireCostmap"],
                vec!["Spin"],
                vec!["Wait"],
                vec!["BackUp"],
            ]
        );
    }
}

#[cfg(nav2_tree_follow_point)]
mod follow_point {
    #![allow(dead_code, clippy::clone_on_copy)]
    use super::*;
    pub use bt_navigation::{GoalUpdates, TrackingFeedback};
    pub use bt_navigation::{Goals, Path, PipelineSequence, PoseStamped, RateController};
    include!(concat!(env!("OUT_DIR"), "/nav2/follow_point.rs"));
    clocked!();

    /// nav2's `GoalUpdater` over this blackboard.
    pub type GoalUpdater = bt_navigation::GoalUpdater<Blackboard>;

    thread_local! {
        static UPDATE: std::cell::Cell<Option<PoseStamped>> = const { std::cell::Cell::new(None) };
    }

    impl GoalUpdates for Blackboard {
        fn take_goal_update(&mut self) -> Option<PoseStamped> {
            UPDATE.with(|u| u.take())
        }
        fn take_goals_update(&mut self) -> Option<Goals> {
            None
        }
    }

    // GoalUpdater writes the newer goal a topic published to its output
    // before the planner reads it, and the follower keeps running.
    #[test]
    fn the_goal_follows_the_published_pose() {
        stub::reset();
        stub::always("FollowPath", R);
        let mut tree = FollowPoint::new();
        let mut bb = Blackboard {
            goal: PoseStamped {
                x: 1.0,
                stamp: 1.0,
                ..PoseStamped::default()
            },
            ..Blackboard::default()
        };
        assert_eq!(run(&mut tree, &mut bb, 100, 1), (R, 1));
        assert_eq!(bb.updated_goal.x, 1.0);
        UPDATE.with(|u| {
            u.set(Some(PoseStamped {
                x: 4.0,
                stamp: 2.0,
                ..PoseStamped::default()
            }))
        });
        // One second later the rate controller replans, toward the update.
        let (status, _) = run(&mut tree, &mut bb, 100, 10);
        assert_eq!(status, R);
        assert_eq!(bb.updated_goal.x, 4.0);
        let log = stub::take(&["ControllerSelector", "PlannerSelector"]);
        assert_eq!(
            log.iter().filter(|l| **l == "ComputePathToPose").count(),
            2,
            "{log:?}"
        );
    }
}
