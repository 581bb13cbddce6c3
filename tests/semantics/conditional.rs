//! Conditional controls: ITE-1, ITE-2, WDE-1, SW-1.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;
use bt::dynamic::Registry;

bt::bt_file!("tests/semantics/trees/conditional.bt");
const TREES: &str = include_str!("trees/conditional.bt");

// ITE-1: the condition selects `then` on S and `else` on F; the branch's
// result is returned.
#[test]
fn ite_1_condition_selects_the_branch() {
    let mut t = Twin::<Ite3>::new(TREES);
    t.plan("c", &[S, F]).plan("t", &[S]).plan("e", &[F]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "t"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["c", "e"]);
    t.assert_plans_used();
}

// ITE-1: with two children a failed condition returns F; a running `then`
// is resumed without re-checking the condition.
#[test]
fn ite_1_two_children() {
    let mut t = Twin::<Ite2>::new(TREES);
    t.plan("x", &[F, S, S]).plan("t", &[S, R, S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?", "t"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["x?", "t"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["t"]);
    t.assert_plans_used();
}

// ITE-1: a running condition returns R and is ticked until it completes.
#[test]
fn ite_1_running_condition() {
    let mut t = Twin::<Ite3>::new(TREES);
    t.plan("c", &[R, R, S, F]).plan("t", &[S]).plan("e", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "t"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "e"]);
    t.assert_plans_used();
}

// ITE-1: a running branch is ticked on later ticks without re-checking the
// condition; once it completes, the next activation checks it again.
#[test]
fn ite_1_running_branch_does_not_recheck_the_condition() {
    let mut t = Twin::<Ite3>::new(TREES);
    t.plan("c", &[S, F]).plan("t", &[R, R, F]).plan("e", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "t"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["t"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["t"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "e"]);
    t.assert_plans_used();
}

// ITE-2: a halted if_then_else halts its running branch and re-evaluates
// the condition on the next activation.
#[test]
fn ite_2_halt_reevaluates_the_condition() {
    let mut t = Twin::<Ite3>::new(TREES);
    t.plan("c", &[S, F]).plan("t", &[R]).plan("e", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "t"]);
    t.halt();
    calls!(t, ["halt t"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "e"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["e"]);
    t.assert_plans_used();
}

// ITE-2: halting while the condition runs halts the condition; the next
// activation ticks it again.
#[test]
fn ite_2_halt_of_a_running_condition() {
    let mut t = Twin::<Ite3>::new(TREES);
    t.plan("c", &[R, S]).plan("t", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c"]);
    t.halt();
    calls!(t, ["halt c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "t"]);
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}

// WDE-1: the condition is ticked on every tick, also while `do` runs.
#[test]
fn wde_1_condition_is_checked_every_tick() {
    let mut t = Twin::<Wde3>::new(TREES);
    t.plan("c", &[S, S, S]).plan("d", &[R, R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "d"]);
    t.assert_plans_used();
}

// WDE-1: when the condition changes, the other branch is halted before the
// chosen one is ticked; a completed branch resets all and is returned.
#[test]
fn wde_1_condition_change_halts_the_other_branch() {
    let mut t = Twin::<Wde3>::new(TREES);
    t.plan("c", &[S, F, S, F])
        .plan("d", &[R, R])
        .plan("e", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "halt d", "e"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "halt e", "d"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "halt d", "e"]);
    // Nothing is left running.
    t.halt();
    calls!(t, []);
    t.assert_plans_used();
}

// WDE-1: with two children a failed condition resets all (halting `do`) and
// returns F.
#[test]
fn wde_1_two_children_failure_halts_do() {
    let mut t = Twin::<Wde2>::new(TREES);
    t.plan("x", &[S, F, S, F]).plan("d", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["x?", "d"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?", "halt d"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?", "d"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?"]);
    t.assert_plans_used();
}

// WDE-1: a running condition returns R without ticking or halting the
// branch; halting the node then halts both, in child order.
#[test]
fn wde_1_running_condition() {
    let mut t = Twin::<Wde3>::new(TREES);
    t.plan("c", &[S, R, S, R]).plan("d", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c"]);
    t.halt();
    calls!(t, ["halt c"]);
    t.assert_plans_used();
}

// WDE-1: halting a while_do_else whose condition and `do` both run halts
// both, in child order.
#[test]
fn wde_1_halt_halts_condition_and_branch() {
    let mut t = Twin::<Wde3>::new(TREES);
    t.plan("c", &[S, R]).plan("d", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c", "d"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["c"]);
    t.halt();
    calls!(t, ["halt c", "halt d"]);
    t.assert_plans_used();
}

bt::bt_file!("tests/semantics/trees/switch.bt");
const SWITCH: &str = include_str!("trees/switch.bt");

/// `Switch` three times over: with its generated selector, with one
/// returning the matched pattern's text otherwise spelled, and with one
/// returning the arm's position. `g[0]` is the arm guard.
fn switches() -> [Twin<Switch>; 3] {
    let by_text = |r: Registry<Script>| {
        r.switch("s.mode", |s: &mut Script| match s.mode {
            0 if s.g[0] => "0 if s.g[0]",
            0 => "0",
            1 => "1",
            // Spaced otherwise than the arm: compared as tokens.
            2 => " 2 ",
            _ => "3",
        })
    };
    let by_position = |r: Registry<Script>| {
        r.switch_index("s.mode", |s: &mut Script| match (s.mode, s.g[0]) {
            (0, true) => 0,
            (0, false) => 1,
            (m, _) => usize::from(m.min(3)) + 1,
        })
    };
    [
        Twin::new(SWITCH),
        Twin::with(SWITCH, by_text),
        Twin::with(SWITCH, by_position),
    ]
}

// SW-1: the first arm whose pattern matches is chosen, guards included; the
// arm's S, F or K is returned. A selector that names no arm picks `_`.
#[test]
fn sw_1_each_arm() {
    for mut t in switches() {
        t.guard(0, true);
        t.plan("a", &[S])
            .plan("a2", &[F])
            .plan("b1", &[S])
            .plan("b2", &[S])
            .plan("z", &[K, S]);
        assert_eq!(t.tick(), S);
        calls!(t, ["a"]);
        t.guard(0, false);
        assert_eq!(t.tick(), F);
        calls!(t, ["a2"]);
        t.mode(1);
        assert_eq!(t.tick(), S);
        calls!(t, ["b1", "b2"]);
        t.mode(2);
        assert_eq!(t.tick(), F);
        calls!(t, []);
        t.mode(3);
        assert_eq!(t.tick(), K);
        calls!(t, ["z"]);
        assert_eq!(t.tick(), S);
        calls!(t, ["z"]);
        t.assert_plans_used();
    }
}

// SW-1: the same arm chosen again while it runs is resumed, not halted.
#[test]
fn sw_1_running_arm_is_resumed() {
    for mut t in switches() {
        t.mode(1);
        t.plan("b1", &[S, S]).plan("b2", &[R, R, S, F]);
        assert_eq!(t.tick(), R);
        calls!(t, ["b1", "b2"]);
        assert_eq!(t.tick(), R);
        calls!(t, ["b2"]);
        assert_eq!(t.tick(), S);
        calls!(t, ["b2"]);
        assert_eq!(t.tick(), F);
        calls!(t, ["b1", "b2"]);
        t.assert_plans_used();
    }
}

// SW-1: a different arm than the running one halts the running arm first,
// then ticks the new one.
#[test]
fn sw_1_arm_change_halts_the_running_arm_first() {
    for mut t in switches() {
        t.guard(0, true);
        t.plan("a", &[R])
            .plan("b1", &[S, S])
            .plan("b2", &[R, S])
            .plan("z", &[R]);
        assert_eq!(t.tick(), R);
        calls!(t, ["a"]);
        t.mode(1);
        assert_eq!(t.tick(), R);
        calls!(t, ["halt a", "b1", "b2"]);
        t.mode(3);
        assert_eq!(t.tick(), R);
        calls!(t, ["halt b2", "z"]);
        t.mode(2);
        assert_eq!(t.tick(), F);
        calls!(t, ["halt z"]);
        // The halted sequence of arm 1 starts again from its first child.
        t.mode(1);
        assert_eq!(t.tick(), S);
        calls!(t, ["b1", "b2"]);
        t.assert_plans_used();
    }
}

// SW-1: an arm guard turning false selects the next arm, which halts the
// running guarded one; TICK-4: halting the tree halts the running arm.
#[test]
fn sw_1_guard_change_is_an_arm_change() {
    for mut t in switches() {
        t.guard(0, true);
        t.plan("a", &[R, S, R, S]).plan("a2", &[R]);
        assert_eq!(t.tick(), R);
        calls!(t, ["a"]);
        t.guard(0, false);
        assert_eq!(t.tick(), R);
        calls!(t, ["halt a", "a2"]);
        t.guard(0, true);
        assert_eq!(t.tick(), S);
        calls!(t, ["halt a2", "a"]);
        assert_eq!(t.tick(), R);
        calls!(t, ["a"]);
        t.halt();
        calls!(t, ["halt a"]);
        assert_eq!(t.tick(), S);
        calls!(t, ["a"]);
        t.assert_plans_used();
    }
}

// SW-1: a `_ =>` arm catches every other value; switching to it halts the
// running arm.
#[test]
fn sw_1_wildcard_arm() {
    let mut t = Twin::<SwitchOr>::new(SWITCH);
    t.mode(1);
    t.plan("a", &[R, S]);
    assert_eq!(t.tick(), F);
    calls!(t, []);
    t.mode(0);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    t.mode(3);
    assert_eq!(t.tick(), F);
    calls!(t, ["halt a"]);
    t.mode(0);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.mode(2);
    assert_eq!(t.tick(), F);
    calls!(t, []);
    t.assert_plans_used();
}

// SW-1, the interpreter's selectors: no arm named and no `_` arm fails,
// halting the arm that was running first (HALT-2).
#[test]
fn sw_1_no_arm_fails_and_halts_the_running_one() {
    let text = "tree Pick(s: Script) { switch(s.mode) { 0 => #[on_halted(s.halted(\"a\"))] action(s.run(\"a\")) 1 => action(s.run(\"b\")) } }";
    for selector in [
        Registry::new().switch("s.mode", |s: &mut Script| {
            ["0", "1", "2"][usize::from(s.mode)]
        }),
        Registry::new().switch_index("s.mode", |s: &mut Script| usize::from(s.mode)),
    ] {
        let registry = selector
            .action("s.run(\"a\")", |s: &mut Script| s.run("a"))
            .action("s.run(\"b\")", |s: &mut Script| s.run("b"))
            .action("s.halted(\"a\")", |s: &mut Script| s.halted("a"));
        let mut tree = bt::dynamic::DynTree::load(text, &registry).unwrap();
        let mut s = Script::default();
        s.plan("a", &[R]);
        assert_eq!(tree.tick(&mut s), R);
        s.mode = 2;
        assert_eq!(tree.tick(&mut s), F);
        assert_eq!(s.log, ["a", "halt a"]);
        assert_eq!(tree.tick(&mut s), F);
        assert_eq!(s.log, ["a", "halt a"]);
    }
}

// SW-1, the interpreter's selectors: a text no pattern has picks the `_`
// arm; a position past the last arm picks none, `_` included.
#[test]
fn sw_1_the_wildcard_catches_texts_not_positions() {
    let text = "tree Pick(s: Script) { switch(s.mode) { 0 => action(s.run(\"a\")) _ => action(s.run(\"z\")) } }";
    let leaves = || {
        Registry::new()
            .action("s.run(\"a\")", |s: &mut Script| s.run("a"))
            .action("s.run(\"z\")", |s: &mut Script| s.run("z"))
    };
    let by_text = leaves().switch("s.mode", |_: &mut Script| "7");
    let mut tree = bt::dynamic::DynTree::load(text, &by_text).unwrap();
    let mut s = Script::default();
    s.plan("z", &[S]);
    assert_eq!(tree.tick(&mut s), S);
    assert_eq!(s.log, ["z"]);
    let by_position = leaves().switch_index("s.mode", |_: &mut Script| 7);
    let mut tree = bt::dynamic::DynTree::load(text, &by_position).unwrap();
    assert_eq!(tree.tick(&mut s), F);
    assert_eq!(s.log, ["z"]);
}
