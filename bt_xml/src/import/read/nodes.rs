//! The node kinds: built-ins with their parameters and child counts,
//! registered leaves with their ports, and subtrees with their remapping.

use super::*;
use bt_nodes::{Arity, KindInfo, NodeKind};

impl Reader<'_> {
    pub(super) fn builtin(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        b: Builtin,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Kind> {
        let pos = self.at(e);
        match b {
            Builtin::Unsupported(why) => {
                self.error(pos, format!("<{}>: {why}", e.tag_name().name()));
                None
            }
            Builtin::Kind(info) => self.catalogued(e, id, info, kids, depth),
            Builtin::Script | Builtin::ScriptCondition => {
                self.only_attributes(e, id, &["code"]);
                self.no_children(id, kids);
                self.script(e, id, b == Builtin::ScriptCondition)
            }
            Builtin::Switch(cases) => self.switch(e, id, cases, kids, depth),
        }
    }

    /// A kind of the catalogue: its ports are its parameters' BT.CPP names,
    /// and a leaf's parameters are read even when it has children, so one
    /// run reports both.
    fn catalogued(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        info: &'static KindInfo,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Kind> {
        let ports: Vec<&str> = info.params.iter().map(|p| p.btcpp).collect();
        self.only_attributes(e, id, &ports);
        if info.arity == Arity::Leaf {
            self.no_children(id, kids);
            return self.head(e, id, info, 0).map(Kind::Builtin);
        }
        let head = self.head(e, id, info, kids.len())?;
        let children = self.children(e, id, info, kids, depth)?;
        Some(Kind::Branch { head, children })
    }

    /// The children of a catalogued control node or decorator, after
    /// checking their number against the kind's arity.
    fn children(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        info: &KindInfo,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Vec<Node>> {
        let n = kids.len();
        let wrong = if is_parallel(info) && n > 128 {
            Some(format!(
                "`{id}` has {n} children; the DSL's parallel nodes take at most 128"
            ))
        } else {
            (!info.arity.allows(n)).then(|| arity_message(id, info, n))
        };
        if let Some(message) = wrong {
            // At the first child too many, or at the node when there are too few.
            let allowed = info.arity.max().unwrap_or(usize::MAX);
            let at = kids.get(allowed).map_or(self.at(e), |k| self.at(*k));
            self.error(at, message);
            return None;
        }
        self.kids(kids, depth)
    }

    /// The nodes of `kids`, each read; `None` if any had an error (all are
    /// read, so one run reports every error).
    pub(super) fn kids(&mut self, kids: &[X<'_, '_>], depth: usize) -> Option<Vec<Node>> {
        let before = self.errors.len();
        let nodes: Vec<Node> = kids
            .iter()
            .filter_map(|k| self.node(*k, depth + 1))
            .collect();
        (self.errors.len() == before).then_some(nodes)
    }

    fn switch(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        cases: usize,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Kind> {
        let names: Vec<String> = (1..=cases).map(|i| format!("case_{i}")).collect();
        let mut allowed: Vec<&str> = names.iter().map(String::as_str).collect();
        allowed.push("variable");
        self.only_attributes(e, id, &allowed);
        let key = self.switch_key(e, id)?;
        let values = self.case_values(e, id, &names)?;
        if kids.len() != cases + 1 {
            self.error(
                self.at(e),
                format!(
                    "`{id}` takes {} children ({cases} cases and the default), found {}",
                    cases + 1,
                    kids.len()
                ),
            );
            return None;
        }
        let children = self.kids(kids, depth)?;
        Some(Kind::Switch {
            key,
            cases: values,
            children,
        })
    }

    /// The blackboard key a `SwitchN` reads, from `variable`.
    fn switch_key(&mut self, e: X<'_, '_>, id: &str) -> Option<String> {
        match e.attribute("variable").map(|v| Value::parse(v, "variable")) {
            Some(Value::Key(k)) => Some(k),
            Some(Value::Literal(v)) => {
                self.error(
                    self.attr_at(e, "variable"),
                    format!(
                        "`variable=\"{v}\"` of `{id}` must be a blackboard key such as `{{mode}}`"
                    ),
                );
                None
            }
            None | Some(Value::Unset) => {
                self.error(
                    self.at(e),
                    format!("`{id}` needs `variable`, the blackboard key it switches on"),
                );
                None
            }
        }
    }

    /// The values of a `SwitchN`'s `case_1` .. `case_N`, every one required.
    fn case_values(&mut self, e: X<'_, '_>, id: &str, names: &[String]) -> Option<Vec<String>> {
        let mut values = Vec::new();
        for name in names {
            match e.attribute(name.as_str()) {
                Some(v) => values.push(v.to_owned()),
                None => {
                    self.error(self.at(e), format!("`{id}` needs `{name}`"));
                    return None;
                }
            }
        }
        Some(values)
    }

    fn script(&mut self, e: X<'_, '_>, id: &str, condition: bool) -> Option<Kind> {
        let pos = self.attr_at(e, "code");
        let Some(code) = e.attribute("code") else {
            self.error(self.at(e), format!("`{id}` needs `code`"));
            return None;
        };
        let stmts = match expr::parse_script(code) {
            Ok(s) => s,
            Err(why) => {
                self.error(pos, format!("`code=\"{code}\"` of `{id}`: {why}; only keys, literals, `!`, arithmetic, comparisons, `&&`, `||` and assignments can be mapped to Rust"));
                return None;
            }
        };
        let ok = if condition {
            matches!(stmts.as_slice(), [Stmt::Expr(_)])
        } else {
            stmts.iter().all(|s| matches!(s, Stmt::Assign(..)))
        };
        if !ok {
            let want = if condition {
                "one condition"
            } else {
                "assignments, such as `count := count + 1`"
            };
            self.error(pos, format!("`code=\"{code}\"` of `{id}` should be {want}"));
            return None;
        }
        Some(Kind::Script {
            condition,
            stmts,
            pos,
        })
    }
}

/// The parallel nodes keep one bit per child, so the DSL takes at most 128
/// children there (a rule of the code generator, not of the catalogue).
fn is_parallel(info: &KindInfo) -> bool {
    matches!(info.kind, NodeKind::Parallel | NodeKind::ParallelAll)
}

/// Why `n` children do not fit the arity of `id`'s kind. A branching kind's
/// keyword names the roles of its children after the condition
/// (`if_then_else`: condition, then, else).
fn arity_message(id: &str, info: &KindInfo, n: usize) -> String {
    match info.arity {
        Arity::One => format!("`{id}` is a decorator and takes exactly one child, found {n}"),
        Arity::TwoOrThree => {
            let roles: Vec<&str> = std::iter::once("condition")
                .chain(info.keyword.split('_').skip(1))
                .collect();
            format!(
                "`{id}` takes 2 or 3 children ({}), found {n}",
                roles.join(", ")
            )
        }
        Arity::Many => format!("`{id}` needs at least one child"),
        Arity::Leaf => format!("`{id}` is a leaf and takes no children"),
    }
}

/// BT.CPP's boolean spellings.
pub fn parse_bool(v: &str) -> Option<bool> {
    match v.trim() {
        "true" | "TRUE" | "True" | "1" => Some(true),
        "false" | "FALSE" | "False" | "0" => Some(false),
        _ => None,
    }
}
