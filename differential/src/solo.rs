//! One engine alone, watched for the halt invariants: after a halt of the
//! tree, and after the root completes, no action or task is left running
//! (HALT-2, TICK-3); only a running leaf is halted (HALT-1); the task
//! protocol holds (LEAF-3).

use crate::script::{Call, Mark, Script};
use crate::twin::{MAX_PASSES, Op, plan};
use bt::{NodeId, NodeKind, Observer, Status};
use bt_dynamic::DynTree;
use std::collections::BTreeSet;

/// An observer that knows which action and task nodes are running: those
/// whose last result was `Running`, not halted since.
#[derive(Debug)]
pub struct Tracker {
    leaf: Vec<bool>,
    /// The running leaves.
    pub running: BTreeSet<NodeId>,
    /// What went wrong, in order.
    pub violations: Vec<String>,
    passes: u32,
}

impl Tracker {
    /// A tracker of the nodes of `kinds`, indexed by node id.
    pub fn new(kinds: impl IntoIterator<Item = NodeKind>) -> Self {
        let leaf = kinds
            .into_iter()
            .map(|k| matches!(k, NodeKind::Action | NodeKind::Task))
            .collect();
        Tracker {
            leaf,
            running: BTreeSet::new(),
            violations: Vec::new(),
            passes: 0,
        }
    }
}

impl Observer for Tracker {
    fn on_tick(&mut self) {
        self.passes = 0;
    }
    fn on_enter(&mut self, node: NodeId) {
        if node == 0 {
            self.passes += 1;
            assert!(self.passes <= MAX_PASSES, "a tick that never returns");
        }
    }
    fn on_result(&mut self, node: NodeId, status: Status) {
        if !self.leaf[node] {
            return;
        }
        if status == Status::Running {
            self.running.insert(node);
        } else {
            self.running.remove(&node);
        }
    }
    fn on_halt(&mut self, node: NodeId) {
        if self.leaf[node] && !self.running.remove(&node) {
            self.violations
                .push(format!("leaf {node} halted while not running"));
        }
    }
}

/// What a solo drive did.
#[derive(Clone, Copy, Default, Debug)]
pub struct Solo {
    /// Ticks made.
    pub ticks: u64,
    /// Halts made.
    pub halts: u64,
    /// Ticks whose root completed.
    pub completions: u64,
}

/// Drives `tree` over a script of `script_seed` by `plan(drive_seed,
/// steps)`, ticking with a [`Tracker`]; the first breach of an invariant
/// is an error, with the step it happened at.
pub fn drive(
    tree: &mut DynTree<Script>,
    script_seed: u64,
    drive_seed: u64,
    steps: usize,
) -> Result<Solo, String> {
    let mut s = Script::new(script_seed);
    let mut t = Tracker::new(tree.nodes().iter().map(|n| n.kind));
    let mut solo = Solo::default();
    for (i, op) in plan(drive_seed, steps).into_iter().enumerate() {
        let from = s.mark();
        let settled = match op {
            Op::Advance(ms) => {
                s.advance_ms(ms);
                continue;
            }
            // Without events, the tracker would not know what runs.
            Op::Tick | Op::TickOnce | Op::TickPlain => {
                tree.tick_with(&mut s, &mut t) != Status::Running
            }
            Op::Halt | Op::HaltPlain => {
                tree.halt_with(&mut s, &mut t);
                solo.halts += 1;
                true
            }
        };
        if !matches!(op, Op::Halt | Op::HaltPlain) {
            solo.ticks += 1;
            solo.completions += u64::from(settled);
        }
        check(&s, from, &t, settled).map_err(|e| format!("step {i} ({op:?}): {e}"))?;
    }
    Ok(solo)
}

/// The invariants after a step whose calls start at `from`; `settled` if
/// nothing may run now.
fn check(s: &Script, from: Mark, t: &Tracker, settled: bool) -> Result<(), String> {
    if let Some(v) = t.violations.first() {
        return Err(v.clone());
    }
    if let Some(Call::Violation(v)) = s
        .since(from)
        .iter()
        .find(|c| matches!(c, Call::Violation(_)))
    {
        return Err(format!("task protocol: {v:?}"));
    }
    if settled {
        if !t.running.is_empty() {
            return Err(format!("leaves left running: {:?}", t.running));
        }
        if let Some(left) = s.tasks_left() {
            return Err(format!("tasks left running: {left}"));
        }
    }
    Ok(())
}
