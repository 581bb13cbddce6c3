//! A scripted context: leaves return planned statuses and log every call,
//! halt and hook, so a test can step a tree tick by tick.

use bt::{Clock, ManualClock, Status};
use core::time::Duration;
use std::collections::{BTreeMap, VecDeque};

pub const S: Status = Status::Success;
pub const F: Status = Status::Failure;
pub const R: Status = Status::Running;
pub const K: Status = Status::Skipped;

#[derive(Default)]
pub struct Script {
    plans: BTreeMap<String, VecDeque<Status>>,
    pub log: Vec<String>,
    /// The part of the context `subtree(NAME, s.arm)` runs on.
    pub arm: Arm,
    pub clock: ManualClock,
    /// Booleans guards read.
    pub g: [bool; 4],
    /// What `switch(s.mode)` matches on.
    pub mode: u8,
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
    pub fn run(&mut self, leaf: &str) -> Status {
        self.log.push(leaf.to_owned());
        self.plan
            .pop_front()
            .unwrap_or_else(|| panic!("arm leaf `{leaf}` ticked with no status planned"))
    }
}

impl Script {
    pub fn plan(&mut self, leaf: &str, statuses: &[Status]) -> &mut Self {
        self.plans
            .entry(leaf.to_owned())
            .or_default()
            .extend(statuses.iter().copied());
        self
    }

    pub fn run(&mut self, leaf: &str) -> Status {
        self.log.push(leaf.to_owned());
        self.next(leaf)
    }

    pub fn check(&mut self, leaf: &str) -> bool {
        self.log.push(format!("{leaf}?"));
        match self.next(leaf) {
            Status::Success => true,
            Status::Failure => false,
            other => panic!("condition `{leaf}` planned {other:?}"),
        }
    }

    pub fn halted(&mut self, leaf: &str) {
        self.log.push(format!("halt {leaf}"));
    }

    pub fn note(&mut self, event: &str) {
        self.log.push(event.to_owned());
    }

    pub fn unused_plans(&self) -> Vec<String> {
        let left = self.plans.iter().filter(|(_, p)| !p.is_empty());
        left.map(|(leaf, p)| format!("{leaf}: {p:?}")).collect()
    }

    fn next(&mut self, leaf: &str) -> Status {
        self.plans
            .get_mut(leaf)
            .and_then(VecDeque::pop_front)
            .unwrap_or_else(|| panic!("leaf `{leaf}` ticked with no status planned"))
    }
}
