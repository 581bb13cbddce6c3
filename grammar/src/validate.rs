//! Gives raw nodes their meaning and checks every rule the grammar leaves
//! open. Each check is a small function; each error names what was expected.

use crate::parser::{Args, Form, RawHook, RawNode, RawTree};
use crate::{Control, Decorator, Error, File, Hook, HookKind, Node, NodeKind, Span, Tree};
use std::collections::HashMap;

/// Every keyword of the DSL, for "did you mean" suggestions.
pub const KEYWORDS: &[&str] = &[
    "sequence",
    "sequence_with_memory",
    "reactive_sequence",
    "fallback",
    "selector",
    "reactive_fallback",
    "inverter",
    "force_success",
    "force_failure",
    "condition",
    "action",
    "subtree",
];

/// Keywords of DESIGN.md that this version does not compile yet.
const PLANNED: &[&str] = &[
    "parallel",
    "parallel_all",
    "if_then_else",
    "while_do_else",
    "switch",
    "repeat",
    "retry",
    "keep_running_until_failure",
    "run_once",
    "delay",
    "timeout",
    "task",
    "always_success",
    "always_failure",
    "sleep",
];

const HOOKS: &[&str] = &["on_halted"];
const PLANNED_HOOKS: &[&str] = &[
    "skip_if",
    "success_if",
    "failure_if",
    "while_",
    "on_success",
    "on_failure",
    "post",
];

/// Turns raw trees into the checked AST, collecting every error.
pub(crate) fn validate(raw: Vec<RawTree>, errors: &mut Vec<Error>) -> File {
    let trees: Vec<Tree> = raw.into_iter().map(|t| validate_tree(t, errors)).collect();
    check_unique_names(&trees, errors);
    check_subtree_cycles(&trees, errors);
    File { trees }
}

fn validate_tree(raw: RawTree, errors: &mut Vec<Error>) -> Tree {
    let before = errors.len();
    check_binding(&raw, errors);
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
                Error::new(extra, format!("tree `{}` has more than one root node", raw.name.text))
                    .with_help("a tree has exactly one root: wrap its nodes in `sequence { ... }` or `fallback { ... }`"),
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
    let hooks: Vec<Hook> = raw
        .hooks
        .iter()
        .filter_map(|h| validate_hook(h, errors))
        .collect();
    let keyword = raw.keyword.clone();
    let kind = match keyword.text.as_str() {
        "condition" => leaf(&raw, errors).map(NodeKind::Condition),
        "action" => leaf(&raw, errors).map(NodeKind::Action),
        "subtree" => subtree(&raw, errors),
        word => match control(word) {
            Some(c) => control_node(c, raw.clone(), errors),
            None => match decorator(word) {
                Some(d) => decorator_node(d, raw.clone(), errors),
                None => {
                    errors.push(unknown_keyword(&keyword.text, keyword.span));
                    None
                }
            },
        },
    };
    let kind = kind?;
    (errors.len() == before).then_some(Node {
        label: raw.label,
        hooks,
        kind,
        keyword: keyword.span,
        span: raw.span,
    })
}

fn control(word: &str) -> Option<Control> {
    Some(match word {
        "sequence" => Control::Sequence,
        "sequence_with_memory" => Control::SequenceWithMemory,
        "reactive_sequence" => Control::ReactiveSequence,
        "fallback" | "selector" => Control::Fallback,
        "reactive_fallback" => Control::ReactiveFallback,
        _ => return None,
    })
}

fn decorator(word: &str) -> Option<Decorator> {
    Some(match word {
        "inverter" => Decorator::Inverter,
        "force_success" => Decorator::ForceSuccess,
        "force_failure" => Decorator::ForceFailure,
        _ => return None,
    })
}

/// An unknown word where a node was expected: suggest the nearest keyword.
pub(crate) fn unknown_keyword(word: &str, span: Span) -> Error {
    if PLANNED.contains(&word) {
        return Error::new(
            span,
            format!("`{word}` is not supported by this version of bt yet"),
        );
    }
    let error = Error::new(span, format!("unknown node `{word}`"));
    match suggest(word, KEYWORDS) {
        Some(best) => error.with_help(format!("did you mean `{best}`?")),
        None => error.with_help(format!("expected one of: {}", KEYWORDS.join(", "))),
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

fn validate_hook(raw: &RawHook, errors: &mut Vec<Error>) -> Option<Hook> {
    let kind = match raw.name.text.as_str() {
        "on_halted" => HookKind::OnHalted,
        word if PLANNED_HOOKS.contains(&word) => {
            errors.push(Error::new(
                raw.name.span,
                format!("`#[{word}]` is not supported by this version of bt yet"),
            ));
            return None;
        }
        word => {
            let e = Error::new(raw.name.span, format!("unknown attribute `#[{word}]`"));
            let all: Vec<&str> = HOOKS.iter().chain(PLANNED_HOOKS).copied().collect();
            errors.push(match suggest(word, &all) {
                Some(best) => e.with_help(format!("did you mean `#[{best}(...)]`?")),
                None => e.with_help(format!("expected one of: {}", HOOKS.join(", "))),
            });
            return None;
        }
    };
    match raw.expr {
        Some(expr) if expr.inner.start < expr.inner.end => Some(Hook {
            kind,
            expr,
            span: raw.span,
        }),
        _ => {
            errors.push(Error::new(
                raw.name.span,
                format!(
                    "`#[{}]` needs a Rust expression, as in `#[{}(ctx.stop())]`",
                    kind.name(),
                    kind.name()
                ),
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

fn leaf(raw: &RawNode, errors: &mut Vec<Error>) -> Option<crate::Fragment> {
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
        _ => None,
    }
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
    no_params(&raw, errors);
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

fn decorator_node(d: Decorator, raw: RawNode, errors: &mut Vec<Error>) -> Option<NodeKind> {
    no_params(&raw, errors);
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
fn check_subtree_cycles(trees: &[Tree], errors: &mut Vec<Error>) {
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
}

fn collect_subtrees(node: &Node, index: &HashMap<&str, usize>, out: &mut Vec<(usize, Span)>) {
    let mut stack = vec![node];
    while let Some(n) = stack.pop() {
        if let NodeKind::Subtree { tree, .. } = &n.kind
            && let Some(&i) = index.get(tree.text.as_str())
        {
            out.push((i, tree.span));
        }
        stack.extend(n.children().iter().rev());
    }
}
