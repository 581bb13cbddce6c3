//! Conditional controls: ITE-1, ITE-2, WDE-1, SW-1.

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    tree Ite3(s: Script) {
        if_then_else {
            #[on_halted(s.halted("c"))] action(s.run("c"))
            #[on_halted(s.halted("t"))] action(s.run("t"))
            #[on_halted(s.halted("e"))] action(s.run("e"))
        }
    }
    tree Ite2(s: Script) {
        if_then_else {
            condition(s.check("x"))
            #[on_halted(s.halted("t"))] action(s.run("t"))
        }
    }
    tree Wde3(s: Script) {
        while_do_else {
            #[on_halted(s.halted("c"))] action(s.run("c"))
            #[on_halted(s.halted("d"))] action(s.run("d"))
            #[on_halted(s.halted("e"))] action(s.run("e"))
        }
    }
    tree Wde2(s: Script) {
        while_do_else {
            condition(s.check("x"))
            #[on_halted(s.halted("d"))] action(s.run("d"))
        }
    }
}

// ITE-1: the condition selects `then` on S and `else` on F; the branch's
// result is returned.
#[test]
fn ite_1_condition_selects_the_branch() {
    let (mut t, mut s) = (Ite3::new(), Script::new());
    s.plan("c", &[S, F]).plan("t", &[S]).plan("e", &[F]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "t"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["c", "e"]);
    s.assert_plans_used();
}

// ITE-1: with two children a failed condition returns F; a running `then`
// is resumed without re-checking the condition.
#[test]
fn ite_1_two_children() {
    let (mut t, mut s) = (Ite2::new(), Script::new());
    s.plan("x", &[F, S, S]).plan("t", &[S, R, S]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["x?"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["x?", "t"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["x?", "t"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["t"]);
    s.assert_plans_used();
}

// ITE-1: a running condition returns R and is ticked until it completes.
#[test]
fn ite_1_running_condition() {
    let (mut t, mut s) = (Ite3::new(), Script::new());
    s.plan("c", &[R, R, S, F]).plan("t", &[S]).plan("e", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "t"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "e"]);
    s.assert_plans_used();
}

// ITE-1: a running branch is ticked on later ticks without re-checking the
// condition; once it completes, the next activation checks it again.
#[test]
fn ite_1_running_branch_does_not_recheck_the_condition() {
    let (mut t, mut s) = (Ite3::new(), Script::new());
    s.plan("c", &[S, F]).plan("t", &[R, R, F]).plan("e", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "t"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["t"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["t"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "e"]);
    s.assert_plans_used();
}

// ITE-2: a halted if_then_else halts its running branch and re-evaluates
// the condition on the next activation.
#[test]
fn ite_2_halt_reevaluates_the_condition() {
    let (mut t, mut s) = (Ite3::new(), Script::new());
    s.plan("c", &[S, F]).plan("t", &[R]).plan("e", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "t"]);
    t.halt(&mut s);
    calls!(s, ["halt t"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "e"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["e"]);
    s.assert_plans_used();
}

// ITE-2: halting while the condition runs halts the condition; the next
// activation ticks it again.
#[test]
fn ite_2_halt_of_a_running_condition() {
    let (mut t, mut s) = (Ite3::new(), Script::new());
    s.plan("c", &[R, S]).plan("t", &[S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c"]);
    t.halt(&mut s);
    calls!(s, ["halt c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "t"]);
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}

// WDE-1: the condition is ticked on every tick, also while `do` runs.
#[test]
fn wde_1_condition_is_checked_every_tick() {
    let (mut t, mut s) = (Wde3::new(), Script::new());
    s.plan("c", &[S, S, S]).plan("d", &[R, R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "d"]);
    s.assert_plans_used();
}

// WDE-1: when the condition changes, the other branch is halted before the
// chosen one is ticked; a completed branch resets all and is returned.
#[test]
fn wde_1_condition_change_halts_the_other_branch() {
    let (mut t, mut s) = (Wde3::new(), Script::new());
    s.plan("c", &[S, F, S, F])
        .plan("d", &[R, R])
        .plan("e", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "halt d", "e"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "halt e", "d"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "halt d", "e"]);
    // Nothing is left running.
    t.halt(&mut s);
    calls!(s, []);
    s.assert_plans_used();
}

// WDE-1: with two children a failed condition resets all (halting `do`) and
// returns F.
#[test]
fn wde_1_two_children_failure_halts_do() {
    let (mut t, mut s) = (Wde2::new(), Script::new());
    s.plan("x", &[S, F, S, F]).plan("d", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["x?", "d"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["x?", "halt d"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["x?", "d"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["x?"]);
    s.assert_plans_used();
}

// WDE-1: a running condition returns R without ticking or halting the
// branch; halting the node then halts both, in child order.
#[test]
fn wde_1_running_condition() {
    let (mut t, mut s) = (Wde3::new(), Script::new());
    s.plan("c", &[S, R, S, R]).plan("d", &[R, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c"]);
    t.halt(&mut s);
    calls!(s, ["halt c"]);
    s.assert_plans_used();
}

// WDE-1: halting a while_do_else whose condition and `do` both run halts
// both, in child order.
#[test]
fn wde_1_halt_halts_condition_and_branch() {
    let (mut t, mut s) = (Wde3::new(), Script::new());
    s.plan("c", &[S, R]).plan("d", &[R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c", "d"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["c"]);
    t.halt(&mut s);
    calls!(s, ["halt c", "halt d"]);
    s.assert_plans_used();
}

/// The value a `switch` matches on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    A,
    B,
    C,
    D,
}

/// A context with a mode to switch on, a flag for an arm guard, and the script.
pub struct Ctx {
    pub mode: Mode,
    pub ok: bool,
    pub s: Script,
}

impl Ctx {
    fn new(mode: Mode) -> Self {
        Self {
            mode,
            ok: true,
            s: Script::new(),
        }
    }
}

bt! {
    tree Switch(c: Ctx) {
        switch(c.mode) {
            Mode::A if c.ok => #[on_halted(c.s.halted("a"))] action(c.s.run("a"))
            Mode::A => #[on_halted(c.s.halted("a2"))] action(c.s.run("a2"))
            Mode::B => sequence {
                action(c.s.run("b1"))
                #[on_halted(c.s.halted("b2"))] action(c.s.run("b2"))
            }
            Mode::C => always_failure
            _ => #[on_halted(c.s.halted("z"))] action(c.s.run("z"))
        }
    }
    tree SwitchOr(c: Ctx) {
        switch(c.mode) {
            Mode::A => #[on_halted(c.s.halted("a"))] action(c.s.run("a"))
            _ => always_failure
        }
    }
}

// SW-1: the expression is matched as a Rust `match`: first matching arm,
// guards included; the arm's S, F or K is returned.
#[test]
fn sw_1_each_arm() {
    let mut c = Ctx::new(Mode::A);
    let mut t = Switch::new();
    c.s.plan("a", &[S])
        .plan("a2", &[F])
        .plan("b1", &[S])
        .plan("b2", &[S])
        .plan("z", &[K, S]);
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["a"]);
    c.ok = false;
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, ["a2"]);
    c.mode = Mode::B;
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["b1", "b2"]);
    c.mode = Mode::C;
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, []);
    c.mode = Mode::D;
    assert_eq!(t.tick(&mut c), K);
    calls!(c.s, ["z"]);
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["z"]);
    c.s.assert_plans_used();
}

// SW-1: the same arm chosen again while it runs is resumed, not halted.
#[test]
fn sw_1_running_arm_is_resumed() {
    let mut c = Ctx::new(Mode::B);
    let mut t = Switch::new();
    c.s.plan("b1", &[S, S]).plan("b2", &[R, R, S, F]);
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["b1", "b2"]);
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["b2"]);
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["b2"]);
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, ["b1", "b2"]);
    c.s.assert_plans_used();
}

// SW-1: the expression is evaluated on every tick; a different arm than the
// running one halts the running arm first, then ticks the new one.
#[test]
fn sw_1_arm_change_halts_the_running_arm_first() {
    let mut c = Ctx::new(Mode::A);
    let mut t = Switch::new();
    c.s.plan("a", &[R])
        .plan("b1", &[S, S])
        .plan("b2", &[R, S])
        .plan("z", &[R]);
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["a"]);
    c.mode = Mode::B;
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["halt a", "b1", "b2"]);
    c.mode = Mode::D;
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["halt b2", "z"]);
    c.mode = Mode::C;
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, ["halt z"]);
    // The halted sequence of arm B starts again from its first child.
    c.mode = Mode::B;
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["b1", "b2"]);
    c.s.assert_plans_used();
}

// SW-1: an arm is chosen by position: the guard of `Mode::A if c.ok`
// turning false selects the next arm, which halts the running guarded one.
#[test]
fn sw_1_guard_change_is_an_arm_change() {
    let mut c = Ctx::new(Mode::A);
    let mut t = Switch::new();
    c.s.plan("a", &[R, S, R, S]).plan("a2", &[R]);
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["a"]);
    c.ok = false;
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["halt a", "a2"]);
    c.ok = true;
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["halt a2", "a"]);
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["a"]);
    // TICK-4: halting the tree halts the running arm.
    t.halt(&mut c);
    calls!(c.s, ["halt a"]);
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["a"]);
    c.s.assert_plans_used();
}

// SW-1: a `_ =>` arm catches every other value; switching to it halts the
// running arm.
#[test]
fn sw_1_wildcard_arm() {
    let mut c = Ctx::new(Mode::B);
    let mut t = SwitchOr::new();
    c.s.plan("a", &[R, S]);
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, []);
    c.mode = Mode::A;
    assert_eq!(t.tick(&mut c), R);
    calls!(c.s, ["a"]);
    c.mode = Mode::D;
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, ["halt a"]);
    c.mode = Mode::A;
    assert_eq!(t.tick(&mut c), S);
    calls!(c.s, ["a"]);
    c.mode = Mode::C;
    assert_eq!(t.tick(&mut c), F);
    calls!(c.s, []);
    c.s.assert_plans_used();
}
