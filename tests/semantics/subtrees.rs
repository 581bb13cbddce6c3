//! Subtrees: SUB-1, on the same context and on a part of it.

use crate::calls;
use crate::script::*;
use bt::{NodeKind, Observer, Status, bt};

bt! {
    tree Child(s: Script) {
        sequence {
            action(s.run("c1"))
            #[on_halted(s.halted("c2"))]
            action(s.run("c2"))
        }
    }

    tree ArmTree(arm: Arm) {
        action(arm.run("grip"))
    }

    tree Parent(s: Script) {
        // Several running children are what this tree checks.
        #[allow(reactive_running)]
        reactive_sequence {
            condition(s.check("ok"))
            subtree(Child)
            subtree(ArmTree, s.arm)
        }
    }
}

// SUB-1: the subtree's root is ticked and its result returned; its state is
// reset when it completes.
#[test]
fn sub_1_ticks_the_other_tree() {
    let (mut t, mut s) = (Parent::new(), Script::new());
    s.plan("ok", &[S, S, S])
        .plan("c1", &[S, S])
        .plan("c2", &[R, S, S]);
    s.arm.plan.extend([R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "c1", "c2"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "c2"]);
    assert_eq!(s.arm.log, ["grip"]);
    // The child tree completed and reset: the reactive parent re-ticks it
    // from its first child.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ok?", "c1", "c2"]);
    assert_eq!(s.arm.log, ["grip", "grip"]);
}

// SUB-1: a halted subtree halts its running nodes and resets.
#[test]
fn sub_1_halt_reaches_into_the_subtree() {
    let (mut t, mut s) = (Parent::new(), Script::new());
    s.plan("ok", &[S, F, S])
        .plan("c1", &[S, S])
        .plan("c2", &[R, S]);
    s.arm.plan.extend([S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "c1", "c2"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["ok?", "halt c2"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ok?", "c1", "c2"]);
}

#[derive(Default)]
struct Events(Vec<(&'static str, usize, Option<Status>)>);

impl Observer for Events {
    fn on_enter(&mut self, node: usize) {
        self.0.push(("enter", node, None));
    }
    fn on_result(&mut self, node: usize, status: Status) {
        self.0.push(("result", node, Some(status)));
    }
    fn on_halt(&mut self, node: usize) {
        self.0.push(("halt", node, None));
    }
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

    let (mut t, mut s) = (Parent::new(), Script::new());
    s.plan("ok", &[S, F]).plan("c1", &[S]).plan("c2", &[R]);
    let mut ev = Events::default();
    assert_eq!(t.tick_with(&mut s, &mut ev), R);
    let entered: Vec<usize> =
        ev.0.iter()
            .filter(|e| e.0 == "enter")
            .map(|e| e.1)
            .collect();
    assert_eq!(entered, [0, 1, 2, own, own + 1, own + 2]);
    ev.0.clear();
    assert_eq!(t.tick_with(&mut s, &mut ev), F);
    let halts: Vec<usize> = ev.0.iter().filter(|e| e.0 == "halt").map(|e| e.1).collect();
    // Innermost first: the action, the child's sequence, then the `subtree` node.
    assert_eq!(halts, [own + 2, own, 2]);
    calls!(s, ["ok?", "c1", "c2", "ok?", "halt c2"]);
}
