//! Node metadata, as the compiled trees' `NODES` table has it.

use bt_runtime::{NodeId, NodeInfo, NodeKind};

/// One node's metadata: the fields of [`bt_runtime::NodeInfo`], owned.
///
/// A compiled tree's table is `'static`; a tree loaded at run time (and
/// reloaded) owns its strings instead of leaking them, and lends them to
/// the runtime's renderings and observers as [`NodeInfo`]s
/// ([`NodeMeta::infos`]). The ids, kinds,
/// labels, parents, arms, type names and lines are those the same text
/// compiles to, so an observer sees the same events from both engines, and
/// a `NodeMeta` compares equal to the compiled `NodeInfo` of its node.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct NodeMeta {
    /// This node's index in the table: pre-order over the tree's own
    /// nodes, then each subtree's table, as compiled trees number them.
    pub id: NodeId,
    /// The node's kind.
    pub kind: NodeKind,
    /// The user's label, or the node's own source text.
    pub label: String,
    /// Whether the label is the user's (`"text": node`).
    pub labelled: bool,
    /// The parent's index, `None` for the root.
    pub parent: Option<NodeId>,
    /// For a `switch` arm's node, the arm's pattern.
    pub arm: Option<String>,
    /// For a custom control or decorator, the name of its type.
    pub type_name: Option<String>,
    /// The 1-based line of the node's keyword in the loaded text; for a
    /// tree loaded from XML, of its element in the XML (0 where unknown).
    pub line: u32,
    /// The name of the tree whose source defines this node.
    pub tree: String,
}

impl PartialEq<NodeInfo<'_>> for NodeMeta {
    fn eq(&self, info: &NodeInfo<'_>) -> bool {
        self.id == info.id
            && self.kind == info.kind
            && self.label == info.label
            && self.labelled == info.labelled
            && self.parent == info.parent
            && self.arm.as_deref() == info.arm
            && self.type_name.as_deref() == info.type_name
            && self.line == info.line
            && self.tree == info.tree
    }
}

impl NodeMeta {
    /// This node as the runtime describes nodes, borrowing its strings.
    pub fn info(&self) -> NodeInfo<'_> {
        NodeInfo {
            id: self.id,
            kind: self.kind,
            label: &self.label,
            labelled: self.labelled,
            parent: self.parent,
            arm: self.arm.as_deref(),
            type_name: self.type_name.as_deref(),
            line: self.line,
            tree: &self.tree,
        }
    }

    /// A table as the runtime's renderings (`bt::render`) and observers
    /// (`bt::Recorder`, `bt::TransitionLogger`, `bt::btlog::BtLog`) take
    /// it: a compiled tree's `NODES`, borrowing `nodes`' strings.
    ///
    /// Borrow it from [`DynTree::table`](crate::DynTree::table), not from
    /// the tree, so that an observer can watch the tree tick.
    pub fn infos(nodes: &[NodeMeta]) -> Vec<NodeInfo<'_>> {
        nodes.iter().map(NodeMeta::info).collect()
    }

    /// Whether this node and a compiled one agree on everything but the
    /// line, which differs when the same text is written inside `bt!`.
    pub fn same_node(&self, info: &NodeInfo<'_>) -> bool {
        *self
            == NodeInfo {
                line: self.line,
                ..*info
            }
    }
}
