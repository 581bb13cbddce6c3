//! Leaves and the `on_halted` hook: LEAF-1, LEAF-2, HOOK-1.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

pub struct Counter {
    pub ticks: u32,
    pub ok: bool,
}

impl Counter {
    fn bump(&mut self) {
        self.ticks += 1;
    }
}

bt::bt_file!("tests/semantics/trees/leaves.bt");
const TREES: &str = include_str!("trees/leaves.bt");

// LEAF-1: a condition is S or F, never R.
#[test]
fn leaf_1_condition_is_success_or_failure() {
    let mut t = Twin::<Cond>::new(TREES);
    t.plan("x", &[S, F]);
    assert_eq!(t.tick(), S);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?", "x?"]);
    // A tree of conditions can never run, so it stores nothing at all.
    assert_eq!(core::mem::size_of::<Cond>(), 0);
}

// LEAF-2: an action returning `()` succeeds, `bool` is S/F, evaluated every tick.
#[test]
fn leaf_2_unit_and_bool_actions() {
    let mut c = Counter {
        ticks: 0,
        ok: false,
    };
    let mut unit = Unit::new();
    assert_eq!(unit.tick(&mut c), S);
    assert_eq!(unit.tick(&mut c), S);
    assert_eq!(c.ticks, 2);
    let mut flag = Flag::new();
    assert_eq!(flag.tick(&mut c), F);
    c.ok = true;
    assert_eq!(flag.tick(&mut c), S);
    assert_eq!(c.ticks, 4);
    // Neither can run: no state is stored for them.
    assert_eq!(
        core::mem::size_of::<Unit>() + core::mem::size_of::<Flag>(),
        0
    );
}

// LEAF-2: a Status-returning action may return R; the next tick evaluates it again.
#[test]
fn leaf_2_running_action_is_evaluated_again() {
    let mut t = Twin::<Planned>::new(TREES);
    t.plan("a", &[R, R, S]);
    assert_eq!(t.tick(), R);
    assert_eq!(t.tick(), R);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "a", "a"]);
}

// HOOK-1: `on_halted` runs when the node is halted while running, and not
// when it completes; it runs on every halted running node, innermost first.
#[test]
fn hook_1_on_halted_runs_only_for_halted_running_nodes() {
    let mut t = Twin::<Hooked>::new(TREES);
    t.plan("a", &[S, S, S]).plan("b", &[R, S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b", "halt seq"]);
    // Completing runs no halt hook.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, []);
    // Halting twice halts once.
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    t.halt();
    calls!(t, ["halt b", "halt seq"]);
}

/// A context whose actions borrow it mutably in temporaries that live to the
/// end of their expression (a `Drain` is dropped only then).
pub struct Inbox {
    pub messages: Vec<u8>,
}

bt::bt! {
    tree Drains(inbox: Inbox) {
        sequence {
            action(inbox.messages.drain(..).next().is_some())
            action(inbox.messages.drain(..).next().is_some())
        }
    }
}

// LEAF-2: each action's expression is evaluated on its own, so two that
// each hold a mutable borrow of the context until their end compile, and
// the second sees what the first left (the first drained everything).
#[test]
fn leaf_2_actions_borrowing_the_context_in_temporaries() {
    let mut inbox = Inbox {
        messages: vec![1, 2],
    };
    assert_eq!(Drains::new().tick(&mut inbox), F);
    assert!(inbox.messages.is_empty());
}
