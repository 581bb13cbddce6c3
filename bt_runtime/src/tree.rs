use crate::{NoObserver, NodeInfo, Observer, Status};

/// A compiled behavior tree: what every `bt!` tree implements.
///
/// The generated struct also has inherent methods of the same names, so
/// calling them does not need this trait in scope; the trait is for code
/// generic over trees (subtrees, swarms, loggers).
pub trait Tree {
    /// The type the tree's conditions and actions work on.
    type Context: ?Sized;

    /// Static metadata for every node, indexed by node id.
    const NODES: &'static [NodeInfo];

    /// Ticks the tree (BT.CPP `tickOnce`, semantics TICK-2).
    #[inline]
    fn tick(&mut self, ctx: &mut Self::Context) -> Status {
        self.tick_with(ctx, &mut NoObserver)
    }

    /// Ticks the tree, reporting every node's events to `observer`.
    fn tick_with<O: Observer>(&mut self, ctx: &mut Self::Context, observer: &mut O) -> Status;

    /// Exactly one pass from the root (BT.CPP `tickExactlyOnce`, semantics TICK-1).
    #[inline]
    fn tick_exactly_once(&mut self, ctx: &mut Self::Context) -> Status {
        self.__pass(ctx, &mut NoObserver, &mut false)
    }

    /// Halts every running node, top-down, then resets the idle ones, so the
    /// tree is as a fresh one apart from what a halt keeps (semantics TICK-4,
    /// HALT-1).
    #[inline]
    fn halt(&mut self, ctx: &mut Self::Context) {
        self.halt_with(ctx, &mut NoObserver)
    }

    /// Halts every running node, reporting each halt to `observer`.
    fn halt_with<O: Observer>(&mut self, ctx: &mut Self::Context, observer: &mut O);

    /// Whether some node of the tree can return `Running`; decided at compile time.
    #[doc(hidden)]
    const __CAN_RUN: bool;

    /// Whether some node of the tree can yield (semantics TICK-2).
    #[doc(hidden)]
    const __YIELDS: bool;

    /// One pass from the root: the body of `tick_exactly_once`, and what a
    /// parent tree runs for a `subtree` node. A yielding node sets `wake`.
    #[doc(hidden)]
    fn __pass<O: Observer>(
        &mut self,
        ctx: &mut Self::Context,
        observer: &mut O,
        wake: &mut bool,
    ) -> Status;
}

/// What a subtree `T` whose context type is `C` can run on: `C` itself.
///
/// A tree reaches its subtrees' contexts through this trait, so a subtree
/// given another context is one error that says what to write.
#[diagnostic::on_unimplemented(
    message = "`{T}` runs on `{C}`, not on `{Self}`",
    label = "the subtree `{T}` needs a `{C}`",
    note = "pass the subtree the `{C}` it runs on: `subtree({T}, place)`, where `place` is the `{C}` inside `{Self}`"
)]
pub trait SubtreeContext<T: ?Sized, C: ?Sized> {
    /// The context itself.
    fn context(&mut self) -> &mut C;
}

#[diagnostic::do_not_recommend]
impl<T: ?Sized, C: ?Sized> SubtreeContext<T, C> for C {
    #[inline(always)]
    fn context(&mut self) -> &mut C {
        self
    }
}
