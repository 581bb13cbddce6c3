//! Trees as components: ticked by a system over each entity's borrowed
//! components, and halted on the entity when it is despawned or its tree is
//! replaced or removed (HALT-1: a running action's `#[on_halted]` hook runs
//! once; an idle tree's halt runs none).

use bevy_ecs::prelude::*;
use bevy_ecs::world::EntityMut;
use bt::{Status, bt};
use bt_bevy::{Behavior, HaltOnEntity};
use std::sync::atomic::{AtomicUsize, Ordering};

#[derive(Component, Default)]
struct Digger {
    depth: u32,
    log: Vec<&'static str>,
}

#[derive(Component)]
struct Tool {
    sharp: bool,
}

/// One entity's components, borrowed for a tick.
struct Ctx<'w> {
    digger: &'w mut Digger,
    tool: &'w Tool,
}

impl Ctx<'_> {
    /// Digs one step a tick, three steps in all.
    fn dig(&mut self) -> Status {
        self.digger.depth += 1;
        self.digger.log.push("dig");
        if self.digger.depth >= 3 {
            Status::Success
        } else {
            Status::Running
        }
    }
}

bt! {
    tree Dig(c: Ctx<'_>) {
        sequence {
            condition(c.tool.sharp)
            #[on_halted(c.digger.log.push("dig halted"))]
            action(c.dig())
        }
    }
}

impl HaltOnEntity for Dig {
    fn halt_on(&mut self, mut entity: EntityMut<'_>) {
        let Ok((mut digger, tool)) = entity.get_components_mut::<(&mut Digger, &Tool)>() else {
            return;
        };
        self.halt(&mut Ctx {
            digger: &mut digger,
            tool,
        });
    }
}

fn think(mut diggers: Query<(&mut Behavior<Dig>, &mut Digger, &Tool)>) {
    for (mut tree, mut digger, tool) in &mut diggers {
        tree.tick(&mut Ctx {
            digger: &mut digger,
            tool,
        });
    }
}

fn world_with(n: usize) -> (World, Schedule, Vec<Entity>) {
    let mut world = World::new();
    let entities = (0..n)
        .map(|_| {
            world
                .spawn((
                    Behavior::new(Dig::new()),
                    Digger::default(),
                    Tool { sharp: true },
                ))
                .id()
        })
        .collect();
    let mut schedule = Schedule::default();
    schedule.add_systems(think);
    (world, schedule, entities)
}

fn log(world: &World, e: Entity) -> Vec<&'static str> {
    world.get::<Digger>(e).unwrap().log.clone()
}

#[test]
fn a_system_ticks_every_entity_on_its_own_components() {
    let (mut world, mut schedule, es) = world_with(3);
    world.get_mut::<Tool>(es[1]).unwrap().sharp = false;
    for _ in 0..3 {
        schedule.run(&mut world);
    }
    assert_eq!(log(&world, es[0]), ["dig", "dig", "dig"]);
    assert!(
        log(&world, es[1]).is_empty(),
        "a blunt tool fails the condition"
    );
    assert_eq!(world.get::<Digger>(es[2]).unwrap().depth, 3);
}

#[test]
fn replacing_a_running_tree_halts_it_on_the_entity() {
    let (mut world, mut schedule, es) = world_with(2);
    schedule.run(&mut world);
    world.entity_mut(es[0]).insert(Behavior::new(Dig::new()));
    assert_eq!(log(&world, es[0]), ["dig", "dig halted"]);
    // The new tree starts afresh; the other entity was not touched.
    schedule.run(&mut world);
    assert_eq!(log(&world, es[0]), ["dig", "dig halted", "dig"]);
    assert_eq!(log(&world, es[1]), ["dig", "dig"]);
}

#[test]
fn removing_a_running_tree_halts_it_once() {
    let (mut world, mut schedule, es) = world_with(1);
    schedule.run(&mut world);
    world.entity_mut(es[0]).remove::<Behavior<Dig>>();
    assert_eq!(log(&world, es[0]), ["dig", "dig halted"]);
    schedule.run(&mut world);
    assert_eq!(
        log(&world, es[0]),
        ["dig", "dig halted"],
        "removed: not ticked"
    );
}

#[test]
fn an_idle_tree_is_replaced_without_running_hooks() {
    let (mut world, _, es) = world_with(1);
    world.entity_mut(es[0]).insert(Behavior::new(Dig::new()));
    assert!(log(&world, es[0]).is_empty());
}

/// Halts seen by `Counted`'s hook: a despawned entity's components are gone
/// afterwards, so the hook reports here.
static HALTS: AtomicUsize = AtomicUsize::new(0);

bt! {
    tree Counted(c: Ctx<'_>) {
        sequence {
            condition(c.tool.sharp)
            #[on_halted({ HALTS.fetch_add(1, Ordering::SeqCst); })]
            action(c.dig())
        }
    }
}

impl HaltOnEntity for Counted {
    fn halt_on(&mut self, mut entity: EntityMut<'_>) {
        if let Ok((mut digger, tool)) = entity.get_components_mut::<(&mut Digger, &Tool)>() {
            self.halt(&mut Ctx {
                digger: &mut digger,
                tool,
            });
        }
    }
}

#[test]
fn despawning_an_entity_halts_its_running_tree_on_its_components() {
    let mut world = World::new();
    let running = world
        .spawn((
            Behavior::new(Counted::new()),
            Digger::default(),
            Tool { sharp: true },
        ))
        .id();
    let idle = world
        .spawn((
            Behavior::new(Counted::new()),
            Digger::default(),
            Tool { sharp: false },
        ))
        .id();
    let mut schedule = Schedule::default();
    schedule.add_systems(
        |mut q: Query<(&mut Behavior<Counted>, &mut Digger, &Tool)>| {
            for (mut tree, mut digger, tool) in &mut q {
                tree.tick(&mut Ctx {
                    digger: &mut digger,
                    tool,
                });
            }
        },
    );
    schedule.run(&mut world);
    assert_eq!(HALTS.load(Ordering::SeqCst), 0);
    world.despawn(idle);
    assert_eq!(
        HALTS.load(Ordering::SeqCst),
        0,
        "an idle tree has nothing to halt"
    );
    world.despawn(running);
    assert_eq!(HALTS.load(Ordering::SeqCst), 1);
}

impl bt_bevy::EntityTree for Dig {
    type Data = (&'static mut Digger, &'static Tool);

    fn tick_on(
        &mut self,
        (mut digger, tool): bevy_ecs::query::QueryItem<'_, '_, Self::Data>,
    ) -> Status {
        self.tick(&mut Ctx {
            digger: &mut digger,
            tool,
        })
    }
}

/// The library's systems, one after another and in parallel, tick each
/// entity as a system written by hand does.
#[test]
fn the_library_systems_tick_every_entity_the_same() {
    bevy_tasks::ComputeTaskPool::get_or_init(bevy_tasks::TaskPool::default);
    let logs = |parallel: bool| {
        let (mut world, _, es) = world_with(50);
        for (i, e) in es.iter().enumerate() {
            world.get_mut::<Tool>(*e).unwrap().sharp = i % 3 != 0;
        }
        let mut schedule = Schedule::default();
        if parallel {
            schedule.add_systems(bt_bevy::tick_trees_in_parallel::<Dig>);
        } else {
            schedule.add_systems(bt_bevy::tick_trees::<Dig>);
        }
        for _ in 0..4 {
            schedule.run(&mut world);
        }
        es.iter().map(|e| log(&world, *e)).collect::<Vec<_>>()
    };
    let (one_by_one, parallel) = (logs(false), logs(true));
    assert_eq!(one_by_one, parallel);
    // Three ticks to dig down, then a fresh run that is done at once.
    assert_eq!(one_by_one[1], ["dig", "dig", "dig", "dig"]);
    assert!(one_by_one[0].is_empty());
}
