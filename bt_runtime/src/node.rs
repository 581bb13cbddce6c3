/// The index of a node in its tree's [`Tree::NODES`](crate::Tree::NODES).
pub type NodeId = usize;

/// What kind of node a [`NodeInfo`] describes: the catalogue's kinds,
/// whose [`NodeKind::info`] says everything else about them.
pub use bt_nodes::NodeKind;

/// Static metadata about one node, so observers, loggers and renderers can
/// name nodes without any per-tick cost.
///
/// Nodes are numbered in pre-order from 0 (the root); the nodes of subtrees
/// follow the tree's own nodes, each subtree's root having the `subtree` node
/// as its parent.
///
/// A compiled tree's table is `NodeInfo<'static>`, in a constant; `'a` lets
/// a table built at run time (a tree loaded by `bt::dynamic`, a tool's)
/// lend its own strings to the renderings and observers, which borrow a
/// table rather than require a `'static` one.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct NodeInfo<'a> {
    /// This node's index in `NODES`.
    pub id: NodeId,
    /// The node's kind.
    pub kind: NodeKind,
    /// The user's label, or the node's own source text.
    pub label: &'a str,
    /// Whether the label is the user's (`"text": node`).
    pub labelled: bool,
    /// The parent's index, `None` for the root.
    pub parent: Option<NodeId>,
    /// For a `switch` arm's node, the arm's pattern with its `if` guard, as
    /// the node's label shows source (`Mode::Rescue { urgent } if urgent`);
    /// `None` for every other node.
    pub arm: Option<&'a str>,
    /// For a custom control or decorator, the name of its type as written
    /// (`RecoveryNode`): renderings and exporters show it where a built-in
    /// node shows its kind. `None` for every other node.
    pub type_name: Option<&'a str>,
    /// The 1-based source line of the node, 0 where unknown.
    pub line: u32,
    /// The name of the tree whose source defines this node.
    pub tree: &'a str,
}

impl<'a> NodeInfo<'a> {
    /// The children of `id` in `nodes`, in order.
    pub fn children<'n>(
        nodes: &'n [NodeInfo<'a>],
        id: NodeId,
    ) -> impl Iterator<Item = &'n NodeInfo<'a>> {
        nodes.iter().filter(move |n| n.parent == Some(id))
    }

    /// Whether `id` lies below `ancestor` (not counting `id` itself).
    pub fn is_below(nodes: &[NodeInfo<'a>], mut id: NodeId, ancestor: NodeId) -> bool {
        while let Some(p) = nodes[id].parent {
            if p == ancestor {
                return true;
            }
            id = p;
        }
        false
    }

    /// How many ancestors the node has (0 for the root).
    pub fn depth(nodes: &[NodeInfo<'a>], id: NodeId) -> usize {
        let mut depth = 0;
        let mut at = nodes[id].parent;
        while let Some(p) = at {
            depth += 1;
            at = nodes[p].parent;
        }
        depth
    }
}
