//! Driving the tree: TICK-1 to TICK-4.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/driving.bt");
const TREES: &str = include_str!("trees/driving.bt");

// TICK-1: `tick_exactly_once` is one pass from the root: a yield (SEQM-3)
// ends the pass.
#[test]
fn tick_1_exactly_once_is_one_pass() {
    let mut t = Twin::<Two>::new(TREES);
    t.plan("a", &[S]).plan("b", &[R, R]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["b"]);
}

// TICK-2: `tick` passes again from the root while a node asked to be woken
// and the result is R; it stops at a running result with no yield.
#[test]
fn tick_2_tick_passes_again_after_a_yield() {
    let mut t = Twin::<Two>::new(TREES);
    t.plan("a", &[S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
}

bt::bt_file!("tests/semantics/trees/driving_2.bt");
const TREES2: &str = include_str!("trees/driving_2.bt");

// TICK-2: a tree without yielding nodes makes one pass per `tick`.
#[test]
fn tick_2_no_yielding_nodes_means_one_pass() {
    let mut t = Twin::<Plain>::new(TREES2);
    t.plan("a", &[S, S]).plan("b", &[R, S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
}

// TICK-3: when the root completes the whole tree is idle: the next tick starts fresh.
#[test]
fn tick_3_completed_root_starts_fresh() {
    let mut t = Twin::<Two>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[R, F, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    // The memory sequence keeps its place on failure (SEQM-1), so the
    // root's next activation resumes at child 1: the failed one.
    assert_eq!(t.tick(), F);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
    // Completed: everything is idle, child 0 runs again.
    t.plan("b", &[S]).plan("c", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// TICK-4: `halt` halts every running node top-down, each node resetting as
// its own row says: the memory sequence keeps its place (SEQM-2).
#[test]
fn tick_4_halt_resets_each_node_by_its_own_rule() {
    let mut t = Twin::<Two>::new(TREES);
    t.plan("a", &[S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    // The inner sequence restarted (SEQ-2); the memory sequence did not (SEQM-2).
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
    // Halting an idle tree does nothing.
    t.halt();
    calls!(t, []);
}
