/// The index of a node in its tree's [`Tree::NODES`](crate::Tree::NODES).
pub type NodeId = usize;

/// What kind of node a [`NodeInfo`] describes.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
#[non_exhaustive]
pub enum NodeKind {
    /// `sequence { ... }`
    Sequence,
    /// `sequence_with_memory { ... }`
    SequenceWithMemory,
    /// `reactive_sequence { ... }`
    ReactiveSequence,
    /// `fallback { ... }` (also spelled `selector`)
    Fallback,
    /// `reactive_fallback { ... }`
    ReactiveFallback,
    /// `inverter { ... }`
    Inverter,
    /// `force_success { ... }`
    ForceSuccess,
    /// `force_failure { ... }`
    ForceFailure,
    /// `parallel(success = S, failure = F) { ... }`
    Parallel,
    /// `parallel_all(max_failures = M) { ... }`
    ParallelAll,
    /// `if_then_else { condition then else }`
    IfThenElse,
    /// `while_do_else { condition do else }`
    WhileDoElse,
    /// `switch(EXPR) { PATTERN => NODE ... }`: its children are the arms.
    Switch,
    /// `repeat(N) { ... }`
    Repeat,
    /// `retry(N) { ... }`
    Retry,
    /// `keep_running_until_failure { ... }`
    KeepRunningUntilFailure,
    /// `run_once { ... }`
    RunOnce,
    /// `delay(D) { ... }`
    Delay,
    /// `timeout(D) { ... }`
    Timeout,
    /// `condition(EXPR)`
    Condition,
    /// `action(EXPR)`
    Action,
    /// `task(EXPR)`: a stateful action.
    Task,
    /// `always_success`
    AlwaysSuccess,
    /// `always_failure`
    AlwaysFailure,
    /// `sleep(D)`
    Sleep,
    /// `subtree(NAME)`: the root of the other tree is its only child.
    Subtree,
}

impl NodeKind {
    /// The DSL keyword for this kind.
    pub const fn keyword(self) -> &'static str {
        match self {
            NodeKind::Sequence => "sequence",
            NodeKind::SequenceWithMemory => "sequence_with_memory",
            NodeKind::ReactiveSequence => "reactive_sequence",
            NodeKind::Fallback => "fallback",
            NodeKind::ReactiveFallback => "reactive_fallback",
            NodeKind::Inverter => "inverter",
            NodeKind::ForceSuccess => "force_success",
            NodeKind::ForceFailure => "force_failure",
            NodeKind::Parallel => "parallel",
            NodeKind::ParallelAll => "parallel_all",
            NodeKind::IfThenElse => "if_then_else",
            NodeKind::WhileDoElse => "while_do_else",
            NodeKind::Switch => "switch",
            NodeKind::Repeat => "repeat",
            NodeKind::Retry => "retry",
            NodeKind::KeepRunningUntilFailure => "keep_running_until_failure",
            NodeKind::RunOnce => "run_once",
            NodeKind::Delay => "delay",
            NodeKind::Timeout => "timeout",
            NodeKind::Condition => "condition",
            NodeKind::Action => "action",
            NodeKind::Task => "task",
            NodeKind::AlwaysSuccess => "always_success",
            NodeKind::AlwaysFailure => "always_failure",
            NodeKind::Sleep => "sleep",
            NodeKind::Subtree => "subtree",
        }
    }

    /// True for nodes without children of their own.
    pub const fn is_leaf(self) -> bool {
        matches!(
            self,
            NodeKind::Condition
                | NodeKind::Action
                | NodeKind::Task
                | NodeKind::AlwaysSuccess
                | NodeKind::AlwaysFailure
                | NodeKind::Sleep
        )
    }
}

/// Static metadata about one node, so observers, loggers and renderers can
/// name nodes without any per-tick cost.
///
/// Nodes are numbered in pre-order from 0 (the root); the nodes of subtrees
/// follow the tree's own nodes, each subtree's root having the `subtree` node
/// as its parent.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct NodeInfo {
    /// This node's index in `NODES`.
    pub id: NodeId,
    /// The node's kind.
    pub kind: NodeKind,
    /// The user's label, or the node's own source text.
    pub label: &'static str,
    /// Whether the label is the user's (`"text": node`).
    pub labelled: bool,
    /// The parent's index, `None` for the root.
    pub parent: Option<NodeId>,
    /// For a `switch` arm's node, the arm's pattern with its `if` guard, as
    /// the node's label shows source (`Mode::Rescue { urgent } if urgent`);
    /// `None` for every other node.
    pub arm: Option<&'static str>,
    /// The 1-based source line of the node, 0 where unknown.
    pub line: u32,
    /// The name of the tree whose source defines this node.
    pub tree: &'static str,
}

impl NodeInfo {
    /// The children of `id` in `nodes`, in order.
    pub fn children(nodes: &[NodeInfo], id: NodeId) -> impl Iterator<Item = &NodeInfo> {
        nodes.iter().filter(move |n| n.parent == Some(id))
    }

    /// Whether `id` lies below `ancestor` (not counting `id` itself).
    pub fn is_below(nodes: &[NodeInfo], mut id: NodeId, ancestor: NodeId) -> bool {
        while let Some(p) = nodes[id].parent {
            if p == ancestor {
                return true;
            }
            id = p;
        }
        false
    }

    /// How many ancestors the node has (0 for the root).
    pub fn depth(nodes: &[NodeInfo], id: NodeId) -> usize {
        let mut depth = 0;
        let mut at = nodes[id].parent;
        while let Some(p) = at {
            depth += 1;
            at = nodes[p].parent;
        }
        depth
    }
}
