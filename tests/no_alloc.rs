//! Ticking and halting allocate nothing: a counting global allocator sees
//! every allocation made while a tree with running actions, reactive
//! preemption and subtrees is ticked many times.
//!
//! The allocator counts every thread's allocations, so this test runs
//! without libtest's harness (`harness = false`): no other thread can
//! allocate while the tree ticks.

use bt::{Status, bt};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

struct World {
    step: u32,
    battery: u32,
    halted: u32,
}

impl World {
    fn drive(&mut self) -> Status {
        self.step += 1;
        if self.step.is_multiple_of(5) {
            Status::Success
        } else {
            Status::Running
        }
    }
}

bt! {
    tree Charge(w: World) {
        sequence { condition(w.battery < 20) action(w.battery = 100) }
    }
    tree Robot(w: World) {
        reactive_fallback {
            subtree(Charge)
            sequence_with_memory {
                inverter { condition(w.step % 7 == 3) }
                #[on_halted(w.halted += 1)]
                action(w.drive())
                force_success { action(w.battery -= 1) }
            }
        }
    }
}

fn main() {
    ticking_allocates_nothing();
    println!("test ticking_allocates_nothing ... ok");
}

fn ticking_allocates_nothing() {
    let mut w = World {
        step: 0,
        battery: 100,
        halted: 0,
    };
    let mut tree = Robot::new();
    let mut statuses = [0usize; 4];
    let region = Region::new(GLOBAL);
    for i in 0..10_000u32 {
        w.battery = w.battery.saturating_sub(i % 3);
        let s = tree.tick(&mut w);
        statuses[s.wire_code() as usize - 1] += 1;
        if i % 101 == 0 {
            tree.halt(&mut w);
        }
    }
    let change = region.change();
    assert_eq!(
        (change.allocations, change.reallocations),
        (0, 0),
        "ticking allocated"
    );
    // The run exercised running, success and halts, not a trivial path.
    assert!(statuses[0] > 0 && statuses[1] > 0, "{statuses:?}");
    assert!(w.halted > 0);
}
