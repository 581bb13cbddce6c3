//! Sequences and fallbacks: SEQ, SEQM, RSEQ, FB, RFB.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/control.bt");
const TREES: &str = include_str!("trees/control.bt");

// SEQ-1: success moves on within the tick; all done returns S.
#[test]
fn seq_1_children_succeed_in_one_tick() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S]).plan("b", &[S]).plan("c", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// SEQ-1: a running child is resumed; earlier children are not ticked again.
#[test]
fn seq_1_resumes_at_the_running_child() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S])
        .plan("b", &[R, R, S, S])
        .plan("c", &[S, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
    // TICK-3: completed, so the next tick starts from child 0.
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// SEQ-1: a failure returns F and the next tick starts again from child 0.
#[test]
fn seq_1_failure_restarts_from_the_first_child() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[R, F, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// SEQ-1: a skipped child is passed over; all skipped returns K.
#[test]
fn seq_1_skipped_children() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[K, K]).plan("b", &[S, K]).plan("c", &[K, K]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
}

// SEQ-2: a halted sequence starts again from child 0, and its running child is halted.
#[test]
fn seq_2_halt_restarts_from_the_first_child() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// SEQM-1: on failure it keeps its place; the next activation re-ticks the failed child.
#[test]
fn seqm_1_failure_keeps_the_place() {
    let mut t = Twin::<SeqMem3>::new(TREES);
    t.plan("a", &[S, S])
        .plan("b", &[F, R, S, S])
        .plan("c", &[S, S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
    // Completing every child brings it back to child 0.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// SEQM-2: a halted memory sequence keeps its place too.
#[test]
fn seqm_2_halt_keeps_the_place() {
    let mut t = Twin::<SeqMem3>::new(TREES);
    t.plan("a", &[S]).plan("b", &[R, R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
}

// RSEQ-1: every tick starts at child 0; a later running child is resumed after them.
#[test]
fn rseq_1_rechecks_earlier_children_every_tick() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, S, S])
        .plan("b", &[R, R, S])
        .plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// RSEQ-1: an earlier child failing halts the running later child and returns F.
#[test]
fn rseq_1_failure_halts_the_running_child() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, S, F, S])
        .plan("b", &[S, S, R])
        .plan("c", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "halt c"]);
    // Nothing is left running: the next activation starts afresh, no second halt.
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
}

// RSEQ-1, RSEQ-2: an earlier child returning R resets the other children:
// the later running child is halted after the earlier one is ticked.
#[test]
fn rseq_2_earlier_running_child_halts_the_later_one() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, R, S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// RSEQ-1: a running child that finished is not halted when a later child runs.
#[test]
fn rseq_1_finished_child_is_not_halted() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[R, S]).plan("b", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
}

// RSEQ-1: skipped children are passed over; all skipped returns K.
#[test]
fn rseq_1_all_skipped() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[K, K]).plan("b", &[K, S]).plan("c", &[K, K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// FB-1: failure moves on within the tick; success returns S; all failed returns F.
#[test]
fn fb_1_mirror_of_sequence() {
    let mut t = Twin::<Fb3>::new(TREES);
    t.plan("a", &[F, F]).plan("b", &[S, R, F]).plan("c", &[F]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    // Resumes at the running child, not at child 0.
    assert_eq!(t.tick(), F);
    calls!(t, ["b", "c"]);
    t.assert_plans_used();
}

// FB-1: `selector` is the same node as `fallback`.
#[test]
fn fb_1_selector_is_fallback() {
    let mut t = Twin::<Selector2>::new(TREES);
    t.plan("x", &[S, F]).plan("a", &[F]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?", "a"]);
    assert_eq!(Selector2::NODES[0].kind, bt::NodeKind::Fallback);
}

// FB-1: all skipped returns K; skipped children are passed over.
#[test]
fn fb_1_skipped() {
    let mut t = Twin::<Fb3>::new(TREES);
    t.plan("a", &[K, K]).plan("b", &[K, F]).plan("c", &[K, K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
}

// FB-2: a halted fallback starts again from child 0.
#[test]
fn fb_2_halt_restarts() {
    let mut t = Twin::<Fb3>::new(TREES);
    t.plan("a", &[F, F]).plan("b", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
}

// RFB-1: every tick starts at child 0; an earlier success halts the running child.
#[test]
fn rfb_1_success_preempts_the_running_child() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[F, F, S, F])
        .plan("b", &[F, F, R])
        .plan("c", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "halt c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
}

// RFB-1: an earlier child returning R halts a later running one.
#[test]
fn rfb_1_earlier_running_child_halts_the_later_one() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[F, R, F]).plan("b", &[R, F]).plan("c", &[F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "halt b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
}

// RFB-1: the running child ticked again and finishing is not halted, whether
// the node then ends with every child done or that child stops it.
#[test]
fn rfb_1_running_child_that_finishes_is_not_halted() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[F, F, F, F])
        .plan("b", &[R, F, R, S])
        .plan("c", &[F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    t.assert_plans_used();
}

// RFB-1: all skipped returns K.
#[test]
fn rfb_1_all_skipped() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[K]).plan("b", &[K]).plan("c", &[K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
}

// STATUS-1: K reaches the parent but is never stored: the skipped child stays
// idle, so a halt afterwards halts only the child that is really running.
#[test]
fn status_1_skipped_is_not_stored() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[K, R]).plan("c", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, ["halt c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
}
