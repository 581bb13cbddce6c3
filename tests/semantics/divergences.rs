//! Deliberate divergences from BT.CPP 4.10: DIV-1 to DIV-7 (DIV-6's second
//! case, DIV-8 and DIV-9 are in `conformance.rs`).

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    tree IteSkipped(s: Script) {
        if_then_else {
            action(s.run("c"))
            #[on_halted(s.halted("t"))] action(s.run("t"))
            action(s.run("e"))
        }
    }
    tree IteSkipIf(s: Script) {
        if_then_else {
            #[skip_if(true)] condition(s.check("x"))
            action(s.run("t"))
        }
    }
    tree WdeSkipped(s: Script) {
        while_do_else {
            action(s.run("c"))
            #[on_halted(s.halted("d"))] action(s.run("d"))
            #[on_halted(s.halted("e"))] action(s.run("e"))
        }
    }
    tree WdeSkipIf(s: Script) {
        while_do_else {
            #[skip_if(true)] condition(s.check("x"))
            action(s.run("d"))
        }
    }
}

// DIV-1: a skipped condition child of if_then_else makes it return K
// (BT.CPP throws); nothing is stored, so the next tick checks it again.
#[test]
fn div_1_if_then_else_skipped_condition() {
    let (mut t, mut s) = (IteSkipped::new(), Script::new());
    s.plan("c", &[K, S]).plan("t", &[R, S]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["c"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "t"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["t"]);
    s.assert_plans_used();
}

// DIV-1: the same with a `#[skip_if]` guard on the condition child.
#[test]
fn div_1_if_then_else_skip_if_condition() {
    let (mut t, mut s) = (IteSkipIf::new(), Script::new());
    assert_eq!(t.tick(&mut s), K);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, []);
}

// DIV-1: a skipped condition child of while_do_else makes it return K.
#[test]
fn div_1_while_do_else_skipped_condition() {
    let (mut t, mut s) = (WdeSkipped::new(), Script::new());
    s.plan("c", &[K, F]).plan("e", &[S]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "e"]);
    s.assert_plans_used();
}

// DIV-1 with STATUS-1 and HALT-2: a while_do_else that returns K stays idle,
// so a branch running from an earlier tick is halted, not left running.
#[test]
fn div_1_while_do_else_skipped_condition_halts_the_running_branch() {
    let (mut t, mut s) = (WdeSkipped::new(), Script::new());
    s.plan("c", &[S, K, S]).plan("d", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["c", "halt d"]);
    t.halt(&mut s);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "d"]);
    s.assert_plans_used();
}

// DIV-1: the same with a `#[skip_if]` guard on the condition child.
#[test]
fn div_1_while_do_else_skip_if_condition() {
    let (mut t, mut s) = (WdeSkipIf::new(), Script::new());
    assert_eq!(t.tick(&mut s), K);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, []);
}

bt! {
    tree ParDefault(s: Script) {
        parallel {
            action(s.run("a"))
            action(s.run("b"))
            action(s.run("c"))
        }
    }
    tree ParMinusTwo(s: Script) {
        parallel(success = -2) {
            action(s.run("a"))
            action(s.run("b"))
            action(s.run("c"))
        }
    }
    tree ParMinusTwoGuarded(s: Script) {
        parallel(success = -2) {
            #[skip_if(s.check("ga"))] action(s.run("a"))
            #[skip_if(s.check("gb"))] action(s.run("b"))
            #[skip_if(s.check("gc"))] action(s.run("c"))
        }
    }
    tree ParTwo(s: Script) {
        parallel(success = 2) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
        }
    }
    tree ParTwoOfTwo(s: Script) {
        parallel(success = 2) {
            action(s.run("a"))
            action(s.run("b"))
        }
    }
}

// DIV-2: a parallel whose children were all skipped returns K (BT.CPP
// returns S); it stays idle and the next tick is a fresh activation.
#[test]
fn div_2_all_skipped_parallel_returns_k() {
    let (mut t, mut s) = (ParDefault::new(), Script::new());
    s.plan("a", &[K, S]).plan("b", &[K, S]).plan("c", &[K, S]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    s.assert_plans_used();
}

// DIV-2: with a positive threshold too, all skipped is K (not F: the
// unreachable threshold of DIV-3 does not apply when nothing was ticked).
#[test]
fn div_2_all_skipped_with_a_positive_threshold() {
    let (mut t, mut s) = (ParTwo::new(), Script::new());
    s.plan("a", &[K]).plan("b", &[K]).plan("c", &[K]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}

// PAR-2 and DIV-2: with success = -2 (two of three), the two skipped
// children are enough, so the node succeeds before `c`, as in BT.CPP; DIV-2
// applies only when every child was seen skipped.
#[test]
fn div_2_skipped_children_meet_a_negative_threshold_before_the_last() {
    let (mut t, mut s) = (ParMinusTwo::new(), Script::new());
    s.plan("a", &[K, S]).plan("b", &[K, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b"]);
    s.assert_plans_used();
}

// PAR-2 and DIV-2: the same with guards: the first two guards skip their
// children, which meets the threshold, so the third guard is not evaluated.
#[test]
fn div_2_skipped_by_guards_meet_a_negative_threshold() {
    let (mut t, mut s) = (ParMinusTwoGuarded::new(), Script::new());
    s.plan("ga", &[S]).plan("gb", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ga?", "gb?"]);
    s.assert_plans_used();
}

// DIV-3: with a positive success threshold skipped children count as
// neither: once the running and unticked children cannot make up the
// threshold, the node returns F (BT.CPP stays R forever), halting the
// running child.
#[test]
fn div_3_unreachable_threshold_with_skipped_children_fails() {
    let (mut t, mut s) = (ParTwo::new(), Script::new());
    s.plan("a", &[R, R]).plan("b", &[K, S]).plan("c", &[K, S]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "c", "halt a"]);
    // A fresh activation: reachable again, so it runs to success.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c", "halt a"]);
    s.assert_plans_used();
}

// DIV-3: one success and the only other child skipped: 2 cannot be reached.
#[test]
fn div_3_success_and_skip_of_two_fails() {
    let (mut t, mut s) = (ParTwoOfTwo::new(), Script::new());
    s.plan("a", &[S]).plan("b", &[K]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b"]);
    s.assert_plans_used();
}

// DIV-3: while a running child can still make up the threshold the node
// runs on; the skipped child is ticked again only if it is reached.
#[test]
fn div_3_reachable_threshold_keeps_running() {
    let (mut t, mut s) = (ParTwo::new(), Script::new());
    s.plan("a", &[R, S]).plan("b", &[K]).plan("c", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

bt! {
    tree Timed(s: Script) {
        timeout(100ms) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
        }
    }
    tree Delayed(s: Script) {
        delay(1s) {
            action(s.run("a"))
        }
    }
    tree Slept(s: Script) {
        sequence {
            sleep(250ms)
            action(s.run("a"))
        }
    }
}

// DIV-4: the timeout reads the clock when ticked: the child is halted on the
// first tick at or after the deadline, without being ticked; the next
// activation makes one pass per tick (no pending extra wake-up, BT.CPP's
// timer would tick the running child twice).
#[test]
fn div_4_timeout_halts_on_the_first_tick_at_the_deadline() {
    let (mut t, mut s) = (Timed::new(), Script::new());
    s.plan("a", &[R, R, R, R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    s.advance_ms(99);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    s.advance_ms(1);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["halt a"]);
    // A new activation: a new deadline at 200 ms, one call per tick.
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    s.advance_ms(50);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

// DIV-4: there is no timer thread: a deadline long past is noticed by the
// next tick, which halts the child then.
#[test]
fn div_4_timeout_noticed_by_a_late_tick() {
    let (mut t, mut s) = (Timed::new(), Script::new());
    s.plan("a", &[R, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    s.advance_ms(500);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["halt a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.assert_plans_used();
}

// DIV-4: a delay reads the clock when ticked; once it has passed, the child
// is ticked once per tick; a new activation waits the whole delay again.
#[test]
fn div_4_delay_reads_the_clock_when_ticked() {
    let (mut t, mut s) = (Delayed::new(), Script::new());
    s.plan("a", &[R, S, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(999);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(1);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(1000);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

// DIV-4: a sleep reads the clock when ticked.
#[test]
fn div_4_sleep_reads_the_clock_when_ticked() {
    let (mut t, mut s) = (Slept::new(), Script::new());
    s.plan("a", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(249);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(1);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

bt! {
    tree OnlyConditions(s: Script) {
        fallback {
            sequence {
                condition(s.check("x"))
                condition(s.check("y"))
            }
            inverter {
                condition(s.check("z"))
            }
        }
    }
}

// DIV-5: a condition is a `bool`, S or F, never R: a tree of conditions can
// never run, so it stores nothing and a halt has nothing to do.
#[test]
fn div_5_conditions_never_run() {
    let (mut t, mut s) = (OnlyConditions::new(), Script::new());
    s.plan("x", &[S, S, F])
        .plan("y", &[F, S])
        .plan("z", &[F, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["x?", "y?", "z?"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["x?", "y?"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["x?", "z?"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
    assert_eq!(core::mem::size_of::<OnlyConditions>(), 0);
}

bt! {
    tree MemYield(s: Script) {
        sequence_with_memory {
            action(s.run("a"))
            action(s.run("b"))
        }
    }
}

// DIV-6: the yield seen by `tick_exactly_once` (SEQM-3: `a` succeeded
// synchronously) belongs to that call: a later `tick` makes one pass, as
// its own result R comes with no yield (BT.CPP would pass twice).
#[test]
fn div_6_yield_does_not_outlive_tick_exactly_once() {
    let (mut t, mut s) = (MemYield::new(), Script::new());
    s.plan("a", &[S]).plan("b", &[R, S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    s.assert_plans_used();
}

// DIV-6 against TICK-2: a yield within the same `tick` does pass again.
#[test]
fn div_6_yield_within_tick_passes_again() {
    let (mut t, mut s) = (MemYield::new(), Script::new());
    s.plan("a", &[S]).plan("b", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    s.assert_plans_used();
}

bt! {
    tree Finished(s: Script) {
        #[on_halted(s.halted("seq"))]
        sequence {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("par"))]
            parallel {
                #[on_halted(s.halted("b"))] action(s.run("b"))
                #[on_halted(s.halted("c"))] action(s.run("c"))
            }
        }
    }
}

// DIV-7: halting the tree runs `#[on_halted]` only on running nodes, innermost
// first; the finished `a` and `b` (BT.CPP's `_onHalted` would run there too)
// are not halted.
#[test]
fn div_7_on_halted_skips_finished_nodes() {
    let (mut t, mut s) = (Finished::new(), Script::new());
    s.plan("a", &[S, S]).plan("b", &[S, S]).plan("c", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, ["halt c", "halt par", "halt seq"]);
    t.halt(&mut s);
    calls!(s, []);
    // Completed: every node finished, and a halt runs no hook at all.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}
