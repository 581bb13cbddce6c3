//! Ticking and halting a loaded tree allocate nothing: a counting global
//! allocator sees every allocation made while a tree with every family of
//! node (running actions, reactive preemption, parallels, inline and placed
//! subtrees, custom nodes, tasks, timed nodes, a switch, a yielding repeat,
//! guards and hooks) is ticked and halted many times.
//!
//! The allocator counts every thread's allocations, so this test runs
//! without libtest's harness (`harness = false`): no other thread can
//! allocate while the tree ticks.

use bt::{Child, Children, Control, Decorator, ManualClock, Status, Ticks};
use bt_dynamic::{DynTree, Registry};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

#[derive(Default)]
struct World {
    step: u32,
    battery: u32,
    halted: u32,
    clock: ManualClock,
    arm: Arm,
}

#[derive(Default)]
struct Arm {
    moves: u32,
}

impl bt::Clock for World {
    fn now(&self) -> std::time::Duration {
        self.clock.now()
    }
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

/// Ticks its children in turn, one a tick.
#[derive(Default)]
struct RoundRobin {
    next: usize,
}

impl Control<World> for RoundRobin {
    fn tick<K: Children<World>>(&mut self, w: &mut World, children: &mut K) -> Status {
        let status = children.tick(self.next, w);
        if status != Status::Running {
            self.next = (self.next + 1) % children.len();
        }
        status
    }

    fn on_halted(&mut self, _: &mut World) {
        self.next = 0;
    }
}

/// Passes its child's status.
struct Pass;

impl Decorator<World> for Pass {
    fn tick<K: Child<World>>(&mut self, w: &mut World, child: &mut K) -> Status {
        child.tick(w)
    }
}

const TREES: &str = r#"
tree Charge(w: World) {
    sequence { condition(w.battery < 20) action(w.battery = 100) }
}
tree Reach(arm: Arm) {
    action(arm.reach())
}
tree Robot(w: World) {
    reactive_fallback {
        subtree(Charge)
        sequence_with_memory {
            inverter { condition(w.step % 7 == 3) }
            #[on_halted(w.halted += 1)]
            action(w.drive())
            force_success { action(w.battery -= 1) }
            parallel(success = -1, failure = 2) {
                repeat(3) { action(w.battery -= 1) }
                task(Ticks::new(2))
                subtree(Reach, w.arm)
            }
            #[while_(w.battery > 5)] #[post(w.halted += 0)]
            control(RoundRobin) {
                decorator(Pass) { action(w.drive()) }
                timeout(50ms) { sleep(10ms) }
                switch(w.step % 3) {
                    0 => always_success
                    1 => delay(5ms) { action(w.drive()) }
                    _ => retry(2) { always_failure }
                }
            }
        }
    }
}
"#;

fn registry() -> Registry<World> {
    let arm = Registry::<Arm>::new().action("arm.reach()", |a: &mut Arm| {
        a.moves += 1;
        a.moves.is_multiple_of(2)
    });
    Registry::<World>::new()
        .with_clock()
        .condition("w.battery < 20", |w: &World| w.battery < 20)
        .condition("w.battery > 5", |w: &World| w.battery > 5)
        .condition("w.step % 7 == 3", |w: &World| w.step % 7 == 3)
        .action("w.battery = 100", |w: &mut World| w.battery = 100)
        .action("w.battery -= 1", |w: &mut World| {
            w.battery = w.battery.saturating_sub(1)
        })
        .action("w.drive()", World::drive)
        .action("w.halted += 1", |w: &mut World| w.halted += 1)
        .action("w.halted += 0", |_: &mut World| ())
        .task("Ticks::new(2)", || Ticks::new(2))
        .control("RoundRobin", RoundRobin::default)
        .decorator("Pass", || Pass)
        .switch_index("w.step % 3", |w: &mut World| (w.step % 3) as usize)
        .place("w.arm", |w: &mut World| &mut w.arm, arm)
}

fn main() {
    ticking_allocates_nothing();
    println!("test ticking_allocates_nothing ... ok");
}

fn ticking_allocates_nothing() {
    let mut w = World {
        battery: 100,
        ..World::default()
    };
    let mut tree = DynTree::load_tree(TREES, "Robot", &registry()).unwrap();
    let mut statuses = [0usize; 4];
    let region = Region::new(GLOBAL);
    for i in 0..10_000u32 {
        w.battery = w.battery.saturating_sub(i % 3);
        w.clock.advance_ms(3);
        let s = if i % 2 == 0 {
            tree.tick(&mut w)
        } else {
            tree.tick_exactly_once(&mut w)
        };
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
    assert!(w.halted > 0 && w.arm.moves > 0);
}
