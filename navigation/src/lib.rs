//! The control nodes and decorators of the ROS 2 navigation stack (nav2),
//! written as `bt` custom nodes, with the semantics nav2 documents for each.
//!
//! Each node's `new` takes its ports in the order and with the types that
//! `btc import` writes for nav2's node models (`nav2_tree_nodes.xml`): an
//! `int` is an `i64`, a `double` an `f64`, a `string` a `&str`, a port
//! without a default an `Option`, a port of a message type an accessor of
//! the blackboard ([`Input`], [`Output`]). So a nav2 tree imported with
//! `btc import --models nav2_tree_nodes.xml` compiles over these nodes once
//! its module names them (`type GoalUpdater = bt_navigation::GoalUpdater<Blackboard>;`
//! for the generic ones).

pub mod msgs;

pub use msgs::{Goals, Path, PoseStamped, TrackingFeedback};

/// Where a node reads a port given a blackboard key: a field of the context `B`.
pub type Input<B, T> = fn(&B) -> &T;

/// Where a node writes a port given a blackboard key: a field of the context `B`.
pub type Output<B, T> = fn(&mut B) -> &mut T;
