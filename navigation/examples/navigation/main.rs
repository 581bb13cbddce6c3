//! nav2's NavigateToPoseWReplanningAndRecovery, written in the DSL over
//! this crate's nav2 nodes, driving a simulated robot to its goal while its
//! planner fails once and an obstacle blocks it for a while:
//! `cargo run -p bt_navigation --example navigation`.

mod sim;

use bt::Clock;
use bt_navigation::{PipelineSequence, RateController, RecoveryNode, RoundRobin};
use sim::Robot;

bt::bt_file!("trees/navigate.bt");

fn main() {
    let mut robot = Robot::new(10.0, 0.5);
    robot.planner_failures = 1;
    robot.blocked = 3;
    let mut tree = Navigate::new();
    for tick in 1..=200 {
        robot.clock.advance_ms(100);
        let status = tree.tick(&mut robot);
        for line in robot.log.drain(..) {
            println!("{:5.1}s  {line}", robot.clock.now().as_secs_f64());
        }
        if status != bt::Status::Running {
            println!(
                "tick {tick}: {status:?} at {:.1} m (goal {:.1} m)",
                robot.position, robot.goal
            );
            return;
        }
    }
    println!("still running after 200 ticks, at {:.1} m", robot.position);
}
