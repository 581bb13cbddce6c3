//! Reads `<BehaviorTree>` elements into [`ir`](super::ir) nodes, checking
//! every rule BT.CPP checks when it loads a tree: known node IDs, child
//! counts, required ports, parameter values.

use super::builtins::{self, Builtin};
use super::ir::{Hook, HookBody, Kind, Node, PortArg, Tree, Value};
use super::model::{Category, Dir, LeafDecl, PortDecl};
use crate::error::{Errors, Lines, Pos};
use crate::expr::{self, Stmt};
use bt_grammar::HookKind;
use roxmltree::{Document, Node as X};
use std::collections::{BTreeMap, BTreeSet};

/// The most nodes a DSL tree may have (`bt_grammar`'s limit, which it does
/// not export).
const MAX_NODES: usize = 16_384;

/// Deeper nesting than this would exceed the DSL's bracket limit.
pub const MAX_DEPTH: usize = 200;

/// The attributes BT.CPP reads on every node, and the hook each becomes.
const HOOKS: &[(&str, HookKind)] = &[
    ("_failureIf", HookKind::FailureIf),
    ("_successIf", HookKind::SuccessIf),
    ("_skipIf", HookKind::SkipIf),
    ("_while", HookKind::While),
    ("_onSuccess", HookKind::OnSuccess),
    ("_onFailure", HookKind::OnFailure),
    ("_post", HookKind::Post),
    ("_onHalted", HookKind::OnHalted),
];

/// Reading state shared by every tree of a document.
pub struct Reader<'a> {
    lines: Lines<'a>,
    /// Leaves: declared in the model, or known from their use.
    pub decls: BTreeMap<String, LeafDecl>,
    /// The IDs of the document's trees.
    pub tree_ids: BTreeSet<String>,
    /// Every error so far.
    pub errors: Errors,
    count: usize,
}

impl<'a> Reader<'a> {
    /// A reader of `doc`, with the model already read into `decls`.
    pub fn new(
        doc: &Document<'a>,
        decls: BTreeMap<String, LeafDecl>,
        tree_ids: BTreeSet<String>,
        errors: Errors,
    ) -> Self {
        Reader {
            lines: Lines::new(doc.input_text()),
            decls,
            tree_ids,
            errors,
            count: 0,
        }
    }

    /// Goes on reading in `doc`, another document of the same import.
    pub fn move_to(&mut self, doc: &Document<'a>) {
        self.lines = Lines::new(doc.input_text());
    }

    /// The position of byte `offset`.
    pub fn pos(&self, offset: usize) -> Pos {
        self.lines.pos(offset)
    }

    fn at(&self, e: X<'_, '_>) -> Pos {
        self.pos(e.range().start)
    }

    fn attr_at(&self, e: X<'_, '_>, name: &str) -> Pos {
        e.attributes()
            .find(|a| a.name() == name)
            .map_or_else(|| self.at(e), |a| self.pos(a.range().start))
    }

    fn error(&mut self, pos: Pos, message: impl Into<String>) {
        self.errors.push(pos, message);
    }

    /// Reads one `<BehaviorTree>`.
    pub fn tree(&mut self, e: X<'_, '_>, id: String, mut docs: Vec<String>) -> Tree {
        let pos = self.at(e);
        self.count = 0;
        for a in e.attributes() {
            if a.name() != "ID" && !a.name().starts_with('_') {
                self.error(
                    self.pos(a.range().start),
                    format!("<BehaviorTree> has no attribute `{}`", a.name()),
                );
            }
        }
        self.no_text(e);
        let children: Vec<X> = e.children().filter(X::is_element).collect();
        let root = match children.as_slice() {
            [one] => self.node(*one, 1),
            [] => {
                self.error(
                    pos,
                    format!("<BehaviorTree ID=\"{id}\"> is empty; it needs exactly one root node"),
                );
                None
            }
            [_, second, ..] => {
                self.error(self.at(*second), format!("<BehaviorTree ID=\"{id}\"> has more than one root node; wrap them in a <Sequence>"));
                None
            }
        };
        let header = docs
            .iter()
            .position(|d| d.trim_start().starts_with(crate::HEADER_COMMENT))
            .map(|i| {
                docs.remove(i).trim_start()[crate::HEADER_COMMENT.len()..]
                    .trim()
                    .to_owned()
            });
        Tree {
            id,
            docs,
            header,
            root,
            pos,
        }
    }

    fn no_text(&mut self, e: X<'_, '_>) {
        for t in e.children().filter(X::is_text) {
            if t.text().is_some_and(|s| !s.trim().is_empty()) {
                let tag = e.tag_name().name().to_owned();
                self.error(
                    self.at(t),
                    format!("text inside <{tag}> has no meaning in BT.CPP"),
                );
            }
        }
    }

    fn node(&mut self, e: X<'_, '_>, depth: usize) -> Option<Node> {
        let pos = self.at(e);
        let tag = e.tag_name().name();
        if depth > MAX_DEPTH {
            self.error(pos, format!("<{tag}> is nested more than {MAX_DEPTH} nodes deep; split the tree into subtrees"));
            return None;
        }
        self.count += 1;
        if self.count == MAX_NODES + 1 {
            self.error(pos, format!("this tree has more than {} nodes, the most a DSL tree may have; split it into subtrees", MAX_NODES));
        }
        self.no_text(e);
        let explicit = matches!(
            tag,
            "Action" | "Condition" | "Control" | "Decorator" | "SubTree"
        );
        let id = if explicit {
            match e.attribute("ID") {
                Some(id) => id,
                None => {
                    self.error(
                        pos,
                        format!("<{tag}> needs an `ID` attribute naming the node"),
                    );
                    return None;
                }
            }
        } else {
            tag
        };
        let kids: Vec<X> = e.children().filter(X::is_element).collect();
        if let Some(kind) = self.hook_decorator_kind(e, id) {
            return self.hook_decorator(e, id, kind, &kids, depth);
        }
        let hooks = self.hooks(e);
        let label = e.attribute("name").map(str::to_owned);
        let kind = if tag == "SubTree" {
            self.no_children(id, &kids);
            self.subtree(e, id)
        } else if let Some(b) = builtins::builtin(id) {
            self.builtin(e, id, b, &kids, depth)
        } else if let Some(decorator) = self.custom_category(id) {
            self.custom(e, id, decorator, &kids, depth)
        } else {
            self.leaf(e, id, tag, &kids)
        }?;
        Some(Node {
            pos,
            label,
            hooks,
            kind,
        })
    }

    fn hooks(&mut self, e: X<'_, '_>) -> Vec<Hook> {
        let mut out = Vec::new();
        for a in e.attributes() {
            let name = a.name();
            if !name.starts_with('_') {
                continue;
            }
            let pos = self.pos(a.range().start);
            let Some(&(attr, kind)) = HOOKS.iter().find(|(n, _)| *n == name) else {
                if name != "_autoremap" || e.tag_name().name() != "SubTree" {
                    let known: Vec<&str> = HOOKS.iter().map(|(n, _)| *n).collect();
                    self.error(
                        pos,
                        format!(
                            "unknown attribute `{name}`; BT.CPP 4.10 knows {}",
                            known.join(", ")
                        ),
                    );
                }
                continue;
            };
            let stmts = match expr::parse_script(a.value()) {
                Ok(s) => s,
                Err(why) => {
                    self.error(pos, format!("`{name}=\"{}\"`: {why}; only keys, literals, `!`, arithmetic, comparisons, `&&` and `||` can be mapped to Rust", a.value()));
                    continue;
                }
            };
            let assigns = stmts.iter().all(|s| matches!(s, Stmt::Assign(..)));
            if kind.is_guard() && !matches!(stmts.as_slice(), [Stmt::Expr(_)]) {
                self.error(pos, format!("`{name}` needs one condition, such as `{name}=\"!door_open\"`, not assignments"));
                continue;
            }
            if !kind.is_guard() && !assigns {
                self.error(pos, format!("`{name}=\"{}\"` has no effect: a hook script assigns keys, as in `{name}=\"done := true\"`", a.value()));
                continue;
            }
            out.push(Hook {
                kind,
                attr: attr.to_owned(),
                body: HookBody::Script(stmts),
                pos,
            });
        }
        out.sort_by_key(|h| HookKind::ALL.iter().position(|k| *k == h.kind));
        out
    }

    /// Errors for attributes of `e` other than `name`, `ID`, hooks and `allowed`.
    fn only_attributes(&mut self, e: X<'_, '_>, id: &str, allowed: &[&str]) {
        for a in e.attributes() {
            let n = a.name();
            if n == "name" || n == "ID" || n.starts_with('_') || allowed.contains(&n) {
                continue;
            }
            let expected = if allowed.is_empty() {
                "it takes none".to_owned()
            } else {
                format!("it takes {}", allowed.join(", "))
            };
            self.error(
                self.pos(a.range().start),
                format!("`{id}` has no port `{n}`; {expected}"),
            );
        }
    }

    fn no_children(&mut self, id: &str, kids: &[X<'_, '_>]) {
        if let Some(first) = kids.first() {
            self.error(
                self.at(*first),
                format!("`{id}` is a leaf and takes no children"),
            );
        }
    }
}

mod leaf;
mod nodes;
mod params;
pub use nodes::parse_bool;
