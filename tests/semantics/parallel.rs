//! Parallel nodes: PAR-1, PAR-2, PAR-3, PALL-1.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/parallel.bt");
const TREES: &str = include_str!("trees/parallel.bt");

// PAR-1: by default the success threshold is -1, every child; completed
// children are not ticked again within the activation (PAR-2).
#[test]
fn par_1_default_success_needs_every_child() {
    let mut t = Twin::<Par3>::new(TREES);
    t.plan("a", &[R, S, S])
        .plan("b", &[S, S])
        .plan("c", &[R, R, S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c"]);
    // A new activation ticks every child again.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// PAR-1: by default the failure threshold is 1: the first failure ends the
// node before later children are ticked, halting the running ones (PAR-2).
#[test]
fn par_1_default_failure_is_one() {
    let mut t = Twin::<Par3>::new(TREES);
    t.plan("a", &[R, R]).plan("b", &[F, R]).plan("c", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "halt a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c", "halt a", "halt b"]);
    t.assert_plans_used();
}

// PAR-1: a negative threshold t means N + t + 1: with four children, -3 is 2
// (not 1, not 3) for success and for failure.
#[test]
fn par_1_negative_thresholds() {
    let mut t = Twin::<ParNeg>::new(TREES);
    t.plan("a", &[S, F])
        .plan("b", &[R, S, R])
        .plan("c", &[R, F])
        .plan("d", &[R]);
    // One success is not enough.
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c", "d"]);
    // The second one is: the still running children are halted.
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "halt c", "halt d"]);
    // One failure is not enough; the second ends it before `d` is ticked
    // (success is still reachable then: only the failure threshold fired).
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c", "halt b"]);
    t.assert_plans_used();
}

// PAR-2: the thresholds are checked after each child, so the node can finish
// before reaching later children; running children are halted in order.
#[test]
fn par_2_early_exit_before_later_children() {
    let mut t = Twin::<ParAny>::new(TREES);
    t.plan("a", &[S, R, R, R])
        .plan("b", &[S, R, R])
        .plan("c", &[R, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "halt a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c", "halt a", "halt b"]);
    t.assert_plans_used();
}

// PAR-2: completed children keep their result and are not ticked again in
// this activation; the counts are cleared for the next activation.
#[test]
fn par_2_completed_children_keep_their_result_and_counts_clear() {
    let mut t = Twin::<ParTwoTwo>::new(TREES);
    t.plan("a", &[S, F])
        .plan("b", &[R, R, S, S])
        .plan("c", &[F, R, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    // Had the counts survived, `a`'s failure (a second one) would end this tick.
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["c"]);
    t.assert_plans_used();
}

// PAR-2: F once success can no longer be reached, even below the failure
// threshold: two failures out of three leave at most one success of two.
#[test]
fn par_2_failure_once_success_is_unreachable() {
    let mut t = Twin::<ParUnreachable>::new(TREES);
    t.plan("a", &[F, R, S])
        .plan("b", &[F, F, F])
        .plan("c", &[F, S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c", "halt a"]);
    // One failure leaves success reachable.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// PAR-2, TICK-4: halting a running parallel halts every running child, and the
// next activation ticks every child again with cleared counts.
#[test]
fn par_2_halt_halts_every_running_child() {
    let mut t = Twin::<ParTwoTwo>::new(TREES);
    t.plan("a", &[S, R]).plan("b", &[R, S]).plan("c", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, ["halt b", "halt c"]);
    // `a` runs again; `b`'s success is the only one, so no threshold fires.
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, ["halt a", "halt c"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}

// PAR-3: a skipped child is not completed: it is ticked again next tick;
// with other children ticked the result is R, not K.
#[test]
fn par_3_skipped_child_is_ticked_again() {
    let mut t = Twin::<Par3>::new(TREES);
    t.plan("a", &[K, K, S])
        .plan("b", &[S])
        .plan("c", &[R, R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "c"]);
    t.assert_plans_used();
}

// PALL-1: every child not yet completed is ticked each tick, with no early
// exit; the node finishes when every child completed, F if failures >= M.
#[test]
fn pall_1_finishes_only_when_every_child_completed() {
    let mut t = Twin::<PallTwo>::new(TREES);
    t.plan("a", &[F, S])
        .plan("b", &[R, R, F, F])
        .plan("c", &[S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["b"]);
    // The failure count was cleared: one failure is below M = 2.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// PALL-1: the default M is 1, and reaching it does not end the node early.
#[test]
fn pall_1_default_max_failures_is_one() {
    let mut t = Twin::<Pall2>::new(TREES);
    t.plan("a", &[F, S]).plan("b", &[R, S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    t.assert_plans_used();
}

// PALL-1: a negative M is N + M + 1: -1 with three children is 3.
#[test]
fn pall_1_negative_max_failures() {
    let mut t = Twin::<PallNeg>::new(TREES);
    t.plan("a", &[F, F]).plan("b", &[F, F]).plan("c", &[S, F]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// PALL-1: skipped children count as done for finishing but are ticked again
// while the node runs; all skipped returns K and leaves nothing behind.
#[test]
fn pall_1_skipped_children() {
    let mut t = Twin::<PallTwo>::new(TREES);
    t.plan("a", &[K, K, K, S])
        .plan("b", &[R, F, K, S])
        .plan("c", &[S, K, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    // `b` completes, `c` completed before, `a` is skipped: done, one failure < 2.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// PALL-1, TICK-4: halting a running parallel_all halts its running children;
// the next activation ticks every child again.
#[test]
fn pall_1_halt_halts_every_running_child() {
    let mut t = Twin::<PallTwo>::new(TREES);
    t.plan("a", &[S, F]).plan("b", &[R, F]).plan("c", &[R, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, ["halt b", "halt c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}
