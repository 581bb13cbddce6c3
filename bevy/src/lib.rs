//! Behavior trees compiled by `bt`, as Bevy ECS components.
//!
//! A compiled tree is a small plain struct that borrows nothing, so it is a
//! component as it is: [`Behavior<T>`] holds one per entity. A system ticks
//! each entity's tree over a context that borrows that entity's components
//! through a `Query`, one entity after another or with Bevy's parallel
//! iteration. When the entity is despawned, or its `Behavior` is replaced
//! or removed, whatever the tree had running is halted on the entity's
//! components ([`HaltOnEntity`]), so no action is left running on an entity
//! that has gone.
//!
//! ```
//! use bevy_ecs::prelude::*;
//! use bevy_ecs::world::EntityMut;
//! use bt::{Status, bt};
//! use bt_bevy::{Behavior, HaltOnEntity};
//!
//! #[derive(Component)]
//! struct Health(u32);
//!
//! /// What the tree sees of one entity during a tick.
//! struct Npc<'w> {
//!     hp: &'w mut Health,
//! }
//!
//! bt! {
//!     tree Medic(npc: Npc<'_>) {
//!         fallback {
//!             condition(npc.hp.0 >= 10)
//!             action({ npc.hp.0 += 1; Status::Running })
//!         }
//!     }
//! }
//!
//! impl HaltOnEntity for Medic {
//!     fn halt_on(&mut self, mut entity: EntityMut<'_>) {
//!         if let Some(mut hp) = entity.get_mut::<Health>() {
//!             self.halt(&mut Npc { hp: &mut hp });
//!         }
//!     }
//! }
//!
//! fn think(mut npcs: Query<(&mut Behavior<Medic>, &mut Health)>) {
//!     for (mut brain, mut hp) in &mut npcs {
//!         brain.tick(&mut Npc { hp: &mut hp });
//!     }
//! }
//!
//! let mut world = World::new();
//! let npc = world.spawn((Behavior::new(Medic::new()), Health(8))).id();
//! let mut schedule = Schedule::default();
//! schedule.add_systems(think);
//! schedule.run(&mut world);
//! schedule.run(&mut world);
//! assert_eq!(world.get::<Health>(npc).unwrap().0, 10);
//! ```

use bevy_ecs::change_detection::DetectChangesMut;
use bevy_ecs::component::{Component, Mutable, StorageType};
use bevy_ecs::lifecycle::{ComponentHook, HookContext};
use bevy_ecs::query::{IterQueryData, QueryItem};
use bevy_ecs::system::Query;
use bevy_ecs::world::{DeferredWorld, EntityMut};
use bt::Status;
use core::ops::{Deref, DerefMut};

/// How a tree halts on the entity it runs on: builds its context from the
/// entity's components and calls the tree's `halt`. Called when the entity
/// is despawned or its [`Behavior`] replaced or removed.
pub trait HaltOnEntity: Default + Send + Sync + 'static {
    /// Halts the tree on `entity`'s components.
    fn halt_on(&mut self, entity: EntityMut<'_>);
}

/// An entity's behavior tree, as a component. It dereferences to the tree,
/// so a system calls `tick` on it directly.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Behavior<T>(pub T);

impl<T> Behavior<T> {
    /// The component holding `tree`.
    pub const fn new(tree: T) -> Self {
        Behavior(tree)
    }
}

impl<T> Deref for Behavior<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.0
    }
}

impl<T> DerefMut for Behavior<T> {
    fn deref_mut(&mut self) -> &mut T {
        &mut self.0
    }
}

impl<T: HaltOnEntity> Component for Behavior<T> {
    const STORAGE_TYPE: StorageType = StorageType::Table;
    type Mutability = Mutable;

    // Runs before the component is dropped, whether it is replaced, removed
    // or despawned with its entity.
    fn on_discard() -> Option<ComponentHook> {
        Some(halt_discarded::<T>)
    }
}

/// Halts a `Behavior<T>` that is about to be dropped. The tree is taken
/// out of the component first (it is being dropped anyway), so that the
/// halt can borrow any of the entity's components, this one included.
fn halt_discarded<T: HaltOnEntity>(mut world: DeferredWorld<'_>, context: HookContext) {
    let Ok(mut entity) = world.get_entity_mut(context.entity) else {
        return;
    };
    let Some(mut behavior) = entity.get_mut::<Behavior<T>>() else {
        return;
    };
    let mut tree = core::mem::take(&mut behavior.bypass_change_detection().0);
    tree.halt_on(entity.reborrow());
}

/// A tree that builds its context from the components a query gives it, so
/// that [`tick_trees`] and [`tick_trees_in_parallel`] can tick it. A tree
/// whose context needs more than the entity's components (a resource, the
/// time) is ticked by a system of its own, written as these are.
pub trait EntityTree: HaltOnEntity {
    /// The components one tick borrows, as a query names them:
    /// `(&'static mut Position, &'static Health)`.
    type Data: IterQueryData;

    /// Ticks the tree on one entity's components.
    fn tick_on(&mut self, data: QueryItem<'_, '_, Self::Data>) -> Status;
}

/// A system ticking every entity's `Behavior<T>` on its own components,
/// one entity after another.
pub fn tick_trees<T: EntityTree>(mut trees: Query<(&'static mut Behavior<T>, T::Data)>) {
    for (mut tree, data) in &mut trees {
        tree.0.tick_on(data);
    }
}

/// As [`tick_trees`], with Bevy's parallel iteration over the entities.
pub fn tick_trees_in_parallel<T: EntityTree>(
    mut trees: Query<(&'static mut Behavior<T>, T::Data)>,
) {
    trees.par_iter_mut().for_each(|(mut tree, data)| {
        tree.0.tick_on(data);
    });
}
