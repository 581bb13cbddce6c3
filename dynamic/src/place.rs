//! `subtree(Name, PLACE)`: the subtree runs on a part of the context, of
//! another type, so it is an engine of its own over that type, reached
//! through `dyn`. Its node ids follow the parent's as the compiled table
//! splices them, and its events are shifted there by `Offset`.

use crate::build::{self, Source};
use crate::engine::{Engine, Placed};
use crate::inplace::Seen;
use crate::meta::NodeMeta;
use crate::registry::Registry;
use bt_grammar::Error;
use bt_runtime::{Observer, Offset, Status};
use std::sync::Arc;

pub(crate) type Project<C, P> = Arc<dyn Fn(&mut C) -> &mut P + Send + Sync>;

/// A placed tree, with its nodes' metadata; or the text's errors.
pub(crate) type Loaded<C> = Result<(Box<dyn Placed<C>>, Vec<NodeMeta>), Vec<Error>>;

/// A place in a registry: how to reach the part, and its leaves.
pub(crate) trait PlaceLoader<C: ?Sized>: Send + Sync {
    /// Builds tree `tree` of `src` over the part, its nodes numbered from
    /// `base`, its root a child of node `parent`.
    fn load(&self, src: &Source<'_>, tree: usize, base: usize, parent: usize) -> Loaded<C>;
}

pub(crate) struct PlaceEntry<C: ?Sized, P: ?Sized> {
    pub project: Project<C, P>,
    pub registry: Registry<P>,
}

impl<C: ?Sized + 'static, P: ?Sized + 'static> PlaceLoader<C> for PlaceEntry<C, P> {
    fn load(&self, src: &Source<'_>, tree: usize, base: usize, parent: usize) -> Loaded<C> {
        let (engine, mut meta) = build::build(src, tree, &self.registry)?;
        for node in &mut meta {
            node.id += base;
            node.parent = Some(node.parent.map_or(parent, |p| p + base));
        }
        let placed = PlacedTree {
            project: Arc::clone(&self.project),
            engine,
            base,
        };
        Ok((Box::new(placed), meta))
    }
}

struct PlacedTree<C: ?Sized, P: ?Sized> {
    project: Project<C, P>,
    engine: Engine<P>,
    base: usize,
}

impl<C: ?Sized, P: ?Sized> Placed<C> for PlacedTree<C, P> {
    fn pass(&mut self, ctx: &mut C, obs: &mut dyn Observer, wake: &mut bool) -> Status {
        let part = (self.project)(ctx);
        let mut obs = Offset::new(obs, self.base);
        self.engine.pass(part, &mut Seen(&mut obs), wake)
    }

    fn halt(&mut self, ctx: &mut C, obs: &mut dyn Observer) {
        let part = (self.project)(ctx);
        let mut obs = Offset::new(obs, self.base);
        self.engine.halt(part, &mut Seen(&mut obs));
    }
}
