use crate::{Status, StatusSet};

/// Converts the value of an `action(...)` into a [`Status`] (semantics LEAF-2).
///
/// `Status` passes through, `bool` is Success or Failure, and `()` is Success,
/// so a plain method that returns nothing is an action that always succeeds.
///
/// [`CAN_RUN`](IntoStatus::CAN_RUN) says whether a value of the type can ever
/// be `Running`. The generated code asks it at compile time, so a tree whose
/// actions can never run stores no cursor and reads none.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a valid action result",
    label = "this action returns `{Self}`",
    note = "an `action(...)` must evaluate to `bt::Status`, `bool` or `()`"
)]
pub trait IntoStatus {
    /// Whether a value of this type can convert to [`Status::Running`].
    const CAN_RUN: bool;

    /// Every status a value of this type can convert to. The lints read it
    /// at compile time: an action returning `()` always succeeds, so a
    /// `fallback` child after it is never ticked. The default is what
    /// `CAN_RUN` allows.
    const RESULTS: StatusSet = if Self::CAN_RUN {
        StatusSet::ANY
    } else {
        StatusSet::DONE
    };

    /// The status this value stands for.
    fn into_status(self) -> Status;
}

// Impls marked `do_not_recommend` are not listed when a type lacks the
// trait: the trait's own message says what to do.
#[diagnostic::do_not_recommend]
impl IntoStatus for Status {
    const CAN_RUN: bool = true;
    #[inline(always)]
    fn into_status(self) -> Status {
        self
    }
}

#[diagnostic::do_not_recommend]
impl IntoStatus for bool {
    const CAN_RUN: bool = false;
    #[inline(always)]
    fn into_status(self) -> Status {
        if self {
            Status::Success
        } else {
            Status::Failure
        }
    }
}

#[diagnostic::do_not_recommend]
impl IntoStatus for () {
    const CAN_RUN: bool = false;
    const RESULTS: StatusSet = StatusSet::SUCCESS;
    #[inline(always)]
    fn into_status(self) -> Status {
        Status::Success
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // LEAF-2: Status as is, bool as S/F, () as S.
    #[test]
    fn action_values_convert() {
        assert_eq!(false.into_status(), Status::Failure);
        assert_eq!(true.into_status(), Status::Success);
        assert_eq!(().into_status(), Status::Success);
        assert_eq!(Status::Running.into_status(), Status::Running);
        const FLAGS: [bool; 3] = [<() as IntoStatus>::CAN_RUN, bool::CAN_RUN, Status::CAN_RUN];
        assert_eq!(FLAGS, [false, false, true]);
    }
}
