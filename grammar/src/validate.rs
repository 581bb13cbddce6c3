//! Gives raw nodes their meaning and checks every rule the grammar leaves
//! open. Each check is a small function; each error names what was expected.

use crate::parser::{Args, Form, Param, RawHook, RawNode, RawTree, Value};
use crate::{
    Arm, Builtin, Control, Count, Decorator, Error, File, Fragment, Hook, HookKind, Ident, Node,
    NodeKind, Span, Tree,
};
use bt_nodes::{Arity, NodeKind as K};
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

/// A tree's header, and its root if every check of the tree passed.
fn validate_tree(raw: RawTree, errors: &mut Vec<Error>) -> Tree {
    let before = errors.len();
    check_binding(&raw, errors);
    let small = check_size(&raw, errors);
    let RawTree {
        docs,
        vis,
        name,
        binding,
        context,
        generics,
        where_clause,
        body,
        body_span,
        hooks,
        span,
    } = raw;
    let (others, allows) = split_allows(&hooks, errors);
    for h in others {
        errors.push(Error::new(
            h.name.span,
            format!(
                "`#[{}]` goes on a node; a tree takes only `#[allow(..)]`",
                h.name.text
            ),
        ));
    }
    let root = small.and_then(|()| single_root(body, body_span, &name.text, errors));
    Tree {
        docs,
        vis,
        name,
        binding,
        context,
        generics,
        where_clause,
        allows,
        root: root.filter(|_| errors.len() == before),
        span,
    }
}

/// Refuses a tree of more than [`MAX_NODES`] nodes before its nodes are
/// validated, which would take long for nothing.
fn check_size(raw: &RawTree, errors: &mut Vec<Error>) -> Option<()> {
    let count = count_nodes(&raw.body);
    if count <= MAX_NODES {
        return Some(());
    }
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
    None
}

/// The one node of a tree's body, validated.
fn single_root(
    body: Vec<RawNode>,
    body_span: Span,
    tree: &str,
    errors: &mut Vec<Error>,
) -> Option<Node> {
    match body.len() {
        1 => body
            .into_iter()
            .next()
            .and_then(|n| validate_node(n, errors)),
        0 => {
            errors.push(
                Error::new(body_span, format!("tree `{tree}` has no root node")).with_help(
                    "write one node, such as `sequence { ... }`, inside the tree's braces",
                ),
            );
            None
        }
        _ => {
            errors.push(
                Error::new(body[1].span, format!("tree `{tree}` has more than one root node")).with_help(
                    "a tree has exactly one root: wrap its nodes in `sequence { ... }` or `fallback { ... }`",
                ),
            );
            None
        }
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
    let (hooks, allows) = split_allows(&raw.hooks, errors);
    let hooks: Vec<RawHook> = hooks.into_iter().cloned().collect();
    let hooks = validate_hooks(&hooks, errors);
    let keyword = raw.keyword.clone();
    let (label, span) = (raw.label.clone(), raw.span);
    let kind = node_kind(raw, errors);
    let kind = kind?;
    (errors.len() == before).then_some(Node {
        label,
        hooks,
        allows,
        kind,
        keyword: keyword.span,
        span,
    })
}

/// The node a raw node is: its keyword names a kind of the catalogue, whose
/// entry says which parameters and how many children it takes. The match
/// only picks the AST's shape for the kind.
fn node_kind(mut raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let Some(kind) = K::from_keyword(&raw.keyword.text) else {
        errors.push(unknown_keyword(&raw.keyword.text, raw.keyword.span));
        return None;
    };
    match kind {
        K::Condition => leaf(kind, &mut raw, errors).map(NodeKind::Condition),
        K::Action => leaf(kind, &mut raw, errors).map(NodeKind::Action),
        K::Task => leaf(kind, &mut raw, errors).map(NodeKind::Task),
        K::Subtree => subtree(kind, &mut raw, errors),
        K::Switch => switch(raw, errors),
        K::CustomControl | K::CustomDecorator => custom(kind, raw, errors),
        K::AlwaysSuccess | K::AlwaysFailure | K::Sleep => builtin(kind, &mut raw, errors),
        K::Parallel | K::ParallelAll => parallel(kind, raw, errors),
        _ if !kind.info().params.is_empty() => decorator_with_params(kind, raw, errors),
        _ => {
            no_params(&raw, errors);
            match unit_control(kind) {
                Some(c) => control_node(c, raw, errors),
                None => match unit_decorator(kind) {
                    Some(d) => decorator_node(d, raw, errors),
                    None => not_built(kind, &raw, errors),
                },
            }
        }
    }
}

/// The AST's control for a kind without parameters, found through
/// [`Control::kind`] so that the pairing is written once.
fn unit_control(kind: K) -> Option<Control> {
    [
        Control::Sequence,
        Control::SequenceWithMemory,
        Control::ReactiveSequence,
        Control::Fallback,
        Control::ReactiveFallback,
        Control::IfThenElse,
        Control::WhileDoElse,
    ]
    .into_iter()
    .find(|c| c.kind() == kind)
}

/// The AST's decorator for a kind without parameters, found through
/// [`Decorator::kind`] so that the pairing is written once.
fn unit_decorator(kind: K) -> Option<Decorator> {
    [
        Decorator::Inverter,
        Decorator::ForceSuccess,
        Decorator::ForceFailure,
        Decorator::KeepRunningUntilFailure,
    ]
    .into_iter()
    .find(|d| d.kind() == kind)
}

/// A kind the catalogue has and the AST cannot hold yet. The catalogue's
/// kind enum is `#[non_exhaustive]`, so no match here can be checked for
/// completeness: a kind added without its AST shape is reported at the
/// node, never dropped silently (`every_kind_builds_its_node` keeps this
/// unreachable).
fn not_built(kind: K, raw: &RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    errors.push(Error::new(
        raw.keyword.span,
        format!(
            "`{}` is in the node catalogue but not yet in the grammar's tree (a bug in bt)",
            kind.keyword()
        ),
    ));
    None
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

/// `#[allow(LINT, ..)]` out of the attributes: the lints it names, each
/// checked; the other attributes as they were.
fn split_allows<'r>(
    raw: &'r [RawHook],
    errors: &mut Vec<Error>,
) -> (Vec<&'r RawHook>, Vec<crate::Allow>) {
    let mut allows = Vec::new();
    let mut others = Vec::new();
    for h in raw {
        if h.name.text != "allow" {
            others.push(h);
            continue;
        }
        let names: Vec<&str> = h
            .text
            .split(',')
            .map(str::trim)
            .filter(|n| !n.is_empty())
            .collect();
        if names.is_empty() {
            errors.push(Error::new(
                h.span,
                "`#[allow(..)]` needs the lints it allows, as in `#[allow(unreachable_child)]`",
            ));
        }
        for name in names {
            if crate::lint(name).is_some() {
                allows.push(crate::Allow {
                    name: name.to_owned(),
                    span: h.span,
                });
                continue;
            }
            let all: Vec<&str> = crate::LINTS.iter().map(|l| l.name).collect();
            let e = Error::new(h.span, format!("unknown lint `{name}`"));
            errors.push(match suggest(name, &all) {
                Some(best) => e.with_help(format!("did you mean `{best}`?")),
                None => e.with_help(format!("the lints are: {}", all.join(", "))),
            });
        }
    }
    (others, allows)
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

/// `condition(..)`, `action(..)`, `task(..)`: the Rust expression.
fn leaf(kind: K, raw: &mut RawNode, errors: &mut Vec<Error>) -> Option<Fragment> {
    let childless = children(kind, raw, errors);
    let expr = match &raw.form {
        Form::Leaf(f) if f.inner.start < f.inner.end => Some(*f),
        Form::Leaf(f) => {
            errors.push(Error::new(
                f.outer,
                format!("`{}(...)` needs a Rust expression", raw.keyword.text),
            ));
            None
        }
        _ => None,
    };
    childless.and(expr)
}

/// `always_success`, `always_failure`, `sleep(D)`.
fn builtin(kind: K, raw: &mut RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let b = match kind {
        K::Sleep => Builtin::Sleep(Params::of(raw, errors, kind).duration(errors)?),
        K::AlwaysSuccess => Builtin::AlwaysSuccess,
        K::AlwaysFailure => Builtin::AlwaysFailure,
        _ => return not_built(kind, raw, errors),
    };
    let childless = children(kind, raw, errors);
    if kind.info().params.is_empty() {
        no_params(raw, errors);
    }
    childless.map(|_| NodeKind::Builtin(b))
}

fn subtree(kind: K, raw: &mut RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let childless = children(kind, raw, errors);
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
            childless.map(|_| NodeKind::Subtree {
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

/// The children of `raw`, validated, if the catalogue's arity for `kind`
/// allows their number; taken out of `raw`. A leaf's children are reported
/// without being validated, since they are not part of the tree.
fn children(kind: K, raw: &mut RawNode, errors: &mut Vec<Error>) -> Option<Vec<Node>> {
    let keyword = &raw.keyword;
    let leaf = kind.info().arity == Arity::Leaf;
    let (children, braces) = match raw.children.take() {
        None if leaf => return Some(Vec::new()),
        Some((_, braces)) if leaf => {
            let message = format!("`{}` is a leaf and takes no children", keyword.text);
            errors.push(Error::new(braces, message));
            return None;
        }
        None => {
            errors.push(Error::new(
                keyword.span,
                format!(
                    "`{}` needs children in braces, as in `{} {{ ... }}`",
                    keyword.text, keyword.text
                ),
            ));
            return None;
        }
        Some(children) => children,
    };
    let before = errors.len();
    let nodes: Vec<Node> = children
        .into_iter()
        .filter_map(|c| validate_node(c, errors))
        .collect();
    if errors.len() != before {
        return None;
    }
    match count_error(kind, keyword, &nodes, braces) {
        Some(e) => {
            errors.push(e);
            None
        }
        None => Some(nodes),
    }
}

/// The most children one node may have: the generated code numbers them
/// with a `u16`.
const MAX_CHILDREN: usize = u16::MAX as usize;

/// Why a node of `kind` cannot have `children`, if it cannot. The numbers
/// come from the catalogue's arity; the words, and where each error points,
/// are the ones users have always seen.
fn count_error(kind: K, keyword: &Ident, children: &[Node], braces: Span) -> Option<Error> {
    let arity = kind.info().arity;
    let n = children.len();
    if arity.allows(n) && n <= MAX_CHILDREN {
        return None;
    }
    let word = &keyword.text;
    // The first child too many, or `otherwise` when there is none.
    let extra = |otherwise: Span| {
        let first_extra = arity.max().and_then(|max| children.get(max));
        first_extra.map_or(otherwise, |c| c.span)
    };
    let (at, message) = match arity {
        Arity::One => (
            extra(braces),
            format!("`{word}` is a decorator and takes exactly one child, found {n}"),
        ),
        _ if n == 0 => (braces, format!("`{word}` needs at least one child")),
        _ if n > MAX_CHILDREN => (
            keyword.span,
            format!("`{word}` has more than {MAX_CHILDREN} children"),
        ),
        _ => (
            extra(keyword.span),
            format!(
                "`{word}` takes {} children ({}), found {n}",
                how_many(arity),
                roles(kind)
            ),
        ),
    };
    Some(Error::new(at, message))
}

/// How many children an arity allows, in words: `2 or 3`.
fn how_many(arity: Arity) -> String {
    match (arity.min(), arity.max()) {
        (min, Some(max)) if max == min + 1 => format!("{min} or {max}"),
        (min, Some(max)) => format!("{min} to {max}"),
        (min, None) => format!("at least {min}"),
    }
}

/// What the children of a conditional stand for, in order: the words are
/// the user's, not the catalogue's.
fn roles(kind: K) -> &'static str {
    match kind {
        K::IfThenElse => "condition, then, else",
        _ => "condition, do, else",
    }
}

/// `control(EXPR) { .. }` and `decorator(EXPR) { .. }`: the expression
/// that builds the node, and the children the catalogue's arity allows.
fn custom(kind: K, mut raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let word = kind.keyword();
    let example = kind.info().example.unwrap_or_default();
    let expr = match &raw.form {
        Form::Leaf(f) if f.inner.start < f.inner.end => Some(*f),
        Form::Leaf(f) => {
            errors.push(
                Error::new(
                    f.outer,
                    format!("`{word}(...)` needs the Rust expression that builds the node"),
                )
                .with_help(format!("as in `{example}`")),
            );
            None
        }
        _ => {
            errors.push(
                Error::new(
                    raw.keyword.span,
                    format!(
                        "`{word}` needs the Rust expression that builds the node, in parentheses"
                    ),
                )
                .with_help(format!("as in `{example}`")),
            );
            None
        }
    };
    let children = children(kind, &mut raw, errors);
    let (expr, children) = (expr?, children?);
    if kind == K::CustomDecorator {
        let child = children.into_iter().next()?;
        return Some(NodeKind::CustomDecorator(expr, Box::new(child)));
    }
    check_width(word, children.len(), raw.keyword.span, errors)?;
    Some(NodeKind::CustomControl(expr, children))
}

fn control_node(c: Control, mut raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let children = children(c.kind(), &mut raw, errors)?;
    Some(NodeKind::Control(c, children))
}

/// `parallel(..)` and `parallel_all(..)`: their thresholds count children,
/// so they are resolved once the children are known.
fn parallel(kind: K, mut raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let params = Params::of(&raw, errors, kind);
    let children = children(kind, &mut raw, errors)?;
    let n = children.len();
    check_width("a parallel node", n, raw.keyword.span, errors)?;
    let control = if kind == K::Parallel {
        let success = params.integer(errors, "success")?;
        let failure = params.integer(errors, "failure")?;
        let at = |name| params.span_of(name);
        Control::Parallel {
            success: parallel_threshold(success, n, "success", at("success"), errors)?,
            failure: parallel_threshold(failure, n, "failure", at("failure"), errors)?,
            success_relative: success < 0,
        }
    } else {
        let m = params.integer(errors, "max_failures")?;
        let at = params.span_of("max_failures");
        Control::ParallelAll {
            max_failures: threshold(m, n, "max_failures", at, errors)?,
        }
    };
    Some(NodeKind::Control(control, children))
}

/// The state keeps one bit per child of a parallel node.
fn check_width(what: &str, n: usize, keyword: Span, errors: &mut Vec<Error>) -> Option<()> {
    if n > 128 {
        let what = match what {
            "control" => "`control(...)`",
            other => other,
        };
        errors.push(Error::new(
            keyword,
            format!("{what} takes at most 128 children, found {n}"),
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

fn decorator_node(d: Decorator, mut raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    // The catalogue's arity for a decorator is one: exactly one child is left.
    let child = children(d.kind(), &mut raw, errors)?.pop()?;
    Some(NodeKind::Decorator(d, Box::new(child)))
}

/// `repeat(N)`, `retry(N)`, `run_once(..)`, `delay(D)`, `timeout(D)`.
fn decorator_with_params(kind: K, raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    let params = Params::of(&raw, errors, kind);
    let d = match kind {
        K::Repeat => Decorator::Repeat(params.count(errors)?),
        K::Retry => Decorator::Retry(params.count(errors)?),
        K::RunOnce => Decorator::RunOnce {
            then_skip: params.boolean(errors, "then_skip")?,
        },
        K::Delay => Decorator::Delay(params.duration(errors)?),
        K::Timeout => Decorator::Timeout(params.duration(errors)?),
        _ => return not_built(kind, &raw, errors),
    };
    decorator_node(d, raw, errors)
}

/// A node's parameters, checked against the names the catalogue gives its
/// kind. The first name may also be given positionally.
struct Params {
    kind: K,
    keyword: String,
    keyword_span: Span,
    values: Vec<(String, Value, Span)>,
    valid: bool,
}

impl Params {
    /// The parameters of `raw`, checked against those the catalogue gives
    /// `kind`.
    fn of(raw: &RawNode, errors: &mut Vec<Error>, kind: K) -> Params {
        let mut out = Params {
            kind,
            keyword: raw.keyword.text.clone(),
            keyword_span: raw.keyword.span,
            values: Vec::new(),
            valid: true,
        };
        let list = match &raw.form {
            Form::Branch(Some(Args::Params(list, _))) => list.as_slice(),
            Form::Branch(Some(Args::Rust(f))) => {
                let message = format!("`{}` expects literal parameters", out.keyword);
                errors.push(Error::new(f.outer, message).with_help(usage(kind)));
                out.valid = false;
                return out;
            }
            _ => &[],
        };
        for (i, p) in list.iter().enumerate() {
            match out.name_of(p, i, errors) {
                Some(name) => out.values.push((name, p.value.clone(), p.span)),
                None => out.valid = false,
            }
        }
        out
    }

    /// The name parameter `p`, the `i`-th, gives its value, if it is one the
    /// kind takes and not given already.
    fn name_of(&self, p: &Param, i: usize, errors: &mut Vec<Error>) -> Option<String> {
        let names: Vec<&str> = self.kind.info().params.iter().map(|p| p.name).collect();
        let name = match &p.name {
            Some(n) if names.contains(&n.text.as_str()) => n.text.clone(),
            Some(n) => {
                let message = format!("`{}` has no parameter `{}`", self.keyword, n.text);
                let e = Error::new(n.span, message);
                errors.push(match suggest(&n.text, &names) {
                    Some(best) => e.with_help(format!("did you mean `{best}`?")),
                    None => e.with_help(usage(self.kind)),
                });
                return None;
            }
            None if i == 0 && names.len() == 1 => names[0].to_owned(),
            None => {
                let message = format!("`{}` takes named parameters", self.keyword);
                errors.push(Error::new(p.span, message).with_help(usage(self.kind)));
                return None;
            }
        };
        if self.values.iter().any(|(n, _, _)| *n == name) {
            let message = format!("parameter `{name}` is given twice");
            errors.push(Error::new(p.span, message));
            return None;
        }
        Some(name)
    }

    /// The value of parameter `name` and where to point at it: as given, or
    /// else the catalogue's default at the keyword; `None` if it has none.
    fn get(&self, name: &str) -> (Option<Value>, Span) {
        let param = self.kind.info().params.iter().find(|p| p.name == name);
        debug_assert!(param.is_some(), "`{}` has no `{name}`", self.keyword);
        if let Some((_, value, at)) = self.values.iter().find(|(n, _, _)| n == name) {
            return (Some(value.clone()), *at);
        }
        let default = param.and_then(|p| p.default).map(Value::from_default);
        (default, self.keyword_span)
    }

    /// Where parameter `name` is written, or the keyword if it is not.
    fn span_of(&self, name: &str) -> Span {
        self.get(name).1
    }

    /// Parameter `name` read by `read`, with an error saying the node
    /// `expects` something else when it does not fit or is missing.
    fn read<T>(
        &self,
        errors: &mut Vec<Error>,
        name: &str,
        expected: &str,
        read: impl FnOnce(&Value) -> Option<T>,
    ) -> Option<T> {
        if !self.valid {
            return None;
        }
        let (value, at) = self.get(name);
        let read = value.as_ref().and_then(read);
        if read.is_none() {
            errors.push(
                Error::new(at, format!("`{}` expects {expected}", self.keyword))
                    .with_help(usage(self.kind)),
            );
        }
        read
    }

    fn integer(&self, errors: &mut Vec<Error>, name: &str) -> Option<i64> {
        let expected = format!("an integer for `{name}`");
        self.read(errors, name, &expected, |v| match v {
            Value::Integer(i) => Some(*i),
            _ => None,
        })
    }

    fn boolean(&self, errors: &mut Vec<Error>, name: &str) -> Option<bool> {
        let expected = format!("`true` or `false` for `{name}`");
        self.read(errors, name, &expected, |v| match v {
            Value::Word(w) if w == "true" || w == "false" => Some(w == "true"),
            _ => None,
        })
    }

    fn duration(&self, errors: &mut Vec<Error>) -> Option<u64> {
        let expected = "a duration such as `250ms`, `2s` or `1min`";
        self.read(errors, "duration", expected, |v| match v {
            Value::Duration { millis } => Some(*millis),
            _ => None,
        })
    }

    fn count(&self, errors: &mut Vec<Error>) -> Option<Count> {
        let expected = "a count such as `3`, or `forever`";
        self.read(errors, "count", expected, |v| match v {
            Value::Integer(i) if *i >= 0 => Some(Count::Times(*i as u64)),
            Value::Word(w) if w == "forever" => Some(Count::Forever),
            _ => None,
        })
    }
}

/// How a node with parameters is written, from the catalogue's example.
fn usage(kind: K) -> String {
    match kind.info().example {
        Some(example) => format!("write it as `{example}`"),
        None => format!("`{}` is written without parameters", kind.keyword()),
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use bt_nodes::{Family, KINDS, ParamKind};

    /// The AST keeps a decorator's child in a `Box` and a leaf's nowhere, so
    /// the catalogue's arities must agree with those shapes.
    #[test]
    fn the_catalogues_arities_fit_the_asts_shapes() {
        for k in KINDS {
            let expected = match k.family {
                Family::Decorator => Some(Arity::One),
                Family::Leaf | Family::Subtree => Some(Arity::Leaf),
                Family::Control | Family::Conditional => None,
            };
            match expected {
                Some(arity) => assert_eq!(k.arity, arity, "{:?}", k.kind),
                None => assert!(!matches!(k.arity, Arity::Leaf | Arity::One), "{:?}", k.kind),
            }
            if unit_decorator(k.kind).is_some() {
                assert_eq!(k.arity, Arity::One, "{:?}", k.kind);
            }
        }
    }

    /// A sample of kind `k`, from the catalogue's example where it has one:
    /// decorators get one child, other nodes with children two.
    fn sample(k: &bt_nodes::KindInfo) -> String {
        let kids = if k.family == Family::Decorator {
            "{ always_success }"
        } else {
            "{ always_success always_success }"
        };
        let text = match (k.example, k.family) {
            (Some(e), _) => e.split(" or ").next().unwrap_or(e).replace("{ ... }", kids),
            (None, Family::Leaf) if k.keyword.starts_with("always") => k.keyword.to_owned(),
            (None, Family::Leaf) => format!("{}(ctx.x)", k.keyword),
            (None, Family::Subtree) => format!("{}(Other)", k.keyword),
            (None, _) if k.kind == K::Switch => "switch(ctx.x) { _ => always_success }".into(),
            (None, _) => format!("{} {kids}", k.keyword),
        };
        format!("tree T(ctx: C) {{ {text} }} tree Other(ctx: C) {{ always_success }}")
    }

    /// Every kind of the catalogue parses to a node of that kind: no kind is
    /// left to `not_built`, whose matches the compiler cannot check.
    #[test]
    fn every_kind_builds_its_node() {
        for k in KINDS {
            let text = sample(k);
            let parsed = crate::parse(&text);
            let messages: Vec<&str> = parsed.errors.iter().map(|e| e.message.as_str()).collect();
            assert!(messages.is_empty(), "{text}: {messages:?}");
            let root = parsed.file.trees[0].root.as_ref().expect("a root");
            assert_eq!(root.keyword_text(), k.keyword, "{text}");
        }
    }

    /// Defaults are filled in before the values are read, so each must read
    /// as a value of its parameter's kind.
    #[test]
    fn every_default_reads_as_its_kind() {
        for p in KINDS.iter().flat_map(|k| k.params) {
            let Some(text) = p.default else { continue };
            let value = Value::from_default(text);
            let fits = match (p.kind, &value) {
                (ParamKind::Count | ParamKind::Threshold, Value::Integer(_)) => true,
                (ParamKind::Duration, Value::Duration { .. }) => true,
                (ParamKind::Flag, Value::Word(w)) => w == "true" || w == "false",
                _ => false,
            };
            assert!(fits, "{} = {text} read as {value:?}", p.name);
        }
    }
}
