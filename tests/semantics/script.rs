//! A context whose leaves return planned statuses and that records every
//! call and every halt, so tests can step a tree tick by tick.

use bt::{Clock, ManualClock, Status};
use core::time::Duration;
use std::collections::{BTreeMap, VecDeque};

pub const S: Status = Status::Success;
pub const F: Status = Status::Failure;
pub const R: Status = Status::Running;
pub const K: Status = Status::Skipped;

#[derive(Default)]
pub struct Script {
    plans: BTreeMap<&'static str, VecDeque<Status>>,
    log: Vec<String>,
    /// A part of the context that `subtree(NAME, PLACE)` tests run on.
    pub arm: Arm,
    /// The time timed nodes read; tests move it with `advance_ms`.
    pub clock: ManualClock,
    /// Booleans that guards read, set by the test before each step.
    pub g: [bool; 4],
}

impl Clock for Script {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

#[derive(Default)]
pub struct Arm {
    pub log: Vec<String>,
    pub plan: VecDeque<Status>,
}

impl Arm {
    pub fn run(&mut self, leaf: &'static str) -> Status {
        self.log.push(leaf.to_owned());
        self.plan
            .pop_front()
            .unwrap_or_else(|| panic!("arm leaf `{leaf}` ticked with no status planned"))
    }
}

impl Script {
    pub fn new() -> Self {
        Self::default()
    }

    /// Plans the statuses `leaf` returns on its next ticks, in order.
    pub fn plan(&mut self, leaf: &'static str, statuses: &[Status]) -> &mut Self {
        self.plans
            .entry(leaf)
            .or_default()
            .extend(statuses.iter().copied());
        self
    }

    /// An action leaf: records the call, returns the next planned status.
    pub fn run(&mut self, leaf: &'static str) -> Status {
        self.log.push(leaf.to_owned());
        self.next(leaf)
    }

    /// A condition leaf: records the call, returns the next planned S or F.
    pub fn check(&mut self, leaf: &'static str) -> bool {
        self.log.push(format!("{leaf}?"));
        match self.next(leaf) {
            Status::Success => true,
            Status::Failure => false,
            other => panic!("condition `{leaf}` planned {other:?}; conditions are S or F"),
        }
    }

    /// An `#[on_halted]` hook: records the halt.
    pub fn halted(&mut self, leaf: &'static str) {
        self.log.push(format!("halt {leaf}"));
    }

    /// Moves the clock forward.
    pub fn advance_ms(&mut self, ms: u64) {
        self.clock.advance_ms(ms);
    }

    /// Records a hook or any other event by name.
    pub fn note(&mut self, event: &str) {
        self.log.push(event.to_owned());
    }

    /// The calls and halts since the last `take`, in order.
    pub fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.log)
    }

    /// Every planned status has been used.
    pub fn assert_plans_used(&self) {
        for (leaf, rest) in &self.plans {
            assert!(rest.is_empty(), "leaf `{leaf}` still has {rest:?} planned");
        }
    }

    fn next(&mut self, leaf: &'static str) -> Status {
        self.plans
            .get_mut(leaf)
            .and_then(VecDeque::pop_front)
            .unwrap_or_else(|| panic!("leaf `{leaf}` ticked with no status planned"))
    }
}

/// Asserts the log of calls since the last check.
#[macro_export]
macro_rules! calls {
    ($script:expr, [$($e:expr),* $(,)?]) => {{
        let expected: Vec<String> = vec![$(String::from($e)),*];
        assert_eq!($script.take(), expected);
    }};
}
