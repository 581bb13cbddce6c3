//! Ticking, one resumable step per node kind. Each step is the code the
//! code generator writes for its kind (bt_codegen `emit/kinds`, cited by
//! row), cut where it ticks or halts a child: the frame's `pc` says where
//! to resume, its fields hold the locals the generated code keeps.

use crate::engine::{Engine, F, Frame, K, Kid, Masks, Op, R, S, Step, WDE_BRANCH, WDE_CONDITION};
use crate::inplace::Ob;
use crate::registry::Selector;
use bt_grammar::Count;
use bt_runtime::Status;
use std::time::Duration;

/// The frame has not begun: report the entry, try the guards.
const ENTER: u8 = 0;
/// The node's `#[while_]` halted it: it returns Skipped.
const HALTED_SELF: u8 = 1;
/// The kind's own code begins.
const BODY: u8 = 2;
/// Resume points of the kinds' code.
const P3: u8 = 3;
const P4: u8 = 4;
const P5: u8 = 5;
const P6: u8 = 6;

/// What the guards decide (GUARD-1, GUARD-2).
enum Gate {
    Pass,
    Exit(Status),
    HaltSelf,
}

/// A sequence's or fallback's child result: whether the node stops at it.
/// A `go` result moves on and means not every child was skipped.
fn stops(status: Status, go: Status, skipped: &mut bool) -> bool {
    if status == go {
        *skipped = false;
        false
    } else {
        status != K
    }
}

impl<C: ?Sized> Engine<C> {
    /// One step of a node's tick: its events, guards and hooks around the
    /// kind's own code (the generator's `tick` and `guarded`).
    pub(crate) fn tick_step<O: Ob>(
        &mut self,
        f: &mut Frame,
        input: Status,
        ctx: &mut C,
        obs: &mut O,
        wake: &mut bool,
    ) -> Step {
        let n = f.node as usize;
        match f.pc {
            ENTER => {
                obs.on_enter(self.nodes[n].id as usize);
                match self.gate(n, ctx) {
                    Gate::Pass => f.pc = BODY,
                    Gate::Exit(status) => return self.finish(n, status, ctx, obs),
                    Gate::HaltSelf => {
                        f.pc = HALTED_SELF;
                        return Step::Halt(f.node);
                    }
                }
            }
            HALTED_SELF => return self.finish(n, K, ctx, obs),
            _ => {}
        }
        match self.body(f, input, ctx, obs, wake) {
            Step::Done(status) => self.finish(n, status, ctx, obs),
            other => other,
        }
    }

    /// Child `i` of node `n` ticked in place if it can be (`inplace.rs`);
    /// otherwise the node to tick in a frame.
    #[inline]
    fn in_place<O: Ob>(
        &mut self,
        n: usize,
        i: u32,
        ctx: &mut C,
        obs: &mut O,
    ) -> Result<Status, u32> {
        match self.child(n, i) {
            Kid { run: Some(r), .. } => Ok(obs.tick(&**r, ctx)),
            k => Err(k.node),
        }
    }

    /// GUARD-1 while the node is idle; GUARD-2's `while_` while it runs.
    fn gate(&mut self, n: usize, ctx: &mut C) -> Gate {
        let Some(h) = self.hooks_of(n).filter(|h| h.has_guards()) else {
            return Gate::Pass;
        };
        let holds = |c: Option<u32>, ctx: &mut C| c.map(|c| (self.conds[c as usize])(ctx));
        if !self.state[n].guard {
            if holds(h.failure_if, ctx) == Some(true) {
                return Gate::Exit(F);
            }
            if holds(h.success_if, ctx) == Some(true) {
                return Gate::Exit(S);
            }
            if holds(h.skip_if, ctx) == Some(true) || holds(h.while_, ctx) == Some(false) {
                return Gate::Exit(K);
            }
        } else if holds(h.while_, ctx) == Some(false) {
            return Gate::HaltSelf;
        }
        Gate::Pass
    }

    /// The node's result: whether it runs under its guards, its completion
    /// hooks (HOOK-1), its `on_result`.
    fn finish<O: Ob>(&mut self, n: usize, g: Status, ctx: &mut C, obs: &mut O) -> Step {
        if let Some(h) = self.hooks_of(n) {
            if h.has_guards() {
                self.state[n].guard = g == R;
            }
            let hooks = match g {
                Status::Success => [h.on_success, h.post],
                Status::Failure => [h.on_failure, h.post],
                _ => [None, None],
            };
            for a in hooks.into_iter().flatten() {
                (self.acts[a as usize])(ctx);
            }
        }
        obs.on_result(self.nodes[n].id as usize, g);
        Step::Done(g)
    }

    /// The kind's own code.
    fn body<O: Ob>(
        &mut self,
        f: &mut Frame,
        input: Status,
        ctx: &mut C,
        obs: &mut O,
        wake: &mut bool,
    ) -> Step {
        let n = f.node as usize;
        let slot = self.nodes[n].slot as usize;
        match self.nodes[n].op {
            Op::Sequence => self.sequence(f, input, S, ctx, obs),
            Op::Fallback => self.sequence(f, input, F, ctx, obs),
            Op::SequenceWithMemory => self.sequence_with_memory(f, input, wake),
            Op::ReactiveSequence => self.reactive(f, input, S, ctx, obs),
            Op::ReactiveFallback => self.reactive(f, input, F, ctx, obs),
            Op::Parallel { .. } | Op::ParallelAll { .. } => self.parallel(f, input),
            Op::IfThenElse => self.if_then_else(f, input),
            Op::WhileDoElse => self.while_do_else(f, input),
            Op::Switch => self.switch(f, input, ctx),
            Op::Custom => Step::Done(self.custom_tick(n, ctx, obs, wake)),
            Op::Placed => Step::Done(self.placed[slot].pass(ctx, obs, wake)),
            Op::Subtree => self.subtree(f, input),
            Op::Condition => Step::Done(if (self.conds[slot])(ctx) { S } else { F }),
            Op::Action => Step::Done((self.acts[slot])(ctx)),
            Op::Task => Step::Done(self.task(slot, ctx)),
            Op::AlwaysSuccess => Step::Done(S),
            Op::AlwaysFailure => Step::Done(F),
            Op::Sleep(ms) => Step::Done(self.sleep(n, ms, ctx)),
            _ => self.decorator(f, input, ctx, wake),
        }
    }

    /// SEQ-1 and FB-1: from the child the cursor names (the running child
    /// plus one, 0 when idle); `go` moves on, anything else but Skipped
    /// stops. Children that can be are ticked in place, in one loop.
    fn sequence<O: Ob>(
        &mut self,
        f: &mut Frame,
        mut input: Status,
        go: Status,
        ctx: &mut C,
        obs: &mut O,
    ) -> Step {
        let n = f.node as usize;
        if f.pc == BODY {
            let from = self.state[n].a;
            // A resumed sequence has seen its earlier children finish.
            f.flags = u8::from(from <= 1);
            f.i = from.saturating_sub(1);
            f.pc = P3;
            match self.in_place(n, f.i, ctx, obs) {
                Ok(status) => input = status,
                Err(c) => return Step::Tick(c),
            }
        }
        let len = self.nodes[n].len;
        loop {
            let mut skipped = f.flags != 0;
            if stops(input, go, &mut skipped) {
                self.state[n].a = if input == R { f.i + 1 } else { 0 };
                return Step::Done(input);
            }
            f.flags = u8::from(skipped);
            f.i += 1;
            if f.i >= len {
                self.state[n].a = 0;
                return Step::Done(if skipped { K } else { go });
            }
            match self.in_place(n, f.i, ctx, obs) {
                Ok(status) => input = status,
                Err(c) => return Step::Tick(c),
            }
        }
    }

    /// SEQM-1 to SEQM-3 (the runtime's `Memory`): the place survives
    /// failures and halts; after a child that succeeded synchronously, when
    /// more remain, the node yields. `a` is the place, `flag` whether the
    /// child there runs.
    fn sequence_with_memory(&mut self, f: &mut Frame, input: Status, wake: &mut bool) -> Step {
        let n = f.node as usize;
        let len = self.nodes[n].len;
        if f.pc == BODY {
            let st = self.state[n];
            (f.a, f.b, f.flags) = (st.a, u32::from(st.flag), u8::from(st.a == 0));
            f.i = st.a;
            f.pc = P3;
            return Step::Tick(self.kid(n, f.i));
        }
        let (from, resumed) = (f.a, f.b != 0);
        match input {
            Status::Success => {
                f.flags = 0;
                if f.i + 1 < len && !(from == f.i && resumed) {
                    (self.state[n].a, self.state[n].flag) = (f.i + 1, false);
                    *wake = true;
                    return Step::Done(R);
                }
            }
            Status::Skipped => {}
            other => {
                (self.state[n].a, self.state[n].flag) = (f.i, other == R);
                return Step::Done(other);
            }
        }
        f.i += 1;
        if f.i < len {
            return Step::Tick(self.kid(n, f.i));
        }
        (self.state[n].a, self.state[n].flag) = (0, false);
        Step::Done(if f.flags != 0 { K } else { S })
    }

    /// RSEQ-1, RSEQ-2, RFB-1: from child 0 on every tick; a later child
    /// left running is halted once, after the child that stopped the node.
    /// `a` is the running child plus one, `b` the child that stopped it.
    /// Children that can be are ticked and halted in place.
    fn reactive<O: Ob>(
        &mut self,
        f: &mut Frame,
        mut input: Status,
        go: Status,
        ctx: &mut C,
        obs: &mut O,
    ) -> Step {
        let n = f.node as usize;
        match f.pc {
            BODY => {
                (f.a, f.flags, f.i, f.pc) = (self.state[n].a, 1, 0, P3);
                match self.in_place(n, 0, ctx, obs) {
                    Ok(status) => input = status,
                    Err(c) => return Step::Tick(c),
                }
            }
            P3 => {}
            _ => return self.reactive_end(f),
        }
        let len = self.nodes[n].len;
        loop {
            let mut skipped = f.flags != 0;
            if stops(input, go, &mut skipped) {
                (f.b, f.r) = (f.i + 1, input);
                break;
            }
            f.flags = u8::from(skipped);
            if f.a == f.i + 1 {
                f.a = 0;
            }
            f.i += 1;
            if f.i >= len {
                (f.b, f.r) = (0, if skipped { K } else { go });
                break;
            }
            match self.in_place(n, f.i, ctx, obs) {
                Ok(status) => input = status,
                Err(c) => return Step::Tick(c),
            }
        }
        if f.a != 0 && f.a != f.b {
            match self.child(n, f.a - 1) {
                Kid { run: Some(r), .. } => obs.halt(&**r, ctx),
                k => {
                    f.pc = P4;
                    return Step::Halt(k.node);
                }
            }
        }
        self.reactive_end(f)
    }

    /// The reactive node's result, its running child noted.
    #[inline]
    fn reactive_end(&mut self, f: &Frame) -> Step {
        self.state[f.node as usize].a = if f.r == R { f.b } else { 0 };
        Step::Done(f.r)
    }

    /// PAR-1 to PAR-3, PALL-1, DIV-2, DIV-3: the children not yet completed
    /// in this activation are ticked in order, the thresholds checked after
    /// each; a result halts the running children once and clears the masks.
    /// `a` counts the children skipped in this tick.
    fn parallel(&mut self, f: &mut Frame, input: Status) -> Step {
        let n = f.node as usize;
        let (len, slot) = (self.nodes[n].len, self.nodes[n].slot as usize);
        match f.pc {
            BODY => (f.a, f.i) = (0, 0),
            P3 => {
                f.a += self.masks[slot].record(f.i, input);
                if let Some(r) = self.verdict(n, f.a) {
                    return self.parallel_end(f, r);
                }
                f.i += 1;
            }
            _ => {
                f.i += 1;
                return self.parallel_halt(f);
            }
        }
        while f.i < len && !self.masks[slot].pending(f.i) {
            f.i += 1;
        }
        if f.i < len {
            f.pc = P3;
            return Step::Tick(self.kid(n, f.i));
        }
        let m = self.masks[slot];
        let r = match self.nodes[n].op {
            _ if f.a == len => K,
            Op::Parallel {
                success,
                relative: false,
                ..
            } if m.unreachable(success) => F,
            Op::ParallelAll { max_failures } => m.all_done(len, max_failures, f.a).unwrap_or(R),
            _ => R,
        };
        self.parallel_end(f, r)
    }

    /// PAR-2's checks after a child of a `parallel` (none for `parallel_all`).
    fn verdict(&self, n: usize, skipped: u32) -> Option<Status> {
        let m = &self.masks[self.nodes[n].slot as usize];
        match self.nodes[n].op {
            Op::Parallel {
                success,
                failure,
                relative,
            } => m.verdict(self.nodes[n].len, success, failure, relative, skipped),
            _ => None,
        }
    }

    fn parallel_end(&mut self, f: &mut Frame, r: Status) -> Step {
        if !r.is_completed() {
            return Step::Done(r);
        }
        (f.r, f.i, f.pc) = (r, 0, P4);
        self.parallel_halt(f)
    }

    /// Halts the running children from `f.i` on, one per step, then clears.
    fn parallel_halt(&mut self, f: &mut Frame) -> Step {
        let n = f.node as usize;
        let (len, slot) = (self.nodes[n].len, self.nodes[n].slot as usize);
        while f.i < len && !self.masks[slot].runs(f.i) {
            f.i += 1;
        }
        if f.i < len {
            return Step::Halt(self.kid(n, f.i));
        }
        self.masks[slot] = Masks::default();
        Step::Done(f.r)
    }

    /// ITE-1, ITE-2, DIV-1: `a` is the phase, 0 while the condition is
    /// ticked, else the branch (1 `then`, 2 `else`).
    fn if_then_else(&mut self, f: &mut Frame, input: Status) -> Step {
        let n = f.node as usize;
        match f.pc {
            BODY => {
                f.a = self.state[n].a;
                f.pc = if f.a == 0 { P3 } else { P4 };
                return Step::Tick(self.kid(n, f.a));
            }
            P3 => match input {
                Status::Success => f.a = 1,
                Status::Failure if self.nodes[n].len == 3 => f.a = 2,
                other => return Step::Done(other),
            },
            _ => {
                self.state[n].a = if input == R { f.a } else { 0 };
                return Step::Done(input);
            }
        }
        f.pc = P4;
        Step::Tick(self.kid(n, f.a))
    }

    /// WDE-1, DIV-1: the state's low bits name the running branch (1 `do`,
    /// 2 `else`), bit 4 says the condition runs. `a` is the branch that ran,
    /// `b` the one chosen.
    fn while_do_else(&mut self, f: &mut Frame, input: Status) -> Step {
        let n = f.node as usize;
        let three = self.nodes[n].len == 3;
        match f.pc {
            BODY => {
                (f.a, f.pc) = (self.state[n].a & WDE_BRANCH, P3);
                return Step::Tick(self.kid(n, 0));
            }
            P3 => return self.while_do_else_chose(f, input, three),
            P4 => {
                self.state[n].a = if input == R { f.b } else { 0 };
                return Step::Done(input);
            }
            P5 => {
                self.state[n].a = 0;
                return Step::Done(f.r);
            }
            _ => {}
        }
        // P6: the other branch was halted; the chosen one is ticked.
        f.pc = P4;
        Step::Tick(self.kid(n, f.b))
    }

    /// The condition's result: which branch to halt and which to tick.
    fn while_do_else_chose(&mut self, f: &mut Frame, input: Status, three: bool) -> Step {
        let n = f.node as usize;
        let branch = f.a;
        let halt = |f: &mut Frame, which: u32, pc: u8| {
            f.pc = pc;
            which
        };
        let to_halt = match input {
            Status::Running => {
                self.state[n].a = branch | WDE_CONDITION;
                return Step::Done(R);
            }
            Status::Skipped => {
                f.r = K;
                (branch != 0 && (branch == 1 || three)).then(|| halt(f, branch, P5))
            }
            Status::Success => {
                f.b = 1;
                (branch == 2).then(|| halt(f, 2, P6))
            }
            Status::Failure if three => {
                f.b = 2;
                (branch == 1).then(|| halt(f, 1, P6))
            }
            Status::Failure => {
                f.r = F;
                (branch == 1).then(|| halt(f, 1, P5))
            }
        };
        match to_halt {
            Some(which) => Step::Halt(self.kid(n, which)),
            None if input == K || (input == F && !three) => {
                self.state[n].a = 0;
                Step::Done(f.r)
            }
            None => {
                f.pc = P4;
                Step::Tick(self.kid(n, f.b))
            }
        }
    }

    /// SW-1: the selector picks the arm; a running arm that is not the one
    /// chosen is halted first. `a` is the chosen arm plus one (0: none, and
    /// the node fails, halting the arm that ran).
    fn switch(&mut self, f: &mut Frame, input: Status, ctx: &mut C) -> Step {
        let n = f.node as usize;
        match f.pc {
            BODY => {
                let running = self.state[n].a;
                f.a = self
                    .select(self.nodes[n].slot as usize, ctx)
                    .map_or(0, |i| i + 1);
                if running != 0 && running != f.a {
                    f.pc = P3;
                    return Step::Halt(self.kid(n, running - 1));
                }
            }
            P3 => {}
            _ => {
                self.state[n].a = if input == R { f.a } else { 0 };
                return Step::Done(input);
            }
        }
        if f.a == 0 {
            self.state[n].a = 0;
            return Step::Done(F);
        }
        f.pc = P4;
        Step::Tick(self.kid(n, f.a - 1))
    }

    /// The arm switch `slot`'s selector picks, if any.
    fn select(&self, slot: usize, ctx: &mut C) -> Option<u32> {
        let sw = &self.switches[slot];
        match &sw.select {
            Selector::Index(select) => {
                let i = select(ctx);
                (i < sw.patterns.len()).then_some(i as u32)
            }
            Selector::Key(select) => {
                let key = select(ctx);
                let same = |p: &String| p == key || same_tokens(p, key);
                let found = sw.patterns.iter().position(same);
                found.map(|i| i as u32).or(sw.wildcard)
            }
        }
    }

    /// SUB-1: the subtree's root is ticked; its tree records whether it runs.
    fn subtree(&mut self, f: &mut Frame, input: Status) -> Step {
        let u = self.nodes[f.node as usize].slot as usize;
        if f.pc == BODY {
            f.pc = P3;
            return Step::Tick(self.units[u].root);
        }
        self.units[u].root_running = input == R;
        Step::Done(input)
    }

    /// LEAF-3: `on_start` from idle, `on_running` while running.
    fn task(&mut self, slot: usize, ctx: &mut C) -> Status {
        let t = &mut self.tasks[slot];
        let status = if t.running {
            t.task.on_running(ctx)
        } else {
            t.task.on_start(ctx)
        };
        t.running = status == R;
        status
    }

    /// LEAF-4: running until `ms` have passed since the first tick.
    fn sleep(&mut self, n: usize, ms: u64, ctx: &mut C) -> Status {
        if ms == 0 {
            return S;
        }
        let now = self.now(ctx);
        match self.state[n].start {
            None => {
                self.state[n].start = Some(now);
                R
            }
            Some(start) if now.saturating_sub(start) >= Duration::from_millis(ms) => {
                self.state[n].start = None;
                S
            }
            Some(_) => R,
        }
    }

    /// The decorators: INV, FORCE, REP, RETRY, KRUF, ONCE, DELAY, TIMEOUT.
    fn decorator(&mut self, f: &mut Frame, input: Status, ctx: &mut C, wake: &mut bool) -> Step {
        let n = f.node as usize;
        match self.nodes[n].op {
            Op::Repeat(count) => self.repeat(f, input, wake, count, true),
            Op::Retry(count) => self.repeat(f, input, wake, count, false),
            Op::Delay(ms) => self.delay(f, input, ctx, ms),
            Op::Timeout(ms) => self.timeout(f, input, ctx, ms),
            Op::RunOnce { then_skip } => self.run_once(f, input, then_skip),
            _ if f.pc == BODY => {
                f.pc = P3;
                Step::Tick(self.kid(n, 0))
            }
            Op::Inverter => Step::Done(match input {
                Status::Success => F,
                Status::Failure => S,
                other => other,
            }),
            Op::ForceSuccess | Op::ForceFailure if input.is_completed() => {
                Step::Done(if self.nodes[n].op == Op::ForceSuccess {
                    S
                } else {
                    F
                })
            }
            Op::KeepRunningUntilFailure => {
                self.state[n].flag = input == R;
                Step::Done(if input == F { F } else { R })
            }
            _ => Step::Done(input),
        }
    }

    /// REP-1, REP-2, RETRY-1, RETRY-2: the counted result (success for
    /// `repeat`, failure for `retry`) goes round again, in the same tick
    /// unless it came synchronously and more rounds remain: the node yields.
    fn repeat(
        &mut self,
        f: &mut Frame,
        input: Status,
        wake: &mut bool,
        count: Count,
        rep: bool,
    ) -> Step {
        let n = f.node as usize;
        let (counted, other) = if rep { (S, F) } else { (F, S) };
        let yields = matches!(count, Count::Forever | Count::Times(2..));
        if f.pc == BODY {
            if count == Count::Times(0) {
                return Step::Done(counted);
            }
            (f.flags, f.pc) = (u8::from(self.state[n].flag), P3);
            return Step::Tick(self.kid(n, 0));
        }
        let st = &mut self.state[n];
        match input {
            _ if input == counted => {
                if let Count::Times(limit) = count {
                    st.count += 1;
                    if st.count >= limit {
                        (st.count, st.flag) = (0, false);
                        return Step::Done(counted);
                    }
                }
                if yields {
                    if f.flags == 0 {
                        st.flag = false;
                        *wake = true;
                        return Step::Done(R);
                    }
                    f.flags = 0;
                }
                Step::Tick(self.kid(n, 0))
            }
            _ if input == other => {
                (st.count, st.flag) = (0, false);
                Step::Done(other)
            }
            status => {
                st.flag = status == R;
                Step::Done(status)
            }
        }
    }

    /// ONCE-1: `a` is 0 until the child completes, then 1 for success, 2
    /// for failure; halts leave it.
    fn run_once(&mut self, f: &mut Frame, input: Status, then_skip: bool) -> Step {
        let n = f.node as usize;
        if f.pc == BODY {
            return match self.state[n].a {
                0 => {
                    f.pc = P3;
                    Step::Tick(self.kid(n, 0))
                }
                _ if then_skip => Step::Done(K),
                1 => Step::Done(S),
                _ => Step::Done(F),
            };
        }
        match input {
            Status::Success => self.state[n].a = 1,
            Status::Failure => self.state[n].a = 2,
            _ => {}
        }
        Step::Done(input)
    }

    /// DELAY-1: the first tick notes the time; the child is ticked once the
    /// delay has passed, until it completes.
    fn delay(&mut self, f: &mut Frame, input: Status, ctx: &mut C, ms: u64) -> Step {
        let n = f.node as usize;
        if f.pc == BODY {
            let now = self.now(ctx);
            match self.state[n].start {
                None => {
                    self.state[n].start = Some(now);
                    return Step::Done(R);
                }
                Some(start) if now.saturating_sub(start) < Duration::from_millis(ms) => {
                    return Step::Done(R);
                }
                Some(_) => {}
            }
            f.pc = P3;
            return Step::Tick(self.kid(n, 0));
        }
        let st = &mut self.state[n];
        st.flag = input == R;
        if !st.flag {
            st.start = None;
        }
        Step::Done(input)
    }

    /// TIMEOUT-1: on the first tick at or past the deadline the child is
    /// halted, not ticked, and the node fails.
    fn timeout(&mut self, f: &mut Frame, input: Status, ctx: &mut C, ms: u64) -> Step {
        let n = f.node as usize;
        match f.pc {
            BODY => {
                let now = self.now(ctx);
                match self.state[n].start {
                    None => self.state[n].start = Some(now),
                    Some(start) if now.saturating_sub(start) >= Duration::from_millis(ms) => {
                        f.pc = P4;
                        return Step::Halt(self.kid(n, 0));
                    }
                    Some(_) => {}
                }
                f.pc = P3;
                Step::Tick(self.kid(n, 0))
            }
            P3 => {
                if input != R {
                    self.state[n].start = None;
                }
                Step::Done(input)
            }
            _ => {
                self.state[n].start = None;
                Step::Done(F)
            }
        }
    }
}

/// Whether two texts are the same once whitespace is left out, so that a
/// selector may return a pattern spaced otherwise; allocates nothing.
fn same_tokens(a: &str, b: &str) -> bool {
    let mut a = a.chars().filter(|c| !c.is_whitespace());
    let mut b = b.chars().filter(|c| !c.is_whitespace());
    loop {
        match (a.next(), b.next()) {
            (None, None) => return true,
            (x, y) if x != y => return false,
            _ => {}
        }
    }
}

impl Masks {
    /// Whether child `i` has not completed in this activation.
    pub(crate) fn pending(&self, i: u32) -> bool {
        self.done >> i & 1 == 0
    }

    /// Whether child `i` returned Running on its last tick.
    pub(crate) fn runs(&self, i: u32) -> bool {
        self.running >> i & 1 != 0
    }

    /// Records child `i`'s status; 1 if it was skipped.
    pub(crate) fn record(&mut self, i: u32, status: Status) -> u32 {
        let bit = 1u128 << i;
        match status {
            Status::Success => {
                self.done |= bit;
                self.ok |= bit;
                self.running &= !bit;
            }
            Status::Failure => {
                self.done |= bit;
                self.running &= !bit;
            }
            Status::Running => self.running |= bit,
            Status::Skipped => {
                self.running &= !bit;
                return 1;
            }
        }
        0
    }

    /// PAR-2: success once the successes reach `success` (counting the
    /// children skipped in this tick where the threshold was written
    /// negative and not every child was skipped), failure once the failures
    /// reach `failure` or success is out of reach.
    pub(crate) fn verdict(
        &self,
        n: u32,
        success: u32,
        failure: u32,
        relative: bool,
        skipped: u32,
    ) -> Option<Status> {
        let successes = self.ok.count_ones();
        let failures = (self.done & !self.ok).count_ones();
        if successes >= success || (relative && skipped < n && successes + skipped >= success) {
            Some(S)
        } else if failures >= failure || n - failures < success {
            Some(F)
        } else {
            None
        }
    }

    /// DIV-3: even every running child succeeding would fall short.
    pub(crate) fn unreachable(&self, success: u32) -> bool {
        self.ok.count_ones() + self.running.count_ones() < success
    }

    /// PALL-1: the result once every child has completed or been skipped.
    pub(crate) fn all_done(&self, n: u32, max_failures: u32, skipped: u32) -> Option<Status> {
        if skipped + self.done.count_ones() < n {
            return None;
        }
        let failures = (self.done & !self.ok).count_ones();
        Some(if failures >= max_failures { F } else { S })
    }
}
