//! The shared scenarios' trees in `bonsai-bt` 0.14.0.
//!
//! Conditions and actions are variants of one action enum per scenario; the
//! tree is a `Behavior` of `Select` / `Sequence` / `Action` nodes mirroring
//! the scenario's tree node for node. The agent (enemy, robot) is lent to
//! the closure that `BT::tick` calls for every `Action` leaf it reaches (the
//! crate's own examples pass state this way).
//!
//! Every tick of the seed's and the enemy's trees finishes (no leaf ever
//! returns `Running`), and a finished `BT` refuses further ticks (`tick`
//! returns `None`) until `reset_bt`, which rebuilds the whole execution
//! state from a clone of the initial `Behavior`. So each decision is one
//! tick plus one reset.
//!
//! The vacuum's navigation runs over several ticks, so its tree is kept
//! while navigation runs and reset only after a tick that finished it. Its
//! reactive fallback is the crate's memoryless `Select` (`.memory(false)`),
//! which re-walks its children from the first on every tick, rebuilding
//! each child's state from a clone of its `Behavior` as it reaches it (so
//! the tree remembers no running child; the route's progress is the
//! robot's `route_left`, as for every implementation). bonsai has no
//! halt: when an earlier child decides, the memoryless `Select` overwrites
//! the running child's state without telling anyone, so the robot's route
//! would never be cancelled. [`VacuumBonsai`] does the halt itself, around
//! the tick (see there).

use bonsai_bt::{
    Action, ActionArgs, BT, Behavior, Event, Failure, Float, Running, Select, Sequence, Status,
    Success, UpdateArgs,
};

use crate::scenarios::game::{Enemy, Move};
use crate::scenarios::seed::{Agent, Decision};
use crate::scenarios::vacuum::{Doing, Robot};

/// The leaves of the seed's tree: three conditions and one action.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Explore {
    /// Succeeds if an unknown area has been detected.
    UnknownAreaDetected,
    /// Succeeds if a teammate is nearby.
    TeammateNearby,
    /// Succeeds if the model's confidence is above the threshold.
    ConfidenceAbove(Float),
    /// Records the decision; always succeeds.
    Decide(Decision),
}

/// The seed's `build_bt`, as a bonsai `Behavior`.
pub fn behavior() -> Behavior<Explore> {
    use Decision::{CollaborativeDetailed, CollaborativeRiskReduction, Patrol, Solo};
    use Explore::{ConfidenceAbove, Decide, TeammateNearby, UnknownAreaDetected};
    Select(vec![
        Sequence(vec![
            Action(UnknownAreaDetected),
            Select(vec![
                Sequence(vec![
                    Action(TeammateNearby),
                    Action(ConfidenceAbove(0.7)),
                    Action(Decide(CollaborativeDetailed)),
                ]),
                Sequence(vec![
                    Action(TeammateNearby),
                    Action(Decide(CollaborativeRiskReduction)),
                ]),
                Action(Decide(Solo)),
            ]),
        ]),
        Action(Decide(Patrol)),
    ])
}

/// Runs one leaf on the agent: what the closure given to `BT::tick` does.
#[inline]
fn run(args: ActionArgs<Event, Explore>, agent: &mut Agent) -> (Status, Float) {
    let ok = match *args.action {
        Explore::UnknownAreaDetected => agent.unknown_area_detected,
        Explore::TeammateNearby => agent.teammate_nearby,
        Explore::ConfidenceAbove(threshold) => agent.model_confidence > threshold,
        Explore::Decide(d) => {
            agent.decide(d);
            true
        }
    };
    // Leaves finish at once: they consume none of the tick's time.
    (if ok { Success } else { Failure }, args.dt)
}

/// The seed's tree as a bonsai `BT`, built once. (No `Debug`: bonsai's
/// `Event` has none.)
#[derive(Clone)]
pub struct SeedBonsai {
    bt: BT<Explore, ()>,
    event: Event,
}

impl SeedBonsai {
    /// Builds the tree.
    pub fn new() -> Self {
        SeedBonsai {
            bt: BT::new(behavior(), ()),
            event: UpdateArgs { dt: 0.0 }.into(),
        }
    }

    /// Ticks the tree once on `agent`, leaving its decision in
    /// `agent.decision`, then resets the finished tree for the next decision.
    #[inline]
    pub fn decide(&mut self, agent: &mut Agent) {
        let (status, _dt) = self
            .bt
            .tick(&self.event, &mut |args, _: &mut ()| run(args, agent))
            .expect("the tree is reset after every finished tick");
        debug_assert_eq!(status, Success);
        if self.bt.is_finished() {
            self.bt.reset_bt();
        }
    }
}

impl Default for SeedBonsai {
    fn default() -> Self {
        Self::new()
    }
}

/// The leaves of the enemy's tree: three conditions and one action.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fight {
    /// Succeeds if health is below the threshold.
    HealthBelow(u32),
    /// Succeeds if the player is visible.
    PlayerVisible,
    /// Succeeds if the player is closer than the distance.
    PlayerCloserThan(f32),
    /// Records the move; always succeeds.
    Act(Move),
}

/// `game::EnemyAi`, as a bonsai `Behavior`.
pub fn enemy_behavior() -> Behavior<Fight> {
    use Fight::{Act, HealthBelow, PlayerCloserThan, PlayerVisible};
    use Move::{Attack, Patrol, Retreat};
    Select(vec![
        // "low health"
        Sequence(vec![Action(HealthBelow(30)), Action(Act(Retreat))]),
        // "player near"
        Sequence(vec![
            Action(PlayerVisible),
            Action(PlayerCloserThan(5.0)),
            Action(Act(Attack)),
        ]),
        Action(Act(Patrol)),
    ])
}

/// Runs one leaf of the enemy's tree on the enemy.
#[inline]
fn run_enemy(args: ActionArgs<Event, Fight>, e: &mut Enemy) -> (Status, Float) {
    let ok = match *args.action {
        Fight::HealthBelow(threshold) => e.health < threshold,
        Fight::PlayerVisible => e.player_visible,
        Fight::PlayerCloserThan(distance) => e.player_distance < distance,
        Fight::Act(m) => {
            e.act(m);
            true
        }
    };
    (if ok { Success } else { Failure }, args.dt)
}

/// The enemy's tree as a bonsai `BT`, built once.
#[derive(Clone)]
pub struct GameBonsai {
    bt: BT<Fight, ()>,
    event: Event,
}

impl GameBonsai {
    /// Builds the tree.
    pub fn new() -> Self {
        GameBonsai {
            bt: BT::new(enemy_behavior(), ()),
            event: UpdateArgs { dt: 0.0 }.into(),
        }
    }

    /// Ticks the tree once on `e`, leaving its move in `e.decision`, then
    /// resets the finished tree for the next decision.
    #[inline]
    pub fn decide(&mut self, e: &mut Enemy) {
        let (status, _dt) = self
            .bt
            .tick(&self.event, &mut |args, _: &mut ()| run_enemy(args, e))
            .expect("the tree is reset after every finished tick");
        debug_assert_eq!(status, Success);
        if self.bt.is_finished() {
            self.bt.reset_bt();
        }
    }
}

impl Default for GameBonsai {
    fn default() -> Self {
        Self::new()
    }
}

/// The leaves of the vacuum's tree: two conditions, two actions that finish
/// at once, and the navigation that runs over several ticks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clean {
    /// Succeeds if the battery is low.
    BatteryLow,
    /// Succeeds if there is dirt.
    Dirt,
    /// Drives to the charger; succeeds.
    Charge,
    /// Vacuums the spot; succeeds.
    Vacuum,
    /// One step of `Robot::navigate`: `Running` until the route is walked.
    Navigate,
}

/// `vacuum::Vacuum`, as a bonsai `Behavior`: the reactive fallback is a
/// memoryless `Select`, which re-checks the conditions from the first child
/// on every tick, also while navigation runs.
pub fn vacuum_behavior() -> Behavior<Clean> {
    use Clean::{BatteryLow, Charge, Dirt, Navigate, Vacuum};
    Select(vec![
        Sequence(vec![Action(BatteryLow), Action(Charge)]),
        Sequence(vec![Action(Dirt), Action(Vacuum)]),
        Action(Navigate),
    ])
    .memory(false)
}

/// The vacuum tree's blackboard: what the caller needs to halt navigation,
/// which bonsai does not do.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Navigation {
    /// Navigation returned `Running` on the last tick.
    pub running: bool,
    /// The tick being run reached the navigation leaf.
    pub ticked: bool,
}

/// Runs one leaf of the vacuum's tree on the robot.
#[inline]
fn run_vacuum(
    args: ActionArgs<Event, Clean>,
    robot: &mut Robot,
    nav: &mut Navigation,
) -> (Status, Float) {
    let ok = match *args.action {
        Clean::BatteryLow => robot.battery_low,
        Clean::Dirt => robot.dirt,
        Clean::Charge => {
            robot.doing = Doing::Charge;
            true
        }
        Clean::Vacuum => {
            robot.doing = Doing::Vacuum;
            true
        }
        Clean::Navigate => {
            nav.ticked = true;
            match robot.navigate() {
                // Running consumes the whole tick.
                bt::Status::Running => return bonsai_bt::RUNNING,
                bt::Status::Success => true,
                bt::Status::Failure | bt::Status::Skipped => false,
            }
        }
    };
    (if ok { Success } else { Failure }, args.dt)
}

/// The vacuum's tree as a bonsai `BT`, built once, its state kept across
/// ticks while navigation runs.
///
/// The halt is done by [`VacuumBonsai::tick`]: the navigation leaf notes in
/// the blackboard that it was reached and whether it is still running; after
/// a tick that did not reach a navigation left running by the previous tick,
/// the navigation was preempted, and the caller runs `robot.cancel()`, what
/// the `bt!` tree's `on_halted` and the boxed tree's `halt` run. The cancel
/// comes after the preempting branch has run, as in the boxed tree; nothing
/// the branch does depends on the route.
#[derive(Clone)]
pub struct VacuumBonsai {
    bt: BT<Clean, Navigation>,
    event: Event,
}

impl VacuumBonsai {
    /// Builds the tree.
    pub fn new() -> Self {
        VacuumBonsai {
            bt: BT::new(vacuum_behavior(), Navigation::default()),
            event: UpdateArgs { dt: 0.0 }.into(),
        }
    }

    /// Ticks the tree once on `robot`, halts a navigation it preempted, and
    /// resets the tree if the tick finished it (charge, vacuum, or the end of
    /// a route); a tree whose navigation runs is kept for the next tick.
    #[inline]
    pub fn tick(&mut self, robot: &mut Robot) {
        let (status, _dt) = self
            .bt
            .tick(&self.event, &mut |args, nav: &mut Navigation| {
                run_vacuum(args, robot, nav)
            })
            .expect("the tree is reset after every finished tick");
        let nav = self.bt.blackboard_mut();
        if nav.running && !nav.ticked {
            robot.cancel();
        }
        // Only navigation ever runs, so the tree runs exactly when it does.
        *nav = Navigation {
            running: status == Running,
            ticked: false,
        };
        if self.bt.is_finished() {
            // The blackboard survives the reset.
            self.bt.reset_bt();
        }
    }
}

impl Default for VacuumBonsai {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::SeedBonsai;
    use crate::peers::check;

    #[test]
    fn decides_as_if_then_on_the_inputs() {
        let mut peer = SeedBonsai::new();
        check::same_as_if_then(&check::inputs(), |a| peer.decide(a));
    }

    #[test]
    fn decides_as_if_then_on_the_grid() {
        let mut peer = SeedBonsai::new();
        // Twice over, so every grid point is also decided by a tree that has
        // already been ticked and reset.
        let grid = check::grid();
        check::same_as_if_then(&grid, |a| peer.decide(a));
        check::same_as_if_then(&grid, |a| peer.decide(a));
    }

    #[test]
    fn every_tick_finishes_and_is_reset() {
        let mut peer = SeedBonsai::new();
        for mut agent in check::grid() {
            peer.decide(&mut agent);
            assert!(!peer.bt.is_finished());
        }
    }

    mod game {
        use super::super::GameBonsai;
        use crate::peers::check;

        #[test]
        fn decides_as_if_then_on_the_inputs() {
            let mut peer = GameBonsai::new();
            check::same_as_game_if_then(&check::game_inputs(), |e| peer.decide(e));
        }

        #[test]
        fn decides_as_if_then_on_the_grid() {
            let mut peer = GameBonsai::new();
            let grid = check::game_grid();
            check::same_as_game_if_then(&grid, |e| peer.decide(e));
            check::same_as_game_if_then(&grid, |e| peer.decide(e));
        }

        #[test]
        fn every_tick_finishes_and_is_reset() {
            let mut peer = GameBonsai::new();
            for mut e in check::game_grid() {
                peer.decide(&mut e);
                assert!(!peer.bt.is_finished());
            }
        }
    }

    mod vacuum {
        use super::super::{Navigation, VacuumBonsai};
        use crate::peers::check;
        use crate::scenarios::vacuum;

        #[test]
        fn ticks_as_the_state_machine_on_the_inputs() {
            let mut peer = VacuumBonsai::new();
            let cancelled = check::same_as_state_machine(&vacuum::inputs(), |r| peer.tick(r));
            assert!(cancelled > 10_000, "preemption is exercised: {cancelled}");
        }

        #[test]
        fn ticks_as_the_state_machine_on_the_script() {
            let mut peer = VacuumBonsai::new();
            let cancelled = check::same_as_state_machine(&check::vacuum_script(), |r| peer.tick(r));
            assert_eq!(cancelled, 3);
        }

        #[test]
        fn navigation_runs_over_eight_ticks() {
            let mut peer = VacuumBonsai::new();
            let mut robot = vacuum::Robot::default();
            for step in 1..=8 {
                peer.tick(&mut robot);
                assert_eq!(robot.route_left, 8 - step);
                let running = step < 8;
                assert_eq!(
                    *peer.bt.blackboard(),
                    Navigation {
                        running,
                        ticked: false
                    }
                );
                // Kept while running; reset after the tick that finished.
                assert!(!peer.bt.is_finished());
            }
        }
    }
}
