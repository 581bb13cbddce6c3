//! Observers that need no heap: each is sized by the tree's node count,
//! `Tree::NODE_COUNT` of the generated struct (`<T as Tree>::NODES.len()`),
//! or by any bound above it for a table whose size is known only at run
//! time.

use crate::{IDLE_WIRE_CODE, NodeId, NodeInfo, Observer, Status};
use core::fmt;
use core::time::Duration;

/// The status every node returned in the latest `tick_with` call, as wire
/// codes (semantics STATUS-2): what the renderings show with
/// `with_statuses`.
///
/// Each call starts with every node idle, so a rendering shows the path the
/// last tick took. A tick that makes several passes (a node yielded,
/// TICK-2) is recorded whole: each node shows the last status it returned
/// in any of them. A halted node is idle.
///
/// `N` is the room it has: `nodes.len()` or more. A compiled tree's
/// `recorder()` gives it `NODE_COUNT`; a tree loaded at run time, whose
/// size the compiler does not know, takes a bound (`Recorder::<256>`).
#[derive(Clone, Debug)]
pub struct Recorder<'a, const N: usize> {
    nodes: &'a [NodeInfo<'a>],
    codes: [u8; N],
}

impl<'a, const N: usize> Recorder<'a, N> {
    /// A recorder for `nodes`, every node idle. Panics (fails const
    /// evaluation) unless `nodes.len() <= N`.
    pub const fn new(nodes: &'a [NodeInfo<'a>]) -> Self {
        assert!(nodes.len() <= N, "Recorder::<N> needs N >= NODES.len()");
        Recorder {
            nodes,
            codes: [IDLE_WIRE_CODE; N],
        }
    }

    /// The wire code of every node, indexed by node id.
    pub fn codes(&self) -> &[u8] {
        &self.codes[..self.nodes.len()]
    }

    /// The last status of `node`, `None` while it is idle.
    pub fn status(&self, node: NodeId) -> Option<Status> {
        Status::from_wire_code(self.codes[node])
    }

    /// Makes every node idle.
    pub fn clear(&mut self) {
        self.codes = [IDLE_WIRE_CODE; N];
    }

    /// The nodes this recorder describes.
    pub fn nodes(&self) -> &'a [NodeInfo<'a>] {
        self.nodes
    }
}

impl<const N: usize> Observer for Recorder<'_, N> {
    /// The record is of one whole `tick()`: a node that finished in an
    /// earlier pass of the same call keeps its status.
    fn on_tick(&mut self) {
        self.clear();
    }

    fn on_result(&mut self, node: NodeId, status: Status) {
        self.codes[node] = status.wire_code();
    }

    fn on_halt(&mut self, node: NodeId) {
        self.codes[node] = IDLE_WIRE_CODE;
    }
}

/// Writes one line per status change, as BehaviorTree.CPP's console logger
/// does: `[time]: label  OLD -> NEW`.
///
/// The time is whatever the caller last gave [`set_time`](Self::set_time)
/// (the simulation's clock, say), printed in seconds. `N` is its room, at
/// least `nodes.len()`, as a [`Recorder`]'s.
pub struct TransitionLogger<'a, W, const N: usize> {
    nodes: &'a [NodeInfo<'a>],
    codes: [u8; N],
    out: W,
    now: Duration,
}

impl<'a, W: fmt::Write, const N: usize> TransitionLogger<'a, W, N> {
    /// A logger for `nodes` writing to `out`. Panics unless
    /// `nodes.len() <= N`.
    pub fn new(nodes: &'a [NodeInfo<'a>], out: W) -> Self {
        assert!(
            nodes.len() <= N,
            "TransitionLogger::<_, N> needs N >= NODES.len()"
        );
        TransitionLogger {
            nodes,
            codes: [IDLE_WIRE_CODE; N],
            out,
            now: Duration::ZERO,
        }
    }

    /// Sets the time printed on the next lines.
    pub fn set_time(&mut self, now: Duration) {
        self.now = now;
    }

    /// The writer, with everything logged so far.
    pub fn output(&self) -> &W {
        &self.out
    }

    /// Gives the writer back.
    pub fn into_output(self) -> W {
        self.out
    }

    fn change(&mut self, node: NodeId, code: u8) {
        let old = self.codes[node];
        if old == code {
            return;
        }
        self.codes[node] = code;
        // A logger must not fail the tree: a full writer loses lines.
        // BT.CPP's StdCoutLogger pads the name to 25 columns.
        let _ = writeln!(
            self.out,
            "[{}.{:03}]: {:<25} {} -> {}",
            self.now.as_secs(),
            self.now.subsec_millis(),
            self.nodes[node].label,
            name(old),
            name(code),
        );
    }
}

/// BT.CPP's name for a wire code.
fn name(code: u8) -> &'static str {
    Status::from_wire_code(code).map_or("IDLE", Status::as_str)
}

impl<W: fmt::Write, const N: usize> Observer for TransitionLogger<'_, W, N> {
    fn on_enter(&mut self, node: NodeId) {
        transitions(self.nodes, Event::Enter(node), |n, code| {
            self.change(n, code)
        });
    }

    fn on_result(&mut self, node: NodeId, status: Status) {
        transitions(self.nodes, Event::Result(node, status), |n, code| {
            self.change(n, code)
        });
    }

    fn on_halt(&mut self, node: NodeId) {
        transitions(self.nodes, Event::Halt(node), |n, code| {
            self.change(n, code)
        });
    }
}

/// An observer event.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Event {
    Enter(NodeId),
    Result(NodeId, Status),
    Halt(NodeId),
}

/// The status changes BT.CPP's loggers see for `event`, in its order, as
/// `change(node, new wire code)`: a control node is running while it ticks
/// its children, and a node that completes resets its descendants to idle
/// first (BT.CPP's `resetChildren`). Callers skip changes to the same code.
pub(crate) fn transitions(
    nodes: &[NodeInfo<'_>],
    event: Event,
    mut change: impl FnMut(NodeId, u8),
) {
    match event {
        Event::Enter(node) => {
            if !nodes[node].kind.is_leaf() {
                change(node, Status::Running.wire_code());
            }
        }
        Event::Result(node, status) => {
            if status.is_completed() {
                for d in nodes
                    .iter()
                    .filter(|n| NodeInfo::is_below(nodes, n.id, node))
                {
                    change(d.id, IDLE_WIRE_CODE);
                }
            }
            change(node, status.wire_code());
        }
        Event::Halt(node) => change(node, IDLE_WIRE_CODE),
    }
}

/// How often each node was ticked, succeeded, failed, was skipped and was
/// halted: counts for tests and profiling. `N` is its room, at least the
/// tree's node count.
#[derive(Clone, Debug)]
pub struct Stats<const N: usize> {
    counts: [NodeStats; N],
}

/// One node's counts in [`Stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NodeStats {
    /// Times the node was ticked.
    pub ticks: u32,
    /// Times it returned `Success`.
    pub successes: u32,
    /// Times it returned `Failure`.
    pub failures: u32,
    /// Times it returned `Running`.
    pub running: u32,
    /// Times it returned `Skipped`.
    pub skipped: u32,
    /// Times it was halted while running.
    pub halts: u32,
}

impl<const N: usize> Stats<N> {
    /// Every count zero.
    pub const fn new() -> Self {
        const ZERO: NodeStats = NodeStats {
            ticks: 0,
            successes: 0,
            failures: 0,
            running: 0,
            skipped: 0,
            halts: 0,
        };
        Stats { counts: [ZERO; N] }
    }

    /// The counts of `node`.
    pub fn node(&self, node: NodeId) -> NodeStats {
        self.counts[node]
    }

    /// Every node's counts, indexed by node id.
    pub fn all(&self) -> &[NodeStats] {
        &self.counts
    }
}

impl<const N: usize> Default for Stats<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Observer for Stats<N> {
    fn on_enter(&mut self, node: NodeId) {
        self.counts[node].ticks += 1;
    }

    fn on_result(&mut self, node: NodeId, status: Status) {
        let c = &mut self.counts[node];
        match status {
            Status::Success => c.successes += 1,
            Status::Failure => c.failures += 1,
            Status::Running => c.running += 1,
            Status::Skipped => c.skipped += 1,
        }
    }

    fn on_halt(&mut self, node: NodeId) {
        self.counts[node].halts += 1;
    }
}

/// Two observers at once: every event goes to `.0`, then to `.1`.
#[derive(Debug, Default)]
pub struct Both<A, B>(pub A, pub B);

impl<A: Observer, B: Observer> Observer for Both<A, B> {
    #[inline(always)]
    fn on_tick(&mut self) {
        self.0.on_tick();
        self.1.on_tick();
    }
    #[inline(always)]
    fn on_enter(&mut self, node: NodeId) {
        self.0.on_enter(node);
        self.1.on_enter(node);
    }
    #[inline(always)]
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.0.on_result(node, status);
        self.1.on_result(node, status);
    }
    #[inline(always)]
    fn on_halt(&mut self, node: NodeId) {
        self.0.on_halt(node);
        self.1.on_halt(node);
    }
}
