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
        if self.tree_ids.contains(id) && tag != "Action" && tag != "Condition" {
            self.error(
                pos,
                format!("`{id}` is a tree: run it with <SubTree ID=\"{id}\"/>"),
            );
            return None;
        }
        let declared = self.decls.get(id).map(|d| d.category);
        match declared {
            Some(Category::Custom) => {
                self.error(pos, format!("`{id}` is a custom control or decorator; the DSL has only BT.CPP's built-in ones"));
                return None;
            }
            Some(Category::SubTree) => {
                self.error(
                    pos,
                    format!("`{id}` is declared as a subtree: run it with <SubTree ID=\"{id}\"/>"),
                );
                return None;
            }
            None if !kids.is_empty() || matches!(tag, "Control" | "Decorator") => {
                let mut message = format!(
                    "unknown node `{id}`: not a BT.CPP 4.10 node, and <TreeNodesModel> does not declare it"
                );
                if let Some(best) = bt_grammar::suggest(id, builtins::NAMES) {
                    message.push_str(&format!("; did you mean `{best}`?"));
                }
                self.error(pos, message);
                return None;
            }
            _ => {}
        }
        self.no_children(e, id, kids);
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
        let attrs: Vec<(&str, &str, Pos)> = e
            .attributes()
            .filter(|a| !(a.name() == "name" || a.name() == "ID" || a.name().starts_with('_')))
            .map(|a| (a.name(), a.value(), self.pos(a.range().start)))
            .collect();
        let decl = self.decls.get_mut(id)?;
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
        Some(Kind::Leaf {
            id: id.to_owned(),
            ports,
        })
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
                Value::Literal(_) => self.error(at, format!("`{n}=\"{v}\"` passes a value to the subtree's port `{n}`; the DSL's subtrees share the context, so only keys can be remapped (set `{n}` with a Script instead)")),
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
