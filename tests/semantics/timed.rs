//! Nodes that read the clock, and the constant leaves: DELAY-1, TIMEOUT-1, LEAF-4.
//! The script's `ManualClock` only moves on `advance_ms`.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/timed.bt");
const TREES: &str = include_str!("trees/timed.bt");

// DELAY-1: the first tick records the time and returns R without ticking the
// child; R until the delay has passed; then the child is ticked on every tick
// until it completes, and its result is returned.
#[test]
fn delay_1_waits_then_ticks_the_child() {
    let mut t = Twin::<Delay>::new(TREES);
    t.plan("a", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(60);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(39);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(500);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// DELAY-1: a completed delay starts afresh: the next activation waits the
// whole delay again, and a failing child gives F.
#[test]
fn delay_1_next_activation_waits_again() {
    let mut t = Twin::<Delay>::new(TREES);
    t.plan("a", &[S, F]);
    assert_eq!(t.tick(), R);
    t.advance_ms(100);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    // Even with a delay's worth of time gone, the first tick only records it.
    t.advance_ms(1000);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(99);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// DELAY-1: a halt forgets the start time; a halt while waiting halts no child.
#[test]
fn delay_1_halt_forgets_the_start() {
    let mut t = Twin::<Delay>::new(TREES);
    t.plan("a", &[S]);
    assert_eq!(t.tick(), R);
    t.advance_ms(80);
    t.halt();
    calls!(t, []);
    t.advance_ms(80);
    // 160ms since the first start, but a new activation starts now.
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(99);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// DELAY-1 with HALT-1: halting a delay whose child runs halts the child, and
// the next activation waits the whole delay again.
#[test]
fn delay_1_halt_halts_the_running_child() {
    let mut t = Twin::<Delay>::new(TREES);
    t.plan("a", &[R, S]);
    assert_eq!(t.tick(), R);
    t.advance_ms(100);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(100);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// TIMEOUT-1: the child is ticked on the first tick; a child completing
// before the deadline gives its result.
#[test]
fn timeout_1_child_finishing_in_time_gives_its_result() {
    let mut t = Twin::<Timeout>::new(TREES);
    t.plan("a", &[R, R, S, F, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(50);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(49);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    // A fresh activation (its start is now); the child fails at once.
    t.advance_ms(300);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// TIMEOUT-1: on the first tick at or after the deadline the running child is
// halted and F returned, without ticking the child.
#[test]
fn timeout_1_deadline_halts_the_child_and_fails() {
    let mut t = Twin::<Timeout>::new(TREES);
    t.plan("a", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(99);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(1);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt a"]);
    // Completed: the next activation starts a new timeout and ticks the child.
    t.plan("a", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    // Long after the deadline: still only the halt (DIV-4).
    t.advance_ms(1000);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt a"]);
    t.assert_plans_used();
}

// TIMEOUT-1: a halt forgets the start time, so the next activation gets the
// whole timeout again.
#[test]
fn timeout_1_halt_forgets_the_start() {
    let mut t = Twin::<Timeout>::new(TREES);
    t.plan("a", &[R, R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(80);
    t.halt();
    calls!(t, ["halt a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    // 160ms since the first start, 80ms since this one.
    t.advance_ms(80);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(20);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt a"]);
    t.assert_plans_used();
}

// LEAF-4: `sleep(D)` is R until D has passed since it started, then S.
#[test]
fn leaf_4_sleep_runs_until_its_duration_has_passed() {
    let mut t = Twin::<Sleep>::new(TREES);
    assert_eq!(t.tick(), R);
    t.advance_ms(249);
    assert_eq!(t.tick(), R);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    // A new activation starts a new sleep.
    assert_eq!(t.tick(), R);
    t.advance_ms(250);
    assert_eq!(t.tick(), S);
    calls!(t, []);
}

// LEAF-4: halting a sleep forgets its start (and runs its `on_halted`, HOOK-1).
#[test]
fn leaf_4_halted_sleep_forgets_its_start() {
    let mut t = Twin::<Sleep>::new(TREES);
    assert_eq!(t.tick(), R);
    t.advance_ms(200);
    t.halt();
    calls!(t, ["halt z"]);
    assert_eq!(t.tick(), R);
    t.advance_ms(200);
    assert_eq!(t.tick(), R);
    t.advance_ms(50);
    assert_eq!(t.tick(), S);
    // Completed: a halt does nothing.
    t.halt();
    calls!(t, []);
}

// LEAF-4: a sleep in a sequence holds the sequence until it is over.
#[test]
fn leaf_4_sleep_then_act() {
    let mut t = Twin::<SleepThen>::new(TREES);
    t.plan("a", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(250);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// LEAF-4: `sleep(0ms)` succeeds at once.
#[test]
fn leaf_4_zero_sleep_succeeds_at_once() {
    let mut t = Twin::<SleepZero>::new(TREES);
    t.plan("a", &[S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// LEAF-4: `always_success` succeeds, `always_failure` fails.
#[test]
fn leaf_4_always_success_and_always_failure() {
    let mut t = Twin::<AlwaysS>::new(TREES);
    t.plan("a", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a"]);

    let mut t = Twin::<AlwaysF>::new(TREES);
    t.plan("a", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);

    let mut t = Twin::<AlwaysFSeq>::new(TREES);
    assert_eq!(t.tick(), F);
    calls!(t, []);
}

bt::bt_file!("tests/semantics/trees/timed_2.bt");
const TREES2: &str = include_str!("trees/timed_2.bt");

// DELAY-1 with HOOK-1: a waiting delay is running, so halting it runs its
// own `on_halted` (its child is idle and is not halted).
#[test]
fn delay_1_waiting_delay_is_halted_itself() {
    let mut t = Twin::<DelayHooked>::new(TREES2);
    t.plan("a", &[R]);
    assert_eq!(t.tick(), R);
    t.halt();
    calls!(t, ["halt d"]);
    assert_eq!(t.tick(), R);
    t.advance_ms(100);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a", "halt d"]);
    t.assert_plans_used();
}

// TIMEOUT-1 with RSEQ-1: a timeout preempted by a reactive parent halts its
// child and forgets its start.
#[test]
fn timeout_1_preempted_timeout_forgets_its_start() {
    let mut t = Twin::<TimeoutUnderReactive>::new(TREES2);
    t.plan("ok", &[S, F, S, S, S]).plan("a", &[R, R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "a"]);
    t.advance_ms(80);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halt a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "a"]);
    t.advance_ms(80);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "a"]);
    t.advance_ms(20);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halt a"]);
    t.assert_plans_used();
}

// LEAF-4 with RSEQ-1: a preempted sleep is halted and forgets its start.
#[test]
fn leaf_4_preempted_sleep_forgets_its_start() {
    let mut t = Twin::<SleepUnderReactive>::new(TREES2);
    t.plan("ok", &[S, F, S, S, S]);
    assert_eq!(t.tick(), R);
    t.advance_ms(60);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "ok?", "halt z"]);
    assert_eq!(t.tick(), R);
    t.advance_ms(60);
    assert_eq!(t.tick(), R);
    t.advance_ms(40);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "ok?", "ok?"]);
    t.assert_plans_used();
}

// TIMEOUT-1 and LEAF-4: a sleep longer than the timeout is halted at the
// deadline; a shorter one finishes and gives S.
#[test]
fn timeout_1_around_a_sleep() {
    let mut t = Twin::<TimeoutSleepShort>::new(TREES2);
    assert_eq!(t.tick(), R);
    t.advance_ms(100);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt z"]);

    let mut t = Twin::<TimeoutSleepLong>::new(TREES2);
    assert_eq!(t.tick(), R);
    t.advance_ms(249);
    assert_eq!(t.tick(), R);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    calls!(t, []);
}
