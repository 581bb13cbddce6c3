//! Subtrees: SUB-1, on the same context and on a part of it.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;
use bt::NodeKind;

bt::bt_file!("tests/semantics/trees/subtrees.bt");
const TREES: &str = include_str!("trees/subtrees.bt");

// SUB-1: the subtree's root is ticked and its result returned; its state is
// reset when it completes.
#[test]
fn sub_1_ticks_the_other_tree() {
    let mut t = Twin::<Parent>::new(TREES);
    t.plan("ok", &[S, S, S])
        .plan("c1", &[S, S])
        .plan("c2", &[R, S, S]);
    t.arm(&[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "c1", "c2"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "c2"]);
    assert_eq!(t.sd.arm.log, ["grip"]);
    // The child tree completed and reset: the reactive parent re-ticks it
    // from its first child.
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "c1", "c2"]);
    assert_eq!(t.sd.arm.log, ["grip", "grip"]);
}

// SUB-1: a halted subtree halts its running nodes and resets.
#[test]
fn sub_1_halt_reaches_into_the_subtree() {
    let mut t = Twin::<Parent>::new(TREES);
    t.plan("ok", &[S, F, S])
        .plan("c1", &[S, S])
        .plan("c2", &[R, S]);
    t.arm(&[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "c1", "c2"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halt c2"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "c1", "c2"]);
}

// SUB-1 metadata: the subtree's nodes follow the parent's own, its root a
// child of the `subtree` node, and its events carry those ids.
#[test]
fn sub_1_nodes_and_events_share_one_numbering() {
    let nodes = Parent::NODES;
    let own = 4;
    assert_eq!(nodes.len(), own + Child::NODES.len() + ArmTree::NODES.len());
    for (i, n) in nodes.iter().enumerate() {
        assert_eq!(n.id, i);
    }
    assert_eq!(nodes[2].kind, NodeKind::Subtree);
    assert_eq!(nodes[2].label, "Child");
    assert_eq!(nodes[own].kind, NodeKind::Sequence);
    assert_eq!(nodes[own].parent, Some(2));
    assert_eq!(nodes[own + 1].label, "s.run(\"c1\")");
    assert_eq!(nodes[own + 1].parent, Some(own));
    assert_eq!(nodes[own + 3].parent, Some(3));
    assert_eq!(nodes[own + 3].tree, "ArmTree");

    let mut t = Twin::<Parent>::new(TREES);
    t.plan("ok", &[S, F]).plan("c1", &[S]).plan("c2", &[R]);
    assert_eq!(t.tick(), R);
    let entered: Vec<&str> = t
        .events
        .0
        .iter()
        .filter_map(|e| e.strip_prefix("enter "))
        .collect();
    assert_eq!(entered, ["0", "1", "2", "4", "5", "6"]);
    assert_eq!(t.tick(), F);
    let halts: Vec<&str> = t
        .events
        .0
        .iter()
        .filter_map(|e| e.strip_prefix("halt "))
        .collect();
    // Innermost first: the action, the child's sequence, then the `subtree` node.
    assert_eq!(halts, ["6", "4", "2"]);
    calls!(t, ["ok?", "c1", "c2", "ok?", "halt c2"]);
}
