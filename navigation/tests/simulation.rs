//! The navigation tree of `trees/navigate.bt` (nav2's
//! NavigateToPoseWReplanningAndRecovery, written in the DSL) over this
//! crate's nodes and the example's simulated robot: the goal reached, a
//! planner failure answered by the planner's recovery, `RoundRobin` cycling
//! the general recoveries on successive failures, `RateController` ticking
//! the planner at its rate on the robot's `ManualClock`.

#[path = "../examples/navigation/sim.rs"]
mod sim;

use bt::Status::{Failure as F, Running as R, Success as S};
use bt_navigation::{PipelineSequence, RateController, RecoveryNode, RoundRobin};
use sim::Robot;

bt::bt_file!("trees/navigate.bt");

/// Ticks every 100 ms until the tree completes, at most `limit` ticks.
fn drive(tree: &mut Navigate, robot: &mut Robot, limit: usize) -> (bt::Status, usize) {
    for i in 1..=limit {
        robot.clock.advance_ms(100);
        let s = tree.tick(robot);
        if s != R {
            return (s, i);
        }
    }
    (R, limit)
}

/// The navigation's general recoveries the robot ran, in order: the log
/// without plans, blocked follows and the controller's own recovery.
fn general_recoveries(robot: &Robot) -> Vec<&str> {
    robot
        .log
        .iter()
        .map(String::as_str)
        .filter(|l| !l.starts_with("plan") && *l != "blocked" && *l != "clear local costmap")
        .collect()
}

fn plans(robot: &Robot) -> Vec<&str> {
    robot
        .log
        .iter()
        .filter(|l| l.starts_with("plan at"))
        .map(String::as_str)
        .collect()
}

// The goal reached: 5 m at 0.5 m a tick is 10 ticks; RateController(1 Hz)
// plans on the first tick and again once a second while the robot drives.
#[test]
fn reaches_the_goal_replanning_once_a_second() {
    let (mut tree, mut robot) = (Navigate::new(), Robot::new(5.0, 0.5));
    assert_eq!(drive(&mut tree, &mut robot, 100), (S, 10));
    assert_eq!(robot.position, 5.0);
    assert_eq!(plans(&robot), ["plan at 0.1s"]);

    let (mut tree, mut robot) = (Navigate::new(), Robot::new(12.0, 0.5));
    assert_eq!(drive(&mut tree, &mut robot, 100), (S, 24));
    assert_eq!(
        plans(&robot),
        ["plan at 0.1s", "plan at 1.1s", "plan at 2.1s"]
    );
    // No recovery ran.
    assert_eq!(robot.log.len(), 3, "{:?}", robot.log);
}

// A planner failure: the planner's RecoveryNode clears the global costmap
// and plans again within the same tick, so the robot loses no time.
#[test]
fn a_planner_failure_is_answered_by_its_recovery() {
    let (mut tree, mut robot) = (Navigate::new(), Robot::new(2.0, 0.5));
    robot.planner_failures = 1;
    assert_eq!(drive(&mut tree, &mut robot, 100), (S, 4));
    assert_eq!(
        robot.log,
        ["plan at 0.1s", "clear global costmap", "plan at 0.1s"]
    );
}

// The controller blocked: its own recovery (clear the local costmap) does
// not help, so the navigation's recovery runs RoundRobin, which gives each
// successive failure the next recovery, until the way is clear.
#[test]
fn round_robin_cycles_the_recoveries_on_successive_failures() {
    let (mut tree, mut robot) = (Navigate::new(), Robot::new(1.0, 0.5));
    robot.blocked = 6;
    assert_eq!(drive(&mut tree, &mut robot, 100), (S, 2));
    let recoveries = general_recoveries(&robot);
    // Six blocked follows: two per round (the follow and its retry), so
    // three rounds of the navigation's recovery, each the next one.
    assert_eq!(recoveries, ["clear both costmaps", "spin", "wait"]);
}

// Blocked for good: the navigation's RecoveryNode gives up after its six
// retries, each a different recovery, wrapping around the four.
#[test]
fn the_navigation_fails_once_its_retries_are_spent() {
    let (mut tree, mut robot) = (Navigate::new(), Robot::new(1.0, 0.5));
    robot.blocked = u32::MAX;
    assert_eq!(drive(&mut tree, &mut robot, 100), (F, 1));
    let recoveries = general_recoveries(&robot);
    assert_eq!(
        recoveries,
        [
            "clear both costmaps",
            "spin",
            "wait",
            "back up",
            "clear both costmaps",
            "spin"
        ]
    );
}
