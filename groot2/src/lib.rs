//! Live monitoring of a running tree in Groot2, as a BehaviorTree.CPP
//! program's `Groot2Publisher` offers it.
//!
//! ```no_run
//! use bt::{bt, Status};
//! use bt_groot2::Publisher;
//!
//! #[derive(serde::Serialize)]
//! struct Robot { steps: u32 }
//!
//! impl Robot {
//!     fn walk(&mut self) -> Status {
//!         self.steps += 1;
//!         if self.steps.is_multiple_of(50) { Status::Success } else { Status::Running }
//!     }
//! }
//!
//! bt! {
//!     tree Patrol(r: Robot) {
//!         sequence {
//!             condition(r.steps < 1_000_000)
//!             action(r.walk())
//!         }
//!     }
//! }
//!
//! let mut robot = Robot { steps: 0 };
//! let mut tree = Patrol::new();
//! // Groot2 → Monitor → localhost, server port 1667, publisher port 1668.
//! let mut groot = Publisher::builder(Patrol::NODES).port(1667).blackboard(true).start()?;
//! loop {
//!     tree.tick_with(&mut robot, &mut groot);
//!     groot.publish_blackboard(&robot);
//!     std::thread::sleep(std::time::Duration::from_millis(20));
//! }
//! # Ok::<(), std::io::Error>(())
//! ```
//!
//! A [`Publisher`] is the [`Observer`] given to `tick_with`, and owns a
//! thread that serves Groot2 over ZeroMQ (the pure-Rust `zeromq` crate on a
//! current-thread tokio runtime): a REP socket on the server port, and a PUB
//! socket on the next one, which BT.CPP uses only to announce breakpoints
//! and which therefore stays silent here. It answers what BT.CPP 4.10
//! answers (see [`protocol`]): the tree's XML, every node's status, start
//! and stop of recording and the recorded transitions, the blackboard (the
//! context, where it implements `serde::Serialize` and the publisher was
//! built with [`Builder::blackboard`]), and what a BT.CPP program without
//! breakpoints answers to the breakpoint and hook requests.
//!
//! The tick pays little, and a tree ticked without a publisher nothing:
//! each status change is two relaxed atomic accesses on a byte per node,
//! sized once; while Groot2 records, a change is also written to a ring of
//! fixed size, and each tick reads the clock once. Nothing on the tick path locks or
//! allocates, and the server never waits for the tick.
//!
//! The tree's UUID is a hash of its XML, so Groot2 sees the same tree as the
//! same across runs and a changed tree as a new one (BT.CPP draws a random
//! UUID per run). A `bt::dynamic::DynTree` is served alike, from its table:
//! `Publisher::builder(&NodeMeta::infos(tree.nodes()))`.

mod layout;
mod msgpack;
pub mod protocol;
mod ring;
mod server;

use bt_runtime::{NodeId, NodeInfo, Observer, Status};
use std::io;
use std::sync::atomic::{AtomicBool, AtomicU8, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// BT.CPP's default server port; the publisher port is the next one.
pub const DEFAULT_PORT: u16 = 1667;

/// What the tick path publishes and the server reads.
pub(crate) struct Shared {
    /// Each node's status byte, by node id, as the status reply has it.
    codes: Arc<[AtomicU8]>,
    uids: Vec<u16>,
    status_order: Vec<NodeId>,
    xml: String,
    uuid: [u8; 16],
    main_tree: String,
    /// The origin of the recording's clock.
    epoch: Instant,
    recording: AtomicBool,
    /// When the recording started, in microseconds since `epoch`.
    recording_since: AtomicU64,
    ring: ring::Ring,
    blackboard: Option<Blackboard>,
}

/// The context's latest snapshot, made on the ticking thread when asked.
struct Blackboard {
    wanted: AtomicBool,
    version: AtomicU64,
    json: Mutex<Option<serde_json::Value>>,
}

/// How a [`Publisher`] is set up: [`Publisher::builder`].
#[derive(Debug)]
pub struct Builder {
    layout: layout::Layout,
    port: u16,
    address: String,
    blackboard: bool,
}

impl Builder {
    /// The server port (default [`DEFAULT_PORT`]); the publisher port is
    /// the next one.
    pub fn port(mut self, port: u16) -> Self {
        self.port = port;
        self
    }

    /// The address to listen on (default `0.0.0.0`, every interface, as
    /// BT.CPP binds `tcp://*`); `127.0.0.1` keeps Groot2 on this machine.
    pub fn address(mut self, address: &str) -> Self {
        self.address = address.to_string();
        self
    }

    /// Whether the blackboard request is answered with the context that
    /// [`Publisher::publish_blackboard`] is given (default `false`: it is
    /// answered as for a tree without that blackboard).
    pub fn blackboard(mut self, serve: bool) -> Self {
        self.blackboard = serve;
        self
    }

    /// Binds both ports and starts serving.
    pub fn start(self) -> io::Result<Publisher> {
        let layout = self.layout;
        let codes: Arc<[AtomicU8]> = layout.uids.iter().map(|_| AtomicU8::new(0)).collect();
        let shared = Arc::new(Shared {
            codes: codes.clone(),
            uids: layout.uids,
            status_order: layout.status_order,
            xml: layout.xml,
            uuid: layout.uuid,
            main_tree: layout.main_tree,
            epoch: Instant::now(),
            recording: AtomicBool::new(false),
            recording_since: AtomicU64::new(0),
            ring: ring::Ring::new(),
            blackboard: self.blackboard.then(|| Blackboard {
                wanted: AtomicBool::new(false),
                version: AtomicU64::new(0),
                json: Mutex::new(None),
            }),
        });
        let server = server::start(shared.clone(), &self.address, self.port)?;
        Ok(Publisher {
            codes,
            leaf: layout.leaf.into(),
            below_at: layout.below_at.into(),
            below: layout.below.into(),
            shared,
            now: 0,
            port: self.port,
            _server: server,
        })
    }
}

/// Serves one tree to Groot2, and observes its ticks: pass it to
/// `tick_with` and `halt_with`. Dropping it stops the server and frees both
/// ports.
pub struct Publisher {
    codes: Arc<[AtomicU8]>,
    leaf: Box<[bool]>,
    below_at: Box<[u32]>,
    below: Box<[u32]>,
    shared: Arc<Shared>,
    /// The time of this tick's transitions, in microseconds since the
    /// recording started: one clock read per tick, not per transition, as
    /// `bt::btlog` stamps a tick's records with one time.
    now: u64,
    port: u16,
    _server: server::Server,
}

impl std::fmt::Debug for Publisher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Publisher")
            .field("port", &self.port)
            .field("nodes", &self.codes.len())
            .finish_non_exhaustive()
    }
}

impl Publisher {
    /// A publisher for the tree whose node table is `nodes` (a compiled
    /// tree's `NODES`, or `NodeMeta::infos` of a `DynTree`'s): everything
    /// Groot2 asks about the table is computed here, once.
    pub fn builder(nodes: &[NodeInfo]) -> Builder {
        Builder {
            layout: layout::Layout::new(nodes),
            port: DEFAULT_PORT,
            address: "0.0.0.0".to_string(),
            blackboard: false,
        }
    }

    /// The server port (the publisher port is the next one).
    pub fn port(&self) -> u16 {
        self.port
    }

    /// The UUID every reply carries: a hash of [`xml`](Self::xml).
    pub fn uuid(&self) -> [u8; 16] {
        self.shared.uuid
    }

    /// The tree as the full-tree request returns it: `bt::btlog::xml`.
    pub fn xml(&self) -> &str {
        &self.shared.xml
    }

    /// BT.CPP's uid of node `node`, which the status and transition records
    /// name it by.
    pub fn uid(&self, node: NodeId) -> u16 {
        self.shared.uids[node]
    }

    /// Whether Groot2 is recording transitions.
    pub fn recording(&self) -> bool {
        self.shared.recording.load(Ordering::Relaxed)
    }

    /// Gives the server a snapshot of the context when Groot2 has asked for
    /// the blackboard since the last call; call it between ticks. Otherwise
    /// (and for a publisher built without [`Builder::blackboard`]) it costs
    /// one relaxed load.
    #[inline]
    pub fn publish_blackboard<C: serde::Serialize + ?Sized>(&self, ctx: &C) {
        if let Some(bb) = &self.shared.blackboard
            && bb.wanted.load(Ordering::Acquire)
        {
            self.snapshot(bb, ctx);
        }
    }

    #[cold]
    fn snapshot<C: serde::Serialize + ?Sized>(&self, bb: &Blackboard, ctx: &C) {
        bb.wanted.store(false, Ordering::Relaxed);
        // BT.CPP's blackboard is an object of entries; a context that is
        // not a struct or map is shown as one entry.
        let json = match serde_json::to_value(ctx) {
            Ok(serde_json::Value::Object(map)) => serde_json::Value::Object(map),
            Ok(other) => serde_json::json!({ "context": other }),
            Err(e) => serde_json::json!({ "error": e.to_string() }),
        };
        *bb.json.lock().unwrap_or_else(|e| e.into_inner()) = Some(json);
        bb.version.fetch_add(1, Ordering::Release);
    }

    /// Node `node` changes to BT.CPP status `status` (0 for idle).
    #[inline(always)]
    fn set(&self, node: NodeId, status: u8) {
        let cell = &self.codes[node];
        let old = cell.load(Ordering::Relaxed);
        let was = if old >= protocol::IDLE_AFTER { 0 } else { old };
        if was == status {
            return;
        }
        let code = if status == 0 {
            protocol::IDLE_AFTER + was
        } else {
            status
        };
        cell.store(code, Ordering::Relaxed);
        if self.shared.recording.load(Ordering::Acquire) {
            self.record(node, status);
        }
    }

    #[cold]
    #[inline(never)]
    fn record(&self, node: NodeId, status: u8) {
        self.shared
            .ring
            .push(self.now, self.shared.uids[node], status);
    }

    /// Microseconds since the recording started.
    #[cold]
    fn clock(&self) -> u64 {
        let since = self.shared.recording_since.load(Ordering::Relaxed);
        let now = self.shared.epoch.elapsed().as_micros() as u64;
        now.saturating_sub(since)
    }
}

/// The status changes BT.CPP's loggers see: a control node is running while
/// it ticks its children, and a node that completes resets everything below
/// it to idle first.
impl Observer for Publisher {
    #[inline(always)]
    fn on_tick(&mut self) {
        if self.shared.recording.load(Ordering::Acquire) {
            self.now = self.clock();
        }
    }

    #[inline(always)]
    fn on_enter(&mut self, node: NodeId) {
        if !self.leaf[node] {
            self.set(node, Status::Running.wire_code());
        }
    }

    #[inline(always)]
    fn on_result(&mut self, node: NodeId, status: Status) {
        if status.is_completed() {
            let (from, to) = (
                self.below_at[node] as usize,
                self.below_at[node + 1] as usize,
            );
            for &d in &self.below[from..to] {
                self.set(d as usize, 0);
            }
        }
        self.set(node, status.wire_code());
    }

    #[inline(always)]
    fn on_halt(&mut self, node: NodeId) {
        // A halt can come outside any tick (`halt_with`).
        if self.shared.recording.load(Ordering::Acquire) {
            self.now = self.clock();
        }
        self.set(node, 0);
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_publisher_can_move_to_the_ticking_thread() {
        fn send<T: Send>() {}
        send::<super::Publisher>();
    }
}
