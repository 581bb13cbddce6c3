use crate::{Clock, Status};
use core::time::Duration;

/// A stateful action, stored inline in the tree (`task(EXPR)`), with
/// BehaviorTree.CPP's StatefulActionNode lifecycle (semantics LEAF-3).
///
/// While the task is idle a tick calls [`on_start`](Task::on_start); while it
/// is running, [`on_running`](Task::on_running); and
/// [`on_halted`](Task::on_halted) runs only if it is halted while running.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a task for a tree on `{C}`",
    label = "`task(...)` needs a value whose type implements `bt::Task<{C}>`"
)]
pub trait Task<C: ?Sized> {
    /// Ticked while idle: start the work; `Running` if it goes on.
    fn on_start(&mut self, ctx: &mut C) -> Status;

    /// Ticked while running: continue the work.
    fn on_running(&mut self, ctx: &mut C) -> Status;

    /// Halted while running: cancel the work.
    fn on_halted(&mut self, ctx: &mut C) {
        let _ = ctx;
    }
}

/// Waits for a duration of the context's clock, then succeeds.
///
/// Unlike the `sleep(D)` node, the duration is a value chosen when the tree
/// is built, so it can come from configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Wait {
    duration: Duration,
    started: Duration,
}

impl Wait {
    /// A wait of `duration`.
    pub const fn new(duration: Duration) -> Self {
        Wait {
            duration,
            started: Duration::ZERO,
        }
    }

    /// A wait of `ms` milliseconds.
    pub const fn ms(ms: u64) -> Self {
        Self::new(Duration::from_millis(ms))
    }
}

impl<C: Clock + ?Sized> Task<C> for Wait {
    fn on_start(&mut self, ctx: &mut C) -> Status {
        self.started = ctx.now();
        if self.duration.is_zero() {
            Status::Success
        } else {
            Status::Running
        }
    }

    fn on_running(&mut self, ctx: &mut C) -> Status {
        if ctx.now().saturating_sub(self.started) >= self.duration {
            Status::Success
        } else {
            Status::Running
        }
    }
}

/// Runs for a number of ticks, then succeeds: a stand-in for work that takes
/// time, with no clock needed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ticks {
    total: u32,
    left: u32,
}

impl Ticks {
    /// Succeeds on the `n`th tick after it starts (at once for 0 or 1).
    pub const fn new(n: u32) -> Self {
        Ticks { total: n, left: 0 }
    }
}

// Impls marked `do_not_recommend` are not listed when a type lacks the
// trait: the trait's own message says what to do.
#[diagnostic::do_not_recommend]
impl<C: ?Sized> Task<C> for Ticks {
    fn on_start(&mut self, _: &mut C) -> Status {
        self.left = self.total.saturating_sub(1);
        if self.left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }

    fn on_running(&mut self, _: &mut C) -> Status {
        self.left = self.left.saturating_sub(1);
        if self.left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ManualClock;

    #[test]
    fn wait_succeeds_once_its_duration_has_passed() {
        let mut clock = ManualClock::new();
        let mut wait = Wait::ms(100);
        assert_eq!(wait.on_start(&mut clock), Status::Running);
        clock.advance_ms(99);
        assert_eq!(wait.on_running(&mut clock), Status::Running);
        clock.advance_ms(1);
        assert_eq!(wait.on_running(&mut clock), Status::Success);
        assert_eq!(Wait::ms(0).on_start(&mut clock), Status::Success);
    }

    #[test]
    fn ticks_counts_ticks() {
        let mut t = Ticks::new(3);
        let statuses = [
            t.on_start(&mut ()),
            t.on_running(&mut ()),
            t.on_running(&mut ()),
        ];
        assert_eq!(
            statuses,
            [Status::Running, Status::Running, Status::Success]
        );
        assert_eq!(Ticks::new(1).on_start(&mut ()), Status::Success);
    }
}
