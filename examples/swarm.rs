//! Many agents, one tree each, the seed's case ④: every agent carries its
//! own small tree state and context, all of them read one shared world, and
//! each agent's role picks the subtree it runs. Scouts wander until they find
//! a rich cell and turn into workers; workers harvest, fly full loads to the
//! depot, and turn back into scouts when their cell runs dry or a storm
//! front sweeps over them.
//!
//! `cargo run --release --example swarm [--agents N] [--frames N]` ticks the
//! swarm frame by frame, once on one thread and once with rayon, and prints
//! both rates. `tests/swarm.rs` checks that the two runs agree and that
//! roles really swap subtrees.

use bt::{Observer, Status, Ticks, bt};
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// The world's side, in cells; it wraps around.
const SIDE: u32 = 512;
/// A worker flies to the depot once it carries this much.
const CAPACITY: u32 = 4;
/// A scout settles as a worker on a cell with at least this much.
const RICH: u32 = 5;

/// A fixed integer hash: the world and every agent's start derive from it,
/// so every run is the same.
fn hash(x: u32) -> u32 {
    let mut h = x.wrapping_mul(0x9E37_79B9);
    h ^= h >> 15;
    h = h.wrapping_mul(0x85EB_CA6B);
    h ^ (h >> 13)
}

/// The shared world, read-only while agents tick: resources per cell, and a
/// storm front that is a function of the frame rather than stored state.
pub(crate) struct World {
    resources: Vec<u8>,
}

impl World {
    pub(crate) fn new() -> Self {
        // One cell in eight holds 0 to 9 units.
        let cell = |h: u32| h.is_multiple_of(8).then_some(((h >> 16) % 10) as u8);
        World {
            resources: (0..SIDE * SIDE)
                .map(|i| cell(hash(i)).unwrap_or(0))
                .collect(),
        }
    }

    fn resource(&self, x: u32, y: u32) -> u32 {
        u32::from(self.resources[(y * SIDE + x) as usize])
    }

    /// Bands 16 cells wide, every 128 columns, moving east 2 cells a frame.
    fn storm(x: u32, frame: u32) -> bool {
        x.wrapping_sub(frame * 2) % 128 < 16
    }
}

/// What an agent does; its tree runs the subtree of its role.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Scout,
    Worker,
}

/// One agent's context: all that its tree may change.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Agent {
    pub(crate) role: Role,
    pub(crate) swaps: u32,
    pub(crate) delivered: u32,
    x: u32,
    y: u32,
    rng: u32,
    cargo: u32,
    /// What this agent has taken from its cell: the world is shared and
    /// read-only, so each agent depletes its own view of it.
    taken: u32,
    /// Sensed from the world before each tick.
    here: u32,
    storm: bool,
}

impl Agent {
    fn new(i: usize) -> Self {
        let h = hash(i as u32);
        Agent {
            role: Role::Scout,
            swaps: 0,
            delivered: 0,
            x: h % SIDE,
            y: (h >> 9) % SIDE,
            rng: h | 1,
            cargo: 0,
            taken: 0,
            here: 0,
            storm: false,
        }
    }

    fn sense(&mut self, world: &World, frame: u32) {
        self.here = world.resource(self.x, self.y).saturating_sub(self.taken);
        self.storm = World::storm(self.x, frame);
    }

    fn become_(&mut self, role: Role) {
        self.role = role;
        self.swaps += 1;
    }

    fn step(&mut self, dx: u32, dy: u32) {
        self.x = (self.x + dx) % SIDE;
        self.y = (self.y + dy) % SIDE;
        self.taken = 0;
    }

    fn wander(&mut self) {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 17;
        self.rng ^= self.rng << 5;
        let (dx, dy) = [(1, 0), (SIDE - 1, 0), (0, 1), (0, SIDE - 1)][self.rng as usize % 4];
        self.step(dx, dy);
    }

    /// West, against the storm's motion, is the short way out of it.
    fn flee(&mut self) {
        self.step(SIDE - 1, 0);
    }

    fn harvest(&mut self) {
        self.cargo += 1;
        self.taken += 1;
    }

    fn unload(&mut self) {
        self.delivered += self.cargo;
        self.cargo = 0;
    }
}

bt! {
    /// Stays out of storms, settles on rich cells, wanders otherwise.
    pub(crate) tree Scout(a: Agent) {
        fallback {
            "flee the storm": sequence { condition(a.storm) action(a.flee()) }
            "found a deposit": sequence {
                condition(a.here >= RICH)
                action(a.become_(Role::Worker))
            }
            "wander": action(a.wander())
        }
    }

    /// Reactive, so a storm interrupts a delivery that is under way.
    pub(crate) tree Worker(a: Agent) {
        reactive_fallback {
            "storm": sequence { condition(a.storm) action(a.become_(Role::Scout)) }
            "deliver": sequence {
                condition(a.cargo >= CAPACITY)
                "fly to the depot": task(Ticks::new(3))
                action(a.unload())
            }
            "harvest": sequence { condition(a.here > 0) action(a.harvest()) }
            "depleted": action(a.become_(Role::Scout))
        }
    }

    /// One tree per agent: its role chooses the subtree.
    pub(crate) tree Swarmer(a: Agent) {
        switch(a.role) {
            Role::Scout => subtree(Scout)
            Role::Worker => subtree(Worker)
        }
    }
}

/// An agent and its tree's state.
pub(crate) type Member = (Agent, Swarmer);

pub(crate) fn spawn(agents: usize) -> Vec<Member> {
    (0..agents)
        .map(|i| (Agent::new(i), Swarmer::new()))
        .collect()
}

/// Senses the world, then ticks: the only agent the tree touches is its own.
pub(crate) fn tick_one(
    (agent, tree): &mut Member,
    world: &World,
    frame: u32,
    observer: &mut impl Observer,
) -> Status {
    agent.sense(world, frame);
    tree.tick_with(agent, observer)
}

/// One frame on this thread; each agent's status goes to `statuses`.
pub(crate) fn frame(swarm: &mut [Member], statuses: &mut [Status], world: &World, frame: u32) {
    for (member, status) in swarm.iter_mut().zip(statuses) {
        *status = tick_one(member, world, frame, &mut bt::NoObserver);
    }
}

/// The same frame with rayon: agents share nothing mutable, so any split
/// across threads gives the same result.
pub(crate) fn frame_parallel(
    swarm: &mut [Member],
    statuses: &mut [Status],
    world: &World,
    frame: u32,
) {
    swarm
        .par_iter_mut()
        .zip(statuses.par_iter_mut())
        .for_each(|(member, status)| *status = tick_one(member, world, frame, &mut bt::NoObserver));
}

/// Runs `frames` frames of a fresh swarm; returns it, the last frame's
/// statuses, and the time spent in `tick` alone. `census` prints the roles
/// five times along the way.
pub(crate) fn run(
    agents: usize,
    frames: u32,
    world: &World,
    tick: fn(&mut [Member], &mut [Status], &World, u32),
    census: bool,
) -> (Vec<Member>, Vec<Status>, Duration) {
    let mut swarm = spawn(agents);
    let mut statuses = vec![Status::Skipped; agents];
    let mut spent = Duration::ZERO;
    for f in 0..frames {
        let start = Instant::now();
        tick(&mut swarm, &mut statuses, world, f);
        spent += start.elapsed();
        if census && (f + 1) % (frames / 5).max(1) == 0 {
            let workers = swarm.iter().filter(|(a, _)| a.role == Role::Worker).count();
            let running = statuses.iter().filter(|s| s.is_running()).count();
            let delivered: u64 = swarm.iter().map(|(a, _)| u64::from(a.delivered)).sum();
            println!(
                "  frame {:>4}: {:>7} scouts {workers:>7} workers {running:>6} running, {delivered:>8} delivered",
                f + 1,
                agents - workers
            );
        }
    }
    (swarm, statuses, spent)
}

#[allow(dead_code)] // `tests/swarm.rs` includes this file without using `main`.
fn main() {
    let (mut agents, mut frames) = (100_000, 500);
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        match (flag.as_str(), args.next().and_then(|v| v.parse().ok())) {
            ("--agents", Some(n)) => agents = n as usize,
            ("--frames", Some(n)) => frames = n,
            _ => agents = 0,
        }
        if agents == 0 || frames == 0 {
            eprintln!("usage: swarm [--agents N] [--frames N], N > 0");
            std::process::exit(2);
        }
    }
    let world = World::new();
    println!(
        "{agents} agents on a {SIDE}x{SIDE} world, {frames} frames; tree state {} bytes, context {} bytes per agent",
        size_of::<Swarmer>(),
        size_of::<Agent>()
    );
    // Asking for the thread count starts rayon's pool, outside the timing.
    println!(
        "rayon: {} threads on {} cores",
        rayon::current_num_threads(),
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    let (seq, seq_statuses, seq_time) = run(agents, frames, &world, frame, true);
    let (par, par_statuses, par_time) = run(agents, frames, &world, frame_parallel, false);

    let ticks = agents as f64 * f64::from(frames);
    let (seq_rate, par_rate) = (
        ticks / seq_time.as_secs_f64(),
        ticks / par_time.as_secs_f64(),
    );
    let swaps: u64 = seq.iter().map(|(a, _)| u64::from(a.swaps)).sum();
    println!("role swaps: {swaps}");
    println!("single thread: {:>6.1} M agents ticked/s", seq_rate / 1e6);
    println!(
        "rayon:         {:>6.1} M agents ticked/s, {:.2}x",
        par_rate / 1e6,
        par_rate / seq_rate
    );
    let same =
        seq.iter().map(|(a, _)| a).eq(par.iter().map(|(a, _)| a)) && seq_statuses == par_statuses;
    println!(
        "both runs end in the same state: {}",
        if same { "yes" } else { "NO" }
    );
    if !same {
        std::process::exit(1);
    }
}
