//! What only a compiler can know: the results each node can return, and
//! the mistakes they show. A leaf's results come from what the DSL says of
//! it (a condition succeeds or fails; an action or task may do anything),
//! so a lint fires only where the tree is wrong whatever the Rust does.

use bt_grammar::{Builtin, Control, Count, Decorator, HookKind, Node, NodeKind, Span, Tree};

/// A set of statuses, one bit each.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Results(u8);

impl Results {
    const S: Results = Results(1);
    const F: Results = Results(2);
    const R: Results = Results(4);
    const K: Results = Results(8);
    const NONE: Results = Results(0);
    const ALL: Results = Results(15);

    fn has(self, other: Results) -> bool {
        self.0 & other.0 != 0
    }

    fn or(self, other: Results) -> Results {
        Results(self.0 | other.0)
    }

    fn without(self, other: Results) -> Results {
        Results(self.0 & !other.0)
    }

    /// What this set and `other` have in common.
    fn and(self, other: Results) -> Results {
        Results(self.0 & other.0)
    }
}

/// One lint's finding.
pub struct Finding {
    /// The lint.
    pub lint: &'static bt_grammar::Lint,
    /// The node it is about: its keyword.
    pub span: Span,
    /// What is wrong, and what to do.
    pub message: String,
}

/// Every finding of `tree`, those its `#[allow(..)]`s silence left out.
pub fn check(tree: &Tree, also: &[String]) -> Vec<Finding> {
    let mut out = Vec::new();
    let mut allowed: Vec<&str> = tree.allows.iter().map(|a| a.name.as_str()).collect();
    allowed.extend(also.iter().map(String::as_str));
    if let Some(root) = &tree.root {
        results(root, &allowed, &mut out);
    }
    out
}

fn find(out: &mut Vec<Finding>, allowed: &[&str], name: &str, span: Span, message: String) {
    if allowed.contains(&name) {
        return;
    }
    if let Some(lint) = bt_grammar::lint(name) {
        out.push(Finding {
            lint,
            span,
            message,
        });
    }
}

/// What `node` can return, its children checked on the way.
fn results(node: &Node, allowed: &[&str], out: &mut Vec<Finding>) -> Results {
    let mut allowed = allowed.to_vec();
    allowed.extend(node.allows.iter().map(|a| a.name.as_str()));
    let allowed = allowed.as_slice();
    let kids: Vec<Results> = node
        .child_nodes()
        .iter()
        .map(|c| results(c, allowed, out))
        .collect();
    let own = kind_results(node, &kids, allowed, out);
    let guarded = node.hooks.iter().fold(own, |r, h| match h.kind {
        HookKind::FailureIf => r.or(Results::F),
        HookKind::SuccessIf => r.or(Results::S),
        HookKind::SkipIf | HookKind::While => r.or(Results::K),
        _ => r,
    });
    if let Some(h) = node.hooks.iter().find(|h| h.kind == HookKind::OnHalted)
        && !own.has(Results::R)
    {
        find(
            out,
            allowed,
            "inert_halt",
            h.span,
            format!(
                "this `#[on_halted]` never runs: its `{}` can never be running, so nothing ever halts it",
                node.keyword_text()
            ),
        );
    }
    guarded
}

/// What the node's kind returns, given what its children can.
fn kind_results(
    node: &Node,
    kids: &[Results],
    allowed: &[&str],
    out: &mut Vec<Finding>,
) -> Results {
    use Results as X;
    let children = node.child_nodes();
    match &node.kind {
        NodeKind::Condition(_) => X::S.or(X::F),
        NodeKind::Action(_) | NodeKind::Task(_) => X::S.or(X::F).or(X::R),
        NodeKind::CustomControl(..) | NodeKind::CustomDecorator(..) | NodeKind::Subtree { .. } => {
            X::ALL
        }
        NodeKind::Builtin(Builtin::AlwaysSuccess) | NodeKind::Builtin(Builtin::Sleep(0)) => X::S,
        NodeKind::Builtin(Builtin::AlwaysFailure) => X::F,
        NodeKind::Builtin(Builtin::Sleep(_)) => X::S.or(X::R),
        NodeKind::Switch { .. } => kids.iter().fold(X::NONE, |a, k| a.or(*k)),
        NodeKind::Control(c, _) => match c {
            Control::Sequence | Control::SequenceWithMemory | Control::ReactiveSequence => {
                chain(node, &children, kids, X::S, allowed, out)
            }
            Control::Fallback | Control::ReactiveFallback => {
                chain(node, &children, kids, X::F, allowed, out)
            }
            Control::Parallel {
                success, failure, ..
            } => thresholds(node, kids, *success, *failure, allowed, out),
            Control::ParallelAll { .. } => {
                let any = kids.iter().fold(X::NONE, |a, k| a.or(*k));
                X::S.or(X::F).or(any.and(Results::R))
            }
            Control::IfThenElse | Control::WhileDoElse => {
                let cond = kids[0];
                let mut r = cond.without(X::S).without(X::F);
                if cond.has(X::S) {
                    r = r.or(kids[1]);
                }
                match kids.get(2) {
                    Some(e) if cond.has(X::F) => r = r.or(*e),
                    None if cond.has(X::F) => r = r.or(X::F),
                    _ => {}
                }
                if *c == Control::WhileDoElse {
                    r = r.or(X::R);
                }
                r
            }
        },
        NodeKind::Decorator(d, _) => decorator(node, *d, kids[0], allowed, out),
    }
}

/// A sequence (`go` = S) or fallback (`go` = F): each child reached only if
/// every child before it can let the node go on.
fn chain(
    node: &Node,
    children: &[&Node],
    kids: &[Results],
    go: Results,
    allowed: &[&str],
    out: &mut Vec<Finding>,
) -> Results {
    use Results as X;
    let mut r = X::NONE;
    for (i, k) in kids.iter().enumerate() {
        r = r.or(k.without(go).without(X::K));
        if !k.has(go) && !k.has(X::K) {
            if let Some(next) = children.get(i + 1) {
                let what = if go == X::S { "fails" } else { "succeeds" };
                find(
                    out,
                    allowed,
                    "unreachable_child",
                    next.keyword,
                    format!(
                        "this child is never ticked: the `{}` before it always {what} or runs, which ends the `{}` there",
                        children[i].keyword_text(),
                        node.keyword_text()
                    ),
                );
            }
            return r;
        }
    }
    let r = r.or(go);
    if kids.iter().all(|k| k.has(X::K)) {
        r.or(X::K)
    } else {
        r
    }
}

/// `parallel(success = S, failure = F)`: a threshold more children than
/// can ever reach it never decides.
fn thresholds(
    node: &Node,
    kids: &[Results],
    success: usize,
    failure: usize,
    allowed: &[&str],
    out: &mut Vec<Finding>,
) -> Results {
    use Results as X;
    let can = |x: Results| kids.iter().filter(|k| k.has(x)).count();
    let (succeed, fail) = (can(X::S), can(X::F));
    let mut r = kids.iter().fold(X::NONE, |a, k| a.or(k.and(Results::R)));
    for (name, threshold, count, outcome) in [
        ("success", success, succeed, "succeed"),
        ("failure", failure, fail, "fail"),
    ] {
        if threshold > count {
            find(
                out,
                allowed,
                "unmeetable_threshold",
                node.keyword,
                format!(
                    "this `parallel` can never {outcome}: its {name} threshold is {threshold}, but only {count} of its children can {outcome}"
                ),
            );
        } else {
            r = r.or(if name == "success" { X::S } else { X::F });
        }
    }
    if kids.iter().all(|k| k.has(X::K)) {
        r = r.or(X::K);
    }
    r
}

fn decorator(
    node: &Node,
    d: Decorator,
    child: Results,
    allowed: &[&str],
    out: &mut Vec<Finding>,
) -> Results {
    use Results as X;
    let swap = |r: Results| {
        let mut o = r.without(X::S).without(X::F);
        if r.has(X::S) {
            o = o.or(X::F);
        }
        if r.has(X::F) {
            o = o.or(X::S);
        }
        o
    };
    let force = |r: Results, to: Results| {
        let o = r.without(X::S).without(X::F);
        if r.has(X::S) || r.has(X::F) {
            o.or(to)
        } else {
            o
        }
    };
    let never_runs = !child.has(X::R);
    match d {
        Decorator::Inverter => swap(child),
        Decorator::ForceSuccess => force(child, X::S),
        Decorator::ForceFailure => force(child, X::F),
        Decorator::Repeat(Count::Forever) | Decorator::Retry(Count::Forever) => {
            let (again, word, ends) = if matches!(d, Decorator::Repeat(_)) {
                (X::S, "succeeds", "fails")
            } else {
                (X::F, "fails", "succeeds")
            };
            if never_runs && child.has(again) {
                find(
                    out,
                    allowed,
                    "never_returns",
                    node.keyword,
                    format!(
                        "`tick()` may never return: this `{}` goes round again within the tick each time its child {word}, and the child can never be running, so nothing stops the loop until it {ends}; tick the tree with `tick_exactly_once()` or give the loop a count",
                        node.keyword_text()
                    ),
                );
            }
            let stop = if again == X::S { X::F } else { X::S };
            child
                .without(again)
                .and(stop)
                .or(X::R)
                .or(child.and(Results::R))
        }
        Decorator::Repeat(_) | Decorator::Retry(_) => child.or(X::R),
        Decorator::KeepRunningUntilFailure => X::R.or(child.and(X::F)),
        Decorator::RunOnce { .. } => child.or(X::K),
        Decorator::Delay(_) => child.or(X::R),
        Decorator::Timeout(_) => {
            if never_runs {
                find(
                    out,
                    allowed,
                    "inert_halt",
                    node.keyword,
                    "this `timeout` never fires: its child can never be running, so it always finishes within the tick".to_owned(),
                );
            }
            child.or(X::F)
        }
    }
}

#[cfg(test)]
mod tests {
    /// The lints that fire on `text`'s first tree, by name.
    fn lints(text: &str) -> Vec<&'static str> {
        let parsed = bt_grammar::parse(text);
        assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
        super::check(&parsed.file.trees[0], &[])
            .iter()
            .map(|f| f.lint.name)
            .collect()
    }

    #[test]
    fn good_trees_are_quiet() {
        // Actions may do anything: nothing after them is unreachable.
        assert!(lints("tree T(c: C) { fallback { action(c.a()) action(c.b()) } }").is_empty());
        assert!(
            lints("tree T(c: C) { sequence { condition(c.ok) always_success action(c.a()) } }")
                .is_empty()
        );
        assert!(lints("tree T(c: C) { repeat(forever) { action(c.step()) } }").is_empty());
        assert!(lints("tree T(c: C) { #[on_halted(c.stop())] action(c.walk()) }").is_empty());
        assert!(lints("tree T(c: C) { parallel(success = 2, failure = 1) { condition(c.a) action(c.b()) } }").is_empty());
        // A guard that can fail the node lets the sequence go on past it.
        assert!(
            lints("tree T(c: C) { fallback { #[failure_if(c.x)] always_success action(c.a()) } }")
                .is_empty()
        );
    }

    #[test]
    fn each_lint_finds_its_mistake() {
        assert_eq!(
            lints("tree T(c: C) { fallback { inverter { always_failure } action(c.a()) } }"),
            ["unreachable_child"]
        );
        assert_eq!(
            lints("tree T(c: C) { sequence { force_failure { action(c.a()) } condition(c.b) } }"),
            ["unreachable_child"]
        );
        assert_eq!(
            lints("tree T(c: C) { retry(forever) { condition(c.ok) } }"),
            ["never_returns"]
        );
        assert_eq!(
            lints("tree T(c: C) { timeout(1s) { condition(c.ok) } }"),
            ["inert_halt"]
        );
        assert_eq!(
            lints("tree T(c: C) { #[on_halted(c.x())] always_success }"),
            ["inert_halt"]
        );
        assert_eq!(
            lints(
                "tree T(c: C) { parallel(success = 1, failure = 1) { always_success always_success } }"
            ),
            ["unmeetable_threshold"]
        );
    }

    #[test]
    fn allow_silences_on_the_node_its_children_and_the_tree() {
        assert!(lints("tree T(c: C) { #[allow(unreachable_child)] fallback { always_success action(c.a()) } }").is_empty());
        assert!(
            lints(
                "#[allow(inert_halt)] tree T(c: C) { sequence { timeout(1s) { condition(c.ok) } } }"
            )
            .is_empty()
        );
        // An allow elsewhere silences nothing here.
        assert_eq!(
            lints(
                "tree T(c: C) { sequence { #[allow(inert_halt)] action(c.a()) timeout(1s) { condition(c.ok) } } }"
            ),
            ["inert_halt"]
        );
    }
}
