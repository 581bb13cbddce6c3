//! Loading: the parsed text laid out as one arena, every name resolved in
//! the registry once, every error collected.
//!
//! The arena holds the main tree's own nodes in pre-order, then each
//! inline subtree's (a copy per `subtree` node, as a compiled tree embeds
//! one per node), in the order the compiled `NODES` table lists them: a
//! tree's own nodes, then each of its subtrees' tables. Node ids follow
//! that table; a placed subtree's nodes are numbered in it too, though they
//! live in their own engine. The walk is iterative, so no text, however
//! deep through its subtrees, overflows the stack.

use crate::engine::{
    CustomSlot, Engine, F, Hooks, How, IDLE, Kid, Masks, Node, Op, S, State, SwitchSlot, TaskSlot,
    Unit,
};
use crate::inplace::MAX_DEPTH;
use crate::inplace::{self, Run};
use crate::leaf;
use crate::meta::NodeMeta;
use crate::place::PlaceLoader;
use crate::registry::{Entry, Inner, Registry};
use bt_grammar::{self as ast, Error, Fragment, HookKind, Span, leaf_key, leaf_label};
use bt_nodes::NodeKind;
use std::collections::BTreeMap;
use std::sync::Arc;

/// The parsed text the trees come from.
pub(crate) struct Source<'t> {
    pub text: &'t str,
    pub file: &'t ast::File,
    /// Where each line after the first starts, for nodes' line numbers.
    pub lines: Vec<usize>,
}

impl<'t> Source<'t> {
    pub(crate) fn new(text: &'t str, file: &'t ast::File) -> Self {
        let lines = text.match_indices('\n').map(|(i, _)| i + 1).collect();
        Source { text, file, lines }
    }

    /// The 1-based line of byte `offset`.
    fn line(&self, offset: usize) -> u32 {
        self.lines.partition_point(|&start| start <= offset) as u32 + 1
    }

    /// The tree named `name` (or, for a path, by its last segment).
    pub(crate) fn tree(&self, name: &str) -> Option<usize> {
        let last = name.rsplit("::").next().unwrap_or(name).trim();
        let trees = &self.file.trees;
        (trees.iter().position(|t| t.name.text == name))
            .or_else(|| trees.iter().position(|t| t.name.text == last))
    }
}

/// Builds tree `tree` of `src` over `C`, with its subtrees.
pub(crate) fn build<C: ?Sized + 'static>(
    src: &Source<'_>,
    tree: usize,
    registry: &Registry<C>,
) -> Result<(Engine<C>, Vec<NodeMeta>), Vec<Error>> {
    let mut b = Builder {
        src,
        reg: &registry.inner,
        engine: Engine::new(),
        meta: Vec::new(),
        errors: Vec::new(),
        depth: Vec::new(),
    };
    b.engine.clock = registry.inner.clock.clone();
    b.engine.units.push(Unit::default());
    let mut pending = vec![Pending::Inline {
        tree,
        unit: 0,
        parent: None,
        depth: 0,
    }];
    while let Some(p) = pending.pop() {
        match p {
            Pending::Inline { .. } => {
                let subs = b.lay_out(&p);
                pending.extend(subs.into_iter().rev());
            }
            Pending::Placed {
                node,
                id,
                tree,
                loader,
            } => b.place(node, id, tree, &*loader),
        }
    }
    if !b.errors.is_empty() {
        return Err(b.errors);
    }
    // Ticks down a path, and halts down from a node of it, are the most
    // frames the stack ever holds (engine.rs).
    let deepest = b.depth.iter().copied().max().unwrap_or(0) as usize;
    b.engine.stack = Vec::with_capacity(2 * deepest + 4);
    let e = &mut b.engine;
    let at = e.nodes.get(e.units[0].root as usize).map(|n| n.entry);
    e.root_at = at.filter(|&at| e.kids[at as usize].run.is_some());
    Ok((b.engine, b.meta))
}

/// A tree still to lay out: inline, as unit `unit`, its root a child of
/// node id `parent` at `depth`; or placed, for subtree node `node`.
enum Pending<C: ?Sized> {
    Inline {
        tree: usize,
        unit: u32,
        parent: Option<usize>,
        depth: u32,
    },
    Placed {
        node: u32,
        id: usize,
        tree: usize,
        loader: Arc<dyn PlaceLoader<C>>,
    },
}

/// One AST node in pre-order, with its parent (an index into the order),
/// whether it lies in a `switch` arm, and the arm's pattern it heads.
struct Walked<'t> {
    node: &'t ast::Node,
    parent: Option<usize>,
    in_arm: bool,
    arm: Option<Span>,
}

/// A unit's own custom, subtree and counted nodes, as it is laid out.
#[derive(Default)]
struct Lists {
    customs: Vec<u32>,
    subs: Vec<u32>,
    counts: Vec<u32>,
}

struct Builder<'s, 't, C: ?Sized> {
    src: &'s Source<'t>,
    reg: &'s Inner<C>,
    engine: Engine<C>,
    meta: Vec<NodeMeta>,
    errors: Vec<Error>,
    /// Each arena node's depth, a subtree's frame counted.
    depth: Vec<u32>,
}

impl<'t, C: ?Sized + 'static> Builder<'_, 't, C> {
    /// Lays out one inline tree's own nodes; returns its subtrees, in order.
    fn lay_out(&mut self, p: &Pending<C>) -> Vec<Pending<C>> {
        let &Pending::Inline {
            tree,
            unit,
            parent,
            depth,
        } = p
        else {
            return Vec::new();
        };
        let t = &self.src.file.trees[tree];
        let Some(root) = &t.root else {
            return Vec::new();
        };
        let order = walk(root);
        let (arena, ids) = (self.engine.nodes.len(), self.meta.len());
        let mut kids: Vec<Vec<u32>> = vec![Vec::new(); order.len()];
        for (i, w) in order.iter().enumerate() {
            if let Some(p) = w.parent {
                kids[p].push((arena + i) as u32);
            }
        }
        let (mut lists, mut pending) = (Lists::default(), Vec::new());
        let kids_from = self.engine.kids.len();
        // The root's entry; each node's children's follow with the node.
        self.engine.kids.push(unresolved(arena as u32));
        for (i, w) in order.iter().enumerate() {
            let id = ids + i;
            let parent_id = w.parent.map(|p| ids + p).or(parent);
            let d = w.parent.map_or(depth + 1, |p| self.depth[arena + p] + 1);
            self.depth.push(d);
            let under_custom = w.parent.is_some_and(|p| is_custom(order[p].node));
            self.meta.push(self.meta_of(w, id, parent_id, &t.name.text));
            let start = self.engine.kids.len() as u32;
            self.engine
                .kids
                .extend(kids[i].iter().map(|&c| unresolved(c)));
            let mut node = Node {
                op: Op::AlwaysFailure,
                id: id as u32,
                kids: start,
                len: kids[i].len() as u32,
                slot: 0,
                hooks: self.hooks(&w.node.hooks),
                under_custom,
                how: How::Frame,
                entry: 0,
            };
            let at = (arena + i) as u32;
            if let ast::NodeKind::Subtree { tree, place } = &w.node.kind {
                lists.subs.push(at);
                pending.extend(self.subtree(&mut node, at, tree, *place, d));
            } else {
                self.resolve(&mut node, w, &mut lists, at);
            }
            node.how = self.leaf_how(&node);
            self.engine.nodes.push(node);
            self.engine.state.push(State::default());
        }
        self.ticked_how(arena, kids_from);
        self.engine.units[unit as usize].root = arena as u32;
        self.finish_unit(unit as usize, lists);
        pending
    }

    /// A leaf ticked in place: its kind, if it keeps no state and has no
    /// guards or completion hooks (an `#[on_halted]` hook runs in its halt,
    /// which is the same either way); otherwise `How::Frame`.
    fn leaf_how(&self, node: &Node) -> How {
        let h = match node.hooks {
            0 => Hooks::default(),
            h => self.engine.hooks[h as usize - 1],
        };
        let quiet = [h.on_success, h.on_failure, h.post]
            .iter()
            .all(Option::is_none);
        let leaf = matches!(
            node.op,
            Op::Condition | Op::Action | Op::AlwaysSuccess | Op::AlwaysFailure
        );
        if leaf && quiet && !h.has_guards() {
            How::Leaf
        } else {
            How::Frame
        }
    }

    /// Once a unit's nodes (from arena index `from`) and their entries
    /// (from `kids_from`) are laid out: which of its nodes are ticked in
    /// place (`How::Nested`, `How::Leaf`), and their objects. A group ticked
    /// in place takes its children's objects, which leaves their entries
    /// empty: only the group ticks or halts them.
    fn ticked_how(&mut self, from: usize, kids_from: usize) {
        let e = &mut self.engine;
        for i in kids_from..e.kids.len() {
            let n = e.kids[i].node as usize;
            e.nodes[n].entry = i as u32;
        }
        // Levels above the leaves, children before parents (pre-order
        // reversed); 0 for a plain leaf, and for a node ticked in a frame.
        let mut level = vec![0u8; e.nodes.len() - from];
        for n in (from..e.nodes.len()).rev() {
            let node = e.nodes[n];
            let kids = &e.kids[node.kids as usize..(node.kids + node.len) as usize];
            let kind = matches!(
                node.op,
                Op::Sequence | Op::Fallback | Op::ReactiveSequence | Op::ReactiveFallback
            );
            if kind && node.hooks == 0 && !kids.is_empty() && kids.iter().all(|k| k.run.is_some()) {
                let below = kids.iter().map(|k| level[k.node as usize - from]).max();
                let l = below.unwrap_or(0) + 1;
                if l <= MAX_DEPTH {
                    (level[n - from], e.nodes[n].how) = (l, How::Nested);
                }
            }
            let run = in_place(e, n);
            e.kids[node.entry as usize].run = run;
        }
    }

    /// Records a unit's lists.
    fn finish_unit(&mut self, unit: usize, lists: Lists) {
        let mut range = |list: Vec<u32>| {
            let start = self.engine.lists.len() as u32;
            self.engine.lists.extend(list);
            (start, self.engine.lists.len() as u32)
        };
        let u = &mut self.engine.units[unit];
        (u.customs, u.subs, u.counts) =
            (range(lists.customs), range(lists.subs), range(lists.counts));
    }

    /// A `subtree` node: a unit of its own, or a placed tree.
    fn subtree(
        &mut self,
        node: &mut Node,
        at: u32,
        name: &ast::Ident,
        place: Option<Fragment>,
        depth: u32,
    ) -> Option<Pending<C>> {
        let reg = self.reg;
        let Some(tree) = self.src.tree(&name.text) else {
            let names: Vec<&str> = self
                .src
                .file
                .trees
                .iter()
                .map(|t| t.name.text.as_str())
                .collect();
            let help = match bt_grammar::suggest(&name.text, &names) {
                Some(n) => format!("did you mean `{n}`?"),
                None => "a loaded tree's subtrees are trees of the same text".to_owned(),
            };
            let message = format!("this text has no tree named `{}`", name.text);
            self.errors
                .push(Error::new(name.span, message).with_help(help));
            return None;
        };
        let id = node.id as usize;
        match place {
            None => {
                let unit = self.engine.units.len() as u32;
                self.engine.units.push(Unit::default());
                (node.op, node.slot) = (Op::Subtree, unit);
                // The subtree's frame, then its root's.
                let depth = depth + 1;
                Some(Pending::Inline {
                    tree,
                    unit,
                    parent: Some(id),
                    depth,
                })
            }
            Some(place) => {
                let loader = self.lookup(&reg.places, Entry::Place, place.inner)?;
                node.op = Op::Placed;
                Some(Pending::Placed {
                    node: at,
                    id,
                    tree,
                    loader,
                })
            }
        }
    }

    /// A placed subtree's own engine, its nodes numbered after those so far.
    fn place(&mut self, node: u32, id: usize, tree: usize, loader: &dyn PlaceLoader<C>) {
        match loader.load(self.src, tree, self.meta.len(), id) {
            Ok((placed, meta)) => {
                self.engine.nodes[node as usize].slot = self.engine.placed.len() as u32;
                self.engine.placed.push(placed);
                self.meta.extend(meta);
            }
            Err(errors) => self.errors.extend(errors),
        }
    }

    /// The node's metadata, as the code generator writes it (lower.rs).
    fn meta_of(&self, w: &Walked<'_>, id: usize, parent: Option<usize>, tree: &str) -> NodeMeta {
        let text = self.src.text;
        let node = w.node;
        let type_name = match &node.kind {
            ast::NodeKind::CustomControl(f, _) | ast::NodeKind::CustomDecorator(f, _) => {
                bt_grammar::leaf_type(f.inner.text(text))
                    .or_else(|| self.custom_factory(node).map(|c| c.type_name))
            }
            _ => None,
        };
        NodeMeta {
            id,
            kind: kind_of(&node.kind),
            label: label_of(text, node),
            labelled: node.label.is_some(),
            parent,
            arm: w.arm.map(|s| leaf_label(s.text(text))),
            type_name,
            line: self.src.line(node.keyword.start),
            tree: tree.to_owned(),
        }
    }

    fn custom_factory(&self, node: &ast::Node) -> Option<crate::registry::CustomFactory<C>> {
        let text = self.src.text;
        match &node.kind {
            ast::NodeKind::CustomControl(f, _) => {
                self.reg.controls.get(&leaf_key(f.inner.text(text)))
            }
            ast::NodeKind::CustomDecorator(f, _) => {
                self.reg.decorators.get(&leaf_key(f.inner.text(text)))
            }
            _ => None,
        }
        .cloned()
    }

    /// Everything but a subtree: its kind's op and what the op needs.
    fn resolve(&mut self, node: &mut Node, w: &Walked<'_>, lists: &mut Lists, at: u32) {
        use ast::NodeKind as N;
        let reg = self.reg;
        match &w.node.kind {
            N::Control(c, _) => node.op = self.control(*c, node),
            N::Decorator(d, _) => {
                node.op = self.decorator(*d, w.node);
                if matches!(
                    node.op,
                    Op::Repeat(ast::Count::Times(2..)) | Op::Retry(ast::Count::Times(2..))
                ) {
                    lists.counts.push(at);
                }
            }
            N::Switch { expr, arms } => self.switch(node, *expr, arms),
            N::CustomControl(..) | N::CustomDecorator(..) => {
                self.custom(node, w);
                lists.customs.push(at);
            }
            N::Condition(f) => {
                node.op = Op::Condition;
                node.slot = self.condition(f.inner).unwrap_or(0);
            }
            N::Action(f) => {
                node.op = Op::Action;
                node.slot = self.action(f.inner).unwrap_or(0);
            }
            N::Task(f) => {
                node.op = Op::Task;
                if let Some(make) = self.lookup(&reg.tasks, Entry::Task, f.inner) {
                    node.slot = self.engine.tasks.len() as u32;
                    self.engine.tasks.push(TaskSlot {
                        task: make(),
                        running: false,
                    });
                }
            }
            N::Builtin(b) => {
                node.op = match *b {
                    ast::Builtin::AlwaysSuccess => Op::AlwaysSuccess,
                    ast::Builtin::AlwaysFailure => Op::AlwaysFailure,
                    ast::Builtin::Sleep(ms) => {
                        if ms > 0 {
                            self.needs_clock(w.node);
                        }
                        Op::Sleep(ms)
                    }
                };
            }
            N::Subtree { .. } => {}
        }
    }

    fn control(&mut self, c: ast::Control, node: &mut Node) -> Op {
        use ast::Control as K;
        let count = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        match c {
            K::Sequence => Op::Sequence,
            K::Fallback => Op::Fallback,
            K::SequenceWithMemory => Op::SequenceWithMemory,
            K::ReactiveSequence => Op::ReactiveSequence,
            K::ReactiveFallback => Op::ReactiveFallback,
            K::IfThenElse => Op::IfThenElse,
            K::WhileDoElse => Op::WhileDoElse,
            K::Parallel {
                success,
                failure,
                success_relative,
            } => {
                node.slot = self.masks();
                Op::Parallel {
                    success: count(success),
                    failure: count(failure),
                    relative: success_relative,
                }
            }
            K::ParallelAll { max_failures } => {
                node.slot = self.masks();
                Op::ParallelAll {
                    max_failures: count(max_failures),
                }
            }
        }
    }

    fn masks(&mut self) -> u32 {
        self.engine.masks.push(Masks::default());
        self.engine.masks.len() as u32 - 1
    }

    fn decorator(&mut self, d: ast::Decorator, node: &ast::Node) -> Op {
        use ast::Decorator as D;
        match d {
            D::Inverter => Op::Inverter,
            D::ForceSuccess => Op::ForceSuccess,
            D::ForceFailure => Op::ForceFailure,
            D::Repeat(c) => Op::Repeat(c),
            D::Retry(c) => Op::Retry(c),
            D::KeepRunningUntilFailure => Op::KeepRunningUntilFailure,
            D::RunOnce { then_skip } => Op::RunOnce { then_skip },
            D::Delay(ms) => {
                self.needs_clock(node);
                Op::Delay(ms)
            }
            D::Timeout(ms) => {
                self.needs_clock(node);
                Op::Timeout(ms)
            }
        }
    }

    fn needs_clock(&mut self, node: &ast::Node) {
        if self.reg.clock.is_none() {
            let message = format!(
                "`{}` reads the time, but the registry has no clock",
                node.keyword_text()
            );
            let help = "give it one with `Registry::clock` or, for a context that is a `bt::Clock`, `Registry::with_clock`";
            self.errors
                .push(Error::new(node.keyword, message).with_help(help));
        }
    }

    /// SW-1: the selector, and the arms' patterns as keys.
    fn switch(&mut self, node: &mut Node, expr: Fragment, arms: &[ast::Arm]) {
        let reg = self.reg;
        node.op = Op::Switch;
        let Some(select) = self.lookup(&reg.switches, Entry::Switch, expr.inner) else {
            return;
        };
        let patterns: Vec<String> = arms
            .iter()
            .map(|a| leaf_key(a.pattern.text(self.src.text)))
            .collect();
        let wildcard = patterns.iter().position(|p| p == "_").map(|i| i as u32);
        node.slot = self.engine.switches.len() as u32;
        self.engine.switches.push(SwitchSlot {
            select,
            patterns,
            wildcard,
        });
    }

    /// CUSTOM-1: the node's value, built once.
    fn custom(&mut self, node: &mut Node, w: &Walked<'_>) {
        node.op = Op::Custom;
        let (f, entry) = match &w.node.kind {
            ast::NodeKind::CustomControl(f, _) => (*f, Entry::Control),
            ast::NodeKind::CustomDecorator(f, _) => (*f, Entry::Decorator),
            _ => return,
        };
        if w.in_arm {
            let message = format!(
                "`{}(...)` cannot be inside a `switch` arm, as in a compiled tree: its children are ticked from the node's own code, where the arm's bindings are not in scope",
                w.node.keyword_text()
            );
            self.errors.push(Error::new(w.node.keyword, message));
        }
        let reg = self.reg;
        let map = if entry == Entry::Control {
            &reg.controls
        } else {
            &reg.decorators
        };
        let Some(factory) = self.lookup(map, entry, f.inner) else {
            return;
        };
        let name = self
            .meta
            .last()
            .and_then(|m| m.type_name.clone())
            .unwrap_or_default();
        node.slot = self.engine.customs.len() as u32;
        self.engine.customs.push(CustomSlot {
            value: Some((factory.make)()),
            state: IDLE,
            kids: 0,
            idle_at_halt: false,
            name,
        });
    }

    fn condition(&mut self, at: Span) -> Option<u32> {
        let reg = self.reg;
        let f = self.lookup(&reg.conditions, Entry::Condition, at)?;
        self.engine.conds.push(f);
        Some(self.engine.conds.len() as u32 - 1)
    }

    fn action(&mut self, at: Span) -> Option<u32> {
        let reg = self.reg;
        let f = self.lookup(&reg.actions, Entry::Action, at)?;
        self.engine.acts.push(f);
        Some(self.engine.acts.len() as u32 - 1)
    }

    /// The node's guards (conditions) and hooks (actions); 0 for none.
    fn hooks(&mut self, hooks: &[ast::Hook]) -> u32 {
        if hooks.is_empty() {
            return 0;
        }
        let mut h = Hooks::default();
        for hook in hooks {
            let at = hook.expr.inner;
            let slot = match hook.kind {
                k if k.is_guard() => self.condition(at),
                _ => self.action(at),
            };
            let field = match hook.kind {
                HookKind::FailureIf => &mut h.failure_if,
                HookKind::SuccessIf => &mut h.success_if,
                HookKind::SkipIf => &mut h.skip_if,
                HookKind::While => &mut h.while_,
                HookKind::OnSuccess => &mut h.on_success,
                HookKind::OnFailure => &mut h.on_failure,
                HookKind::Post => &mut h.post,
                HookKind::OnHalted => &mut h.on_halted,
            };
            *field = slot;
        }
        self.engine.hooks.push(h);
        self.engine.hooks.len() as u32
    }

    /// The entry named by the text at `at`, or an error saying which names
    /// come close.
    fn lookup<V: Clone>(&mut self, map: &BTreeMap<String, V>, entry: Entry, at: Span) -> Option<V> {
        let key = leaf_key(at.text(self.src.text));
        if let Some(v) = map.get(&key) {
            return Some(v.clone());
        }
        let names = self.reg.names(entry);
        let elsewhere = Entry::ALL
            .into_iter()
            .find(|&e| e != entry && self.reg.names(e).contains(&key.as_str()));
        let help = match (bt_grammar::suggest(&key, &names), elsewhere) {
            (Some(near), _) => format!("did you mean `{near}`?"),
            (None, Some(other)) => format!(
                "`{key}` is registered as {}, not as {}",
                other.name(),
                entry.name()
            ),
            (None, None) => format!("register it with `Registry::{}`", entry.method()),
        };
        let message = format!("the registry has no {} `{key}`", entry.noun());
        self.errors.push(Error::new(at, message).with_help(help));
        None
    }
}

/// `root` and its descendants in pre-order, iteratively.
fn walk(root: &ast::Node) -> Vec<Walked<'_>> {
    let mut order = Vec::new();
    let mut stack = vec![Walked {
        node: root,
        parent: None,
        in_arm: false,
        arm: None,
    }];
    while let Some(w) = stack.pop() {
        let at = order.len();
        let (in_arm, node) = (w.in_arm, w.node);
        order.push(w);
        let children: Vec<(&ast::Node, Option<Span>)> = match &node.kind {
            ast::NodeKind::Switch { arms, .. } => {
                arms.iter().map(|a| (&a.node, Some(a.pattern))).collect()
            }
            _ => node.children().iter().map(|c| (c, None)).collect(),
        };
        let switch = matches!(node.kind, ast::NodeKind::Switch { .. });
        stack.extend(children.into_iter().rev().map(|(c, arm)| Walked {
            node: c,
            parent: Some(at),
            in_arm: in_arm || switch,
            arm,
        }));
    }
    order
}

/// Node `n`'s entry before the unit is laid out (`Builder::ticked_how`).
fn unresolved<C: ?Sized>(n: u32) -> Kid<C> {
    Kid { node: n, run: None }
}

/// Node `n`'s object if it is ticked in place; a leaf whose entry the
/// registry lacks (the load fails) has none. A group takes its children's
/// objects, which are built (`ticked_how`).
fn in_place<C: ?Sized + 'static>(e: &mut Engine<C>, n: usize) -> Option<Box<dyn Run<C>>> {
    let node = e.nodes[n];
    let (id, slot) = (node.id, node.slot as usize);
    let hooks = (node.hooks as usize).checked_sub(1).map(|h| e.hooks[h]);
    let halted = hooks
        .and_then(|h| h.on_halted)
        .and_then(|a| e.acts.get(a as usize).cloned());
    match (node.how, node.op) {
        (How::Frame, _) => None,
        (How::Nested, op) => {
            let range = node.kids as usize..(node.kids + node.len) as usize;
            let kids = e.kids[range].iter_mut().map(|k| k.run.take());
            let kids: Option<Vec<Box<dyn Run<C>>>> = kids.collect();
            let sequence = matches!(op, Op::Sequence | Op::ReactiveSequence);
            let reactive = matches!(op, Op::ReactiveSequence | Op::ReactiveFallback);
            kids.map(|kids| inplace::group(kids, id, sequence, reactive))
        }
        (_, Op::Condition) => e.conds.get(slot).map(|f| Arc::clone(f).leaf(id, halted)),
        (_, Op::Action) => e.acts.get(slot).map(|f| Arc::clone(f).leaf(id, halted)),
        (_, Op::AlwaysSuccess) => Some(leaf::constant(S, id, halted)),
        _ => Some(leaf::constant(F, id, halted)),
    }
}

fn is_custom(node: &ast::Node) -> bool {
    matches!(
        node.kind,
        ast::NodeKind::CustomControl(..) | ast::NodeKind::CustomDecorator(..)
    )
}

/// The catalogue's kind of a node.
fn kind_of(kind: &ast::NodeKind) -> NodeKind {
    use ast::NodeKind as N;
    match kind {
        N::Control(c, _) => c.kind(),
        N::Decorator(d, _) => d.kind(),
        N::Builtin(b) => b.kind(),
        N::Switch { .. } => NodeKind::Switch,
        N::CustomControl(..) => NodeKind::CustomControl,
        N::CustomDecorator(..) => NodeKind::CustomDecorator,
        N::Condition(_) => NodeKind::Condition,
        N::Action(_) => NodeKind::Action,
        N::Task(_) => NodeKind::Task,
        N::Subtree { .. } => NodeKind::Subtree,
    }
}

/// The user's label, or else the node as written (lower.rs `label`).
fn label_of(text: &str, node: &ast::Node) -> String {
    use ast::NodeKind as N;
    match (&node.label, &node.kind) {
        (Some(l), _) => l.text.clone(),
        (
            None,
            N::Condition(f)
            | N::Action(f)
            | N::Task(f)
            | N::CustomControl(f, _)
            | N::CustomDecorator(f, _),
        ) => leaf_label(f.inner.text(text)),
        (None, N::Subtree { tree, .. }) => leaf_label(tree.span.text(text)),
        (None, N::Switch { expr, .. }) => format!("switch({})", leaf_label(expr.inner.text(text))),
        (None, _) => {
            // The keyword with its parameters, as written: `repeat(3)`.
            let rest = &text[node.keyword.start..node.span.end];
            leaf_label(rest[..rest.find('{').unwrap_or(rest.len())].trim_end())
        }
    }
}
