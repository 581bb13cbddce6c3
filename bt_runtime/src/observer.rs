use crate::{NodeId, Status};

/// Receives a tree's events as it is ticked with `tick_with`.
///
/// Every method has an empty default body, so `struct Nothing; impl
/// bt::Observer for Nothing {}` is a valid observer. The observer is a generic
/// parameter of the generated code, so [`NoObserver`] compiles to nothing.
pub trait Observer {
    /// A call of `tick` or `tick_with` begins: one or more passes from the
    /// root follow (a subtree's passes are part of its parent's tick).
    #[inline(always)]
    fn on_tick(&mut self) {}

    /// Node `node` is about to be ticked.
    #[inline(always)]
    fn on_enter(&mut self, node: NodeId) {
        let _ = node;
    }

    /// Node `node` returned `status` from its tick.
    #[inline(always)]
    fn on_result(&mut self, node: NodeId, status: Status) {
        let _ = (node, status);
    }

    /// Node `node` was halted while running, after its running children.
    #[inline(always)]
    fn on_halt(&mut self, node: NodeId) {
        let _ = node;
    }
}

/// The observer that observes nothing: `tick` uses it.
#[derive(Clone, Copy, Default, Debug)]
pub struct NoObserver;

impl Observer for NoObserver {}

/// `()` observes nothing too, so that `&mut ()` is a short way to pass no
/// observer.
impl Observer for () {}

impl<O: Observer + ?Sized> Observer for &mut O {
    #[inline(always)]
    fn on_tick(&mut self) {
        (**self).on_tick();
    }

    #[inline(always)]
    fn on_enter(&mut self, node: NodeId) {
        (**self).on_enter(node);
    }
    #[inline(always)]
    fn on_result(&mut self, node: NodeId, status: Status) {
        (**self).on_result(node, status);
    }
    #[inline(always)]
    fn on_halt(&mut self, node: NodeId) {
        (**self).on_halt(node);
    }
}

/// Forwards events with node ids shifted by a fixed offset.
///
/// A subtree numbers its nodes from 0; its parent ticks it through an
/// `Offset` so that the events carry ids in the parent's `NODES`.
#[derive(Debug)]
pub struct Offset<'a, O: ?Sized> {
    inner: &'a mut O,
    base: NodeId,
}

impl<'a, O: Observer + ?Sized> Offset<'a, O> {
    /// Wraps `inner`, adding `base` to every node id.
    #[inline(always)]
    pub fn new(inner: &'a mut O, base: NodeId) -> Self {
        Offset { inner, base }
    }
}

impl<O: Observer + ?Sized> Observer for Offset<'_, O> {
    #[inline(always)]
    fn on_enter(&mut self, node: NodeId) {
        self.inner.on_enter(self.base + node);
    }
    #[inline(always)]
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.inner.on_result(self.base + node, status);
    }
    #[inline(always)]
    fn on_halt(&mut self, node: NodeId) {
        self.inner.on_halt(self.base + node);
    }
}
