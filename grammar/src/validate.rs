//! Gives raw nodes their meaning and checks every rule the grammar leaves
//! open. Each check is a small function; each error names what was expected.

use crate::parser::Value;
use crate::parser::{Args, Form, RawHook, RawNode, RawTree};
use crate::{
    Arm, Builtin, Control, Count, Decorator, Error, File, Fragment, Hook, HookKind, Node, NodeKind,
    Span, Tree,
};
use std::collections::HashMap;

/// Turns raw trees into the checked AST, collecting every error.
pub(crate) fn validate(raw: Vec<RawTree>, errors: &mut Vec<Error>) -> File {
    let mut trees: Vec<Tree> = raw.into_iter().map(|t| validate_tree(t, errors)).collect();
    check_unique_names(&trees, errors);
    // The trees of a cycle keep only their headers: emitting them would make
    // rustc report their infinite size too.
    for i in check_subtree_cycles(&trees, errors) {
        trees[i].root = None;
    }
    File { trees }
}

/// The most nodes one tree may have: the generated code is one function per
/// tree, and rustc's time grows with it.
pub const MAX_NODES: usize = 16_384;

fn validate_tree(raw: RawTree, errors: &mut Vec<Error>) -> Tree {
    let before = errors.len();
    check_binding(&raw, errors);
    let count = count_nodes(&raw.body);
    if count > MAX_NODES {
        errors.push(
            Error::new(
                raw.name.span,
                format!(
                    "tree `{}` has {count} nodes, more than the {MAX_NODES} a tree may have",
                    raw.name.text
                ),
            )
            .with_help("split it into trees that call each other with `subtree(Name)`"),
        );
        return Tree {
            docs: raw.docs,
            vis: raw.vis,
            name: raw.name,
            binding: raw.binding,
            context: raw.context,
            root: None,
            span: raw.span,
        };
    }
    let root = match raw.body.len() {
        1 => raw
            .body
            .into_iter()
            .next()
            .and_then(|n| validate_node(n, errors)),
        0 => {
            errors.push(
                Error::new(
                    raw.body_span,
                    format!("tree `{}` has no root node", raw.name.text),
                )
                .with_help("write one node, such as `sequence { ... }`, inside the tree's braces"),
            );
            None
        }
        _ => {
            let extra = raw.body[1].span;
            errors.push(
                Error::new(extra, format!("tree `{}` has more than one root node", raw.name.text)).with_help(
                    "a tree has exactly one root: wrap its nodes in `sequence { ... }` or `fallback { ... }`",
                ),
            );
            None
        }
    };
    Tree {
        docs: raw.docs,
        vis: raw.vis,
        name: raw.name,
        binding: raw.binding,
        context: raw.context,
        root: if errors.len() == before { root } else { None },
        span: raw.span,
    }
}

fn count_nodes(body: &[RawNode]) -> usize {
    let mut stack: Vec<&RawNode> = body.iter().collect();
    let mut count = 0;
    while let Some(n) = stack.pop() {
        count += 1;
        if let Some((children, _)) = &n.children {
            stack.extend(children);
        }
        if let Form::Switch { arms, .. } = &n.form {
            stack.extend(arms.iter().map(|(_, node)| node));
        }
    }
    count
}

/// The binding becomes a function parameter, so it must be a plain name.
fn check_binding(raw: &RawTree, errors: &mut Vec<Error>) {
    if matches!(
        raw.binding.text.as_str(),
        "self" | "Self" | "super" | "crate"
    ) {
        errors.push(Error::new(
            raw.binding.span,
            format!(
                "expected a name for the context, found the keyword `{}`",
                raw.binding.text
            ),
        ));
    }
    if raw.context.start == raw.context.end {
        errors.push(Error::new(
            raw.binding.span,
            "expected the context's type after `:`",
        ));
    }
}

fn validate_node(raw: RawNode, errors: &mut Vec<Error>) -> Option<Node> {
    let before = errors.len();
    if let Some(doc) = raw.docs.first() {
        errors.push(
            Error::new(doc.span, "doc comments are not allowed on nodes").with_help(
                "use a label, as in `\"what it does\": sequence { ... }`, or a `//` comment",
            ),
        );
    }
    let hooks = validate_hooks(&raw.hooks, errors);
    let keyword = raw.keyword.clone();
    let (label, span) = (raw.label.clone(), raw.span);
    let kind = node_kind(raw, errors);
    let kind = kind?;
    (errors.len() == before).then_some(Node {
        label,
        hooks,
        kind,
        keyword: keyword.span,
        span,
    })
}

/// The node a raw node is: its keyword names a kind of the catalogue, whose
/// entry says which parameters and how many children it takes.
fn node_kind(raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    use bt_nodes::{Family, NodeKind as K};
    let Some(kind) = K::from_keyword(&raw.keyword.text) else {
        errors.push(unknown_keyword(&raw.keyword.text, raw.keyword.span));
        return None;
    };
    let info = kind.info();
    match kind {
        K::Condition => leaf(&raw, errors).map(NodeKind::Condition),
        K::Action => leaf(&raw, errors).map(NodeKind::Action),
        K::Task => leaf(&raw, errors).map(NodeKind::Task),
        K::Subtree => subtree(&raw, errors),
        K::Switch => switch(raw, errors),
        K::AlwaysSuccess => builtin(&raw, errors, Builtin::AlwaysSuccess),
        K::AlwaysFailure => builtin(&raw, errors, Builtin::AlwaysFailure),
        K::Sleep => {
            let d = Params::of(&raw, errors, kind).duration(errors)?;
            builtin(&raw, errors, Builtin::Sleep(d))
        }
        K::Parallel | K::ParallelAll | K::IfThenElse | K::WhileDoElse => {
            control_with_params(kind, raw, errors)
        }
        _ if !info.params.is_empty() => decorator_with_params(kind, raw, errors),
        _ => {
            no_params(&raw, errors);
            match (info.family, simple_control(kind), simple_decorator(kind)) {
                (Family::Control, Some(c), _) => control_node(c, raw, errors),
                (_, _, Some(d)) => decorator_node(d, raw, errors),
                _ => None,
            }
        }
    }
}

/// The AST's control for a kind without parameters.
fn simple_control(kind: bt_nodes::NodeKind) -> Option<Control> {
    use bt_nodes::NodeKind as K;
    Some(match kind {
        K::Sequence => Control::Sequence,
        K::SequenceWithMemory => Control::SequenceWithMemory,
        K::ReactiveSequence => Control::ReactiveSequence,
        K::Fallback => Control::Fallback,
        K::ReactiveFallback => Control::ReactiveFallback,
        _ => return None,
    })
}

/// The AST's decorator for a kind without parameters.
fn simple_decorator(kind: bt_nodes::NodeKind) -> Option<Decorator> {
    use bt_nodes::NodeKind as K;
    Some(match kind {
        K::Inverter => Decorator::Inverter,
        K::ForceSuccess => Decorator::ForceSuccess,
        K::ForceFailure => Decorator::ForceFailure,
        K::KeepRunningUntilFailure => Decorator::KeepRunningUntilFailure,
        _ => return None,
    })
}

/// An unknown word where a node was expected: suggest the nearest keyword.
pub(crate) fn unknown_keyword(word: &str, span: Span) -> Error {
    let error = Error::new(span, format!("unknown node `{word}`"));
    let keywords: Vec<&str> = bt_nodes::keywords().collect();
    match suggest(word, &keywords) {
        Some(best) => error.with_help(format!("did you mean `{best}`?")),
        None => error.with_help(
            "expected a node such as `sequence`, `fallback`, `condition(...)` or `action(...)`",
        ),
    }
}

/// The candidate closest to `word`, if it is close enough to be a misspelling.
pub fn suggest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    candidates
        .iter()
        .map(|c| (strsim::jaro_winkler(word, c), *c))
        .filter(|(score, _)| *score > 0.8)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

fn validate_hooks(raw: &[RawHook], errors: &mut Vec<Error>) -> Vec<Hook> {
    let mut hooks: Vec<Hook> = Vec::new();
    for h in raw {
        let Some(hook) = validate_hook(h, errors) else {
            continue;
        };
        // One of each: two guards of one kind would need an order we would have to invent.
        if hooks.iter().any(|other| other.kind == hook.kind) {
            errors.push(Error::new(
                h.name.span,
                format!(
                    "`#[{}]` is given twice; combine the conditions in one",
                    hook.kind.name()
                ),
            ));
            continue;
        }
        hooks.push(hook);
    }
    hooks
}

fn validate_hook(raw: &RawHook, errors: &mut Vec<Error>) -> Option<Hook> {
    let Some(kind) = HookKind::ALL
        .into_iter()
        .find(|k| k.name() == raw.name.text)
    else {
        let names: Vec<&str> = HookKind::ALL.iter().map(|k| k.name()).collect();
        let word = raw.name.text.as_str();
        let e = Error::new(raw.name.span, format!("unknown attribute `#[{word}]`"));
        errors.push(match suggest(word, &names) {
            Some(best) => e.with_help(format!("did you mean `#[{best}(...)]`?")),
            None => e.with_help(format!("expected one of: {}", names.join(", "))),
        });
        return None;
    };
    match raw.expr {
        Some(expr) if expr.inner.start < expr.inner.end => Some(Hook {
            kind,
            expr,
            span: raw.span,
        }),
        _ => {
            let name = kind.name();
            errors.push(Error::new(
                raw.name.span,
                format!("`#[{name}]` needs a Rust expression, as in `#[{name}(ctx.ready)]`"),
            ));
            None
        }
    }
}

fn no_children(raw: &RawNode, errors: &mut Vec<Error>) {
    if let Some((_, span)) = &raw.children {
        errors.push(Error::new(
            *span,
            format!("`{}` is a leaf and takes no children", raw.keyword.text),
        ));
    }
}

fn leaf(raw: &RawNode, errors: &mut Vec<Error>) -> Option<Fragment> {
    no_children(raw, errors);
    match &raw.form {
        Form::Leaf(f) if f.inner.start < f.inner.end => Some(*f),
        Form::Leaf(f) => {
            errors.push(Error::new(
                f.outer,
                format!("`{}(...)` needs a Rust expression", raw.keyword.text),
            ));
            None
        }
        _ => None,
    }
}

fn builtin(raw: &RawNode, errors: &mut Vec<Error>, b: Builtin) -> Option<NodeKind> {
    no_children(raw, errors);
    if !matches!(b, Builtin::Sleep(_)) {
        no_params(raw, errors);
    }
    Some(NodeKind::Builtin(b))
}

fn subtree(raw: &RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    no_children(raw, errors);
    match &raw.form {
        Form::Subtree { tree, place } => {
            if let Some(p) = place
                && p.inner.start == p.inner.end
            {
                errors.push(Error::new(
                    tree.span,
                    "expected the place to run the subtree on after `,`",
                ));
                return None;
            }
            Some(NodeKind::Subtree {
                tree: tree.clone(),
                place: *place,
            })
        }
        _ => {
            errors.push(
                Error::new(raw.span, "expected the name of a tree, as in `subtree(Name)` or `subtree(Name, ctx.part)`")
                    .with_help("a tree defined elsewhere is named by its path: `subtree(crate::trees::Name)`"),
            );
            None
        }
    }
}

fn switch(raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let Form::Switch { expr, arms } = raw.form else {
        return None;
    };
    if expr.inner.start == expr.inner.end {
        errors.push(Error::new(
            expr.outer,
            "`switch(...)` needs the Rust expression to match on",
        ));
        return None;
    }
    if arms.is_empty() {
        errors.push(
            Error::new(raw.span, "`switch` needs at least one arm").with_help(
                "write arms as `PATTERN => NODE`, as in `Mode::Patrol => action(ctx.patrol())`",
            ),
        );
        return None;
    }
    let before = errors.len();
    let arms: Vec<Arm> = arms
        .into_iter()
        .filter_map(|(pattern, node)| validate_node(node, errors).map(|node| Arm { pattern, node }))
        .collect();
    (errors.len() == before).then_some(NodeKind::Switch { expr, arms })
}

fn no_params(raw: &RawNode, errors: &mut Vec<Error>) {
    let span = match &raw.form {
        Form::Branch(Some(Args::Params(_, s))) => *s,
        Form::Branch(Some(Args::Rust(f))) => f.outer,
        _ => return,
    };
    errors.push(Error::new(
        span,
        format!("`{}` takes no parameters", raw.keyword.text),
    ));
}

fn children_of(raw: RawNode, errors: &mut Vec<Error>) -> Option<(Vec<Node>, Span)> {
    let keyword = raw.keyword.clone();
    let Some((children, span)) = raw.children else {
        errors.push(Error::new(
            keyword.span,
            format!(
                "`{}` needs children in braces, as in `{} {{ ... }}`",
                keyword.text, keyword.text
            ),
        ));
        return None;
    };
    let before = errors.len();
    let nodes: Vec<Node> = children
        .into_iter()
        .filter_map(|c| validate_node(c, errors))
        .collect();
    (errors.len() == before).then_some((nodes, span))
}

fn control_node(c: Control, raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let keyword = raw.keyword.clone();
    let (children, span) = children_of(raw, errors)?;
    if children.is_empty() {
        errors.push(Error::new(
            span,
            format!("`{}` needs at least one child", keyword.text),
        ));
        return None;
    }
    if children.len() > usize::from(u16::MAX) {
        errors.push(Error::new(
            keyword.span,
            format!("`{}` has more than 65535 children", keyword.text),
        ));
        return None;
    }
    Some(NodeKind::Control(c, children))
}

/// `parallel`, `parallel_all`, `if_then_else`, `while_do_else`.
fn control_with_params(
    kind: bt_nodes::NodeKind,
    raw: RawNode,
    errors: &mut Vec<Error>,
) -> Option<NodeKind> {
    let word = kind.keyword();
    let keyword = raw.keyword.span;
    let params = if kind.info().params.is_empty() {
        no_params(&raw, errors);
        Params::default()
    } else {
        Params::of(&raw, errors, kind)
    };
    let NodeKind::Control(_, children) = control_node(Control::Sequence, raw, errors)? else {
        return None;
    };
    let n = children.len();
    let control = match word {
        "parallel" => {
            check_parallel_width(n, keyword, errors)?;
            let success = params.integer(errors, "success", -1)?;
            let failure = params.integer(errors, "failure", 1)?;
            Control::Parallel {
                success: parallel_threshold(
                    success,
                    n,
                    "success",
                    params.span_of("success").unwrap_or(keyword),
                    errors,
                )?,
                failure: parallel_threshold(
                    failure,
                    n,
                    "failure",
                    params.span_of("failure").unwrap_or(keyword),
                    errors,
                )?,
                success_relative: success < 0,
            }
        }
        "parallel_all" => {
            check_parallel_width(n, keyword, errors)?;
            let m = params.integer(errors, "max_failures", 1)?;
            let at = params.span_of("max_failures").unwrap_or(keyword);
            Control::ParallelAll {
                max_failures: threshold(m, n, "max_failures", at, errors)?,
            }
        }
        kw => {
            if !(2..=3).contains(&n) {
                let at = children.get(3).map_or(keyword, |c| c.span);
                let roles = if kw == "if_then_else" {
                    "condition, then, else"
                } else {
                    "condition, do, else"
                };
                errors.push(Error::new(
                    at,
                    format!("`{kw}` takes 2 or 3 children ({roles}), found {n}"),
                ));
                return None;
            }
            if kw == "if_then_else" {
                Control::IfThenElse
            } else {
                Control::WhileDoElse
            }
        }
    };
    Some(NodeKind::Control(control, children))
}

/// The state keeps one bit per child of a parallel node.
fn check_parallel_width(n: usize, keyword: Span, errors: &mut Vec<Error>) -> Option<()> {
    if n > 128 {
        errors.push(Error::new(
            keyword,
            format!("a parallel node takes at most 128 children, found {n}"),
        ));
        return None;
    }
    Some(())
}

/// PAR-1: a negative threshold `t` means `N + t + 1`; above `N` is an error.
fn threshold(t: i64, n: usize, name: &str, at: Span, errors: &mut Vec<Error>) -> Option<usize> {
    let n_i = n as i64;
    let resolved = if t < 0 { n_i + t + 1 } else { t };
    if resolved < 0 {
        let children = if n == 1 {
            "1 child"
        } else {
            &format!("{n} children")
        };
        let message = format!(
            "`{name} = {t}` counts back past zero: with {children} the lowest is -{}",
            n + 1
        );
        errors.push(Error::new(at, message));
        return None;
    }
    if resolved > n_i {
        let message = format!("`{name} = {t}` needs {resolved} children, but the node has {n}");
        errors.push(Error::new(at, message).with_help(format!(
            "use a value from -{} to {n}; negative values count back from the number of children",
            n + 1
        )));
        return None;
    }
    Some(resolved as usize)
}

/// PAR-1: a `parallel` threshold that resolves to zero is refused, since
/// BT.CPP gives it a meaning nobody writes on purpose: it checks the
/// thresholds after each child and compares failures with `==`, so a zero
/// failure threshold fails the node after its first child unless that child
/// failed, and a zero success threshold succeeds after the first child
/// whatever it returned.
fn parallel_threshold(
    t: i64,
    n: usize,
    name: &str,
    at: Span,
    errors: &mut Vec<Error>,
) -> Option<usize> {
    let resolved = threshold(t, n, name, at, errors)?;
    if resolved > 0 {
        return Some(resolved);
    }
    let written = if t == 0 {
        format!("`{name} = 0`")
    } else {
        format!("`{name} = {t}` resolves to 0 and")
    };
    let (message, help) = if name == "failure" {
        (
            format!(
                "{written} would make the parallel fail as soon as it has ticked a child while no child has failed (BehaviorTree.CPP compares the failure count with `==`)"
            ),
            "to fail only when every child failed or success can no longer be reached, write `failure = -1`",
        )
    } else {
        (
            format!(
                "{written} would make the parallel succeed after ticking its first child, whatever that child returned (as BehaviorTree.CPP does)"
            ),
            "write `success = 1` to succeed once any child succeeds",
        )
    };
    errors.push(Error::new(at, message).with_help(help));
    None
}

fn decorator_node(d: Decorator, raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let keyword = raw.keyword.clone();
    let (mut children, span) = children_of(raw, errors)?;
    if children.len() != 1 {
        let at = children.get(1).map_or(span, |c| c.span);
        errors.push(Error::new(
            at,
            format!(
                "`{}` is a decorator and takes exactly one child, found {}",
                keyword.text,
                children.len()
            ),
        ));
        return None;
    }
    Some(NodeKind::Decorator(d, Box::new(children.remove(0))))
}

/// `repeat(N)`, `retry(N)`, `run_once(..)`, `delay(D)`, `timeout(D)`.
fn decorator_with_params(
    kind: bt_nodes::NodeKind,
    raw: RawNode,
    errors: &mut Vec<Error>,
) -> Option<NodeKind> {
    use bt_nodes::NodeKind as K;
    let params = Params::of(&raw, errors, kind);
    let d = match kind {
        K::Repeat => Decorator::Repeat(params.count(errors)?),
        K::Retry => Decorator::Retry(params.count(errors)?),
        K::RunOnce => Decorator::RunOnce {
            then_skip: params.boolean(errors, "then_skip", true)?,
        },
        K::Delay => Decorator::Delay(params.duration(errors)?),
        _ => Decorator::Timeout(params.duration(errors)?),
    };
    decorator_node(d, raw, errors)
}

/// A node's parameters, checked against the names it accepts. The first
/// name may also be given positionally.
#[derive(Default)]
struct Params {
    keyword: String,
    keyword_span: Span,
    values: Vec<(String, Value, Span)>,
    valid: bool,
}

impl Params {
    /// The parameters of `raw`, checked against those the catalogue gives
    /// `kind`.
    fn of(raw: &RawNode, errors: &mut Vec<Error>, kind: bt_nodes::NodeKind) -> Params {
        let names: Vec<&str> = kind.info().params.iter().map(|p| p.name).collect();
        let names = names.as_slice();
        let mut out = Params {
            keyword: raw.keyword.text.clone(),
            keyword_span: raw.keyword.span,
            values: Vec::new(),
            valid: true,
        };
        let list = match &raw.form {
            Form::Branch(Some(Args::Params(list, _))) => list.as_slice(),
            Form::Branch(Some(Args::Rust(f))) => {
                errors.push(
                    Error::new(
                        f.outer,
                        format!("`{}` expects literal parameters", out.keyword),
                    )
                    .with_help(usage(&out.keyword)),
                );
                out.valid = false;
                return out;
            }
            _ => &[],
        };
        for (i, p) in list.iter().enumerate() {
            let name = match &p.name {
                Some(n) => {
                    if !names.contains(&n.text.as_str()) {
                        let e = Error::new(
                            n.span,
                            format!("`{}` has no parameter `{}`", out.keyword, n.text),
                        );
                        errors.push(match suggest(&n.text, names) {
                            Some(best) => e.with_help(format!("did you mean `{best}`?")),
                            None => e.with_help(usage(&out.keyword)),
                        });
                        out.valid = false;
                        continue;
                    }
                    n.text.clone()
                }
                None if i == 0 && names.len() == 1 => names[0].to_owned(),
                None => {
                    errors.push(
                        Error::new(p.span, format!("`{}` takes named parameters", out.keyword))
                            .with_help(usage(&out.keyword)),
                    );
                    out.valid = false;
                    continue;
                }
            };
            if out.values.iter().any(|(n, _, _)| *n == name) {
                errors.push(Error::new(
                    p.span,
                    format!("parameter `{name}` is given twice"),
                ));
                out.valid = false;
                continue;
            }
            out.values.push((name, p.value.clone(), p.span));
        }
        out
    }

    fn get(&self, name: &str) -> Option<&(String, Value, Span)> {
        self.values.iter().find(|(n, _, _)| n == name)
    }

    fn span_of(&self, name: &str) -> Option<Span> {
        self.get(name).map(|v| v.2)
    }

    fn wrong(&self, errors: &mut Vec<Error>, at: Span, expected: &str) -> Option<u64> {
        errors.push(
            Error::new(at, format!("`{}` expects {expected}", self.keyword))
                .with_help(usage(&self.keyword)),
        );
        None
    }

    fn integer(&self, errors: &mut Vec<Error>, name: &str, default: i64) -> Option<i64> {
        if !self.valid {
            return None;
        }
        match self.get(name) {
            None => Some(default),
            Some((_, Value::Integer(i), _)) => Some(*i),
            Some((_, _, at)) => {
                self.wrong(errors, *at, &format!("an integer for `{name}`"));
                None
            }
        }
    }

    fn boolean(&self, errors: &mut Vec<Error>, name: &str, default: bool) -> Option<bool> {
        if !self.valid {
            return None;
        }
        match self.get(name) {
            None => Some(default),
            Some((_, Value::Word(w), _)) if w == "true" || w == "false" => Some(w == "true"),
            Some((_, _, at)) => {
                self.wrong(errors, *at, &format!("`true` or `false` for `{name}`"));
                None
            }
        }
    }

    fn duration(&self, errors: &mut Vec<Error>) -> Option<u64> {
        if !self.valid {
            return None;
        }
        match self.get("duration") {
            Some((_, Value::Duration { millis }, _)) => Some(*millis),
            Some((_, _, at)) => {
                self.wrong(errors, *at, "a duration such as `250ms`, `2s` or `1min`")
            }
            None => self.wrong(
                errors,
                self.keyword_span,
                "a duration such as `250ms`, `2s` or `1min`",
            ),
        }
    }

    fn count(&self, errors: &mut Vec<Error>) -> Option<Count> {
        if !self.valid {
            return None;
        }
        let expected = "a count such as `3`, or `forever`";
        match self.get("count") {
            Some((_, Value::Integer(i), _)) if *i >= 0 => Some(Count::Times(*i as u64)),
            Some((_, Value::Word(w), _)) if w == "forever" => Some(Count::Forever),
            Some((_, _, at)) => self.wrong(errors, *at, expected).map(|_| Count::Forever),
            None => self
                .wrong(errors, self.keyword_span, expected)
                .map(|_| Count::Forever),
        }
    }
}

/// How a node with parameters is written.
fn usage(keyword: &str) -> String {
    let example = match keyword {
        "parallel" => "parallel(success = 2, failure = 1) { ... }",
        "parallel_all" => "parallel_all(max_failures = 1) { ... }",
        "repeat" => "repeat(3) { ... } or repeat(forever) { ... }",
        "retry" => "retry(3) { ... }",
        "run_once" => "run_once { ... } or run_once(then_skip = false) { ... }",
        "delay" => "delay(250ms) { ... }",
        "timeout" => "timeout(2s) { ... }",
        "sleep" => "sleep(500ms)",
        _ => return format!("`{keyword}` is written without parameters"),
    };
    format!("write it as `{example}`")
}

/// Two trees of one name would define the same struct twice.
fn check_unique_names(trees: &[Tree], errors: &mut Vec<Error>) {
    let mut seen: HashMap<&str, Span> = HashMap::new();
    for t in trees {
        if seen.insert(t.name.text.as_str(), t.name.span).is_some() {
            errors.push(Error::new(
                t.name.span,
                format!(
                    "a tree named `{}` is already defined in this block",
                    t.name.text
                ),
            ));
        }
    }
}

/// A tree that contains itself through subtrees would have infinite size.
fn check_subtree_cycles(trees: &[Tree], errors: &mut Vec<Error>) -> Vec<usize> {
    let mut in_cycles = Vec::new();
    let mut index: HashMap<&str, usize> = HashMap::new();
    for (i, t) in trees.iter().enumerate() {
        index.entry(t.name.text.as_str()).or_insert(i);
    }
    let edges: Vec<Vec<(usize, Span)>> = trees
        .iter()
        .map(|t| {
            let mut out = Vec::new();
            if let Some(root) = &t.root {
                collect_subtrees(root, &index, &mut out);
            }
            out
        })
        .collect();
    // Iterative depth-first search: 0 unvisited, 1 on the stack, 2 done.
    let mut state = vec![0u8; trees.len()];
    for start in 0..trees.len() {
        if state[start] != 0 {
            continue;
        }
        let mut stack = vec![(start, 0usize)];
        state[start] = 1;
        while let Some(&mut (at, ref mut next)) = stack.last_mut() {
            if let Some(&(to, span)) = edges[at].get(*next) {
                *next += 1;
                match state[to] {
                    0 => {
                        state[to] = 1;
                        stack.push((to, 0));
                    }
                    1 => {
                        in_cycles
                            .extend(stack.iter().skip_while(|(n, _)| *n != to).map(|(n, _)| *n));
                        let path: Vec<&str> = stack
                            .iter()
                            .skip_while(|(n, _)| *n != to)
                            .map(|(n, _)| trees[*n].name.text.as_str())
                            .chain([trees[to].name.text.as_str()])
                            .collect();
                        errors.push(Error::new(span, format!("subtree cycle: {}", path.join(" -> "))).with_help(
                            "a tree cannot contain itself: its state would be infinitely large",
                        ));
                    }
                    _ => {}
                }
            } else {
                state[at] = 2;
                stack.pop();
            }
        }
    }
    in_cycles
}

fn collect_subtrees(node: &Node, index: &HashMap<&str, usize>, out: &mut Vec<(usize, Span)>) {
    let mut stack = vec![node];
    while let Some(n) = stack.pop() {
        if let NodeKind::Subtree { tree, .. } = &n.kind
            && let Some(&i) = index.get(tree.text.as_str())
        {
            out.push((i, tree.span));
        }
        stack.extend(n.child_nodes().into_iter().rev());
    }
}
