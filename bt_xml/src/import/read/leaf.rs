//! Registered leaves with their ports, and subtrees with their remapping.

use super::*;

impl Reader<'_> {
    pub(super) fn leaf(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        tag: &str,
        kids: &[X<'_, '_>],
    ) -> Option<Kind> {
        let pos = self.at(e);
        self.registered(pos, id, tag, kids)?;
        self.no_children(id, kids);
        self.leaf_category(pos, id, tag)?;
        let ports = self.port_args(e, id);
        Some(Kind::Leaf {
            id: id.to_owned(),
            ports,
        })
    }

    /// Errors, as `None`, for an ID that is not a leaf: a tree, a custom
    /// node, a subtree's model, or an unknown ID with children (a leaf
    /// BT.CPP registers has none).
    fn registered(&mut self, pos: Pos, id: &str, tag: &str, kids: &[X<'_, '_>]) -> Option<()> {
        if self.tree_ids.contains(id) && tag != "Action" && tag != "Condition" {
            self.error(
                pos,
                format!("`{id}` is a tree: run it with <SubTree ID=\"{id}\"/>"),
            );
            return None;
        }
        let declared = self.decls.get(id).map(|d| d.category);
        match declared {
            Some(Category::SubTree) => {
                self.error(
                    pos,
                    format!("`{id}` is declared as a subtree: run it with <SubTree ID=\"{id}\"/>"),
                );
                None
            }
            None if !kids.is_empty() || matches!(tag, "Control" | "Decorator") => {
                let mut message = format!(
                    "unknown node `{id}`: not a BT.CPP 4.10 node, and <TreeNodesModel> does not declare it"
                );
                if let Some(best) = bt_grammar::suggest(id, &builtins::names()) {
                    message.push_str(&format!("; did you mean `{best}`?"));
                }
                self.error(pos, message);
                None
            }
            _ => Some(()),
        }
    }

    /// Whether `id` is a custom node its model declares: `Some(true)` for a
    /// `<Decorator>`, `Some(false)` for a `<Control>`.
    pub(super) fn custom_category(&self, id: &str) -> Option<bool> {
        match self.decls.get(id)?.category {
            Category::Custom => Some(false),
            Category::Decorator => Some(true),
            _ => None,
        }
    }

    /// A custom control or decorator: its ports as a leaf's, its children
    /// as many as its category allows (a control takes at most 128, as the
    /// code generator keeps a bit per child).
    pub(super) fn custom(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        decorator: bool,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Kind> {
        let ports = self.port_args(e, id);
        let n = kids.len();
        let wrong = match (decorator, n) {
            (true, 1) | (false, 1..=128) => None,
            (true, _) => Some((
                1,
                format!("`{id}` is a decorator and takes exactly one child, found {n}"),
            )),
            (false, 0) => Some((
                0,
                format!("`{id}` is a control node and needs at least one child"),
            )),
            (false, _) => Some((
                128,
                format!("`{id}` has {n} children; a custom control node takes at most 128"),
            )),
        };
        if let Some((allowed, message)) = wrong {
            let at = kids.get(allowed).map_or(self.at(e), |k| self.at(*k));
            self.error(at, message);
            return None;
        }
        let children = self.kids(kids, depth)?;
        Some(Kind::Custom {
            id: id.to_owned(),
            decorator,
            ports,
            children,
        })
    }

    /// Checks that an explicit `<Condition>` or `<Action>` is what the leaf
    /// is; an undeclared leaf becomes one, an action unless said otherwise.
    fn leaf_category(&mut self, pos: Pos, id: &str, tag: &str) -> Option<()> {
        let want = match tag {
            "Condition" => Some(Category::Condition),
            "Action" => Some(Category::Action),
            _ => None,
        };
        let decl = self.decls.entry(id.to_owned()).or_insert_with(|| LeafDecl {
            category: want.unwrap_or(Category::Action),
            ports: Vec::new(),
            declared: false,
            pos,
        });
        if let Some(w) = want
            && w != decl.category
        {
            let is = if decl.category == Category::Condition {
                "a condition"
            } else {
                "an action"
            };
            self.errors
                .push(pos, format!("`{id}` is used as <{tag}> but is {is}"));
            return None;
        }
        Some(())
    }

    /// The port attributes of a registered node, checked against its model
    /// (or, undeclared, making its model).
    fn port_args(&mut self, e: X<'_, '_>, id: &str) -> Vec<PortArg> {
        let attrs: Vec<(&str, &str, Pos)> = e
            .attributes()
            .filter(|a| !(a.name() == "name" || a.name() == "ID" || a.name().starts_with('_')))
            .map(|a| (a.name(), a.value(), self.pos(a.range().start)))
            .collect();
        let Some(decl) = self.decls.get_mut(id) else {
            return Vec::new();
        };
        let mut ports = Vec::new();
        let mut unknown = Vec::new();
        for (n, value, at) in attrs {
            if !decl.ports.iter().any(|p| p.name == n) {
                if decl.declared {
                    unknown.push((at, n.to_owned()));
                    continue;
                }
                decl.ports.push(PortDecl {
                    name: n.to_owned(),
                    dir: Dir::In,
                    type_text: None,
                    default: None,
                    description: None,
                });
            }
            ports.push(PortArg {
                name: n.to_owned(),
                value: Value::parse(value, n),
                pos: at,
            });
        }
        for (at, n) in unknown {
            self.error(at, format!("`{id}` has no port `{n}` in <TreeNodesModel>"));
        }
        ports
    }

    /// The hook a Rust-hook decorator stands for, if `e` is one export
    /// wrote: a declared `<Decorator>` whose ID starts with the hook's name,
    /// right after a comment `#[hook(..)]` holding the Rust.
    pub(super) fn hook_decorator_kind(&self, e: X<'_, '_>, id: &str) -> Option<HookKind> {
        if self.decls.get(id)?.category != Category::Decorator {
            return None;
        }
        let mut prev = e.prev_sibling();
        while let Some(p) = prev.filter(|p| p.is_text()) {
            if p.text().is_some_and(|t| !t.trim().is_empty()) {
                return None;
            }
            prev = p.prev_sibling();
        }
        let comment = prev.filter(|p| p.is_comment())?.text()?.trim();
        HookKind::ALL.into_iter().find(|k| {
            crate::names::hook_prefix(*k)
                .is_some_and(|pre| id.len() > pre.len() && id.starts_with(pre))
                && comment.starts_with(&format!("#[{}(", k.name()))
        })
    }

    /// A Rust-hook decorator: its child, with the hook (and the decorator's
    /// completion scripts) put back on it.
    pub(super) fn hook_decorator(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        kind: HookKind,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Node> {
        let pos = self.at(e);
        if e.attribute("name").is_some() {
            self.error(
                self.attr_at(e, "name"),
                format!("`{id}` stands for a hook, which has no label: name its child"),
            );
        }
        let own = self.hooks(e);
        for h in own.iter().filter(|h| h.kind.is_guard()) {
            self.error(
                h.pos,
                format!(
                    "`{}` on `{id}` would guard the hook too: put it on the child",
                    h.attr
                ),
            );
        }
        let ports = self.port_args(e, id);
        let [child] = kids else {
            self.error(
                pos,
                format!(
                    "`{id}` is a hook's decorator and takes exactly one child, found {}",
                    kids.len()
                ),
            );
            return None;
        };
        let mut node = self.node(*child, depth + 1)?;
        let call = Hook {
            kind,
            attr: id.to_owned(),
            body: HookBody::Call {
                id: id.to_owned(),
                ports,
            },
            pos,
        };
        let completions = own.into_iter().filter(|h| !h.kind.is_guard());
        self.add_hooks(&mut node, completions.chain([call]));
        Some(node)
    }

    /// Puts `hooks` on `node`, in the DSL's order; one the node already
    /// has is an error, as the DSL has one of each.
    fn add_hooks(&mut self, node: &mut Node, hooks: impl Iterator<Item = Hook>) {
        for h in hooks {
            if node.hooks.iter().any(|x| x.kind == h.kind) {
                self.error(
                    h.pos,
                    format!(
                        "`{}` gives its node a second `#[{}]`; the DSL has one of each hook",
                        h.attr,
                        h.kind.name()
                    ),
                );
            } else {
                node.hooks.push(h);
            }
        }
        node.hooks
            .sort_by_key(|h| HookKind::ALL.iter().position(|k| *k == h.kind));
    }

    pub(super) fn subtree(&mut self, e: X<'_, '_>, id: &str) -> Option<Kind> {
        let pos = self.at(e);
        if !self.tree_ids.contains(id) {
            self.error(
                pos,
                format!("<SubTree ID=\"{id}\">: this document has no <BehaviorTree ID=\"{id}\">"),
            );
            return None;
        }
        let mut remaps = Vec::new();
        let mut autoremap = false;
        let mut attrs = Vec::new();
        for a in e.attributes() {
            let (n, v) = (a.name(), a.value());
            let at = self.pos(a.range().start);
            if n == "name" || n == "ID" || (n.starts_with('_') && n != "_autoremap") {
                continue;
            }
            attrs.push(format!(
                "{n}=\"{}\"",
                crate::names::xml_attr(v).unwrap_or_default()
            ));
            if n == "_autoremap" {
                match parse_bool(v) {
                    Some(b) => autoremap = b,
                    None => self.error(
                        at,
                        format!("`_autoremap=\"{v}\"`: expected `true` or `false`"),
                    ),
                }
                continue;
            }
            match Value::parse(v, n) {
                Value::Key(k) => remaps.push((n.to_owned(), k)),
                Value::Literal(_) | Value::Unset => self.error(at, format!("`{n}=\"{v}\"` passes a value to the subtree's port `{n}`; the DSL's subtrees share the context, so only keys can be remapped (set `{n}` with a Script instead)")),
            }
        }
        if attrs.iter().any(|a| a.contains("*/")) {
            self.error(
                pos,
                "a remapping holds `*/`, which cannot be kept in a comment",
            );
        }
        Some(Kind::Subtree {
            id: id.to_owned(),
            remaps,
            autoremap,
            attrs: attrs.join(" "),
        })
    }
}
