//! A tree loaded from text.

use crate::build::{self, Source};
use crate::engine::{Engine, R};
use crate::error::LoadError;
use crate::inplace::{Ob, Seen};
use crate::meta::NodeMeta;
use crate::registry::Registry;
use bt_grammar::{Error, Span};
use bt_runtime::{NoObserver, Observer, Status};
use std::sync::Arc;

/// A behavior tree loaded from DSL text and interpreted, with the compiled
/// trees' semantics: the same text, over leaves that do the same, makes
/// the same leaf calls, halts and observer events, tick by tick, as the
/// tree `bt!` compiles it to (see `docs/semantics.md`).
///
/// Its methods are those of a compiled tree (`bt::Tree`). Ticking and
/// halting allocate nothing and do not recurse over the tree: its nodes
/// lie in one arena, ticked from an explicit stack reserved when the tree
/// is loaded.
///
/// A `DynTree` holds the task objects and custom nodes its registry built,
/// which need not be `Send`, so it is not `Send` either: load it on the
/// thread that ticks it (the [`Registry`] itself is `Send + Sync`).
pub struct DynTree<C: ?Sized + 'static> {
    engine: Engine<C>,
    /// Shared, so observers can borrow it while the tree ticks.
    nodes: Arc<[NodeMeta]>,
    registry: Registry<C>,
    /// The tree asked for by name, if it was; otherwise the text's first.
    name: Option<String>,
}

impl<C: ?Sized + 'static> DynTree<C> {
    /// Loads the first tree of `text`; the trees its `subtree(..)` nodes
    /// name come from the same text, and every leaf from `registry`.
    pub fn load(text: &str, registry: &Registry<C>) -> Result<Self, LoadError> {
        Self::build(text, None, registry)
    }

    /// Loads the tree of `text` named `name`.
    pub fn load_tree(text: &str, name: &str, registry: &Registry<C>) -> Result<Self, LoadError> {
        Self::build(text, Some(name), registry)
    }

    fn build(text: &str, name: Option<&str>, registry: &Registry<C>) -> Result<Self, LoadError> {
        let parsed = bt_grammar::parse(text);
        if !parsed.errors.is_empty() {
            return Err(LoadError::new(text, parsed.errors));
        }
        let src = Source::new(text, &parsed.file);
        let tree = match name {
            Some(name) => src.tree(name).ok_or_else(|| no_tree(text, &src, name))?,
            None if parsed.file.trees.is_empty() => {
                let e = Error::new(Span::new(0, 0), "this text has no tree")
                    .with_help("a tree is written `tree Name(ctx: Context) { ... }`");
                return Err(LoadError::new(text, vec![e]));
            }
            None => 0,
        };
        let (engine, nodes) =
            build::build(&src, tree, registry).map_err(|e| LoadError::new(text, e))?;
        Ok(DynTree {
            engine,
            nodes: nodes.into(),
            registry: registry.clone(),
            name: name.map(str::to_owned),
        })
    }

    /// Ticks the tree (BT.CPP `tickOnce`, TICK-2): one pass from the root,
    /// then another as long as the root is running and a yielding node
    /// asked to be woken.
    pub fn tick(&mut self, ctx: &mut C) -> Status {
        self.passes(ctx, &mut NoObserver)
    }

    /// Ticks the tree, reporting every node's events to `observer`.
    pub fn tick_with<O: Observer>(&mut self, ctx: &mut C, observer: &mut O) -> Status {
        observer.on_tick();
        self.passes(ctx, &mut Seen(observer))
    }

    /// Passes while the root runs and a yielding node asked to be woken.
    #[inline]
    fn passes<B: Ob>(&mut self, ctx: &mut C, observer: &mut B) -> Status {
        loop {
            let mut wake = false;
            let status = self.engine.pass(ctx, observer, &mut wake);
            if !(wake && status == R) {
                return status;
            }
        }
    }

    /// Exactly one pass from the root (BT.CPP `tickExactlyOnce`, TICK-1).
    pub fn tick_exactly_once(&mut self, ctx: &mut C) -> Status {
        self.engine.pass(ctx, &mut NoObserver, &mut false)
    }

    /// Halts every running node, top-down, then resets the idle ones, so
    /// the tree is as a fresh one apart from what a halt keeps (TICK-4,
    /// HALT-1); every custom node gets `on_halted` (CUSTOM-4).
    pub fn halt(&mut self, ctx: &mut C) {
        self.halt_with(ctx, &mut NoObserver);
    }

    /// Halts every running node, reporting each halt to `observer`.
    pub fn halt_with<O: Observer>(&mut self, ctx: &mut C, observer: &mut O) {
        self.engine.halt(ctx, &mut Seen(observer));
    }

    /// Replaces the tree with the same tree of `text` (the first, or the
    /// one of the name it was loaded by), over the same registry.
    ///
    /// The new tree is built first: if `text` does not load, the error is
    /// returned and this tree is left exactly as it was, running nodes and
    /// all (it is not halted). Otherwise this tree is halted on `ctx`, so
    /// that no action is left running (HALT-2), and the new one takes its
    /// place, every node idle.
    pub fn reload(&mut self, text: &str, ctx: &mut C) -> Result<(), LoadError> {
        let new = Self::build(text, self.name.as_deref(), &self.registry)?;
        self.halt(ctx);
        *self = new;
        Ok(())
    }

    /// Every node's metadata, indexed by node id: the compiled `NODES`.
    pub fn nodes(&self) -> &[NodeMeta] {
        &self.nodes
    }

    /// The same table, shared: what renderings and observers borrow
    /// ([`NodeMeta::infos`]) while the tree ticks. A reload gives the tree
    /// a new table; this one lives on until its last holder drops it.
    pub fn table(&self) -> Arc<[NodeMeta]> {
        Arc::clone(&self.nodes)
    }

    /// Gives every node the line `line` maps its line to: a tree loaded
    /// from a text written for another (the XML's) shows that one's lines.
    pub(crate) fn relines(&mut self, line: impl Fn(u32) -> u32) {
        self.nodes = self
            .nodes
            .iter()
            .map(|n| NodeMeta {
                line: line(n.line),
                ..n.clone()
            })
            .collect();
    }

    /// How many nodes the tree has, subtrees included.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The registry the tree was loaded with, which `reload` uses.
    pub fn registry(&self) -> &Registry<C> {
        &self.registry
    }
}

impl<C: ?Sized + 'static> std::fmt::Debug for DynTree<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DynTree")
            .field("tree", &self.nodes.first().map(|n| n.tree.as_str()))
            .field("nodes", &self.nodes.len())
            .finish_non_exhaustive()
    }
}

fn no_tree(text: &str, src: &Source<'_>, name: &str) -> LoadError {
    let names: Vec<&str> = src
        .file
        .trees
        .iter()
        .map(|t| t.name.text.as_str())
        .collect();
    let mut e = Error::new(
        Span::new(0, 0),
        format!("this text has no tree named `{name}`"),
    );
    if let Some(near) = bt_grammar::suggest(name, &names) {
        e = e.with_help(format!("did you mean `{near}`?"));
    }
    LoadError::new(text, vec![e])
}
