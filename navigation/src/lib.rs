//! The control nodes and decorators of the ROS 2 navigation stack (nav2),
//! written as `bt` custom nodes, with the tick-by-tick semantics of nav2's
//! sources (rolling, as its models file `nav2_tree_nodes.xml` describes
//! them: `RoundRobin` has `wrap_around`, `RecoveryNode` no `reset_distance`).
//!
//! Each node's `new` takes its ports in the order and with the types that
//! `btc import` writes for nav2's node models: an `int` is an `i64`, a
//! `double` an `f64`, a `string` a `&str`, a port without a default an
//! `Option`, a port of a message type an accessor of the blackboard
//! ([`Input`], [`Output`]). So a nav2 tree imported with `btc import
//! --models nav2_tree_nodes.xml` compiles over these nodes once its module
//! names them; the nodes that take accessors are generic over the
//! blackboard, and are named through an alias
//! (`type GoalUpdater = bt_navigation::GoalUpdater<Blackboard>;`).
//!
//! ```
//! use bt::{bt, Clock, ManualClock, Status};
//! use bt_navigation::{PipelineSequence, RateController};
//! use core::time::Duration;
//!
//! pub struct Robot {
//!     clock: ManualClock,
//!     plans: u32,
//! }
//!
//! impl Clock for Robot {
//!     fn now(&self) -> Duration {
//!         self.clock.now()
//!     }
//! }
//!
//! bt! {
//!     /// Replans once a second while following the path.
//!     tree Navigate(r: Robot) {
//!         control(PipelineSequence::new()) {
//!             decorator(RateController::new(1.0)) {
//!                 action(r.plans += 1)
//!             }
//!             action(Status::Running)
//!         }
//!     }
//! }
//!
//! let mut tree = Navigate::new();
//! let mut robot = Robot { clock: ManualClock::new(), plans: 0 };
//! for _ in 0..10 {
//!     assert_eq!(tree.tick(&mut robot), Status::Running);
//!     robot.clock.advance_ms(250);
//! }
//! assert_eq!(robot.plans, 3); // at 0 s, 1 s and 2 s
//! ```
//!
//! # Nodes
//!
//! | nav2 node | kind | `new` | reads from the context |
//! |---|---|---|---|
//! | [`RecoveryNode`] | control, 2 children | `(number_of_retries: i64)` | |
//! | [`PipelineSequence`] | control | `()` | |
//! | [`RoundRobin`] | control | `(wrap_around: bool)` | |
//! | [`NonblockingSequence`] | control | `()` | |
//! | [`PersistentSequence`]`<B>` | control | `(current_child_idx: Option<Output<B, i64>>)` | the index |
//! | [`PauseResumeController`] | control, 1 to 4 children | `(pause_service_name: Option<&str>, resume_service_name: Option<&str>)` | [`PauseRequests`] |
//! | [`RateController`] | decorator | `(hz: f64)` | [`bt::Clock`] |
//! | [`DistanceController`] | decorator | `(distance: f64, global_frame: Option<&str>, robot_base_frame: Option<&str>)` | [`RobotPose`] |
//! | [`SpeedController`]`<B>` | decorator | `(min_rate, max_rate, min_speed, max_speed: f64, goal: Option<Input<B, PoseStamped>>, goals: Option<Input<B, Goals>>)` | [`Odometry`], [`bt::Clock`] |
//! | [`GoalUpdater`]`<B>` | decorator | `(input_goal: Option<Input<B, PoseStamped>>, input_goals: Option<Input<B, Goals>>, output_goal: Option<Output<B, PoseStamped>>, output_goals: Option<Output<B, Goals>>)` | [`GoalUpdates`] |
//! | [`GoalUpdatedController`]`<B>` | decorator | `(goal: Option<Input<B, PoseStamped>>, goals: Option<Input<B, Goals>>)` | the goals |
//! | [`PathLongerOnApproach`]`<B>` | decorator | `(path: Option<Input<B, Path>>, prox_len: f64, length_factor: f64)` | the path |
//! | [`SingleTrigger`] | decorator | `()` | |
//!
//! Each node's documentation says what it does tick by tick.
//!
//! # The environment
//!
//! What nav2 reads from TF, topics and services, a context provides by
//! implementing a small trait ([`mod@env`]): [`RobotPose`] (TF),
//! [`Odometry`] (the odometry smoother), [`GoalUpdates`] (the goal update
//! topics), [`PauseRequests`] (the pause and resume services, which a
//! context answers through [`PauseReply`]). Time is [`bt::Clock`].
//!
//! # Activations
//!
//! nav2's nodes tell a fresh start from a continuation by BehaviorTree.CPP's
//! stored status (`isStatusActive(status())`); these nodes do that work in
//! `on_start`, which the tree calls when the node starts an activation
//! (semantics CUSTOM-5). As in BehaviorTree.CPP, a node that completed
//! under a built-in parent starts a new activation when next ticked, and
//! one under these controls stays in its activation until the control
//! resets it: a [`RateController`] in a [`PipelineSequence`] keeps its
//! timer, a [`SingleTrigger`] there stays fired.
//!
//! # What differs from nav2
//!
//! - **Exceptions.** A Rust node cannot throw; where nav2 throws, the node
//!   returns FAILURE on every tick instead, ticking nothing: a
//!   [`RecoveryNode`] without exactly 2 children, a
//!   [`PauseResumeController`] with more than 4 (the DSL already rejects
//!   controls without children and decorators without exactly one), a
//!   [`SpeedController`] with a rate of 0 or less. A child returning
//!   SKIPPED to a [`NonblockingSequence`] (nav2 throws) fails it. nav2's
//!   checks for a child returning IDLE have no counterpart: `bt::Status`
//!   has no idle.
//! - **Undefined behaviour.** A [`PersistentSequence`] without its port, or
//!   with a negative index, fails (nav2 reads an uninitialised or out of
//!   bounds index).
//! - **A running child left running.** nav2's [`PathLongerOnApproach`]
//!   returns SUCCESS without halting a child that still runs when its
//!   condition turns false; the `bt` runtime halts the running children of
//!   a custom node that completes (CUSTOM-2), so the child is halted.
//! - **SKIPPED.** BehaviorTree.CPP does not store SKIPPED, so a nav2
//!   decorator that marked itself running before its child was skipped
//!   stays in its activation whatever its parent; here that holds under a
//!   custom parent, and under a built-in parent the next tick starts a new
//!   activation.
//! - **Ports are values.** The scalar ports are given once to `new`, so the
//!   ports nav2 re-reads every tick (`number_of_retries`, `prox_len`,
//!   `length_factor`, `wrap_around`) or every activation (`hz`) cannot
//!   change while the tree runs.
//! - **Unset ports.** Where nav2 falls back to the blackboard key of the
//!   same name (`goal` and `goals` of [`SpeedController`] and
//!   [`GoalUpdatedController`]), an unset port is a goal that never
//!   changes; an unset input of [`GoalUpdater`] reads as a default message;
//!   an unset `path` makes [`PathLongerOnApproach`] succeed at once (as
//!   the newest nav2 does). Unset or empty frames are the BT navigator's
//!   defaults, `map` and `base_link`; TF's `transform_tolerance` is the
//!   context's business. Unset service names are empty (ROS rejects them
//!   when nav2 builds the node).
//! - **Clocks.** nav2's [`RateController`] reads a steady clock and its
//!   [`SpeedController`] the ROS clock (sim time); both read the context's
//!   [`bt::Clock`] here.
//! - **Service calls.** nav2 rejects a pause or resume call made before the
//!   node was ever ticked; calls are served only inside a tick here, where
//!   nav2's node is already running, so that rejection cannot happen.
//! - **Logging.** nav2's warnings (an unstamped goal update, a failed TF
//!   lookup) are not reproduced.
//! - **Later nav2.** `RecoveryNode`'s `reset_distance` and the nodes that
//!   are not in the models file are not implemented.
//!
//! nav2's own quirks are kept, each documented on its node: a
//! [`RoundRobin`] without `wrap_around` fails when its last child
//! succeeds; a skipped recovery of a [`RecoveryNode`] keeps its retry
//! count; a [`DistanceController`] whose first pose lookup failed goes on
//! with its old reference if ticked again without a reset.
//!
//! The tick path does not allocate, except where a goal list or a path is
//! copied ([`SpeedController`], [`GoalUpdater`], [`GoalUpdatedController`],
//! [`PathLongerOnApproach`]): the copy reuses the destination's buffer, so
//! it allocates only when the list is longer than any before.

mod controls;
mod decorators;
pub mod env;
pub mod msgs;

pub use controls::{
    NonblockingSequence, PauseResumeController, PersistentSequence, PipelineSequence, RecoveryNode,
    RoundRobin,
};
pub use decorators::{
    DistanceController, GoalUpdatedController, GoalUpdater, PathLongerOnApproach, RateController,
    SingleTrigger, SpeedController,
};
pub use env::{GoalUpdates, Odometry, PauseCall, PauseReply, PauseRequests, RobotPose};
pub use msgs::{Goals, Path, PoseStamped, TrackingFeedback};

/// Where a node reads a port given a blackboard key: a field of the context `B`.
pub type Input<B, T> = fn(&B) -> &T;

/// Where a node writes a port given a blackboard key: a field of the context `B`.
pub type Output<B, T> = fn(&mut B) -> &mut T;
