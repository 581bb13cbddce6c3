use core::time::Duration;

/// The context's time, for `delay`, `timeout` and `sleep` (DESIGN section 4).
///
/// Only trees that use a timed node need it. It must be monotonic: time
/// never goes backwards (if it does, elapsed time counts as zero).
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a `bt::Clock`, but this tree has a node that reads the time",
    label = "this node reads the time from the context",
    note = "`delay`, `timeout` and `sleep` need the context to implement `bt::Clock`; \
            a `bt::ManualClock` field serves tests and simulations"
)]
pub trait Clock {
    /// The time since any fixed origin.
    fn now(&self) -> Duration;
}

// Impls marked `do_not_recommend` are not listed when a type lacks the
// trait: the trait's own message says what to do.
#[diagnostic::do_not_recommend]
impl<C: Clock + ?Sized> Clock for &C {
    #[inline]
    fn now(&self) -> Duration {
        (**self).now()
    }
}

#[diagnostic::do_not_recommend]
impl<C: Clock + ?Sized> Clock for &mut C {
    #[inline]
    fn now(&self) -> Duration {
        (**self).now()
    }
}

/// A clock that moves only when told to: deterministic time for tests and
/// simulations.
///
/// ```
/// use bt_runtime::{Clock, ManualClock};
/// use core::time::Duration;
///
/// let mut clock = ManualClock::new();
/// clock.advance(Duration::from_millis(250));
/// assert_eq!(clock.now(), Duration::from_millis(250));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ManualClock {
    now: Duration,
}

impl ManualClock {
    /// A clock at time zero.
    pub const fn new() -> Self {
        ManualClock {
            now: Duration::ZERO,
        }
    }

    /// A clock at `now`.
    pub const fn at(now: Duration) -> Self {
        ManualClock { now }
    }

    /// Moves the clock forward by `by`.
    pub fn advance(&mut self, by: Duration) {
        self.now = self.now.saturating_add(by);
    }

    /// Moves the clock forward by `ms` milliseconds.
    pub fn advance_ms(&mut self, ms: u64) {
        self.advance(Duration::from_millis(ms));
    }

    /// Sets the time; it should not go backwards.
    pub fn set(&mut self, now: Duration) {
        self.now = now;
    }
}

#[diagnostic::do_not_recommend]
impl Clock for ManualClock {
    #[inline]
    fn now(&self) -> Duration {
        self.now
    }
}
