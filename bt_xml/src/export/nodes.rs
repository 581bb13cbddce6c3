//! Each DSL node as its BT.CPP element.

use super::args::path_key;
use super::leaf::{Dir, LeafKind};
use super::{Element, Exporter, slice};
use crate::expr::{self, Stmt};
use crate::lex::{self, Tok};
use crate::names::unraw;
use bt_grammar::{Count, HookKind, Node, NodeKind, ParamValue};
use bt_nodes::{KindInfo, Param, ParamKind};

impl Exporter<'_> {
    /// The element for `node`; `None` after an error. Every error in the
    /// node, its children and its hooks is recorded before giving up, so one
    /// run reports them all.
    pub(super) fn node(&mut self, node: &Node) -> Option<Element> {
        let element = self.kind(node);
        let mut hooks: Vec<&bt_grammar::Hook> = node.hooks.iter().collect();
        hooks.sort_by_key(|h| HookKind::ALL.iter().position(|k| *k == h.kind));
        let hooks: Vec<(HookKind, Option<Hooked>)> =
            hooks.into_iter().map(|h| (h.kind, self.hook(h))).collect();
        let mut e = element?;
        if let Some(label) = &node.label {
            // `ID` stays first where there is one.
            let at = usize::from(e.attrs.first().is_some_and(|(n, _)| n == "ID"));
            e.attrs.insert(at, ("name".into(), label.text.clone()));
        }
        wrap(e, hooks)
    }

    /// The element for what `node` is, without its label and hooks.
    fn kind(&mut self, node: &Node) -> Option<Element> {
        match &node.kind {
            NodeKind::Control(c, children) => {
                let mut e = self.catalogued(node, c.kind().info());
                self.children(children).map(|c| {
                    e.children = c;
                    e
                })
            }
            NodeKind::Decorator(d, child) => {
                let mut e = self.catalogued(node, d.kind().info());
                self.node(child).map(|c| {
                    e.children = vec![c];
                    e
                })
            }
            NodeKind::Switch { expr, arms } => self.switch(node, expr.inner, arms),
            NodeKind::CustomControl(f, children) => {
                let mut e = self.custom(false, f.inner)?;
                self.children(children).map(|c| {
                    e.children = c;
                    e
                })
            }
            NodeKind::CustomDecorator(f, child) => {
                let mut e = self.custom(true, f.inner)?;
                self.node(child).map(|c| {
                    e.children = vec![c];
                    e
                })
            }
            NodeKind::Condition(f) => self.leaf(LeafKind::Condition, f.inner),
            NodeKind::Action(f) => self.leaf(LeafKind::Action, f.inner),
            NodeKind::Task(f) => self.leaf(LeafKind::Task, f.inner),
            NodeKind::Builtin(b) => Some(self.catalogued(node, b.kind().info())),
            NodeKind::Subtree { tree, place } => self.subtree(node, &tree.text, place.as_ref()),
        }
    }

    /// A custom node's element, named after its type, its constructor's
    /// arguments as ports; the Rust in a comment where they do not say it all.
    fn custom(&mut self, decorator: bool, inner: bt_grammar::Span) -> Option<Element> {
        let text = slice(self.text, inner);
        let binding = self.binding.clone();
        let (to_local, used) = (&self.to_local[self.tree], &self.used);
        let rename = |f: &str| {
            used.set(true);
            to_local.get(f).cloned().unwrap_or_else(|| f.to_owned())
        };
        match self.registry.custom(decorator, text, &binding, &rename) {
            Ok(node) => {
                let mut e = Element::new(node.tag);
                e.attrs.extend(node.attrs);
                if !node.exact {
                    e.comments.push(lex::tidy(text));
                }
                Some(e)
            }
            Err(why) => {
                self.error(inner.start, format!("`{}`: {why}", lex::tidy(text)));
                None
            }
        }
    }

    fn children(&mut self, children: &[Node]) -> Option<Vec<Element>> {
        let before = self.errors.len();
        let out: Vec<Element> = children.iter().filter_map(|c| self.node(c)).collect();
        (self.errors.len() == before).then_some(out)
    }

    /// The element of a catalogued kind, its parameters on the ports the
    /// catalogue names, each written when [`port_value`] says BT.CPP needs it.
    fn catalogued(&self, node: &Node, info: &KindInfo) -> Element {
        let mut e = Element::new(info.btcpp);
        let values = node.kind.param_values();
        if values.is_empty() {
            return e;
        }
        let written = written_params(self.text, node);
        for (i, p) in info.params.iter().enumerate() {
            let Some(&(_, value)) = values.iter().find(|(name, _)| *name == p.name) else {
                continue;
            };
            // Only the first parameter can be written without its name.
            let given = written
                .iter()
                .find(|(k, _)| k.as_deref() == Some(p.name) || (k.is_none() && i == 0))
                .map(|(_, v)| v.as_str());
            if let Some(text) = port_value(p, value, given) {
                e.attr(p.btcpp, text);
            }
        }
        e
    }

    fn leaf(&mut self, kind: LeafKind, inner: bt_grammar::Span) -> Option<Element> {
        let text = slice(self.text, inner);
        match self.registered(kind, text) {
            Ok(e) => Some(e),
            Err(why) => {
                self.error(inner.start, format!("`{}`: {why}", lex::tidy(text)));
                None
            }
        }
    }

    /// The registered node a leaf or a Rust hook is, with the Rust in a
    /// comment where the element does not say all of it. An unlabelled node
    /// gets no `name`: Groot2 shows its ID, and import gives it no label.
    fn registered(&mut self, kind: LeafKind, text: &str) -> Result<Element, String> {
        let binding = self.binding.clone();
        let (to_local, used) = (&self.to_local[self.tree], &self.used);
        let rename = |f: &str| {
            used.set(true);
            to_local.get(f).cloned().unwrap_or_else(|| f.to_owned())
        };
        let leaf = self.registry.leaf(kind, text, &binding, &rename)?;
        let mut e = Element::new(leaf.tag);
        e.attrs.extend(leaf.attrs);
        if !leaf.exact {
            e.comments.push(lex::tidy(text));
        }
        Ok(e)
    }

    fn subtree(
        &mut self,
        node: &Node,
        name: &str,
        place: Option<&bt_grammar::Fragment>,
    ) -> Option<Element> {
        let Some(&callee) = self.index.get(name) else {
            self.error(node.span.start, format!("`subtree({name})` names a tree outside this file; BT.CPP's XML needs every tree in one document"));
            return None;
        };
        let mut e = Element::new("SubTree");
        e.attr("ID", name);
        if let Some(place) = place {
            return self.subtree_on(e, name, callee, place);
        }
        let comment = lex::lex(slice(self.text, node.span))
            .into_iter()
            .find_map(|t| match t.tok {
                Tok::Comment(c) => Some(c),
                _ => None,
            });
        match comment {
            Some(c) => {
                let xml = format!("<SubTree {c}/>");
                let doc = roxmltree::Document::parse(&xml).ok()?;
                for a in doc.root_element().attributes() {
                    e.attr(a.name(), a.value());
                    if a.value().trim_start().starts_with('{') {
                        self.used.set(true);
                    }
                }
            }
            None => e.autoremap_of = Some(callee),
        }
        Some(e)
    }

    /// `subtree(Name, place)`: the subtree runs on another context, so its
    /// keys are its own, and a port named after the place says which part of
    /// ours it is.
    fn subtree_on(
        &mut self,
        mut e: Element,
        name: &str,
        callee: usize,
        place: &bt_grammar::Fragment,
    ) -> Option<Element> {
        let code = lex::code(&lex::lex(slice(self.text, place.inner)));
        let Some(key) = path_key(&code, &self.binding) else {
            self.error(place.inner.start, format!(
                "`subtree({name}, {})`: BT.CPP's SubTree remaps blackboard keys, so the place must be a field of `{}` (`{}.inventory`), which names the port",
                lex::tidy(slice(self.text, place.inner)),
                self.binding,
                self.binding
            ));
            return None;
        };
        let local = self.rename(&key);
        e.attr(key.clone(), format!("{{{local}}}"));
        self.declare(
            callee,
            &key,
            Dir::InOut,
            Some(self.contexts[callee].clone()),
        );
        Some(e)
    }

    fn switch(
        &mut self,
        node: &Node,
        expr: bt_grammar::Span,
        arms: &[bt_grammar::Arm],
    ) -> Option<Element> {
        let before = self.errors.len();
        let code = lex::code(&lex::lex(slice(self.text, expr)));
        let key = path_key(&code, &self.binding);
        if key.is_none() {
            let b = &self.binding;
            self.error(expr.start, format!("BT.CPP's SwitchN reads a blackboard key: switch on a field of `{b}` (`{b}.mood`, `{b}.mode.as_str()`), which names the key"));
        }
        let (cases, mut children, default) = self.arms(arms);
        self.check_default(node, arms);
        if self.errors.len() > before {
            return None;
        }
        let key = key?;
        let local = self.rename(&key);
        // The key's type goes in the tree's model, so import gives back an
        // integer or the enum rather than a string.
        let ty = key_type(&cases);
        if ty.is_some() {
            self.declare(self.tree, &local, Dir::In, ty);
        }
        let mut e = Element::new(format!("Switch{}", cases.len()));
        e.attr("variable", format!("{{{local}}}"));
        for (i, (c, _)) in cases.iter().enumerate() {
            e.attr(format!("case_{}", i + 1), c.clone());
        }
        children.push(default?);
        e.children = children;
        Some(e)
    }

    /// A switch's cases with their children, and the default child: the
    /// last arm's, when it is `_`.
    fn arms(
        &mut self,
        arms: &[bt_grammar::Arm],
    ) -> (Vec<(String, Case)>, Vec<Element>, Option<Element>) {
        let mut cases: Vec<(String, Case)> = Vec::new();
        let mut children = Vec::new();
        let mut default = None;
        for (i, arm) in arms.iter().enumerate() {
            let pat = slice(self.text, arm.pattern).trim();
            let child = self.node(&arm.node);
            match case(pat) {
                Ok(None) if i + 1 == arms.len() => default = child,
                Ok(None) => self.error(
                    arm.pattern.start,
                    "BT.CPP's SwitchN ends with its default child: `_` must be the last arm",
                ),
                Ok(Some(c)) => {
                    cases.push(c);
                    children.extend(child);
                }
                Err(why) => self.error(
                    arm.pattern.start,
                    format!("pattern `{pat}` has no BT.CPP equivalent: {why}"),
                ),
            }
        }
        (cases, children, default)
    }

    /// Errors for a switch without a default arm, or with a number of cases
    /// no `SwitchN` has.
    fn check_default(&mut self, node: &Node, arms: &[bt_grammar::Arm]) {
        let wild =
            |a: &bt_grammar::Arm| matches!(case(slice(self.text, a.pattern).trim()), Ok(None));
        let last_is_default = arms.last().is_some_and(wild);
        if !arms.iter().any(wild) {
            self.error(
                node.span.start,
                "BT.CPP's SwitchN always has a default child: end the switch with a `_ => ..` arm",
            );
        } else if last_is_default && !(3..=7).contains(&arms.len()) {
            self.error(
                node.span.start,
                format!(
                    "BT.CPP has Switch2 to Switch6; this switch has {} cases besides `_`",
                    arms.len() - 1
                ),
            );
        }
    }

    /// A hook as a script attribute, or, when its expression is Rust
    /// outside the script subset, as a decorator that runs it (BT.CPP's
    /// scripts cannot call anything, and a halt ticks no node).
    fn hook(&mut self, h: &bt_grammar::Hook) -> Option<Hooked> {
        let attr = hook_attr(h.kind);
        let text = slice(self.text, h.expr.inner);
        let name = h.kind.name();
        let parsed = expr::parse_rust(text, &self.binding);
        if !h.kind.is_guard() {
            return self.completion(h, attr, parsed);
        }
        let script = parsed.and_then(|stmts| match stmts.as_slice() {
            [Stmt::Expr(e)] => expr::script_expr(e, &|f: &str| self.rename(f)),
            _ => Err("a guard must be one condition".into()),
        });
        match script {
            Ok(s) => Some(Hooked::Script(attr.to_owned(), s)),
            Err(why) => {
                self.error(h.span.start, format!(
                    "`#[{name}({})]` has no BT.CPP equivalent: `{attr}` takes a script over blackboard keys ({why})",
                    lex::tidy(text)
                ));
                None
            }
        }
    }

    /// A completion hook: a script when it only assigns keys, else a
    /// registered decorator with the Rust in its comment.
    fn completion(
        &mut self,
        h: &bt_grammar::Hook,
        attr: &str,
        parsed: Result<Vec<Stmt>, String>,
    ) -> Option<Hooked> {
        let text = slice(self.text, h.expr.inner);
        let name = h.kind.name();
        let assigns = parsed
            .as_ref()
            .is_ok_and(|s| s.iter().all(|s| matches!(s, Stmt::Assign(..))));
        let script = parsed
            .as_ref()
            .ok()
            .filter(|_| assigns)
            .map(|stmts| expr::script(stmts, &|f: &str| self.rename(f)));
        let decorator = match script {
            Some(Ok(code)) => return Some(Hooked::Script(attr.to_owned(), code)),
            Some(Err(why)) => Err(why),
            None => self.registered(LeafKind::Hook(h.kind), text),
        };
        match decorator {
            Ok(mut d) => {
                d.comments = vec![format!("#[{name}({})]", lex::tidy(text))];
                Some(Hooked::Decorator(d))
            }
            Err(why) => {
                self.error(
                    h.span.start,
                    format!("`#[{name}({})]`: {why}", lex::tidy(text)),
                );
                None
            }
        }
    }
}

/// The node attribute BT.CPP gives a hook.
fn hook_attr(kind: HookKind) -> &'static str {
    match kind {
        HookKind::FailureIf => "_failureIf",
        HookKind::SuccessIf => "_successIf",
        HookKind::SkipIf => "_skipIf",
        HookKind::While => "_while",
        HookKind::OnSuccess => "_onSuccess",
        HookKind::OnFailure => "_onFailure",
        HookKind::Post => "_post",
        HookKind::OnHalted => "_onHalted",
    }
}

/// Wraps `e` in its hooks' decorators, in the hooks' order, the first
/// innermost; script hooks become attributes. `None` if a hook failed.
fn wrap(mut e: Element, hooks: Vec<(HookKind, Option<Hooked>)>) -> Option<Element> {
    // A completion script after a Rust hook goes on that hook's
    // decorator, so the two run in the DSL's order (HOOK-1). Guards and
    // `_onHalted` stay on the node: a decorator would see neither a guard's
    // result as the node's nor a halt from the node's own `_while`.
    let mut layers: Vec<Element> = Vec::new();
    for (kind, hooked) in hooks {
        match hooked? {
            Hooked::Script(attr, code) => {
                let target = match layers.last_mut() {
                    Some(outer) if !kind.is_guard() && kind != HookKind::OnHalted => outer,
                    _ => &mut e,
                };
                target.attrs.push((attr, code));
            }
            Hooked::Decorator(d) => layers.push(d),
        }
    }
    for mut outer in layers {
        outer.children = vec![e];
        e = outer;
    }
    Some(e)
}

/// The type a switch's cases give its key: `int` for integers, the enum
/// for variants all of one named enum; `None`, nothing to declare, otherwise.
fn key_type(cases: &[(String, Case)]) -> Option<String> {
    match cases.first().map(|c| &c.1) {
        Some(Case::Int) if cases.iter().all(|c| c.1 == Case::Int) => Some("int".to_owned()),
        Some(Case::Variant(Some(t)))
            if cases.iter().all(|c| c.1 == Case::Variant(Some(t.clone()))) =>
        {
            Some(t.clone())
        }
        _ => None,
    }
}

/// A hook as exported.
enum Hooked {
    /// `(attribute, script)` on the node.
    Script(String, String),
    /// A decorator to wrap the node in.
    Decorator(Element),
}

/// What a switch case's value is, for the key's type.
#[derive(Clone, PartialEq, Debug)]
enum Case {
    /// An integer literal.
    Int,
    /// A string literal.
    Str,
    /// A path to a variant (or constant), with the enum's name when written.
    Variant(Option<String>),
}

/// A pattern as a SwitchN case: its text and kind; `None` for `_`.
fn case(pat: &str) -> Result<Option<(String, Case)>, String> {
    let code = lex::code(&lex::lex(pat));
    let toks: Vec<&Tok> = code.iter().map(|t| &t.tok).collect();
    Ok(Some(match toks.as_slice() {
        [Tok::Ident(u)] if u == "_" => return Ok(None),
        [Tok::Str(s)] => (s.clone(), Case::Str),
        [Tok::Int(n)] => (n.clone(), Case::Int),
        [Tok::Punct("-"), Tok::Int(n)] => (format!("-{n}"), Case::Int),
        [Tok::Ident(b)] if b == "true" || b == "false" => {
            return Err(
                "SwitchN compares with integers, strings and variants' names (`Mood::Angry`)"
                    .into(),
            );
        }
        _ if toks.iter().any(|t| matches!(t, Tok::Ident(i) if i == "if")) => {
            return Err("SwitchN compares values, so an arm cannot have an `if` guard".into());
        }
        _ if toks.contains(&&Tok::Punct("|")) => {
            return Err("SwitchN gives each case its own child, so a value moving between the alternatives would halt and restart the arm: give each alternative its own arm".into());
        }
        path => {
            // `Angry`, `Mood::Angry`, `crate::Mood::Angry`: a unit variant or a constant.
            let mut names = Vec::new();
            for (i, t) in path.iter().enumerate() {
                match (i % 2, t) {
                    (0, Tok::Ident(n)) => names.push(unraw(n).to_owned()),
                    (1, Tok::Punct("::")) => {}
                    _ => return Err("SwitchN compares with integers, strings and variants' names (`Mood::Angry`)".into()),
                }
            }
            let last = names.last().filter(|_| path.len() % 2 == 1);
            match last {
                Some(v) if v.starts_with(|c: char| c.is_ascii_uppercase()) => {
                    let ty = names.len().checked_sub(2).map(|i| names[i].clone());
                    (v.clone(), Case::Variant(ty))
                }
                _ => {
                    return Err(
                        "a lower-case name binds any value: write `_` for the default".into(),
                    );
                }
            }
        }
    }))
}

/// A parameter's port text, or `None` to leave BT.CPP its default. A value
/// the AST keeps exactly is written from the AST when the source wrote it
/// or it differs from the default; a threshold whose sign the AST lost is
/// written as the source wrote it, or else resolved when not the default.
fn port_value(p: &Param, value: ParamValue, given: Option<&str>) -> Option<String> {
    // Whether `text` is the value as written, or only what it resolved to.
    let (text, exact) = match value {
        ParamValue::Count(Count::Times(n)) => (n.to_string(), true),
        ParamValue::Count(Count::Forever) => ("-1".to_owned(), true),
        ParamValue::Threshold {
            signed: Some(s), ..
        } => (s.to_string(), true),
        ParamValue::Threshold { resolved, .. } => (resolved.to_string(), false),
        ParamValue::Duration(ms) => (ms.to_string(), true),
        ParamValue::Flag(b) => (b.to_string(), true),
    };
    match given {
        Some(g) if !exact => Some(g.to_owned()),
        Some(_) => Some(text),
        None => (Some(&text) != default_port(p).as_ref()).then_some(text),
    }
}

/// A parameter's default as BT.CPP would read it from its port, to tell
/// whether a value needs writing.
fn default_port(p: &Param) -> Option<String> {
    let d = p.default?;
    Some(match p.kind {
        ParamKind::Count if d == "forever" => "-1".to_owned(),
        ParamKind::Duration => {
            let (digits, scale) = if let Some(n) = d.strip_suffix("ms") {
                (n, 1)
            } else if let Some(n) = d.strip_suffix("min") {
                (n, 60_000)
            } else {
                (d.strip_suffix('s')?, 1000)
            };
            (digits.parse::<u64>().ok()? * scale).to_string()
        }
        _ => d.to_owned(),
    })
}

/// The parameters as written after a node's keyword: `(name, value)` pairs,
/// the name `None` when positional.
fn written_params(text: &str, node: &Node) -> Vec<(Option<String>, String)> {
    let rest = text.get(node.keyword.end..node.span.end).unwrap_or("");
    let rest = rest.trim_start();
    let Some(inner) = rest.strip_prefix('(') else {
        return Vec::new();
    };
    let Some(close) = inner.find(')') else {
        return Vec::new();
    };
    inner[..close]
        .split(',')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| match p.split_once('=') {
            Some((k, v)) => (Some(k.trim().to_owned()), v.split_whitespace().collect()),
            None => (None, p.split_whitespace().collect()),
        })
        .collect()
}
