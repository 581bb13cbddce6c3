//! Deliberate divergences from BT.CPP 4.10: DIV-1 to DIV-7 (DIV-6's second
//! case, DIV-8 and DIV-9 are in `conformance.rs`).

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/divergences.bt");
const TREES: &str = include_str!("trees/divergences.bt");

// DIV-1: a skipped condition child of if_then_else makes it return K
// (BT.CPP throws); nothing is stored, so the next tick checks it again.
#[test]
fn div_1_if_then_else_skipped_condition() {
    let mut t = Twin::<IteSkipped>::new(TREES);
    t.plan("c", &[K, S]).plan("t", &[R, S]);
    assert_eq!(t.tick(), K);
    calls!(t, ["c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "t"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["t"]);
    t.assert_plans_used();
}

// DIV-1: the same with a `#[skip_if]` guard on the condition child.
#[test]
fn div_1_if_then_else_skip_if_condition() {
    let mut t = Twin::<IteSkipIf>::new(TREES);
    assert_eq!(t.tick(), K);
    assert_eq!(t.tick(), K);
    calls!(t, []);
}

// DIV-1: a skipped condition child of while_do_else makes it return K.
#[test]
fn div_1_while_do_else_skipped_condition() {
    let mut t = Twin::<WdeSkipped>::new(TREES);
    t.plan("c", &[K, F]).plan("e", &[S]);
    assert_eq!(t.tick(), K);
    calls!(t, ["c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "e"]);
    t.assert_plans_used();
}

// DIV-1 with STATUS-1 and HALT-2: a while_do_else that returns K stays idle,
// so a branch running from an earlier tick is halted, not left running.
#[test]
fn div_1_while_do_else_skipped_condition_halts_the_running_branch() {
    let mut t = Twin::<WdeSkipped>::new(TREES);
    t.plan("c", &[S, K, S]).plan("d", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["c", "halt d"]);
    t.halt();
    calls!(t, []);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "d"]);
    t.assert_plans_used();
}

// DIV-1: the same with a `#[skip_if]` guard on the condition child.
#[test]
fn div_1_while_do_else_skip_if_condition() {
    let mut t = Twin::<WdeSkipIf>::new(TREES);
    assert_eq!(t.tick(), K);
    assert_eq!(t.tick(), K);
    calls!(t, []);
}

bt::bt_file!("tests/semantics/trees/divergences_2.bt");
const TREES2: &str = include_str!("trees/divergences_2.bt");

// DIV-2: a parallel whose children were all skipped returns K (BT.CPP
// returns S); it stays idle and the next tick is a fresh activation.
#[test]
fn div_2_all_skipped_parallel_returns_k() {
    let mut t = Twin::<ParDefault>::new(TREES2);
    t.plan("a", &[K, S]).plan("b", &[K, S]).plan("c", &[K, S]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// DIV-2: with a positive threshold too, all skipped is K (not F: the
// unreachable threshold of DIV-3 does not apply when nothing was ticked).
#[test]
fn div_2_all_skipped_with_a_positive_threshold() {
    let mut t = Twin::<ParTwo>::new(TREES2);
    t.plan("a", &[K]).plan("b", &[K]).plan("c", &[K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}

// PAR-2 and DIV-2: with success = -2 (two of three), the two skipped
// children are enough, so the node succeeds before `c`, as in BT.CPP; DIV-2
// applies only when every child was seen skipped.
#[test]
fn div_2_skipped_children_meet_a_negative_threshold_before_the_last() {
    let mut t = Twin::<ParMinusTwo>::new(TREES2);
    t.plan("a", &[K, S]).plan("b", &[K, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    t.assert_plans_used();
}

// PAR-2 and DIV-2: the same with guards: the first two guards skip their
// children, which meets the threshold, so the third guard is not evaluated.
#[test]
fn div_2_skipped_by_guards_meet_a_negative_threshold() {
    let mut t = Twin::<ParMinusTwoGuarded>::new(TREES2);
    t.plan("ga", &[S]).plan("gb", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ga?", "gb?"]);
    t.assert_plans_used();
}

// DIV-3: with a positive success threshold skipped children count as
// neither: once the running and unticked children cannot make up the
// threshold, the node returns F (BT.CPP stays R forever), halting the
// running child.
#[test]
fn div_3_unreachable_threshold_with_skipped_children_fails() {
    let mut t = Twin::<ParTwo>::new(TREES2);
    t.plan("a", &[R, R]).plan("b", &[K, S]).plan("c", &[K, S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c", "halt a"]);
    // A fresh activation: reachable again, so it runs to success.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c", "halt a"]);
    t.assert_plans_used();
}

// DIV-3: one success and the only other child skipped: 2 cannot be reached.
#[test]
fn div_3_success_and_skip_of_two_fails() {
    let mut t = Twin::<ParTwoOfTwo>::new(TREES2);
    t.plan("a", &[S]).plan("b", &[K]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b"]);
    t.assert_plans_used();
}

// DIV-3: while a running child can still make up the threshold the node
// runs on; the skipped child is ticked again only if it is reached.
#[test]
fn div_3_reachable_threshold_keeps_running() {
    let mut t = Twin::<ParTwo>::new(TREES2);
    t.plan("a", &[R, S]).plan("b", &[K]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/divergences_3.bt");
const TREES3: &str = include_str!("trees/divergences_3.bt");

// DIV-4: the timeout reads the clock when ticked: the child is halted on the
// first tick at or after the deadline, without being ticked; the next
// activation makes one pass per tick (no pending extra wake-up, BT.CPP's
// timer would tick the running child twice).
#[test]
fn div_4_timeout_halts_on_the_first_tick_at_the_deadline() {
    let mut t = Twin::<Timed>::new(TREES3);
    t.plan("a", &[R, R, R, R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(99);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(1);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt a"]);
    // A new activation: a new deadline at 200 ms, one call per tick.
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(50);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// DIV-4: there is no timer thread: a deadline long past is noticed by the
// next tick, which halts the child then.
#[test]
fn div_4_timeout_noticed_by_a_late_tick() {
    let mut t = Twin::<Timed>::new(TREES3);
    t.plan("a", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.advance_ms(500);
    calls!(t, []);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.assert_plans_used();
}

// DIV-4: a delay reads the clock when ticked; once it has passed, the child
// is ticked once per tick; a new activation waits the whole delay again.
#[test]
fn div_4_delay_reads_the_clock_when_ticked() {
    let mut t = Twin::<Delayed>::new(TREES3);
    t.plan("a", &[R, S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(999);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1000);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// DIV-4: a sleep reads the clock when ticked.
#[test]
fn div_4_sleep_reads_the_clock_when_ticked() {
    let mut t = Twin::<Slept>::new(TREES3);
    t.plan("a", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(249);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/divergences_4.bt");
const TREES4: &str = include_str!("trees/divergences_4.bt");

// DIV-5: a condition is a `bool`, S or F, never R: a tree of conditions can
// never run, so it stores nothing and a halt has nothing to do.
#[test]
fn div_5_conditions_never_run() {
    let mut t = Twin::<OnlyConditions>::new(TREES4);
    t.plan("x", &[S, S, F])
        .plan("y", &[F, S])
        .plan("z", &[F, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?", "y?", "z?"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?", "y?"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?", "z?"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
    assert_eq!(core::mem::size_of::<OnlyConditions>(), 0);
}

bt::bt_file!("tests/semantics/trees/divergences_5.bt");
const TREES5: &str = include_str!("trees/divergences_5.bt");

// DIV-6: the yield seen by `tick_exactly_once` (SEQM-3: `a` succeeded
// synchronously) belongs to that call: a later `tick` makes one pass, as
// its own result R comes with no yield (BT.CPP would pass twice).
#[test]
fn div_6_yield_does_not_outlive_tick_exactly_once() {
    let mut t = Twin::<MemYield>::new(TREES5);
    t.plan("a", &[S]).plan("b", &[R, S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    t.assert_plans_used();
}

// DIV-6 against TICK-2: a yield within the same `tick` does pass again.
#[test]
fn div_6_yield_within_tick_passes_again() {
    let mut t = Twin::<MemYield>::new(TREES5);
    t.plan("a", &[S]).plan("b", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/divergences_6.bt");
const TREES6: &str = include_str!("trees/divergences_6.bt");

// DIV-7: halting the tree runs `#[on_halted]` only on running nodes, innermost
// first; the finished `a` and `b` (BT.CPP's `_onHalted` would run there too)
// are not halted.
#[test]
fn div_7_on_halted_skips_finished_nodes() {
    let mut t = Twin::<Finished>::new(TREES6);
    t.plan("a", &[S, S]).plan("b", &[S, S]).plan("c", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, ["halt c", "halt par", "halt seq"]);
    t.halt();
    calls!(t, []);
    // Completed: every node finished, and a halt runs no hook at all.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}
