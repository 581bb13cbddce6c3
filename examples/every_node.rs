#![allow(missing_docs)]
//! A tree that uses every node, guard and hook, with a clock and tasks:
//! `cargo run --example every_node` ticks it and prints what its state costs.
use bt::{Child, Children, Clock, Control, Decorator, ManualClock, Status, Ticks, Wait, bt};
use core::time::Duration;

#[derive(Clone, Copy)]
pub enum Mode {
    Search,
    Rescue { urgent: bool },
    Idle,
}

pub struct World {
    pub clock: ManualClock,
    pub mode: Mode,
    pub ok: bool,
    pub steps: u32,
    pub spins: u32,
}

impl Clock for World {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

impl World {
    /// Its own counter: a `repeat(forever)` over a child that succeeds on
    /// every fresh tick would yield on every pass, and `tick()` would never
    /// return (as in BT.CPP).
    fn spin(&mut self) -> Status {
        self.spins += 1;
        if self.spins.is_multiple_of(3) {
            Status::Success
        } else {
            Status::Running
        }
    }

    fn step(&mut self) -> Status {
        self.steps += 1;
        if self.steps.is_multiple_of(3) {
            Status::Success
        } else {
            Status::Running
        }
    }
}

/// A control node of our own: its children in turn, one a tick.
#[derive(Default)]
pub struct Turns {
    next: usize,
}

impl<C: ?Sized> Control<C> for Turns {
    fn tick<K: Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        let status = children.tick(self.next, ctx);
        if status != Status::Running {
            self.next = (self.next + 1) % children.len();
        }
        status
    }

    fn on_halted(&mut self, _: &mut C) {
        self.next = 0;
    }
}

/// A decorator of our own: what its child returns.
pub struct Passing;

impl<C: ?Sized> Decorator<C> for Passing {
    fn tick<K: Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status {
        child.tick(ctx)
    }
}

bt! {
    pub tree Every(w: World) {
        reactive_sequence {
            condition(w.ok)
            parallel(success = -1, failure = 1) {
                sequence {
                    inverter { always_failure }
                    force_success { always_failure }
                    inverter { force_failure { always_success } }
                    retry(2) { always_success }
                }
                parallel_all(max_failures = 1) { always_success sleep(10ms) }
                fallback { always_failure selector { always_success } }
                reactive_fallback { always_failure action(w.step()) }
                sequence_with_memory { always_success task(Ticks::new(2)) }
                if_then_else { condition(w.ok) always_success always_failure }
                while_do_else { condition(w.ok) action(w.step()) always_success }
                control(Turns::default()) { always_success action(w.step()) }
                "passing": decorator(Passing) { always_success }
                switch(w.mode) {
                    Mode::Search => repeat(2) { always_success }
                    Mode::Rescue { urgent } if urgent => keep_running_until_failure { always_failure }
                    _ => run_once(then_skip = false) { always_success }
                }
                delay(5ms) { timeout(1s) { task(Wait::ms(20)) } }
                #[skip_if(!w.ok)] #[success_if(false)] #[failure_if(false)] #[while_(w.ok)]
                #[on_success(w.steps += 0)] #[on_failure(())] #[post(())] #[on_halted(())]
                run_once { subtree(Leaf) }
            }
        }
    }
    pub tree Leaf(w: World) { repeat(forever) { action(w.spin()) } }
}

#[allow(dead_code)] // also a module of tests/render.rs
fn main() {
    let mut w = World {
        clock: ManualClock::new(),
        mode: Mode::Search,
        ok: true,
        steps: 0,
        spins: 0,
    };
    let mut tree = Every::new();
    for i in 0..20 {
        w.clock.advance_ms(7);
        w.mode = [
            Mode::Search,
            Mode::Rescue { urgent: i % 2 == 0 },
            Mode::Idle,
        ][i % 3];
        let _ = tree.tick(&mut w);
    }
    tree.halt(&mut w);
    println!(
        "{} nodes; size_of::<Every>() = {} bytes",
        Every::NODES.len(),
        core::mem::size_of::<Every>()
    );
}
