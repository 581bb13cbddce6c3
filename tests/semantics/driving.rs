//! Driving the tree: TICK-1 to TICK-4.

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    tree Two(s: Script) {
        sequence_with_memory {
            action(s.run("a"))
            sequence {
                #[on_halted(s.halted("b"))]
                action(s.run("b"))
                action(s.run("c"))
            }
        }
    }
}

// TICK-1: `tick_exactly_once` is one pass from the root: a yield (SEQM-3)
// ends the pass.
#[test]
fn tick_1_exactly_once_is_one_pass() {
    let (mut t, mut s) = (Two::new(), Script::new());
    s.plan("a", &[S]).plan("b", &[R, R]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["b"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["b"]);
}

// TICK-2: `tick` passes again from the root while a node asked to be woken
// and the result is R; it stops at a running result with no yield.
#[test]
fn tick_2_tick_passes_again_after_a_yield() {
    let (mut t, mut s) = (Two::new(), Script::new());
    s.plan("a", &[S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b", "c"]);
}

bt! {
    tree Plain(s: Script) {
        sequence {
            action(s.run("a"))
            action(s.run("b"))
        }
    }
}

// TICK-2: a tree without yielding nodes makes one pass per `tick`.
#[test]
fn tick_2_no_yielding_nodes_means_one_pass() {
    let (mut t, mut s) = (Plain::new(), Script::new());
    s.plan("a", &[S, S]).plan("b", &[R, S, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
}

// TICK-3: when the root completes the whole tree is idle: the next tick starts fresh.
#[test]
fn tick_3_completed_root_starts_fresh() {
    let (mut t, mut s) = (Two::new(), Script::new());
    s.plan("a", &[S, S]).plan("b", &[R, F, S]).plan("c", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    // The memory sequence keeps its place on failure (SEQM-1), so the
    // root's next activation resumes at child 1: the failed one.
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b", "c"]);
    // Completed: everything is idle, child 0 runs again.
    s.plan("b", &[S]).plan("c", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
}

// TICK-4: `halt` halts every running node top-down, each node resetting as
// its own row says: the memory sequence keeps its place (SEQM-2).
#[test]
fn tick_4_halt_resets_each_node_by_its_own_rule() {
    let (mut t, mut s) = (Two::new(), Script::new());
    s.plan("a", &[S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    t.halt(&mut s);
    calls!(s, ["halt b"]);
    // The inner sequence restarted (SEQ-2); the memory sequence did not (SEQM-2).
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b", "c"]);
    // Halting an idle tree does nothing.
    t.halt(&mut s);
    calls!(s, []);
}
