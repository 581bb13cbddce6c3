//! The interpreter: a tree as one flat arena of nodes in pre-order, their
//! state in flat arrays, and an explicit stack of frames that ticks and
//! halts them without recursing over the tree.
//!
//! Each node kind's tick is written as a resumable step (`tick.rs`): it
//! returns either its status or a request to tick or halt a child, and the
//! driver resumes it with the child's status. Halts are steps too
//! (`halt.rs`). The state each kind keeps, and every decision it makes,
//! are those of the code the `bt!` macro generates for it (bt_codegen's
//! `emit/kinds`), so that both engines make the same calls in the same
//! order.
//!
//! The one recursion is through custom nodes: their `tick` ticks children
//! through a handle, which runs the driver again above the node's frame
//! (and `subtree(Name, PLACE)`, whose tree is an engine of its own). It is
//! as deep as custom nodes (and places) are nested, not as the tree.

use crate::custom::{DynCustom, Kids};
use crate::inplace::{Ob, Run};
use crate::registry::{ActFn, ClockFn, CondFn, Selector};
use bt_grammar::Count;
use bt_runtime::{Observer, Status, Task};
use std::time::Duration;

pub(crate) const S: Status = Status::Success;
pub(crate) const F: Status = Status::Failure;
pub(crate) const R: Status = Status::Running;
pub(crate) const K: Status = Status::Skipped;

/// What a node does; what it needs besides is in the arrays `Node::slot`
/// indexes (conditions, actions, tasks, masks, custom nodes, units,
/// switches, placed trees).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Op {
    Sequence,
    Fallback,
    SequenceWithMemory,
    ReactiveSequence,
    ReactiveFallback,
    Parallel {
        success: u32,
        failure: u32,
        relative: bool,
    },
    ParallelAll {
        max_failures: u32,
    },
    IfThenElse,
    WhileDoElse,
    Switch,
    Inverter,
    ForceSuccess,
    ForceFailure,
    Repeat(Count),
    Retry(Count),
    KeepRunningUntilFailure,
    RunOnce {
        then_skip: bool,
    },
    Delay(u64),
    Timeout(u64),
    Sleep(u64),
    Condition,
    Action,
    Task,
    AlwaysSuccess,
    AlwaysFailure,
    Custom,
    Subtree,
    Placed,
}

/// One node of the arena.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Node {
    pub op: Op,
    /// The id observers see: the compiled tree's `NODES` index.
    pub id: u32,
    /// The first child's place in `Engine::kids`.
    pub kids: u32,
    pub len: u32,
    /// The index into the array the kind uses.
    pub slot: u32,
    /// The node's hooks plus one; 0 for none.
    pub hooks: u32,
    /// The parent is a custom node: a completed custom child stays active
    /// until that parent resets it (CUSTOM-5).
    pub under_custom: bool,
    /// Whether the node is ticked in place, without a frame of its own.
    pub how: How,
    /// Its entry in `Engine::kids`: among its parent's children, or for a
    /// root, on its own.
    pub entry: u32,
}

/// How a node is ticked: in a frame of its own, or in place by the step
/// that asks for it, as the generated code inlines it (`inplace.rs`).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum How {
    /// In a frame, by the driver.
    Frame,
    /// A plain leaf (a condition, an action, a constant, without guards or
    /// completion hooks, `#[on_halted]` aside): it keeps no state.
    Leaf,
    /// A sequence or fallback, reactive or not, without guards or hooks,
    /// whose children are all ticked in place, at most
    /// [`MAX_DEPTH`](crate::inplace::MAX_DEPTH) levels above the leaves.
    Nested,
}

/// A node's entry in `Engine::kids`: the node, and if it is ticked in place
/// (`inplace.rs`), its object.
pub(crate) struct Kid<C: ?Sized> {
    pub node: u32,
    /// `None` for a node ticked in a frame; also for a node within a group
    /// ticked in place, whose object the group holds (and which nothing
    /// else ticks or halts).
    pub run: Option<Box<dyn Run<C>>>,
}

/// A node's state between ticks: a cursor, place or phase (`a`), a count,
/// whether its child runs, whether it runs under its guards, a start time.
#[derive(Clone, Copy, Default, Debug)]
pub(crate) struct State {
    pub a: u32,
    pub count: u64,
    pub flag: bool,
    pub guard: bool,
    pub start: Option<Duration>,
}

/// A node's guards (conditions) and hooks (actions), by index.
#[derive(Clone, Copy, Default, Debug)]
pub(crate) struct Hooks {
    pub failure_if: Option<u32>,
    pub success_if: Option<u32>,
    pub skip_if: Option<u32>,
    pub while_: Option<u32>,
    pub on_success: Option<u32>,
    pub on_failure: Option<u32>,
    pub post: Option<u32>,
    pub on_halted: Option<u32>,
}

impl Hooks {
    pub(crate) fn has_guards(&self) -> bool {
        self.failure_if.is_some()
            || self.success_if.is_some()
            || self.skip_if.is_some()
            || self.while_.is_some()
    }
}

/// A parallel node's children: completed, succeeded, running (PAR-2).
#[derive(Clone, Copy, Default, Debug)]
pub(crate) struct Masks {
    pub done: u128,
    pub ok: u128,
    pub running: u128,
}

/// One tree's own nodes within the arena: the main tree, or one inline
/// `subtree(Name)`, which halts as a tree of its own (TICK-4).
#[derive(Clone, Debug, Default)]
pub(crate) struct Unit {
    pub root: u32,
    /// Whether the root returned Running on its last pass.
    pub root_running: bool,
    /// Its custom nodes, subtree nodes and counted `repeat`/`retry` nodes,
    /// as ranges of `Engine::lists`.
    pub customs: (u32, u32),
    pub subs: (u32, u32),
    pub counts: (u32, u32),
}

pub(crate) struct TaskSlot<C: ?Sized> {
    pub task: Box<dyn Task<C>>,
    pub running: bool,
}

/// A `while_do_else`'s state word: the bits of the branch that runs
/// (1 `do`, 2 `else`), the same layout as the compiled tree's.
pub(crate) const WDE_BRANCH: u32 = 3;
/// The bit of a `while_do_else`'s state word that says its condition runs.
pub(crate) const WDE_CONDITION: u32 = 4;

/// Not active: the next tick starts an activation (CUSTOM-5).
pub(crate) const IDLE: u8 = 0;
/// Returned Running on its last tick.
pub(crate) const RUNNING: u8 = 1;
/// Completed under a custom parent that has not reset it yet.
pub(crate) const DONE: u8 = 2;

pub(crate) struct CustomSlot<C: ?Sized> {
    /// Taken out while the node ticks; `None` after a tick panicked.
    pub value: Option<Box<dyn DynCustom<C>>>,
    pub state: u8,
    /// The children that are running.
    pub kids: u128,
    /// Was not running when its tree's halt began (CUSTOM-4).
    pub idle_at_halt: bool,
    /// The type's name, for a wrong child index's panic.
    pub name: String,
}

pub(crate) struct SwitchSlot<C: ?Sized> {
    pub select: Selector<C>,
    /// Each arm's pattern, as `leaf_key` writes it.
    pub patterns: Vec<String>,
    /// The first `_` arm.
    pub wildcard: Option<u32>,
}

/// `subtree(Name, PLACE)`: a tree over another context type.
pub(crate) trait Placed<C: ?Sized> {
    fn pass(&mut self, ctx: &mut C, obs: &mut dyn Observer, wake: &mut bool) -> Status;
    fn halt(&mut self, ctx: &mut C, obs: &mut dyn Observer);
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Mode {
    Tick,
    Halt,
    /// A unit's halt; `node` is the unit.
    Unit,
}

/// A node's tick or halt in progress, with the locals its kind keeps
/// between the children it waits for.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    pub node: u32,
    pub mode: Mode,
    pub pc: u8,
    pub flags: u8,
    /// A status kept across a halt.
    pub r: Status,
    pub i: u32,
    pub a: u32,
    pub b: u32,
}

impl Frame {
    pub(crate) fn new(mode: Mode, node: u32) -> Self {
        Frame {
            node,
            mode,
            pc: 0,
            flags: 0,
            r: K,
            i: 0,
            a: 0,
            b: 0,
        }
    }
}

/// What a step asks of the driver.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Step {
    /// Tick this node, then resume with its status.
    Tick(u32),
    /// Halt this node, then resume.
    Halt(u32),
    /// Halt this unit as a tree, then resume.
    Unit(u32),
    /// The frame is finished, with this status (halts give Skipped).
    Done(Status),
}

/// A whole tree, ready to tick.
pub(crate) struct Engine<C: ?Sized> {
    pub nodes: Vec<Node>,
    /// Every node's children, each node's in one run (`Node::kids`), and
    /// each root: every node is in it once (`Node::entry`).
    pub kids: Vec<Kid<C>>,
    pub state: Vec<State>,
    pub hooks: Vec<Hooks>,
    pub masks: Vec<Masks>,
    pub conds: Vec<CondFn<C>>,
    pub acts: Vec<ActFn<C>>,
    pub tasks: Vec<TaskSlot<C>>,
    pub customs: Vec<CustomSlot<C>>,
    pub switches: Vec<SwitchSlot<C>>,
    pub placed: Vec<Box<dyn Placed<C>>>,
    pub units: Vec<Unit>,
    pub lists: Vec<u32>,
    pub clock: Option<ClockFn<C>>,
    pub stack: Vec<Frame>,
    /// The root's entry, if it is ticked in place.
    pub root_at: Option<u32>,
}

impl<C: ?Sized> Engine<C> {
    pub(crate) fn new() -> Self {
        Engine {
            nodes: Vec::new(),
            kids: Vec::new(),
            state: Vec::new(),
            hooks: Vec::new(),
            masks: Vec::new(),
            conds: Vec::new(),
            acts: Vec::new(),
            tasks: Vec::new(),
            customs: Vec::new(),
            switches: Vec::new(),
            placed: Vec::new(),
            units: Vec::new(),
            lists: Vec::new(),
            clock: None,
            stack: Vec::new(),
            root_at: None,
        }
    }

    /// Child `i` of node `n`.
    #[inline]
    pub(crate) fn kid(&self, n: usize, i: u32) -> u32 {
        self.child(n, i).node
    }

    /// Child `i` of node `n`, as its parent sees it.
    #[inline]
    pub(crate) fn child(&self, n: usize, i: u32) -> &Kid<C> {
        &self.kids[(self.nodes[n].kids + i) as usize]
    }

    /// Node `n`'s object, if it is ticked in place.
    #[inline]
    pub(crate) fn run_of(&self, n: u32) -> Option<&dyn Run<C>> {
        self.kids[self.nodes[n as usize].entry as usize]
            .run
            .as_deref()
    }

    /// The node's hooks, if it has any.
    #[inline]
    pub(crate) fn hooks_of(&self, n: usize) -> Option<Hooks> {
        match self.nodes[n].hooks {
            0 => None,
            h => Some(self.hooks[h as usize - 1]),
        }
    }

    /// The context's time; loading checked that there is a clock.
    #[inline]
    pub(crate) fn now(&self, ctx: &C) -> Duration {
        match &self.clock {
            Some(now) => now(ctx),
            None => Duration::ZERO,
        }
    }

    /// Runs `frame` to its end: one node's tick (its status) or halt, in
    /// place if it is ticked in place.
    #[inline]
    pub(crate) fn call<O: Ob>(
        &mut self,
        frame: Frame,
        ctx: &mut C,
        obs: &mut O,
        wake: &mut bool,
    ) -> Status {
        if frame.mode != Mode::Unit
            && let Some(r) = self.run_of(frame.node)
        {
            if frame.mode == Mode::Halt {
                obs.halt(r, ctx);
                return K;
            }
            return obs.tick(r, ctx);
        }
        let base = self.stack.len();
        self.drive(base, frame, ctx, obs, wake)
    }

    #[inline]
    fn push(&mut self, frame: Frame) {
        // Reserved at load for the deepest path; growing would allocate.
        debug_assert!(self.stack.len() < self.stack.capacity(), "stack reserve");
        self.stack.push(frame);
    }

    /// Steps `frame`, and the frames it calls, until it finishes. The frame
    /// being stepped is kept here, the ones waiting for it on the stack
    /// above `base`; a node ticked in place (`inplace.rs`) needs no frame
    /// of its own, as the generated code inlines it.
    #[inline(never)]
    fn drive<O: Ob>(
        &mut self,
        base: usize,
        mut f: Frame,
        ctx: &mut C,
        obs: &mut O,
        wake: &mut bool,
    ) -> Status {
        let mut input = K;
        loop {
            let step = match f.mode {
                Mode::Tick => self.tick_step(&mut f, input, ctx, obs, wake),
                Mode::Halt => self.halt_step(&mut f, ctx, obs),
                Mode::Unit => self.unit_step(&mut f, ctx, obs),
            };
            let (mode, node) = match step {
                Step::Done(status) => {
                    if self.stack.len() == base {
                        return status;
                    }
                    input = status;
                    f = self.stack.pop().unwrap_or(f);
                    continue;
                }
                Step::Tick(c) => match self.run_of(c) {
                    None => (Mode::Tick, c),
                    Some(r) => {
                        input = obs.tick(r, ctx);
                        continue;
                    }
                },
                Step::Halt(c) => match self.run_of(c) {
                    None => (Mode::Halt, c),
                    Some(r) => {
                        obs.halt(r, ctx);
                        input = K;
                        continue;
                    }
                },
                Step::Unit(u) => (Mode::Unit, u),
            };
            self.push(f);
            (f, input) = (Frame::new(mode, node), K);
        }
    }

    /// One pass from the root (TICK-1); a yielding node sets `wake`.
    #[inline]
    pub(crate) fn pass<O: Ob>(&mut self, ctx: &mut C, obs: &mut O, wake: &mut bool) -> Status {
        let root = self.root_at.and_then(|at| self.kids.get(at as usize));
        let Some(r) = root.and_then(|k| k.run.as_deref()) else {
            return self.pass_framed(ctx, obs, wake);
        };
        let status = obs.tick(r, ctx);
        if let Some(unit) = self.units.first_mut() {
            unit.root_running = status == R;
        }
        status
    }

    /// One pass from a root ticked in a frame.
    #[inline(never)]
    fn pass_framed<O: Ob>(&mut self, ctx: &mut C, obs: &mut O, wake: &mut bool) -> Status {
        let root = self.units[0].root;
        let status = self.call(Frame::new(Mode::Tick, root), ctx, obs, wake);
        self.units[0].root_running = status == R;
        status
    }

    /// The tree's halt (TICK-4).
    pub(crate) fn halt<O: Ob>(&mut self, ctx: &mut C, obs: &mut O) {
        self.call(Frame::new(Mode::Unit, 0), ctx, obs, &mut false);
    }

    /// Halts node `n` now, from within a step.
    pub(crate) fn halt_now<O: Ob>(&mut self, n: u32, ctx: &mut C, obs: &mut O) {
        self.call(Frame::new(Mode::Halt, n), ctx, obs, &mut false);
    }

    /// Halts custom node `n`'s running children in order, and resets its
    /// custom children (the runtime's `halt_kids`).
    pub(crate) fn halt_kids<O: Ob>(&mut self, n: usize, ctx: &mut C, obs: &mut O) {
        let slot = self.nodes[n].slot as usize;
        let running = std::mem::take(&mut self.customs[slot].kids);
        for i in 0..self.nodes[n].len {
            if running >> i & 1 != 0 {
                self.halt_now(self.kid(n, i), ctx, obs);
            }
        }
        for i in 0..self.nodes[n].len {
            self.reset_custom(self.kid(n, i));
        }
    }

    /// A completed custom node made idle without a halt.
    pub(crate) fn reset_custom(&mut self, c: u32) {
        let node = self.nodes[c as usize];
        if node.op == Op::Custom {
            self.customs[node.slot as usize].state = IDLE;
        }
    }

    /// CUSTOM-1, CUSTOM-2: the node's value ticks its children through a
    /// handle; a node that completes leaves none of them running.
    pub(crate) fn custom_tick<O: Ob>(
        &mut self,
        n: usize,
        ctx: &mut C,
        obs: &mut O,
        wake: &mut bool,
    ) -> Status {
        let slot = self.nodes[n].slot as usize;
        let Some(mut value) = self.customs[slot].value.take() else {
            poisoned()
        };
        if self.customs[slot].state == IDLE {
            value.on_start(ctx);
        }
        let mut handle = Handle {
            engine: self,
            obs: &mut *obs,
            wake: &mut *wake,
            node: n,
        };
        let status = value.tick(ctx, &mut handle);
        let keep = self.nodes[n].under_custom;
        let c = &mut self.customs[slot];
        c.value = Some(value);
        c.state = match status {
            Status::Running => RUNNING,
            _ if keep => DONE,
            _ => IDLE,
        };
        if status != R {
            self.halt_kids(n, ctx, obs);
        }
        status
    }

    /// CUSTOM-3: running children first, then the node's own `on_halted`.
    pub(crate) fn custom_halt<O: Ob>(&mut self, n: usize, ctx: &mut C, obs: &mut O) {
        self.halt_kids(n, ctx, obs);
        self.custom_on_halted(self.nodes[n].slot as usize, ctx);
    }

    pub(crate) fn custom_on_halted(&mut self, slot: usize, ctx: &mut C) {
        let c = &mut self.customs[slot];
        c.state = IDLE;
        match &mut c.value {
            Some(value) => value.on_halted(ctx),
            None => poisoned(),
        }
    }
}

#[cold]
#[inline(never)]
fn poisoned() -> ! {
    panic!("a custom node of this tree panicked in its tick; the tree cannot be used again")
}

/// The children of custom node `node`, lent to its tick.
struct Handle<'a, C: ?Sized, O> {
    engine: &'a mut Engine<C>,
    obs: &'a mut O,
    wake: &'a mut bool,
    node: usize,
}

impl<C: ?Sized, O: Ob> Handle<'_, C, O> {
    #[track_caller]
    fn check(&self, i: usize) {
        let len = self.engine.nodes[self.node].len as usize;
        if i >= len {
            let slot = self.engine.nodes[self.node].slot as usize;
            let name = &self.engine.customs[slot].name;
            panic!("child {i} of `{name}` was asked for, but it has {len}");
        }
    }

    fn bit(&mut self) -> &mut u128 {
        let slot = self.engine.nodes[self.node].slot as usize;
        &mut self.engine.customs[slot].kids
    }
}

impl<C: ?Sized, O: Ob> Kids<C> for Handle<'_, C, O> {
    fn len(&self) -> usize {
        self.engine.nodes[self.node].len as usize
    }

    fn tick(&mut self, i: usize, ctx: &mut C) -> Status {
        self.check(i);
        let kid = self.engine.kid(self.node, i as u32);
        let frame = Frame::new(Mode::Tick, kid);
        let status = self.engine.call(frame, ctx, self.obs, self.wake);
        let bits = self.bit();
        if status == R {
            *bits |= 1 << i;
        } else {
            *bits &= !(1 << i);
        }
        status
    }

    fn halt(&mut self, i: usize, ctx: &mut C) {
        self.check(i);
        let kid = self.engine.kid(self.node, i as u32);
        let bits = self.bit();
        if *bits >> i & 1 != 0 {
            *bits &= !(1 << i);
            self.engine.halt_now(kid, ctx, self.obs);
        } else {
            self.engine.reset_custom(kid);
        }
    }

    fn halt_all(&mut self, ctx: &mut C) {
        self.engine.halt_kids(self.node, ctx, self.obs);
    }

    fn is_running(&self, i: usize) -> bool {
        self.check(i);
        let slot = self.engine.nodes[self.node].slot as usize;
        self.engine.customs[slot].kids >> i & 1 != 0
    }
}
