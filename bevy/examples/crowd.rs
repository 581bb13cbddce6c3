//! A crowd of 100,000 entities, each deciding with its own compiled tree over
//! its own components every frame: once one entity after another, once with
//! Bevy's parallel iteration. Prints entities ticked per second for each.
//!
//!     cargo run --release -p bt-compiled-bevy --example crowd [-- ENTITIES FRAMES]

use bevy_ecs::prelude::*;
use bevy_ecs::world::EntityMut;
use bevy_tasks::{ComputeTaskPool, TaskPool};
use bt::{Status, bt};
use bt_bevy::{Behavior, HaltOnEntity};
use std::time::Instant;

#[derive(Component, Clone, Copy)]
struct Position(f32, f32);

#[derive(Component)]
struct Health {
    hp: u32,
    resting: u32,
}

/// Where the threat is this frame, for everyone.
#[derive(Resource, Clone, Copy)]
struct Threat(f32, f32);

/// One entity's view of the world during its tick: its own components,
/// borrowed, and the shared threat.
struct Npc<'w> {
    at: &'w mut Position,
    health: &'w mut Health,
    threat: Threat,
}

impl Npc<'_> {
    fn near_threat(&self) -> bool {
        let (dx, dy) = (self.at.0 - self.threat.0, self.at.1 - self.threat.1);
        dx * dx + dy * dy < 100.0
    }
    fn flee(&mut self) {
        self.at.0 += (self.at.0 - self.threat.0).signum();
        self.at.1 += (self.at.1 - self.threat.1).signum();
        self.health.hp = self.health.hp.saturating_sub(1);
    }
    /// Rests for three frames, then is healed.
    fn rest(&mut self) -> Status {
        self.health.resting += 1;
        if self.health.resting < 3 {
            return Status::Running;
        }
        self.health.resting = 0;
        self.health.hp = 10;
        Status::Success
    }
    fn wander(&mut self) {
        self.at.0 = (self.at.0 + 0.5) % 1000.0;
    }
}

bt! {
    /// Flee a near threat, rest when hurt, wander otherwise.
    tree Villager(npc: Npc<'_>) {
        reactive_fallback {
            sequence {
                condition(npc.near_threat())
                action(npc.flee())
            }
            sequence {
                condition(npc.health.hp < 5)
                #[on_halted(npc.health.resting = 0)]
                action(npc.rest())
            }
            action(npc.wander())
        }
    }
}

impl HaltOnEntity for Villager {
    fn halt_on(&mut self, mut entity: EntityMut<'_>) {
        if let Ok((mut at, mut health)) =
            entity.get_components_mut::<(&mut Position, &mut Health)>()
        {
            self.halt(&mut Npc {
                at: &mut at,
                health: &mut health,
                threat: Threat(f32::MAX, f32::MAX),
            });
        }
    }
}

type Villagers<'w, 's> = Query<
    'w,
    's,
    (
        &'static mut Behavior<Villager>,
        &'static mut Position,
        &'static mut Health,
    ),
>;

/// The pattern a Bevy user copies: build the context from the query's
/// items, tick the entity's tree on it.
fn think(threat: Res<Threat>, mut villagers: Villagers) {
    let threat = *threat;
    for (mut tree, mut at, mut health) in &mut villagers {
        tree.tick(&mut Npc {
            at: &mut at,
            health: &mut health,
            threat,
        });
    }
}

/// The same, with Bevy's parallel iteration over the entities.
fn think_in_parallel(threat: Res<Threat>, mut villagers: Villagers) {
    let threat = *threat;
    villagers
        .par_iter_mut()
        .for_each(|(mut tree, mut at, mut health)| {
            tree.tick(&mut Npc {
                at: &mut at,
                health: &mut health,
                threat,
            });
        });
}

fn move_threat(mut threat: ResMut<Threat>) {
    threat.0 = (threat.0 + 7.0) % 1000.0;
    threat.1 = (threat.1 + 3.0) % 1000.0;
}

/// Runs `frames` frames of `system` over `entities` villagers; returns
/// entities ticked per second and a checksum of where they ended.
fn measure<M>(
    entities: u32,
    frames: u32,
    system: impl IntoScheduleConfigs<bevy_ecs::system::ScheduleSystem, M>,
) -> (f64, f64) {
    let mut world = World::new();
    world.insert_resource(Threat(0.0, 0.0));
    world.spawn_batch((0..entities).map(|i| {
        let (x, y) = ((i % 1000) as f32, (i / 1000 % 1000) as f32);
        (
            Behavior::new(Villager::new()),
            Position(x, y),
            Health {
                hp: 4 + i % 7,
                resting: 0,
            },
        )
    }));
    let mut schedule = Schedule::default();
    schedule.add_systems((move_threat, system).chain());
    schedule.run(&mut world); // warm up: archetypes, caches
    let start = Instant::now();
    for _ in 0..frames {
        schedule.run(&mut world);
    }
    let per_second = f64::from(entities) * f64::from(frames) / start.elapsed().as_secs_f64();
    let mut q = world.query::<&Position>();
    let checksum = q.iter(&world).map(|p| f64::from(p.0 + p.1)).sum();
    (per_second, checksum)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let entities = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000u32);
    let frames = args.next().and_then(|a| a.parse().ok()).unwrap_or(100u32);
    ComputeTaskPool::get_or_init(TaskPool::default);
    let threads = ComputeTaskPool::get().thread_num();
    println!(
        "{entities} entities, {frames} frames, a compiled tree each, ticked over its own components"
    );
    let (single, a) = measure(entities, frames, think);
    println!(
        "  one after another: {:>6.1} M entities ticked per second",
        single / 1e6
    );
    let (parallel, b) = measure(entities, frames, think_in_parallel);
    println!(
        "  par_iter_mut ({threads} threads): {:>6.1} M entities ticked per second ({:.2}x)",
        parallel / 1e6,
        parallel / single
    );
    assert_eq!(a, b, "both ways decide the same");
}
