//! Guards and hooks: GUARD-1, GUARD-2, HOOK-1, and skipped nodes propagating
//! through sequences and fallbacks (SEQ-1, FB-1). Guards are conditions on
//! the script, so the log shows when each one is evaluated.

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    // Written out of order: the evaluation order is fixed, not the source's.
    tree Order(s: Script) {
        #[skip_if(s.check("skip"))]
        #[while_(s.check("while"))]
        #[success_if(s.check("succ"))]
        #[failure_if(s.check("fail"))]
        #[on_halted(s.halted("a"))]
        action(s.run("a"))
    }
    tree Guarded(s: Script) {
        sequence {
            #[skip_if(s.check("g"))]
            #[on_halted(s.halted("a"))]
            action(s.run("a"))
            action(s.run("b"))
        }
    }
    tree ReactiveGuarded(s: Script) {
        reactive_sequence {
            condition(s.check("ok"))
            #[success_if(s.check("g"))]
            #[on_halted(s.halted("a"))]
            action(s.run("a"))
        }
    }
    tree While(s: Script) {
        sequence {
            #[while_(s.check("w"))]
            #[on_halted(s.halted("a"))]
            #[post(s.note("post a"))]
            action(s.run("a"))
            action(s.run("b"))
        }
    }
    tree WhileSeq(s: Script) {
        #[while_(s.check("w"))]
        #[on_halted(s.halted("seq"))]
        #[post(s.note("post seq"))]
        sequence {
            action(s.run("a"))
            #[on_halted(s.halted("b"))]
            action(s.run("b"))
        }
    }
    tree Hooks(s: Script) {
        #[on_success(s.note("ok"))]
        #[on_failure(s.note("ko"))]
        #[post(s.note("post"))]
        #[on_halted(s.halted("a"))]
        action(s.run("a"))
    }
    tree GuardHooks(s: Script) {
        #[failure_if(s.check("fail"))]
        #[success_if(s.check("succ"))]
        #[skip_if(s.check("skip"))]
        #[on_success(s.note("ok"))]
        #[on_failure(s.note("ko"))]
        #[post(s.note("post"))]
        action(s.run("a"))
    }
    tree Composite(s: Script) {
        reactive_fallback {
            condition(s.check("stop"))
            #[on_halted(s.halted("seq"))]
            #[post(s.note("post seq"))]
            sequence {
                action(s.run("a"))
                #[on_halted(s.halted("b"))]
                action(s.run("b"))
            }
        }
    }
    tree SeqSkipped(s: Script) {
        #[post(s.note("post seq"))]
        sequence {
            #[skip_if(s.check("g1"))] action(s.run("a"))
            #[skip_if(s.check("g2"))] action(s.run("b"))
        }
    }
    tree FbSkipped(s: Script) {
        #[post(s.note("post fb"))]
        fallback {
            #[skip_if(s.check("g1"))] action(s.run("a"))
            #[skip_if(s.check("g2"))] action(s.run("b"))
        }
    }
}

// GUARD-1: when idle, failure_if, then success_if, then skip_if are
// evaluated, each only if the earlier ones were false, whatever the order
// they are written in; the first true one returns without ticking the node.
// `while_` (GUARD-2, BT.CPP's last precondition) comes after them.
#[test]
fn guard_1_order_when_idle() {
    let (mut t, mut s) = (Order::new(), Script::new());
    s.plan("fail", &[S]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["fail?"]);
    s.plan("fail", &[F]).plan("succ", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["fail?", "succ?"]);
    s.plan("fail", &[F]).plan("succ", &[F]).plan("skip", &[S]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["fail?", "succ?", "skip?"]);
    s.plan("fail", &[F])
        .plan("succ", &[F])
        .plan("skip", &[F])
        .plan("while", &[F]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["fail?", "succ?", "skip?", "while?"]);
    s.plan("fail", &[F])
        .plan("succ", &[F])
        .plan("skip", &[F])
        .plan("while", &[S])
        .plan("a", &[R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["fail?", "succ?", "skip?", "while?", "a"]);
    // Running: only `while_` is checked (GUARD-1, GUARD-2).
    s.plan("while", &[S]).plan("a", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["while?", "a"]);
    s.assert_plans_used();
}

// GUARD-1: guards are not re-checked while the node runs; they are checked
// again once it completed, or was halted.
#[test]
fn guard_1_not_rechecked_while_running() {
    let (mut t, mut s) = (Guarded::new(), Script::new());
    s.plan("g", &[F]).plan("a", &[R, R, S]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["g?", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "b"]);
    // Idle again: the guard is evaluated, and skipping goes on to `b` (SEQ-1).
    s.plan("g", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["g?", "b"]);
    // K is not stored: the node is idle and the guard evaluated again.
    s.plan("g", &[F]).plan("a", &[R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["g?", "a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.plan("g", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["g?", "b"]);
    s.assert_plans_used();
}

// GUARD-1: a reactive parent ticks its running child every tick, and the
// child's guard is still not re-checked while it runs.
#[test]
fn guard_1_not_rechecked_under_a_reactive_parent() {
    let (mut t, mut s) = (ReactiveGuarded::new(), Script::new());
    s.plan("ok", &[S, S, S])
        .plan("g", &[F])
        .plan("a", &[R, R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "g?", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ok?", "a"]);
    // Completed: the guard is checked again, and its S skips the action.
    s.plan("ok", &[S]).plan("g", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ok?", "g?"]);
    s.assert_plans_used();
}

// GUARD-2: `while_` false while idle returns K without ticking the node; the
// sequence goes on (SEQ-1). No completion hook runs after K (HOOK-1).
#[test]
fn guard_2_while_false_when_idle_skips() {
    let (mut t, mut s) = (While::new(), Script::new());
    s.plan("w", &[F]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "b"]);
    s.assert_plans_used();
}

// GUARD-2: `while_` is checked on every tick while the node runs.
#[test]
fn guard_2_while_checked_every_tick_while_running() {
    let (mut t, mut s) = (While::new(), Script::new());
    s.plan("w", &[S, S, S])
        .plan("a", &[R, R, S])
        .plan("b", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "a", "post a", "b"]);
    s.assert_plans_used();
}

// GUARD-2: `while_` false while running halts the node (its `on_halted`
// runs, not `post`) and returns K; the sequence goes on.
#[test]
fn guard_2_while_false_while_running_halts_and_skips() {
    let (mut t, mut s) = (While::new(), Script::new());
    s.plan("w", &[S, F]).plan("a", &[R]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "halt a", "b"]);
    // Halted: the next activation starts from idle.
    s.plan("w", &[S]).plan("a", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "a", "post a", "b"]);
    s.assert_plans_used();
}

// GUARD-2 and HOOK-1 on a composite: `while_` false while the sequence runs
// halts its running child, then the sequence (its `on_halted` runs after the
// child's), and returns K; the halted sequence restarts from child 0 (SEQ-2).
#[test]
fn guard_2_while_on_a_composite() {
    let (mut t, mut s) = (WhileSeq::new(), Script::new());
    s.plan("w", &[S, S, F]).plan("a", &[S]).plan("b", &[R, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "a", "b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "b"]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["w?", "halt b", "halt seq"]);
    s.plan("w", &[S]).plan("a", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "a", "b", "post seq"]);
    s.assert_plans_used();
}

// HOOK-1: on_success / on_failure, then post, after S / F; none after R or K,
// none on halt, where only on_halted runs.
#[test]
fn hook_1_completion_hooks() {
    let (mut t, mut s) = (Hooks::new(), Script::new());
    s.plan("a", &[S, F, R, S, K, R]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "ok", "post"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["a", "ko", "post"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a", "ok", "post"]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["a"]);
    t.halt(&mut s);
    calls!(s, ["halt a"]);
    s.assert_plans_used();
}

// HOOK-1: an S or F from a guard counts as completion; a K from a guard does not.
#[test]
fn hook_1_guard_results_run_completion_hooks() {
    let (mut t, mut s) = (GuardHooks::new(), Script::new());
    s.plan("fail", &[S]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["fail?", "ko", "post"]);
    s.plan("fail", &[F]).plan("succ", &[S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["fail?", "succ?", "ok", "post"]);
    s.plan("fail", &[F]).plan("succ", &[F]).plan("skip", &[S]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["fail?", "succ?", "skip?"]);
    s.plan("fail", &[F])
        .plan("succ", &[F])
        .plan("skip", &[F])
        .plan("a", &[F]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["fail?", "succ?", "skip?", "a", "ko", "post"]);
    s.assert_plans_used();
}

// HOOK-1 on a composite: `on_halted` runs when the running sequence is
// preempted (after its running child's), `post` when it completes, and a
// completed sequence is not halted by `t.halt()` (DIV-7).
#[test]
fn hook_1_hooks_on_a_composite() {
    let (mut t, mut s) = (Composite::new(), Script::new());
    s.plan("stop", &[F, F, S, F])
        .plan("a", &[S, S])
        .plan("b", &[R, R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["stop?", "a", "b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["stop?", "b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["stop?", "halt b", "halt seq"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["stop?", "a", "b", "post seq"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}

// SEQ-1 with GUARD-1: a sequence whose children are all skipped returns K
// (and runs no completion hook); one that ran a child returns its result.
#[test]
fn seq_1_all_children_skipped_by_guards() {
    let (mut t, mut s) = (SeqSkipped::new(), Script::new());
    s.plan("g1", &[S, S]).plan("g2", &[S, F]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["g1?", "g2?"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["g1?", "g2?", "b", "post seq"]);
    s.assert_plans_used();
}

// FB-1 with GUARD-1: a fallback whose children are all skipped returns K;
// a skipped child is passed over.
#[test]
fn fb_1_all_children_skipped_by_guards() {
    let (mut t, mut s) = (FbSkipped::new(), Script::new());
    s.plan("g1", &[S, S]).plan("g2", &[S, F]).plan("b", &[F]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["g1?", "g2?"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["g1?", "g2?", "b", "post fb"]);
    s.assert_plans_used();
}

bt! {
    tree GuardedSeq(s: Script) {
        #[failure_if(s.check("f"))]
        #[post(s.note("post"))]
        sequence {
            action(s.run("a"))
            action(s.run("b"))
        }
    }
    tree WhileTask(s: Script) {
        #[while_(s.check("w"))]
        task(crate::tasks::Probe::new("x", &[R, R, S]))
    }
    tree RepGuarded(s: Script) {
        repeat(3) { #[success_if(s.check("g"))] action(s.run("a")) }
    }
    tree WhileUnderReactive(s: Script) {
        // Several running children are what this tree checks.
        #[allow(reactive_running)]
        reactive_sequence {
            #[while_(s.check("w"))]
            #[on_halted(s.halted("a"))]
            action(s.run("a"))
            action(s.run("b"))
        }
    }
}

// GUARD-1 on a composite: not re-checked while the sequence runs; its
// completion runs `post` (HOOK-1).
#[test]
fn guard_1_composite_guard_not_rechecked_while_running() {
    let (mut t, mut s) = (GuardedSeq::new(), Script::new());
    s.plan("f", &[F, S]).plan("a", &[S]).plan("b", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["f?", "a", "b"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["b", "post"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["f?", "post"]);
    s.assert_plans_used();
}

// GUARD-2 with LEAF-3: `while_` false while a task runs halts the task
// (`on_halted`) and returns K; true again, the task starts afresh.
#[test]
fn guard_2_while_halts_a_running_task() {
    let (mut t, mut s) = (WhileTask::new(), Script::new());
    s.plan("w", &[S, S, F, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "start x"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "running x"]);
    assert_eq!(t.tick(&mut s), K);
    calls!(s, ["w?", "halted x"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "start x"]);
    s.assert_plans_used();
}

// GUARD-1 with REP-2: a guard's S is a synchronous success of the child, so
// the repeat counts it and yields.
#[test]
fn guard_1_guard_success_counts_for_repeat() {
    let (mut t, mut s) = (RepGuarded::new(), Script::new());
    s.plan("g", &[S, F, S]).plan("a", &[S]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["g?"]);
    assert_eq!(t.tick_exactly_once(&mut s), R);
    calls!(s, ["g?", "a"]);
    assert_eq!(t.tick_exactly_once(&mut s), S);
    calls!(s, ["g?"]);
    s.plan("g", &[S, S, S]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["g?", "g?", "g?"]);
    s.assert_plans_used();
}

// GUARD-2 with RSEQ-1: a running child of a reactive sequence whose `while_`
// turns false is halted and skipped, and the sequence goes on.
#[test]
fn guard_2_while_under_a_reactive_sequence() {
    let (mut t, mut s) = (WhileUnderReactive::new(), Script::new());
    s.plan("w", &[S, S, F]).plan("a", &[R, R]).plan("b", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "a"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["w?", "a"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["w?", "halt a", "b"]);
    s.assert_plans_used();
}
