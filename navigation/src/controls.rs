//! nav2's control nodes (`nav2_behavior_tree/plugins/control`).

use crate::Output;
use crate::env::{PauseCall, PauseReply, PauseRequests};
use bt::{Children, Control, Status};

/// nav2's `RecoveryNode`: ticks its first child and, each time that fails,
/// its second (a recovery) then the first again, up to `number_of_retries`
/// successful recoveries.
///
/// Tick by tick (rolling, as nav2's models file describes it):
/// - the loop is synchronous: a failing first child ticks the recovery in
///   the same tick, and a successful recovery re-ticks the first child in
///   the same tick;
/// - first child SUCCESS: SUCCESS, and the retry count is reset; RUNNING:
///   RUNNING; FAILURE with retries left: the recovery is ticked; FAILURE
///   with `number_of_retries` recoveries done: FAILURE, the count reset;
///   SKIPPED: SKIPPED, the count reset;
/// - recovery SUCCESS counts one retry; RUNNING: RUNNING, and the next tick
///   resumes at the recovery; FAILURE ends the node with FAILURE whatever
///   retries remain, the count reset; SKIPPED: FAILURE, and (as in nav2)
///   the count is *not* reset, so it carries into the next activation;
/// - the count accumulates over the whole activation (a `RUNNING` first
///   child does not reset it) and is reset by a halt.
///
/// nav2 throws unless the node has exactly 2 children; this node returns
/// FAILURE on every tick instead, ticking nothing. A negative
/// `number_of_retries` (nav2 keeps it in an `unsigned int`) counts as 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RecoveryNode {
    number_of_retries: u64,
    retry_count: u64,
    recovering: bool,
}

impl RecoveryNode {
    /// The node; `number_of_retries` is nav2's port (default 1).
    pub fn new(number_of_retries: i64) -> Self {
        RecoveryNode {
            number_of_retries: u64::try_from(number_of_retries).unwrap_or(0),
            retry_count: 0,
            recovering: false,
        }
    }

    fn reset(&mut self) {
        self.retry_count = 0;
        self.recovering = false;
    }
}

impl<C: ?Sized> Control<C> for RecoveryNode {
    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        if children.len() != 2 {
            return Status::Failure;
        }
        while self.retry_count <= self.number_of_retries {
            if !self.recovering {
                match children.tick(0, ctx) {
                    Status::Running => return Status::Running,
                    Status::Failure if self.retry_count < self.number_of_retries => {
                        children.halt(0, ctx);
                        self.recovering = true;
                    }
                    done => {
                        // SUCCESS, SKIPPED, or FAILURE with no retry left:
                        // nav2's halt() before returning.
                        self.reset();
                        children.halt_all(ctx);
                        return done;
                    }
                }
            } else {
                match children.tick(1, ctx) {
                    Status::Running => return Status::Running,
                    Status::Success => {
                        children.halt(1, ctx);
                        self.retry_count += 1;
                        self.recovering = false;
                    }
                    Status::Skipped => {
                        // nav2: "this does not count as a retry", and it
                        // leaves the count as it is.
                        self.recovering = false;
                        children.halt(1, ctx);
                        return Status::Failure;
                    }
                    Status::Failure => {
                        self.reset();
                        children.halt_all(ctx);
                        return Status::Failure;
                    }
                }
            }
        }
        // Unreachable in practice, as in nav2: the count never passes the
        // limit because an exhausted first child returns above.
        self.reset();
        Status::Failure
    }

    fn on_halted(&mut self, _ctx: &mut C) {
        self.reset();
    }
}

/// nav2's `PipelineSequence`: a sequence that re-ticks, on every tick, all
/// the children before the furthest one that has returned RUNNING in this
/// activation, so that earlier children (a `RateController` replanning)
/// keep running alongside later ones (following the path).
///
/// Each tick starts at child 0:
/// - a child's FAILURE halts every child and returns FAILURE;
/// - SUCCESS and SKIPPED go on to the next child;
/// - RUNNING at or beyond the furthest child that ran stops the tick and
///   returns RUNNING; RUNNING from an earlier child does not block the later
///   ones;
/// - when the last child has succeeded (or been skipped), every child is
///   halted (an earlier one still running included) and the node returns
///   SUCCESS, or SKIPPED if every child was skipped.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct PipelineSequence {
    last_child_ticked: usize,
}

impl PipelineSequence {
    /// The node (no ports).
    pub const fn new() -> Self {
        PipelineSequence {
            last_child_ticked: 0,
        }
    }
}

impl<C: ?Sized> Control<C> for PipelineSequence {
    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        let mut skipped = 0;
        for i in 0..children.len() {
            match children.tick(i, ctx) {
                Status::Failure => {
                    children.halt_all(ctx);
                    self.last_child_ticked = 0;
                    return Status::Failure;
                }
                Status::Skipped => skipped += 1,
                Status::Success => {}
                Status::Running => {
                    if i >= self.last_child_ticked {
                        self.last_child_ticked = i;
                        return Status::Running;
                    }
                }
            }
        }
        children.halt_all(ctx);
        self.last_child_ticked = 0;
        if skipped == children.len() {
            Status::Skipped
        } else {
            Status::Success
        }
    }

    fn on_halted(&mut self, _ctx: &mut C) {
        self.last_child_ticked = 0;
    }
}

/// nav2's `RoundRobin` (class `RoundRobinNode`): ticks one child at a time
/// and, after a success, starts the next activation at the next child.
///
/// Tick by tick (rolling, with nav2's `wrap_around` port, default false):
/// - a child's RUNNING returns RUNNING, and the next tick resumes there;
/// - a child's SUCCESS returns SUCCESS; the index has moved past it and is
///   kept across activations (only a halt resets it);
/// - a child's FAILURE (or SKIPPED) moves on to the next child in the same
///   tick. With `wrap_around`, the index wraps to 0 and the node fails only
///   once every child has failed (counted across ticks while one runs);
///   then the index and the count are reset and it returns FAILURE (SKIPPED
///   if every child was skipped). Without `wrap_around`, the node returns
///   FAILURE (or SKIPPED) as soon as the last child has completed, index
///   reset, without going back to the children before the one it started
///   at;
/// - a halt resets the index to 0 and the failure count.
///
/// As nav2's code reads, without `wrap_around` the *last* child's SUCCESS
/// also returns FAILURE (the end-of-list check runs before the status is
/// looked at) and resets the index; this node does the same.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct RoundRobin {
    wrap_around: bool,
    current_child_idx: usize,
    num_failed_children: usize,
}

impl RoundRobin {
    /// The node; `wrap_around` is nav2's port (default false).
    pub const fn new(wrap_around: bool) -> Self {
        RoundRobin {
            wrap_around,
            current_child_idx: 0,
            num_failed_children: 0,
        }
    }
}

impl<C: ?Sized> Control<C> for RoundRobin {
    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        let n = children.len();
        let mut skipped = 0;
        while self.num_failed_children + skipped < n {
            let status = children.tick(self.current_child_idx, ctx);
            if status != Status::Running {
                self.current_child_idx += 1;
                if self.current_child_idx == n {
                    if self.wrap_around {
                        self.current_child_idx = 0;
                    } else {
                        match status {
                            Status::Skipped => skipped += 1,
                            Status::Failure => self.num_failed_children += 1,
                            _ => {}
                        }
                        break;
                    }
                }
            }
            match status {
                Status::Success => {
                    self.num_failed_children = 0;
                    children.halt_all(ctx);
                    return Status::Success;
                }
                Status::Failure => self.num_failed_children += 1,
                Status::Skipped => skipped += 1,
                Status::Running => return Status::Running,
            }
        }
        let all_skipped = skipped == n;
        self.current_child_idx = 0;
        self.num_failed_children = 0;
        children.halt_all(ctx);
        if all_skipped {
            Status::Skipped
        } else {
            Status::Failure
        }
    }

    fn on_halted(&mut self, _ctx: &mut C) {
        self.current_child_idx = 0;
        self.num_failed_children = 0;
    }
}

/// nav2's `NonblockingSequence`: ticks every child on every tick, in order,
/// whether or not an earlier one is still running.
///
/// - Any child's FAILURE halts every child and returns FAILURE at once (the
///   later children are not ticked);
/// - SUCCESS when every child returned SUCCESS in the same tick (children
///   that already succeeded are ticked again each tick);
/// - RUNNING otherwise.
///
/// nav2 throws when a child returns SKIPPED; this node returns FAILURE
/// there instead, halting every child.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct NonblockingSequence;

impl NonblockingSequence {
    /// The node (no ports).
    pub const fn new() -> Self {
        NonblockingSequence
    }
}

impl<C: ?Sized> Control<C> for NonblockingSequence {
    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        let mut all_success = true;
        for i in 0..children.len() {
            match children.tick(i, ctx) {
                Status::Success => {}
                Status::Running => all_success = false,
                Status::Failure | Status::Skipped => {
                    children.halt_all(ctx);
                    return Status::Failure;
                }
            }
        }
        if all_success {
            children.halt_all(ctx);
            Status::Success
        } else {
            Status::Running
        }
    }
}

/// nav2's `PersistentSequence` (class `PersistentSequenceNode`): a sequence
/// with memory whose memory is the blackboard entry of its inout port
/// `current_child_idx`, so that it resumes where it was after a halt (a
/// pause) and a script can move it.
///
/// Each tick starts at the stored index: RUNNING returns RUNNING; SUCCESS
/// and SKIPPED move to the next child in the same tick, writing the index
/// back after each step; FAILURE resets every child, writes 0 and returns
/// FAILURE; past the last child (or an index at or past the end on entry)
/// it resets every child, writes 0 and returns SUCCESS. A halt leaves the
/// index alone. The node never returns SKIPPED.
///
/// nav2 reads an uninitialised index when the port is unset, and indexes
/// out of bounds with a negative one; this node returns FAILURE on every
/// tick without the port, and FAILURE for a negative index (left as it is).
pub struct PersistentSequence<B: ?Sized> {
    current_child_idx: Option<Output<B, i64>>,
}

impl<B: ?Sized> Clone for PersistentSequence<B> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<B: ?Sized> Copy for PersistentSequence<B> {}

impl<B: ?Sized> PersistentSequence<B> {
    /// The node; `current_child_idx` is nav2's inout port, the blackboard
    /// entry holding the index.
    pub const fn new(current_child_idx: Option<Output<B, i64>>) -> Self {
        PersistentSequence { current_child_idx }
    }
}

impl<B: ?Sized> Control<B> for PersistentSequence<B> {
    fn tick<K: Children<B>>(&mut self, ctx: &mut B, children: &mut K) -> Status {
        let Some(index) = self.current_child_idx else {
            return Status::Failure;
        };
        let Ok(mut idx) = usize::try_from(*index(ctx)) else {
            return Status::Failure;
        };
        while idx < children.len() {
            match children.tick(idx, ctx) {
                Status::Running => return Status::Running,
                Status::Failure => {
                    children.halt_all(ctx);
                    *index(ctx) = 0;
                    return Status::Failure;
                }
                Status::Success | Status::Skipped => {
                    idx += 1;
                    // At most the child count, which fits: it is a count
                    // of nodes in memory.
                    *index(ctx) = i64::try_from(idx).unwrap_or(i64::MAX);
                }
            }
        }
        children.halt_all(ctx);
        *index(ctx) = 0;
        Status::Success
    }
}

/// The states of a [`PauseResumeController`], nav2's `state_t`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum PauseState {
    Resumed,
    Paused,
    PauseRequested,
    OnPause,
    ResumeRequested,
    OnResume,
}

impl PauseState {
    /// nav2's `switchToNextState`.
    const fn next(self) -> Self {
        match self {
            PauseState::PauseRequested => PauseState::OnPause,
            PauseState::OnPause => PauseState::Paused,
            PauseState::ResumeRequested => PauseState::OnResume,
            PauseState::OnResume => PauseState::Resumed,
            other => other,
        }
    }

    /// The child that runs in this state: RESUMED 0, PAUSED 1, ON_PAUSE 2,
    /// ON_RESUME 3.
    const fn child(self) -> usize {
        match self {
            PauseState::Resumed => 0,
            PauseState::Paused => 1,
            PauseState::OnPause | PauseState::PauseRequested => 2,
            PauseState::OnResume | PauseState::ResumeRequested => 3,
        }
    }
}

/// nav2's `PauseResumeController`: runs its first child (RESUMED) until a
/// call to its pause service pauses it, then its second (PAUSED) until a
/// call to its resume service resumes it; the optional third (ON_PAUSE) and
/// fourth (ON_RESUME) children run once on each transition. Children are
/// taken by position: 1 to 4 of them.
///
/// Each tick:
/// 1. an activation starts in RESUMED;
/// 2. the pending calls are served in order ([`PauseRequests`]): a pause is
///    accepted in any state but PAUSED (it then requests a pause), a resume
///    only in PAUSED (it then requests a resume); the others are rejected;
/// 3. after an accepted request, every child is halted and reset, and the
///    state moves to ON_PAUSE (ON_RESUME);
/// 4. if the state's child is missing, the state moves on (ON_PAUSE to
///    PAUSED, ON_RESUME to RESUMED) and the node returns RUNNING without
///    ticking anything; a missing PAUSED child means RUNNING until resumed;
/// 5. otherwise that child is ticked: RUNNING returns RUNNING; SUCCESS or
///    SKIPPED returns SUCCESS in RESUMED, and elsewhere moves the state on
///    (PAUSED stays PAUSED) and returns RUNNING; FAILURE returns FAILURE,
///    leaving the state as it is until the next activation or a halt.
///
/// A halt resets the state to RESUMED. nav2 also rejects calls made before
/// the node was first ticked; calls are served only inside a tick here (as
/// in nav2, whose tick marks the node running before it serves them), so
/// that case cannot arise. nav2 throws without 1 to 4 children; this node
/// returns FAILURE on every tick instead, ticking nothing. nav2 refuses to
/// build the node without both service names; here an unset name is the
/// empty string, passed to the context as any other.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PauseResumeController {
    pause_service_name: String,
    resume_service_name: String,
    state: PauseState,
}

impl PauseResumeController {
    /// The node, serving the services `pause_service_name` and
    /// `resume_service_name` (nav2's ports).
    pub fn new(pause_service_name: Option<&str>, resume_service_name: Option<&str>) -> Self {
        PauseResumeController {
            pause_service_name: pause_service_name.unwrap_or_default().to_owned(),
            resume_service_name: resume_service_name.unwrap_or_default().to_owned(),
            state: PauseState::Resumed,
        }
    }

    /// The service calls pending since the last tick, answered in order.
    fn serve<C: PauseRequests + ?Sized>(&mut self, ctx: &mut C) {
        while let Some(call) =
            ctx.next_pause_request(&self.pause_service_name, &self.resume_service_name)
        {
            let (service, reply) = match call {
                PauseCall::Pause => (
                    &self.pause_service_name,
                    if self.state == PauseState::Paused {
                        PauseReply::AlreadyPaused
                    } else {
                        self.state = PauseState::PauseRequested;
                        PauseReply::Accepted
                    },
                ),
                PauseCall::Resume => (
                    &self.resume_service_name,
                    if self.state == PauseState::Paused {
                        self.state = PauseState::ResumeRequested;
                        PauseReply::Accepted
                    } else {
                        PauseReply::NotPaused
                    },
                ),
            };
            ctx.reply_pause_request(service, call, reply);
        }
    }
}

impl<C: PauseRequests + ?Sized> Control<C> for PauseResumeController {
    fn on_start(&mut self, _ctx: &mut C) {
        self.state = PauseState::Resumed;
    }

    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        if children.len() > 4 {
            return Status::Failure;
        }
        self.serve(ctx);
        if matches!(
            self.state,
            PauseState::PauseRequested | PauseState::ResumeRequested
        ) {
            children.halt_all(ctx);
            self.state = self.state.next();
        }
        let child = self.state.child();
        if child >= children.len() {
            self.state = self.state.next();
            return Status::Running;
        }
        match children.tick(child, ctx) {
            Status::Running => Status::Running,
            Status::Success | Status::Skipped if self.state == PauseState::Resumed => {
                Status::Success
            }
            Status::Success | Status::Skipped => {
                self.state = self.state.next();
                Status::Running
            }
            Status::Failure => Status::Failure,
        }
    }

    fn on_halted(&mut self, _ctx: &mut C) {
        self.state = PauseState::Resumed;
    }
}
