//! Decorators of the core library: INV, FORCE.

use crate::calls;
use crate::script::*;
use bt::bt;

bt! {
    tree Inv(s: Script) { inverter { action(s.run("a")) } }
    tree ForceS(s: Script) { force_success { action(s.run("a")) } }
    tree ForceF(s: Script) { force_failure { action(s.run("a")) } }
    tree InvSeq(s: Script) {
        sequence {
            inverter { condition(s.check("x")) }
            #[on_halted(s.halted("a"))]
            action(s.run("a"))
        }
    }
}

// INV-1: S becomes F, F becomes S; R and K pass through.
#[test]
fn inv_1_inverts_completed_results() {
    let (mut t, mut s) = (Inv::new(), Script::new());
    s.plan("a", &[S, F, R, K]);
    assert_eq!(
        [
            t.tick(&mut s),
            t.tick(&mut s),
            t.tick(&mut s),
            t.tick(&mut s)
        ],
        [F, S, R, K]
    );
    calls!(s, ["a", "a", "a", "a"]);
}

// INV-1 on a condition inside a sequence: the inverted check gates the action.
#[test]
fn inv_1_inverted_condition_gates_a_sequence() {
    let (mut t, mut s) = (InvSeq::new(), Script::new());
    s.plan("x", &[S, F]).plan("a", &[S]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["x?"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["x?", "a"]);
}

// FORCE-1: a completed child gives S (force_success) or F (force_failure); R and K pass.
#[test]
fn force_1_forces_completed_results() {
    let (mut t, mut s) = (ForceS::new(), Script::new());
    s.plan("a", &[S, F, R, K]);
    assert_eq!(
        [
            t.tick(&mut s),
            t.tick(&mut s),
            t.tick(&mut s),
            t.tick(&mut s)
        ],
        [S, S, R, K]
    );
    let (mut t, mut s) = (ForceF::new(), Script::new());
    s.plan("a", &[S, F, R, K]);
    assert_eq!(
        [
            t.tick(&mut s),
            t.tick(&mut s),
            t.tick(&mut s),
            t.tick(&mut s)
        ],
        [F, F, R, K]
    );
    calls!(s, ["a", "a", "a", "a"]);
}
