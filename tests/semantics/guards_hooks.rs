//! Guards and hooks: GUARD-1, GUARD-2, HOOK-1, and skipped nodes propagating
//! through sequences and fallbacks (SEQ-1, FB-1). Guards are conditions on
//! the script, so the log shows when each one is evaluated.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/guards_hooks.bt");
const TREES: &str = include_str!("trees/guards_hooks.bt");

// GUARD-1: when idle, failure_if, then success_if, then skip_if are
// evaluated, each only if the earlier ones were false, whatever the order
// they are written in; the first true one returns without ticking the node.
// `while_` (GUARD-2, BT.CPP's last precondition) comes after them.
#[test]
fn guard_1_order_when_idle() {
    let mut t = Twin::<Order>::new(TREES);
    t.plan("fail", &[S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["fail?"]);
    t.plan("fail", &[F]).plan("succ", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["fail?", "succ?"]);
    t.plan("fail", &[F]).plan("succ", &[F]).plan("skip", &[S]);
    assert_eq!(t.tick(), K);
    calls!(t, ["fail?", "succ?", "skip?"]);
    t.plan("fail", &[F])
        .plan("succ", &[F])
        .plan("skip", &[F])
        .plan("while", &[F]);
    assert_eq!(t.tick(), K);
    calls!(t, ["fail?", "succ?", "skip?", "while?"]);
    t.plan("fail", &[F])
        .plan("succ", &[F])
        .plan("skip", &[F])
        .plan("while", &[S])
        .plan("a", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["fail?", "succ?", "skip?", "while?", "a"]);
    // Running: only `while_` is checked (GUARD-1, GUARD-2).
    t.plan("while", &[S]).plan("a", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["while?", "a"]);
    t.assert_plans_used();
}

// GUARD-1: guards are not re-checked while the node runs; they are checked
// again once it completed, or was halted.
#[test]
fn guard_1_not_rechecked_while_running() {
    let mut t = Twin::<Guarded>::new(TREES);
    t.plan("g", &[F]).plan("a", &[R, R, S]).plan("b", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["g?", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    // Idle again: the guard is evaluated, and skipping goes on to `b` (SEQ-1).
    t.plan("g", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["g?", "b"]);
    // K is not stored: the node is idle and the guard evaluated again.
    t.plan("g", &[F]).plan("a", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["g?", "a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.plan("g", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["g?", "b"]);
    t.assert_plans_used();
}

// GUARD-1: a reactive parent ticks its running child every tick, and the
// child's guard is still not re-checked while it runs.
#[test]
fn guard_1_not_rechecked_under_a_reactive_parent() {
    let mut t = Twin::<ReactiveGuarded>::new(TREES);
    t.plan("ok", &[S, S, S])
        .plan("g", &[F])
        .plan("a", &[R, R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "g?", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "a"]);
    // Completed: the guard is checked again, and its S skips the action.
    t.plan("ok", &[S]).plan("g", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "g?"]);
    t.assert_plans_used();
}

// GUARD-2: `while_` false while idle returns K without ticking the node; the
// sequence goes on (SEQ-1). No completion hook runs after K (HOOK-1).
#[test]
fn guard_2_while_false_when_idle_skips() {
    let mut t = Twin::<While>::new(TREES);
    t.plan("w", &[F]).plan("b", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "b"]);
    t.assert_plans_used();
}

// GUARD-2: `while_` is checked on every tick while the node runs.
#[test]
fn guard_2_while_checked_every_tick_while_running() {
    let mut t = Twin::<While>::new(TREES);
    t.plan("w", &[S, S, S])
        .plan("a", &[R, R, S])
        .plan("b", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "a", "post a", "b"]);
    t.assert_plans_used();
}

// GUARD-2: `while_` false while running halts the node (its `on_halted`
// runs, not `post`) and returns K; the sequence goes on.
#[test]
fn guard_2_while_false_while_running_halts_and_skips() {
    let mut t = Twin::<While>::new(TREES);
    t.plan("w", &[S, F]).plan("a", &[R]).plan("b", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "halt a", "b"]);
    // Halted: the next activation starts from idle.
    t.plan("w", &[S]).plan("a", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "a", "post a", "b"]);
    t.assert_plans_used();
}

// GUARD-2 and HOOK-1 on a composite: `while_` false while the sequence runs
// halts its running child, then the sequence (its `on_halted` runs after the
// child's), and returns K; the halted sequence restarts from child 0 (SEQ-2).
#[test]
fn guard_2_while_on_a_composite() {
    let mut t = Twin::<WhileSeq>::new(TREES);
    t.plan("w", &[S, S, F]).plan("a", &[S]).plan("b", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "b"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["w?", "halt b", "halt seq"]);
    t.plan("w", &[S]).plan("a", &[S]).plan("b", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "a", "b", "post seq"]);
    t.assert_plans_used();
}

// HOOK-1: on_success / on_failure, then post, after S / F; none after R or K,
// none on halt, where only on_halted runs.
#[test]
fn hook_1_completion_hooks() {
    let mut t = Twin::<Hooks>::new(TREES);
    t.plan("a", &[S, F, R, S, K, R]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "ok", "post"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "ko", "post"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "ok", "post"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.halt();
    calls!(t, ["halt a"]);
    t.assert_plans_used();
}

// HOOK-1: an S or F from a guard counts as completion; a K from a guard does not.
#[test]
fn hook_1_guard_results_run_completion_hooks() {
    let mut t = Twin::<GuardHooks>::new(TREES);
    t.plan("fail", &[S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["fail?", "ko", "post"]);
    t.plan("fail", &[F]).plan("succ", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["fail?", "succ?", "ok", "post"]);
    t.plan("fail", &[F]).plan("succ", &[F]).plan("skip", &[S]);
    assert_eq!(t.tick(), K);
    calls!(t, ["fail?", "succ?", "skip?"]);
    t.plan("fail", &[F])
        .plan("succ", &[F])
        .plan("skip", &[F])
        .plan("a", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["fail?", "succ?", "skip?", "a", "ko", "post"]);
    t.assert_plans_used();
}

// HOOK-1 on a composite: `on_halted` runs when the running sequence is
// preempted (after its running child's), `post` when it completes, and a
// completed sequence is not halted by `t.halt()` (DIV-7).
#[test]
fn hook_1_hooks_on_a_composite() {
    let mut t = Twin::<Composite>::new(TREES);
    t.plan("stop", &[F, F, S, F])
        .plan("a", &[S, S])
        .plan("b", &[R, R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["stop?", "a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["stop?", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["stop?", "halt b", "halt seq"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["stop?", "a", "b", "post seq"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}

// SEQ-1 with GUARD-1: a sequence whose children are all skipped returns K
// (and runs no completion hook); one that ran a child returns its result.
#[test]
fn seq_1_all_children_skipped_by_guards() {
    let mut t = Twin::<SeqSkipped>::new(TREES);
    t.plan("g1", &[S, S]).plan("g2", &[S, F]).plan("b", &[S]);
    assert_eq!(t.tick(), K);
    calls!(t, ["g1?", "g2?"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["g1?", "g2?", "b", "post seq"]);
    t.assert_plans_used();
}

// FB-1 with GUARD-1: a fallback whose children are all skipped returns K;
// a skipped child is passed over.
#[test]
fn fb_1_all_children_skipped_by_guards() {
    let mut t = Twin::<FbSkipped>::new(TREES);
    t.plan("g1", &[S, S]).plan("g2", &[S, F]).plan("b", &[F]);
    assert_eq!(t.tick(), K);
    calls!(t, ["g1?", "g2?"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["g1?", "g2?", "b", "post fb"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/guards_hooks_2.bt");
const TREES2: &str = include_str!("trees/guards_hooks_2.bt");

// GUARD-1 on a composite: not re-checked while the sequence runs; its
// completion runs `post` (HOOK-1).
#[test]
fn guard_1_composite_guard_not_rechecked_while_running() {
    let mut t = Twin::<GuardedSeq>::new(TREES2);
    t.plan("f", &[F, S]).plan("a", &[S]).plan("b", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["f?", "a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "post"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["f?", "post"]);
    t.assert_plans_used();
}

// GUARD-2 with LEAF-3: `while_` false while a task runs halts the task
// (`on_halted`) and returns K; true again, the task starts afresh.
#[test]
fn guard_2_while_halts_a_running_task() {
    let mut t = Twin::<WhileTask>::new(TREES2);
    t.plan("w", &[S, S, F, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "start x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "running x"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["w?", "halted x"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "start x"]);
    t.assert_plans_used();
}

// GUARD-1 with REP-2: a guard's S is a synchronous success of the child, so
// the repeat counts it and yields.
#[test]
fn guard_1_guard_success_counts_for_repeat() {
    let mut t = Twin::<RepGuarded>::new(TREES2);
    t.plan("g", &[S, F, S]).plan("a", &[S]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["g?"]);
    assert_eq!(t.tick_once(), R);
    calls!(t, ["g?", "a"]);
    assert_eq!(t.tick_once(), S);
    calls!(t, ["g?"]);
    t.plan("g", &[S, S, S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["g?", "g?", "g?"]);
    t.assert_plans_used();
}

// GUARD-2 with RSEQ-1: a running child of a reactive sequence whose `while_`
// turns false is halted and skipped, and the sequence goes on.
#[test]
fn guard_2_while_under_a_reactive_sequence() {
    let mut t = Twin::<WhileUnderReactive>::new(TREES2);
    t.plan("w", &[S, S, F]).plan("a", &[R, R]).plan("b", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["w?", "a"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["w?", "halt a", "b"]);
    t.assert_plans_used();
}
