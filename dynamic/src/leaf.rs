//! The registry's conditions and actions, and the leaves ticked in place
//! that a loaded tree builds from them.
//!
//! An entry is the closure as registered, behind `Arc<dyn ..>`: callable
//! as it is (guards and hooks call it so), and able to build a leaf that
//! knows the closure's own type ([`CondEntry::leaf`]), so that ticking the
//! leaf calls the closure directly, inlined into the leaf's `tick`, one
//! virtual call in all.

use crate::inplace::{Ob, Run, Seen};
use crate::registry::ActFn;
use bt_runtime::{NoObserver, Observer, Status};
use std::sync::Arc;

/// A registered condition.
pub(crate) trait CondEntry<C: ?Sized>: Fn(&mut C) -> bool + Send + Sync {
    /// Condition leaf `id`, with its `#[on_halted]` hook.
    fn leaf(self: Arc<Self>, id: u32, halted: Option<ActFn<C>>) -> Box<dyn Run<C>>;
}

/// A registered action, its value turned into a status.
pub(crate) trait ActEntry<C: ?Sized>: Fn(&mut C) -> Status + Send + Sync {
    /// Action leaf `id`, with its `#[on_halted]` hook.
    fn leaf(self: Arc<Self>, id: u32, halted: Option<ActFn<C>>) -> Box<dyn Run<C>>;
}

impl<C, F> CondEntry<C> for F
where
    C: ?Sized + 'static,
    F: Fn(&mut C) -> bool + Send + Sync + 'static,
{
    fn leaf(self: Arc<Self>, id: u32, halted: Option<ActFn<C>>) -> Box<dyn Run<C>> {
        Box::new(Leaf {
            call: Cond(self),
            id,
            halted,
        })
    }
}

impl<C, F> ActEntry<C> for F
where
    C: ?Sized + 'static,
    F: Fn(&mut C) -> Status + Send + Sync + 'static,
{
    fn leaf(self: Arc<Self>, id: u32, halted: Option<ActFn<C>>) -> Box<dyn Run<C>> {
        Box::new(Leaf {
            call: Act(self),
            id,
            halted,
        })
    }
}

/// `always_success` (Success) or `always_failure` (Failure) leaf `id`.
pub(crate) fn constant<C: ?Sized + 'static>(
    status: Status,
    id: u32,
    halted: Option<ActFn<C>>,
) -> Box<dyn Run<C>> {
    Box::new(Leaf {
        call: Const(status),
        id,
        halted,
    })
}

/// What a leaf's tick does.
trait Call<C: ?Sized> {
    fn call(&self, ctx: &mut C) -> Status;
}

/// A condition: true is Success, false Failure (LEAF-1).
struct Cond<F>(Arc<F>);
/// An action (LEAF-2).
struct Act<F>(Arc<F>);
/// A constant leaf.
struct Const(Status);

impl<C: ?Sized, F: Fn(&mut C) -> bool> Call<C> for Cond<F> {
    #[inline(always)]
    fn call(&self, ctx: &mut C) -> Status {
        if (self.0)(ctx) {
            Status::Success
        } else {
            Status::Failure
        }
    }
}

impl<C: ?Sized, F: Fn(&mut C) -> Status> Call<C> for Act<F> {
    #[inline(always)]
    fn call(&self, ctx: &mut C) -> Status {
        (self.0)(ctx)
    }
}

impl<C: ?Sized> Call<C> for Const {
    #[inline(always)]
    fn call(&self, _: &mut C) -> Status {
        self.0
    }
}

/// A plain leaf: no guards, no completion hooks (an `#[on_halted]` hook
/// runs in its halt, which is the same either way); it keeps no state.
struct Leaf<C: ?Sized, K> {
    call: K,
    id: u32,
    halted: Option<ActFn<C>>,
}

impl<C: ?Sized, K: Call<C>> Leaf<C, K> {
    /// Its tick: its events around its code.
    #[inline(always)]
    fn run<B: Ob>(&self, ctx: &mut C, b: &mut B) -> Status {
        b.on_enter(self.id as usize);
        let status = self.call.call(ctx);
        b.on_result(self.id as usize, status);
        status
    }

    /// Its halt (HALT-1): its `#[on_halted]` hook, then its event.
    #[inline(always)]
    fn stop<B: Ob>(&self, ctx: &mut C, b: &mut B) {
        if let Some(hook) = &self.halted {
            hook(ctx);
        }
        b.on_halt(self.id as usize);
    }
}

impl<C: ?Sized, K: Call<C>> Run<C> for Leaf<C, K> {
    fn tick(&self, ctx: &mut C) -> Status {
        self.run(ctx, &mut NoObserver)
    }

    fn tick_seen(&self, ctx: &mut C, obs: &mut dyn Observer) -> Status {
        self.run(ctx, &mut Seen(obs))
    }

    fn halt(&self, ctx: &mut C) {
        self.stop(ctx, &mut NoObserver);
    }

    fn halt_seen(&self, ctx: &mut C, obs: &mut dyn Observer) {
        self.stop(ctx, &mut Seen(obs));
    }
}
