//! What `bt!` writes into each tree's `registry()`: entries that register
//! only where the types allow, so that a mistake the tree's own code
//! already reports (a task that is not a task, a context without a clock,
//! a subtree on another context) is not reported a second time.
//!
//! Each entry is a method call on `&&Probe<T>`: where `T` meets the bound,
//! the impl for `&Probe<T>` applies and registers; otherwise method lookup
//! falls through to the impl for `Probe<T>`, which leaves the registry as
//! it is (autoref specialisation, decided at the call, where `T` is known).

use crate::Registry;
pub use bt_runtime::__private_0_1_0::unobserved;
use bt_runtime::{Clock, Control, Decorator, Status, Task, Tree};
use core::marker::PhantomData;

/// Conditions under the canonical texts of their expressions, each evaluated
/// to a status as the tree's tick evaluates it (success when it holds).
pub type Conditions<'k, C> = [(&'k str, fn(&mut C) -> Status)];
/// Actions under the canonical texts of their expressions.
pub type Actions<'k, C> = [(&'k str, fn(&mut C) -> Status)];
/// Hooks under the canonical texts of their expressions.
pub type Hooks<'k, C> = [(&'k str, fn(&mut C))];
/// `switch` selectors under the canonical texts of their expressions.
pub type Switches<'k, C> = [(&'k str, fn(&mut C) -> &'static str)];

/// A guard's condition as a status, as the conditions are registered:
/// success if `b`, else failure (`bool`'s `IntoStatus`, as `Entered::cond`
/// gives a leaf's). The generated code passes it an `if` over the guard, the
/// tick's own shape, so that a guard that is not a `bool` is the same error
/// in both.
#[inline]
pub fn holds(b: bool) -> Status {
    bt_runtime::IntoStatus::into_status(b)
}

/// Registers the conditions `all`, by their keys.
pub fn conditions<C: ?Sized + 'static>(r: Registry<C>, all: &Conditions<C>) -> Registry<C> {
    all.iter().fold(r, |r, &(key, f)| {
        r.condition_mut(key, move |c| f(c).is_success())
    })
}

/// Registers the actions `all`, by their keys.
pub fn actions<C: ?Sized + 'static>(r: Registry<C>, all: &Actions<C>) -> Registry<C> {
    all.iter().fold(r, |r, &(key, f)| r.action(key, f))
}

/// Registers the hooks `all` as actions, by their keys.
pub fn hooks<C: ?Sized + 'static>(r: Registry<C>, all: &Hooks<C>) -> Registry<C> {
    all.iter().fold(r, |r, &(key, f)| r.action(key, f))
}

/// Registers the `switch` selectors `all`, by their keys.
pub fn switches<C: ?Sized + 'static>(r: Registry<C>, all: &Switches<C>) -> Registry<C> {
    all.iter().fold(r, |r, &(key, f)| r.switch(key, f))
}

/// Marks `C` and `T` without owning either.
type Marks<C, T> = PhantomData<(fn(&C), fn(&T))>;

/// The context `C` and the type `T` an entry is about.
pub struct Probe<C: ?Sized, T: ?Sized>(Marks<C, T>);

impl<C: ?Sized, T: ?Sized> Probe<C, T> {
    /// The probe for `T` on `C`.
    pub const fn new() -> Self {
        Probe(PhantomData)
    }
}

impl<C: ?Sized, T: ?Sized> Default for Probe<C, T> {
    fn default() -> Self {
        Self::new()
    }
}

/// A subtree on a part `P` of the context `C`, reached by `F`.
pub struct PlaceProbe<C: ?Sized, P: ?Sized, T: ?Sized, F>(F, Marks<C, (Marks<P, T>,)>);

impl<C: ?Sized, P: ?Sized, T: ?Sized, F: Fn(&mut C) -> &mut P> PlaceProbe<C, P, T, F> {
    /// The probe for the subtree `T` on what `project` reaches.
    pub const fn new(project: F) -> Self {
        PlaceProbe(project, PhantomData)
    }
}

/// `subtree(NAME, PLACE)`, where the subtree runs on the place.
pub trait AddPlace<C: ?Sized + 'static> {
    /// Registers the place with the subtree's registry.
    fn place(&self, r: Registry<C>, name: &str) -> Registry<C>;
}

/// Where the subtree does not run on the place: the tree's code says so.
pub trait SkipPlace<C: ?Sized + 'static> {
    /// Leaves the registry as it is.
    fn place(&self, r: Registry<C>, name: &str) -> Registry<C>;
}

impl<C, P, T, F> AddPlace<C> for &PlaceProbe<C, P, T, F>
where
    C: ?Sized + 'static,
    P: ?Sized + 'static,
    T: SubtreeOn<P>,
    F: Fn(&mut C) -> &mut P + Clone + Send + Sync + 'static,
{
    fn place(&self, r: Registry<C>, name: &str) -> Registry<C> {
        r.place(name, self.0.clone(), T::sub_registry())
    }
}

impl<C: ?Sized + 'static, P: ?Sized, T: ?Sized, F> SkipPlace<C> for PlaceProbe<C, P, T, F> {
    fn place(&self, r: Registry<C>, _: &str) -> Registry<C> {
        r
    }
}

/// A tree's own registry: what its parents merge for a `subtree`.
pub trait Registered<C: ?Sized> {
    /// The tree's registry.
    fn registry() -> Registry<C>;
}

macro_rules! entry {
    ($(#[$doc:meta])* $via:ident, $skip:ident, $method:ident($($arg:ident: $ty:ty),*), $bound:path, |$r:ident| $register:expr) => {
        $(#[$doc])*
        pub trait $via<C: ?Sized + 'static, T> {
            /// Registers the entry.
            fn $method(&self, r: Registry<C>, $($arg: $ty),*) -> Registry<C>;
        }
        /// Where the bound does not hold: nothing to register.
        pub trait $skip<C: ?Sized + 'static, T> {
            /// Leaves the registry as it is.
            fn $method(&self, r: Registry<C>, $($arg: $ty),*) -> Registry<C>;
        }
        impl<C: ?Sized + 'static, T: $bound + 'static> $via<C, T> for &Probe<C, T> {
            fn $method(&self, $r: Registry<C>, $($arg: $ty),*) -> Registry<C> {
                $register
            }
        }
        impl<C: ?Sized + 'static, T> $skip<C, T> for Probe<C, T> {
            fn $method(&self, r: Registry<C>, $(_: $ty),*) -> Registry<C> {
                r
            }
        }
    };
}

entry!(
    /// `task(EXPR)`, where the value is a task on the context.
    AddTask, SkipTask, task(name: &str, make: fn() -> T), Task<C>, |r| r.task(name, make)
);
entry!(
    /// `control(EXPR)`, where the value is a control node on the context.
    AddControl, SkipControl, control(name: &str, make: fn() -> T), Control<C>, |r| r.control(name, make)
);
entry!(
    /// `decorator(EXPR)`, where the value is a decorator on the context.
    AddDecorator, SkipDecorator, decorator(name: &str, make: fn() -> T), Decorator<C>, |r| r.decorator(name, make)
);
entry!(
    /// `subtree(NAME)`, where the subtree runs on the context.
    AddSubtree, SkipSubtree, subtree(), SubtreeOn<C>, |r| r.merge(<T as SubtreeOn<C>>::sub_registry())
);

/// A tree that runs on `C` and has a registry for it.
pub trait SubtreeOn<C: ?Sized> {
    /// Its registry.
    fn sub_registry() -> Registry<C>;
}

impl<C: ?Sized, T: Tree<C> + Registered<C>> SubtreeOn<C> for T {
    fn sub_registry() -> Registry<C> {
        T::registry()
    }
}

/// The clock, where the context is one.
pub trait AddClock<C: ?Sized + 'static> {
    /// Registers it.
    fn clock(&self, r: Registry<C>) -> Registry<C>;
}

/// Where the context is not a clock: the tree's own code says so.
pub trait SkipClock<C: ?Sized + 'static> {
    /// Leaves the registry as it is.
    fn clock(&self, r: Registry<C>) -> Registry<C>;
}

impl<C: Clock + ?Sized + 'static> AddClock<C> for &Probe<C, C> {
    fn clock(&self, r: Registry<C>) -> Registry<C> {
        r.with_clock()
    }
}

impl<C: ?Sized + 'static> SkipClock<C> for Probe<C, C> {
    fn clock(&self, r: Registry<C>) -> Registry<C> {
        r
    }
}
