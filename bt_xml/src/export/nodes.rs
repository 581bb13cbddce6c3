//! Each DSL node as its BT.CPP element.

use super::leaf::LeafKind;
use super::{Element, Exporter, slice};
use crate::expr::{self, Stmt};
use crate::lex::{self, Tok};
use bt_grammar::{Builtin, Control, Count, Decorator, HookKind, Node, NodeKind};

impl Exporter<'_> {
    /// The element for `node`; `None` after an error.
    pub(super) fn node(&mut self, node: &Node) -> Option<Element> {
        let mut e = match &node.kind {
            NodeKind::Control(c, children) => {
                let mut e = self.control(node, *c, children.len());
                e.children = self.children(children)?;
                e
            }
            NodeKind::Decorator(d, child) => {
                let mut e = self.decorator(node, *d);
                e.children = vec![self.node(child)?];
                e
            }
            NodeKind::Switch { expr, arms } => self.switch(node, expr.inner, arms)?,
            NodeKind::Condition(f) => self.leaf(LeafKind::Condition, f.inner)?,
            NodeKind::Action(f) => self.leaf(LeafKind::Action, f.inner)?,
            NodeKind::Task(f) => self.leaf(LeafKind::Task, f.inner)?,
            NodeKind::Builtin(Builtin::AlwaysSuccess) => Element::new("AlwaysSuccess"),
            NodeKind::Builtin(Builtin::AlwaysFailure) => Element::new("AlwaysFailure"),
            NodeKind::Builtin(Builtin::Sleep(ms)) => {
                let mut e = Element::new("Sleep");
                e.attr("msec", ms.to_string());
                e
            }
            NodeKind::Subtree { tree, place } => self.subtree(node, &tree.text, place.is_some())?,
        };
        if let Some(label) = &node.label {
            // `ID` stays first where there is one.
            let at = usize::from(e.attrs.first().is_some_and(|(n, _)| n == "ID"));
            e.attrs.insert(at, ("name".into(), label.text.clone()));
        }
        for h in &node.hooks {
            let attr = self.hook(h)?;
            e.attrs.push(attr);
        }
        Some(e)
    }

    fn children(&mut self, children: &[Node]) -> Option<Vec<Element>> {
        let before = self.errors.len();
        let out: Vec<Element> = children.iter().filter_map(|c| self.node(c)).collect();
        (self.errors.len() == before).then_some(out)
    }

    fn control(&mut self, node: &Node, c: Control, n: usize) -> Element {
        let written = written_params(self.text, node);
        let given = |name: &str| {
            written
                .iter()
                .find(|(k, _)| k.as_deref() == Some(name))
                .map(|(_, v)| v.clone())
        };
        let positional = written
            .iter()
            .find(|(k, _)| k.is_none())
            .map(|(_, v)| v.clone());
        let tag = match c {
            Control::Sequence => "Sequence",
            Control::SequenceWithMemory => "SequenceWithMemory",
            Control::ReactiveSequence => "ReactiveSequence",
            Control::Fallback => "Fallback",
            Control::ReactiveFallback => "ReactiveFallback",
            Control::IfThenElse => "IfThenElse",
            Control::WhileDoElse => "WhileDoElse",
            Control::Parallel {
                success,
                failure,
                success_relative,
            } => {
                let mut e = Element::new("Parallel");
                // The AST keeps the resolved counts; the text keeps how they were written.
                let s = if success_relative {
                    success as i64 - n as i64 - 1
                } else {
                    success as i64
                };
                if given("success").is_some() || s != -1 {
                    e.attr("success_count", s.to_string());
                }
                match given("failure") {
                    Some(f) => e.attr("failure_count", f),
                    None if failure != 1 => e.attr("failure_count", failure.to_string()),
                    None => {}
                }
                return e;
            }
            Control::ParallelAll { max_failures } => {
                let mut e = Element::new("ParallelAll");
                match given("max_failures").or(positional) {
                    Some(m) => e.attr("max_failures", m),
                    None if max_failures != 1 => e.attr("max_failures", max_failures.to_string()),
                    None => {}
                }
                return e;
            }
        };
        Element::new(tag)
    }

    fn decorator(&mut self, node: &Node, d: Decorator) -> Element {
        let count = |c: Count| match c {
            Count::Times(n) => n.to_string(),
            Count::Forever => "-1".into(),
        };
        let (tag, attr) = match d {
            Decorator::Inverter => ("Inverter", None),
            Decorator::ForceSuccess => ("ForceSuccess", None),
            Decorator::ForceFailure => ("ForceFailure", None),
            Decorator::KeepRunningUntilFailure => ("KeepRunningUntilFailure", None),
            Decorator::Repeat(c) => ("Repeat", Some(("num_cycles", count(c)))),
            Decorator::Retry(c) => ("RetryUntilSuccessful", Some(("num_attempts", count(c)))),
            Decorator::Delay(ms) => ("Delay", Some(("delay_msec", ms.to_string()))),
            Decorator::Timeout(ms) => ("Timeout", Some(("msec", ms.to_string()))),
            Decorator::RunOnce { then_skip } => {
                let written = !written_params(self.text, node).is_empty();
                (
                    "RunOnce",
                    (written || !then_skip).then(|| ("then_skip", then_skip.to_string())),
                )
            }
        };
        let mut e = Element::new(tag);
        if let Some((a, v)) = attr {
            e.attr(a, v);
        }
        e
    }

    fn leaf(&mut self, kind: LeafKind, inner: bt_grammar::Span) -> Option<Element> {
        let text = slice(self.text, inner);
        let binding = self.binding.clone();
        let (to_local, used) = (&self.to_local[self.tree], &self.used);
        let rename = |f: &str| {
            used.set(true);
            to_local.get(f).cloned().unwrap_or_else(|| f.to_owned())
        };
        let result = self.registry.leaf(kind, text, &binding, &rename);
        match result {
            Ok(leaf) => {
                // An unlabelled node gets no `name`: Groot2 shows its ID, and
                // import gives it no label. What the element cannot say of
                // the Rust goes in a comment, for whoever implements the node.
                let mut e = Element::new(leaf.tag);
                e.attrs.extend(leaf.attrs);
                if !leaf.exact {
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

    fn subtree(&mut self, node: &Node, name: &str, placed: bool) -> Option<Element> {
        let Some(&callee) = self.index.get(name) else {
            self.error(node.span.start, format!("`subtree({name})` names a tree outside this file; BT.CPP's XML needs every tree in one document"));
            return None;
        };
        if placed {
            self.error(node.span.start, format!("`subtree({name}, ..)` runs on a part of the context, which BT.CPP's blackboards have no equivalent for"));
            return None;
        }
        let mut e = Element::new("SubTree");
        e.attr("ID", name);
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

    fn switch(
        &mut self,
        node: &Node,
        expr: bt_grammar::Span,
        arms: &[bt_grammar::Arm],
    ) -> Option<Element> {
        let code = lex::code(&lex::lex(slice(self.text, expr)));
        let toks: Vec<&Tok> = code.iter().map(|t| &t.tok).collect();
        let b = self.binding.as_str();
        let key = match toks.as_slice() {
            [Tok::Ident(x), Tok::Punct("."), Tok::Ident(k)] if x == b => k.clone(),
            [
                Tok::Ident(x),
                Tok::Punct("."),
                Tok::Ident(k),
                Tok::Punct("."),
                Tok::Ident(m),
                Tok::Open('('),
                Tok::Close(')'),
            ] if x == b && m == "as_str" => k.clone(),
            _ => {
                self.error(expr.start, "BT.CPP's SwitchN reads a blackboard key: switch on `ctx.key` or `ctx.key.as_str()`");
                return None;
            }
        };
        let mut cases = Vec::new();
        let mut children = Vec::new();
        let mut default = None;
        for (i, arm) in arms.iter().enumerate() {
            let pat = slice(self.text, arm.pattern).trim();
            let value = match lex::code(&lex::lex(pat))
                .iter()
                .map(|t| t.tok.clone())
                .collect::<Vec<_>>()
                .as_slice()
            {
                [Tok::Ident(u)] if u == "_" && i == arms.len() - 1 => None,
                [Tok::Str(s)] => Some(s.clone()),
                [Tok::Int(n)] => Some(n.clone()),
                [Tok::Punct("-"), Tok::Int(n)] => Some(format!("-{n}")),
                _ => {
                    self.error(arm.pattern.start, format!("pattern `{pat}` has no BT.CPP equivalent: SwitchN compares with literal cases and ends with `_`"));
                    return None;
                }
            };
            let child = self.node(&arm.node)?;
            match value {
                Some(v) => {
                    cases.push(v);
                    children.push(child);
                }
                None => default = Some(child),
            }
        }
        let Some(default) = default else {
            self.error(
                node.span.start,
                "BT.CPP's SwitchN always has a default child: end the switch with a `_ => ..` arm",
            );
            return None;
        };
        if !(2..=6).contains(&cases.len()) {
            self.error(
                node.span.start,
                format!(
                    "BT.CPP has Switch2 to Switch6; this switch has {} cases besides `_`",
                    cases.len()
                ),
            );
            return None;
        }
        let mut e = Element::new(format!("Switch{}", cases.len()));
        e.attr(
            "variable",
            format!("{{{}}}", self.rename(crate::names::unraw(&key))),
        );
        for (i, c) in cases.iter().enumerate() {
            e.attr(format!("case_{}", i + 1), c.clone());
        }
        children.push(default);
        e.children = children;
        Some(e)
    }

    fn hook(&mut self, h: &bt_grammar::Hook) -> Option<(String, String)> {
        let attr = match h.kind {
            HookKind::FailureIf => "_failureIf",
            HookKind::SuccessIf => "_successIf",
            HookKind::SkipIf => "_skipIf",
            HookKind::While => "_while",
            HookKind::OnSuccess => "_onSuccess",
            HookKind::OnFailure => "_onFailure",
            HookKind::Post => "_post",
            HookKind::OnHalted => "_onHalted",
        };
        let text = slice(self.text, h.expr.inner);
        let script = expr::parse_rust(text, &self.binding).and_then(|stmts| {
            let rename = |f: &str| self.rename(f);
            match (h.kind.is_guard(), stmts.as_slice()) {
                (true, [Stmt::Expr(e)]) => expr::script_expr(e, &rename),
                (false, s) if s.iter().all(|s| matches!(s, Stmt::Assign(..))) => {
                    expr::script(&stmts, &rename)
                }
                (true, _) => Err("a guard must be one condition".into()),
                (false, _) => Err("a hook must assign blackboard keys".into()),
            }
        });
        match script {
            Ok(s) => Some((attr.to_owned(), s)),
            Err(why) => {
                let name = h.kind.name();
                self.error(h.span.start, format!(
                    "`#[{name}({})]` has no BT.CPP equivalent: `{attr}` takes a script over blackboard keys ({why})",
                    lex::tidy(text)
                ));
                None
            }
        }
    }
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
