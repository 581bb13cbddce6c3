//! Lowers the checked syntax tree to the form emission works on: nodes
//! numbered in pre-order, each Rust fragment as the user's own tokens, and
//! for each node whether it can ever return `Running`.

use crate::source_map::Source;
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
    /// The header's generics, split between the struct and the methods.
    pub generics: crate::generics::Split,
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
    /// Whether the label is the user's.
    pub labelled: bool,
    /// For the node of a `switch` arm, the arm's pattern (with its guard),
    /// tidied as labels are.
    pub arm: Option<String>,
    pub line: u32,
    /// The node's keyword, where errors about the node as a whole point.
    pub keyword: Span,
    pub hooks: Hooks,
    pub runs: Runs,
    /// Whether the node lies in a `switch` arm, where the arm's pattern
    /// bindings are in scope: its code stays inside the arm's `match`.
    pub in_arm: bool,
    /// The canonical text of the node's fragments, which names them in a
    /// `bt::dynamic` registry.
    pub keys: Keys,
}

/// A node's fragments as `bt_grammar::leaf_key` writes them.
#[derive(Default)]
pub struct Keys {
    /// The kind's expression (a leaf's, a switch's, a place's).
    pub expr: Option<String>,
    /// A switch's arm patterns.
    pub patterns: Vec<String>,
    /// Each hook's expression, in the order written.
    pub hooks: Vec<(ast::HookKind, String)>,
}

/// The expressions of a node's attributes (docs/semantics.md section 7).
#[derive(Default)]
pub struct Hooks {
    pub failure_if: Option<TokenStream>,
    pub success_if: Option<TokenStream>,
    pub skip_if: Option<TokenStream>,
    pub while_: Option<TokenStream>,
    pub on_success: Option<TokenStream>,
    pub on_failure: Option<TokenStream>,
    pub post: Option<TokenStream>,
    pub on_halted: Option<TokenStream>,
}

impl Hooks {
    /// Whether any guard decides if the node is ticked.
    pub fn has_guards(&self) -> bool {
        self.failure_if.is_some()
            || self.success_if.is_some()
            || self.skip_if.is_some()
            || self.while_.is_some()
    }

    /// Whether any hook runs after the node completes.
    pub fn has_completion_hooks(&self) -> bool {
        self.on_success.is_some() || self.on_failure.is_some() || self.post.is_some()
    }
}

/// What a node does, with the user's tokens.
pub enum Kind {
    Control(ast::Control),
    Decorator(ast::Decorator),
    /// The children are the arms' nodes, in order.
    Switch {
        expr: TokenStream,
        patterns: Vec<TokenStream>,
    },
    Condition(TokenStream),
    /// `inline` for actions inside `switch` arms, which may use the arm's bindings.
    Action {
        expr: TokenStream,
        inline: bool,
    },
    Task {
        expr: TokenStream,
        ty: TokenStream,
    },
    /// `control(EXPR)` and `decorator(EXPR)`: the user's node, of type `ty`.
    Custom {
        expr: TokenStream,
        ty: TokenStream,
        decorator: bool,
    },
    Builtin(ast::Builtin),
    Subtree {
        tree: TokenStream,
        place: Option<TokenStream>,
    },
}

/// How many actions one generated function types: a bit each in a `u128`.
pub const ACTIONS_PER_FUNCTION: u32 = 128;

/// Whether a node can return `Running`.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
pub enum Runs {
    /// Never: it needs no state, and its parent needs no cursor for it.
    Never,
    /// Decided by the types of its actions: a constant `__BT_RUNS_{id}` says.
    Typed,
    /// Always possible.
    Always,
}

impl Tree {
    /// The id after the last node of the subtree at `id`: nodes are
    /// numbered in pre-order, so the subtree ends at its last descendant.
    pub fn subtree_end(&self, id: usize) -> usize {
        let mut last = id;
        while let Some(&c) = self.nodes[last].children.last() {
            last = c;
        }
        last + 1
    }

    /// The `subtree` nodes, in pre-order.
    pub fn subtrees(&self) -> impl Iterator<Item = &Node> {
        self.nodes
            .iter()
            .filter(|n| matches!(n.kind, Kind::Subtree { .. }))
    }

    /// The number of each action whose type decides something (whether the
    /// nodes above it can run, what the typed lints find), by node id:
    /// numbered in pre-order, [`ACTIONS_PER_FUNCTION`] to a generated
    /// function that returns their types. A tree generic over types has
    /// none (stable Rust allows no generic expression in a type).
    pub fn typed_actions(&self) -> Vec<Option<u32>> {
        let mut next = 0;
        (self.nodes.iter())
            .map(|n| match n.kind {
                Kind::Action { inline: false, .. } if n.runs == Runs::Typed => {
                    next += 1;
                    Some(next - 1)
                }
                _ => None,
            })
            .collect()
    }

    /// The `task` nodes, in pre-order.
    pub fn tasks(&self) -> impl Iterator<Item = &Node> {
        self.nodes
            .iter()
            .filter(|n| matches!(n.kind, Kind::Task { .. }))
    }

    /// The custom `control` and `decorator` nodes, in pre-order.
    pub fn customs(&self) -> impl Iterator<Item = &Node> {
        self.nodes
            .iter()
            .filter(|n| matches!(n.kind, Kind::Custom { .. }))
    }

    /// Whether the tree's own nodes can yield (TICK-2).
    pub fn own_yields(&self) -> bool {
        self.nodes.iter().any(yields)
    }
}

/// SEQM-3, REP-2, RETRY-2: the nodes that return `Running` after a child
/// completed synchronously, to let the caller interrupt them.
pub fn yields(node: &Node) -> bool {
    use ast::{Count, Decorator};
    if !crate::emit::kind_of(&node.kind).info().yields {
        return false;
    }
    // A kind that yields does so only where another child or round follows.
    match &node.kind {
        Kind::Control(ast::Control::SequenceWithMemory) => node.children.len() > 1,
        Kind::Decorator(Decorator::Repeat(c) | Decorator::Retry(c)) => match c {
            Count::Times(n) => *n > 1,
            Count::Forever => true,
        },
        _ => false,
    }
}

/// Lowers one tree whose root was valid; Rust fragments that are not valid
/// Rust are reported at their own tokens.
pub fn lower(tree: &ast::Tree, root: &ast::Node, map: &dyn Source) -> syn::Result<Tree> {
    let mut lowering = Lowering {
        map,
        nodes: Vec::new(),
        errors: None,
        lexed: Default::default(),
    };
    lowering.node(root, None);
    lowering.decide_runs(&crate::lints::never_running(tree));
    let context = map.tokens(tree.context);
    if let Err(e) = syn::parse2::<syn::Type>(context.clone()) {
        lowering.error(map.fragment_error(tree.context, e));
    }
    let generics = lowering.generics(tree, &context);
    if let Some(e) = lowering.errors {
        return Err(e);
    }
    let mut nodes = lowering.nodes;
    if generics.has_types || generics.carries() {
        for n in &mut nodes {
            if n.runs == Runs::Typed {
                n.runs = Runs::Always;
            }
        }
    }
    Ok(Tree {
        docs: tree.docs.iter().map(|d| d.text.clone()).collect(),
        vis: tree.vis.map(|v| map.tokens(v)).unwrap_or_default(),
        name: header_ident(map, tree.name.span)?,
        binding: header_ident(map, tree.binding.span)?,
        context,
        generics,
        nodes,
    })
}

/// The header's generics and where clause as syn reads them; `None` (after
/// reporting it) when they are not valid Rust.
pub fn header_generics(tree: &ast::Tree, map: &dyn Source) -> syn::Result<syn::Generics> {
    let mut generics = match tree.generics {
        Some(g) => {
            syn::parse2::<syn::Generics>(map.tokens(g)).map_err(|e| map.fragment_error(g, e))?
        }
        None => syn::Generics::default(),
    };
    if let Some(w) = tree.where_clause {
        let clause =
            syn::parse2::<syn::WhereClause>(map.tokens(w)).map_err(|e| map.fragment_error(w, e))?;
        generics.where_clause = Some(clause);
    }
    Ok(generics)
}

/// The identifier token at `range`, keeping its span.
pub fn header_ident(map: &dyn Source, range: ast::Span) -> syn::Result<Ident> {
    syn::parse2(map.tokens(range))
}

struct Lowering<'a> {
    map: &'a dyn Source,
    nodes: Vec<Node>,
    errors: Option<syn::Error>,
    /// Each fragment's tokens, lexed once: a node's label and its code
    /// both read them.
    lexed: std::cell::RefCell<std::collections::HashMap<(usize, usize), TokenStream>>,
}

impl Lowering<'_> {
    /// The tokens of `range`, from the source the first time.
    fn tokens(&self, range: ast::Span) -> TokenStream {
        let key = (range.start, range.end);
        if let Some(tokens) = self.lexed.borrow().get(&key) {
            return tokens.clone();
        }
        let tokens = self.map.tokens(range);
        self.lexed.borrow_mut().insert(key, tokens.clone());
        tokens
    }

    /// Splits the header's generics by what the state's types mention, and
    /// reports a parameter that neither the context nor the state uses.
    fn generics(&mut self, tree: &ast::Tree, context: &TokenStream) -> crate::generics::Split {
        let generics = match header_generics(tree, self.map) {
            Ok(g) => g,
            Err(e) => {
                self.error(e);
                return crate::generics::Split::default();
            }
        };
        let state: Vec<&TokenStream> = self
            .nodes
            .iter()
            .filter_map(|n| match &n.kind {
                Kind::Task { ty, .. } | Kind::Custom { ty, .. } => Some(ty),
                Kind::Subtree { tree, .. } => Some(tree),
                _ => None,
            })
            .collect();
        let split = crate::generics::Split::new(&generics, &state);
        let mut in_context = std::collections::BTreeSet::new();
        crate::generics::idents(context, &mut in_context);
        for (name, param) in split.method_names() {
            if !in_context.contains(&name) {
                self.error(syn::Error::new_spanned(
                    param,
                    format!(
                        "the parameter `{name}` is not used: a tree's parameters must appear in its context's type or in the type of a task or subtree"
                    ),
                ));
            }
        }
        split
    }

    fn error(&mut self, e: syn::Error) {
        match &mut self.errors {
            Some(all) => all.combine(e),
            None => self.errors = Some(e),
        }
    }

    /// Lowers `root` and its descendants; an explicit stack keeps deep trees
    /// from overflowing the macro's own stack.
    fn node(&mut self, root: &ast::Node, parent: Option<usize>) {
        let mut stack = vec![(root, parent, false)];
        while let Some((node, parent, in_switch)) = stack.pop() {
            let id = self.nodes.len();
            let lowered = self.lower_one(node, id, parent, in_switch);
            self.nodes.push(lowered);
            if let Some(p) = parent {
                self.nodes[p].children.push(id);
            }
            let arms = matches!(node.kind, ast::NodeKind::Switch { .. });
            stack.extend(
                node.child_nodes()
                    .into_iter()
                    .rev()
                    .map(|c| (c, Some(id), in_switch || arms)),
            );
        }
        self.name_arms();
    }

    /// One node on its own: links to children and the facts that need the
    /// whole tree (arm patterns, `runs`) are filled in by the caller.
    fn lower_one(
        &mut self,
        node: &ast::Node,
        id: usize,
        parent: Option<usize>,
        in_switch: bool,
    ) -> Node {
        // The kind's fragments are checked before the hooks': errors are
        // reported in the order they are found.
        let kind = self.kind(node, in_switch);
        let hooks = self.hooks(&node.hooks);
        Node {
            id,
            parent,
            kind,
            children: Vec::new(),
            label: self.label(node),
            labelled: node.label.is_some(),
            arm: None,
            line: self.map.line(node.keyword.start),
            keyword: self.map.span_at(node.keyword.start),
            hooks,
            runs: Runs::Never,
            in_arm: in_switch,
            keys: self.keys(node),
        }
    }

    /// The canonical text of `node`'s fragments, from the source's text
    /// (a `.bt` file's expressions are wrapped for their error positions).
    fn keys(&self, node: &ast::Node) -> Keys {
        let text = |f: ast::Span| bt_grammar::leaf_key(&self.map.text()[f.start..f.end]);
        let expr = match &node.kind {
            ast::NodeKind::Condition(f)
            | ast::NodeKind::Action(f)
            | ast::NodeKind::Task(f)
            | ast::NodeKind::CustomControl(f, _)
            | ast::NodeKind::CustomDecorator(f, _)
            | ast::NodeKind::Switch { expr: f, .. }
            | ast::NodeKind::Subtree { place: Some(f), .. } => Some(text(f.inner)),
            _ => None,
        };
        let patterns = match &node.kind {
            ast::NodeKind::Switch { arms, .. } => arms.iter().map(|a| text(a.pattern)).collect(),
            _ => Vec::new(),
        };
        let hooks = node
            .hooks
            .iter()
            .map(|h| (h.kind, text(h.expr.inner)))
            .collect();
        Keys {
            expr,
            patterns,
            hooks,
        }
    }

    /// The node's kind with its fragments checked; an action in a `switch`
    /// arm is inlined because it may use the arm's bindings.
    fn kind(&mut self, node: &ast::Node, in_switch: bool) -> Kind {
        match &node.kind {
            ast::NodeKind::Control(c, _) => Kind::Control(*c),
            ast::NodeKind::Decorator(d, _) => Kind::Decorator(*d),
            ast::NodeKind::Switch { expr, arms } => Kind::Switch {
                expr: self.expr(*expr),
                patterns: arms.iter().map(|a| self.pattern(a.pattern)).collect(),
            },
            ast::NodeKind::Condition(f) => Kind::Condition(self.value(*f)),
            ast::NodeKind::Action(f) => Kind::Action {
                expr: self.value(*f),
                inline: in_switch,
            },
            ast::NodeKind::Task(f) => {
                let expr = self.value(*f);
                let ty = self.value_type(*f, "task");
                Kind::Task { expr, ty }
            }
            ast::NodeKind::CustomControl(f, _) | ast::NodeKind::CustomDecorator(f, _) => {
                let decorator = matches!(node.kind, ast::NodeKind::CustomDecorator(..));
                if in_switch {
                    self.error(syn::Error::new(
                        self.map.span_at(node.keyword.start),
                        format!(
                            "`{}(...)` cannot be inside a `switch` arm: its children are ticked from the node's own code, where the arm's bindings are not in scope",
                            node.keyword_text()
                        ),
                    ));
                }
                Kind::Custom {
                    expr: self.value(*f),
                    ty: self.value_type(*f, node.keyword_text()),
                    decorator,
                }
            }
            ast::NodeKind::Builtin(b) => Kind::Builtin(*b),
            ast::NodeKind::Subtree { tree, place } => Kind::Subtree {
                tree: self.path(tree.span),
                place: place.map(|p| self.expr(p)),
            },
        }
    }

    /// The node's attributes by name, so emission asks for a hook rather
    /// than searching a list.
    fn hooks(&mut self, attributes: &[ast::Hook]) -> Hooks {
        let mut hooks = Hooks::default();
        for h in attributes {
            let e = Some(self.value(h.expr));
            match h.kind {
                ast::HookKind::FailureIf => hooks.failure_if = e,
                ast::HookKind::SuccessIf => hooks.success_if = e,
                ast::HookKind::SkipIf => hooks.skip_if = e,
                ast::HookKind::While => hooks.while_ = e,
                ast::HookKind::OnSuccess => hooks.on_success = e,
                ast::HookKind::OnFailure => hooks.on_failure = e,
                ast::HookKind::Post => hooks.post = e,
                ast::HookKind::OnHalted => hooks.on_halted = e,
            }
        }
        hooks
    }

    /// The user's label, or else the node as written, so an unlabelled node
    /// still reads like its source in traces and diagrams.
    fn label(&self, node: &ast::Node) -> String {
        match (&node.label, &node.kind) {
            (Some(l), _) => l.text.clone(),
            // The fragments' own tokens, not what `located` wraps them in.
            (
                None,
                ast::NodeKind::Condition(f)
                | ast::NodeKind::Action(f)
                | ast::NodeKind::Task(f)
                | ast::NodeKind::CustomControl(f, _)
                | ast::NodeKind::CustomDecorator(f, _),
            ) => tidy(&self.tokens(f.inner)),
            (None, ast::NodeKind::Subtree { tree, .. }) => tidy(&self.tokens(tree.span)),
            (None, ast::NodeKind::Switch { expr, .. }) => {
                format!("switch({})", tidy(&self.tokens(expr.inner)))
            }
            (None, _) => {
                // The keyword with its parameters, as written: `repeat(3)`, `timeout(2s)`.
                let kw = node.keyword.start;
                let rest = &self.map.text()[kw..node.span.end];
                let head = rest[..rest.find('{').unwrap_or(rest.len())].trim_end();
                tidy(&self.tokens(bt_grammar::Span::new(kw, kw + head.len())))
            }
        }
    }

    /// Gives each `switch` arm's node its pattern; the children are the
    /// arms' nodes, in order.
    fn name_arms(&mut self) {
        for i in 0..self.nodes.len() {
            let Kind::Switch { patterns, .. } = &self.nodes[i].kind else {
                continue;
            };
            let arms: Vec<(usize, String)> = self.nodes[i]
                .children
                .iter()
                .zip(patterns)
                .map(|(&c, p)| (c, tidy(p)))
                .collect();
            for (c, pattern) in arms {
                self.nodes[c].arm = Some(pattern);
            }
        }
    }

    /// Whether each node can return `Running`; children come after parents
    /// in pre-order, so one backward sweep settles every node.
    fn decide_runs(&mut self, never: &[bool]) {
        for i in (0..self.nodes.len()).rev() {
            let child_runs = self.nodes[i]
                .children
                .iter()
                .map(|&c| self.nodes[c].runs)
                .max()
                .unwrap_or(Runs::Never);
            let node = &self.nodes[i];
            let runs = match (crate::emit::kind_of(&node.kind).info().runs, &node.kind) {
                // What the catalogue's row cannot say: `sleep(0)` finishes at
                // once, and an action in a `switch` arm has no function whose
                // type would decide it.
                (_, Kind::Builtin(ast::Builtin::Sleep(0))) => Runs::Never,
                (_, Kind::Action { inline: true, .. }) => Runs::Always,
                (bt_nodes::Runs::Never, _) => Runs::Never,
                (bt_nodes::Runs::Always, _) => Runs::Always,
                _ if yields(node) => Runs::Always,
                (_, Kind::Action { .. } | Kind::Subtree { .. }) => Runs::Typed,
                _ => child_runs,
            };
            // The status sets know more: a child past one that always ends
            // its parent is never ticked, so its running cannot reach here.
            let runs = if never.get(i) == Some(&true) {
                Runs::Never
            } else {
                runs
            };
            self.nodes[i].runs = runs;
        }
    }

    /// A Rust expression, checked by syn, as the user's tokens in an invisible
    /// group so it keeps its precedence wherever it is pasted.
    fn expr(&mut self, f: ast::Fragment) -> TokenStream {
        let tokens = self.tokens(f.inner);
        if let Err(e) = syn::parse2::<syn::Expr>(tokens.clone()) {
            let e = self.map.fragment_error(f.inner, e);
            self.error(e);
        }
        TokenTree::Group(Group::new(Delimiter::None, tokens)).into_token_stream()
    }

    /// An expression used by value (a condition, an action, a guard, a hook,
    /// a task): as `expr`, and located for errors rustc finds inside it.
    fn value(&mut self, f: ast::Fragment) -> TokenStream {
        let tokens = self.expr(f);
        self.map.located(f.inner, tokens)
    }

    /// A `match` arm's pattern, with its `if` guard, checked by syn.
    fn pattern(&mut self, range: ast::Span) -> TokenStream {
        let tokens = self.tokens(range);
        let parsed = syn::parse::Parser::parse2(
            |input: syn::parse::ParseStream| {
                syn::Pat::parse_multi_with_leading_vert(input)?;
                if input.peek(syn::Token![if]) {
                    input.parse::<syn::Token![if]>()?;
                    input.parse::<syn::Expr>()?;
                }
                Ok(())
            },
            tokens.clone(),
        );
        if let Err(e) = parsed {
            let e = self.map.fragment_error(range, e);
            self.error(e);
        }
        tokens
    }

    /// The type a `task(EXPR)` stores, read off the expression: `Type`,
    /// `Type { .. }` or `Type::constructor(..)`. The struct field needs a
    /// type the macro can write, and rustc checks that EXPR has it.
    /// The type of the value a `task`, `control` or `decorator` expression
    /// builds, read off the expression: `Type::new(..)`, `Type { .. }`, `Type`.
    fn value_type(&mut self, f: ast::Fragment, keyword: &str) -> TokenStream {
        let tokens = self.tokens(f.inner);
        let Ok(expr) = syn::parse2::<syn::Expr>(tokens.clone()) else {
            return quote::quote!(());
        };
        let ty = match &expr {
            syn::Expr::Path(p) => Some(p.path.clone()),
            syn::Expr::Struct(s) => Some(s.path.clone()),
            syn::Expr::Call(call) => match &*call.func {
                syn::Expr::Path(p) if p.path.segments.len() > 1 => {
                    let mut path = p.path.clone();
                    path.segments.pop();
                    path.segments.pop_punct();
                    Some(path)
                }
                _ => None,
            },
            _ => None,
        };
        match ty {
            Some(path) => path.into_token_stream(),
            None => {
                let e = syn::Error::new_spanned(
                    &tokens,
                    format!(
                        "cannot tell this {keyword}'s type: write `{keyword}(Type::new(..))`, `{keyword}(Type {{ .. }})` or `{keyword}(Type)`"
                    ),
                );
                let e = self.map.fragment_error(f.inner, e);
                self.error(e);
                quote::quote!(())
            }
        }
    }

    fn path(&mut self, range: ast::Span) -> TokenStream {
        let tokens = self.tokens(range);
        if let Err(e) = syn::parse2::<syn::Path>(tokens.clone()) {
            let e = self.map.fragment_error(range, e);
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
    let mut spacer = Spacer::new();
    for token in tokens {
        if spacer.space_before(&token) {
            out.push(' ');
        }
        write_token(&token, out);
    }
}

/// A token as text; a group's contents are tidied on their own, since
/// spacing restarts inside delimiters.
fn write_token(token: &TokenTree, out: &mut String) {
    match token {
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
}

/// What the last token was, as far as spacing cares.
#[derive(PartialEq)]
enum Prev {
    Start,
    Word,
    Op,
}

/// What the tokens written so far say about the space before the next:
/// whether one goes there depends on more than the token before it.
struct Spacer {
    prev: Prev,
    /// No space before the next token: after `.`, `::`, a unary operator or
    /// a joint punctuation.
    glue: bool,
    /// The last token was the first `:` of a `::`.
    path_sep: bool,
    /// The last token was joint punctuation, so this one continues its
    /// operator.
    joined: bool,
    /// The operator being written starts with `.`: a range (`..`, `..=`)
    /// binds tightly to what follows, as in `1..=3`.
    range: bool,
}

impl Spacer {
    fn new() -> Self {
        Spacer {
            prev: Prev::Start,
            glue: true,
            path_sep: false,
            joined: false,
            range: false,
        }
    }

    /// Whether `token` is written after a space; it then counts as written.
    fn space_before(&mut self, token: &TokenTree) -> bool {
        let (space, next_glue, next_prev) = match token {
            TokenTree::Punct(p) => self.punct(p),
            TokenTree::Group(g) if g.delimiter() != Delimiter::Brace => {
                (!self.glue && self.prev != Prev::Word, false, Prev::Word)
            }
            _ => (!self.glue, false, Prev::Word),
        };
        self.joined =
            matches!(token, TokenTree::Punct(p) if p.spacing() == proc_macro2::Spacing::Joint);
        self.glue = next_glue;
        self.prev = next_prev;
        space
    }

    /// Punctuation decides most of the spacing: whether it is part of a
    /// longer operator, a path, a separator or a unary operator. Returns the
    /// space before it, the glue after it and what it counts as.
    fn punct(&mut self, p: &proc_macro2::Punct) -> (bool, bool, Prev) {
        let c = p.as_char();
        let joint = p.spacing() == proc_macro2::Spacing::Joint;
        if !self.joined {
            self.range = c == '.';
        }
        if self.joined && c != ':' {
            // The rest of a multi-character operator such as `&&`.
            (false, joint || self.range, Prev::Op)
        } else if c == ':' && (joint || self.path_sep) {
            let second = self.path_sep;
            self.path_sep = joint;
            (false, second || joint, Prev::Op)
        } else if matches!(c, '.' | ',' | ';' | '?' | ':') {
            (
                // Only a rest pattern after a comma: `[a, ..]`.
                c == '.' && !self.glue && self.prev == Prev::Op,
                c == '.',
                if c == '?' { Prev::Word } else { Prev::Op },
            )
        } else if matches!(c, '!' | '&' | '-' | '*') && self.prev != Prev::Word {
            (!self.glue, true, Prev::Op)
        } else {
            (!self.glue, joint, Prev::Op)
        }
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

    #[test]
    fn patterns_read_like_source() {
        for (pattern, text) in [
            (quote!(Mood::Angry), "Mood::Angry"),
            (quote!(Mood::Angry | Mood::Calm), "Mood::Angry | Mood::Calm"),
            (
                quote!(Mode::Rescue { urgent } if urgent),
                "Mode::Rescue { urgent } if urgent",
            ),
            (quote!(Some(n) if n > 3), "Some(n) if n > 3"),
            (quote!(1..=3), "1..=3"),
            (quote!((0, _)), "(0, _)"),
            (quote!(x @ 1..=5), "x @ 1..=5"),
            (quote!(-1), "-1"),
            (quote!(&[a, ..]), "&[a, ..]"),
            (quote!(Point { x, .. }), "Point { x, .. }"),
            (quote!(a..b), "a..b"),
            (quote!("go"), "\"go\""),
            (quote!(_), "_"),
        ] {
            assert_eq!(tidy(&pattern), text);
        }
    }
}
