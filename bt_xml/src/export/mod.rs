//! The DSL to BT.CPP v4 XML: each tree a `<BehaviorTree>`, each node its
//! BT.CPP counterpart, and a `<TreeNodesModel>` of the leaves.

mod args;
mod leaf;
mod nodes;
mod xml;

use crate::error::{Errors, Pos, XmlError};
use crate::lex::{self, Tok};
use crate::remap::{self, Call};
use bt_grammar::{File, HookKind, Node, NodeKind};
use leaf::{Dir, EntryKind, Registry};
use std::cell::Cell;
use std::collections::{BTreeSet, HashMap};
use xml::Element;

/// Exports `file`, parsed from `text`.
pub fn export(
    file: &File,
    text: &str,
    options: &crate::ExportOptions,
) -> Result<String, Vec<XmlError>> {
    let mut errors = Errors::default();
    let main = check_file(file, text, options, &mut errors);
    if errors.len() > 0 {
        return errors.finish(String::new());
    }
    let index: HashMap<String, usize> = file
        .trees
        .iter()
        .enumerate()
        .map(|(i, t)| (t.name.text.clone(), i))
        .collect();
    let (keys, calls) = keys_and_calls(file, text, &index, &mut errors);
    let relevant = |tree: usize, _: &str, global: &str| keys[tree].contains(global);
    let maps = remap::resolve(file.trees.len(), &calls, &relevant, &mut errors);
    let to_local = inverses(file, text, &maps, &mut errors);
    let mut ex = Exporter {
        text,
        index,
        to_local,
        registry: Registry::new(file.trees.iter().map(|t| t.name.text.clone()).collect()),
        errors,
        tree: 0,
        binding: String::new(),
        used: Cell::new(false),
        uses_keys: vec![false; file.trees.len()],
        contexts: file
            .trees
            .iter()
            .map(|t| slice(text, t.context).trim().to_owned())
            .collect(),
        declared: vec![Vec::new(); file.trees.len()],
    };
    let mut trees = ex.trees(file);
    // A subtree that touches the blackboard shares the caller's, as the DSL does.
    let mut uses = ex.uses_keys.clone();
    for _ in 0..uses.len() {
        for c in calls.iter().filter(|c| c.autoremap) {
            uses[c.caller] |= uses[c.callee];
        }
    }
    for t in &mut trees {
        mark_autoremap(t, &uses);
    }
    let Exporter {
        registry,
        errors,
        declared,
        ..
    } = ex;
    let names: Vec<String> = file.trees.iter().map(|t| t.name.text.clone()).collect();
    let model = model(&registry, &names, &declared);
    document(&main, &trees, &model, errors)
}

/// The main tree's name, after checking that there is one and that every
/// tree parsed: export works on whole trees only.
fn check_file(
    file: &File,
    text: &str,
    options: &crate::ExportOptions,
    errors: &mut Errors,
) -> String {
    if file.trees.is_empty() {
        errors.push(Pos { line: 1, column: 1 }, "there is no tree to export");
    }
    let names: Vec<&str> = file.trees.iter().map(|t| t.name.text.as_str()).collect();
    let main = match &options.main {
        Some(m) if !names.contains(&m.as_str()) => {
            let hint = bt_grammar::suggest(m, &names)
                .map(|n| format!("; did you mean `{n}`?"))
                .unwrap_or_default();
            errors.push(
                Pos { line: 1, column: 1 },
                format!("there is no tree `{m}` to be the main tree{hint}"),
            );
            String::new()
        }
        Some(m) => m.clone(),
        None => names.first().map_or_else(String::new, |n| (*n).to_owned()),
    };
    for t in &file.trees {
        if t.root.is_none() {
            errors.push(
                Pos::of(text, t.name.span.start),
                format!(
                    "tree `{}` has errors; fix them before exporting",
                    t.name.text
                ),
            );
        }
    }
    main
}

/// Each tree's fields, and the subtree calls that remap them: what
/// [`remap::resolve`] needs to give each tree's fields their local keys.
fn keys_and_calls(
    file: &File,
    text: &str,
    index: &HashMap<String, usize>,
    errors: &mut Errors,
) -> (Vec<BTreeSet<String>>, Vec<Call>) {
    let mut keys: Vec<BTreeSet<String>> = Vec::new();
    let mut calls = Vec::new();
    for (i, t) in file.trees.iter().enumerate() {
        let binding = &t.binding.text;
        let mut set = BTreeSet::new();
        if let Some(root) = &t.root {
            visit(root, &mut |n| {
                for f in fragments(n) {
                    fields(slice(text, f), binding, &mut set);
                }
                if let NodeKind::Subtree { place: Some(p), .. } = &n.kind {
                    fields(slice(text, p.inner), binding, &mut set);
                }
                if let NodeKind::Subtree { tree, place: None } = &n.kind
                    && let Some(&callee) = index.get(&tree.text)
                {
                    let pos = Pos::of(text, n.span.start);
                    match remapping(slice(text, n.span)) {
                        Ok((remaps, autoremap)) => calls.push(Call {
                            caller: i,
                            callee,
                            remaps,
                            autoremap,
                            pos,
                        }),
                        Err(why) => errors.push(pos, why),
                    }
                }
            });
        }
        keys.push(set);
    }
    (keys, calls)
}

/// Each tree's map from field to local key, the inverse of `maps`; a field
/// two local keys map to is an error, since the XML can name it only once.
fn inverses(
    file: &File,
    text: &str,
    maps: &remap::Maps,
    errors: &mut Errors,
) -> Vec<HashMap<String, String>> {
    let mut to_local = Vec::new();
    for (i, map) in maps.iter().enumerate() {
        let mut inverse = HashMap::new();
        for (local, global) in map {
            if inverse.insert(global.clone(), local.clone()).is_some() {
                let t = &file.trees[i];
                errors.push(Pos::of(text, t.name.span.start), format!("tree `{}` is given field `{global}` under two names by its callers' remappings", t.name.text));
            }
        }
        to_local.push(inverse);
    }
    to_local
}

/// The XML document: `<root>` with the trees and the model.
fn document(
    main: &str,
    trees: &[Element],
    model: &Element,
    mut errors: Errors,
) -> Result<String, Vec<XmlError>> {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"{main}\">\n"
    ));
    for t in trees {
        if let Err(bad) = t.write(1, &mut out) {
            errors.push(
                Pos { line: 1, column: 1 },
                format!("{bad:?} holds a character XML cannot carry"),
            );
        }
    }
    if let Err(bad) = model.write(1, &mut out) {
        errors.push(
            Pos { line: 1, column: 1 },
            format!("port name {bad:?} holds a character XML cannot carry"),
        );
    }
    out.push_str("</root>\n");
    errors.finish(out)
}

/// The text of `span`, or nothing when it does not fit `text` (a file
/// parsed from another text must not make export panic).
fn slice(text: &str, span: bt_grammar::Span) -> &str {
    text.get(span.start..span.end).unwrap_or("")
}

fn mark_autoremap(e: &mut Element, uses: &[bool]) {
    if let Some(callee) = e.autoremap_of
        && uses.get(callee).copied().unwrap_or(false)
    {
        e.attr("_autoremap", "true");
    }
    for c in &mut e.children {
        mark_autoremap(c, uses);
    }
}

/// Ports a tree's model declares for keys no leaf's model types: a
/// switch's key, a subtree's place.
type Declared = Vec<(String, Dir, Option<String>)>;

fn model(registry: &Registry, trees: &[String], declared: &[Declared]) -> Element {
    let mut m = Element::new("TreeNodesModel");
    for entry in &registry.entries {
        let mut e = Element::new(match entry.kind {
            EntryKind::Condition => "Condition",
            EntryKind::Action => "Action",
            EntryKind::Hook(_) | EntryKind::Decorator => "Decorator",
            EntryKind::Control => "Control",
        });
        if let EntryKind::Hook(k) = entry.kind {
            let when = match k {
                HookKind::OnSuccess => "after its child succeeds",
                HookKind::OnFailure => "after its child fails",
                HookKind::Post => "after its child succeeds or fails",
                _ => {
                    "when halted while its child runs, or when its running child returns SKIPPED (halted by its `_while`)"
                }
            };
            e.comments.push(format!(
                "`#[{}]` hook: returns its child's status; {when}, runs the Rust in the comment before the node.",
                k.name()
            ));
        }
        e.attr("ID", entry.id.clone());
        for p in &entry.ports {
            let mut port = Element::new(p.dir.tag());
            port.attr("name", p.name.clone());
            if let Some(t) = p.ty() {
                port.attr("type", t);
            }
            if let Some(d) = &p.default {
                port.attr("default", d.clone());
            }
            e.children.push(port);
        }
        m.children.push(e);
    }
    for (tree, ports) in trees.iter().zip(declared) {
        if ports.is_empty() {
            continue;
        }
        let mut e = Element::new("SubTree");
        e.attr("ID", tree.clone());
        for (name, dir, ty) in ports {
            let mut port = Element::new(dir.tag());
            port.attr("name", name.clone());
            if let Some(t) = ty {
                port.attr("type", t.clone());
            }
            // BT.CPP refuses a subtree call that neither remaps a declared
            // port nor finds a default; the caller's key of the same name is
            // what the DSL's shared context means.
            port.attr("default", format!("{{{name}}}"));
            e.children.push(port);
        }
        m.children.push(e);
    }
    m
}

/// Walking state.
struct Exporter<'a> {
    text: &'a str,
    index: HashMap<String, usize>,
    to_local: Vec<HashMap<String, String>>,
    registry: Registry,
    errors: Errors,
    tree: usize,
    binding: String,
    used: Cell<bool>,
    uses_keys: Vec<bool>,
    /// Each tree's context type, as written.
    contexts: Vec<String>,
    /// Each tree's declared ports.
    declared: Vec<Declared>,
}

impl Exporter<'_> {
    /// Each tree as a `<BehaviorTree>`, noting which trees use keys.
    fn trees(&mut self, file: &File) -> Vec<Element> {
        let mut trees = Vec::new();
        for (i, t) in file.trees.iter().enumerate() {
            self.tree = i;
            self.binding = t.binding.text.clone();
            self.used.set(false);
            let root = t.root.as_ref().and_then(|r| self.node(r));
            self.uses_keys[i] = self.used.get();
            let mut e = Element::new("BehaviorTree");
            e.attr("ID", t.name.text.clone());
            e.comments = t.docs.iter().map(|d| d.text.clone()).collect();
            e.comments.extend(generic_header(t, self.text));
            e.children.extend(root);
            trees.push(e);
        }
        trees
    }

    /// The key a field is in the current tree.
    fn rename(&self, field: &str) -> String {
        self.used.set(true);
        self.to_local[self.tree]
            .get(field)
            .cloned()
            .unwrap_or_else(|| field.to_owned())
    }

    fn error(&mut self, offset: usize, message: impl Into<String>) {
        self.errors.push(Pos::of(self.text, offset), message);
    }

    /// Declares `key` a port of `tree`'s model, the first type given kept.
    fn declare(&mut self, tree: usize, key: &str, dir: Dir, ty: Option<String>) {
        let ports = &mut self.declared[tree];
        if !ports.iter().any(|(k, _, _)| k == key) {
            ports.push((key.to_owned(), dir, ty));
        }
    }
}

fn visit<'a>(node: &'a Node, f: &mut dyn FnMut(&'a Node)) {
    f(node);
    for c in node.child_nodes() {
        visit(c, f);
    }
}

/// A node's Rust fragments: its expression and its hooks'.
fn fragments(n: &Node) -> Vec<bt_grammar::Span> {
    let mut out: Vec<bt_grammar::Span> = n.hooks.iter().map(|h| h.expr.inner).collect();
    match &n.kind {
        NodeKind::Condition(f)
        | NodeKind::Action(f)
        | NodeKind::Task(f)
        | NodeKind::CustomControl(f, _)
        | NodeKind::CustomDecorator(f, _) => out.push(f.inner),
        NodeKind::Switch { expr, .. } => out.push(expr.inner),
        _ => {}
    }
    out
}

/// The fields a fragment names: `B.key`, and `x.key` inside `|x| ..`.
fn fields(text: &str, binding: &str, out: &mut BTreeSet<String>) {
    let tokens = lex::code(&lex::lex(text));
    let mut names = vec![binding.to_owned()];
    for w in tokens.windows(3) {
        if let (Tok::Punct("|"), Tok::Ident(x), Tok::Punct("|")) = (&w[0].tok, &w[1].tok, &w[2].tok)
        {
            names.push(x.clone());
        }
    }
    for w in tokens.windows(3) {
        if let (Tok::Ident(b), Tok::Punct("."), Tok::Ident(k)) = (&w[0].tok, &w[1].tok, &w[2].tok)
            && names.contains(b)
        {
            out.insert(crate::names::unraw(k).to_owned());
        }
    }
}

/// The remapping a `subtree(Name /* port="{key}" */)` comment keeps:
/// `(subtree's key, caller's key)` pairs and `_autoremap`. Without a comment
/// the subtree shares the whole context, which is `_autoremap`.
fn remapping(node_text: &str) -> Result<(Vec<(String, String)>, bool), String> {
    let Some(comment) = lex::lex(node_text).into_iter().find_map(|t| match t.tok {
        Tok::Comment(c) => Some(c),
        _ => None,
    }) else {
        return Ok((Vec::new(), true));
    };
    let xml = format!("<SubTree {comment}/>");
    let doc = roxmltree::Document::parse(&xml)
        .map_err(|e| format!("the subtree's comment should hold its BT.CPP remapping, as in `/* target=\"{{goal}}\" */`: {e}"))?;
    let mut remaps = Vec::new();
    let mut autoremap = false;
    for a in doc.root_element().attributes() {
        if a.name() == "_autoremap" {
            autoremap = a.value().trim() == "true";
            continue;
        }
        let v = a.value().trim();
        match v.strip_prefix('{').and_then(|r| r.strip_suffix('}')) {
            Some("=") => remaps.push((a.name().to_owned(), a.name().to_owned())),
            Some(k) => remaps.push((a.name().to_owned(), k.trim().to_owned())),
            None => {
                return Err(format!(
                    "`{}=\"{v}\"` in the subtree's comment should remap a key, as `{}=\"{{key}}\"`",
                    a.name(),
                    a.name()
                ));
            }
        }
    }
    Ok((remaps, autoremap))
}

/// A generic tree's header, as a comment import reads back: generics,
/// binding, context and where clause, their whitespace collapsed.
fn generic_header(t: &bt_grammar::Tree, text: &str) -> Option<String> {
    if t.generics.is_none() && t.where_clause.is_none() {
        return None;
    }
    let collapse = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let generics = t
        .generics
        .map(|g| collapse(slice(text, g)))
        .unwrap_or_default();
    let clause = t
        .where_clause
        .map(|w| format!(" {}", collapse(slice(text, w))))
        .unwrap_or_default();
    Some(format!(
        " {} {generics}({}: {}){clause} ",
        crate::HEADER_COMMENT,
        t.binding.text,
        collapse(slice(text, t.context))
    ))
}
