//! What generated code learns of its actions' types at compile time.
//!
//! Whether a node can run, so whether it stores anything, depends on the
//! types its actions return (LEAF-2: only a `Status` can be `Running`),
//! which only rustc knows. The generated code writes each action's
//! expression, once more, into a function that is never called and returns
//! all their types at once, as nested tuples of [`Typed`]; one constant of
//! [`ActionTypes`] reads that function's return type. One function for up
//! to 128 actions costs rustc far less than a function (with an opaque
//! return type) and a constant per action.
//!
//! An action whose value is not [`IntoStatus`] is reported where the tick
//! converts it; here, method lookup falls through to [`Untyped`] (the
//! autoref specialisation the registry's probes use), so the mistake is one
//! error, not two.

use crate::IntoStatus;
use core::marker::PhantomData;

/// The types of up to 128 actions, numbered in pre-order: bit `i` of each
/// plane is set when action `i` can return that status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ActionTypes {
    /// Actions that can succeed.
    pub success: u128,
    /// Actions that can fail.
    pub failure: u128,
    /// Actions that can be running: the nodes above them store a cursor.
    pub running: u128,
    /// Actions that can be skipped.
    pub skipped: u128,
}

impl ActionTypes {
    /// Action `i`'s possible results, as a `StatusSet`'s bits (for the lints).
    pub const fn results(&self, i: u32) -> u8 {
        (self.success >> i & 1) as u8
            | ((self.failure >> i & 1) as u8) << 1
            | ((self.running >> i & 1) as u8) << 2
            | ((self.skipped >> i & 1) as u8) << 3
    }
}

/// Whether any of the actions `from..to` of `types` can be running: a run
/// gate of the generated code (a subtree's actions are numbered in a row).
#[inline]
pub const fn runs(types: ActionTypes, from: u32, to: u32) -> bool {
    let width = to - from;
    let ones = if width >= 128 {
        u128::MAX
    } else {
        (1 << width) - 1
    };
    types.running & (ones << from) != 0
}

/// The types behind `f`, the generated function that returns every
/// action's [`Typed`] (it is never called).
pub const fn action_types<A, R: Actions, F: FnOnce(A) -> R>(_: &F) -> ActionTypes {
    let [success, failure, running, skipped] = R::PLANES;
    ActionTypes {
        success,
        failure,
        running,
        skipped,
    }
}

/// An action's value, held for its type.
pub struct Value<T>(PhantomData<T>);

/// Takes an action's value for its type (`(&value(expr)).typed()`).
#[inline(always)]
pub fn value<T>(_: T) -> Value<T> {
    Value(PhantomData)
}

/// An action that returns `T`, an [`IntoStatus`].
pub struct Typed<T>(PhantomData<T>);

/// An action whose value is not an [`IntoStatus`]: an error reported
/// elsewhere, taken here to return anything.
pub struct Untyped;

/// Picked by method lookup first, where the value is an [`IntoStatus`].
pub trait ByType<T> {
    /// The action's type.
    fn typed(&self) -> Typed<T>;
}

impl<T: IntoStatus> ByType<T> for Value<T> {
    #[inline(always)]
    fn typed(&self) -> Typed<T> {
        Typed(PhantomData)
    }
}

/// Picked where [`ByType`] does not apply, one reference further.
pub trait ByFallback {
    /// No type to read.
    fn typed(&self) -> Untyped;
}

impl<T> ByFallback for &Value<T> {
    #[inline(always)]
    fn typed(&self) -> Untyped {
        Untyped
    }
}

/// Actions' types, a bit per action and possible status.
pub trait Actions {
    /// How many actions.
    const LEN: u32;
    /// Success, failure, running and skipped, a bit per action.
    const PLANES: [u128; 4];
}

impl<T: IntoStatus> Actions for Typed<T> {
    const LEN: u32 = 1;
    const PLANES: [u128; 4] = {
        // Whether it can run is `CAN_RUN`'s to say, as everywhere else.
        let r = T::RESULTS.0 as u128;
        [r & 1, r >> 1 & 1, T::CAN_RUN as u128, r >> 3 & 1]
    };
}

impl Actions for Untyped {
    const LEN: u32 = 1;
    const PLANES: [u128; 4] = [1; 4];
}

macro_rules! tuples {
    ($($t:ident)+) => {
        impl<$($t: Actions),+> Actions for ($($t,)+) {
            const LEN: u32 = 0 $(+ $t::LEN)+;
            const PLANES: [u128; 4] = {
                let (mut planes, mut at) = ([0u128; 4], 0u32);
                $(
                    let mut i = 0;
                    while i < 4 {
                        planes[i] |= $t::PLANES[i] << at;
                        i += 1;
                    }
                    at += $t::LEN;
                )+
                let _ = at;
                planes
            };
        }
    };
}

tuples!(A);
tuples!(A B);
tuples!(A B C);
tuples!(A B C D);
tuples!(A B C D E);
tuples!(A B C D E F);
tuples!(A B C D E F G);
tuples!(A B C D E F G H);
tuples!(A B C D E F G H I);
tuples!(A B C D E F G H I J);
tuples!(A B C D E F G H I J K);
tuples!(A B C D E F G H I J K L);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Status;

    // The borrow decides which `typed` method lookup picks.
    #[allow(clippy::needless_borrow)]
    fn types(_: &mut ()) -> impl Actions {
        (
            (&value(Status::Running)).typed(),
            (&value(true)).typed(),
            ((&value(())).typed(), (&value(3_i32)).typed()),
        )
    }

    // LEAF-2: only a `Status` can be running; a `bool` succeeds or fails,
    // `()` succeeds; a value that is no `IntoStatus` could be anything.
    #[test]
    fn actions_are_numbered_in_order_and_typed_by_their_values() {
        const T: ActionTypes = action_types(&types);
        assert_eq!(T.running, 0b1001);
        assert_eq!(
            [T.results(0), T.results(1), T.results(2), T.results(3)],
            [15, 3, 1, 15]
        );
        assert_eq!(T.results(4), 0);
    }

    // A run gate reads exactly its range of actions: 0 and 3 can run here.
    #[test]
    fn a_run_gate_reads_its_range_of_actions() {
        const T: ActionTypes = action_types(&types);
        assert!(runs(T, 0, 1) && runs(T, 3, 4) && runs(T, 1, 4));
        assert!(!runs(T, 1, 3) && !runs(T, 4, 128));
        assert!(runs(T, 0, 128));
        let last = ActionTypes {
            running: 1 << 127,
            ..T
        };
        assert!(runs(last, 127, 128) && runs(last, 0, 128) && !runs(last, 0, 127));
    }
}
