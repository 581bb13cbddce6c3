use crate::{NoObserver, NodeInfo, Observer, Status};

/// A compiled behavior tree over the context `C`: what every `bt!` tree
/// implements.
///
/// The context is a parameter of the trait rather than an associated type,
/// so that one tree can run on contexts that borrow (`impl<'w> Tree<World<'w>>
/// for Medic`: the struct borrows nothing) and on any type its header's
/// generics allow (`impl<B: Brain> Tree<B> for Guard`). Code generic over
/// trees names the context: `fn run<T: bt::Tree<Agent>>(..)`, or
/// `T: for<'w> bt::Tree<World<'w>>` for a borrowed one.
///
/// The generated struct also has inherent methods of the same names, so
/// calling them does not need this trait in scope; the trait is for code
/// generic over trees (subtrees, swarms, loggers).
#[diagnostic::on_unimplemented(
    message = "`{Self}` does not run on `{C}`",
    label = "`{Self}` is not a tree over `{C}`",
    note = "a subtree runs on its parent's context; `subtree({Self}, place)` runs it on `&mut place`, a part of the parent's context"
)]
pub trait Tree<C: ?Sized> {
    /// Static metadata for every node, indexed by node id.
    const NODES: &'static [NodeInfo<'static>];

    /// Ticks the tree (BT.CPP `tickOnce`, semantics TICK-2).
    #[inline]
    fn tick(&mut self, ctx: &mut C) -> Status {
        self.tick_with(ctx, &mut NoObserver)
    }

    /// Ticks the tree, reporting every node's events to `observer`.
    fn tick_with<O: Observer>(&mut self, ctx: &mut C, observer: &mut O) -> Status;

    /// Exactly one pass from the root (BT.CPP `tickExactlyOnce`, semantics TICK-1).
    #[inline]
    fn tick_exactly_once(&mut self, ctx: &mut C) -> Status {
        self.__pass(ctx, &mut NoObserver, &mut false)
    }

    /// Halts every running node, top-down, then resets the idle ones, so the
    /// tree is as a fresh one apart from what a halt keeps (semantics TICK-4,
    /// HALT-1).
    #[inline]
    fn halt(&mut self, ctx: &mut C) {
        self.halt_with(ctx, &mut NoObserver)
    }

    /// Halts every running node, reporting each halt to `observer`.
    fn halt_with<O: Observer>(&mut self, ctx: &mut C, observer: &mut O);

    /// One pass from the root: the body of `tick_exactly_once`, and what a
    /// parent tree runs for a `subtree` node. A yielding node sets `wake`.
    #[doc(hidden)]
    fn __pass<O: Observer>(&mut self, ctx: &mut C, observer: &mut O, wake: &mut bool) -> Status;
}
