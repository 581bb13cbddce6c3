//! The ROS messages nav2's ports carry, reduced to what the nodes and a
//! simulation need: planar poses with a time stamp, paths and goal lists.

/// `geometry_msgs::msg::PoseStamped`, in the plane: a position (m), a
/// heading (rad) and the time it was stamped at (s; 0 when unstamped).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PoseStamped {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Heading (rad).
    pub theta: f64,
    /// The header's stamp (s); 0 means none, as ROS's zero time.
    pub stamp: f64,
}

impl PoseStamped {
    /// An unstamped pose at `(x, y)`.
    pub const fn at(x: f64, y: f64) -> Self {
        PoseStamped {
            x,
            y,
            theta: 0.0,
            stamp: 0.0,
        }
    }

    /// The planar distance to `other` (m).
    pub fn distance(&self, other: &PoseStamped) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }
}

/// `nav_msgs::msg::Path`: poses from the start to the goal.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Path {
    /// The poses, in order.
    pub poses: Vec<PoseStamped>,
}

impl Path {
    /// The sum of the distances between consecutive poses (m).
    pub fn length(&self) -> f64 {
        self.poses.windows(2).map(|w| w[0].distance(&w[1])).sum()
    }
}

/// `nav_msgs::msg::Goals`: the goals of a navigation through poses, with
/// the stamp of its header (s).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Goals {
    /// The goals, in order.
    pub goals: Vec<PoseStamped>,
    /// The header's stamp (s).
    pub stamp: f64,
}

/// `nav2_msgs::msg::TrackingFeedback`: how well the controller follows the path.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackingFeedback {
    /// The distance from the path (m).
    pub cross_track_error: f64,
    /// What is left of the path (m).
    pub remaining_path_length: f64,
}
