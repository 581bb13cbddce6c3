//! A scripted context: leaves return planned statuses and log every call,
//! halt and hook, so a test can step a tree tick by tick. A registry for
//! any text over it is built by reading the text's leaves.

use bt::{Clock, ManualClock, Status, Task};
use bt_dynamic::Registry;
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
    pub fn plan(&mut self, leaf: &str, statuses: &[Status]) {
        self.plans
            .entry(leaf.to_owned())
            .or_default()
            .extend(statuses.iter().copied());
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

/// A stateful action that logs its lifecycle; its statuses come from the
/// plan of its name.
pub struct Step {
    name: &'static str,
}

impl Step {
    pub fn new(name: &'static str) -> Self {
        Step { name }
    }
}

impl Task<Script> for Step {
    fn on_start(&mut self, s: &mut Script) -> Status {
        s.note(&format!("{} start", self.name));
        s.next(self.name)
    }
    fn on_running(&mut self, s: &mut Script) -> Status {
        s.note(&format!("{} running", self.name));
        s.next(self.name)
    }
    fn on_halted(&mut self, s: &mut Script) {
        s.halted(self.name);
    }
}

/// The string literal of a call `prefix"X")`, if `key` is one.
fn literal<'k>(key: &'k str, prefix: &str) -> Option<&'k str> {
    key.strip_prefix(prefix)?
        .strip_prefix('"')?
        .strip_suffix("\")")
}

/// The registry of every leaf `text` names, read off the fragments:
/// `s.run("X")`, `s.check("X")`, `s.halted("X")`, `s.note("X")`, `s.g[N]`,
/// `!s.g[N]`, `task(Step::new("X"))`, the place `s.arm` and its
/// `arm.run("X")`; with the context's clock.
pub fn registry(text: &str) -> Registry<Script> {
    let parsed = bt_grammar::parse(text);
    assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
    let mut reg = Registry::<Script>::new().with_clock();
    let mut arm = Registry::<Arm>::new();
    for f in fragments(&parsed.file, text) {
        let key = bt_grammar::leaf_key(f);
        let leaked: &'static str = Box::leak(key.clone().into_boxed_str());
        if let Some(x) = literal(&key, "s.run(").map(leak) {
            reg = reg.action(leaked, move |s: &mut Script| s.run(x));
        } else if let Some(x) = literal(&key, "s.check(").map(leak) {
            reg = reg.condition_mut(leaked, move |s: &mut Script| s.check(x));
        } else if let Some(x) = literal(&key, "s.halted(").map(leak) {
            reg = reg.action(leaked, move |s: &mut Script| s.halted(x));
        } else if let Some(x) = literal(&key, "s.note(").map(leak) {
            reg = reg.action(leaked, move |s: &mut Script| s.note(x));
        } else if let Some(x) = literal(&key, "Step::new(").map(leak) {
            reg = reg.task(leaked, move || Step::new(x));
        } else if let Some(x) = literal(&key, "arm.run(").map(leak) {
            arm = arm.action(leaked, move |a: &mut Arm| a.run(x));
        } else if let Some(i) = guard(&key, "s.g[") {
            reg = reg.condition(leaked, move |s: &Script| s.g[i]);
        } else if let Some(i) = guard(&key, "!s.g[") {
            reg = reg.condition(leaked, move |s: &Script| !s.g[i]);
        }
    }
    reg.condition("true", |_: &Script| true)
        .condition("false", |_: &Script| false)
        .place("s.arm", |s: &mut Script| &mut s.arm, arm)
}

fn leak(s: &str) -> &'static str {
    Box::leak(s.to_owned().into_boxed_str())
}

fn guard(key: &str, prefix: &str) -> Option<usize> {
    key.strip_prefix(prefix)?.strip_suffix(']')?.parse().ok()
}

/// Every Rust fragment of the file's leaves and hooks.
fn fragments<'t>(file: &bt_grammar::File, text: &'t str) -> Vec<&'t str> {
    use bt_grammar::NodeKind as N;
    let mut out = Vec::new();
    let mut stack: Vec<&bt_grammar::Node> =
        file.trees.iter().filter_map(|t| t.root.as_ref()).collect();
    while let Some(n) = stack.pop() {
        out.extend(n.hooks.iter().map(|h| h.expr.inner.text(text)));
        match &n.kind {
            N::Condition(f) | N::Action(f) | N::Task(f) => out.push(f.inner.text(text)),
            _ => {}
        }
        stack.extend(n.child_nodes());
    }
    out
}
