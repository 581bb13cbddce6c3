//! The user's own control nodes and decorators (semantics CUSTOM-1 to
//! CUSTOM-5): `control(EXPR) { .. }` and `decorator(EXPR) { .. }`.
//!
//! The node's value is built once by `EXPR` and stored inline in the tree,
//! as a [`Task`](crate::Task) is. Each tick the tree calls the node's `tick`
//! with a handle on its children, which the generated code implements: the
//! handle ticks child `i` through a `match` on `i`, so a custom node costs
//! what a built-in one does (no `dyn`, no allocation, no function pointer).

use crate::Status;

/// A control node of your own: `control(EXPR) { CHILDREN }` (semantics
/// CUSTOM-1), BehaviorTree.CPP's `ControlNode`.
///
/// The `bt` crate's documentation, under "Custom nodes", has an example.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a control node for a tree on `{C}`",
    label = "`control(...)` needs a value whose type implements `bt::Control<{C}>`"
)]
pub trait Control<C: ?Sized> {
    /// Called before `tick` when the node starts an activation
    /// (BehaviorTree.CPP: ticked while its status is idle), as a task's
    /// `on_start` is (CUSTOM-5). Initialise here what an activation uses.
    fn on_start(&mut self, ctx: &mut C) {
        let _ = ctx;
    }

    /// Ticks the node: tick, halt and ask about its children through
    /// `children`, and return the node's status.
    ///
    /// When the node returns anything but `Running`, the tree halts the
    /// children still running and resets the others (CUSTOM-2), so a
    /// completed node never leaves running work behind.
    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status;

    /// The node is halted, after its running children were (CUSTOM-3):
    /// reset what it keeps between ticks. Called by its parent while it is
    /// running, and by the tree's `halt` on every custom node, running or
    /// not, as BehaviorTree.CPP's `haltTree` halts every node (CUSTOM-4).
    fn on_halted(&mut self, ctx: &mut C) {
        let _ = ctx;
    }
}

/// A decorator of your own: `decorator(EXPR) { CHILD }` (semantics
/// CUSTOM-1), BehaviorTree.CPP's `DecoratorNode`.
///
/// The `bt` crate's documentation, under "Custom nodes", has an example.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a decorator for a tree on `{C}`",
    label = "`decorator(...)` needs a value whose type implements `bt::Decorator<{C}>`"
)]
pub trait Decorator<C: ?Sized> {
    /// Called before `tick` when the node starts an activation: as
    /// [`Control::on_start`].
    fn on_start(&mut self, ctx: &mut C) {
        let _ = ctx;
    }

    /// Ticks the node: tick or halt its child through `child`, and return
    /// the node's status. When it returns anything but `Running`, the tree
    /// halts the child if it is still running (CUSTOM-2).
    fn tick<K: Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status;

    /// The node is halted, after its child if that was running: as
    /// [`Control::on_halted`].
    fn on_halted(&mut self, ctx: &mut C) {
        let _ = ctx;
    }
}

/// A custom control node's children, as its [`Control::tick`] sees them.
///
/// The tree implements it: each method is a `match` on the index over the
/// children's own code. Indices run from 0 to `len() - 1`; any other index
/// panics, as slice indexing does.
pub trait Children<C: ?Sized> {
    /// How many children the node has (at least one).
    fn len(&self) -> usize;

    /// Always false: a node has at least one child. For clippy's sake.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Ticks child `i` and returns its status.
    fn tick(&mut self, i: usize, ctx: &mut C) -> Status;

    /// Halts child `i` if it is running, and resets it either way
    /// (BehaviorTree.CPP's `haltChild`): a custom node there starts a new
    /// activation when next ticked (CUSTOM-5).
    fn halt(&mut self, i: usize, ctx: &mut C);

    /// Halts every running child, in order, and resets every child
    /// (BehaviorTree.CPP's `haltChildren`).
    fn halt_all(&mut self, ctx: &mut C);

    /// Whether child `i` returned `Running` when last ticked and has not
    /// been halted since.
    fn is_running(&self, i: usize) -> bool;
}

/// A custom decorator's child, as its [`Decorator::tick`] sees it.
pub trait Child<C: ?Sized> {
    /// Ticks the child and returns its status.
    fn tick(&mut self, ctx: &mut C) -> Status;

    /// Halts the child if it is running, and resets it either way.
    fn halt(&mut self, ctx: &mut C);

    /// Whether the child returned `Running` when last ticked and has not
    /// been halted since.
    fn is_running(&self) -> bool;
}
