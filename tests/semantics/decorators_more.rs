//! Counting and one-shot decorators: REP, RETRY, KRUF, ONCE.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/decorators_more.bt");
const TREES: &str = include_str!("trees/decorators_more.bt");

// REP-1: each success counts one and resets the child; after N, S. A child
// that ran before succeeding did not complete synchronously, so there is no
// yield: the next repetition starts within the same tick.
#[test]
fn rep_1_counts_successes_and_restarts_the_child_in_the_same_tick() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[R, S, R, S, R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// REP-1: after N successes the count is cleared: the next activation needs N again.
#[test]
fn rep_1_success_clears_the_count() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[S, S, S, S, S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// REP-1: a failure clears the count and returns F.
#[test]
fn rep_1_failure_clears_the_count() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[S, F, S, S, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), F);
    calls!(t, ["a"]);
    // Three more successes are needed, not two.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// REP-1: R returns R and keeps the count.
#[test]
fn rep_1_running_keeps_the_count() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[S, R, R, S, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    // Second success (not synchronous: no yield), then the third at once.
    assert_eq!(t.tick_once(), S);
    calls!(t, ["a", "a"]);
    t.assert_plans_used();
}

// REP-1: K returns K and keeps the count.
#[test]
fn rep_1_skipped_returns_skipped_and_keeps_the_count() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[S, K, S, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), K);
    calls!(t, ["a"]);
    // One success was kept: two more finish it.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a"]);
    t.assert_plans_used();
}

// REP-1 with HALT-1: a halted repeat resets its own state, the count
// (BT.CPP RepeatNode::halt clears repeat_count_), and halts its running child.
#[test]
fn rep_1_halt_clears_the_count() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[S, R]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.plan("a", &[S, S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// REP-1: `repeat(0)` returns S without ticking the child.
#[test]
fn rep_1_zero_does_not_tick_the_child() {
    let mut t = Twin::<Rep0>::new(TREES);
    assert_eq!(t.tick(), S);
    assert_eq!(t.tick(), S);
    calls!(t, []);
}

// REP-1: `repeat(forever)` never stops on success; a non-synchronous success
// starts the child again in the same tick.
#[test]
fn rep_1_forever_never_stops_on_success() {
    let mut t = Twin::<RepForever>::new(TREES);
    t.plan("a", &[R, S, R, S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.assert_plans_used();
}

// REP-1: `repeat(forever)` returns F when its child fails.
#[test]
fn rep_1_forever_stops_on_failure() {
    let mut t = Twin::<RepForever>::new(TREES);
    t.plan("a", &[R, S, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "a"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}

// REP-2: with a child that succeeds synchronously, each pass yields R while
// more repetitions remain; `tick` passes again from the root until done (TICK-2).
#[test]
fn rep_2_yields_after_each_synchronous_success() {
    let mut t = Twin::<Rep3>::new(TREES);
    t.plan("a", &[S, S, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    // The last success does not yield: none remain.
    assert_eq!(t.tick_once(), S);
    calls!(t, ["a"]);
    t.plan("a", &[S, S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// REP-2 with `repeat(forever)`: every synchronous success yields; `tick`
// passes again until a pass ends in R without a yield.
#[test]
fn rep_2_forever_yields_until_the_child_runs() {
    let mut t = Twin::<RepForever>::new(TREES);
    t.plan("a", &[S, S, R]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.plan("a", &[S, S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// RETRY-1: each failure counts one attempt and resets the child; after N, F.
// A child that ran before failing did not fail synchronously: no yield.
#[test]
fn retry_1_counts_failures_and_restarts_the_child_in_the_same_tick() {
    let mut t = Twin::<Retry3>::new(TREES);
    t.plan("a", &[R, F, R, F, R, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
    // Cleared: the next activation has three attempts again.
    t.plan("a", &[F, F, F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// RETRY-1: a success clears the count and returns S.
#[test]
fn retry_1_success_clears_the_count() {
    let mut t = Twin::<Retry3>::new(TREES);
    t.plan("a", &[F, S, F, F, F]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), S);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// RETRY-1: R returns R and keeps the count.
#[test]
fn retry_1_running_keeps_the_count() {
    let mut t = Twin::<Retry3>::new(TREES);
    t.plan("a", &[F, R, F, F]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), F);
    calls!(t, ["a", "a"]);
    t.assert_plans_used();
}

// RETRY-1: K returns K and keeps the count.
#[test]
fn retry_1_skipped_returns_skipped_and_keeps_the_count() {
    let mut t = Twin::<Retry3>::new(TREES);
    t.plan("a", &[F, K, F, F]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), K);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "a"]);
    t.assert_plans_used();
}

// RETRY-1 with HALT-1: a halted retry resets its count (BT.CPP
// RetryNode::halt clears try_count_) and halts its running child.
#[test]
fn retry_1_halt_clears_the_count() {
    let mut t = Twin::<Retry3>::new(TREES);
    t.plan("a", &[F, R]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.plan("a", &[F, F, F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// RETRY-1: `retry(0)` returns F without ticking the child.
#[test]
fn retry_1_zero_does_not_tick_the_child() {
    let mut t = Twin::<Retry0>::new(TREES);
    assert_eq!(t.tick(), F);
    assert_eq!(t.tick(), F);
    calls!(t, []);
}

// RETRY-2: with a child that fails synchronously, each pass yields R while
// attempts remain; `tick` passes again from the root until done (TICK-2).
#[test]
fn retry_2_yields_after_each_synchronous_failure() {
    let mut t = Twin::<Retry3>::new(TREES);
    t.plan("a", &[F, F, F]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), F);
    calls!(t, ["a"]);
    t.plan("a", &[F, F, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
    t.assert_plans_used();
}

// KRUF-1: S resets the child and returns R; R returns R; F returns F. It
// does not yield: `tick` makes one pass.
#[test]
fn kruf_1_runs_until_the_child_fails() {
    let mut t = Twin::<Kruf>::new(TREES);
    t.plan("a", &[S, R, S, F, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
    // Completed: a fresh activation.
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// KRUF-1: K returns R.
#[test]
fn kruf_1_skipped_child_returns_running() {
    let mut t = Twin::<Kruf>::new(TREES);
    t.plan("a", &[K, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    // The skipped child was not running: nothing to halt.
    t.halt();
    calls!(t, []);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
}

// KRUF-1 with HALT-1: after a success the child was reset, so a halt halts
// nothing; a running child is halted.
#[test]
fn kruf_1_halt_halts_only_a_running_child() {
    let mut t = Twin::<Kruf>::new(TREES);
    t.plan("a", &[S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, []);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.assert_plans_used();
}

// ONCE-1: the child is ticked until it completes, then never again: K on
// every later tick, and the flag survives `t.halt()`.
#[test]
fn once_1_skips_after_completion_and_survives_halt() {
    let mut t = Twin::<Once>::new(TREES);
    t.plan("a", &[R, S]).plan("b", &[R, S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    // The sequence restarts at child 0 (SEQ-2); run_once returns K, so it goes on.
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    // The root completed (TICK-3) and the flag is still set.
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    t.assert_plans_used();
}

// ONCE-1: a failure completes it too; K never does, and a halt before
// completion does not set the flag.
#[test]
fn once_1_only_completion_sets_the_flag() {
    let mut t = Twin::<Once>::new(TREES);
    t.plan("a", &[K, R, R, F]).plan("b", &[S, S]);
    // Skipped: not completed; the sequence goes on.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    t.assert_plans_used();
}

// ONCE-1: with `then_skip = false` later ticks return the stored result
// without ticking the child, across halts.
#[test]
fn once_1_then_skip_false_returns_the_stored_result() {
    let mut t = Twin::<OnceKeep>::new(TREES);
    t.plan("a", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), F);
    calls!(t, []);
    t.halt();
    calls!(t, []);
    assert_eq!(t.tick(), F);
    calls!(t, []);

    let mut t = Twin::<OnceKeep>::new(TREES);
    t.plan("a", &[R, S]).plan("b", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/decorators_more_2.bt");
const TREES2: &str = include_str!("trees/decorators_more_2.bt");

// REP-2 with TICK-2: the extra pass starts from the root, so a reactive
// parent re-checks its condition before the repeat goes on.
#[test]
fn rep_2_extra_pass_starts_from_the_root() {
    let mut t = Twin::<RepUnderReactive>::new(TREES2);
    t.plan("ok", &[S, S]).plan("a", &[S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "a", "ok?", "a"]);
    t.plan("ok", &[S, S]).plan("a", &[S, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["ok?", "a"]);
    assert_eq!(t.tick_once(), S);
    calls!(t, ["ok?", "a"]);
    t.assert_plans_used();
}

// REP-2 with SEQ-1: on the extra pass the sequence resumes at the repeat,
// not at its first child.
#[test]
fn rep_2_extra_pass_resumes_the_sequence_at_the_repeat() {
    let mut t = Twin::<RepAfterAction>::new(TREES2);
    t.plan("x", &[S]).plan("a", &[S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x", "a", "a"]);
    t.assert_plans_used();
}

// RETRY-2 and RETRY-1 under a reactive parent: each extra pass re-checks the
// condition; a preempted retry is halted, halting its running child, and its
// next activation has every attempt again.
#[test]
fn retry_1_preempted_retry_starts_over() {
    let mut t = Twin::<RetryUnderReactive>::new(TREES2);
    t.plan("ok", &[S, S, F]).plan("a", &[F, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "a", "ok?", "a"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halt a"]);
    t.plan("ok", &[S, S, S]).plan("a", &[F, F, F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "a", "ok?", "a", "ok?", "a"]);
    t.assert_plans_used();
}

// KRUF-1 with HOOK-1: after a success the decorator runs with an idle child,
// so a halt runs its own `on_halted` but not the child's.
#[test]
fn kruf_1_running_with_an_idle_child_is_halted_itself() {
    let mut t = Twin::<KrufHooked>::new(TREES2);
    t.plan("a", &[S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt k"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a", "halt k"]);
    t.assert_plans_used();
}

// ONCE-1 with HOOK-1: a running `run_once` is halted with its child; once its
// child completed it only returns K, is never running, and is not halted again.
#[test]
fn once_1_halt_hooks() {
    let mut t = Twin::<OnceHooked>::new(TREES2);
    t.plan("a", &[R, S]).plan("b", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a", "halt once"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    t.halt();
    calls!(t, ["halt b"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/decorators_more_3.bt");
const TREES3: &str = include_str!("trees/decorators_more_3.bt");

// REP-2 with SEQM-3: the memory sequence yields after `a`; on the next pass
// it completes, but it was running before that pass, so its success is not
// synchronous: the repeat starts it again in the same pass, where it yields
// again.
#[test]
fn rep_2_child_that_yields_is_not_synchronous() {
    let mut t = Twin::<RepMemory>::new(TREES3);
    t.plan("a", &[S, S, S, S]).plan("b", &[S, S, S, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["b", "a"]);
    assert_eq!(t.tick_once(), S);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "a", "b"]);
    t.assert_plans_used();
}

// REP-1 with DELAY-1: a delay that completes was running, so there is no
// yield; the repeat restarts it at once, and it waits again from that tick.
#[test]
fn rep_1_repeating_a_delay_waits_each_time() {
    let mut t = Twin::<RepDelay>::new(TREES3);
    t.plan("a", &[S, S]);
    assert_eq!(t.tick(), R);
    t.advance_ms(100);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(99);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}
