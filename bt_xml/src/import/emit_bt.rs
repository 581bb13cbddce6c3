//! Writes the `.bt` text: one tree per `<BehaviorTree>`, leaves as method
//! calls on the context with their ports as arguments, scripts as Rust.

use super::analyze::Analysis;
use super::ir::{Hook, HookBody, Kind, Node, PortArg, Tree, Value};
use super::model::{Dir, LeafDecl, PortDecl};
use super::read::parse_bool;
use super::rustify::{self, Env};
use super::types::Ty;
use crate::error::{Errors, Pos};
use crate::names::{rust_ident, rust_string};
use crate::{ImportOptions, Origin};
use std::collections::BTreeMap;

/// Writing state for one document.
pub struct Emitter<'a> {
    /// The caller's options.
    pub opts: &'a ImportOptions,
    /// The leaves.
    pub decls: &'a BTreeMap<String, LeafDecl>,
    /// Fields, types and remappings.
    pub analysis: &'a Analysis,
    /// Errors found while writing (type mismatches in scripts and ports).
    pub errors: &'a mut Errors,
    /// The text so far.
    pub out: String,
    /// Where the trees and nodes written so far came from, by offset in
    /// `out`; a node written aside (see `block`) is shifted into place
    /// once its text is.
    pub origins: Vec<Origin>,
    tree: usize,
    /// The current tree's binding: the options', or its exported header's.
    binding: String,
}

const INDENT: &str = "    ";

fn field(key: &str) -> String {
    rust_ident(key).unwrap_or_else(|| key.to_owned())
}

impl<'a> Emitter<'a> {
    /// An emitter writing into an empty text.
    pub fn new(
        opts: &'a ImportOptions,
        decls: &'a BTreeMap<String, LeafDecl>,
        analysis: &'a Analysis,
        errors: &'a mut Errors,
    ) -> Self {
        Emitter {
            opts,
            decls,
            analysis,
            errors,
            out: String::new(),
            origins: Vec::new(),
            tree: 0,
            binding: opts.binding.clone(),
        }
    }

    /// Writes tree `index`.
    pub fn tree(&mut self, index: usize, t: &Tree) {
        self.tree = index;
        for d in &t.docs {
            self.out.push_str(&format!("///{d}\n"));
        }
        self.origin(self.out.len(), t.pos);
        let o = self.opts;
        match t
            .header
            .as_deref()
            .and_then(|h| header_binding(h).map(|b| (h, b)))
        {
            Some((header, binding)) => {
                self.binding = binding;
                self.out.push_str(&format!("pub tree {}{header}", t.id));
            }
            None => {
                self.binding = o.binding.clone();
                self.out
                    .push_str(&format!("pub tree {}({}: {})", t.id, o.binding, o.context));
            }
        }
        self.out.push_str(" {\n");
        if let Some(root) = &t.root {
            self.out.push_str(INDENT);
            self.node(root, 1);
            self.out.push('\n');
        }
        self.out.push_str("}\n");
    }

    fn key(&self, local: &str) -> (String, Ty) {
        let g = self.analysis.global(self.tree, local);
        let ty = self.analysis.keys.get(&g).cloned().unwrap_or(Ty::Str);
        (field(&g), ty)
    }

    fn env_render<T>(&self, f: impl FnOnce(&Env<'_>) -> T) -> T {
        let field_of = |k: &str| self.key(k).0;
        let ty_of = |k: &str| self.key(k).1;
        let env = Env {
            binding: &self.binding,
            field: &field_of,
            ty: &ty_of,
        };
        f(&env)
    }

    fn newline(&mut self, depth: usize) {
        self.out.push('\n');
        for _ in 0..depth {
            self.out.push_str(INDENT);
        }
    }

    fn origin(&mut self, offset: usize, pos: Pos) {
        self.origins.push(Origin {
            offset,
            line: pos.line,
            column: pos.column,
        });
    }

    /// Writes `node` at the cursor, which is already indented to `depth`.
    fn node(&mut self, node: &Node, depth: usize) {
        for h in &node.hooks {
            self.origin(self.out.len(), h.pos);
            let text = self.hook(h);
            self.out.push_str(&format!("#[{}({text})]", h.kind.name()));
            self.newline(depth);
        }
        // The children's origins, written aside, are by offset in `body`.
        let aside = self.origins.len();
        let body = self.body(node, depth);
        self.origins.insert(
            aside,
            Origin {
                offset: self.out.len(),
                line: node.pos.line,
                column: node.pos.column,
            },
        );
        // A `name` is always a label: export writes none for an unlabelled
        // node, so one equal to the node's text was written as a label too.
        if let Some(label) = &node.label {
            self.out.push_str(&rust_string(label));
            self.out.push_str(": ");
        }
        let start = self.out.len();
        for o in &mut self.origins[aside + 1..] {
            o.offset += start;
        }
        self.out.push_str(&body);
    }

    fn hook(&mut self, h: &Hook) -> String {
        let stmts = match &h.body {
            HookBody::Script(stmts) => stmts,
            HookBody::Call { id, ports } => {
                return self.call(h.pos, id, ports).unwrap_or_else(|| "()".into());
            }
        };
        let result = self.env_render(|env| match (h.kind.is_guard(), stmts.as_slice()) {
            (true, [crate::expr::Stmt::Expr(e)]) => rustify::condition(e, env),
            _ => rustify::assignments(stmts, env),
        });
        result.unwrap_or_else(|why| {
            self.errors.push(h.pos, format!("`{}`: {why}", h.attr));
            "false".into()
        })
    }

    fn body(&mut self, node: &Node, depth: usize) -> String {
        match &node.kind {
            Kind::Branch { head, children } => {
                self.block(head, children.iter().map(|c| (None, c)), depth)
            }
            Kind::Switch {
                key,
                cases,
                children,
            } => self.switch(node, key, cases, children, depth),
            Kind::Leaf { id, ports } => self.leaf(node, id, ports),
            Kind::Custom {
                id,
                decorator,
                ports,
                children,
            } => {
                let kw = if *decorator { "decorator" } else { "control" };
                let args = self.args(node.pos, id, ports, Use::Built);
                let ty = crate::names::type_for(id).unwrap_or_else(|| {
                    self.errors
                        .push(node.pos, format!("ID `{id}` cannot name a Rust type"));
                    id.clone()
                });
                let head = format!("{kw}({ty}::new({}))", args.join(", "));
                self.block(&head, children.iter().map(|c| (None, c)), depth)
            }
            Kind::Script {
                condition,
                stmts,
                pos,
            } => {
                let r = self.env_render(|env| match (condition, stmts.as_slice()) {
                    (true, [crate::expr::Stmt::Expr(e)]) => rustify::condition(e, env),
                    _ => rustify::assignments(stmts, env),
                });
                let kw = if *condition { "condition" } else { "action" };
                match r {
                    Ok(text) => format!("{kw}({text})"),
                    Err(why) => {
                        self.errors.push(*pos, format!("`code`: {why}"));
                        format!("{kw}(false)")
                    }
                }
            }
            Kind::Builtin(text) => text.clone(),
            Kind::Subtree { id, attrs, .. } if attrs.is_empty() => format!("subtree({id})"),
            Kind::Subtree { id, attrs, .. } => format!("subtree({id} /* {attrs} */)"),
        }
    }

    /// `head { .. }` with an arm per line at `depth + 1`, a pattern (if
    /// any) before its node. Written aside and returned: the node's label
    /// goes before it.
    fn block<'n>(
        &mut self,
        head: &str,
        arms: impl Iterator<Item = (Option<&'n str>, &'n Node)>,
        depth: usize,
    ) -> String {
        let saved = std::mem::take(&mut self.out);
        self.out.push_str(head);
        self.out.push_str(" {");
        for (pattern, child) in arms {
            self.newline(depth + 1);
            if let Some(pattern) = pattern {
                self.out.push_str(pattern);
                self.out.push_str(" => ");
            }
            self.node(child, depth + 1);
        }
        self.newline(depth);
        self.out.push('}');
        std::mem::replace(&mut self.out, saved)
    }

    fn switch(
        &mut self,
        node: &Node,
        key: &str,
        cases: &[String],
        children: &[Node],
        depth: usize,
    ) -> String {
        let (f, ty) = self.key(key);
        let place = format!("{}.{f}", self.binding);
        let (scrutinee, patterns): (String, Vec<String>) = match &ty {
            Ty::Str => (
                format!("{place}.as_str()"),
                cases.iter().map(|c| rust_string(c)).collect(),
            ),
            Ty::Int | Ty::UInt => (place, self.int_patterns(node.pos, key, &ty, cases)),
            Ty::User(t) => (place, self.enum_patterns(node.pos, key, t, cases)),
            other => {
                self.errors.push(node.pos, format!("a switch on key `{key}`, which is {}, has no Rust match; switch on a string, an integer or an enum", other.describe()));
                (place, cases.iter().map(|_| "_".to_owned()).collect())
            }
        };
        let arms = patterns.iter().map(String::as_str).chain(["_"]);
        let head = format!("switch({scrutinee})");
        self.block(&head, arms.map(Some).zip(children), depth)
    }

    /// A switch's cases as patterns of an integer key of type `ty`; `_`,
    /// after an error, for a case that is not such a value.
    fn int_patterns(&mut self, pos: Pos, key: &str, ty: &Ty, cases: &[String]) -> Vec<String> {
        let mut pats = Vec::new();
        for c in cases {
            match c.trim().parse::<i64>() {
                Ok(v) if v >= 0 || *ty == Ty::Int => pats.push(v.to_string()),
                _ => {
                    self.errors.push(
                        pos,
                        format!(
                            "case `{c}` is not a value of key `{key}`, which is {}",
                            ty.describe()
                        ),
                    );
                    pats.push("_".into());
                }
            }
        }
        pats
    }

    /// A switch's cases as `t::Variant` patterns: export writes an enum
    /// switch's cases as its variants' names. `_`, after an error, for
    /// anything else.
    fn enum_patterns(&mut self, pos: Pos, key: &str, t: &str, cases: &[String]) -> Vec<String> {
        let mut pats = Vec::new();
        for c in cases {
            match rust_ident(c.trim()) {
                Some(v) if c.trim().starts_with(|ch: char| ch.is_ascii_uppercase()) => {
                    pats.push(format!("{t}::{v}"))
                }
                _ => {
                    self.errors.push(
                        pos,
                        format!(
                            "case `{c}` is not a variant's name of `{t}`, the type of key `{key}`"
                        ),
                    );
                    pats.push("_".into());
                }
            }
        }
        pats
    }

    fn leaf(&mut self, node: &Node, id: &str, ports: &[PortArg]) -> String {
        let Some(decl) = self.decls.get(id) else {
            return "always_failure".into();
        };
        let kw = if decl.is_condition() {
            "condition"
        } else {
            "action"
        };
        match self.call(node.pos, id, ports) {
            Some(call) => format!("{kw}({call})"),
            None => format!("{kw}(false)"),
        }
    }

    /// The method call a leaf or a hook's decorator stands for, its ports
    /// the arguments; `None` after an error.
    fn call(&mut self, pos: Pos, id: &str, ports: &[PortArg]) -> Option<String> {
        let decl = self.decls.get(id)?;
        let Some(method) = decl.method(id) else {
            self.errors
                .push(pos, format!("ID `{id}` cannot give a Rust method name"));
            return None;
        };
        let by_ref = decl.is_condition() && !decl.writes();
        let args = self.args(
            pos,
            id,
            ports,
            if by_ref { Use::ByRef } else { Use::Ticked },
        );
        Some(format!("{}.{method}({})", self.binding, args.join(", ")))
    }

    /// The arguments for `ports` of `id`, each after its port's comment.
    fn args(&mut self, pos: Pos, id: &str, ports: &[PortArg], how: Use) -> Vec<String> {
        let Some(decl) = self.decls.get(id) else {
            return Vec::new();
        };
        let mut args = Vec::new();
        for (p, a) in decl.ports.iter().zip(ports) {
            let value = self.argument(id, p, a, how);
            let optional = self
                .analysis
                .optional
                .contains(&(id.to_owned(), p.name.clone()));
            let value = match (&a.value, optional) {
                (Value::Unset, _) => "None".to_owned(),
                (_, true) => format!("Some({value})"),
                (_, false) => value,
            };
            let literal = matches!(a.value, Value::Literal(_));
            let mut comment = port_comment(p, literal);
            // A custom node's defaults shape its constructor; export writes
            // them back to the model from the comment.
            if how == Use::Built
                && let Some(d) = &p.default
                && comment_safe(d)
                && !d.contains('=')
            {
                comment.truncate(comment.len() - 3);
                comment.push_str(&format!(" = {} */", d.trim()));
            }
            if !comment_safe(&comment[2..comment.len() - 2]) {
                self.errors.push(
                    pos,
                    format!("port `{}` of `{id}` has a name or type that a comment in the DSL cannot hold: {comment}", p.name),
                );
            }
            args.push(format!("{comment} {value}"));
        }
        args
    }

    /// Whether custom node `id` reads port `p` through an accessor.
    fn keyed(&self, id: &str, p: &PortDecl) -> bool {
        self.analysis
            .keyed
            .contains(&(id.to_owned(), p.name.clone()))
    }

    fn port_type(&self, id: &str, p: &PortDecl) -> Ty {
        self.analysis
            .ports
            .get(&(id.to_owned(), p.name.clone()))
            .cloned()
            .unwrap_or(Ty::Str)
    }

    fn argument(&mut self, id: &str, p: &PortDecl, a: &PortArg, how: Use) -> String {
        let b = &self.binding;
        let by_ref = how == Use::ByRef;
        match &a.value {
            Value::Unset => String::new(),
            Value::Key(k) if p.dir != Dir::In => format!("|b| &mut b.{}", self.key(k).0),
            // Built before any tick, a custom node reads keys through an
            // accessor, for the ports whose type is the user's.
            Value::Key(k) if how == Use::Built && self.keyed(id, p) => {
                format!("|b| &b.{}", self.key(k).0)
            }
            Value::Key(k) if how == Use::Built => {
                let ty = self.port_type(id, p);
                self.errors.push(a.pos, format!("`{}=\"{{{k}}}\"` of `{id}` reads a key, but a custom node's port of {} is a value given when the tree is built: give a literal", p.name, ty.describe()));
                "Default::default()".into()
            }
            Value::Key(k) => {
                let (f, ty) = self.key(k);
                match ty {
                    t if t.is_copy() => format!("{b}.{f}"),
                    Ty::Str if by_ref => format!("&{b}.{f}"),
                    Ty::Str => format!("&{b}.{f}.clone()"),
                    _ => format!("{b}.{f}.clone()"),
                }
            }
            Value::Literal(v) if how == Use::Built && self.keyed(id, p) => {
                let ty = self.port_type(id, p);
                self.errors.push(a.pos, format!("`{}=\"{v}\"` of `{id}` is a literal, but the node reads its port of {} from a key, as in `{}=\"{{key}}\"`", p.name, ty.describe(), p.name));
                "Default::default()".into()
            }
            Value::Literal(v) => {
                let ty = self
                    .analysis
                    .ports
                    .get(&(id.to_owned(), p.name.clone()))
                    .cloned()
                    .unwrap_or(Ty::Str);
                literal(v, &ty).unwrap_or_else(|| {
                    self.errors.push(
                        a.pos,
                        format!(
                            "`{}=\"{v}\"` of `{id}` is not a valid {}",
                            p.name,
                            ty.describe()
                        ),
                    );
                    "Default::default()".into()
                })
            }
        }
    }
}

/// Where a port's argument is evaluated.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Use {
    /// On each tick, by a leaf that only reads (a condition): keys by reference.
    ByRef,
    /// On each tick, by a leaf.
    Ticked,
    /// Once, when a custom node is built: keys through accessors.
    Built,
}

/// `/* name */`, `/* name: type */`, `/* name: inout type */`: the port's
/// name and model, kept for export. An untyped port given a literal is
/// `/* name: _ */`, since export would otherwise type it by the literal.
fn port_comment(p: &PortDecl, literal: bool) -> String {
    let inout = if p.dir == Dir::InOut { "inout " } else { "" };
    match (&p.type_text, inout) {
        (Some(t), _) => format!("/* {}: {inout}{t} */", p.name),
        (None, "") if literal => format!("/* {}: _ */", p.name),
        (None, "") => format!("/* {} */", p.name),
        (None, _) => format!("/* {}: inout */", p.name),
    }
}

/// Whether a comment inside a Rust fragment can hold `text`: the grammar
/// balances brackets and skips strings through it.
fn comment_safe(text: &str) -> bool {
    let mut stack = Vec::new();
    for c in text.chars() {
        match c {
            '(' | '[' | '{' => stack.push(c),
            ')' | ']' | '}' => {
                let open = match c {
                    ')' => '(',
                    ']' => '[',
                    _ => '{',
                };
                if stack.pop() != Some(open) {
                    return false;
                }
            }
            '"' | '\'' | '\\' => return false,
            _ => {}
        }
    }
    stack.is_empty() && !text.contains("*/") && !text.contains("/*")
}

/// A port's text as a Rust literal of its type.
fn literal(v: &str, ty: &Ty) -> Option<String> {
    let t = v.trim();
    Some(match ty {
        Ty::Int => t.parse::<i64>().ok()?.to_string(),
        Ty::UInt => t.parse::<u64>().ok()?.to_string(),
        Ty::Double => rustify::rust_float(t).or_else(|| float_constant(t))?,
        Ty::Bool => parse_bool(t)?.to_string(),
        Ty::Str => rust_string(v),
        Ty::Duration(ctor) => format!("::core::time::Duration::{ctor}({})", t.parse::<u64>().ok()?),
        Ty::User(_) => format!("{}.into()", rust_string(v)),
        // BT.CPP's `convertFromString` of a vector: values split at `;`.
        Ty::List(t) => {
            let items: Option<Vec<String>> = v
                .split(';')
                .filter(|i| !i.trim().is_empty())
                .map(|i| literal(i, t))
                .collect();
            format!("vec![{}]", items?.join(", "))
        }
    })
}

/// A C++ floating-point constant as models write defaults (nav2 writes
/// `numeric_limits<double>::infinity()`), or what `std::stod` reads as one:
/// the `f64` constant.
fn float_constant(t: &str) -> Option<String> {
    let (minus, t) = t.strip_prefix('-').map_or((false, t), |r| (true, r.trim()));
    let t = t.strip_prefix("std::").unwrap_or(t);
    let limit = ["double", "float"].iter().find_map(|f| {
        t.strip_prefix(&format!("numeric_limits<{f}>::"))
            .and_then(|r| r.strip_suffix("()"))
    });
    let name = match (limit, t.to_ascii_lowercase().as_str()) {
        (Some("infinity"), _) | (None, "inf" | "infinity") if minus => "NEG_INFINITY",
        (Some("infinity"), _) | (None, "inf" | "infinity") => "INFINITY",
        (Some("max"), _) if minus => "MIN",
        (Some("max"), _) => "MAX",
        (Some("lowest"), _) => "MIN",
        _ => return None,
    };
    Some(format!("f64::{name}"))
}

/// The binding of an exported header `<..>(BINDING: TYPE) where ..`: the
/// name after the `(` that follows the generics.
fn header_binding(header: &str) -> Option<String> {
    let mut depth = 0usize;
    let mut prev = ' ';
    for (i, c) in header.char_indices() {
        match c {
            '<' => depth += 1,
            '>' if prev != '-' => depth = depth.saturating_sub(1),
            '(' if depth == 0 => {
                let rest = &header[i + 1..];
                let name = rest.split(':').next()?.trim();
                return crate::names::is_ident(name).then(|| name.to_owned());
            }
            _ => {}
        }
        prev = c;
    }
    None
}
