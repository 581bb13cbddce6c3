//! Parallel nodes: PAR-1, PAR-2, PAR-3, PALL-1.

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    tree Par3(s: Script) {
        parallel {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
        }
    }
    tree ParAny(s: Script) {
        parallel(success = 1) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
        }
    }
    tree ParTwoTwo(s: Script) {
        parallel(success = 2, failure = 2) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
        }
    }
    tree ParUnreachable(s: Script) {
        parallel(success = 2, failure = 3) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
        }
    }
    // Four children: -3 means 4 - 3 + 1 = 2 for both thresholds.
    tree ParNeg(s: Script) {
        parallel(success = -3, failure = -3) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
            #[on_halted(s.halted("d"))] action(s.run("d"))
        }
    }
    tree Pall2(s: Script) {
        parallel_all {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
        }
    }
    tree PallTwo(s: Script) {
        parallel_all(max_failures = 2) {
            #[on_halted(s.halted("a"))] action(s.run("a"))
            #[on_halted(s.halted("b"))] action(s.run("b"))
            #[on_halted(s.halted("c"))] action(s.run("c"))
        }
    }
    // Three children: -1 means 3 - 1 + 1 = 3.
    tree PallNeg(s: Script) {
        parallel_all(max_failures = -1) {
            action(s.run("a"))
            action(s.run("b"))
            action(s.run("c"))
        }
    }
}

// PAR-1: by default the success threshold is -1, every child; completed
// children are not ticked again within the activation (PAR-2).
#[test]
fn par_1_default_success_needs_every_child() {
    let (mut t, mut s) = (Par3::new(), Script::new());
    s.plan("a", &[R, S, S])
        .plan("b", &[S, S])
        .plan("c", &[R, R, S, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c"]);
    // A new activation ticks every child again.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    s.assert_plans_used();
}

// PAR-1: by default the failure threshold is 1: the first failure ends the
// node before later children are ticked, halting the running ones (PAR-2).
#[test]
fn par_1_default_failure_is_one() {
    let (mut t, mut s) = (Par3::new(), Script::new());
    s.plan("a", &[R, R]).plan("b", &[F, R]).plan("c", &[F]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "halt a"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "c", "halt a", "halt b"]);
    s.assert_plans_used();
}

// PAR-1: a negative threshold t means N + t + 1: with four children, -3 is 2
// (not 1, not 3) for success and for failure.
#[test]
fn par_1_negative_thresholds() {
    let (mut t, mut s) = (ParNeg::new(), Script::new());
    s.plan("a", &[S, F])
        .plan("b", &[R, S, R])
        .plan("c", &[R, F])
        .plan("d", &[R]);
    // One success is not enough.
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c", "d"]);
    // The second one is: the still running children are halted.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b", "halt c", "halt d"]);
    // One failure is not enough; the second ends it before `d` is ticked
    // (success is still reachable then: only the failure threshold fired).
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "c", "halt b"]);
    s.assert_plans_used();
}

// PAR-2: the thresholds are checked after each child, so the node can finish
// before reaching later children; running children are halted in order.
#[test]
fn par_2_early_exit_before_later_children() {
    let (mut t, mut s) = (ParAny::new(), Script::new());
    s.plan("a", &[S, R, R, R])
        .plan("b", &[S, R, R])
        .plan("c", &[R, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "halt a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c", "halt a", "halt b"]);
    s.assert_plans_used();
}

// PAR-2: completed children keep their result and are not ticked again in
// this activation; the counts are cleared for the next activation.
#[test]
fn par_2_completed_children_keep_their_result_and_counts_clear() {
    let (mut t, mut s) = (ParTwoTwo::new(), Script::new());
    s.plan("a", &[S, F])
        .plan("b", &[R, R, S, S])
        .plan("c", &[F, R, F]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b"]);
    // Had the counts survived, `a`'s failure (a second one) would end this tick.
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["c"]);
    s.assert_plans_used();
}

// PAR-2: F once success can no longer be reached, even below the failure
// threshold: two failures out of three leave at most one success of two.
#[test]
fn par_2_failure_once_success_is_unreachable() {
    let (mut t, mut s) = (ParUnreachable::new(), Script::new());
    s.plan("a", &[F, R, S])
        .plan("b", &[F, F, F])
        .plan("c", &[F, S]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "c", "halt a"]);
    // One failure leaves success reachable.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    s.assert_plans_used();
}

// PAR-2, TICK-4: halting a running parallel halts every running child, and the
// next activation ticks every child again with cleared counts.
#[test]
fn par_2_halt_halts_every_running_child() {
    let (mut t, mut s) = (ParTwoTwo::new(), Script::new());
    s.plan("a", &[S, R]).plan("b", &[R, S]).plan("c", &[R, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, ["halt b", "halt c"]);
    // `a` runs again; `b`'s success is the only one, so no threshold fires.
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, ["halt a", "halt c"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}

// PAR-3: a skipped child is not completed: it is ticked again next tick;
// with other children ticked the result is R, not K.
#[test]
fn par_3_skipped_child_is_ticked_again() {
    let (mut t, mut s) = (Par3::new(), Script::new());
    s.plan("a", &[K, K, S])
        .plan("b", &[S])
        .plan("c", &[R, R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "c"]);
    s.assert_plans_used();
}

// PALL-1: every child not yet completed is ticked each tick, with no early
// exit; the node finishes when every child completed, F if failures >= M.
#[test]
fn pall_1_finishes_only_when_every_child_completed() {
    let (mut t, mut s) = (PallTwo::new(), Script::new());
    s.plan("a", &[F, S])
        .plan("b", &[R, R, F, F])
        .plan("c", &[S, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["b"]);
    // The failure count was cleared: one failure is below M = 2.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    s.assert_plans_used();
}

// PALL-1: the default M is 1, and reaching it does not end the node early.
#[test]
fn pall_1_default_max_failures_is_one() {
    let (mut t, mut s) = (Pall2::new(), Script::new());
    s.plan("a", &[F, S]).plan("b", &[R, S, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b"]);
    s.assert_plans_used();
}

// PALL-1: a negative M is N + M + 1: -1 with three children is 3.
#[test]
fn pall_1_negative_max_failures() {
    let (mut t, mut s) = (PallNeg::new(), Script::new());
    s.plan("a", &[F, F]).plan("b", &[F, F]).plan("c", &[S, F]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "c"]);
    s.assert_plans_used();
}

// PALL-1: skipped children count as done for finishing but are ticked again
// while the node runs; all skipped returns K and leaves nothing behind.
#[test]
fn pall_1_skipped_children() {
    let (mut t, mut s) = (PallTwo::new(), Script::new());
    s.plan("a", &[K, K, K, S])
        .plan("b", &[R, F, K, S])
        .plan("c", &[S, K, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    // `b` completes, `c` completed before, `a` is skipped: done, one failure < 2.
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b"]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["a", "b", "c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b", "c"]);
    s.assert_plans_used();
}

// PALL-1, TICK-4: halting a running parallel_all halts its running children;
// the next activation ticks every child again.
#[test]
fn pall_1_halt_halts_every_running_child() {
    let (mut t, mut s) = (PallTwo::new(), Script::new());
    s.plan("a", &[S, F]).plan("b", &[R, F]).plan("c", &[R, F]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, ["halt b", "halt c"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "b", "c"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}
