//! What the trees need once read: every leaf's ports in order with defaults
//! filled in, each tree's keys mapped to the context's fields across subtree
//! remappings, and the type of every key and port.

use super::ir::{HookBody, Kind, Node, PortArg, Tree, Value};
use super::model::{Category, Dir, LeafDecl};
use super::rustify::{self, Hint};
use super::types::{Ty, Types, Var};
use crate::error::{Errors, Pos};
use crate::expr;
use crate::remap::{self, Call, Maps};
use std::collections::{BTreeMap, HashMap, HashSet};

/// Ports by `(ID, port)`.
pub type Ports = HashSet<(String, String)>;

/// The result: fields, their types, and how each tree names them.
pub struct Analysis {
    /// Each tree's local keys that are another field.
    pub maps: Maps,
    /// Every field of the context and its type, in name order.
    pub keys: BTreeMap<String, Ty>,
    /// Every port's type.
    pub ports: HashMap<(String, String), Ty>,
    /// The ports, by `(ID, port)`, whose Rust arguments are `Option`s: a
    /// leaf's that some node leaves unset with no default, and a custom
    /// node's without a default.
    pub optional: Ports,
    /// The input ports of custom nodes whose type is the user's: their
    /// constructors take an accessor (`Input<T>`) that reads a key.
    pub keyed: Ports,
}

impl Analysis {
    /// The field a tree's local key is.
    pub fn global(&self, tree: usize, key: &str) -> String {
        global(&self.maps, tree, key)
    }
}

fn global(maps: &Maps, tree: usize, key: &str) -> String {
    maps.get(tree)
        .and_then(|m| m.get(key))
        .cloned()
        .unwrap_or_else(|| key.to_owned())
}

fn visit<'a>(node: &'a Node, f: &mut dyn FnMut(&'a Node)) {
    f(node);
    for c in node.children() {
        visit(c, f);
    }
}

/// Runs every analysis; `None` after errors.
pub fn analyze(
    trees: &mut [Tree],
    used: &[String],
    decls: &BTreeMap<String, LeafDecl>,
    errors: &mut Errors,
) -> Option<Analysis> {
    for t in trees.iter_mut() {
        if let Some(root) = &mut t.root {
            complete(root, decls, errors);
        }
    }
    if errors.len() > 0 {
        return None;
    }
    let (maps, locals) = remapped(trees, errors);
    let fields = fields(trees, &maps, &locals, errors);
    if errors.len() > 0 {
        return None;
    }
    let (keys, ports) = infer(trees, used, decls, &maps, &fields, errors)?;
    let (optional, keyed) = optional_and_keyed(trees, decls, &ports);
    Some(Analysis {
        maps,
        keys,
        ports,
        optional,
        keyed,
    })
}

/// Each tree's local keys (where each is first used), and how subtree
/// remappings make them another tree's.
fn remapped(trees: &[Tree], errors: &mut Errors) -> (Maps, Vec<BTreeMap<String, Pos>>) {
    let index: HashMap<&str, usize> = trees
        .iter()
        .enumerate()
        .map(|(i, t)| (t.id.as_str(), i))
        .collect();
    let mut calls = Vec::new();
    let mut locals: Vec<BTreeMap<String, Pos>> = vec![BTreeMap::new(); trees.len()];
    for (i, t) in trees.iter().enumerate() {
        if let Some(root) = &t.root {
            visit(root, &mut |n| {
                collect(n, i, &index, &mut calls, &mut locals[i])
            });
        }
    }
    let relevant = |tree: usize, local: &str, _: &str| locals[tree].contains_key(local);
    let maps = remap::resolve(trees.len(), &calls, &relevant, errors);
    (maps, locals)
}

/// The context's fields, each where it is first used: every tree's keys
/// after remapping, which must be Rust identifiers and must not meet in one
/// tree.
fn fields(
    trees: &[Tree],
    maps: &Maps,
    locals: &[BTreeMap<String, Pos>],
    errors: &mut Errors,
) -> BTreeMap<String, Pos> {
    let mut fields: BTreeMap<String, Pos> = BTreeMap::new();
    for (i, t) in trees.iter().enumerate() {
        let mut seen: HashMap<String, &str> = HashMap::new();
        for (k, &pos) in &locals[i] {
            let g = global(maps, i, k);
            if crate::names::rust_ident(&g).is_none() {
                errors.push(pos, format!("blackboard key `{g}` is not a Rust identifier, which a field of the context must be"));
            }
            if let Some(other) = seen.insert(g.clone(), k) {
                errors.push(t.pos, format!("in tree `{}`, keys `{other}` and `{k}` would both be the field `{g}` after subtree remapping", t.id));
            }
            fields.entry(g).or_insert(pos);
        }
    }
    fields
}

/// The ports, by `(ID, port)`, whose arguments are `Option`s, and the
/// custom nodes' inputs read through an accessor (see [`Analysis`]).
fn optional_and_keyed(
    trees: &[Tree],
    decls: &BTreeMap<String, LeafDecl>,
    ports: &HashMap<(String, String), Ty>,
) -> (Ports, Ports) {
    let mut optional = HashSet::new();
    let mut keyed = HashSet::new();
    for t in trees.iter() {
        let Some(root) = &t.root else { continue };
        visit(root, &mut |n| {
            let calls = n.hooks.iter().filter_map(|h| match &h.body {
                HookBody::Call { id, ports } => Some((id, ports)),
                HookBody::Script(_) => None,
            });
            let own = match &n.kind {
                Kind::Leaf { id, ports } | Kind::Custom { id, ports, .. } => Some((id, ports)),
                _ => None,
            };
            // A custom node's constructor has one signature wherever the
            // model is used: it follows the model alone. A port without a
            // default is an `Option`; an input of a type of the user's is
            // read through an accessor, any other input is a value.
            if let Kind::Custom { id, .. } = &n.kind
                && let Some(d) = decls.get(id)
            {
                for p in &d.ports {
                    let port = (id.clone(), p.name.clone());
                    if p.default.is_none() {
                        optional.insert(port.clone());
                    }
                    let ty = ports.get(&port);
                    if p.dir == Dir::In && ty.is_some_and(|t| t.user().is_some()) {
                        keyed.insert(port);
                    }
                }
            }
            for (id, ports) in calls.chain(own) {
                for p in ports.iter().filter(|p| p.value == Value::Unset) {
                    optional.insert((id.clone(), p.name.clone()));
                }
            }
        });
    }
    (optional, keyed)
}

/// Puts leaves' and hook decorators' ports in their model's order, filling
/// defaults in.
fn complete(node: &mut Node, decls: &BTreeMap<String, LeafDecl>, errors: &mut Errors) {
    let pos = node.pos;
    for h in &mut node.hooks {
        if let HookBody::Call { id, ports } = &mut h.body {
            complete_ports(id, ports, h.pos, decls, errors);
        }
    }
    match &mut node.kind {
        Kind::Leaf { id, ports } => complete_ports(id, ports, pos, decls, errors),
        Kind::Custom {
            id,
            ports,
            children,
            ..
        } => {
            complete_ports(id, ports, pos, decls, errors);
            for c in children {
                complete(c, decls, errors);
            }
        }
        Kind::Branch { children, .. } | Kind::Switch { children, .. } => {
            for c in children {
                complete(c, decls, errors);
            }
        }
        _ => {}
    }
}

/// One node's ports in its model's order, a missing one from its default.
fn complete_ports(
    id: &str,
    ports: &mut Vec<PortArg>,
    pos: Pos,
    decls: &BTreeMap<String, LeafDecl>,
    errors: &mut Errors,
) {
    let Some(decl) = decls.get(id) else {
        return;
    };
    let mut out = Vec::new();
    for p in &decl.ports {
        let arg = match ports.iter().find(|a| a.name == p.name) {
            Some(a) => a.clone(),
            None => match &p.default {
                // nav2's models write an empty default as C++ does.
                Some(d) if d.trim() == "\"\"" => PortArg {
                    name: p.name.clone(),
                    value: Value::Literal(String::new()),
                    pos,
                },
                Some(d) => PortArg {
                    name: p.name.clone(),
                    value: Value::parse(d, &p.name),
                    pos,
                },
                // BT.CPP leaves such a port empty, for the node to notice.
                None => PortArg {
                    name: p.name.clone(),
                    value: Value::Unset,
                    pos,
                },
            },
        };
        if p.dir != Dir::In && matches!(arg.value, Value::Literal(_)) {
            errors.push(
                arg.pos,
                format!(
                    "output port `{}` of `{id}` needs a blackboard key such as `{{{}}}`",
                    p.name, p.name
                ),
            );
        }
        out.push(arg);
    }
    *ports = out;
}

/// Records a node's subtree call and the local keys it uses.
fn collect(
    node: &Node,
    tree: usize,
    index: &HashMap<&str, usize>,
    calls: &mut Vec<Call>,
    keys: &mut BTreeMap<String, Pos>,
) {
    for h in &node.hooks {
        match &h.body {
            HookBody::Script(stmts) => add_script_keys(keys, stmts, h.pos),
            HookBody::Call { ports, .. } => add_port_keys(keys, ports),
        }
    }
    match &node.kind {
        Kind::Leaf { ports, .. } | Kind::Custom { ports, .. } => add_port_keys(keys, ports),
        Kind::Script { stmts, pos, .. } => add_script_keys(keys, stmts, *pos),
        Kind::Switch { key, .. } => add_key(keys, key, node.pos),
        Kind::Subtree {
            id,
            remaps,
            autoremap,
            ..
        } => {
            for (_, p) in remaps {
                add_key(keys, p, node.pos);
            }
            if let Some(&callee) = index.get(id.as_str()) {
                calls.push(Call {
                    caller: tree,
                    callee,
                    remaps: remaps.clone(),
                    autoremap: *autoremap,
                    pos: node.pos,
                });
            }
        }
        _ => {}
    }
}

/// Records `k`, at its first use.
fn add_key(keys: &mut BTreeMap<String, Pos>, k: &str, pos: Pos) {
    keys.entry(k.to_owned()).or_insert(pos);
}

/// Records the keys ports are given, each at its port.
fn add_port_keys(keys: &mut BTreeMap<String, Pos>, ports: &[PortArg]) {
    for p in ports {
        if let Value::Key(k) = &p.value {
            add_key(keys, k, p.pos);
        }
    }
}

/// Records the keys a script uses, all at the script: its parts have no
/// positions of their own.
fn add_script_keys(keys: &mut BTreeMap<String, Pos>, stmts: &[expr::Stmt], pos: Pos) {
    for k in script_keys(stmts) {
        add_key(keys, &k, pos);
    }
}

/// The keys a script reads or writes.
pub fn script_keys(stmts: &[expr::Stmt]) -> Vec<String> {
    let mut out = Vec::new();
    for s in stmts {
        match s {
            expr::Stmt::Assign(k, _, e) => {
                out.push(k.clone());
                expr::keys(e, &mut out);
            }
            expr::Stmt::Expr(e) => expr::keys(e, &mut out),
        }
    }
    out
}

type Inferred = (BTreeMap<String, Ty>, HashMap<(String, String), Ty>);

/// Leaves and hooks that call one method (`Stop` and `OnHaltedStop` both
/// call `stop`) share its parameters: same count, directions and types.
fn share_methods(
    used: &[String],
    decls: &BTreeMap<String, LeafDecl>,
    types: &mut Types,
    errors: &mut Errors,
) {
    let mut first: HashMap<String, &str> = HashMap::new();
    for id in used {
        let Some(d) = decls.get(id) else { continue };
        let Some(m) = d.method(id) else { continue };
        let Some(&other) = first.get(&m) else {
            first.insert(m, id);
            continue;
        };
        let o = &decls[other];
        let same_shape = o.ports.len() == d.ports.len()
            && o.ports
                .iter()
                .zip(&d.ports)
                .all(|(a, b)| (a.dir == Dir::In) == (b.dir == Dir::In));
        if !same_shape {
            errors.push(
                d.pos,
                format!(
                    "`{other}` and `{id}` both call the method `{m}`, but with different ports"
                ),
            );
            continue;
        }
        for (a, b) in o.ports.iter().zip(&d.ports) {
            let (va, vb) = (
                Var::Port(other.to_owned(), a.name.clone()),
                Var::Port(id.clone(), b.name.clone()),
            );
            if let Err(e) = types.union(&va, &vb) {
                errors.push(
                    d.pos,
                    format!("`{other}` and `{id}` both call the method `{m}`: {e}"),
                );
            }
        }
    }
}

/// Types every field and port: the model's types first, then what ports
/// given keys and methods shared by IDs unify, then the trees' own model
/// entries as defaults, then the scripts' and switches' hints.
fn infer(
    trees: &[Tree],
    used: &[String],
    decls: &BTreeMap<String, LeafDecl>,
    maps: &Maps,
    fields: &BTreeMap<String, Pos>,
    errors: &mut Errors,
) -> Option<Inferred> {
    let mut types = model_types(decls);
    let (hints, switches) = bind_and_hint(trees, maps, &mut types, errors);
    share_methods(used, decls, &mut types, errors);
    for (h, _, tree) in &hints {
        if let Hint::Same(a, b) = h {
            let (a, b) = (global(maps, *tree, a), global(maps, *tree, b));
            // A clash shows again, with its place, when the script is written.
            let _ = types.union(&Var::Key(a), &Var::Key(b));
        }
    }
    tree_model_types(trees, decls, maps, &mut types);
    for (h, pos, tree) in hints {
        if let Hint::Is(k, ty) = h {
            types.hint(&Var::Key(global(maps, tree, &k)), ty, pos);
        }
    }
    for (k, pos) in switches {
        types.hint(&Var::Key(k), Ty::Str, pos);
    }
    if errors.len() > 0 {
        return None;
    }
    Some(solved(fields, decls, &mut types))
}

/// A script's hint, with where the script is and its tree's index.
type Placed = (Hint, Pos, usize);

/// The ports' types `<TreeNodesModel>` states.
fn model_types(decls: &BTreeMap<String, LeafDecl>) -> Types {
    let mut types = Types::default();
    for (id, d) in decls {
        for p in &d.ports {
            if let Some(ty) = p.type_text.as_deref().and_then(Ty::from_cpp) {
                let _ = types.set(&Var::Port(id.clone(), p.name.clone()), ty, d.pos);
            }
        }
    }
    types
}

/// Unifies every port given a key with that key, and gathers what only
/// hints at types, to apply after: the scripts' hints and the switches' keys.
fn bind_and_hint(
    trees: &[Tree],
    maps: &Maps,
    types: &mut Types,
    errors: &mut Errors,
) -> (Vec<Placed>, Vec<(String, Pos)>) {
    let mut hints: Vec<Placed> = Vec::new();
    let mut switches: Vec<(String, Pos)> = Vec::new();
    for (i, t) in trees.iter().enumerate() {
        let Some(root) = &t.root else { continue };
        visit(root, &mut |n| {
            for h in &n.hooks {
                match &h.body {
                    HookBody::Script(stmts) => {
                        place_hints(&mut hints, stmts, h.kind.is_guard(), h.pos, i)
                    }
                    HookBody::Call { id, ports } => bind(types, errors, maps, i, id, ports),
                }
            }
            match &n.kind {
                Kind::Leaf { id, ports } | Kind::Custom { id, ports, .. } => {
                    bind(types, errors, maps, i, id, ports)
                }
                Kind::Script {
                    condition,
                    stmts,
                    pos,
                } => place_hints(&mut hints, stmts, *condition, *pos, i),
                Kind::Switch { key, .. } => switches.push((global(maps, i, key), n.pos)),
                _ => {}
            }
        });
    }
    (hints, switches)
}

/// Unifies each of a node's ports given a key with the key (as the field
/// it is in tree `tree`).
fn bind(
    types: &mut Types,
    errors: &mut Errors,
    maps: &Maps,
    tree: usize,
    id: &str,
    ports: &[PortArg],
) {
    for p in ports {
        if let Value::Key(k) = &p.value {
            let key = Var::Key(global(maps, tree, k));
            let port = Var::Port(id.to_owned(), p.name.clone());
            if let Err(e) = types.union(&port, &key) {
                errors.push(p.pos, e);
            }
        }
    }
}

/// Adds a script's hints to `out`, placed at the script in tree `tree`.
fn place_hints(
    out: &mut Vec<Placed>,
    stmts: &[expr::Stmt],
    condition: bool,
    pos: Pos,
    tree: usize,
) {
    let mut hs = Vec::new();
    rustify::hints(stmts, condition, &mut hs);
    out.extend(hs.into_iter().map(|x| (x, pos, tree)));
}

/// A tree's own model entry types its keys (export declares a switch's
/// key there), as a default only: a leaf's port type wins, as BT.CPP
/// checks only those.
fn tree_model_types(
    trees: &[Tree],
    decls: &BTreeMap<String, LeafDecl>,
    maps: &Maps,
    types: &mut Types,
) {
    let index: HashMap<&str, usize> = trees
        .iter()
        .enumerate()
        .map(|(i, t)| (t.id.as_str(), i))
        .collect();
    for (id, d) in decls
        .iter()
        .filter(|(_, d)| d.category == Category::SubTree)
    {
        let Some(&tree) = index.get(id.as_str()) else {
            continue;
        };
        for p in &d.ports {
            if let Some(ty) = p.type_text.as_deref().and_then(Ty::from_cpp) {
                let from = format!("port `{}` of tree `{id}` in <TreeNodesModel>", p.name);
                types.default_to(&Var::Key(global(maps, tree, &p.name)), ty, from, d.pos);
            }
        }
    }
}

/// The types found: every field's and every declared port's.
fn solved(
    fields: &BTreeMap<String, Pos>,
    decls: &BTreeMap<String, LeafDecl>,
    types: &mut Types,
) -> Inferred {
    let keys: BTreeMap<String, Ty> = fields
        .keys()
        .map(|k| (k.clone(), types.get(&Var::Key(k.clone()))))
        .collect();
    let mut ports = HashMap::new();
    for (id, d) in decls {
        for p in &d.ports {
            let v = Var::Port(id.clone(), p.name.clone());
            ports.insert((id.clone(), p.name.clone()), types.get(&v));
        }
    }
    (keys, ports)
}
