//! A compiled tree and the same text loaded as a `DynTree`, each over its
//! own [`Script`] of one seed, stepped together and compared step by step.

use crate::generate::Rng;
use crate::script::{Call, Script};
use bt::{NodeId, NodeInfo, Observer, Status, Tree};
use bt_dynamic::DynTree;
use core::fmt;

/// How many passes one `tick()` may make before it is taken for a tree
/// that never returns (a generator bug: no generated tree should).
pub const MAX_PASSES: u32 = 10_000;

/// A compiled tree over [`Script`], as a trait object (`bt::Tree` has
/// generic methods, so it is not one).
pub trait Driver {
    /// `tick_with`.
    fn tick(&mut self, s: &mut Script, observer: &mut Events) -> Status;
    /// `tick_exactly_once`.
    fn tick_once(&mut self, s: &mut Script) -> Status;
    /// `tick`, without an observer.
    fn tick_plain(&mut self, s: &mut Script) -> Status;
    /// `halt_with`.
    fn halt(&mut self, s: &mut Script, observer: &mut Events);
    /// `halt`, without an observer.
    fn halt_plain(&mut self, s: &mut Script);
    /// The tree's `NODES`.
    fn nodes(&self) -> &'static [NodeInfo<'static>];
}

impl<T: Tree<Script>> Driver for T {
    fn tick(&mut self, s: &mut Script, observer: &mut Events) -> Status {
        self.tick_with(s, observer)
    }
    fn tick_once(&mut self, s: &mut Script) -> Status {
        self.tick_exactly_once(s)
    }
    fn tick_plain(&mut self, s: &mut Script) -> Status {
        Tree::tick(self, s)
    }
    fn halt_plain(&mut self, s: &mut Script) {
        Tree::halt(self, s);
    }
    fn halt(&mut self, s: &mut Script, observer: &mut Events) {
        self.halt_with(s, observer);
    }
    fn nodes(&self) -> &'static [NodeInfo<'static>] {
        T::NODES
    }
}

/// One observer event.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Event {
    /// `on_tick`.
    Tick,
    /// `on_enter`.
    Enter(NodeId),
    /// `on_result`.
    Result(NodeId, Status),
    /// `on_halt`.
    Halt(NodeId),
}

impl fmt::Display for Event {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Event::Tick => write!(f, "tick"),
            Event::Enter(n) => write!(f, ">{n}"),
            Event::Result(n, s) => write!(f, "{n}={s:?}"),
            Event::Halt(n) => write!(f, "halt {n}"),
        }
    }
}

/// An observer that records every event, and panics when a tick makes
/// more than [`MAX_PASSES`] passes (each pass enters the root, node 0).
#[derive(Default, Clone, Debug)]
pub struct Events {
    /// The events, in order.
    pub events: Vec<Event>,
    passes: u32,
}

impl Observer for Events {
    fn on_tick(&mut self) {
        self.passes = 0;
        self.events.push(Event::Tick);
    }
    fn on_enter(&mut self, node: NodeId) {
        if node == 0 {
            self.passes += 1;
            assert!(self.passes <= MAX_PASSES, "a tick that never returns");
        }
        self.events.push(Event::Enter(node));
    }
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.events.push(Event::Result(node, status));
    }
    fn on_halt(&mut self, node: NodeId) {
        self.events.push(Event::Halt(node));
    }
}

/// One step of a drive.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Op {
    /// `tick_with` an observer.
    Tick,
    /// `tick_exactly_once`, which reports no events.
    TickOnce,
    /// `tick`, without an observer.
    TickPlain,
    /// `halt_with` an observer.
    Halt,
    /// `halt`, without an observer.
    HaltPlain,
    /// Advance both clocks by this many milliseconds.
    Advance(u64),
}

/// `steps` random steps of seed `seed`: ticks, with clock advances before
/// a third of them; one in fifteen a `tick_exactly_once`, one in twenty a
/// `tick` without an observer, one in twelve a halt (a third of them
/// without an observer).
pub fn plan(seed: u64, steps: usize) -> Vec<Op> {
    let mut rng = Rng::new(seed);
    let mut ops = Vec::with_capacity(steps * 2);
    for _ in 0..steps {
        if rng.chance(33) {
            ops.push(Op::Advance(1 + rng.below(15) as u64));
        }
        ops.push(match rng.below(60) {
            0..=3 => Op::TickOnce,
            4..=6 => Op::TickPlain,
            7..=9 => Op::Halt,
            10 | 11 => Op::HaltPlain,
            _ => Op::Tick,
        });
    }
    ops
}

/// What one engine did in one step.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Record {
    /// The step's number in the drive.
    pub step: usize,
    /// The step.
    pub op: Op,
    /// What the tick returned (`None` for a halt).
    pub status: Option<Status>,
    /// The calls the step made.
    pub calls: Vec<Call>,
    /// The events the step reported.
    pub events: Vec<Event>,
}

impl fmt::Display for Record {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{} {:?}", self.step, self.op)?;
        if let Some(status) = self.status {
            write!(f, " -> {status:?}")?;
        }
        let calls: Vec<String> = self.calls.iter().map(ToString::to_string).collect();
        let events: Vec<String> = self.events.iter().map(ToString::to_string).collect();
        write!(f, "\n    calls:  {}", calls.join(" "))?;
        write!(f, "\n    events: {}", events.join(" "))
    }
}

/// The first step at which the engines differ, with what led to it.
#[derive(Debug)]
pub struct Disagreement {
    /// The tree's text.
    pub text: String,
    /// The seed of the tree's text, if it was generated.
    pub tree_seed: Option<u64>,
    /// The seed of the scripts' plans.
    pub script_seed: u64,
    /// The seed of the steps.
    pub drive_seed: u64,
    /// What differs.
    pub what: String,
    /// The compiled tree's last records, the differing one last.
    pub compiled: Vec<Record>,
    /// The interpreter's.
    pub dynamic: Vec<Record>,
}

impl fmt::Display for Disagreement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "DISAGREEMENT: {}", self.what)?;
        writeln!(
            f,
            "tree seed {:?}, script seed {}, drive seed {}",
            self.tree_seed, self.script_seed, self.drive_seed
        )?;
        writeln!(f, "{}", self.text)?;
        for (name, records) in [("compiled", &self.compiled), ("dynamic", &self.dynamic)] {
            writeln!(f, "--- {name} (last {} steps)", records.len())?;
            for r in records {
                writeln!(f, "  {r}")?;
            }
        }
        Ok(())
    }
}

/// What a drive compared.
#[derive(Clone, Copy, Default, Debug, PartialEq, Eq)]
pub struct Tally {
    /// Ticks (`tick_with` and `tick_exactly_once`) of each engine.
    pub ticks: u64,
    /// Halts of each engine.
    pub halts: u64,
    /// Things compared: statuses, calls, events and node metadata.
    pub comparisons: u64,
}

impl core::ops::AddAssign for Tally {
    fn add_assign(&mut self, other: Tally) {
        self.ticks += other.ticks;
        self.halts += other.halts;
        self.comparisons += other.comparisons;
    }
}

/// How many records a disagreement shows.
const SHOWN: usize = 12;

/// The two engines over one text, with one script each.
pub struct Twin {
    compiled: Box<dyn Driver>,
    dynamic: DynTree<Script>,
    sc: Script,
    sd: Script,
    history: Vec<(Record, Record)>,
    /// What the steps so far compared.
    pub tally: Tally,
    text: String,
    tree_seed: Option<u64>,
    drive_seed: u64,
}

impl Twin {
    /// `compiled` and `dynamic`, loaded from `text`, over scripts of
    /// `script_seed`; an error if their node metadata differ.
    pub fn new(
        compiled: Box<dyn Driver>,
        dynamic: DynTree<Script>,
        text: &str,
        tree_seed: Option<u64>,
        script_seed: u64,
    ) -> Result<Self, Box<Disagreement>> {
        let mut twin = Twin {
            compiled,
            dynamic,
            sc: Script::new(script_seed),
            sd: Script::new(script_seed),
            history: Vec::new(),
            tally: Tally::default(),
            text: text.to_owned(),
            tree_seed,
            drive_seed: 0,
        };
        twin.compare_nodes()?;
        Ok(twin)
    }

    fn compare_nodes(&mut self) -> Result<(), Box<Disagreement>> {
        let (c, d) = (self.compiled.nodes(), self.dynamic.nodes());
        if c.len() != d.len() {
            let what = format!("node count: compiled {}, dynamic {}", c.len(), d.len());
            return Err(self.disagreement(what));
        }
        for (c, d) in c.iter().zip(d) {
            if d != c {
                return Err(self.disagreement(format!("metadata\n{c:?}\n{d:?}")));
            }
        }
        self.tally.comparisons += c.len() as u64;
        Ok(())
    }

    /// Runs the steps of `plan(drive_seed, steps)`, to the first
    /// disagreement.
    pub fn drive(&mut self, drive_seed: u64, steps: usize) -> Result<(), Box<Disagreement>> {
        self.drive_seed = drive_seed;
        for (i, op) in plan(drive_seed, steps).into_iter().enumerate() {
            self.step(i, op)?;
        }
        Ok(())
    }

    /// One step on both engines, compared.
    pub fn step(&mut self, step: usize, op: Op) -> Result<(), Box<Disagreement>> {
        let (mc, md) = (self.sc.mark(), self.sd.mark());
        let (mut ec, mut ed) = (Events::default(), Events::default());
        let (c, d) = match op {
            Op::Advance(ms) => {
                self.sc.advance_ms(ms);
                self.sd.advance_ms(ms);
                return Ok(());
            }
            Op::Tick => (
                Some(self.compiled.tick(&mut self.sc, &mut ec)),
                Some(self.dynamic.tick_with(&mut self.sd, &mut ed)),
            ),
            Op::TickOnce => (
                Some(self.compiled.tick_once(&mut self.sc)),
                Some(self.dynamic.tick_exactly_once(&mut self.sd)),
            ),
            Op::TickPlain => (
                Some(self.compiled.tick_plain(&mut self.sc)),
                Some(self.dynamic.tick(&mut self.sd)),
            ),
            Op::Halt => {
                self.compiled.halt(&mut self.sc, &mut ec);
                self.dynamic.halt_with(&mut self.sd, &mut ed);
                (None, None)
            }
            Op::HaltPlain => {
                self.compiled.halt_plain(&mut self.sc);
                self.dynamic.halt(&mut self.sd);
                (None, None)
            }
        };
        let record = |status, s: &Script, mark, events: Events| Record {
            step,
            op,
            status,
            calls: s.since(mark),
            events: events.events,
        };
        let rc = record(c, &self.sc, mc, ec);
        let rd = record(d, &self.sd, md, ed);
        self.compare(rc, rd)?;
        match self.sc.tasks_left() {
            Some(left) if c != Some(Status::Running) => {
                let what = format!("both engines leave tasks running after step {step}: {left}");
                Err(self.disagreement(what))
            }
            _ => Ok(()),
        }
    }

    fn compare(&mut self, rc: Record, rd: Record) -> Result<(), Box<Disagreement>> {
        let what = if rc.calls != rd.calls {
            Some("the calls differ")
        } else if rc.events != rd.events {
            Some("the observer events differ")
        } else if rc.status != rd.status {
            Some("the statuses differ")
        } else {
            None
        };
        let what = what.or_else(|| Self::breach(&rc));
        let step = rc.step;
        match rc.op {
            Op::Halt | Op::HaltPlain => self.tally.halts += 1,
            _ => self.tally.ticks += 1,
        }
        self.tally.comparisons += 1 + (rc.calls.len() + rc.events.len()) as u64;
        self.history.push((rc, rd));
        if self.history.len() > 4 * SHOWN {
            self.history.drain(..3 * SHOWN);
        }
        match what {
            Some(what) => Err(self.disagreement(format!("{what} at step {step}"))),
            None => Ok(()),
        }
    }

    /// What the engines agree on but must not do: breach the task
    /// protocol (LEAF-3, HALT-1).
    fn breach(r: &Record) -> Option<&'static str> {
        if r.calls.iter().any(|c| matches!(c, Call::Violation(_))) {
            return Some("both engines breach the task protocol");
        }
        None
    }

    /// The last steps (up to 48), each engine's record.
    pub fn history(&self) -> &[(Record, Record)] {
        &self.history
    }

    fn disagreement(&self, what: String) -> Box<Disagreement> {
        let shown = &self.history[self.history.len().saturating_sub(SHOWN)..];
        Box::new(Disagreement {
            text: self.text.clone(),
            tree_seed: self.tree_seed,
            script_seed: self.sc.seed(),
            drive_seed: self.drive_seed,
            what,
            compiled: shown.iter().map(|(c, _)| c.clone()).collect(),
            dynamic: shown.iter().map(|(_, d)| d.clone()).collect(),
        })
    }
}
