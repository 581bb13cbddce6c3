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
    /// The generic parameters, `<` and `>` included, as written after the
    /// name (`<'w, B: Brain + 'w>`); `None` for a tree without.
    pub generics: Option<Span>,
    /// The where clause, `where` included (`where B: Clone`); `None` for a
    /// tree without.
    pub where_clause: Option<Span>,
    /// The lints `#[allow(..)]` before the tree silences in all of it.
    pub allows: Vec<Allow>,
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
    /// The lints `#[allow(..)]` silences on this node and below it.
    pub allows: Vec<Allow>,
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

/// A lint named by `#[allow(..)]`.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Allow {
    /// The lint's name.
    pub name: String,
    /// The attribute.
    pub span: Span,
}

/// A hook attribute on a node (semantics section 7).
#[derive(Clone, PartialEq, Debug)]
pub struct Hook {
    /// Which hook.
    pub kind: HookKind,
    /// The Rust expression it evaluates.
    pub expr: Fragment,
    /// The whole attribute.
    pub span: Span,
}

/// The hooks the DSL knows (semantics section 7).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum HookKind {
    /// `#[failure_if(EXPR)]`: while idle, true returns Failure without ticking (GUARD-1).
    FailureIf,
    /// `#[success_if(EXPR)]`: while idle, true returns Success without ticking (GUARD-1).
    SuccessIf,
    /// `#[skip_if(EXPR)]`: while idle, true returns Skipped without ticking (GUARD-1).
    SkipIf,
    /// `#[while_(EXPR)]`: false skips an idle node and halts a running one (GUARD-2).
    While,
    /// `#[on_success(EXPR)]`: runs after the node succeeds (HOOK-1).
    OnSuccess,
    /// `#[on_failure(EXPR)]`: runs after the node fails (HOOK-1).
    OnFailure,
    /// `#[post(EXPR)]`: runs after the node succeeds or fails (HOOK-1).
    Post,
    /// `#[on_halted(EXPR)]`: runs when the node is halted while running (HOOK-1).
    OnHalted,
}

impl HookKind {
    /// Every hook, in the order guards are evaluated, then the others.
    pub const ALL: [HookKind; 8] = [
        HookKind::FailureIf,
        HookKind::SuccessIf,
        HookKind::SkipIf,
        HookKind::While,
        HookKind::OnSuccess,
        HookKind::OnFailure,
        HookKind::Post,
        HookKind::OnHalted,
    ];

    /// The attribute's name.
    pub const fn name(self) -> &'static str {
        match self {
            HookKind::FailureIf => "failure_if",
            HookKind::SuccessIf => "success_if",
            HookKind::SkipIf => "skip_if",
            HookKind::While => "while_",
            HookKind::OnSuccess => "on_success",
            HookKind::OnFailure => "on_failure",
            HookKind::Post => "post",
            HookKind::OnHalted => "on_halted",
        }
    }

    /// True for the hooks that decide whether the node is ticked at all.
    pub const fn is_guard(self) -> bool {
        matches!(
            self,
            HookKind::FailureIf | HookKind::SuccessIf | HookKind::SkipIf | HookKind::While
        )
    }
}

/// The kinds of node.
#[derive(Clone, PartialEq, Debug)]
pub enum NodeKind {
    /// A node with one or more children.
    Control(Control, Vec<Node>),
    /// A node with exactly one child.
    Decorator(Decorator, Box<Node>),
    /// `switch(EXPR) { PATTERN => NODE ... }` (SW-1).
    Switch {
        /// The expression matched on every tick.
        expr: Fragment,
        /// The arms, in order.
        arms: Vec<Arm>,
    },
    /// `control(EXPR) { CHILDREN }`: the user's control node, built by EXPR (CUSTOM-1).
    CustomControl(Fragment, Vec<Node>),
    /// `decorator(EXPR) { CHILD }`: the user's decorator, built by EXPR (CUSTOM-1).
    CustomDecorator(Fragment, Box<Node>),
    /// `condition(EXPR)`.
    Condition(Fragment),
    /// `action(EXPR)`.
    Action(Fragment),
    /// `task(EXPR)`: a stateful action built once (LEAF-3).
    Task(Fragment),
    /// `always_success`, `always_failure` and `sleep(D)` (LEAF-4).
    Builtin(Builtin),
    /// `subtree(NAME)` or `subtree(NAME, PLACE)`.
    Subtree {
        /// The other tree's name or path.
        tree: Ident,
        /// The part of the context it runs on.
        place: Option<Fragment>,
    },
}

/// One arm of a `switch`.
#[derive(Clone, PartialEq, Debug)]
pub struct Arm {
    /// The Rust pattern, with its `if` guard if any.
    pub pattern: Span,
    /// The node the arm runs.
    pub node: Node,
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
    /// `parallel(success = S, failure = F)` (PAR-1); thresholds resolved to counts.
    Parallel {
        /// Successes that make the node succeed.
        success: usize,
        /// Failures that make the node fail.
        failure: usize,
        /// Whether the success threshold was written negative: BT.CPP then
        /// counts skipped children toward it.
        success_relative: bool,
    },
    /// `parallel_all(max_failures = M)` (PALL-1); resolved to a count.
    ParallelAll {
        /// Failures that make the node fail once every child is done.
        max_failures: usize,
    },
    /// `if_then_else { c then [else] }` (ITE-1).
    IfThenElse,
    /// `while_do_else { c do [else] }` (WDE-1).
    WhileDoElse,
}

impl Control {
    /// The catalogue's kind.
    pub const fn kind(self) -> bt_nodes::NodeKind {
        use bt_nodes::NodeKind as K;
        match self {
            Control::Sequence => K::Sequence,
            Control::SequenceWithMemory => K::SequenceWithMemory,
            Control::ReactiveSequence => K::ReactiveSequence,
            Control::Fallback => K::Fallback,
            Control::ReactiveFallback => K::ReactiveFallback,
            Control::Parallel { .. } => K::Parallel,
            Control::ParallelAll { .. } => K::ParallelAll,
            Control::IfThenElse => K::IfThenElse,
            Control::WhileDoElse => K::WhileDoElse,
        }
    }

    /// The canonical keyword.
    pub const fn keyword(self) -> &'static str {
        self.kind().keyword()
    }
}

/// How many times `repeat` or `retry` goes round.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Count {
    /// `repeat(N)`, `retry(N)`.
    Times(u64),
    /// `repeat(forever)`, `retry(forever)`.
    Forever,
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
    /// `repeat(N)` (REP-1).
    Repeat(Count),
    /// `retry(N)` (RETRY-1).
    Retry(Count),
    /// `keep_running_until_failure` (KRUF-1).
    KeepRunningUntilFailure,
    /// `run_once` / `run_once(then_skip = false)` (ONCE-1).
    RunOnce {
        /// Whether later ticks return Skipped (true) or the stored result.
        then_skip: bool,
    },
    /// `delay(D)`, in milliseconds (DELAY-1).
    Delay(u64),
    /// `timeout(D)`, in milliseconds (TIMEOUT-1).
    Timeout(u64),
}

impl Decorator {
    /// The catalogue's kind.
    pub const fn kind(self) -> bt_nodes::NodeKind {
        use bt_nodes::NodeKind as K;
        match self {
            Decorator::Inverter => K::Inverter,
            Decorator::ForceSuccess => K::ForceSuccess,
            Decorator::ForceFailure => K::ForceFailure,
            Decorator::Repeat(_) => K::Repeat,
            Decorator::Retry(_) => K::Retry,
            Decorator::KeepRunningUntilFailure => K::KeepRunningUntilFailure,
            Decorator::RunOnce { .. } => K::RunOnce,
            Decorator::Delay(_) => K::Delay,
            Decorator::Timeout(_) => K::Timeout,
        }
    }

    /// The keyword.
    pub const fn keyword(self) -> &'static str {
        self.kind().keyword()
    }

    /// True for decorators that read the context's clock.
    pub const fn is_timed(self) -> bool {
        matches!(self, Decorator::Delay(_) | Decorator::Timeout(_))
    }
}

/// Leaves built into the DSL (LEAF-4).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Builtin {
    /// `always_success`.
    AlwaysSuccess,
    /// `always_failure`.
    AlwaysFailure,
    /// `sleep(D)`, in milliseconds.
    Sleep(u64),
}

impl Builtin {
    /// The catalogue's kind.
    pub const fn kind(self) -> bt_nodes::NodeKind {
        match self {
            Builtin::AlwaysSuccess => bt_nodes::NodeKind::AlwaysSuccess,
            Builtin::AlwaysFailure => bt_nodes::NodeKind::AlwaysFailure,
            Builtin::Sleep(_) => bt_nodes::NodeKind::Sleep,
        }
    }

    /// The keyword.
    pub const fn keyword(self) -> &'static str {
        self.kind().keyword()
    }
}

impl Node {
    /// The node's children, in order.
    pub fn children(&self) -> &[Node] {
        match &self.kind {
            NodeKind::Control(_, children) | NodeKind::CustomControl(_, children) => children,
            NodeKind::Decorator(_, child) | NodeKind::CustomDecorator(_, child) => {
                core::slice::from_ref(child)
            }
            _ => &[],
        }
    }

    /// The node's children, including the nodes of `switch` arms, in order.
    pub fn child_nodes(&self) -> Vec<&Node> {
        match &self.kind {
            NodeKind::Switch { arms, .. } => arms.iter().map(|a| &a.node).collect(),
            _ => self.children().iter().collect(),
        }
    }

    /// The DSL keyword of the node's kind.
    pub fn keyword_text(&self) -> &'static str {
        use bt_nodes::NodeKind as K;
        match &self.kind {
            NodeKind::Control(c, _) => c.keyword(),
            NodeKind::Decorator(d, _) => d.keyword(),
            NodeKind::Switch { .. } => K::Switch.keyword(),
            NodeKind::CustomControl(..) => K::CustomControl.keyword(),
            NodeKind::CustomDecorator(..) => K::CustomDecorator.keyword(),
            NodeKind::Condition(_) => K::Condition.keyword(),
            NodeKind::Action(_) => K::Action.keyword(),
            NodeKind::Task(_) => K::Task.keyword(),
            NodeKind::Builtin(b) => b.keyword(),
            NodeKind::Subtree { .. } => K::Subtree.keyword(),
        }
    }
}

/// A built-in node's parameter value as the AST keeps it, so tools can
/// write a kind's parameters from the catalogue instead of matching on each
/// variant (the BehaviorTree.CPP exporter).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum ParamValue {
    /// A [`ParamKind::Count`](bt_nodes::ParamKind::Count).
    Count(Count),
    /// A [`ParamKind::Threshold`](bt_nodes::ParamKind::Threshold), resolved
    /// to a child count.
    Threshold {
        /// The child count it resolved to.
        resolved: usize,
        /// The value as written (negative counting back), when the AST
        /// keeps enough to know it; `None` when its sign is lost.
        signed: Option<i64>,
    },
    /// A [`ParamKind::Duration`](bt_nodes::ParamKind::Duration), in milliseconds.
    Duration(u64),
    /// A [`ParamKind::Flag`](bt_nodes::ParamKind::Flag).
    Flag(bool),
}

impl NodeKind {
    /// The node's built-in parameters, named as in the catalogue and in its
    /// order, defaults filled in: the one place that knows which variant
    /// field holds which catalogued parameter.
    pub fn param_values(&self) -> Vec<(&'static str, ParamValue)> {
        use ParamValue as V;
        let threshold = |resolved: usize, signed| V::Threshold { resolved, signed };
        match self {
            NodeKind::Control(c, children) => match *c {
                Control::Parallel {
                    success,
                    failure,
                    success_relative,
                } => {
                    let n = children.len() as i64;
                    let s = if success_relative {
                        success as i64 - n - 1
                    } else {
                        success as i64
                    };
                    vec![
                        ("success", threshold(success, Some(s))),
                        ("failure", threshold(failure, None)),
                    ]
                }
                Control::ParallelAll { max_failures } => {
                    vec![("max_failures", threshold(max_failures, None))]
                }
                _ => Vec::new(),
            },
            NodeKind::Decorator(d, _) => match *d {
                Decorator::Repeat(c) | Decorator::Retry(c) => vec![("count", V::Count(c))],
                Decorator::RunOnce { then_skip } => vec![("then_skip", V::Flag(then_skip))],
                Decorator::Delay(ms) | Decorator::Timeout(ms) => {
                    vec![("duration", V::Duration(ms))]
                }
                _ => Vec::new(),
            },
            NodeKind::Builtin(Builtin::Sleep(ms)) => vec![("duration", V::Duration(*ms))],
            _ => Vec::new(),
        }
    }
}
