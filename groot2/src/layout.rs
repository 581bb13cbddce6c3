//! What the publisher derives once from a tree's node table: BT.CPP's uids,
//! the order of the status buffer, the XML, the UUID, and what the tick path
//! needs to replay BT.CPP's status changes without searching the table.

use bt_runtime::{NodeId, NodeInfo, NodeKind};

/// Everything computed from the node table at construction.
#[derive(Debug)]
pub(crate) struct Layout {
    /// BT.CPP's `UID()` of each node, by node id.
    pub uids: Vec<u16>,
    /// Node ids in the order BT.CPP serializes its status buffer: tree
    /// instance by instance (`tree.subtrees`), each in pre-order.
    pub status_order: Vec<NodeId>,
    /// Whether each node is a leaf (entering a leaf changes no status).
    pub leaf: Vec<bool>,
    /// Each node's descendants, in id order, as a flat table:
    /// `below[below_at[n]..below_at[n + 1]]`.
    pub below_at: Vec<u32>,
    /// See `below_at`.
    pub below: Vec<u32>,
    /// `bt::btlog::xml` of the table: what the full-tree request returns.
    pub xml: String,
    /// The tree's identity, derived from `xml`.
    pub uuid: [u8; 16],
    /// The main tree's name, under which the blackboard is served.
    pub main_tree: String,
}

impl Layout {
    pub fn new(nodes: &[NodeInfo]) -> Layout {
        let n = nodes.len();
        let mut children: Vec<Vec<NodeId>> = vec![Vec::new(); n];
        for node in nodes {
            if let Some(p) = node.parent {
                children[p].push(node.id);
            }
        }
        let uids = bt_runtime::btlog::uids(nodes);
        // BT.CPP keeps one instance per subtree in the order it creates
        // them, depth first: the order of the uids, a parent before its
        // children.
        let mut by_uid: Vec<NodeId> = (0..n).collect();
        by_uid.sort_by_key(|&id| uids[id]);
        let mut instance = vec![0usize; n];
        let mut instances = 0usize;
        for id in by_uid {
            instance[id] = match nodes[id].parent {
                Some(p) if nodes[p].kind == NodeKind::Subtree => {
                    instances += 1;
                    instances
                }
                Some(p) => instance[p],
                None => 0,
            };
        }
        let mut status_order: Vec<NodeId> = (0..n).collect();
        status_order.sort_by_key(|&id| (instance[id], uids[id]));

        let mut below_at = Vec::with_capacity(n + 1);
        let mut below = Vec::new();
        for id in 0..n {
            below_at.push(below.len() as u32);
            let start = below.len();
            let mut todo: Vec<NodeId> = children[id].clone();
            while let Some(d) = todo.pop() {
                below.push(d as u32);
                todo.extend(&children[d]);
            }
            // The order `bt::TransitionLogger` and BT.CPP's loggers report
            // the resets in.
            below[start..].sort_unstable();
        }
        below_at.push(below.len() as u32);

        let xml = bt_runtime::btlog::xml(nodes);
        let uuid = uuid_of(xml.as_bytes());
        let main_tree = nodes
            .iter()
            .find(|n| n.parent.is_none())
            .map_or(String::new(), |n| n.tree.to_string());
        Layout {
            uids,
            status_order,
            leaf: nodes.iter().map(|n| n.kind.is_leaf()).collect(),
            below_at,
            below,
            xml,
            uuid,
            main_tree,
        }
    }
}

/// A UUID named by `text`: FNV-1a's 128-bit hash, which never changes
/// between runs, platforms or compilers (std's hashers may), marked as an
/// RFC 9562 version 8 (custom) UUID. BT.CPP draws a random one per run, so
/// Groot2 can only compare it; a stable one lets Groot2 know a tree again.
pub(crate) fn uuid_of(text: &[u8]) -> [u8; 16] {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for &b in text {
        h ^= u128::from(b);
        h = h.wrapping_mul(PRIME);
    }
    let mut out = h.to_be_bytes();
    out[6] = (out[6] & 0x0F) | 0x80;
    out[8] = (out[8] & 0x3F) | 0x80;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn node(
        id: NodeId,
        kind: NodeKind,
        parent: Option<NodeId>,
        tree: &'static str,
    ) -> NodeInfo<'static> {
        NodeInfo {
            id,
            kind,
            label: "n",
            labelled: false,
            parent,
            arm: None,
            type_name: None,
            line: 0,
            tree,
        }
    }

    /// Main: sequence { subtree(Door) subtree(Door2) action }, then the
    /// subtrees' tables after the main tree's, as compiled trees lay them.
    fn table() -> Vec<NodeInfo<'static>> {
        vec![
            node(0, NodeKind::Sequence, None, "Main"),
            node(1, NodeKind::Subtree, Some(0), "Main"),
            node(2, NodeKind::Subtree, Some(0), "Main"),
            node(3, NodeKind::Action, Some(0), "Main"),
            node(4, NodeKind::Condition, Some(1), "Door"),
            node(5, NodeKind::Fallback, Some(2), "Door2"),
            node(6, NodeKind::Action, Some(5), "Door2"),
        ]
    }

    #[test]
    fn uids_and_status_order_follow_bt_cpp() {
        let l = Layout::new(&table());
        // Pre-order, each subtree's nodes right after its SubTree node.
        assert_eq!(l.uids, [1, 2, 4, 7, 3, 5, 6]);
        // The main instance whole, then each subtree instance.
        assert_eq!(l.status_order, [0, 1, 2, 3, 4, 5, 6]);
        assert_eq!(l.main_tree, "Main");
    }

    #[test]
    fn descendants_cross_into_subtrees() {
        let l = Layout::new(&table());
        let below = |n: usize| &l.below[l.below_at[n] as usize..l.below_at[n + 1] as usize];
        assert_eq!(below(0), [1, 2, 3, 4, 5, 6]);
        assert_eq!(below(2), [5, 6]);
        assert!(below(6).is_empty());
        assert_eq!(l.leaf, [false, false, false, true, true, false, true]);
    }

    #[test]
    fn uuid_is_stable_and_tells_texts_apart() {
        // Pinned: a change here makes every deployed tree new to Groot2.
        assert_eq!(
            uuid_of(b""),
            [
                0x6c, 0x62, 0x27, 0x2e, 0x07, 0xbb, 0x81, 0x42, 0xa2, 0xb8, 0x21, 0x75, 0x62, 0x95,
                0xc5, 0x8d
            ]
        );
        assert_ne!(uuid_of(b"<root/>"), uuid_of(b"<root />"));
        let u = uuid_of(b"<root/>");
        assert_eq!(u[6] >> 4, 8, "version 8");
        assert_eq!(u[8] >> 6, 0b10, "RFC variant");
    }
}
