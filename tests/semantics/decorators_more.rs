//! Counting and one-shot decorators: REP, RETRY, KRUF, ONCE.

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    tree Rep3(s: Script) {
        repeat(3) { #[on_halted(s.halted("a"))] action(s.run("a")) }
    }
    tree Rep0(s: Script) {
        repeat(0) { action(s.run("a")) }
    }
    tree RepForever(s: Script) {
        repeat(forever) { #[on_halted(s.halted("a"))] action(s.run("a")) }
    }
    tree Retry3(s: Script) {
        retry(3) { #[on_halted(s.halted("a"))] action(s.run("a")) }
    }
    tree Retry0(s: Script) {
        retry(0) { action(s.run("a")) }
    }
    tree Kruf(s: Script) {
        keep_running_until_failure { #[on_halted(s.halted("a"))] action(s.run("a")) }
    }
    tree Once(s: Script) {
        sequence {
            run_once { #[on_halted(s.halted("a"))] action(s.run("a")) }
            #[on_halted(s.halted("b"))] action(s.run("b"))
        }
    }
    tree OnceKeep(s: Script) {
        sequence {
            run_once(then_skip = false) { #[on_halted(s.halted("a"))] action(s.run("a")) }
            #[on_halted(s.halted("b"))] action(s.run("b"))
        }
    }
}

// REP-1: each success counts one and resets the child; after N, S. A child
// that ran before succeeding did not complete synchronously, so there is no
// yield: the next repetition starts within the same tick.
#[test]
fn rep_1_counts_successes_and_restarts_the_child_in_the_same_tick() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[R, S, R, S, R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

// REP-1: after N successes the count is cleared: the next activation needs N again.
#[test]
fn rep_1_success_clears_the_count() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[S, S, S, S, S, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a", "a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// REP-1: a failure clears the count and returns F.
#[test]
fn rep_1_failure_clears_the_count() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[S, F, S, S, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), F);
    calls!(s, ["a"]);
    // Three more successes are needed, not two.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// REP-1: R returns R and keeps the count.
#[test]
fn rep_1_running_keeps_the_count() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[S, R, R, S, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    // Second success (not synchronous: no yield), then the third at once.
    assert_eq!(t.tick_exactly_once(&mut s), S);
    calls!(s, ["a", "a"]);
    s.assert_plans_used();
}

// REP-1: K returns K and keeps the count.
#[test]
fn rep_1_skipped_returns_skipped_and_keeps_the_count() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[S, K, S, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), K);
    calls!(s, ["a"]);
    // One success was kept: two more finish it.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a"]);
    s.assert_plans_used();
}

// REP-1 with HALT-1: a halted repeat resets its own state, the count
// (BT.CPP RepeatNode::halt clears repeat_count_), and halts its running child.
#[test]
fn rep_1_halt_clears_the_count() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[S, R]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.plan("a", &[S, S, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// REP-1: `repeat(0)` returns S without ticking the child.
#[test]
fn rep_1_zero_does_not_tick_the_child() {
    let (mut t, mut s) = (Rep0::new(), Script::new());
    assert_eq!(t.tick(&mut s), S);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, []);
}

// REP-1: `repeat(forever)` never stops on success; a non-synchronous success
// starts the child again in the same tick.
#[test]
fn rep_1_forever_never_stops_on_success() {
    let (mut t, mut s) = (RepForever::new(), Script::new());
    s.plan("a", &[R, S, R, S, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.assert_plans_used();
}

// REP-1: `repeat(forever)` returns F when its child fails.
#[test]
fn rep_1_forever_stops_on_failure() {
    let (mut t, mut s) = (RepForever::new(), Script::new());
    s.plan("a", &[R, S, F]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "a"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}

// REP-2: with a child that succeeds synchronously, each pass yields R while
// more repetitions remain; `tick` passes again from the root until done (TICK-2).
#[test]
fn rep_2_yields_after_each_synchronous_success() {
    let (mut t, mut s) = (Rep3::new(), Script::new());
    s.plan("a", &[S, S, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    // The last success does not yield: none remain.
    assert_eq!(t.tick_exactly_once(&mut s), S);
    calls!(s, ["a"]);
    s.plan("a", &[S, S, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// REP-2 with `repeat(forever)`: every synchronous success yields; `tick`
// passes again until a pass ends in R without a yield.
#[test]
fn rep_2_forever_yields_until_the_child_runs() {
    let (mut t, mut s) = (RepForever::new(), Script::new());
    s.plan("a", &[S, S, R]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.plan("a", &[S, S, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// RETRY-1: each failure counts one attempt and resets the child; after N, F.
// A child that ran before failing did not fail synchronously: no yield.
#[test]
fn retry_1_counts_failures_and_restarts_the_child_in_the_same_tick() {
    let (mut t, mut s) = (Retry3::new(), Script::new());
    s.plan("a", &[R, F, R, F, R, F]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a"]);
    // Cleared: the next activation has three attempts again.
    s.plan("a", &[F, F, F]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// RETRY-1: a success clears the count and returns S.
#[test]
fn retry_1_success_clears_the_count() {
    let (mut t, mut s) = (Retry3::new(), Script::new());
    s.plan("a", &[F, S, F, F, F]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), S);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// RETRY-1: R returns R and keeps the count.
#[test]
fn retry_1_running_keeps_the_count() {
    let (mut t, mut s) = (Retry3::new(), Script::new());
    s.plan("a", &[F, R, F, F]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), F);
    calls!(s, ["a", "a"]);
    s.assert_plans_used();
}

// RETRY-1: K returns K and keeps the count.
#[test]
fn retry_1_skipped_returns_skipped_and_keeps_the_count() {
    let (mut t, mut s) = (Retry3::new(), Script::new());
    s.plan("a", &[F, K, F, F]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), K);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "a"]);
    s.assert_plans_used();
}

// RETRY-1 with HALT-1: a halted retry resets its count (BT.CPP
// RetryNode::halt clears try_count_) and halts its running child.
#[test]
fn retry_1_halt_clears_the_count() {
    let (mut t, mut s) = (Retry3::new(), Script::new());
    s.plan("a", &[F, R]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.plan("a", &[F, F, F]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// RETRY-1: `retry(0)` returns F without ticking the child.
#[test]
fn retry_1_zero_does_not_tick_the_child() {
    let (mut t, mut s) = (Retry0::new(), Script::new());
    assert_eq!(t.tick(&mut s), F);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, []);
}

// RETRY-2: with a child that fails synchronously, each pass yields R while
// attempts remain; `tick` passes again from the root until done (TICK-2).
#[test]
fn retry_2_yields_after_each_synchronous_failure() {
    let (mut t, mut s) = (Retry3::new(), Script::new());
    s.plan("a", &[F, F, F]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), F);
    calls!(s, ["a"]);
    s.plan("a", &[F, F, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "a", "a"]);
    s.assert_plans_used();
}

// KRUF-1: S resets the child and returns R; R returns R; F returns F. It
// does not yield: `tick` makes one pass.
#[test]
fn kruf_1_runs_until_the_child_fails() {
    let (mut t, mut s) = (Kruf::new(), Script::new());
    s.plan("a", &[S, R, S, F, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a"]);
    // Completed: a fresh activation.
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

// KRUF-1: K returns R.
#[test]
fn kruf_1_skipped_child_returns_running() {
    let (mut t, mut s) = (Kruf::new(), Script::new());
    s.plan("a", &[K, F]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    // The skipped child was not running: nothing to halt.
    t.halt(&mut s);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a"]);
}

// KRUF-1 with HALT-1: after a success the child was reset, so a halt halts
// nothing; a running child is halted.
#[test]
fn kruf_1_halt_halts_only_a_running_child() {
    let (mut t, mut s) = (Kruf::new(), Script::new());
    s.plan("a", &[S, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.assert_plans_used();
}

// ONCE-1: the child is ticked until it completes, then never again: K on
// every later tick, and the flag survives `t.halt()`.
#[test]
fn once_1_skips_after_completion_and_survives_halt() {
    let (mut t, mut s) = (Once::new(), Script::new());
    s.plan("a", &[R, S]).plan("b", &[R, S, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    t.halt(&mut s);
    calls!(s, ["halt b"]);
    // The sequence restarts at child 0 (SEQ-2); run_once returns K, so it goes on.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    // The root completed (TICK-3) and the flag is still set.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    s.assert_plans_used();
}

// ONCE-1: a failure completes it too; K never does, and a halt before
// completion does not set the flag.
#[test]
fn once_1_only_completion_sets_the_flag() {
    let (mut t, mut s) = (Once::new(), Script::new());
    s.plan("a", &[K, R, R, F]).plan("b", &[S, S]);
    // Skipped: not completed; the sequence goes on.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    s.assert_plans_used();
}

// ONCE-1: with `then_skip = false` later ticks return the stored result
// without ticking the child, across halts.
#[test]
fn once_1_then_skip_false_returns_the_stored_result() {
    let (mut t, mut s) = (OnceKeep::new(), Script::new());
    s.plan("a", &[F]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, []);
    t.halt(&mut s);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, []);

    let (mut t, mut s) = (OnceKeep::new(), Script::new());
    s.plan("a", &[R, S]).plan("b", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    t.halt(&mut s);
    calls!(s, ["halt b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    s.assert_plans_used();
}

bt! {
    tree RepUnderReactive(s: Script) {
        reactive_sequence {
            condition(s.check("ok"))
            repeat(2) { action(s.run("a")) }
        }
    }
    tree RepAfterAction(s: Script) {
        sequence {
            action(s.run("x"))
            repeat(2) { action(s.run("a")) }
        }
    }
    tree RetryUnderReactive(s: Script) {
        reactive_sequence {
            condition(s.check("ok"))
            retry(3) { #[on_halted(s.halted("a"))] action(s.run("a")) }
        }
    }
    tree KrufHooked(s: Script) {
        #[on_halted(s.halted("k"))]
        keep_running_until_failure { #[on_halted(s.halted("a"))] action(s.run("a")) }
    }
    tree OnceHooked(s: Script) {
        sequence {
            #[on_halted(s.halted("once"))]
            run_once { #[on_halted(s.halted("a"))] action(s.run("a")) }
            #[on_halted(s.halted("b"))] action(s.run("b"))
        }
    }
}

// REP-2 with TICK-2: the extra pass starts from the root, so a reactive
// parent re-checks its condition before the repeat goes on.
#[test]
fn rep_2_extra_pass_starts_from_the_root() {
    let (mut t, mut s) = (RepUnderReactive::new(), Script::new());
    s.plan("ok", &[S, S]).plan("a", &[S, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ok?", "a", "ok?", "a"]);
    s.plan("ok", &[S, S]).plan("a", &[S, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["ok?", "a"]);
    assert_eq!(t.tick_exactly_once(&mut s), S);
    calls!(s, ["ok?", "a"]);
    s.assert_plans_used();
}

// REP-2 with SEQ-1: on the extra pass the sequence resumes at the repeat,
// not at its first child.
#[test]
fn rep_2_extra_pass_resumes_the_sequence_at_the_repeat() {
    let (mut t, mut s) = (RepAfterAction::new(), Script::new());
    s.plan("x", &[S]).plan("a", &[S, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["x", "a", "a"]);
    s.assert_plans_used();
}

// RETRY-2 and RETRY-1 under a reactive parent: each extra pass re-checks the
// condition; a preempted retry is halted, halting its running child, and its
// next activation has every attempt again.
#[test]
fn retry_1_preempted_retry_starts_over() {
    let (mut t, mut s) = (RetryUnderReactive::new(), Script::new());
    s.plan("ok", &[S, S, F]).plan("a", &[F, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "a", "ok?", "a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["ok?", "halt a"]);
    s.plan("ok", &[S, S, S]).plan("a", &[F, F, F]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["ok?", "a", "ok?", "a", "ok?", "a"]);
    s.assert_plans_used();
}

// KRUF-1 with HOOK-1: after a success the decorator runs with an idle child,
// so a halt runs its own `on_halted` but not the child's.
#[test]
fn kruf_1_running_with_an_idle_child_is_halted_itself() {
    let (mut t, mut s) = (KrufHooked::new(), Script::new());
    s.plan("a", &[S, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt k"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a", "halt k"]);
    s.assert_plans_used();
}

// ONCE-1 with HOOK-1: a running `run_once` is halted with its child; once its
// child completed it only returns K, is never running, and is not halted again.
#[test]
fn once_1_halt_hooks() {
    let (mut t, mut s) = (OnceHooked::new(), Script::new());
    s.plan("a", &[R, S]).plan("b", &[R, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a", "halt once"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    t.halt(&mut s);
    calls!(s, ["halt b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["b"]);
    t.halt(&mut s);
    calls!(s, ["halt b"]);
    s.assert_plans_used();
}

bt! {
    tree RepMemory(s: Script) {
        repeat(2) {
            sequence_with_memory {
                action(s.run("a"))
                action(s.run("b"))
            }
        }
    }
    tree RepDelay(s: Script) {
        repeat(2) {
            delay(100ms) { action(s.run("a")) }
        }
    }
}

// REP-2 with SEQM-3: the memory sequence yields after `a`; on the next pass
// it completes, but it was running before that pass, so its success is not
// synchronous: the repeat starts it again in the same pass, where it yields
// again.
#[test]
fn rep_2_child_that_yields_is_not_synchronous() {
    let (mut t, mut s) = (RepMemory::new(), Script::new());
    s.plan("a", &[S, S, S, S]).plan("b", &[S, S, S, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["b", "a"]);
    assert_eq!(t.tick_exactly_once(&mut s), S);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "a", "b"]);
    s.assert_plans_used();
}

// REP-1 with DELAY-1: a delay that completes was running, so there is no
// yield; the repeat restarts it at once, and it waits again from that tick.
#[test]
fn rep_1_repeating_a_delay_waits_each_time() {
    let (mut t, mut s) = (RepDelay::new(), Script::new());
    s.plan("a", &[S, S]);
    assert_eq!(t.tick(&mut s), R);
    s.advance_ms(100);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    s.advance_ms(99);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(1);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}
