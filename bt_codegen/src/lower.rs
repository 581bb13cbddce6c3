//! Lowers the checked syntax tree to the form emission works on: nodes
//! numbered in pre-order, each Rust fragment as the user's own tokens, and
//! for each node whether it can ever return `Running`.

use crate::source_map::SourceMap;
use bt_grammar as ast;
use proc_macro2::{Delimiter, Group, Ident, Span, TokenStream, TokenTree};
use quote::ToTokens;

/// A tree ready for emission.
pub struct Tree {
    pub docs: Vec<String>,
    pub vis: TokenStream,
    pub name: Ident,
    pub binding: Ident,
    pub context: TokenStream,
    /// Nodes in pre-order; `nodes[0]` is the root.
    pub nodes: Vec<Node>,
}

/// One node.
pub struct Node {
    pub id: usize,
    pub parent: Option<usize>,
    pub kind: Kind,
    pub children: Vec<usize>,
    pub label: String,
    pub line: u32,
    pub on_halted: Option<TokenStream>,
    pub runs: Runs,
}

/// What a node does, with the user's tokens.
pub enum Kind {
    Control(ast::Control),
    Decorator(ast::Decorator),
    Condition(TokenStream),
    Action(TokenStream),
    Subtree {
        tree: TokenStream,
        place: Option<TokenStream>,
    },
}

/// Whether a node can return `Running`.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Runs {
    /// Never: it needs no state, and its parent needs no cursor for it.
    Never,
    /// Decided by the types of its actions: a constant `__BT_RUNS_{id}` says.
    Typed,
}

impl Tree {
    /// The indices of the `subtree` nodes, in pre-order.
    pub fn subtrees(&self) -> impl Iterator<Item = &Node> {
        self.nodes
            .iter()
            .filter(|n| matches!(n.kind, Kind::Subtree { .. }))
    }
}

/// Lowers one tree whose root was valid; Rust fragments that are not valid
/// Rust are reported at their own tokens.
pub fn lower(tree: &ast::Tree, root: &ast::Node, map: &SourceMap) -> syn::Result<Tree> {
    let mut lowering = Lowering {
        map,
        nodes: Vec::new(),
        errors: None,
    };
    lowering.node(root, None);
    if let Some(e) = lowering.errors {
        return Err(e);
    }
    Ok(Tree {
        docs: tree.docs.iter().map(|d| d.text.clone()).collect(),
        vis: tree.vis.map(|v| map.tokens(v)).unwrap_or_default(),
        name: header_ident(map, tree.name.span)?,
        binding: header_ident(map, tree.binding.span)?,
        context: map.tokens(tree.context),
        nodes: lowering.nodes,
    })
}

/// The identifier token at `range`, keeping its span.
pub fn header_ident(map: &SourceMap, range: ast::Span) -> syn::Result<Ident> {
    syn::parse2(map.tokens(range))
}

struct Lowering<'a> {
    map: &'a SourceMap,
    nodes: Vec<Node>,
    errors: Option<syn::Error>,
}

impl Lowering<'_> {
    fn error(&mut self, e: syn::Error) {
        match &mut self.errors {
            Some(all) => all.combine(e),
            None => self.errors = Some(e),
        }
    }

    /// Lowers `root` and its descendants; an explicit stack keeps deep trees
    /// from overflowing the macro's own stack.
    fn node(&mut self, root: &ast::Node, parent: Option<usize>) {
        let mut stack = vec![(root, parent)];
        while let Some((node, parent)) = stack.pop() {
            let id = self.nodes.len();
            let lowered = self.lower_one(node, id, parent);
            self.nodes.push(lowered);
            if let Some(p) = parent {
                self.nodes[p].children.push(id);
            }
            stack.extend(node.children().iter().rev().map(|c| (c, Some(id))));
        }
        self.decide_runs();
    }

    fn lower_one(&mut self, node: &ast::Node, id: usize, parent: Option<usize>) -> Node {
        let kind = match &node.kind {
            ast::NodeKind::Control(c, _) => Kind::Control(*c),
            ast::NodeKind::Decorator(d, _) => Kind::Decorator(*d),
            ast::NodeKind::Condition(f) => Kind::Condition(self.expr(*f)),
            ast::NodeKind::Action(f) => Kind::Action(self.expr(*f)),
            ast::NodeKind::Subtree { tree, place } => Kind::Subtree {
                tree: self.path(tree.span),
                place: place.map(|p| self.expr(p)),
            },
        };
        let on_halted = node
            .hooks
            .iter()
            .find(|h| h.kind == ast::HookKind::OnHalted)
            .map(|h| self.expr(h.expr));
        let label = match (&node.label, &kind) {
            (Some(l), _) => l.text.clone(),
            (None, Kind::Condition(t) | Kind::Action(t)) => tidy(t),
            (None, Kind::Subtree { tree, .. }) => tidy(tree),
            (None, _) => self.map.text()[node.keyword.start..node.keyword.end].to_owned(),
        };
        let line = self.map.span_at(node.keyword.start).start().line as u32;
        let runs = match kind {
            Kind::Condition(_) => Runs::Never,
            Kind::Action(_) | Kind::Subtree { .. } => Runs::Typed,
            Kind::Control(_) | Kind::Decorator(_) => Runs::Never, // decided from the children below
        };
        Node {
            id,
            parent,
            kind,
            children: Vec::new(),
            label,
            line,
            on_halted,
            runs,
        }
    }

    /// A control node can run if any child can: children come after parents in
    /// pre-order, so one backward sweep settles every node.
    fn decide_runs(&mut self) {
        for i in (0..self.nodes.len()).rev() {
            let composite = matches!(self.nodes[i].kind, Kind::Control(_) | Kind::Decorator(_));
            if composite
                && self.nodes[i]
                    .children
                    .iter()
                    .any(|&c| self.nodes[c].runs == Runs::Typed)
            {
                self.nodes[i].runs = Runs::Typed;
            }
        }
    }

    /// A Rust expression, checked by syn, as the user's tokens in an invisible
    /// group so it keeps its precedence wherever it is pasted.
    fn expr(&mut self, f: ast::Fragment) -> TokenStream {
        let tokens = self.map.tokens(f.inner);
        if let Err(e) = syn::parse2::<syn::Expr>(tokens.clone()) {
            self.error(e);
        }
        TokenTree::Group(Group::new(Delimiter::None, tokens)).into_token_stream()
    }

    fn path(&mut self, range: ast::Span) -> TokenStream {
        let tokens = self.map.tokens(range);
        if let Err(e) = syn::parse2::<syn::Path>(tokens.clone()) {
            self.error(e);
        }
        tokens
    }
}

/// Renders tokens compactly for a label: `agent.explore(Mode::Solo)`, not
/// `agent . explore (Mode :: Solo)`.
pub fn tidy(tokens: &TokenStream) -> String {
    let mut out = String::new();
    tidy_into(tokens.clone(), &mut out);
    out
}

fn tidy_into(tokens: TokenStream, out: &mut String) {
    #[derive(PartialEq)]
    enum Prev {
        Start,
        Word,
        Op,
    }
    let mut prev = Prev::Start;
    // No space before the next token: after `.`, `::`, a unary operator or a
    // joint punctuation.
    let mut glue = true;
    let mut path_sep = false;
    let mut joined = false;
    for token in tokens {
        let (space, next_glue, next_prev) = match &token {
            TokenTree::Punct(p) => {
                let c = p.as_char();
                let joint = p.spacing() == proc_macro2::Spacing::Joint;
                if joined && c != ':' {
                    // The rest of a multi-character operator such as `&&`.
                    (false, joint, Prev::Op)
                } else if c == ':' && (joint || path_sep) {
                    let second = path_sep;
                    path_sep = joint;
                    (false, second || joint, Prev::Op)
                } else if matches!(c, '.' | ',' | ';' | '?' | ':') {
                    (
                        false,
                        c == '.',
                        if c == '?' { Prev::Word } else { Prev::Op },
                    )
                } else if matches!(c, '!' | '&' | '-' | '*') && prev != Prev::Word {
                    (!glue, true, Prev::Op)
                } else {
                    (!glue, joint, Prev::Op)
                }
            }
            TokenTree::Group(g) if g.delimiter() != Delimiter::Brace => {
                (!glue && prev != Prev::Word, false, Prev::Word)
            }
            _ => (!glue, false, Prev::Word),
        };
        if space {
            out.push(' ');
        }
        match &token {
            TokenTree::Group(g) => {
                let (open, close) = match g.delimiter() {
                    Delimiter::Parenthesis => ("(", ")"),
                    Delimiter::Brace => ("{ ", " }"),
                    Delimiter::Bracket => ("[", "]"),
                    Delimiter::None => ("", ""),
                };
                out.push_str(open);
                tidy_into(g.stream(), out);
                out.push_str(close);
            }
            other => out.push_str(&other.to_string()),
        }
        joined =
            matches!(&token, TokenTree::Punct(p) if p.spacing() == proc_macro2::Spacing::Joint);
        glue = next_glue;
        prev = next_prev;
    }
}

/// The span for tokens the macro adds around a user's fragment.
pub fn first_span(tokens: &TokenStream) -> Span {
    tokens
        .clone()
        .into_iter()
        .next()
        .map_or_else(Span::call_site, |t| match t {
            TokenTree::Group(g) => g.stream().into_iter().next().map_or(g.span(), |t| t.span()),
            t => t.span(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn labels_read_like_source() {
        assert_eq!(
            tidy(&quote!(agent.explore(Mode::Solo))),
            "agent.explore(Mode::Solo)"
        );
        assert_eq!(
            tidy(&quote!(agent.model_confidence > 0.7)),
            "agent.model_confidence > 0.7"
        );
        assert_eq!(tidy(&quote!(!a.ready && b[0])), "!a.ready && b[0]");
        assert_eq!(tidy(&quote!(a.go(1, &x))), "a.go(1, &x)");
        assert_eq!(tidy(&quote!(a.b()?.c)), "a.b()?.c");
    }
}
