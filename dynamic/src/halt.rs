//! Halting (HALT-1): a node halts its running children top-down, resets
//! its own state as its row says, then runs its `#[on_halted]` hook and
//! reports the halt, as the generator's halt methods do (bt_codegen
//! `emit/halt.rs` and each kind's `halt_*`). A unit (a tree) halts as the
//! generated `halt_with` does (TICK-4, CUSTOM-4).

use crate::engine::{Engine, Frame, K, Masks, Op, RUNNING, Step, WDE_BRANCH, WDE_CONDITION};
use crate::inplace::Ob;
use bt_grammar::Count;

const START: u8 = 0;
const P1: u8 = 1;
const P2: u8 = 2;

impl<C: ?Sized> Engine<C> {
    /// One step of node `f.node`'s halt.
    pub(crate) fn halt_step<O: Ob>(&mut self, f: &mut Frame, ctx: &mut C, obs: &mut O) -> Step {
        let n = f.node as usize;
        let step = self.halt_kind(f, ctx, obs);
        if step != Step::Done(K) {
            return step;
        }
        if let Some(h) = self.hooks_of(n) {
            if h.has_guards() {
                self.state[n].guard = false;
            }
            if let Some(a) = h.on_halted {
                (self.acts[a as usize])(ctx);
            }
        }
        obs.on_halt(self.nodes[n].id as usize);
        Step::Done(K)
    }

    /// What halting does to the node's children and its own state.
    fn halt_kind<O: Ob>(&mut self, f: &mut Frame, ctx: &mut C, obs: &mut O) -> Step {
        let n = f.node as usize;
        let node = self.nodes[n];
        let slot = node.slot as usize;
        match node.op {
            // A cursor names the running child plus one.
            Op::Sequence
            | Op::Fallback
            | Op::ReactiveSequence
            | Op::ReactiveFallback
            | Op::Switch => {
                let cursor = self.state[n].a;
                self.halt_then(f, (cursor != 0).then(|| cursor - 1), |e| e.state[n].a = 0)
            }
            // SEQM-2: the place stays.
            Op::SequenceWithMemory => {
                let running = self.state[n].flag.then_some(self.state[n].a);
                self.halt_then(f, running, |e| e.state[n].flag = false)
            }
            Op::Parallel { .. } | Op::ParallelAll { .. } => self.halt_masked(f),
            // ITE-2: the phase names the child being ticked.
            Op::IfThenElse => {
                let phase = self.state[n].a;
                self.halt_then(f, Some(phase).filter(|&p| p < node.len), |e| {
                    e.state[n].a = 0
                })
            }
            Op::WhileDoElse => self.halt_while_do_else(f),
            Op::Sleep(_) => {
                self.state[n].start = None;
                Step::Done(K)
            }
            Op::Task => {
                let t = &mut self.tasks[slot];
                if t.running {
                    t.running = false;
                    t.task.on_halted(ctx);
                }
                Step::Done(K)
            }
            Op::Custom => {
                self.custom_halt(n, ctx, obs);
                Step::Done(K)
            }
            Op::Subtree if f.pc == START => {
                f.pc = P1;
                Step::Unit(slot as u32)
            }
            Op::Placed => {
                self.placed[slot].halt(ctx, obs);
                Step::Done(K)
            }
            Op::Condition | Op::Action | Op::AlwaysSuccess | Op::AlwaysFailure | Op::Subtree => {
                Step::Done(K)
            }
            _ => self.halt_decorator(f),
        }
    }

    /// A decorator halts its child where it runs, and resets what its row
    /// says (a count, a start time; never `run_once`'s outcome).
    fn halt_decorator(&mut self, f: &mut Frame) -> Step {
        let n = f.node as usize;
        match self.nodes[n].op {
            Op::Inverter | Op::ForceSuccess | Op::ForceFailure | Op::RunOnce { .. } => {
                self.halt_then(f, Some(0), |_| {})
            }
            Op::Repeat(c) | Op::Retry(c) => {
                let flag = self.state[n].flag;
                self.halt_then(f, flag.then_some(0), |e| {
                    e.state[n].flag = false;
                    if matches!(c, Count::Times(2..)) {
                        e.state[n].count = 0;
                    }
                })
            }
            Op::KeepRunningUntilFailure | Op::Delay(_) => {
                let flag = self.state[n].flag;
                self.halt_then(f, flag.then_some(0), |e| {
                    e.state[n].flag = false;
                    e.state[n].start = None;
                })
            }
            Op::Timeout(_) => self.halt_then(f, Some(0), |e| e.state[n].start = None),
            _ => Step::Done(K),
        }
    }

    /// Halts child `child` of the node if there is one, then `reset`s.
    fn halt_then(
        &mut self,
        f: &mut Frame,
        child: Option<u32>,
        reset: impl FnOnce(&mut Self),
    ) -> Step {
        if let Some(i) = child.filter(|_| f.pc == START) {
            f.pc = P1;
            return Step::Halt(self.kid(f.node as usize, i));
        }
        reset(self);
        Step::Done(K)
    }

    /// PAR-3: every running child, in order; then the masks are cleared.
    fn halt_masked(&mut self, f: &mut Frame) -> Step {
        let n = f.node as usize;
        let (len, slot) = (self.nodes[n].len, self.nodes[n].slot as usize);
        if f.pc != START {
            f.i += 1;
        }
        f.pc = P1;
        while f.i < len && !self.masks[slot].runs(f.i) {
            f.i += 1;
        }
        if f.i < len {
            return Step::Halt(self.kid(n, f.i));
        }
        self.masks[slot] = Masks::default();
        Step::Done(K)
    }

    /// WDE-1: the condition if it runs, then the running branch.
    fn halt_while_do_else(&mut self, f: &mut Frame) -> Step {
        let n = f.node as usize;
        if f.pc == START {
            f.a = self.state[n].a;
            if f.a & WDE_CONDITION != 0 {
                f.pc = P1;
                return Step::Halt(self.kid(n, 0));
            }
        }
        if f.pc != P2 {
            f.pc = P2;
            let branch = f.a & WDE_BRANCH;
            if branch == 1 || (branch == 2 && self.nodes[n].len == 3) {
                return Step::Halt(self.kid(n, branch));
            }
        }
        self.state[n].a = 0;
        Step::Done(K)
    }

    /// One step of unit `f.node`'s halt, the generated `halt_with`: its
    /// custom nodes that are idle are noted, its running root halted, its
    /// counts kept since a skip cleared, each of its subtrees halted as a
    /// tree, then the noted custom nodes get `on_halted` (CUSTOM-4).
    pub(crate) fn unit_step<O: Ob>(&mut self, f: &mut Frame, ctx: &mut C, obs: &mut O) -> Step {
        let u = f.node as usize;
        if f.pc == START {
            for i in self.units[u].customs.0..self.units[u].customs.1 {
                let slot = self.nodes[self.lists[i as usize] as usize].slot as usize;
                self.customs[slot].idle_at_halt = self.customs[slot].state != RUNNING;
            }
            f.pc = P1;
            if self.units[u].root_running {
                return Step::Halt(self.units[u].root);
            }
        }
        if f.pc == P1 {
            self.units[u].root_running = false;
            for i in self.units[u].counts.0..self.units[u].counts.1 {
                self.state[self.lists[i as usize] as usize].count = 0;
            }
            (f.pc, f.i) = (P2, self.units[u].subs.0);
        }
        while f.i < self.units[u].subs.1 {
            let s = self.nodes[self.lists[f.i as usize] as usize];
            f.i += 1;
            match s.op {
                Op::Subtree => return Step::Unit(s.slot),
                _ => self.placed[s.slot as usize].halt(ctx, obs),
            }
        }
        for i in self.units[u].customs.0..self.units[u].customs.1 {
            let slot = self.nodes[self.lists[i as usize] as usize].slot as usize;
            if self.customs[slot].idle_at_halt {
                self.custom_on_halted(slot, ctx);
            }
        }
        Step::Done(K)
    }
}
