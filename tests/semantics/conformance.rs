//! The differences from BT.CPP 4.10 that a comparison on random trees found,
//! each settled: matched (PAR-2, TICK-4) or kept as a divergence (DIV-6,
//! DIV-8, DIV-9). `g` holds the guards' booleans, set before each step.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/conformance.bt");
const TREES: &str = include_str!("trees/conformance.bt");

// PAR-2 (negative thresholds): a skipped child counts toward success as soon
// as it is seen, so the node succeeds without starting A1 (BT.CPP does the
// same). Before this was settled, A1 was started and halted in one pass.
#[test]
fn par_2_skipped_children_count_toward_a_negative_threshold_at_once() {
    let mut t = Twin::<ParSkipCredit>::new(TREES);
    t.guard(0, true);
    assert_eq!(t.tick(), S);
    calls!(t, []);
    // Not skipped, A0 is ticked; A1 still is not needed once A0 succeeds.
    t.guard(0, false);
    t.plan("A0", &[R, S]).plan("A1", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["A0", "A1"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["A0", "halt A1"]);
    t.assert_plans_used();
}

// DIV-2 still holds where every child was skipped: the node returns K, and
// BT.CPP's S is not followed.
#[test]
fn div_2_every_child_skipped_is_still_skipped() {
    let mut t = Twin::<ParAllSkipped>::new(TREES);
    t.guard(0, true);
    assert_eq!(t.tick(), K);
    calls!(t, []);
}

// PAR-1: a failure threshold resolving to 0 is refused at compile time
// (tests/ui/nodes/parallel-failure-threshold-zero.rs); what a user means by
// "never fail on failures alone" is `failure = -1`: the node fails only once
// every child failed.
#[test]
fn par_1_failure_minus_one_fails_only_when_every_child_failed() {
    let mut t = Twin::<ParFailAll>::new(TREES);
    t.plan("A0", &[F]).plan("A1", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["A0", "A1"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["A1"]);
    t.plan("A0", &[F]).plan("A1", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["A0", "A1"]);
    t.assert_plans_used();
}

// TICK-4: `halt()` resets every node, not only running ones: the retry count
// kept since the skipped tick is cleared, so the fourth step counts afresh
// (BT.CPP `A0:F -> Running`). Steps E, E, H, E.
#[test]
fn tick_4_halt_clears_a_count_kept_since_a_skip() {
    let mut t = Twin::<RetryAfterSkip>::new(TREES);
    t.plan("A0", &[F, F]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["A0"]);
    t.guard(0, true);
    assert_eq!(t.tick_once(), K);
    calls!(t, []);
    t.guard(0, false);
    t.halt();
    calls!(t, []);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["A0"]);
    t.assert_plans_used();
}

// TICK-4 and SUB-1: the same through a subtree, which its parent's halt
// resets although it is not running.
#[test]
fn tick_4_halt_resets_an_idle_subtree() {
    let mut t = Twin::<RetryAfterSkipInSubtree>::new(TREES);
    t.plan("A0", &[F, F]);
    assert_eq!(t.tick_once(), R);
    t.guard(0, true);
    assert_eq!(t.tick_once(), K);
    t.guard(0, false);
    t.halt();
    assert_eq!(t.tick_once(), R);
    calls!(t, ["A0", "A0"]);
    t.assert_plans_used();
}

// TICK-4 with SEQM-2 and ONCE-1: what BT.CPP's halt keeps is kept: the
// place of a sequence_with_memory and the flag of a run_once.
#[test]
fn tick_4_halt_keeps_memory_and_run_once() {
    let mut t = Twin::<HaltKeeps>::new(TREES);
    // O succeeds once; M0 succeeds, M1 fails: the memory sequence keeps its
    // place at M1.
    t.plan("O", &[S]).plan("M0", &[S]).plan("M1", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["O", "M0", "M1"]);
    t.halt();
    calls!(t, []);
    // After the halt, run_once returns its stored success without ticking O
    // and the memory sequence resumes at M1.
    t.plan("M1", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["M1"]);
    t.assert_plans_used();
}

// DIV-8: a guard applies whenever its node is ticked while not running. At
// step 2 the condition's `failure_if` holds, so the do branch A1 is halted
// and the else branch A2 runs (BT.CPP re-ticks A0 without its guard, since
// WhileDoElse never reset it: `A0:S A1:R`).
#[test]
fn div_8_a_guard_on_a_finished_condition_child_applies() {
    let mut t = Twin::<WdeGuardedCondition>::new(TREES);
    t.plan("A0", &[S]).plan("A1", &[R]).plan("A2", &[R]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["A0", "A1"]);
    t.guard(0, true);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["halt A1", "A2"]);
    t.assert_plans_used();
}

// DIV-9: a node that returned K is idle afterwards. At step 2 the retry
// returns K and keeps its count (REP-1, RETRY-1); nothing halts it, so at
// step 3 the second failure exhausts it and the reactive sequence fails,
// halting A1 (BT.CPP, whose retry stayed RUNNING and was halted, clearing
// its count: `A0:F A1:HALT -> Running`). Steps E, E, E.
#[test]
fn div_9_a_skipped_node_is_not_left_running() {
    let mut t = Twin::<SkippedRetryIsIdle>::new(TREES);
    t.plan("A0", &[F, F]).plan("A1", &[R]);
    t.guard(0, true);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["A0"]);
    t.guard(0, false);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["A1"]);
    t.guard(0, true);
    assert_eq!(t.tick_once(), F);
    calls!(t, ["A0", "halt A1"]);
    t.assert_plans_used();
}

// DIV-6, second case: a yield in a `tick()` whose root then failed leaves no
// request behind, so the next `tick()` makes one pass (BT.CPP makes two:
// `A0:R C0:S A0:R`). Steps T, T.
#[test]
fn div_6_a_yield_before_the_root_failed_is_forgotten() {
    let mut t = Twin::<WakeAfterFailedRoot>::new(TREES);
    t.plan("A0", &[S, R]).plan("C0", &[F, S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["A0", "C0?"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["A0", "C0?"]);
    t.assert_plans_used();
}
