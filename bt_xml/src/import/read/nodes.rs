//! The node kinds: built-ins with their parameters and child counts,
//! registered leaves with their ports, and subtrees with their remapping.

use super::*;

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
        let n = kids.len();
        match b {
            Builtin::Unsupported(why) => {
                self.error(pos, format!("<{}>: {why}", e.tag_name().name()));
                None
            }
            Builtin::Leaf(kw) => {
                self.only_attributes(e, id, &[]);
                self.no_children(e, id, kids);
                Some(Kind::Builtin(kw.to_owned()))
            }
            Builtin::Sleep => {
                self.only_attributes(e, id, &["msec"]);
                self.no_children(e, id, kids);
                let ms = self.millis(e, id, "msec")?;
                Some(Kind::Builtin(format!("sleep({ms}ms)")))
            }
            Builtin::Script | Builtin::ScriptCondition => {
                self.only_attributes(e, id, &["code"]);
                self.no_children(e, id, kids);
                self.script(e, id, b == Builtin::ScriptCondition)
            }
            Builtin::Switch(cases) => self.switch(e, id, cases, kids, depth),
            _ => {
                let head = self.head(e, id, b, n)?;
                let children = self.children(e, id, b, kids, depth)?;
                Some(Kind::Branch { head, children })
            }
        }
    }

    /// The DSL keyword and parameters of a control node or decorator.
    fn head(&mut self, e: X<'_, '_>, id: &str, b: Builtin, n: usize) -> Option<String> {
        Some(match b {
            Builtin::Control(kw) | Builtin::Conditional(kw) | Builtin::Decorator(kw) => {
                self.only_attributes(e, id, &[]);
                kw.to_owned()
            }
            Builtin::Parallel => self.parallel(e, id, n)?,
            Builtin::ParallelAll => {
                self.only_attributes(e, id, &["max_failures"]);
                let mut params = Vec::new();
                if let Some(v) = self.int(e, id, "max_failures")? {
                    self.threshold(e, "max_failures", v, n)?;
                    params.push(format!("max_failures = {v}"));
                }
                with_params("parallel_all", &params)
            }
            Builtin::Repeat | Builtin::Retry => self.count(e, id, b)?,
            Builtin::RunOnce => self.run_once(e, id)?,
            Builtin::Delay => {
                self.only_attributes(e, id, &["delay_msec"]);
                format!("delay({}ms)", self.millis(e, id, "delay_msec")?)
            }
            Builtin::Timeout => {
                self.only_attributes(e, id, &["msec"]);
                format!("timeout({}ms)", self.millis(e, id, "msec")?)
            }
            _ => return None,
        })
    }

    /// `parallel(success = S, failure = F)`, each threshold only if written.
    fn parallel(&mut self, e: X<'_, '_>, id: &str, n: usize) -> Option<String> {
        self.only_attributes(e, id, &["success_count", "failure_count"]);
        let mut params = Vec::new();
        for (attr, name) in [("success_count", "success"), ("failure_count", "failure")] {
            if let Some(v) = self.int(e, id, attr)? {
                self.threshold(e, attr, v, n)?;
                params.push(format!("{name} = {v}"));
            }
        }
        Some(with_params("parallel", &params))
    }

    /// `repeat(N)` or `retry(N)`, `-1` being `forever`; the count is required.
    fn count(&mut self, e: X<'_, '_>, id: &str, b: Builtin) -> Option<String> {
        let (attr, kw) = if b == Builtin::Repeat {
            ("num_cycles", "repeat")
        } else {
            ("num_attempts", "retry")
        };
        self.only_attributes(e, id, &[attr]);
        match self.int(e, id, attr)? {
            Some(-1) => Some(format!("{kw}(forever)")),
            Some(v) if v >= 0 => Some(format!("{kw}({v})")),
            Some(v) => {
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"`: expected a count, or -1 for forever"),
                );
                None
            }
            None => {
                self.error(
                    self.at(e),
                    format!("`{id}` needs `{attr}`, a count or -1 for forever"),
                );
                None
            }
        }
    }

    /// `run_once`, with `then_skip` only if written.
    fn run_once(&mut self, e: X<'_, '_>, id: &str) -> Option<String> {
        self.only_attributes(e, id, &["then_skip"]);
        match e.attribute("then_skip").map(str::trim) {
            None => Some("run_once".to_owned()),
            Some(v) => match parse_bool(v) {
                Some(b) => Some(format!("run_once(then_skip = {b})")),
                None => {
                    self.error(
                        self.attr_at(e, "then_skip"),
                        format!("`then_skip=\"{v}\"`: expected `true` or `false`"),
                    );
                    None
                }
            },
        }
    }

    fn children(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        b: Builtin,
        kids: &[X<'_, '_>],
        depth: usize,
    ) -> Option<Vec<Node>> {
        let n = kids.len();
        let pos = self.at(e);
        let wrong = match b {
            Builtin::Decorator(_)
            | Builtin::Repeat
            | Builtin::Retry
            | Builtin::RunOnce
            | Builtin::Delay
            | Builtin::Timeout => (n != 1)
                .then(|| format!("`{id}` is a decorator and takes exactly one child, found {n}")),
            Builtin::Conditional(_) => (!(2..=3).contains(&n)).then(|| {
                let roles = if id == "IfThenElse" {
                    "condition, then, else"
                } else {
                    "condition, do, else"
                };
                format!("`{id}` takes 2 or 3 children ({roles}), found {n}")
            }),
            Builtin::Parallel | Builtin::ParallelAll if n > 128 => Some(format!(
                "`{id}` has {n} children; the DSL's parallel nodes take at most 128"
            )),
            _ => (n == 0).then(|| format!("`{id}` needs at least one child")),
        };
        if let Some(message) = wrong {
            // At the first child too many, or at the node when there are too few.
            let allowed = match b {
                Builtin::Conditional(_) => 3,
                Builtin::Control(_) | Builtin::Parallel | Builtin::ParallelAll => usize::MAX,
                _ => 1,
            };
            let at = kids.get(allowed).map_or(pos, |k| self.at(*k));
            self.error(at, message);
            return None;
        }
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
        let before = self.errors.len();
        let children: Vec<Node> = kids
            .iter()
            .filter_map(|k| self.node(*k, depth + 1))
            .collect();
        (self.errors.len() == before).then_some(Kind::Switch {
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
            None => {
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

    /// An optional integer parameter; `Err` (as `None`) after an error.
    pub(super) fn int(&mut self, e: X<'_, '_>, id: &str, attr: &str) -> Option<Option<i64>> {
        let Some(v) = e.attribute(attr) else {
            return Some(None);
        };
        match v.trim().parse::<i64>() {
            Ok(i) => Some(Some(i)),
            Err(_) => {
                let why = if v.trim().starts_with('{') {
                    "reads the blackboard; the DSL takes a literal"
                } else {
                    "is not an integer"
                };
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"` of `{id}` {why}"),
                );
                None
            }
        }
    }

    fn millis(&mut self, e: X<'_, '_>, id: &str, attr: &str) -> Option<u64> {
        match self.int(e, id, attr)? {
            Some(v) if v >= 0 => Some(v as u64),
            Some(v) => {
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"` of `{id}` must not be negative"),
                );
                None
            }
            None => {
                self.error(
                    self.at(e),
                    format!("`{id}` needs `{attr}`, in milliseconds"),
                );
                None
            }
        }
    }

    /// PAR-1: a threshold counts back from the children when negative and
    /// cannot exceed their number; `Parallel`'s cannot be 0, which the DSL
    /// refuses (semantics section 10).
    fn threshold(&mut self, e: X<'_, '_>, attr: &str, v: i64, n: usize) -> Option<()> {
        let n_i = n as i64;
        let resolved = if v < 0 { n_i + v + 1 } else { v };
        if resolved == 0 && attr != "max_failures" {
            let instead = if attr == "success_count" { "1" } else { "-1" };
            self.error(
                self.attr_at(e, attr),
                format!("`{attr}=\"{v}\"` is 0, which makes BT.CPP's Parallel decide after its first child whatever it returned; the DSL refuses it: write {instead}"),
            );
            return None;
        }
        if (0..=n_i).contains(&resolved) {
            return Some(());
        }
        self.error(
            self.attr_at(e, attr),
            format!(
                "`{attr}=\"{v}\"` does not fit {n} children; use a value from -{} to {n}",
                n + 1
            ),
        );
        None
    }
}

fn with_params(kw: &str, params: &[String]) -> String {
    if params.is_empty() {
        kw.to_owned()
    } else {
        format!("{kw}({})", params.join(", "))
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
