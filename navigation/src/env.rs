//! What the nodes read from the robot and the ROS graph around it. nav2
//! gets these from TF, topics and services on the BT navigator's node; a
//! `bt` tree gets them from its context, which implements the traits its
//! nodes need. Time comes from [`bt::Clock`].

use crate::msgs::{Goals, PoseStamped};

/// The robot's pose, nav2's TF lookup (`nav2_util::getCurrentPose` of
/// `robot_base_frame` in `global_frame`, within the navigator's
/// `transform_tolerance`). Read by [`DistanceController`](crate::DistanceController).
pub trait RobotPose {
    /// The pose of `robot_base_frame` in `global_frame` now, or `None` when
    /// the transform is not available (nav2's lookup fails).
    fn robot_pose(&mut self, global_frame: &str, robot_base_frame: &str) -> Option<PoseStamped>;
}

/// The robot's smoothed odometry, nav2's `OdomSmoother` (shared on the
/// blackboard as `odom_smoother` by the BT navigator, fed by `odom_topic`).
/// Read by [`SpeedController`](crate::SpeedController).
pub trait Odometry {
    /// The smoothed linear speed (m/s): `hypot(twist.linear.x, twist.linear.y)`.
    fn speed(&self) -> f64;
}

/// [`GoalUpdater`](crate::GoalUpdater)'s two subscriptions, on the topics of
/// the navigator's parameters `goal_updater_topic` (default `goal_update`,
/// `geometry_msgs/PoseStamped`) and `goals_updater_topic` (default
/// `goals_update`, `nav_msgs/Goals`). nav2 keeps only the latest message of
/// each, so a context keeps only the latest one too.
pub trait GoalUpdates {
    /// The latest goal published since the last call, if any.
    fn take_goal_update(&mut self) -> Option<PoseStamped>;

    /// The latest goal list published since the last call, if any.
    fn take_goals_update(&mut self) -> Option<Goals>;
}

/// A call to one of a [`PauseResumeController`](crate::PauseResumeController)'s
/// two `std_srvs/Trigger` services.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PauseCall {
    /// A call to the pause service.
    Pause,
    /// A call to the resume service.
    Resume,
}

/// A [`PauseResumeController`](crate::PauseResumeController)'s answer to a
/// call, the `Trigger` response (`success` and `message`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PauseReply {
    /// The request was accepted (`success = true`).
    Accepted,
    /// A pause while already paused (`success = false`).
    AlreadyPaused,
    /// A resume while not paused (`success = false`).
    NotPaused,
}

impl PauseReply {
    /// The response's `success` field.
    pub const fn success(self) -> bool {
        matches!(self, PauseReply::Accepted)
    }

    /// The response's `message` field.
    pub const fn message(self) -> &'static str {
        match self {
            PauseReply::Accepted => "",
            PauseReply::AlreadyPaused => "PauseResumeController is already in state PAUSED",
            PauseReply::NotPaused => "PauseResumeController is not in state PAUSED",
        }
    }
}

/// The pause and resume services of a
/// [`PauseResumeController`](crate::PauseResumeController). nav2 serves them
/// on a callback group it spins only inside the node's tick, so calls wait
/// until the node is ticked and are then served in the order they arrived.
pub trait PauseRequests {
    /// Takes the oldest pending call to the service `pause_service` or
    /// `resume_service` off the queue, if any.
    fn next_pause_request(
        &mut self,
        pause_service: &str,
        resume_service: &str,
    ) -> Option<PauseCall>;

    /// The node's answer to the call just taken, which came on `service`.
    fn reply_pause_request(&mut self, service: &str, call: PauseCall, reply: PauseReply);
}
