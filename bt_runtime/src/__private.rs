//! Support for generated code. Not a public API: it may change in any release.
//!
//! The helpers are `#[inline]`, not `#[inline(always)]`: an optimised build
//! inlines them anyway (instructions per tick are the same), while a debug
//! build, which does not optimise, calls them rather than copying each into
//! every node that uses it, and builds a large tree about a third faster.

use crate::{NodeId, Observer, Status};
use core::time::Duration;

pub use core;
/// The serde the trees' derives name, whatever the user's crate calls it.
#[cfg(feature = "serde")]
pub use serde;

/// A task stored in the tree, with whether it is running.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TaskSlot<T> {
    task: T,
    running: bool,
}

impl<T> TaskSlot<T> {
    /// An idle task.
    pub const fn new(task: T) -> Self {
        TaskSlot {
            task,
            running: false,
        }
    }

    /// Whether the task returned `Running` on its last tick.
    #[inline]
    pub const fn running(&self) -> bool {
        self.running
    }

    /// Ticks the task as LEAF-3 says (`on_start` while idle, `on_running`
    /// while running), or with `halt`, halts it if it is running. The task's
    /// three methods are passed in, named by the generated code through
    /// `bt::Task` itself: a value that is not a task is then one error at the
    /// task's expression, with no note about a bound in this function.
    #[inline]
    pub fn run<C: ?Sized, S, R, H>(
        &mut self,
        ctx: &mut C,
        halt: bool,
        (on_start, on_running, on_halted): (S, R, H),
    ) -> Status
    where
        S: FnOnce(&mut T, &mut C) -> Status,
        R: FnOnce(&mut T, &mut C) -> Status,
        H: FnOnce(&mut T, &mut C),
    {
        if halt {
            if self.running {
                self.running = false;
                on_halted(&mut self.task, ctx);
            }
            return Status::Skipped;
        }
        let status = if self.running {
            on_running(&mut self.task, ctx)
        } else {
            on_start(&mut self.task, ctx)
        };
        self.running = matches!(status, Status::Running);
        status
    }
}

/// Bit masks of a parallel node's children: done, succeeded, running.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Masks<T> {
    /// Children that completed in this activation.
    pub done: T,
    /// Children that succeeded in this activation.
    pub ok: T,
    /// Children that returned `Running` on their last tick.
    pub running: T,
}

macro_rules! masks {
    ($($t:ty),*) => {$(
        impl Masks<$t> {
            /// Whether child `i` has not completed in this activation.
            #[inline]
            pub fn pending(&self, i: u32) -> bool {
                self.done & (1 << i) == 0
            }

            /// Whether child `i` returned `Running` on its last tick.
            #[inline]
            pub fn runs(&self, i: u32) -> bool {
                self.running & (1 << i) != 0
            }

            /// Reports leaf `id`, child `i`, halted if it runs: a plain
            /// action's halt, a line of the parallel node's halt.
            #[inline]
            pub fn halt_leaf<O: Observer>(&self, i: u32, obs: &mut O, id: NodeId) {
                if self.runs(i) {
                    obs.on_halt(id);
                }
            }

            /// Records child `i`'s status; 1 if it was skipped, for the count
            /// of children skipped in this tick.
            #[inline]
            pub fn record(&mut self, i: u32, status: Status) -> usize {
                let bit: $t = 1 << i;
                match status {
                    Status::Success => {
                        self.done |= bit;
                        self.ok |= bit;
                        self.running &= !bit;
                        0
                    }
                    Status::Failure => {
                        self.done |= bit;
                        self.running &= !bit;
                        0
                    }
                    Status::Running => {
                        self.running |= bit;
                        0
                    }
                    Status::Skipped => {
                        self.running &= !bit;
                        1
                    }
                }
            }

            /// PAR-2's checks after a child of a `parallel` of `n` children:
            /// success once the successes reach `success` (counting the
            /// children skipped in this tick when `credit` says the threshold
            /// was written negative and not every child was skipped), failure
            /// once the failures reach `failure` or success is out of reach.
            #[inline]
            pub fn verdict(&self, n: usize, success: usize, failure: usize, credit: bool, skipped: usize) -> Option<Status> {
                let successes = self.ok.count_ones() as usize;
                let failures = (self.done & !self.ok).count_ones() as usize;
                if successes >= success || (credit && skipped < n && successes + skipped >= success) {
                    Some(Status::Success)
                } else if failures >= failure || n - failures < success {
                    Some(Status::Failure)
                } else {
                    None
                }
            }

            /// DIV-3: with a positive success threshold, whether even every
            /// running child succeeding would fall short of it.
            #[inline]
            pub fn unreachable(&self, success: usize) -> bool {
                ((self.ok.count_ones() + self.running.count_ones()) as usize) < success
            }

            /// PALL-1 at the end of a tick: the result once every child has
            /// completed or been skipped.
            #[inline]
            pub fn all_done(&self, n: usize, max_failures: usize, skipped: usize) -> Option<Status> {
                if skipped + self.done.count_ones() as usize >= n {
                    let failures = (self.done & !self.ok).count_ones() as usize;
                    Some(if failures >= max_failures { Status::Failure } else { Status::Success })
                } else {
                    None
                }
            }
        }
    )*};
}
masks!(u8, u16, u32, u64, u128);

/// A parallel node's pass (PAR-1 to PAR-3, PALL-1, DIV-2, DIV-3), one `||`
/// chain of its children: `m.at(2) && m.go(child)` ticks child 2 unless it
/// completed earlier in the activation, and is true where a `parallel`'s
/// thresholds are reached (a `parallel_all` decides after every child).
#[derive(Clone, Copy, Debug)]
pub struct Parallel<T> {
    masks: Masks<T>,
    bit: u32,
    skipped: usize,
    status: Status,
    n: usize,
    success: usize,
    failure: usize,
    rule: Rule,
}

/// How a [`Parallel`] decides.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Rule {
    /// `parallel` with its success threshold written positive.
    Absolute,
    /// `parallel` with its success threshold written negative (DIV-2).
    Relative,
    /// `parallel_all`, `failure` being its `max_failures`.
    All,
}

macro_rules! parallel {
    ($($t:ty),*) => {$(
        impl Masks<$t> {
            /// A `parallel`'s pass over `n` children with its thresholds;
            /// `relative` when the success threshold was written negative.
            #[inline]
            pub fn parallel(self, n: usize, success: usize, failure: usize, relative: bool) -> Parallel<$t> {
                let rule = if relative { Rule::Relative } else { Rule::Absolute };
                Parallel { masks: self, bit: 0, skipped: 0, status: Status::Running, n, success, failure, rule }
            }

            /// A `parallel_all`'s pass over `n` children.
            #[inline]
            pub fn all(self, n: usize, max_failures: usize) -> Parallel<$t> {
                Parallel { masks: self, bit: 0, skipped: 0, status: Status::Running, n, success: 0, failure: max_failures, rule: Rule::All }
            }
        }

        impl Parallel<$t> {

            /// Whether child `i` is ticked: it did not complete earlier in
            /// this activation.
            #[inline]
            pub fn at(&mut self, i: u32) -> bool {
                self.bit = i;
                self.masks.pending(i)
            }

            /// The status of the child [`Parallel::at`] named: whether the
            /// node decides now (PAR-2: the thresholds are checked after each child).
            #[inline]
            pub fn go(&mut self, status: Status) -> bool {
                self.skipped += self.masks.record(self.bit, status);
                if self.rule == Rule::All {
                    return false;
                }
                let credit = self.rule == Rule::Relative;
                match self.masks.verdict(self.n, self.success, self.failure, credit, self.skipped) {
                    Some(status) => {
                        self.status = status;
                        true
                    }
                    None => false,
                }
            }

            /// The node's result, `stopped` being the chain's: skipped when
            /// every child was, else PALL-1's or DIV-3's verdict, else running.
            #[inline]
            pub fn end(&mut self, stopped: bool) -> Status {
                self.status = if stopped {
                    self.status
                } else if self.skipped == self.n {
                    Status::Skipped
                } else if self.rule == Rule::All {
                    self.masks.all_done(self.n, self.failure, self.skipped).unwrap_or(Status::Running)
                } else if self.rule == Rule::Absolute && self.masks.unreachable(self.success) {
                    Status::Failure
                } else {
                    Status::Running
                };
                self.status
            }

            /// Whether child `i` is to be halted: it runs, and the node finished.
            #[inline]
            pub fn halts(&self, i: u32) -> bool {
                matches!(self.status, Status::Success | Status::Failure) && self.masks.runs(i)
            }

            /// Reports leaf `id`, child `i`, halted if [`Parallel::halts`]
            /// says so: a plain action's halt, in a line.
            #[inline]
            pub fn halt_leaf<O: Observer>(&self, i: u32, obs: &mut O, id: NodeId) {
                if self.halts(i) {
                    obs.on_halt(id);
                }
            }

            /// Stores the masks (cleared when the node finished) and returns
            /// the node's result.
            #[inline]
            pub fn store<C: Cell<Masks<$t>>>(self, slot: &mut C) -> Status {
                let done = matches!(self.status, Status::Success | Status::Failure);
                slot.set(if done { Masks::ZERO } else { self.masks });
                self.status
            }
        }
    )*};
}
parallel!(u8, u16, u32, u64, u128);

impl<T: Zero> Zero for Masks<T> {
    const ZERO: Self = Masks {
        done: T::ZERO,
        ok: T::ZERO,
        running: T::ZERO,
    };
}

impl Zero for u64 {
    const ZERO: Self = 0;
}
impl Zero for u128 {
    const ZERO: Self = 0;
}
impl Zero for Option<Duration> {
    const ZERO: Self = None;
}

/// A `delay`'s state: when it started, and whether its child is running.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DelayState {
    /// When the delay's first tick happened.
    pub start: Option<Duration>,
    /// Whether the child returned `Running` on its last tick.
    pub child_running: bool,
}

impl Zero for DelayState {
    const ZERO: Self = DelayState {
        start: None,
        child_running: false,
    };
}

/// INV-1: success and failure swapped; running and skipped pass through.
#[inline]
pub fn invert(status: Status) -> Status {
    match status {
        Status::Success => Status::Failure,
        Status::Failure => Status::Success,
        other => other,
    }
}

/// FORCE-1: a completed child gives `forced`; running and skipped pass
/// through.
#[inline]
fn force(status: Status, forced: Status) -> Status {
    match status {
        Status::Success | Status::Failure => forced,
        other => other,
    }
}

/// FORCE-1 for `force_success`.
#[inline]
pub fn force_success(status: Status) -> Status {
    force(status, Status::Success)
}

/// FORCE-1 for `force_failure`.
#[inline]
pub fn force_failure(status: Status) -> Status {
    force(status, Status::Failure)
}

/// A leaf being evaluated. From [`enter`], its `on_enter` has been reported
/// and its result will be; from [`unobserved`], nothing is.
pub struct Entered<'a, O> {
    obs: &'a mut O,
    id: NodeId,
}

/// Reports that leaf `id` is ticked, before its expression is evaluated.
#[inline]
pub fn enter<O: Observer>(obs: &mut O, id: NodeId) -> Entered<'_, O> {
    obs.on_enter(id);
    Entered { obs, id }
}

/// An [`Entered`] that reports nothing, for a leaf whose events are
/// reported elsewhere (around its guards and hooks) or not at all (in the
/// registry of `bt::dynamic`): `none` only lends the borrow, and the id is
/// never reported.
#[inline]
pub fn unobserved(none: &mut ()) -> Entered<'_, ()> {
    Entered { obs: none, id: 0 }
}

impl<O: Observer> Entered<'_, O> {
    /// Reports and returns the leaf's `status`.
    #[inline]
    pub fn done(self, status: Status) -> Status {
        self.obs.on_result(self.id, status);
        status
    }

    /// Reports and returns a condition's status: success if it `holds`,
    /// else failure. A plain `bool` argument, so that any other type is
    /// rustc's mismatched-types error at the user's expression.
    #[inline]
    pub fn cond(self, holds: bool) -> Status {
        self.done(crate::IntoStatus::into_status(holds))
    }

    /// Reports and returns an action's status, converted by
    /// [`IntoStatus::into_status`](crate::IntoStatus::into_status).
    #[inline]
    pub fn act<S: crate::IntoStatus>(self, status: S) -> Status {
        self.done(status.into_status())
    }
}

/// Reports node `id`'s `status` as its result, and returns it.
#[inline]
pub fn leave<O: Observer>(obs: &mut O, id: NodeId, status: Status) -> Status {
    obs.on_result(id, status);
    status
}

pub use crate::action_types::{
    ActionTypes, Actions, ByFallback, ByType, Typed, Untyped, Value, action_types, runs, value,
};

pub use bt_nodes::analysis::findings;

/// The lints whose findings depend on the leaves' types: the generated code
/// calls `Lint::<{ FOUND }>::NAME()` at the node, and only the `true` form
/// is deprecated, so rustc warns exactly where the constant analysis found
/// the mistake.
pub struct Lint<const FOUND: bool>;

macro_rules! typed_lints {
    ($($name:ident: $note:literal,)*) => {
        impl Lint<true> {
            $(
                #[deprecated(note = $note)]
                #[allow(missing_docs)]
                pub const fn $name() {}
            )*
        }
        impl Lint<false> {
            $(
                #[allow(missing_docs)]
                pub const fn $name() {}
            )*
        }
    };
}

typed_lints! {
    unreachable_child: "bt::unreachable_child: this child is never ticked: given the types its leaves return, a child before it never lets its sequence or fallback go on (`#[allow(unreachable_child)]` on the node or the tree silences it)",
    inert_halt: "bt::inert_halt: this never acts: given the types its leaves return, the node it is on can never be running, so a `timeout` never fires and an `#[on_halted]` never runs (`#[allow(inert_halt)]` on the node or the tree silences it)",
    unmeetable_threshold: "bt::unmeetable_threshold: given the types its leaves return, fewer of this `parallel`'s children can succeed, or fail, than its threshold asks (`#[allow(unmeetable_threshold)]` on the node or the tree silences it)",
    reactive_running: "bt::reactive_running: given the types its leaves return, more than one child of this `reactive_sequence` can be running: each tick starts again from its first child, so a running child is halted only after an earlier one has returned running in its place (semantics RSEQ-2); keep one child that runs, or use `sequence` (`#[allow(reactive_running)]` on the node or the tree silences it)",
}

/// Selects the storage of a state slot: `Flag<true>` stores `T`, `Flag<false>` nothing.
pub struct Flag<const ON: bool>;

/// Maps a [`Flag`] to the type that stores a slot.
pub trait Pick<T> {
    /// `T` when the slot is needed, [`Off`] when it is not.
    type Slot: Cell<T>;
}

impl<T: Copy + Zero> Pick<T> for Flag<true> {
    type Slot = T;
}

impl<T: Copy + Zero> Pick<T> for Flag<false> {
    type Slot = Off;
}

/// A piece of tree state that exists only when `ON`: otherwise it is zero-sized
/// and always reads as zero, so the code that reads it folds away.
pub type Slot<T, const ON: bool> = <Flag<ON> as Pick<T>>::Slot;

/// A zero-sized slot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Off;

/// Adds a piece of state to a tree's `Debug` if it is not idle (every
/// idle value is its type's default).
pub fn show<T: PartialEq + Default + core::fmt::Debug>(
    s: &mut core::fmt::DebugStruct<'_, '_>,
    name: &str,
    value: &T,
) {
    if *value != T::default() {
        s.field(name, value);
    }
}

/// Values with an idle state.
pub trait Zero {
    /// The idle value.
    const ZERO: Self;
}

impl Zero for u8 {
    const ZERO: Self = 0;
}
impl Zero for u16 {
    const ZERO: Self = 0;
}
impl Zero for u32 {
    const ZERO: Self = 0;
}
impl Zero for bool {
    const ZERO: Self = false;
}

/// Reads and writes a slot, whether stored or zero-sized.
pub trait Cell<T>: Sized {
    /// The slot in its idle state.
    const IDLE: Self;
    /// The stored value, or zero.
    fn get(&self) -> T;
    /// Stores `value`, or does nothing.
    fn set(&mut self, value: T);
}

/// A cursor as its node stops at a child: `at` while that child runs, idle
/// otherwise; returns the child's `status`.
#[inline]
pub fn stop<T: Zero, C: Cell<T>>(cursor: &mut C, status: Status, at: T) -> Status {
    cursor.set(if matches!(status, Status::Running) {
        at
    } else {
        T::ZERO
    });
    status
}

/// The status that moves a sequence (`seq`) or a fallback on to its next
/// child: success or failure.
const fn moves_on(seq: bool) -> Status {
    if seq {
        Status::Success
    } else {
        Status::Failure
    }
}

/// Child `mark`'s `status` in a sequence's or fallback's pass, plain or
/// reactive, where `go` moves on: whether it stops the node. `result` is
/// the node's result so far; a child that stops it running is its `cursor`.
#[inline]
fn stops<T>(result: &mut Status, cursor: &mut T, go: Status, mark: T, status: Status) -> bool {
    if status == go {
        *result = status;
        return false;
    }
    if matches!(status, Status::Skipped) {
        return false;
    }
    *result = status;
    if matches!(status, Status::Running) {
        *cursor = mark;
    }
    true
}

/// A sequence's or fallback's pass over its children (SEQ-1, FB-1), which
/// the generated code writes as one `||` chain, a child a line:
/// `k.at(2) && k.go(child)` ticks child 2 unless the cursor resumed past it,
/// and is true where that child stops the node, which ends the chain there.
/// `SEQ` is a sequence (success moves on); a fallback otherwise.
#[derive(Clone, Copy, Debug)]
pub struct Steps<T, const SEQ: bool> {
    from: T,
    mark: T,
    /// The cursor to store: decided where a child stops the node, so that
    /// each stop writes its own constant.
    cursor: T,
    /// The node's result so far: skipped until a child is not, then the
    /// status that moves on, or the status of the child that stopped it.
    status: Status,
}

/// A sequence's pass (SEQ-1).
pub type Sequence<T> = Steps<T, true>;
/// A fallback's pass (FB-1).
pub type Fallback<T> = Steps<T, false>;

impl<T: Copy + PartialOrd + Zero + From<u8>, const SEQ: bool> Steps<T, SEQ> {
    const GO: Status = moves_on(SEQ);

    /// Resumes at the cursor `from` (the running child plus one, 0 when
    /// idle). A resumed node has seen its earlier children finish, so it is
    /// not "all skipped".
    #[inline]
    pub fn new(from: T) -> Self {
        Steps {
            from,
            mark: T::ZERO,
            cursor: T::ZERO,
            status: if from <= T::from(1) {
                Status::Skipped
            } else {
                Self::GO
            },
        }
    }

    /// Whether the child at cursor `mark` is ticked: the node did not resume
    /// past it.
    #[inline]
    pub fn at(&mut self, mark: T) -> bool {
        self.mark = mark;
        self.from <= mark
    }

    /// The child's `status`: whether it stops the node.
    #[inline]
    pub fn go(&mut self, status: Status) -> bool {
        stops(
            &mut self.status,
            &mut self.cursor,
            Self::GO,
            self.mark,
            status,
        )
    }

    /// The node's result, its cursor stored: the stopping child's status
    /// (the cursor kept while it runs); else skipped when every child
    /// skipped, or the status that moves on.
    #[inline]
    pub fn end<C: Cell<T>>(self, cursor: &mut C) -> Status {
        cursor.set(self.cursor);
        self.status
    }
}

/// A reactive node's pass over its children (RSEQ-1, RSEQ-2, RFB-1), which
/// the generated code writes as one `||` chain, a child a line:
/// `k.go(2, child)` is true where child 2 stops the node, which ends the
/// chain there. Every pass starts at the first child; the cursor (the child
/// left running plus one, 0 when none) only says which child to halt when
/// another one stops the node. `SEQ` is a reactive sequence (success moves
/// on); a reactive fallback otherwise.
#[derive(Clone, Copy, Debug)]
pub struct Reactive<T, const SEQ: bool> {
    /// The child left running by the last pass (plus one).
    running: T,
    /// The child that stopped the node (plus one), 0 while none has.
    at: T,
    /// The cursor to store, as in [`Steps`]: written where a child stops
    /// the node running, so that each stop writes its own constant.
    cursor: T,
    /// The node's result so far, as in [`Steps`].
    status: Status,
}

/// A reactive sequence's pass (RSEQ-1).
pub type ReactiveSequence<T> = Reactive<T, true>;
/// A reactive fallback's pass (RFB-1).
pub type ReactiveFallback<T> = Reactive<T, false>;

impl<T: Copy + PartialOrd + Zero, const SEQ: bool> Reactive<T, SEQ> {
    const GO: Status = moves_on(SEQ);

    /// A pass after one that left child `running` (plus one) running.
    #[inline]
    pub fn new(running: T) -> Self {
        Reactive {
            running,
            at: T::ZERO,
            cursor: T::ZERO,
            status: Status::Skipped,
        }
    }

    /// Child `mark`'s `status`: whether it stops the node.
    #[inline]
    pub fn go(&mut self, mark: T, status: Status) -> bool {
        let stops = stops(&mut self.status, &mut self.cursor, Self::GO, mark, status);
        if stops {
            self.at = mark;
        }
        stops
    }

    /// The child to halt (plus one), 0 for none: the one left running by
    /// the last pass where a child before it stopped the node this time,
    /// so that it was not ticked (RSEQ-2). A child that was ticked again
    /// either stopped the node itself or finished.
    #[inline]
    pub fn halts(&self) -> T {
        if self.at != T::ZERO && self.running > self.at {
            self.running
        } else {
            T::ZERO
        }
    }

    /// The node's result, its cursor stored: the stopping child's status
    /// (the cursor kept while it runs); else skipped when every child
    /// skipped, or the status that moves on.
    #[inline]
    pub fn end<C: Cell<T>>(self, cursor: &mut C) -> Status {
        cursor.set(self.cursor);
        self.status
    }
}

/// A `sequence_with_memory` while it ticks (SEQM-1 to SEQM-3): where it
/// resumed, whether that child was running, and what it will store.
#[derive(Clone, Copy, Debug)]
pub struct Memory<T> {
    from: T,
    resumed: bool,
    skipped: bool,
    mark: T,
    status: Status,
    /// The place to store: the child to resume at.
    pub place: T,
    /// Whether the child at `place` is running.
    pub running: bool,
}

impl<T: Copy + PartialEq + Zero> Memory<T> {
    /// Resumes at child `from`, which was running if `resumed`.
    #[inline]
    pub fn new(from: T, resumed: bool) -> Self {
        Memory {
            from,
            resumed,
            skipped: from == T::ZERO,
            mark: from,
            status: Status::Success,
            place: from,
            running: resumed,
        }
    }

    /// Child `i`'s result, `next` being the place after it: `Some` when the
    /// node stops with that status. With `yields`, a child that was idle
    /// before this tick and succeeded within it makes the node yield
    /// (SEQM-3), so the caller can interrupt.
    #[inline]
    fn step(
        &mut self,
        status: Status,
        i: T,
        next: T,
        yields: bool,
        wake: &mut bool,
    ) -> Option<Status> {
        match status {
            Status::Success => {
                self.skipped = false;
                if yields && !(self.from == i && self.resumed) {
                    self.place = next;
                    self.running = false;
                    *wake = true;
                    return Some(Status::Running);
                }
                None
            }
            Status::Skipped => None,
            other => {
                self.place = i;
                self.running = matches!(other, Status::Running);
                Some(other)
            }
        }
    }

    /// Whether child `i` is ticked: the node did not resume past it. The
    /// generated code writes `k.at(2) && k.go(child)` a child, in one `||`
    /// chain, each true where that child stops the node.
    #[inline]
    pub fn at(&mut self, i: T) -> bool
    where
        T: PartialOrd,
    {
        self.mark = i;
        self.from <= i
    }

    /// The status of the child [`Memory::at`] named: whether it stops the node.
    #[inline]
    pub fn go(&mut self, status: Status) -> bool
    where
        T: core::ops::Add<Output = T> + From<u8>,
    {
        self.stops(status, false, &mut false)
    }

    /// [`Memory::go`] for a child after which the node yields (SEQM-3),
    /// asking to be woken through `wake`.
    #[inline]
    pub fn yields(&mut self, status: Status, wake: &mut bool) -> bool
    where
        T: core::ops::Add<Output = T> + From<u8>,
    {
        self.stops(status, true, wake)
    }

    #[inline]
    fn stops(&mut self, status: Status, yields: bool, wake: &mut bool) -> bool
    where
        T: core::ops::Add<Output = T> + From<u8>,
    {
        let (i, next) = (self.mark, self.mark + T::from(1));
        match self.step(status, i, next, yields, wake) {
            Some(status) => {
                self.status = status;
                true
            }
            None => false,
        }
    }

    /// The node's result, `stopped` being the chain's, its place and its
    /// running child's flag stored.
    #[inline]
    pub fn end<P: Cell<T>, R: Cell<bool>>(
        mut self,
        stopped: bool,
        place: &mut P,
        running: &mut R,
    ) -> Status {
        let status = if stopped { self.status } else { self.done() };
        place.set(self.place);
        running.set(self.running);
        status
    }

    /// Every child done: back to the first, and the node's result.
    #[inline]
    fn done(&mut self) -> Status {
        self.place = T::ZERO;
        self.running = false;
        if self.skipped {
            Status::Skipped
        } else {
            Status::Success
        }
    }
}

impl<T: Copy + Zero> Cell<T> for T {
    const IDLE: Self = T::ZERO;
    #[inline]
    fn get(&self) -> T {
        *self
    }
    #[inline]
    fn set(&mut self, value: T) {
        *self = value;
    }
}

impl<T: Zero> Cell<T> for Off {
    const IDLE: Self = Off;
    #[inline]
    fn get(&self) -> T {
        T::ZERO
    }
    #[inline]
    fn set(&mut self, _: T) {}
}

macro_rules! typed_slots {
    ($($get:ident $set:ident $t:ty),*) => {$(
        #[doc = concat!("Reads a `", stringify!($t), "` slot: [`Cell::get`] without the type to write.")]
        #[inline]
        pub fn $get<C: Cell<$t>>(slot: &C) -> $t {
            slot.get()
        }

        #[doc = concat!("Writes a `", stringify!($t), "` slot: [`Cell::set`] without the type to write.")]
        #[inline]
        pub fn $set<C: Cell<$t>>(slot: &mut C, value: $t) {
            slot.set(value);
        }
    )*};
}
typed_slots!(get_bool set_bool bool, get_u8 set_u8 u8, get_u16 set_u16 u16);

/// Reads a parallel node's masks (`get_masks::<u8>(..)`): [`Cell::get`]
/// with only the masks' width to write.
#[inline]
pub fn get_masks<B>(slot: &impl Cell<Masks<B>>) -> Masks<B> {
    slot.get()
}

/// Writes a parallel node's masks: [`Cell::set`] with only their width to
/// write.
#[inline]
pub fn set_masks<B>(slot: &mut impl Cell<Masks<B>>, masks: Masks<B>) {
    slot.set(masks);
}

/// A state slot's idle value, whether the slot holds its value or is
/// compiled out: `new` names no type.
pub trait Idle {
    /// The idle value.
    const IDLE: Self;
}

impl<T: Zero> Idle for T {
    const IDLE: Self = T::ZERO;
}

impl Idle for Off {
    const IDLE: Self = Off;
}

/// The idle value of any slot, its type inferred, usable in `const fn new`.
#[inline]
pub const fn idle<C: Idle>() -> C {
    C::IDLE
}

/// One node's metadata, as the tree's table lists it: [`numbered`] sets the
/// id and tree, and the root's missing parent.
pub const fn node(
    kind: crate::NodeKind,
    label: &'static str,
    parent: usize,
    line: u32,
) -> crate::NodeInfo<'static> {
    crate::NodeInfo {
        id: 0,
        kind,
        label,
        labelled: false,
        parent: Some(parent),
        arm: None,
        type_name: None,
        line,
        tree: "",
    }
}

/// A node whose label is its kind's keyword (`sequence`), as an unlabelled
/// node without parameters writes itself.
pub const fn keyword_node(
    kind: crate::NodeKind,
    parent: usize,
    line: u32,
) -> crate::NodeInfo<'static> {
    node(kind, kind.keyword(), parent, line)
}

/// The node with a label the user wrote.
pub const fn labelled(node: crate::NodeInfo<'static>) -> crate::NodeInfo<'static> {
    crate::NodeInfo {
        labelled: true,
        ..node
    }
}

/// The node of a `switch` arm, with the arm's pattern.
pub const fn arm(
    node: crate::NodeInfo<'static>,
    pattern: &'static str,
) -> crate::NodeInfo<'static> {
    crate::NodeInfo {
        arm: Some(pattern),
        ..node
    }
}

/// A custom node, with its type's name.
pub const fn typed(node: crate::NodeInfo<'static>, name: &'static str) -> crate::NodeInfo<'static> {
    crate::NodeInfo {
        type_name: Some(name),
        ..node
    }
}

/// A tree's own nodes, in pre-order, numbered and named after `tree`; the
/// first is the root.
pub const fn numbered<const N: usize>(
    tree: &'static str,
    mut nodes: [crate::NodeInfo<'static>; N],
) -> [crate::NodeInfo<'static>; N] {
    let mut i = 0;
    while i < N {
        nodes[i].id = i;
        nodes[i].tree = tree;
        i += 1;
    }
    if N > 0 {
        nodes[0].parent = None;
    }
    nodes
}

/// Builds a tree's `NODES` in a constant: its own nodes, then each subtree's.
pub struct Nodes<const N: usize> {
    nodes: [crate::NodeInfo<'static>; N],
    len: usize,
}

const PLACEHOLDER: crate::NodeInfo<'static> = crate::NodeInfo {
    id: 0,
    kind: crate::NodeKind::Action,
    label: "",
    labelled: false,
    parent: None,
    arm: None,
    type_name: None,
    line: 0,
    tree: "",
};

impl<const N: usize> Nodes<N> {
    /// An empty table of capacity `N`.
    pub const fn new() -> Self {
        Nodes {
            nodes: [PLACEHOLDER; N],
            len: 0,
        }
    }

    /// Appends the tree's own nodes, already numbered.
    pub const fn own(mut self, own: &[crate::NodeInfo<'static>]) -> Self {
        let mut i = 0;
        while i < own.len() {
            self.nodes[self.len] = own[i];
            self.len += 1;
            i += 1;
        }
        self
    }

    /// Appends a subtree's nodes, renumbered after the nodes so far, its root
    /// becoming the child of node `parent`.
    pub const fn splice(mut self, sub: &[crate::NodeInfo<'static>], parent: crate::NodeId) -> Self {
        let base = self.len;
        let mut i = 0;
        while i < sub.len() {
            let mut node = sub[i];
            node.id += base;
            node.parent = match node.parent {
                Some(p) => Some(p + base),
                None => Some(parent),
            };
            self.nodes[self.len] = node;
            self.len += 1;
            i += 1;
        }
        self
    }

    /// The finished table; fails const evaluation if it is not full.
    pub const fn finish(self) -> [crate::NodeInfo<'static>; N] {
        assert!(self.len == N, "node table length mismatch");
        self.nodes
    }
}

impl<const N: usize> Default for Nodes<N> {
    fn default() -> Self {
        Self::new()
    }
}

/// A subtree's pass (given `wake`) or halt (without). The context comes
/// first, so that its type is known before the tree's impl is looked up: a
/// subtree given the wrong context is then one error naming both types.
#[inline(always)]
pub fn subtree<T: crate::Tree<C>, C: ?Sized, O: Observer>(
    ctx: &mut C,
    tree: &mut T,
    obs: &mut O,
    wake: Option<&mut bool>,
) -> Status {
    match wake {
        Some(wake) => tree.__pass(ctx, obs, wake),
        None => {
            tree.halt_with(ctx, obs);
            Status::Success
        }
    }
}

/// A custom node's value stored in the tree, with whether it is running
/// and whether it is active (BehaviorTree.CPP: its status is not idle).
///
/// The value is taken out while the node ticks, so that its `tick` can hold
/// it and the tree (through the children handle) at once without `unsafe`;
/// it is `None` only if a tick panicked, and the tree then refuses to go on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NodeSlot<T> {
    node: Option<T>,
    /// [`IDLE`], [`RUNNING`] or [`DONE`]: one byte, written once a tick.
    state: u8,
}

/// Not active: the next tick starts an activation.
const IDLE: u8 = 0;
/// Returned `Running` on its last tick.
const RUNNING: u8 = 1;
/// Completed, and not reset yet by its parent (a custom node).
const DONE: u8 = 2;

impl<T> NodeSlot<T> {
    /// An idle node.
    pub const fn new(node: T) -> Self {
        NodeSlot {
            node: Some(node),
            state: IDLE,
        }
    }

    /// Whether the node returned `Running` on its last tick and has not
    /// been halted since.
    #[inline]
    pub const fn running(&self) -> bool {
        self.state == RUNNING
    }

    /// Whether the node has been ticked since it was last halted or reset:
    /// its next tick continues an activation rather than starting one.
    #[inline]
    pub const fn active(&self) -> bool {
        self.state != IDLE
    }

    /// The node, out of the tree for its tick.
    #[inline]
    pub fn take(&mut self) -> T {
        match self.node.take() {
            Some(node) => node,
            None => poisoned(),
        }
    }

    /// The node back after its tick, which returned `status`; a completed
    /// node stays active only where `keep` (its parent, a custom node,
    /// resets it through the handle).
    #[inline]
    pub fn put(&mut self, node: T, status: Status, keep: bool) {
        self.node = Some(node);
        self.state = match status {
            Status::Running => RUNNING,
            _ if keep => DONE,
            _ => IDLE,
        };
    }

    /// The node, to halt it; it is idle afterwards.
    #[inline]
    pub fn halt(&mut self) -> &mut T {
        self.state = IDLE;
        match &mut self.node {
            Some(node) => node,
            None => poisoned(),
        }
    }

    /// A completed node made idle, without a halt (BehaviorTree.CPP's
    /// `resetStatus`): its next tick starts an activation.
    #[inline]
    pub fn reset(&mut self) {
        self.state = IDLE;
    }
}

#[cold]
#[inline(never)]
fn poisoned() -> ! {
    panic!("a custom node of this tree panicked in its tick; the tree cannot be used again")
}

/// The children of custom node `NODE`, as the tree implements them: each
/// method is a `match` on the child's index over the children's code, with
/// a mask of the children that are running.
pub trait Kids<C: ?Sized, const NODE: usize> {
    /// How many children the node has.
    const LEN: usize;
    /// The node's name, for the panic of a wrong index.
    const NAME: &'static str;

    /// Ticks child `i` and records whether it is running.
    fn tick_kid<O: Observer>(
        &mut self,
        i: usize,
        ctx: &mut C,
        obs: &mut O,
        wake: &mut bool,
    ) -> Status;

    /// Halts child `i` if it is running.
    fn halt_kid<O: Observer>(&mut self, i: usize, ctx: &mut C, obs: &mut O);

    /// Halts every running child, in order.
    fn halt_kids<O: Observer>(&mut self, ctx: &mut C, obs: &mut O);

    /// Whether child `i` is running.
    fn kid_running(&self, i: usize) -> bool;
}

/// The handle a custom node's `tick` gets: the tree, the observer and the
/// pass's wake flag, lent for the tick.
pub struct Handle<'a, T, O, const NODE: usize> {
    tree: &'a mut T,
    obs: &'a mut O,
    wake: &'a mut bool,
}

impl<'a, T, O, const NODE: usize> Handle<'a, T, O, NODE> {
    /// The handle on node `NODE`'s children.
    #[inline]
    pub fn new(tree: &'a mut T, obs: &'a mut O, wake: &'a mut bool) -> Self {
        Handle { tree, obs, wake }
    }
}

/// Child `i` of a node that has `len`: panics when there is none.
#[inline]
#[track_caller]
pub fn check_kid(name: &str, i: usize, len: usize) {
    if i >= len {
        no_kid(name, i, len);
    }
}

#[cold]
#[inline(never)]
#[track_caller]
fn no_kid(name: &str, i: usize, len: usize) -> ! {
    panic!("child {i} of `{name}` was asked for, but it has {len}")
}

impl<C: ?Sized, T: Kids<C, NODE>, O: Observer, const NODE: usize> crate::Children<C>
    for Handle<'_, T, O, NODE>
{
    #[inline]
    fn len(&self) -> usize {
        T::LEN
    }

    #[inline]
    #[track_caller]
    fn tick(&mut self, i: usize, ctx: &mut C) -> Status {
        check_kid(T::NAME, i, T::LEN);
        self.tree.tick_kid(i, ctx, self.obs, self.wake)
    }

    #[inline]
    #[track_caller]
    fn halt(&mut self, i: usize, ctx: &mut C) {
        check_kid(T::NAME, i, T::LEN);
        self.tree.halt_kid(i, ctx, self.obs);
    }

    #[inline]
    fn halt_all(&mut self, ctx: &mut C) {
        self.tree.halt_kids(ctx, self.obs);
    }

    #[inline]
    #[track_caller]
    fn is_running(&self, i: usize) -> bool {
        check_kid(T::NAME, i, T::LEN);
        self.tree.kid_running(i)
    }
}

impl<C: ?Sized, T: Kids<C, NODE>, O: Observer, const NODE: usize> crate::Child<C>
    for Handle<'_, T, O, NODE>
{
    #[inline]
    fn tick(&mut self, ctx: &mut C) -> Status {
        self.tree.tick_kid(0, ctx, self.obs, self.wake)
    }

    #[inline]
    fn halt(&mut self, ctx: &mut C) {
        self.tree.halt_kids(ctx, self.obs);
    }

    #[inline]
    fn is_running(&self) -> bool {
        self.tree.kid_running(0)
    }
}
