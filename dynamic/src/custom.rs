//! Custom controls and decorators behind an object-safe face.
//!
//! `Control::tick` and `Decorator::tick` are generic over the children
//! handle, so they cannot be called through `dyn`. Each node is wrapped in
//! an adapter whose `tick` takes the handle as `&mut dyn Kids` and lends it
//! to the node's own `tick` through [`View`], which implements the
//! runtime's `Children` and `Child`.

use bt_runtime::{Child, Children, Control, Decorator, Status};

/// A custom node as the engine stores it.
pub(crate) trait DynCustom<C: ?Sized> {
    fn on_start(&mut self, ctx: &mut C);
    fn tick(&mut self, ctx: &mut C, kids: &mut dyn Kids<C>) -> Status;
    fn on_halted(&mut self, ctx: &mut C);
}

/// The children of a custom node, as the engine lends them to its tick.
pub(crate) trait Kids<C: ?Sized> {
    fn len(&self) -> usize;
    fn tick(&mut self, i: usize, ctx: &mut C) -> Status;
    fn halt(&mut self, i: usize, ctx: &mut C);
    fn halt_all(&mut self, ctx: &mut C);
    fn is_running(&self, i: usize) -> bool;
}

pub(crate) struct AsControl<T>(pub T);
pub(crate) struct AsDecorator<T>(pub T);

/// The handle a custom node's `tick` sees.
struct View<'a, 'k, C: ?Sized>(&'a mut (dyn Kids<C> + 'k));

impl<C: ?Sized, T: Control<C>> DynCustom<C> for AsControl<T> {
    fn on_start(&mut self, ctx: &mut C) {
        self.0.on_start(ctx);
    }
    fn tick(&mut self, ctx: &mut C, kids: &mut dyn Kids<C>) -> Status {
        self.0.tick(ctx, &mut View(kids))
    }
    fn on_halted(&mut self, ctx: &mut C) {
        self.0.on_halted(ctx);
    }
}

impl<C: ?Sized, T: Decorator<C>> DynCustom<C> for AsDecorator<T> {
    fn on_start(&mut self, ctx: &mut C) {
        self.0.on_start(ctx);
    }
    fn tick(&mut self, ctx: &mut C, kids: &mut dyn Kids<C>) -> Status {
        self.0.tick(ctx, &mut View(kids))
    }
    fn on_halted(&mut self, ctx: &mut C) {
        self.0.on_halted(ctx);
    }
}

impl<C: ?Sized> Children<C> for View<'_, '_, C> {
    fn len(&self) -> usize {
        self.0.len()
    }
    fn tick(&mut self, i: usize, ctx: &mut C) -> Status {
        self.0.tick(i, ctx)
    }
    fn halt(&mut self, i: usize, ctx: &mut C) {
        self.0.halt(i, ctx);
    }
    fn halt_all(&mut self, ctx: &mut C) {
        self.0.halt_all(ctx);
    }
    fn is_running(&self, i: usize) -> bool {
        self.0.is_running(i)
    }
}

// As the compiled handle: a decorator's `halt` halts every running child
// (its one child), and resets it either way.
impl<C: ?Sized> Child<C> for View<'_, '_, C> {
    fn tick(&mut self, ctx: &mut C) -> Status {
        self.0.tick(0, ctx)
    }
    fn halt(&mut self, ctx: &mut C) {
        self.0.halt_all(ctx);
    }
    fn is_running(&self) -> bool {
        self.0.is_running(0)
    }
}
