//! nav2's control nodes and decorators, tick by tick: small trees over a
//! scripted context whose leaves return planned statuses and log their
//! calls and halts, with a manual clock, a robot pose, a speed, goal
//! updates and pause/resume service calls the tests set between ticks.

use bt::{Children, Clock, Control, ManualClock, Status, bt};
use bt_navigation::{
    DistanceController, GoalUpdates, Goals, NonblockingSequence, Odometry, Path, PauseCall,
    PauseReply, PauseRequests, PauseResumeController, PipelineSequence, PoseStamped,
    RateController, RecoveryNode, RobotPose, RoundRobin, SingleTrigger,
};
use core::time::Duration;
use std::collections::{BTreeMap, VecDeque};

const S: Status = Status::Success;
const F: Status = Status::Failure;
const R: Status = Status::Running;
const K: Status = Status::Skipped;

type PersistentSequence = bt_navigation::PersistentSequence<Nav>;
type SpeedController = bt_navigation::SpeedController<Nav>;
type GoalUpdater = bt_navigation::GoalUpdater<Nav>;
type GoalUpdatedController = bt_navigation::GoalUpdatedController<Nav>;
type PathLongerOnApproach = bt_navigation::PathLongerOnApproach<Nav>;

/// The robot and its blackboard, as the tests script them.
#[derive(Default)]
pub struct Nav {
    plans: BTreeMap<&'static str, VecDeque<Status>>,
    log: Vec<String>,
    clock: ManualClock,
    /// The robot's pose; `None` when TF has no transform.
    pose: Option<PoseStamped>,
    /// The frames of every pose lookup, as `global->base`.
    lookups: Vec<String>,
    speed: f64,
    goal: PoseStamped,
    goals: Goals,
    goal_out: PoseStamped,
    goals_out: Goals,
    goal_update: Option<PoseStamped>,
    goals_update: Option<Goals>,
    path: Path,
    idx: i64,
    /// Pending service calls, by service name.
    calls: VecDeque<&'static str>,
    replies: Vec<(String, PauseCall, PauseReply)>,
}

impl Nav {
    fn new() -> Self {
        Nav {
            pose: Some(PoseStamped::at(0.0, 0.0)),
            ..Nav::default()
        }
    }

    /// Plans the statuses `leaf` returns on its next ticks.
    fn plan(&mut self, leaf: &'static str, statuses: &[Status]) -> &mut Self {
        self.plans
            .entry(leaf)
            .or_default()
            .extend(statuses.iter().copied());
        self
    }

    /// An action: logs its name, returns its next planned status.
    fn run(&mut self, leaf: &'static str) -> Status {
        self.log.push(leaf.to_owned());
        self.next(leaf)
    }

    /// An action that logs what it sees on the blackboard too.
    fn run_seeing(&mut self, leaf: &'static str) -> Status {
        self.log.push(format!(
            "{leaf} sees goal {} goals {} idx {}",
            self.goal_out.x,
            self.goals_out.goals.len(),
            self.idx
        ));
        self.next(leaf)
    }

    /// A condition: logs `name?`, holds if its next planned status is S.
    fn check(&mut self, leaf: &'static str) -> bool {
        self.log.push(format!("{leaf}?"));
        self.next(leaf) == S
    }

    fn halted(&mut self, leaf: &'static str) {
        self.log.push(format!("halt {leaf}"));
    }

    fn note(&mut self, event: String) {
        self.log.push(event);
    }

    fn advance_ms(&mut self, ms: u64) {
        self.clock.advance_ms(ms);
    }

    fn at_ms(&mut self, ms: u64) {
        self.clock.set(Duration::from_millis(ms));
    }

    fn call(&mut self, service: &'static str) {
        self.calls.push_back(service);
    }

    fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.log)
    }

    fn assert_plans_used(&self) {
        for (leaf, rest) in &self.plans {
            assert!(rest.is_empty(), "leaf `{leaf}` still has {rest:?} planned");
        }
    }

    fn next(&mut self, leaf: &'static str) -> Status {
        self.plans
            .get_mut(leaf)
            .and_then(VecDeque::pop_front)
            .unwrap_or_else(|| panic!("leaf `{leaf}` ticked with no status planned"))
    }
}

impl Clock for Nav {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

impl RobotPose for Nav {
    fn robot_pose(&mut self, global_frame: &str, robot_base_frame: &str) -> Option<PoseStamped> {
        self.lookups
            .push(format!("{global_frame}->{robot_base_frame}"));
        self.pose
    }
}

impl Odometry for Nav {
    fn speed(&self) -> f64 {
        self.speed
    }
}

impl GoalUpdates for Nav {
    fn take_goal_update(&mut self) -> Option<PoseStamped> {
        self.goal_update.take()
    }

    fn take_goals_update(&mut self) -> Option<Goals> {
        self.goals_update.take()
    }
}

impl PauseRequests for Nav {
    fn next_pause_request(
        &mut self,
        pause_service: &str,
        resume_service: &str,
    ) -> Option<PauseCall> {
        let i = self
            .calls
            .iter()
            .position(|&s| s == pause_service || s == resume_service)?;
        let service = self.calls.remove(i)?;
        Some(if service == pause_service {
            PauseCall::Pause
        } else {
            PauseCall::Resume
        })
    }

    fn reply_pause_request(&mut self, service: &str, call: PauseCall, reply: PauseReply) {
        self.replies.push((service.to_owned(), call, reply));
    }
}

/// A custom parent that ticks its first child every tick, logs its status
/// and returns RUNNING: like nav2's controls, it does not reset a child
/// that completed, so a decorator under it stays in one activation.
pub struct Probe;

impl Control<Nav> for Probe {
    fn tick<C: Children<Nav>>(&mut self, n: &mut Nav, children: &mut C) -> Status {
        let status = children.tick(0, n);
        n.note(format!("={status:?}"));
        R
    }
}

macro_rules! calls {
    ($n:expr, [$($e:expr),* $(,)?]) => {{
        let expected: Vec<String> = vec![$(String::from($e)),*];
        assert_eq!($n.take(), expected);
    }};
}

fn stamped(x: f64, stamp: f64) -> PoseStamped {
    PoseStamped {
        stamp,
        ..PoseStamped::at(x, 0.0)
    }
}

fn path(points: &[(f64, f64)]) -> Path {
    Path {
        poses: points.iter().map(|&(x, y)| PoseStamped::at(x, y)).collect(),
    }
}

// ---------------------------------------------------------------- RecoveryNode

bt! {
    tree Recovery(n: Nav) {
        control(RecoveryNode::new(2)) {
            #[on_halted(n.halted("main"))]
            action(n.run("main"))
            #[on_halted(n.halted("fix"))]
            action(n.run("fix"))
        }
    }

    tree NoRetry(n: Nav) {
        control(RecoveryNode::new(0)) {
            action(n.run("main"))
            action(n.run("fix"))
        }
    }

    tree RecoveryThree(n: Nav) {
        control(RecoveryNode::new(1)) {
            action(n.run("main"))
            action(n.run("fix"))
            action(n.run("extra"))
        }
    }

    tree GuardedRecovery(n: Nav) {
        reactive_sequence {
            condition(n.check("ok"))
            control(RecoveryNode::new(1)) {
                #[on_halted(n.halted("main"))]
                action(n.run("main"))
                #[on_halted(n.halted("fix"))]
                action(n.run("fix"))
            }
        }
    }
}

// RecoveryNode: a first child that succeeds is all there is; the recovery
// is not ticked.
#[test]
fn recovery_node_main_success() {
    let (mut t, mut n) = (Recovery::new(), Nav::new());
    n.plan("main", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["main"]);
    assert_eq!(Recovery::NODES[0].type_name, Some("RecoveryNode"));
    n.assert_plans_used();
}

// RecoveryNode: a successful recovery counts one retry and re-ticks the
// first child in the same tick.
#[test]
fn recovery_node_recovers_and_succeeds_in_one_tick() {
    let (mut t, mut n) = (Recovery::new(), Nav::new());
    n.plan("main", &[F, S]).plan("fix", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["main", "fix", "main"]);
    n.assert_plans_used();
}

// RecoveryNode: with number_of_retries = 2 the first child runs three
// times and the recovery twice; the third failure ends the node, and the
// next activation has its retries back.
#[test]
fn recovery_node_retries_exhausted() {
    let (mut t, mut n) = (Recovery::new(), Nav::new());
    n.plan("main", &[F, F, F]).plan("fix", &[S, S]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["main", "fix", "main", "fix", "main"]);
    n.plan("main", &[F, S]).plan("fix", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["main", "fix", "main"]);
    n.assert_plans_used();
}

// RecoveryNode: the retry count accumulates over the activation, across a
// running recovery and a running first child; it is not reset when the
// first child runs again.
#[test]
fn recovery_node_counts_retries_across_ticks() {
    let (mut t, mut n) = (Recovery::new(), Nav::new());
    n.plan("main", &[F]).plan("fix", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["main", "fix"]);
    // The next tick resumes at the recovery, not at the first child.
    n.plan("fix", &[S]).plan("main", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["fix", "main"]);
    n.plan("main", &[F]).plan("fix", &[S]).plan("main", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["main", "fix", "main"]);
    n.assert_plans_used();
}

// RecoveryNode: a failing recovery ends the node with FAILURE though
// retries remain, and resets the count.
#[test]
fn recovery_node_recovery_failure_ends_the_node() {
    let (mut t, mut n) = (Recovery::new(), Nav::new());
    n.plan("main", &[F]).plan("fix", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["main", "fix"]);
    n.plan("main", &[F, F, S]).plan("fix", &[S, S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["main", "fix", "main", "fix", "main"]);
    n.assert_plans_used();
}

// RecoveryNode: a halt while running halts the running child and resets
// the retry count, so the next activation has every retry again.
#[test]
fn recovery_node_halt_resets_the_count() {
    let (mut t, mut n) = (GuardedRecovery::new(), Nav::new());
    n.plan("ok", &[S]).plan("main", &[F, R]).plan("fix", &[S]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["ok?", "main", "fix", "main"]);
    n.plan("ok", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["ok?", "halt main"]);
    // One retry spent before the halt; without the reset this would fail.
    n.plan("ok", &[S]).plan("main", &[F, S]).plan("fix", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["ok?", "main", "fix", "main"]);
    n.assert_plans_used();
}

// RecoveryNode: with no retries the recovery is never ticked; a skipped
// first child makes the node SKIPPED.
#[test]
fn recovery_node_zero_retries_and_skipped() {
    let (mut t, mut n) = (NoRetry::new(), Nav::new());
    n.plan("main", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["main"]);
    n.plan("main", &[K]);
    assert_eq!(t.tick(&mut n), K);
    calls!(n, ["main"]);
    n.assert_plans_used();
}

// RecoveryNode: a skipped recovery returns FAILURE without resetting the
// retry count (nav2's code), so the next activation has fewer retries.
#[test]
fn recovery_node_skipped_recovery_keeps_the_count() {
    let (mut t, mut n) = (Recovery::new(), Nav::new());
    n.plan("main", &[F, F]).plan("fix", &[S, K]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["main", "fix", "main", "fix"]);
    // One retry left of two: the second failure of the first child ends it.
    n.plan("main", &[F, F]).plan("fix", &[S]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["main", "fix", "main"]);
    n.assert_plans_used();
}

// RecoveryNode: nav2 throws unless there are exactly 2 children; here the
// node fails on every tick without ticking any.
#[test]
fn recovery_node_needs_two_children() {
    let (mut t, mut n) = (RecoveryThree::new(), Nav::new());
    assert_eq!(t.tick(&mut n), F);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, []);
}

// ------------------------------------------------------------ PipelineSequence

bt! {
    tree Pipeline(n: Nav) {
        control(PipelineSequence::new()) {
            #[on_halted(n.halted("a"))]
            action(n.run("a"))
            #[on_halted(n.halted("b"))]
            action(n.run("b"))
            #[on_halted(n.halted("c"))]
            action(n.run("c"))
        }
    }
}

// PipelineSequence: every tick starts at child 0, re-ticking the children
// that already succeeded, and stops at the furthest running one.
#[test]
fn pipeline_sequence_reticks_earlier_children() {
    let (mut t, mut n) = (Pipeline::new(), Nav::new());
    n.plan("a", &[S, S, S])
        .plan("b", &[R, S, S])
        .plan("c", &[R, S]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b"]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b", "c"]);
    // The last child's success completes the node.
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a", "b", "c"]);
    assert_eq!(Pipeline::NODES[0].type_name, Some("PipelineSequence"));
    n.assert_plans_used();
}

// PipelineSequence: an earlier child that runs again does not block the
// later ones; when the last child succeeds the running earlier one is
// halted.
#[test]
fn pipeline_sequence_running_earlier_child_does_not_block() {
    let (mut t, mut n) = (Pipeline::new(), Nav::new());
    n.plan("a", &[R, S, R, R])
        .plan("b", &[R, R, S])
        .plan("c", &[S]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a"]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b"]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b"]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a", "b", "c", "halt a"]);
    n.assert_plans_used();
}

// PipelineSequence: a failure halts every running child, and the next
// activation starts with no furthest child (a running child 0 stops it).
#[test]
fn pipeline_sequence_failure_halts_all() {
    let (mut t, mut n) = (Pipeline::new(), Nav::new());
    n.plan("a", &[S, R]).plan("b", &[R, F]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b"]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["a", "b", "halt a"]);
    n.plan("a", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a"]);
    // A halt resets the furthest child too.
    n.plan("a", &[S]).plan("b", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b"]);
    t.halt(&mut n);
    calls!(n, ["halt b"]);
    n.plan("a", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a"]);
    n.assert_plans_used();
}

// PipelineSequence: skipped children count as done; all skipped is SKIPPED.
#[test]
fn pipeline_sequence_skipped_children() {
    let (mut t, mut n) = (Pipeline::new(), Nav::new());
    n.plan("a", &[K, K]).plan("b", &[K, S]).plan("c", &[K, K]);
    assert_eq!(t.tick(&mut n), K);
    calls!(n, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a", "b", "c"]);
    n.assert_plans_used();
}

// ------------------------------------------------------------------ RoundRobin

bt! {
    tree Robin(n: Nav) {
        control(RoundRobin::new(true)) {
            action(n.run("a"))
            #[on_halted(n.halted("b"))]
            action(n.run("b"))
            action(n.run("c"))
        }
    }

    tree RobinNoWrap(n: Nav) {
        control(RoundRobin::new(false)) {
            action(n.run("a"))
            action(n.run("b"))
            action(n.run("c"))
        }
    }

    tree GuardedRobin(n: Nav) {
        reactive_sequence {
            condition(n.check("ok"))
            control(RoundRobin::new(true)) {
                action(n.run("a"))
                #[on_halted(n.halted("b"))]
                action(n.run("b"))
                action(n.run("c"))
            }
        }
    }
}

// RoundRobin: after a success the next activation starts at the next
// child; a failure moves on, wrapping to child 0, in the same tick.
#[test]
fn round_robin_index_persists_and_wraps() {
    let (mut t, mut n) = (Robin::new(), Nav::new());
    n.plan("a", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a"]);
    n.plan("b", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["b"]);
    n.plan("c", &[F]).plan("a", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["c", "a"]);
    n.plan("b", &[R, S]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["b"]);
    // A running child is resumed, not passed over.
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["b"]);
    assert_eq!(Robin::NODES[0].type_name, Some("RoundRobin"));
    n.assert_plans_used();
}

// RoundRobin: with wrap_around, FAILURE once every child has failed, the
// failures counted across ticks while one runs; then the index is reset.
#[test]
fn round_robin_all_fail_resets_the_index() {
    let (mut t, mut n) = (Robin::new(), Nav::new());
    n.plan("a", &[S]);
    assert_eq!(t.tick(&mut n), S);
    n.take();
    n.plan("b", &[F]).plan("c", &[F]).plan("a", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["b", "c", "a"]);
    n.plan("a", &[F]).plan("b", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b"]);
    n.plan("b", &[F]).plan("c", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["b", "c"]);
    n.plan("a", &[K]).plan("b", &[K]).plan("c", &[K]);
    assert_eq!(t.tick(&mut n), K);
    calls!(n, ["a", "b", "c"]);
    n.assert_plans_used();
}

// RoundRobin: without wrap_around the node fails at the last child, never
// going back to the children before the one it started at; it then starts
// again at child 0. nav2's code also returns FAILURE when the last child
// succeeds.
#[test]
fn round_robin_without_wrap_around_stops_at_the_last_child() {
    let (mut t, mut n) = (RobinNoWrap::new(), Nav::new());
    n.plan("a", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a"]);
    n.plan("b", &[F]).plan("c", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["b", "c"]);
    n.plan("a", &[F]).plan("b", &[F]).plan("c", &[S]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["a", "b", "c"]);
    n.plan("a", &[F]).plan("b", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a", "b"]);
    n.plan("c", &[K]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["c"]);
    n.assert_plans_used();
}

// RoundRobin: a halt while running resets the index to child 0; a tree
// halt does too, even while the node is idle.
#[test]
fn round_robin_halt_resets_the_index() {
    let (mut t, mut n) = (GuardedRobin::new(), Nav::new());
    n.plan("ok", &[S, S]).plan("a", &[S]).plan("b", &[R]);
    assert_eq!(t.tick(&mut n), S);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["ok?", "a", "ok?", "b"]);
    n.plan("ok", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["ok?", "halt b"]);
    n.plan("ok", &[S]).plan("a", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["ok?", "a"]);
    // Idle at child 1; the tree's halt sends it back to child 0.
    t.halt(&mut n);
    n.plan("ok", &[S]).plan("a", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["ok?", "a"]);
    n.assert_plans_used();
}

// -------------------------------------------------------------- RateController

bt! {
    tree Replan(n: Nav) {
        control(PipelineSequence::new()) {
            decorator(RateController::new(2.0)) {
                #[on_halted(n.halted("plan"))]
                action(n.run("plan"))
            }
            #[on_halted(n.halted("follow"))]
            action(n.run("follow"))
        }
    }

    tree RateProbe(n: Nav) {
        control(Probe) {
            decorator(RateController::new(2.0)) {
                action(n.run("plan"))
            }
        }
    }
}

// RateController: the first tick ticks the child; while waiting the node
// returns RUNNING, which does not block the pipeline; the child is ticked
// again once the period has elapsed since its last SUCCESS.
#[test]
fn rate_controller_throttles_the_child() {
    let (mut t, mut n) = (Replan::new(), Nav::new());
    n.plan("plan", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    n.at_ms(499);
    n.plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["follow"]);
    n.at_ms(500);
    n.plan("plan", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    n.at_ms(999);
    n.plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["follow"]);
    assert_eq!(Replan::NODES[1].type_name, Some("RateController"));
    n.assert_plans_used();
}

// RateController: a running child is ticked every tick, and the timer
// restarts when it succeeds, not when it started.
#[test]
fn rate_controller_timer_restarts_on_success() {
    let (mut t, mut n) = (Replan::new(), Nav::new());
    n.plan("plan", &[S]).plan("follow", &[R]);
    t.tick(&mut n);
    n.take();
    n.at_ms(500);
    n.plan("plan", &[R]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    n.at_ms(700);
    n.plan("plan", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    // 500 ms after the child started, 400 ms after it succeeded: waits.
    n.at_ms(1100);
    n.plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["follow"]);
    n.at_ms(1200);
    n.plan("plan", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    n.assert_plans_used();
}

// RateController: when the pipeline completes the node is reset, and a
// tree halt halts it: either way the next tick starts a new activation,
// which ticks the child at once.
#[test]
fn rate_controller_rearms_after_reset_and_halt() {
    let (mut t, mut n) = (Replan::new(), Nav::new());
    n.plan("plan", &[S]).plan("follow", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["plan", "follow"]);
    // 10 ms after the last SUCCESS, but a new activation.
    n.advance_ms(10);
    n.plan("plan", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    n.advance_ms(10);
    n.plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["follow"]);
    t.halt(&mut n);
    calls!(n, ["halt follow"]);
    n.advance_ms(10);
    n.plan("plan", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["plan", "follow"]);
    n.assert_plans_used();
}

// RateController: the child's status is returned as it is, and a FAILURE
// does not restart the timer: the child is ticked again once the period
// has elapsed since the activation.
#[test]
fn rate_controller_failure_keeps_the_timer() {
    let (mut t, mut n) = (RateProbe::new(), Nav::new());
    n.plan("plan", &[F]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Failure"]);
    n.at_ms(300);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(500);
    n.plan("plan", &[K]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Skipped"]);
    n.assert_plans_used();
}

// ---------------------------------------------------------- DistanceController

bt! {
    tree Distance(n: Nav) {
        control(Probe) {
            decorator(DistanceController::new(1.0, None, None)) {
                action(n.run("plan"))
            }
        }
    }

    tree DistanceFrames(n: Nav) {
        control(Probe) {
            decorator(DistanceController::new(1.0, Some("odom"), Some(""))) {
                action(n.run("plan"))
            }
        }
    }
}

// DistanceController: the child is ticked on the first tick, then each
// time the robot is `distance` from where the child last succeeded; the
// node returns RUNNING in between.
#[test]
fn distance_controller_ticks_per_distance_travelled() {
    let (mut t, mut n) = (Distance::new(), Nav::new());
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.pose = Some(PoseStamped::at(0.6, 0.0));
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.pose = Some(PoseStamped::at(1.0, 0.0));
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    // Measured from (1, 0) now, not from the start: 0.9 m.
    n.pose = Some(PoseStamped::at(1.0, 0.9));
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.pose = Some(PoseStamped::at(1.6, 0.9));
    n.plan("plan", &[R, S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Running"]);
    // A running child is ticked whatever the distance.
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    assert!(n.lookups.iter().all(|l| l == "map->base_link"));
    assert_eq!(Distance::NODES[1].type_name, Some("DistanceController"));
    n.assert_plans_used();
}

// DistanceController: without a robot pose (TF fails) the node returns
// FAILURE without ticking the child; set frames are used, an empty one
// falls back to the navigator's default.
#[test]
fn distance_controller_fails_without_a_pose() {
    let (mut t, mut n) = (DistanceFrames::new(), Nav::new());
    n.pose = None;
    t.tick(&mut n);
    calls!(n, ["=Failure"]);
    // Ticked again without a reset: nav2 goes on with the old reference
    // (the origin) and its first tick spent.
    n.pose = Some(PoseStamped::at(0.5, 0.0));
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.pose = Some(PoseStamped::at(1.2, 0.0));
    n.plan("plan", &[F]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Failure"]);
    n.pose = None;
    t.tick(&mut n);
    calls!(n, ["=Failure"]);
    // A new activation takes a new reference and ticks the child.
    t.halt(&mut n);
    n.pose = Some(PoseStamped::at(5.0, 5.0));
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    assert!(!n.lookups.is_empty());
    assert!(n.lookups.iter().all(|l| l == "odom->base_link"));
    n.assert_plans_used();
}

// ------------------------------------------------------------- SpeedController

bt! {
    tree Speed(n: Nav) {
        control(Probe) {
            decorator(SpeedController::new(0.5, 2.0, 0.0, 1.0, Some(|n| &n.goal), Some(|n| &n.goals))) {
                action(n.run("plan"))
            }
        }
    }

    tree BadSpeed(n: Nav) {
        control(Probe) {
            decorator(SpeedController::new(0.0, 2.0, 0.0, 1.0, None, None)) {
                action(n.run("plan"))
            }
        }
    }
}

// SpeedController: the first period is 1/max_rate; each expiry ticks the
// child and sets the next period from the speed (0 m/s: min_rate 0.5 Hz,
// 1 m/s and faster: max_rate 2 Hz, 0.5 m/s: 1.25 Hz).
#[test]
fn speed_controller_rate_follows_the_speed() {
    let (mut t, mut n) = (Speed::new(), Nav::new());
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(499);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(500);
    n.speed = 0.0;
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(2499);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(2500);
    n.speed = 3.0;
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(2999);
    n.speed = 0.5;
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(3000);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(3799);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(3800);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    assert_eq!(Speed::NODES[1].type_name, Some("SpeedController"));
    n.assert_plans_used();
}

// SpeedController: a new goal (or goal list) ticks the child at once and
// restarts the timer at 1/max_rate; the timer restarts at each expiry, not
// on the child's SUCCESS.
#[test]
fn speed_controller_goal_change_forces_a_tick() {
    let (mut t, mut n) = (Speed::new(), Nav::new());
    n.speed = 0.0;
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(300);
    n.goal = stamped(4.0, 1.0);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(799);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    // The period expires: the child starts and runs past it.
    n.at_ms(800);
    n.plan("plan", &[R]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Running"]);
    n.at_ms(900);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    // At 0 m/s the period set at 800 ms is 2 s, counted from 800 ms.
    n.at_ms(2799);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(2800);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    // Only the goal list's stamp changes: that is a new message too, and
    // the period goes back from 2 s to 1/max_rate.
    n.at_ms(2900);
    n.goals.stamp = 2.0;
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.at_ms(3399);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.at_ms(3400);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    n.assert_plans_used();
}

// SpeedController: nav2 refuses a rate of 0 or less; the node fails on
// every tick without ticking its child.
#[test]
fn speed_controller_rejects_a_zero_rate() {
    let (mut t, mut n) = (BadSpeed::new(), Nav::new());
    t.tick(&mut n);
    t.tick(&mut n);
    calls!(n, ["=Failure", "=Failure"]);
}

// ----------------------------------------------------------------- GoalUpdater

bt! {
    tree Updater(n: Nav) {
        decorator(GoalUpdater::new(Some(|n| &n.goal), Some(|n| &n.goals), Some(|n| &mut n.goal_out), Some(|n| &mut n.goals_out))) {
            #[on_halted(n.halted("child"))]
            action(n.run_seeing("child"))
        }
    }
}

// GoalUpdater: without an update the input goal is written out; an update
// stamped at or after the input replaces it, before the child is ticked,
// and the child's status is the node's.
#[test]
fn goal_updater_newer_update_replaces_the_goal() {
    let (mut t, mut n) = (Updater::new(), Nav::new());
    n.goal = stamped(1.0, 5.0);
    n.plan("child", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["child sees goal 1 goals 0 idx 0"]);
    n.goal_update = Some(stamped(2.0, 6.0));
    n.plan("child", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["child sees goal 2 goals 0 idx 0"]);
    // The update is kept and goes on overriding the input.
    n.plan("child", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["child sees goal 2 goals 0 idx 0"]);
    // Equal stamps: the update wins.
    n.goal = stamped(1.0, 6.0);
    n.plan("child", &[S]);
    assert_eq!(t.tick(&mut n), S);
    assert_eq!(n.goal_out, stamped(2.0, 6.0));
    n.take();
    assert_eq!(Updater::NODES[0].type_name, Some("GoalUpdater"));
    n.assert_plans_used();
}

// GoalUpdater: an update older than the input goal, or with no stamp, is
// ignored; the kept update survives a halt.
#[test]
fn goal_updater_older_update_does_not_replace_the_goal() {
    let (mut t, mut n) = (Updater::new(), Nav::new());
    n.goal = stamped(1.0, 5.0);
    n.goal_update = Some(stamped(2.0, 4.0));
    n.plan("child", &[S]);
    t.tick(&mut n);
    assert_eq!(n.goal_out, stamped(1.0, 5.0));
    n.goal_update = Some(stamped(3.0, 0.0));
    n.plan("child", &[S]);
    t.tick(&mut n);
    assert_eq!(n.goal_out, stamped(1.0, 5.0));
    n.goal_update = Some(stamped(4.0, 9.0));
    n.plan("child", &[R]);
    t.tick(&mut n);
    assert_eq!(n.goal_out, stamped(4.0, 9.0));
    t.halt(&mut n);
    n.goal_out = PoseStamped::default();
    n.plan("child", &[S]);
    t.tick(&mut n);
    assert_eq!(n.goal_out, stamped(4.0, 9.0));
    // A newer input goal wins over the kept update.
    n.goal = stamped(1.0, 10.0);
    n.plan("child", &[S]);
    t.tick(&mut n);
    assert_eq!(n.goal_out, stamped(1.0, 10.0));
    calls!(
        n,
        [
            "child sees goal 1 goals 0 idx 0",
            "child sees goal 1 goals 0 idx 0",
            "child sees goal 4 goals 0 idx 0",
            "halt child",
            "child sees goal 4 goals 0 idx 0",
            "child sees goal 1 goals 0 idx 0"
        ]
    );
    n.assert_plans_used();
}

// GoalUpdater: goal lists follow the same rule on their header stamps, and
// an empty received list is ignored.
#[test]
fn goal_updater_updates_goal_lists() {
    let (mut t, mut n) = (Updater::new(), Nav::new());
    let list = |len: usize, stamp: f64| Goals {
        goals: (0..len).map(|i| PoseStamped::at(i as f64, 0.0)).collect(),
        stamp,
    };
    n.goals = list(1, 5.0);
    n.plan("child", &[S, S, S, S]);
    t.tick(&mut n);
    assert_eq!(n.goals_out, list(1, 5.0));
    n.goals_update = Some(list(0, 8.0));
    t.tick(&mut n);
    assert_eq!(n.goals_out, list(1, 5.0));
    n.goals_update = Some(list(3, 4.0));
    t.tick(&mut n);
    assert_eq!(n.goals_out, list(1, 5.0));
    n.goals_update = Some(list(3, 5.0));
    t.tick(&mut n);
    assert_eq!(n.goals_out, list(3, 5.0));
    calls!(
        n,
        [
            "child sees goal 0 goals 1 idx 0",
            "child sees goal 0 goals 1 idx 0",
            "child sees goal 0 goals 1 idx 0",
            "child sees goal 0 goals 3 idx 0"
        ]
    );
    n.assert_plans_used();
}

// ------------------------------------------------------- GoalUpdatedController

bt! {
    tree GoalUpdated(n: Nav) {
        control(Probe) {
            decorator(GoalUpdatedController::new(Some(|n| &n.goal), Some(|n| &n.goals))) {
                action(n.run("plan"))
            }
        }
    }

    tree GoalUnset(n: Nav) {
        control(Probe) {
            decorator(GoalUpdatedController::new(None, None)) {
                action(n.run("plan"))
            }
        }
    }
}

// GoalUpdatedController: the child is ticked when the activation starts,
// while it runs, and when the goal or the goal list changes; otherwise the
// node returns RUNNING without ticking it.
#[test]
fn goal_updated_controller_ticks_on_goal_change() {
    let (mut t, mut n) = (GoalUpdated::new(), Nav::new());
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    n.goal = stamped(3.0, 1.0);
    n.plan("plan", &[R, S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Running"]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    // A new stamp on the same pose is a new message.
    n.goal.stamp = 2.0;
    n.plan("plan", &[F]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Failure"]);
    n.goals.goals.push(PoseStamped::at(1.0, 1.0));
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    t.tick(&mut n);
    calls!(n, ["=Running"]);
    // A halt ends the activation: the next tick ticks the child.
    t.halt(&mut n);
    n.plan("plan", &[S]);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success"]);
    assert_eq!(
        GoalUpdated::NODES[1].type_name,
        Some("GoalUpdatedController")
    );
    n.assert_plans_used();
}

// GoalUpdatedController: with no goal port the goal never changes, so the
// child is ticked once per activation.
#[test]
fn goal_updated_controller_without_ports() {
    let (mut t, mut n) = (GoalUnset::new(), Nav::new());
    n.plan("plan", &[S]);
    t.tick(&mut n);
    n.goal = stamped(3.0, 1.0);
    t.tick(&mut n);
    calls!(n, ["plan", "=Success", "=Running"]);
    n.assert_plans_used();
}

// -------------------------------------------------------- PathLongerOnApproach

bt! {
    tree Approach(n: Nav) {
        decorator(PathLongerOnApproach::new(Some(|n| &n.path), 3.0, 2.0)) {
            #[on_halted(n.halted("wait"))]
            action(n.run("wait"))
        }
    }

    tree ApproachUnset(n: Nav) {
        decorator(PathLongerOnApproach::new(None, 3.0, 2.0)) {
            action(n.run("wait"))
        }
    }
}

/// A 2 m path to (2, 0).
fn short() -> Path {
    path(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)])
}

/// A 6 m path to (2, 0), around an obstacle.
fn long() -> Path {
    path(&[(0.0, 0.0), (0.0, 2.0), (2.0, 2.0), (2.0, 0.0)])
}

// PathLongerOnApproach: near the goal (last path shorter than prox_len), a
// new path to the same end that is more than length_factor times longer
// ticks the child, and keeps ticking it while it runs; otherwise SUCCESS
// without the child.
#[test]
fn path_longer_on_approach_ticks_on_a_longer_path() {
    let (mut t, mut n) = (Approach::new(), Nav::new());
    n.path = short();
    assert_eq!(t.tick(&mut n), S);
    n.path = long();
    n.plan("wait", &[R, S]);
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["wait", "wait"]);
    // Done: the long path is now the last one, so it no longer triggers.
    assert_eq!(t.tick(&mut n), S);
    calls!(n, []);
    // Shorter again, then longer again: triggers once more.
    n.path = short();
    assert_eq!(t.tick(&mut n), S);
    n.path = long();
    n.plan("wait", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["wait"]);
    assert_eq!(Approach::NODES[0].type_name, Some("PathLongerOnApproach"));
    n.assert_plans_used();
}

// PathLongerOnApproach: the first path to a goal only records it; far from
// the goal, or not longer enough, nothing triggers.
#[test]
fn path_longer_on_approach_conditions() {
    let (mut t, mut n) = (Approach::new(), Nav::new());
    // The first look at a long path after a short one to another goal.
    n.path = path(&[(0.0, 0.0), (1.0, 0.0)]);
    assert_eq!(t.tick(&mut n), S);
    n.path = long();
    assert_eq!(t.tick(&mut n), S);
    // The same end position with another heading is a new goal pose: the
    // longer path to it is only recorded.
    n.path = short();
    assert_eq!(t.tick(&mut n), S);
    let mut turned = long();
    if let Some(end) = turned.poses.last_mut() {
        end.theta = 1.0;
    }
    n.path = turned;
    assert_eq!(t.tick(&mut n), S);
    n.path = long();
    assert_eq!(t.tick(&mut n), S);
    // Far from the goal: the last path (6 m) is not shorter than 3 m.
    n.path = path(&[(0.0, 0.0), (0.0, 9.0), (2.0, 9.0), (2.0, 2.0), (2.0, 0.0)]);
    assert_eq!(t.tick(&mut n), S);
    // Near, but 3 m is not more than twice 2 m.
    n.path = short();
    assert_eq!(t.tick(&mut n), S);
    n.path = path(&[(0.0, 0.0), (0.0, 0.5), (1.5, 0.5), (2.0, 0.0)]);
    assert!(n.path.length() <= 4.0);
    assert_eq!(t.tick(&mut n), S);
    // The same number of poses is not an updated path.
    n.path = short();
    assert_eq!(t.tick(&mut n), S);
    n.path = path(&[(0.0, 0.0), (1.0, 5.0), (2.0, 0.0)]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, []);
    // An unset path port: SUCCESS at once.
    let mut unset = ApproachUnset::new();
    assert_eq!(unset.tick(&mut n), S);
    calls!(n, []);
}

// PathLongerOnApproach: nav2 returns SUCCESS and leaves a running child
// running when the condition turns false; the bt runtime halts it
// (CUSTOM-2).
#[test]
fn path_longer_on_approach_halts_a_running_child_when_done() {
    let (mut t, mut n) = (Approach::new(), Nav::new());
    n.path = short();
    t.tick(&mut n);
    n.path = long();
    n.plan("wait", &[R]);
    assert_eq!(t.tick(&mut n), R);
    n.path = short();
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["wait", "halt wait"]);
    n.assert_plans_used();
}

// --------------------------------------------------------------- SingleTrigger

bt! {
    tree Single(n: Nav) {
        control(Probe) {
            decorator(SingleTrigger::new()) {
                action(n.run("once"))
            }
        }
    }

    tree SingleInPipeline(n: Nav) {
        control(PipelineSequence::new()) {
            decorator(SingleTrigger::new()) {
                action(n.run("once"))
            }
            #[on_halted(n.halted("follow"))]
            action(n.run("follow"))
        }
    }

    tree SingleInSequence(n: Nav) {
        sequence {
            decorator(SingleTrigger::new()) {
                action(n.run("once"))
            }
            action(n.run("follow"))
        }
    }
}

// SingleTrigger: the child runs to completion once per activation, then
// the node returns FAILURE without ticking it until it is halted.
#[test]
fn single_trigger_fires_once_per_activation() {
    let (mut t, mut n) = (Single::new(), Nav::new());
    n.plan("once", &[K, R, S]);
    t.tick(&mut n);
    t.tick(&mut n);
    t.tick(&mut n);
    calls!(
        n,
        ["once", "=Skipped", "once", "=Running", "once", "=Success"]
    );
    t.tick(&mut n);
    t.tick(&mut n);
    calls!(n, ["=Failure", "=Failure"]);
    t.halt(&mut n);
    n.plan("once", &[F]);
    t.tick(&mut n);
    t.tick(&mut n);
    calls!(n, ["once", "=Failure", "=Failure"]);
    assert_eq!(Single::NODES[1].type_name, Some("SingleTrigger"));
    n.assert_plans_used();
}

// SingleTrigger: in a PipelineSequence, which ticks it again without a
// reset, the second tick fails the pipeline; under a built-in sequence,
// which resets completed children, it fires on every activation.
#[test]
fn single_trigger_depends_on_the_parent_resetting_it() {
    let (mut t, mut n) = (SingleInPipeline::new(), Nav::new());
    n.plan("once", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["once", "follow", "halt follow"]);
    n.plan("once", &[S]).plan("follow", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["once", "follow"]);

    let (mut t, mut n) = (SingleInSequence::new(), Nav::new());
    n.plan("once", &[S, S]).plan("follow", &[S, S]);
    assert_eq!(t.tick(&mut n), S);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["once", "follow", "once", "follow"]);
    n.assert_plans_used();
}

// ---------------------------------------------------------- PersistentSequence

bt! {
    tree Persistent(n: Nav) {
        control(PersistentSequence::new(Some(|n| &mut n.idx))) {
            #[on_halted(n.halted("a"))]
            action(n.run_seeing("a"))
            #[on_halted(n.halted("b"))]
            action(n.run_seeing("b"))
            #[on_halted(n.halted("c"))]
            action(n.run_seeing("c"))
        }
    }

    tree PersistentUnset(n: Nav) {
        control(PersistentSequence::new(None)) {
            action(n.run("a"))
        }
    }
}

// PersistentSequence: nav2's test trace; the index lives on the blackboard,
// is written after each step, and is reset to 0 on FAILURE and SUCCESS;
// SKIPPED counts as SUCCESS.
#[test]
fn persistent_sequence_keeps_its_index_on_the_blackboard() {
    let (mut t, mut n) = (Persistent::new(), Nav::new());
    n.plan("a", &[R, S]).plan("b", &[R, F]);
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(n.idx, 0);
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(n.idx, 1);
    assert_eq!(t.tick(&mut n), F);
    assert_eq!(n.idx, 0);
    calls!(
        n,
        [
            "a sees goal 0 goals 0 idx 0",
            "a sees goal 0 goals 0 idx 0",
            "b sees goal 0 goals 0 idx 1",
            "b sees goal 0 goals 0 idx 1"
        ]
    );
    // A script moves the index: the node starts there.
    n.idx = 1;
    n.plan("b", &[K]).plan("c", &[R, S]);
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(n.idx, 2);
    assert_eq!(t.tick(&mut n), S);
    assert_eq!(n.idx, 0);
    calls!(
        n,
        [
            "b sees goal 0 goals 0 idx 1",
            "c sees goal 0 goals 0 idx 2",
            "c sees goal 0 goals 0 idx 2"
        ]
    );
    assert_eq!(Persistent::NODES[0].type_name, Some("PersistentSequence"));
    n.assert_plans_used();
}

// PersistentSequence: a halt leaves the index alone, so the node resumes
// at the child it was running (nav2: "does not reset the index when it got
// halted").
#[test]
fn persistent_sequence_resumes_after_a_halt() {
    let (mut t, mut n) = (Persistent::new(), Nav::new());
    n.plan("a", &[S]).plan("b", &[R]);
    assert_eq!(t.tick(&mut n), R);
    t.halt(&mut n);
    assert_eq!(n.idx, 1);
    n.plan("b", &[S]).plan("c", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(
        n,
        [
            "a sees goal 0 goals 0 idx 0",
            "b sees goal 0 goals 0 idx 1",
            "halt b",
            "b sees goal 0 goals 0 idx 1",
            "c sees goal 0 goals 0 idx 2"
        ]
    );
    n.assert_plans_used();
}

// PersistentSequence: an index past the end succeeds at once and resets
// it; a negative index or an unset port fails (nav2: out of bounds, or
// uninitialised).
#[test]
fn persistent_sequence_out_of_range_indices() {
    let (mut t, mut n) = (Persistent::new(), Nav::new());
    n.idx = 3;
    assert_eq!(t.tick(&mut n), S);
    assert_eq!(n.idx, 0);
    n.idx = -1;
    assert_eq!(t.tick(&mut n), F);
    assert_eq!(n.idx, -1);
    let mut unset = PersistentUnset::new();
    assert_eq!(unset.tick(&mut n), F);
    calls!(n, []);
}

// --------------------------------------------------------- NonblockingSequence

bt! {
    tree Nonblocking(n: Nav) {
        control(NonblockingSequence::new()) {
            #[on_halted(n.halted("a"))]
            action(n.run("a"))
            #[on_halted(n.halted("b"))]
            action(n.run("b"))
            #[on_halted(n.halted("c"))]
            action(n.run("c"))
        }
    }
}

// NonblockingSequence: every child is ticked every tick, running or done;
// SUCCESS only when all succeed in the same tick.
#[test]
fn nonblocking_sequence_ticks_every_child() {
    let (mut t, mut n) = (Nonblocking::new(), Nav::new());
    n.plan("a", &[R, S, S])
        .plan("b", &[R, R, S])
        .plan("c", &[R, S, S]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["a", "b", "c"]);
    assert_eq!(Nonblocking::NODES[0].type_name, Some("NonblockingSequence"));
    n.assert_plans_used();
}

// NonblockingSequence: a FAILURE halts every running child at once, later
// children unticked; nav2 throws on SKIPPED, here the node fails.
#[test]
fn nonblocking_sequence_failure_halts_all() {
    let (mut t, mut n) = (Nonblocking::new(), Nav::new());
    n.plan("a", &[R, R]).plan("b", &[R, F]).plan("c", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["a", "b", "halt a", "halt c"]);
    n.plan("a", &[S]).plan("b", &[K]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["a", "b"]);
    n.assert_plans_used();
}

// ------------------------------------------------------- PauseResumeController

bt! {
    tree PauseOne(n: Nav) {
        control(PauseResumeController::new(Some("pause"), Some("resume"))) {
            #[on_halted(n.halted("resumed"))]
            action(n.run("resumed"))
        }
    }

    tree PauseAll(n: Nav) {
        control(PauseResumeController::new(Some("pause"), Some("resume"))) {
            #[on_halted(n.halted("resumed"))]
            action(n.run("resumed"))
            #[on_halted(n.halted("paused"))]
            action(n.run("paused"))
            #[on_halted(n.halted("on_pause"))]
            action(n.run("on_pause"))
            #[on_halted(n.halted("on_resume"))]
            action(n.run("on_resume"))
        }
    }

    tree PauseFive(n: Nav) {
        control(PauseResumeController::new(None, None)) {
            action(n.run("a"))
            action(n.run("b"))
            action(n.run("c"))
            action(n.run("d"))
            action(n.run("e"))
        }
    }
}

fn reply(service: &str, call: PauseCall, reply: PauseReply) -> (String, PauseCall, PauseReply) {
    (service.to_owned(), call, reply)
}

// PauseResumeController: with only the RESUMED child, a pause halts it and
// goes through the missing ON_PAUSE child to PAUSED in one tick; PAUSED
// without a child returns RUNNING; a resume goes back to RESUMED.
#[test]
fn pause_resume_controller_with_one_child() {
    let (mut t, mut n) = (PauseOne::new(), Nav::new());
    n.plan("resumed", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["resumed"]);
    n.call("pause");
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["halt resumed"]);
    n.call("resume");
    assert_eq!(t.tick(&mut n), R);
    calls!(n, []);
    n.plan("resumed", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["resumed"]);
    assert_eq!(
        n.replies,
        [
            reply("pause", PauseCall::Pause, PauseReply::Accepted),
            reply("resume", PauseCall::Resume, PauseReply::Accepted)
        ]
    );
    assert_eq!(PauseOne::NODES[0].type_name, Some("PauseResumeController"));
    n.assert_plans_used();
}

// PauseResumeController: nav2's four-child trace: ON_PAUSE runs on a pause,
// then PAUSED (re-ticked while it succeeds or is skipped), a second pause
// is rejected, a resume runs ON_RESUME, whose FAILURE fails the node; the
// next activation starts RESUMED.
#[test]
fn pause_resume_controller_transitions() {
    let (mut t, mut n) = (PauseAll::new(), Nav::new());
    n.plan("resumed", &[R]);
    assert_eq!(t.tick(&mut n), R);
    n.call("pause");
    n.plan("on_pause", &[R, S]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["resumed", "halt resumed", "on_pause"]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["on_pause"]);
    n.plan("paused", &[S, K]);
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["paused", "paused"]);
    n.call("pause");
    n.plan("paused", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["paused"]);
    n.call("resume");
    n.plan("on_resume", &[F]);
    assert_eq!(t.tick(&mut n), F);
    calls!(n, ["halt paused", "on_resume"]);
    n.plan("resumed", &[S]);
    assert_eq!(t.tick(&mut n), S);
    calls!(n, ["resumed"]);
    assert_eq!(
        n.replies,
        [
            reply("pause", PauseCall::Pause, PauseReply::Accepted),
            reply("pause", PauseCall::Pause, PauseReply::AlreadyPaused),
            reply("resume", PauseCall::Resume, PauseReply::Accepted)
        ]
    );
    n.assert_plans_used();
}

// PauseResumeController: a resume while not paused is rejected; calls are
// served in order (a resume right after an accepted pause is rejected, the
// pause not being done yet), a pause during ON_PAUSE is accepted and
// restarts it, and calls to other services are left alone.
#[test]
fn pause_resume_controller_rejected_requests() {
    let (mut t, mut n) = (PauseAll::new(), Nav::new());
    n.call("resume");
    n.call("other");
    n.plan("resumed", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["resumed"]);
    n.call("pause");
    n.call("resume");
    n.plan("on_pause", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["halt resumed", "on_pause"]);
    n.call("pause");
    n.plan("on_pause", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["halt on_pause", "on_pause"]);
    assert_eq!(
        n.replies,
        [
            reply("resume", PauseCall::Resume, PauseReply::NotPaused),
            reply("pause", PauseCall::Pause, PauseReply::Accepted),
            reply("resume", PauseCall::Resume, PauseReply::NotPaused),
            reply("pause", PauseCall::Pause, PauseReply::Accepted)
        ]
    );
    assert!(!n.replies[0].2.success() && n.replies[1].2.success());
    assert_eq!(n.calls, ["other"]);
    n.assert_plans_used();
}

// PauseResumeController: a halt resets the state to RESUMED.
#[test]
fn pause_resume_controller_halt_resumes() {
    let (mut t, mut n) = (PauseAll::new(), Nav::new());
    n.plan("resumed", &[R])
        .plan("on_pause", &[S])
        .plan("paused", &[R]);
    t.tick(&mut n);
    n.call("pause");
    assert_eq!(t.tick(&mut n), R);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["resumed", "halt resumed", "on_pause", "paused"]);
    t.halt(&mut n);
    n.plan("resumed", &[R]);
    assert_eq!(t.tick(&mut n), R);
    calls!(n, ["halt paused", "resumed"]);
    n.assert_plans_used();
}

// PauseResumeController: nav2 throws with more than four children; the
// node fails on every tick without ticking any.
#[test]
fn pause_resume_controller_needs_at_most_four_children() {
    let (mut t, mut n) = (PauseFive::new(), Nav::new());
    assert_eq!(t.tick(&mut n), F);
    calls!(n, []);
}

// ------------------------------------------------------------ imported trees

bt! {
    // What `btc import --models nav2_tree_nodes.xml` writes for a tree that
    // uses every node, untyped closures and all.
    tree Imported(b: Nav) {
        sequence {
            control(RecoveryNode::new(/* number_of_retries: int = 1 */ 1)) {
                always_success
                always_success
            }
            control(PipelineSequence::new()) {
                always_success
            }
            // Without wrap_around, nav2's RoundRobin fails when its last
            // child succeeds.
            inverter {
                control(RoundRobin::new(/* wrap_around: bool = false */ false)) {
                    always_success
                }
            }
            control(NonblockingSequence::new()) {
                always_success
            }
            control(PersistentSequence::new(/* current_child_idx: inout int */ Some(|b| &mut b.idx))) {
                always_success
            }
            control(PauseResumeController::new(/* pause_service_name: string */ None, /* resume_service_name: string */ None)) {
                always_success
            }
            decorator(RateController::new(/* hz: double = 10.0 */ 10.0)) {
                always_success
            }
            decorator(DistanceController::new(/* distance: double = 1.0 */ 1.0, /* global_frame: string */ None, /* robot_base_frame: string */ None)) {
                always_success
            }
            decorator(SpeedController::new(0.1, 1.0, 0.0, 0.5, Some(|b| &b.goal), Some(|b| &b.goals))) {
                always_success
            }
            decorator(GoalUpdater::new(Some(|b| &b.goal), None, Some(|b| &mut b.goal_out), None)) {
                always_success
            }
            decorator(GoalUpdatedController::new(Some(|b| &b.goal), None)) {
                always_success
            }
            decorator(PathLongerOnApproach::new(Some(|b| &b.path), 3.0, 2.0)) {
                always_success
            }
            decorator(SingleTrigger::new()) {
                always_success
            }
        }
    }
}

// Every node's constructor takes its ports as the import writes them, and
// each node succeeds over succeeding children on its first tick.
#[test]
fn imported_tree_compiles_over_every_node() {
    let (mut t, mut n) = (Imported::new(), Nav::new());
    n.goal = stamped(1.0, 1.0);
    assert_eq!(t.tick(&mut n), S);
    assert_eq!(n.goal_out, n.goal);
    assert_eq!(n.lookups.len(), 3);
    let names: Vec<&str> = Imported::NODES.iter().filter_map(|d| d.type_name).collect();
    assert_eq!(
        names,
        [
            "RecoveryNode",
            "PipelineSequence",
            "RoundRobin",
            "NonblockingSequence",
            "PersistentSequence",
            "PauseResumeController",
            "RateController",
            "DistanceController",
            "SpeedController",
            "GoalUpdater",
            "GoalUpdatedController",
            "PathLongerOnApproach",
            "SingleTrigger"
        ]
    );
}
