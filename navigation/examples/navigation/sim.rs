//! A robot on a line, simulated just enough to drive nav2's tree: a planner
//! that can be made to fail, a controller that moves the robot along the
//! path and can be blocked, recoveries that log what they do, and the time
//! on a `bt::ManualClock`.

use bt::{Clock, ManualClock, Status};
use core::time::Duration;

/// The simulated robot: the tree's context.
#[derive(Default)]
pub struct Robot {
    /// The time, moved by whoever ticks the tree.
    pub clock: ManualClock,
    /// Where the robot is (m).
    pub position: f64,
    /// Where it is going (m).
    pub goal: f64,
    /// Whether a new goal arrived (nav2's `GoalUpdated`).
    pub goal_changed: bool,
    /// How far the controller drives in one tick (m).
    pub step: f64,
    /// The planned path's end, once planned.
    pub path: Option<f64>,
    /// Plans the planner refuses before it succeeds again.
    pub planner_failures: u32,
    /// Ticks the controller is blocked for (it fails).
    pub blocked: u32,
    /// Every call of the planner, controller and recoveries, in order.
    pub log: Vec<String>,
}

impl Clock for Robot {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

impl Robot {
    /// A robot at 0 with a goal at `goal` metres, driving `step` a tick.
    pub fn new(goal: f64, step: f64) -> Self {
        Robot {
            goal,
            step,
            ..Robot::default()
        }
    }

    /// `ComputePathToPose`: fails while `planner_failures` lasts.
    pub fn compute_path(&mut self) -> Status {
        self.log
            .push(format!("plan at {:.1}s", self.clock.now().as_secs_f64()));
        if self.planner_failures > 0 {
            self.planner_failures -= 1;
            self.path = None;
            return Status::Failure;
        }
        self.path = Some(self.goal);
        Status::Success
    }

    /// `FollowPath`: drives toward the path's end; running until there,
    /// failing while blocked or without a path.
    pub fn follow_path(&mut self) -> Status {
        let Some(end) = self.path else {
            return Status::Failure;
        };
        if self.blocked > 0 {
            self.blocked -= 1;
            self.log.push("blocked".into());
            return Status::Failure;
        }
        let left = end - self.position;
        if left.abs() <= 1e-9 {
            return Status::Success;
        }
        self.position += left.clamp(-self.step, self.step);
        if (end - self.position).abs() <= 1e-9 {
            Status::Success
        } else {
            Status::Running
        }
    }

    /// A recovery (clearing a costmap, spinning, waiting, backing up):
    /// logged, and successful.
    pub fn recover(&mut self, what: &str) -> Status {
        self.log.push(what.to_owned());
        Status::Success
    }

    /// nav2's `GoalUpdated` condition.
    pub fn goal_updated(&self) -> bool {
        self.goal_changed
    }
}
