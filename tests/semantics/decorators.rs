//! Decorators of the core library: INV, FORCE.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/decorators.bt");
const TREES: &str = include_str!("trees/decorators.bt");

// INV-1: S becomes F, F becomes S; R and K pass through.
#[test]
fn inv_1_inverts_completed_results() {
    let mut t = Twin::<Inv>::new(TREES);
    t.plan("a", &[S, F, R, K]);
    assert_eq!([t.tick(), t.tick(), t.tick(), t.tick()], [F, S, R, K]);
    calls!(t, ["a", "a", "a", "a"]);
}

// INV-1 on a condition inside a sequence: the inverted check gates the action.
#[test]
fn inv_1_inverted_condition_gates_a_sequence() {
    let mut t = Twin::<InvSeq>::new(TREES);
    t.plan("x", &[S, F]).plan("a", &[S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?", "a"]);
}

// FORCE-1: a completed child gives S (force_success) or F (force_failure); R and K pass.
#[test]
fn force_1_forces_completed_results() {
    let mut t = Twin::<ForceS>::new(TREES);
    t.plan("a", &[S, F, R, K]);
    assert_eq!([t.tick(), t.tick(), t.tick(), t.tick()], [S, S, R, K]);
    let mut t = Twin::<ForceF>::new(TREES);
    t.plan("a", &[S, F, R, K]);
    assert_eq!([t.tick(), t.tick(), t.tick(), t.tick()], [F, F, R, K]);
    calls!(t, ["a", "a", "a", "a"]);
}
