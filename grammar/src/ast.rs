//! The syntax tree of a `bt!` block or `.bt` file. Every piece carries the
//! byte range of the text it came from, so errors and Rust fragments can be
//! mapped back to the user's tokens.

/// A byte range in the parsed text.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The range `start..end`.
    pub const fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    /// The text this span covers.
    pub fn text(self, source: &str) -> &str {
        &source[self.start..self.end]
    }
}

/// Everything in one `bt!` block or `.bt` file.
#[derive(Clone, PartialEq, Debug)]
pub struct File {
    /// The trees, in source order.
    pub trees: Vec<Tree>,
}

/// A name written in the source.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Ident {
    /// The name as written.
    pub text: String,
    /// Where it is written.
    pub span: Span,
}

/// `VIS? tree NAME(BINDING: TYPE) { ROOT }`, with its doc comments.
#[derive(Clone, PartialEq, Debug)]
pub struct Tree {
    /// Doc comments, in order: they become the struct's docs.
    pub docs: Vec<Doc>,
    /// The visibility (`pub`, `pub(crate)`, ...), if any.
    pub vis: Option<Span>,
    /// The tree's name: the generated struct's name.
    pub name: Ident,
    /// The name the tree's Rust fragments use for the context.
    pub binding: Ident,
    /// The context type's text.
    pub context: Span,
    /// The root node; `None` when the body had errors (reported separately).
    pub root: Option<Node>,
    /// The whole tree definition.
    pub span: Span,
}

/// One line of documentation.
#[derive(Clone, PartialEq, Debug)]
pub struct Doc {
    /// The documentation text, unescaped.
    pub text: String,
    /// Where it is written.
    pub span: Span,
}

/// A node with its label and hooks.
#[derive(Clone, PartialEq, Debug)]
pub struct Node {
    /// `"text": NODE`.
    pub label: Option<Label>,
    /// Attributes such as `#[on_halted(EXPR)]`.
    pub hooks: Vec<Hook>,
    /// What the node does.
    pub kind: NodeKind,
    /// The node's keyword.
    pub keyword: Span,
    /// The node without its label and hooks.
    pub span: Span,
}

/// A node's label.
#[derive(Clone, PartialEq, Debug)]
pub struct Label {
    /// The label, unescaped.
    pub text: String,
    /// The string literal.
    pub span: Span,
}

/// A parenthesized Rust fragment, opaque to the grammar.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Fragment {
    /// The fragment's text without the parentheses.
    pub inner: Span,
    /// The fragment with its parentheses, where it has them.
    pub outer: Span,
}

/// A hook attribute on a node (SEMANTICS section 7).
#[derive(Clone, PartialEq, Debug)]
pub struct Hook {
    /// Which hook.
    pub kind: HookKind,
    /// The Rust expression it evaluates.
    pub expr: Fragment,
    /// The whole attribute.
    pub span: Span,
}

/// The hooks the DSL knows.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum HookKind {
    /// `#[on_halted(EXPR)]`: runs when the node is halted while running (HOOK-1).
    OnHalted,
}

impl HookKind {
    /// The attribute's name.
    pub const fn name(self) -> &'static str {
        match self {
            HookKind::OnHalted => "on_halted",
        }
    }
}

/// The kinds of node.
#[derive(Clone, PartialEq, Debug)]
pub enum NodeKind {
    /// A node with one or more children.
    Control(Control, Vec<Node>),
    /// A node with exactly one child.
    Decorator(Decorator, Box<Node>),
    /// `condition(EXPR)`.
    Condition(Fragment),
    /// `action(EXPR)`.
    Action(Fragment),
    /// `subtree(NAME)` or `subtree(NAME, PLACE)`.
    Subtree {
        /// The other tree's name or path.
        tree: Ident,
        /// The part of the context it runs on.
        place: Option<Fragment>,
    },
}

/// Control nodes with several children.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Control {
    /// `sequence` (SEQ-1).
    Sequence,
    /// `sequence_with_memory` (SEQM-1).
    SequenceWithMemory,
    /// `reactive_sequence` (RSEQ-1).
    ReactiveSequence,
    /// `fallback` or `selector` (FB-1).
    Fallback,
    /// `reactive_fallback` (RFB-1).
    ReactiveFallback,
}

impl Control {
    /// The canonical keyword.
    pub const fn keyword(self) -> &'static str {
        match self {
            Control::Sequence => "sequence",
            Control::SequenceWithMemory => "sequence_with_memory",
            Control::ReactiveSequence => "reactive_sequence",
            Control::Fallback => "fallback",
            Control::ReactiveFallback => "reactive_fallback",
        }
    }
}

/// Decorators: nodes with exactly one child.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Decorator {
    /// `inverter` (INV-1).
    Inverter,
    /// `force_success` (FORCE-1).
    ForceSuccess,
    /// `force_failure` (FORCE-1).
    ForceFailure,
}

impl Decorator {
    /// The keyword.
    pub const fn keyword(self) -> &'static str {
        match self {
            Decorator::Inverter => "inverter",
            Decorator::ForceSuccess => "force_success",
            Decorator::ForceFailure => "force_failure",
        }
    }
}

impl Node {
    /// The node's children, in order.
    pub fn children(&self) -> &[Node] {
        match &self.kind {
            NodeKind::Control(_, children) => children,
            NodeKind::Decorator(_, child) => core::slice::from_ref(child),
            _ => &[],
        }
    }

    /// The DSL keyword of the node's kind.
    pub fn keyword_text(&self) -> &'static str {
        match &self.kind {
            NodeKind::Control(c, _) => c.keyword(),
            NodeKind::Decorator(d, _) => d.keyword(),
            NodeKind::Condition(_) => "condition",
            NodeKind::Action(_) => "action",
            NodeKind::Subtree { .. } => "subtree",
        }
    }
}
