//! What only a compiler can know: the results each node can return, and
//! the mistakes they show. The analysis itself is `bt_nodes::analysis`,
//! `const fn`s that run twice here, over what the DSL text says of the
//! leaves (an action returns at least success, at most anything), and a
//! third time in rustc, over the types the actions really return.
//!
//! A finding both bounds agree on is *known*: it is a warning (or error)
//! now, and `btc check` prints it. A finding the bounds disagree on depends
//! on the leaves' types: it becomes a *site*, a warning the generated code
//! raises only when the constant analysis finds it.

use bt_grammar::{Builtin, Control, Count, Decorator, HookKind, Lint, Node, NodeKind, Span, Tree};
use bt_nodes::analysis::{self as a, Analysis, StatusSet};

/// A known finding.
pub struct Finding {
    /// The lint.
    pub lint: &'static Lint,
    /// The node it is about: its keyword.
    pub span: Span,
    /// What is wrong, and what to do.
    pub message: String,
}

/// A finding that depends on the actions' types.
pub struct Site {
    /// The lint.
    pub lint: &'static Lint,
    /// The node (pre-order) whose findings hold `bit`.
    pub node: usize,
    /// The `bt_nodes::analysis` finding.
    pub bit: u8,
    /// Where the warning points.
    pub span: Span,
}

/// What the lints found in one tree.
pub struct Report {
    /// Findings whatever the leaves' types.
    pub known: Vec<Finding>,
    /// Findings that depend on them.
    pub sites: Vec<Site>,
    /// The tree's shape, for the constant analysis.
    pub shape: Vec<u8>,
    /// The node of each action the shape asks the type of, in pre-order:
    /// those some site depends on. The others are "anything" in the shape,
    /// which changes no site's finding and spares rustc evaluating them.
    pub actions: Vec<usize>,
}

/// One node, flattened in pre-order.
struct Flat<'t> {
    node: &'t Node,
    parent: Option<usize>,
    kids: Vec<usize>,
    allowed: Vec<&'t str>,
}

fn flatten<'t>(
    node: &'t Node,
    parent: Option<usize>,
    allowed: &[&'t str],
    out: &mut Vec<Flat<'t>>,
) {
    let id = out.len();
    let mut allowed = allowed.to_vec();
    allowed.extend(node.allows.iter().map(|a| a.name.as_str()));
    out.push(Flat {
        node,
        parent,
        kids: Vec::new(),
        allowed: allowed.clone(),
    });
    for child in node.child_nodes() {
        let kid = out.len();
        out[id].kids.push(kid);
        flatten(child, Some(id), &allowed, out);
    }
}

/// The lints' findings in `tree`, known and typed; `also` are lints allowed
/// in all of it.
pub fn report(tree: &Tree, also: &[String]) -> Report {
    let mut flat = Vec::new();
    let mut allowed: Vec<&str> = tree.allows.iter().map(|a| a.name.as_str()).collect();
    allowed.extend(also.iter().map(String::as_str));
    if let Some(root) = &tree.root {
        flatten(root, None, &allowed, &mut flat);
    }
    let (mut shape, mut actions) = (Vec::new(), Vec::new());
    for (i, f) in flat.iter().enumerate() {
        if matches!(f.node.kind, NodeKind::Action(_)) {
            actions.push(i);
        }
        shape.extend(record(
            f.node,
            f.kids.len(),
            actions.len().saturating_sub(1),
        ));
    }
    let lo = Bound::of(&shape, &vec![StatusSet::SUCCESS.0; actions.len()]);
    let hi = Bound::of(&shape, &vec![StatusSet::ANY.0; actions.len()]);
    let lints = Lints {
        flat: &flat,
        lo: &lo,
        hi: &hi,
    };
    let (known, sites) = lints.findings();
    let typed = lints.typed(&sites, &actions);
    // The shape again, naming only the actions some site needs.
    let (mut shape, mut needed) = (Vec::new(), Vec::new());
    for (i, f) in flat.iter().enumerate() {
        let record = match f.node.kind {
            NodeKind::Action(_) if !typed.contains(&i) => {
                let any = u16::from(StatusSet::ANY.0);
                a::record(a::KNOWN, hook_flags(f.node), f.kids.len() as u16, any, 0)
            }
            NodeKind::Action(_) => {
                needed.push(i);
                record(f.node, f.kids.len(), needed.len() - 1)
            }
            _ => record(f.node, f.kids.len(), 0),
        };
        shape.extend(record);
    }
    Report {
        known,
        sites,
        shape,
        actions: needed,
    }
}

/// For each node of `tree` in pre-order, whether it can never return
/// running, whatever its leaves' types: code generation gives such a node
/// no state (one after a child that always ends its parent is never ticked).
pub fn never_running(tree: &Tree) -> Vec<bool> {
    let report = report(tree, &[]);
    let hi = Bound::of(&report.shape, &vec![StatusSet::ANY.0; report.actions.len()]);
    hi.results.iter().map(|r| r & R == 0).collect()
}

/// The flags its hooks give a node: the statuses its guards add, and
/// whether it has an `#[on_halted]`.
fn hook_flags(node: &Node) -> u8 {
    let guards = node.hooks.iter().fold(0, |g, h| {
        g | match h.kind {
            HookKind::FailureIf => StatusSet::FAILURE.0,
            HookKind::SuccessIf => StatusSet::SUCCESS.0,
            HookKind::SkipIf | HookKind::While => StatusSet::SKIPPED.0,
            _ => 0,
        }
    });
    let halted = node.hooks.iter().any(|h| h.kind == HookKind::OnHalted);
    guards | if halted { a::ON_HALTED } else { 0 }
}

/// One node's record in the shape.
fn record(node: &Node, kids: usize, action: usize) -> [u8; a::RECORD] {
    let flags = hook_flags(node);
    let word = |n: usize| u16::try_from(n).unwrap_or(u16::MAX);
    let kids = word(kids);
    let op = |op: u8| a::record(op, flags, kids, 0, 0);
    let known = |set: StatusSet| a::record(a::KNOWN, flags, kids, u16::from(set.0), 0);
    match &node.kind {
        NodeKind::Condition(_) => known(StatusSet::DONE),
        NodeKind::Action(_) => a::record(a::ACTION, flags, kids, word(action), 0),
        NodeKind::Task(_)
        | NodeKind::CustomControl(..)
        | NodeKind::CustomDecorator(..)
        | NodeKind::Subtree { .. } => known(StatusSet::ANY),
        NodeKind::Builtin(Builtin::AlwaysSuccess | Builtin::Sleep(0)) => known(StatusSet::SUCCESS),
        NodeKind::Builtin(Builtin::AlwaysFailure) => known(StatusSet::FAILURE),
        NodeKind::Builtin(Builtin::Sleep(_)) => known(StatusSet::SUCCESS.or(StatusSet::RUNNING)),
        NodeKind::Switch { .. } => op(a::SWITCH),
        NodeKind::Control(c, _) => match *c {
            Control::Sequence => op(a::CHAIN_SUCCESS),
            // It yields after a child that succeeds at once, where one follows.
            Control::SequenceWithMemory if kids > 1 => {
                a::record(a::CHAIN_SUCCESS, flags | a::YIELDS, kids, 0, 0)
            }
            Control::SequenceWithMemory => op(a::CHAIN_SUCCESS),
            Control::ReactiveSequence => {
                a::record(a::CHAIN_SUCCESS, flags | a::REACTIVE, kids, 0, 0)
            }
            Control::Fallback | Control::ReactiveFallback => op(a::CHAIN_FAILURE),
            Control::Parallel {
                success,
                failure,
                success_relative,
            } => {
                let relative = if success_relative { a::RELATIVE } else { 0 };
                a::record(
                    a::PARALLEL,
                    flags | relative,
                    kids,
                    word(success),
                    word(failure),
                )
            }
            Control::ParallelAll { .. } => op(a::PARALLEL_ALL),
            Control::IfThenElse => op(a::IF_THEN_ELSE),
            Control::WhileDoElse => op(a::WHILE_DO_ELSE),
        },
        NodeKind::Decorator(d, _) => op(match d {
            Decorator::Inverter => a::INVERTER,
            Decorator::ForceSuccess => a::FORCE_SUCCESS,
            Decorator::ForceFailure => a::FORCE_FAILURE,
            Decorator::Repeat(Count::Forever) => a::REPEAT_FOREVER,
            Decorator::Retry(Count::Forever) => a::RETRY_FOREVER,
            Decorator::Repeat(_) | Decorator::Retry(_) => a::LOOP,
            Decorator::KeepRunningUntilFailure => a::KEEP_RUNNING,
            Decorator::RunOnce { .. } => a::RUN_ONCE,
            Decorator::Delay(_) => a::DELAY,
            Decorator::Timeout(_) => a::TIMEOUT,
        }),
    }
}

/// The analysis with every action at one bound.
struct Bound {
    results: Vec<u8>,
    findings: Vec<u8>,
}

impl Bound {
    fn of(shape: &[u8], actions: &[u8]) -> Bound {
        let n = shape.len() / a::RECORD;
        let (mut results, mut findings, mut sizes) = (vec![0; n], vec![0; n], vec![0; n]);
        Analysis {
            shape,
            actions,
            results: &mut results,
            findings: &mut findings,
            sizes: &mut sizes,
        }
        .run();
        Bound { results, findings }
    }
}

const S: u8 = StatusSet::SUCCESS.0;
const F: u8 = StatusSet::FAILURE.0;
const R: u8 = StatusSet::RUNNING.0;
const K: u8 = StatusSet::SKIPPED.0;

/// The findings' bits, the lint each belongs to.
const BITS: [(u8, &str); 7] = [
    (a::UNREACHABLE, "unreachable_child"),
    (a::NEVER_RETURNS, "never_returns"),
    (a::INERT_TIMEOUT, "inert_halt"),
    (a::INERT_HOOK, "inert_halt"),
    (a::UNMEETABLE_SUCCESS, "unmeetable_threshold"),
    (a::UNMEETABLE_FAILURE, "unmeetable_threshold"),
    (a::REACTIVE_RUNNING, "reactive_running"),
];

struct Lints<'a, 't> {
    flat: &'a [Flat<'t>],
    lo: &'a Bound,
    hi: &'a Bound,
}

impl Lints<'_, '_> {
    fn findings(&self) -> (Vec<Finding>, Vec<Site>) {
        let (mut known, mut sites) = (Vec::new(), Vec::new());
        for (i, f) in self.flat.iter().enumerate() {
            for (bit, name) in BITS {
                let Some(lint) = bt_grammar::lint(name).filter(|_| !f.allowed.contains(&name))
                else {
                    continue;
                };
                let span = self.span(i, bit);
                if self.lo.findings[i] & self.hi.findings[i] & bit != 0 {
                    let message = self.message(i, bit);
                    known.push(Finding {
                        lint,
                        span,
                        message,
                    });
                } else if self.possible(i, bit) {
                    sites.push(Site {
                        lint,
                        node: i,
                        bit,
                        span,
                    });
                }
            }
        }
        (known, sites)
    }

    /// Which of `actions` some site depends on: those in the subtree whose
    /// results decide it (a child's parent, for `unreachable_child`).
    fn typed(&self, sites: &[Site], actions: &[usize]) -> Vec<usize> {
        let mut end: Vec<usize> = (1..=self.flat.len()).collect();
        for i in (0..self.flat.len()).rev() {
            if let Some(&last) = self.flat[i].kids.last() {
                end[i] = end[last];
            }
        }
        let roots: Vec<usize> = sites
            .iter()
            .map(|s| match (s.bit, self.flat[s.node].parent) {
                (a::UNREACHABLE, Some(p)) => p,
                _ => s.node,
            })
            .collect();
        actions
            .iter()
            .copied()
            .filter(|&n| roots.iter().any(|&r| (r..end[r]).contains(&n)))
            .collect()
    }

    /// Where the warning about `bit` at node `i` points.
    fn span(&self, i: usize, bit: u8) -> Span {
        let node = self.flat[i].node;
        match node.hooks.iter().find(|h| h.kind == HookKind::OnHalted) {
            Some(h) if bit == a::INERT_HOOK => h.span,
            _ => node.keyword,
        }
    }

    /// Whether some types of the actions make node `i` have finding `bit`.
    fn possible(&self, i: usize, bit: u8) -> bool {
        let (lo, hi) = (&self.lo, &self.hi);
        match bit {
            // Lacking a status is likeliest with the fewest: the lower bound.
            a::INERT_TIMEOUT | a::INERT_HOOK | a::UNMEETABLE_SUCCESS | a::UNMEETABLE_FAILURE => {
                lo.findings[i] & bit != 0
            }
            a::REACTIVE_RUNNING => hi.findings[i] & bit != 0,
            a::NEVER_RETURNS => {
                let (Some(&kid), NodeKind::Decorator(d, _)) =
                    (self.flat[i].kids.first(), &self.flat[i].node.kind)
                else {
                    return false;
                };
                let again = match d {
                    Decorator::Repeat(Count::Forever) => S,
                    Decorator::Retry(Count::Forever) => F,
                    _ => return false,
                };
                lo.results[kid] & R == 0 && hi.results[kid] & again != 0
            }
            a::UNREACHABLE => self.stoppers(i).is_some_and(|(first, last)| {
                // The child after each child that may be the first to stop.
                let at = self.siblings(i).iter().position(|&k| k == i).unwrap_or(0);
                at > first && at <= last + 1
            }),
            _ => false,
        }
    }

    /// Node `i`'s parent's children.
    fn siblings(&self, i: usize) -> &[usize] {
        self.flat[i]
            .parent
            .map_or(&[], |p| self.flat[p].kids.as_slice())
    }

    /// For a child of a sequence or fallback: the positions of the first
    /// child that stops it at the lower and at the upper bound.
    fn stoppers(&self, i: usize) -> Option<(usize, usize)> {
        let parent = self.flat[self.flat[i].parent?].node;
        let go = match parent.kind {
            NodeKind::Control(
                Control::Sequence | Control::SequenceWithMemory | Control::ReactiveSequence,
                _,
            ) => S,
            NodeKind::Control(Control::Fallback | Control::ReactiveFallback, _) => F,
            _ => return None,
        };
        let kids = self.siblings(i);
        let first = |b: &Bound| kids.iter().position(|&k| b.results[k] & (go | K) == 0);
        Some((first(self.lo)?, first(self.hi).unwrap_or(kids.len())))
    }

    /// The message of a known finding.
    fn message(&self, i: usize, bit: u8) -> String {
        let f = &self.flat[i];
        let kind = f.node.keyword_text();
        // A known threshold finding holds at the upper bound, a known
        // reactive one at the lower.
        let count = |b: &Bound, x: u8| f.kids.iter().filter(|&&k| b.results[k] & x != 0).count();
        match bit {
            a::UNREACHABLE => {
                let kids = self.siblings(i);
                let at = kids.iter().position(|&k| k == i).unwrap_or(1);
                let before = self.flat[kids[at.saturating_sub(1)]].node.keyword_text();
                let parent = f.parent.map_or("", |p| self.flat[p].node.keyword_text());
                let what = match self.flat[f.parent.unwrap_or(0)].node.kind {
                    NodeKind::Control(Control::Fallback | Control::ReactiveFallback, _) => "succeeds",
                    _ => "fails",
                };
                format!(
                    "this child is never ticked: the `{before}` before it always {what} or runs, which ends the `{parent}` there"
                )
            }
            a::NEVER_RETURNS => {
                let (word, ends) = match f.node.kind {
                    NodeKind::Decorator(Decorator::Repeat(_), _) => ("succeeds", "fails"),
                    _ => ("fails", "succeeds"),
                };
                format!(
                    "`tick()` may never return: this `{kind}` goes round again within the tick each time its child {word}, and the child can never be running, so nothing stops the loop until it {ends}; tick the tree with `tick_exactly_once()` or give the loop a count"
                )
            }
            a::INERT_TIMEOUT => "this `timeout` never fires: its child can never be running, so it always finishes within the tick".to_owned(),
            a::INERT_HOOK => format!(
                "this `#[on_halted]` never runs: its `{kind}` can never be running, so nothing ever halts it"
            ),
            a::UNMEETABLE_SUCCESS | a::UNMEETABLE_FAILURE => {
                let (name, outcome, x) = if bit == a::UNMEETABLE_SUCCESS {
                    ("success", "succeed", S)
                } else {
                    ("failure", "fail", F)
                };
                let threshold = match f.node.kind {
                    NodeKind::Control(Control::Parallel { success, failure, .. }, _) => {
                        if x == S { success } else { failure }
                    }
                    _ => 0,
                };
                format!(
                    "this `parallel` can never {outcome}: its {name} threshold is {threshold}, but only {} of its children can {outcome}",
                    count(self.hi, x)
                )
            }
            _ => format!(
                "{} children of this `{kind}` can be running: each tick starts again from its first child, so a running child is halted only after an earlier one has returned running in its place (semantics RSEQ-2); keep one child that runs, or use `sequence`",
                count(self.lo, R)
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    /// The lints that fire on `text`'s first tree, by name.
    fn lints(text: &str) -> Vec<&'static str> {
        let parsed = bt_grammar::parse(text);
        assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
        super::report(&parsed.file.trees[0], &[])
            .known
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
            lints("tree T(c: C) { sequence { force_failure { condition(c.a) } condition(c.b) } }"),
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

    /// The sites of `text`'s first tree: findings that depend on the
    /// actions' types, as (lint, node).
    fn sites(text: &str) -> Vec<(&'static str, usize)> {
        let parsed = bt_grammar::parse(text);
        assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
        super::report(&parsed.file.trees[0], &[])
            .sites
            .iter()
            .map(|s| (s.lint.name, s.node))
            .collect()
    }

    #[test]
    fn findings_that_hang_on_the_actions_types_are_sites() {
        // `()` would end the fallback at the first action; `bool` would not.
        assert_eq!(
            sites("tree T(c: C) { fallback { action(c.a()) action(c.b()) } }"),
            [("unreachable_child", 2)]
        );
        // Any of the first two may be the first to end it.
        assert_eq!(
            sites("tree T(c: C) { fallback { action(c.a()) action(c.b()) action(c.c()) } }"),
            [("unreachable_child", 2), ("unreachable_child", 3)]
        );
        // No action type can end a sequence: every one may succeed.
        assert!(sites("tree T(c: C) { sequence { action(c.a()) action(c.b()) } }").is_empty());
        // A `bool` loops for ever in a retry; `()` never fails, `Status` may run.
        assert_eq!(
            sites("tree T(c: C) { retry(forever) { action(c.a()) } }"),
            [("never_returns", 0)]
        );
        assert_eq!(
            sites("tree T(c: C) { #[on_halted(c.x())] action(c.a()) }"),
            [("inert_halt", 0)]
        );
        assert_eq!(
            sites(
                "tree T(c: C) { reactive_sequence { condition(c.ok) action(c.a()) action(c.b()) } }"
            ),
            [("reactive_running", 0)]
        );
        // Two tasks can run whatever their types: that is known, not a site.
        assert!(sites("tree T(c: C) { reactive_sequence { task(c.a()) task(c.b()) } }").is_empty());
        assert_eq!(
            lints("tree T(c: C) { reactive_sequence { task(c.a()) task(c.b()) } }"),
            ["reactive_running"]
        );
        // What a condition returns is known: no site.
        assert!(sites("tree T(c: C) { fallback { condition(c.a) action(c.b()) } }").is_empty());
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
