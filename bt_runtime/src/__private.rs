//! Support for generated code. Not a public API: it may change in any release.

use crate::{IntoStatus, Status, Task};
use core::time::Duration;

pub use core;

/// A task stored in the tree, with whether it is running.
#[derive(Debug)]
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

    /// Ticks the task as LEAF-3 says (`on_start` while idle, `on_running`
    /// while running), or with `halt`, halts it if it is running. One
    /// function for both, so a type that is not a task gets one error.
    #[inline(always)]
    pub fn run<C: ?Sized>(&mut self, ctx: &mut C, halt: bool) -> Status
    where
        T: Task<C>,
    {
        if halt {
            if self.running {
                self.running = false;
                self.task.on_halted(ctx);
            }
            return Status::Skipped;
        }
        let status = if self.running {
            self.task.on_running(ctx)
        } else {
            self.task.on_start(ctx)
        };
        self.running = matches!(status, Status::Running);
        status
    }
}

/// Bit masks of a parallel node's children: done, succeeded, running.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Masks<T> {
    /// Children that completed in this activation.
    pub done: T,
    /// Children that succeeded in this activation.
    pub ok: T,
    /// Children that returned `Running` on their last tick.
    pub running: T,
}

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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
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

/// Whether the action behind `f` can ever return `Running`, from its return type.
#[inline(always)]
pub const fn can_run<A, T: IntoStatus, F: FnOnce(A) -> T>(_: &F) -> bool {
    T::CAN_RUN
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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Off;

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

impl<T: Copy + Zero> Cell<T> for T {
    const IDLE: Self = T::ZERO;
    #[inline(always)]
    fn get(&self) -> T {
        *self
    }
    #[inline(always)]
    fn set(&mut self, value: T) {
        *self = value;
    }
}

impl<T: Zero> Cell<T> for Off {
    const IDLE: Self = Off;
    #[inline(always)]
    fn get(&self) -> T {
        T::ZERO
    }
    #[inline(always)]
    fn set(&mut self, _: T) {}
}

/// The idle value of any slot, usable in `const fn new`.
#[inline(always)]
pub const fn idle<T, C: Cell<T>>() -> C {
    C::IDLE
}

/// Builds a tree's `NODES` in a constant: its own nodes, then each subtree's.
pub struct Nodes<const N: usize> {
    nodes: [crate::NodeInfo; N],
    len: usize,
}

const PLACEHOLDER: crate::NodeInfo = crate::NodeInfo {
    id: 0,
    kind: crate::NodeKind::Action,
    label: "",
    labelled: false,
    parent: None,
    arm: None,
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
    pub const fn own(mut self, own: &[crate::NodeInfo]) -> Self {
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
    pub const fn splice(mut self, sub: &[crate::NodeInfo], parent: crate::NodeId) -> Self {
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
    pub const fn finish(self) -> [crate::NodeInfo; N] {
        assert!(self.len == N, "node table length mismatch");
        self.nodes
    }
}

impl<const N: usize> Default for Nodes<N> {
    fn default() -> Self {
        Self::new()
    }
}
