//! Halting: HALT-1, HALT-2, and reactive preemption of a deep running action.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/halting.bt");
const TREES: &str = include_str!("trees/halting.bt");

// HALT-1: a reactive node preempting a running action deep inside nested
// sequences halts it exactly once, top-down (the innermost hook runs first,
// as each node halts its running children before resetting itself), and the
// next activation starts afresh.
#[test]
fn halt_1_reactive_preemption_of_a_deep_action() {
    let mut t = Twin::<Deep>::new(TREES);
    t.plan("danger", &[F, F, S, F])
        .plan("a", &[S, S])
        .plan("b", &[S, S])
        .plan("c", &[R, R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["danger?", "a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["danger?", "c"]);
    // Danger: the fallback succeeds through child 0 and halts the running branch.
    assert_eq!(t.tick(), S);
    calls!(t, ["danger?", "halt c", "halt inner", "halt outer"]);
    // Afresh: the sequences start from child 0; nothing is halted twice.
    assert_eq!(t.tick(), R);
    calls!(t, ["danger?", "a", "b", "c"]);
    t.halt();
    calls!(t, ["halt c", "halt inner", "halt outer"]);
    t.assert_plans_used();
}

// HALT-1: halting a running memory sequence halts its child and keeps its
// place (SEQM-2), so the reactive parent resumes it at the running child.
#[test]
fn halt_1_preempted_memory_sequence_keeps_its_place() {
    let mut t = Twin::<Reactive>::new(TREES);
    t.plan("ok", &[S, S, F, S])
        .plan("a", &[S])
        .plan("b", &[R, S]);
    // `a` succeeds synchronously: the memory sequence yields (SEQM-3) and
    // `tick` passes again from the root (TICK-2).
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "a", "ok?", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halt b", "halt mem"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "b"]);
}

// HALT-2: no action is left running once the tree stops ticking it: after
// `halt` every running leaf has been halted, and a second halt finds nothing.
#[test]
fn halt_2_nothing_left_running() {
    let mut t = Twin::<Deep>::new(TREES);
    t.plan("danger", &[F])
        .plan("a", &[S])
        .plan("b", &[S])
        .plan("c", &[R]);
    assert_eq!(t.tick(), R);
    t.take();
    t.halt();
    calls!(t, ["halt c", "halt inner", "halt outer"]);
    t.halt();
    calls!(t, []);
}
