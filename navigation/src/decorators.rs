//! nav2's decorators (`nav2_behavior_tree/plugins/decorator`).

use crate::env::{GoalUpdates, Odometry, RobotPose};
use crate::msgs::{Goals, Path, PoseStamped};
use crate::{Input, Output};
use bt::{Child, Clock, Decorator, Status};
use core::time::Duration;

/// Seconds from `start` to now; zero if the clock went backwards.
fn elapsed<C: Clock + ?Sized>(ctx: &C, start: Duration) -> f64 {
    ctx.now().saturating_sub(start).as_secs_f64()
}

/// nav2's `RateController`: ticks its child at most `hz` times a second,
/// counting from the child's last SUCCESS.
///
/// - An activation starts the timer, and its first tick ticks the child;
/// - a running child is ticked on every tick until it completes;
/// - otherwise the child is ticked once `1/hz` s have elapsed since the
///   activation or the child's last SUCCESS, and the node returns RUNNING
///   (not the child's last status) while it waits, so that inside a
///   [`PipelineSequence`](crate::PipelineSequence) it does not block the
///   children after it;
/// - the child's status is returned as it is; only SUCCESS restarts the
///   timer, so after a FAILURE a node ticked again without a reset ticks
///   its child as soon as the period has elapsed;
/// - a halt or a reset by the parent ends the activation: the next tick
///   starts the timer again.
///
/// nav2 reads the time from a steady clock, not ROS time; here it is the
/// context's [`Clock`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateController {
    period: f64,
    start: Duration,
    first_time: bool,
}

impl RateController {
    /// The node; `hz` is nav2's port (default 10.0).
    pub const fn new(hz: f64) -> Self {
        RateController {
            period: 1.0 / hz,
            start: Duration::ZERO,
            first_time: true,
        }
    }
}

impl<C: Clock + ?Sized> Decorator<C> for RateController {
    fn on_start(&mut self, ctx: &mut C) {
        self.start = ctx.now();
        self.first_time = true;
    }

    fn tick<K: Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status {
        if self.first_time || child.is_running() || elapsed(ctx, self.start) >= self.period {
            self.first_time = false;
            let status = child.tick(ctx);
            if status == Status::Success {
                self.start = ctx.now();
            }
            return status;
        }
        Status::Running
    }
}

/// The frame a port names, or the BT navigator's parameter default when the
/// port is unset or empty (nav2's `deconflictPortAndParamFrame`).
fn frame(port: Option<&str>, default: &str) -> String {
    match port {
        Some(name) if !name.is_empty() => name.to_owned(),
        _ => default.to_owned(),
    }
}

/// nav2's `DistanceController`: ticks its child again each time the robot
/// has travelled `distance` metres (in the plane) since the child's last
/// SUCCESS.
///
/// - An activation looks the robot's pose up as the reference; if that
///   fails, the tick returns FAILURE (and, as in nav2, a parent that ticks
///   the node again without resetting it goes on with the old reference);
/// - each tick looks the pose up again, and returns FAILURE if it fails;
/// - the child is ticked on the first tick, while it runs, and once the
///   robot is `distance` or more from the reference; its status is
///   returned, and its SUCCESS takes a new reference pose (FAILURE if that
///   lookup fails);
/// - otherwise the node returns RUNNING.
///
/// The frames default to the BT navigator's `map` and `base_link` when the
/// ports are unset or empty; the poses come from [`RobotPose`].
#[derive(Clone, Debug, PartialEq)]
pub struct DistanceController {
    distance: f64,
    global_frame: String,
    robot_base_frame: String,
    start_pose: PoseStamped,
    first_time: bool,
    start_lookup_failed: bool,
}

impl DistanceController {
    /// The node; `distance` (m, default 1.0), `global_frame` and
    /// `robot_base_frame` are nav2's ports.
    pub fn new(distance: f64, global_frame: Option<&str>, robot_base_frame: Option<&str>) -> Self {
        DistanceController {
            distance,
            global_frame: frame(global_frame, "map"),
            robot_base_frame: frame(robot_base_frame, "base_link"),
            start_pose: PoseStamped::default(),
            first_time: false,
            start_lookup_failed: false,
        }
    }

    fn robot_pose<C: RobotPose + ?Sized>(&self, ctx: &mut C) -> Option<PoseStamped> {
        ctx.robot_pose(&self.global_frame, &self.robot_base_frame)
    }
}

impl<C: RobotPose + ?Sized> Decorator<C> for DistanceController {
    fn on_start(&mut self, ctx: &mut C) {
        // nav2 returns FAILURE before setting `first_time_` when the lookup
        // fails, so the flag is left as it was too.
        match self.robot_pose(ctx) {
            Some(pose) => {
                self.start_pose = pose;
                self.first_time = true;
            }
            None => self.start_lookup_failed = true,
        }
    }

    fn tick<K: Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status {
        if self.start_lookup_failed {
            self.start_lookup_failed = false;
            return Status::Failure;
        }
        let Some(current) = self.robot_pose(ctx) else {
            return Status::Failure;
        };
        let travelled = self.start_pose.distance(&current);
        if self.first_time || child.is_running() || travelled >= self.distance {
            self.first_time = false;
            return match child.tick(ctx) {
                Status::Success => match self.robot_pose(ctx) {
                    Some(pose) => {
                        self.start_pose = pose;
                        Status::Success
                    }
                    None => Status::Failure,
                },
                other => other,
            };
        }
        Status::Running
    }
}

/// Reads a goal port: the pose, or the default (unstamped, at the origin)
/// when the port is unset.
fn read_goal<B: ?Sized>(port: Option<Input<B, PoseStamped>>, ctx: &B) -> PoseStamped {
    port.map_or_else(PoseStamped::default, |read| *read(ctx))
}

/// Copies `from` into `to`, reusing `to`'s buffer so that the copy
/// allocates only when `from` holds more goals than `to` ever has.
fn copy_goals(to: &mut Goals, from: &Goals) {
    to.goals.clone_from(&from.goals);
    to.stamp = from.stamp;
}

/// Sets `to` to an empty goal list with no stamp, keeping its buffer.
fn clear_goals(to: &mut Goals) {
    to.goals.clear();
    to.stamp = 0.0;
}

/// The goal and goal list a node watches, and whether they changed since
/// it last looked (nav2's `goal_` and `goals_` snapshots, compared as whole
/// messages, stamps included).
struct Watched<B: ?Sized> {
    goal_port: Option<Input<B, PoseStamped>>,
    goals_port: Option<Input<B, Goals>>,
    goal: PoseStamped,
    goals: Goals,
}

impl<B: ?Sized> Clone for Watched<B> {
    fn clone(&self) -> Self {
        Watched {
            goal_port: self.goal_port,
            goals_port: self.goals_port,
            goal: self.goal,
            goals: self.goals.clone(),
        }
    }
}

impl<B: ?Sized> Watched<B> {
    fn new(goal: Option<Input<B, PoseStamped>>, goals: Option<Input<B, Goals>>) -> Self {
        Watched {
            goal_port: goal,
            goals_port: goals,
            goal: PoseStamped::default(),
            goals: Goals::default(),
        }
    }

    /// Takes the current goal(s) as the snapshot.
    fn snapshot(&mut self, ctx: &B) {
        self.goal = read_goal(self.goal_port, ctx);
        match self.goals_port {
            Some(read) => copy_goals(&mut self.goals, read(ctx)),
            None => clear_goals(&mut self.goals),
        }
    }

    /// Whether the goal(s) differ from the snapshot; if so, the snapshot
    /// is updated.
    fn changed(&mut self, ctx: &B) -> bool {
        let goal_changed = read_goal(self.goal_port, ctx) != self.goal;
        let goals_changed = self.goals_port.is_some_and(|read| *read(ctx) != self.goals);
        if goal_changed || goals_changed {
            self.snapshot(ctx);
        }
        goal_changed || goals_changed
    }
}

/// nav2's `SpeedController`: ticks its child at a rate that grows with the
/// robot's speed, from `min_rate` at `min_speed` or slower to `max_rate` at
/// `max_speed` or faster (linearly in between).
///
/// - An activation, and any change of the `goal` or `goals` (whole
///   messages, stamps included), restarts the timer with the period
///   `1/max_rate` and ticks the child at once;
/// - a running child is ticked on every tick;
/// - otherwise the child is ticked once the period has elapsed since the
///   timer started, which restarts the timer and computes the next period
///   from the speed ([`Odometry`]); the timer does not restart on the
///   child's SUCCESS (unlike [`RateController`]);
/// - the child's status is returned as it is; the node returns RUNNING
///   while it waits.
///
/// The rate is clamped as nav2's `std::max(std::min(rate, max_rate),
/// min_rate)` does, NaN included (with `max_speed == min_speed`, nav2 does
/// not guard the division either). nav2 throws when built with a rate of
/// 0 or less; this node returns FAILURE on every tick instead. An unset
/// `goal` or `goals` port counts as a goal that never changes (nav2 falls
/// back to the blackboard keys `goal` and `goals`).
pub struct SpeedController<B: ?Sized> {
    min_rate: f64,
    max_rate: f64,
    min_speed: f64,
    d_rate: f64,
    d_speed: f64,
    watched: Watched<B>,
    period: f64,
    start: Duration,
    first_tick: bool,
}

impl<B: ?Sized> Clone for SpeedController<B> {
    fn clone(&self) -> Self {
        SpeedController {
            watched: self.watched.clone(),
            ..*self
        }
    }
}

impl<B: ?Sized> SpeedController<B> {
    /// The node, from nav2's ports: the rates (Hz; defaults 0.1 and 1.0),
    /// the speeds (m/s; defaults 0.0 and 0.5), and the goal(s) whose change
    /// forces a tick.
    pub fn new(
        min_rate: f64,
        max_rate: f64,
        min_speed: f64,
        max_speed: f64,
        goal: Option<Input<B, PoseStamped>>,
        goals: Option<Input<B, Goals>>,
    ) -> Self {
        SpeedController {
            min_rate,
            max_rate,
            min_speed,
            d_rate: max_rate - min_rate,
            d_speed: max_speed - min_speed,
            watched: Watched::new(goal, goals),
            period: 1.0 / max_rate,
            start: Duration::ZERO,
            first_tick: true,
        }
    }

    /// nav2's `updatePeriod`.
    fn update_period(&mut self, speed: f64) {
        let rate = (speed - self.min_speed) / self.d_speed * self.d_rate + self.min_rate;
        // `std::min` then `std::max`, whose comparisons keep a NaN.
        let rate = if self.max_rate < rate {
            self.max_rate
        } else {
            rate
        };
        let rate = if rate < self.min_rate {
            self.min_rate
        } else {
            rate
        };
        self.period = 1.0 / rate;
    }

    fn restart<C: Clock + ?Sized>(&mut self, ctx: &C) {
        self.period = 1.0 / self.max_rate;
        self.start = ctx.now();
        self.first_tick = true;
    }
}

impl<B: Odometry + Clock + ?Sized> Decorator<B> for SpeedController<B> {
    fn on_start(&mut self, ctx: &mut B) {
        self.watched.snapshot(ctx);
        self.restart(ctx);
    }

    fn tick<K: Child<B>>(&mut self, ctx: &mut B, child: &mut K) -> Status {
        if self.min_rate <= 0.0 || self.max_rate <= 0.0 {
            return Status::Failure;
        }
        if self.watched.changed(ctx) {
            self.restart(ctx);
        }
        let elapsed = elapsed(ctx, self.start);
        if self.first_tick || child.is_running() || elapsed >= self.period {
            self.first_tick = false;
            if elapsed >= self.period {
                self.update_period(ctx.speed());
                self.start = ctx.now();
            }
            return child.tick(ctx);
        }
        Status::Running
    }
}

/// nav2's `GoalUpdater`: before each tick of its child, writes to
/// `output_goal` (`output_goals`) the latest goal (goal list) published on
/// its topic ([`GoalUpdates`]) if that is not older than `input_goal`
/// (`input_goals`), and the input otherwise.
///
/// - A received goal with no stamp (0), or a received goal list that is
///   empty or has no stamp, is ignored: the input is written;
/// - a received goal stamped at or after the input's replaces it, one
///   stamped before does not;
/// - the latest message received is kept for good (not even a halt drops
///   it), so it goes on overriding the input while it is not older;
/// - the node returns its child's status.
///
/// An unset input port reads as a default message (no stamp: any stamped
/// update replaces it); an unset output port is not written. Copying a goal
/// list reuses the destination's buffer, so it allocates only when the
/// list is longer than any before.
pub struct GoalUpdater<B: ?Sized> {
    input_goal: Option<Input<B, PoseStamped>>,
    input_goals: Option<Input<B, Goals>>,
    output_goal: Option<Output<B, PoseStamped>>,
    output_goals: Option<Output<B, Goals>>,
    last_goal_received: Option<PoseStamped>,
    last_goals_received: Option<Goals>,
    /// `input_goals`, read before the output is written (the same
    /// blackboard cannot be read and written at once).
    goals: Goals,
}

impl<B: ?Sized> Clone for GoalUpdater<B> {
    fn clone(&self) -> Self {
        GoalUpdater {
            last_goals_received: self.last_goals_received.clone(),
            goals: self.goals.clone(),
            ..*self
        }
    }
}

impl<B: ?Sized> GoalUpdater<B> {
    /// The node, from nav2's ports: the goal and goal list it reads, and
    /// where it writes the updated ones.
    pub fn new(
        input_goal: Option<Input<B, PoseStamped>>,
        input_goals: Option<Input<B, Goals>>,
        output_goal: Option<Output<B, PoseStamped>>,
        output_goals: Option<Output<B, Goals>>,
    ) -> Self {
        GoalUpdater {
            input_goal,
            input_goals,
            output_goal,
            output_goals,
            last_goal_received: None,
            last_goals_received: None,
            goals: Goals::default(),
        }
    }
}

impl<B: GoalUpdates + ?Sized> Decorator<B> for GoalUpdater<B> {
    fn tick<K: Child<B>>(&mut self, ctx: &mut B, child: &mut K) -> Status {
        let goal = read_goal(self.input_goal, ctx);
        match self.input_goals {
            Some(read) => copy_goals(&mut self.goals, read(ctx)),
            None => clear_goals(&mut self.goals),
        }
        if let Some(update) = ctx.take_goal_update() {
            self.last_goal_received = Some(update);
        }
        if let Some(update) = ctx.take_goals_update() {
            self.last_goals_received = Some(update);
        }
        if let Some(write) = self.output_goal {
            *write(ctx) = match self.last_goal_received {
                Some(received) if received.stamp != 0.0 && received.stamp >= goal.stamp => received,
                _ => goal,
            };
        }
        if let Some(write) = self.output_goals {
            let chosen = match &self.last_goals_received {
                Some(received)
                    if !received.goals.is_empty()
                        && received.stamp != 0.0
                        && received.stamp >= self.goals.stamp =>
                {
                    received
                }
                _ => &self.goals,
            };
            copy_goals(write(ctx), chosen);
        }
        child.tick(ctx)
    }
}

/// nav2's `GoalUpdatedController`: ticks its child when an activation
/// starts, while the child runs, and whenever the `goal` or `goals` change
/// (whole messages, stamps included); otherwise it returns RUNNING, so that
/// inside a [`PipelineSequence`](crate::PipelineSequence) it does not block
/// the children after it. The child's status is returned as it is.
///
/// An unset port counts as a goal that never changes (nav2 falls back to
/// the blackboard keys `goal` and `goals`).
pub struct GoalUpdatedController<B: ?Sized> {
    watched: Watched<B>,
    goal_was_updated: bool,
}

impl<B: ?Sized> Clone for GoalUpdatedController<B> {
    fn clone(&self) -> Self {
        GoalUpdatedController {
            watched: self.watched.clone(),
            goal_was_updated: self.goal_was_updated,
        }
    }
}

impl<B: ?Sized> GoalUpdatedController<B> {
    /// The node; `goal` and `goals` are nav2's ports, what it watches.
    pub fn new(goal: Option<Input<B, PoseStamped>>, goals: Option<Input<B, Goals>>) -> Self {
        GoalUpdatedController {
            watched: Watched::new(goal, goals),
            goal_was_updated: false,
        }
    }
}

impl<B: ?Sized> Decorator<B> for GoalUpdatedController<B> {
    fn on_start(&mut self, ctx: &mut B) {
        self.watched.snapshot(ctx);
        self.goal_was_updated = true;
    }

    fn tick<K: Child<B>>(&mut self, ctx: &mut B, child: &mut K) -> Status {
        if self.watched.changed(ctx) {
            self.goal_was_updated = true;
        }
        if child.is_running() || self.goal_was_updated {
            self.goal_was_updated = false;
            return child.tick(ctx);
        }
        Status::Running
    }
}

/// nav2's `PathLongerOnApproach`: ticks its child only when, near the goal,
/// the planner's new path to the same goal is much longer than the last
/// one (an obstacle appeared on the approach); otherwise it returns SUCCESS
/// without ticking it.
///
/// The child is ticked when all of these hold: the new path and the last
/// one are both non-empty, differ in their number of poses and end at the
/// same position; the last path is shorter than `prox_len`; the new one is
/// longer than `length_factor` times the last one; and this is not the
/// first look at the paths to this goal (the first tick, and any tick where
/// the end pose changed, only records the path). While the child runs the
/// last path is kept, so the child goes on being ticked while the long path
/// stays; when it completes, the new path becomes the last one and its
/// status is returned. A halt keeps the paths.
///
/// Deviation: nav2 returns SUCCESS without halting a running child when the
/// condition turns false; the `bt` runtime halts a custom node's running
/// child whenever the node completes (CUSTOM-2), so here the child is
/// halted. An unset `path` port returns SUCCESS at once, as the newest nav2
/// does for an unset path.
pub struct PathLongerOnApproach<B: ?Sized> {
    path: Option<Input<B, Path>>,
    prox_len: f64,
    length_factor: f64,
    old_path: Path,
    /// The path read this tick, kept while the child ticks (which may
    /// write the blackboard's path).
    new_path: Path,
    first_time: bool,
}

impl<B: ?Sized> Clone for PathLongerOnApproach<B> {
    fn clone(&self) -> Self {
        PathLongerOnApproach {
            path: self.path,
            prox_len: self.prox_len,
            length_factor: self.length_factor,
            old_path: self.old_path.clone(),
            new_path: self.new_path.clone(),
            first_time: self.first_time,
        }
    }
}

impl<B: ?Sized> PathLongerOnApproach<B> {
    /// The node, from nav2's ports: the path to watch, `prox_len` (m,
    /// default 3.0) and `length_factor` (default 2.0).
    pub fn new(path: Option<Input<B, Path>>, prox_len: f64, length_factor: f64) -> Self {
        PathLongerOnApproach {
            path,
            prox_len,
            length_factor,
            old_path: Path::default(),
            new_path: Path::default(),
            first_time: true,
        }
    }

    /// Whether the new path's end pose differs from the last path's (or one
    /// of them is empty): a new goal.
    fn goal_changed(&self, new: &Path) -> bool {
        match (self.old_path.poses.last(), new.poses.last()) {
            (Some(old), Some(new)) => (old.x, old.y, old.theta) != (new.x, new.y, new.theta),
            _ => true,
        }
    }

    /// nav2's `isPathUpdated`, `isRobotInGoalProximity` and
    /// `isNewPathLonger`, and not the first look.
    fn triggers(&self, new: &Path) -> bool {
        let old = &self.old_path;
        let updated = match (old.poses.last(), new.poses.last()) {
            (Some(o), Some(n)) => new.poses.len() != old.poses.len() && (o.x, o.y) == (n.x, n.y),
            _ => false,
        };
        let old_len = old.length();
        updated
            && old_len < self.prox_len
            && new.length() > self.length_factor * old_len
            && !self.first_time
    }
}

impl<B: ?Sized> Decorator<B> for PathLongerOnApproach<B> {
    fn tick<K: Child<B>>(&mut self, ctx: &mut B, child: &mut K) -> Status {
        let Some(read) = self.path else {
            return Status::Success;
        };
        let new = read(ctx);
        if !self.first_time && self.goal_changed(new) {
            self.first_time = true;
        }
        if !self.triggers(new) {
            self.old_path.clone_from(new);
            self.first_time = false;
            return Status::Success;
        }
        self.new_path.clone_from(new);
        match child.tick(ctx) {
            status @ (Status::Running | Status::Skipped) => status,
            done => {
                core::mem::swap(&mut self.old_path, &mut self.new_path);
                child.halt(ctx);
                done
            }
        }
    }
}

/// nav2's `SingleTrigger`: ticks its child to completion once per
/// activation, returning its status, and then FAILURE without ticking it
/// until the parent resets or halts the node. A RUNNING or SKIPPED child
/// leaves it armed.
///
/// Under a `bt` built-in parent, which resets a completed custom child
/// before ticking it again (CUSTOM-5), every completion starts a new
/// activation, so the child fires again; under a custom parent (nav2's
/// controls) the node stays fired until that parent resets it, as in nav2.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SingleTrigger {
    first_time: bool,
}

impl SingleTrigger {
    /// The node (no ports).
    pub const fn new() -> Self {
        SingleTrigger { first_time: true }
    }
}

impl<C: ?Sized> Decorator<C> for SingleTrigger {
    fn on_start(&mut self, _ctx: &mut C) {
        self.first_time = true;
    }

    fn tick<K: Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status {
        if !self.first_time {
            return Status::Failure;
        }
        let status = child.tick(ctx);
        if matches!(status, Status::Success | Status::Failure) {
            self.first_time = false;
        }
        status
    }
}
