//! The same text as a compiled tree (`bt!`) and as a `DynTree`, each over
//! its own scripted context with the same plans, stepped together: every
//! step asserts that both return the same status, make the same calls and
//! halts, and report the same observer events, and loading asserts that
//! both have the same node metadata. The interpreter's leaves are the
//! compiled tree's own, from its generated `registry()`.

use crate::script::Script;
use bt::dynamic::generated::Registered;
use bt::dynamic::{DynTree, Registry};
use bt::{NodeId, Observer, Status, Tree};

/// Every observer event, as text.
#[derive(Default, Clone, PartialEq, Eq, Debug)]
pub struct Events(pub Vec<String>);

impl Observer for Events {
    fn on_tick(&mut self) {
        self.0.push("tick".to_owned());
    }
    fn on_enter(&mut self, node: NodeId) {
        self.0.push(format!("enter {node}"));
    }
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.0.push(format!("{node}={status:?}"));
    }
    fn on_halt(&mut self, node: NodeId) {
        self.0.push(format!("halt {node}"));
    }
}

pub struct Twin<T> {
    pub compiled: T,
    pub dynamic: DynTree<Script>,
    pub sc: Script,
    pub sd: Script,
    /// The last step's events (the dynamic tree's, equal to the other's).
    pub events: Events,
    taken: usize,
}

// `Registered` is the trait `bt!` implements for every tree with a
// `registry()`: the one bound that reaches `T::registry()` generically.
impl<T: Tree<Script> + Default + Registered<Script>> Twin<T> {
    /// The tree named as `T` is, from `text`, over `T::registry()`.
    pub fn new(text: &str) -> Self {
        Self::with(text, |r| r)
    }

    /// As `new`, with entries of `T::registry()` added or replaced (other
    /// selectors).
    pub fn with(text: &str, more: impl FnOnce(Registry<Script>) -> Registry<Script>) -> Self {
        let name = T::NODES[0].tree;
        let registry = more(T::registry());
        let dynamic = DynTree::load_tree(text, name, &registry).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(dynamic.node_count(), T::NODES.len(), "{name}: node count");
        for (d, c) in dynamic.nodes().iter().zip(T::NODES) {
            assert!(d == c, "{name}: metadata differs\n{d:?}\n{c:?}");
        }
        Twin {
            compiled: T::default(),
            dynamic,
            sc: Script::default(),
            sd: Script::default(),
            events: Events::default(),
            taken: 0,
        }
    }

    pub fn plan(&mut self, leaf: &str, statuses: &[Status]) -> &mut Self {
        self.sc.plan(leaf, statuses);
        self.sd.plan(leaf, statuses);
        self
    }

    pub fn arm(&mut self, statuses: &[Status]) -> &mut Self {
        self.sc.arm.plan.extend(statuses.iter().copied());
        self.sd.arm.plan.extend(statuses.iter().copied());
        self
    }

    pub fn guard(&mut self, i: usize, value: bool) -> &mut Self {
        self.sc.g[i] = value;
        self.sd.g[i] = value;
        self
    }

    pub fn mode(&mut self, mode: u8) -> &mut Self {
        self.sc.mode = mode;
        self.sd.mode = mode;
        self
    }

    pub fn advance_ms(&mut self, ms: u64) -> &mut Self {
        self.sc.clock.advance_ms(ms);
        self.sd.clock.advance_ms(ms);
        self
    }

    /// `tick()` on both (TICK-2).
    pub fn tick(&mut self) -> Status {
        let (mut ec, mut ed) = (Events::default(), Events::default());
        let c = self.compiled.tick_with(&mut self.sc, &mut ec);
        let d = self.dynamic.tick_with(&mut self.sd, &mut ed);
        self.compare(c, d, ec, ed)
    }

    /// `tick_exactly_once()` on both (TICK-1).
    pub fn tick_once(&mut self) -> Status {
        let c = self.compiled.tick_exactly_once(&mut self.sc);
        let d = self.dynamic.tick_exactly_once(&mut self.sd);
        self.compare(c, d, Events::default(), Events::default())
    }

    /// `halt()` on both (TICK-4).
    pub fn halt(&mut self) {
        let (mut ec, mut ed) = (Events::default(), Events::default());
        self.compiled.halt_with(&mut self.sc, &mut ec);
        self.dynamic.halt_with(&mut self.sd, &mut ed);
        self.compare(K_HALT, K_HALT, ec, ed);
    }

    fn compare(&mut self, c: Status, d: Status, ec: Events, ed: Events) -> Status {
        assert_eq!(self.sd.log, self.sc.log, "the leaf calls differ");
        assert_eq!(self.sd.arm.log, self.sc.arm.log, "the arm's calls differ");
        assert_eq!(ed, ec, "the observer events differ");
        assert_eq!(d, c, "the statuses differ");
        self.events = ed;
        d
    }

    /// The calls and halts since the last `take`.
    pub fn take(&mut self) -> Vec<String> {
        let out = self.sd.log[self.taken..].to_vec();
        self.taken = self.sd.log.len();
        out
    }

    /// Every planned status was used, in both contexts.
    pub fn assert_plans_used(&self) {
        assert_eq!(self.sd.unused_plans(), Vec::<String>::new());
        assert_eq!(self.sc.unused_plans(), Vec::<String>::new());
    }
}

const K_HALT: Status = Status::Skipped;

/// Asserts the calls since the last check.
#[macro_export]
macro_rules! calls {
    ($pair:expr, [$($e:expr),* $(,)?]) => {{
        let expected: Vec<String> = vec![$(String::from($e)),*];
        assert_eq!($pair.take(), expected);
    }};
}
