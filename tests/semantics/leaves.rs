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

/// A context recording which actions ran: `unit` returns `()`, `run` is
/// running on its first call and succeeds after.
#[derive(Default)]
pub struct Calls {
    pub log: Vec<u16>,
    pub started: Vec<u16>,
}

impl Calls {
    pub fn unit(&mut self, i: u16) {
        self.log.push(i);
    }

    pub fn run(&mut self, i: u16) -> bt::Status {
        self.log.push(i);
        if self.started.contains(&i) {
            S
        } else {
            self.started.push(i);
            R
        }
    }
}

bt::bt! {
    /// 140 actions, more than one function of action types holds (128),
    /// three of them returning `Status` at places 6, 83 and 139.
    tree ManyActions(c: Calls) {
        sequence {
            sequence {
                action(c.unit(0))
                action(c.unit(1))
                action(c.unit(2))
                action(c.unit(3))
                action(c.unit(4))
                action(c.unit(5))
                action(c.run(6))
            }
            sequence {
                action(c.unit(7))
                action(c.unit(8))
                action(c.unit(9))
                action(c.unit(10))
                action(c.unit(11))
                action(c.unit(12))
                action(c.unit(13))
            }
            sequence {
                action(c.unit(14))
                action(c.unit(15))
                action(c.unit(16))
                action(c.unit(17))
                action(c.unit(18))
                action(c.unit(19))
                action(c.unit(20))
            }
            sequence {
                action(c.unit(21))
                action(c.unit(22))
                action(c.unit(23))
                action(c.unit(24))
                action(c.unit(25))
                action(c.unit(26))
                action(c.unit(27))
            }
            sequence {
                action(c.unit(28))
                action(c.unit(29))
                action(c.unit(30))
                action(c.unit(31))
                action(c.unit(32))
                action(c.unit(33))
                action(c.unit(34))
            }
            sequence {
                action(c.unit(35))
                action(c.unit(36))
                action(c.unit(37))
                action(c.unit(38))
                action(c.unit(39))
                action(c.unit(40))
                action(c.unit(41))
            }
            sequence {
                action(c.unit(42))
                action(c.unit(43))
                action(c.unit(44))
                action(c.unit(45))
                action(c.unit(46))
                action(c.unit(47))
                action(c.unit(48))
            }
            sequence {
                action(c.unit(49))
                action(c.unit(50))
                action(c.unit(51))
                action(c.unit(52))
                action(c.unit(53))
                action(c.unit(54))
                action(c.unit(55))
            }
            sequence {
                action(c.unit(56))
                action(c.unit(57))
                action(c.unit(58))
                action(c.unit(59))
                action(c.unit(60))
                action(c.unit(61))
                action(c.unit(62))
            }
            sequence {
                action(c.unit(63))
                action(c.unit(64))
                action(c.unit(65))
                action(c.unit(66))
                action(c.unit(67))
                action(c.unit(68))
                action(c.unit(69))
            }
            sequence {
                action(c.unit(70))
                action(c.unit(71))
                action(c.unit(72))
                action(c.unit(73))
                action(c.unit(74))
                action(c.unit(75))
                action(c.unit(76))
            }
            sequence {
                action(c.unit(77))
                action(c.unit(78))
                action(c.unit(79))
                action(c.unit(80))
                action(c.unit(81))
                action(c.unit(82))
                action(c.run(83))
            }
            sequence {
                action(c.unit(84))
                action(c.unit(85))
                action(c.unit(86))
                action(c.unit(87))
                action(c.unit(88))
                action(c.unit(89))
                action(c.unit(90))
            }
            sequence {
                action(c.unit(91))
                action(c.unit(92))
                action(c.unit(93))
                action(c.unit(94))
                action(c.unit(95))
                action(c.unit(96))
                action(c.unit(97))
            }
            sequence {
                action(c.unit(98))
                action(c.unit(99))
                action(c.unit(100))
                action(c.unit(101))
                action(c.unit(102))
                action(c.unit(103))
                action(c.unit(104))
            }
            sequence {
                action(c.unit(105))
                action(c.unit(106))
                action(c.unit(107))
                action(c.unit(108))
                action(c.unit(109))
                action(c.unit(110))
                action(c.unit(111))
            }
            sequence {
                action(c.unit(112))
                action(c.unit(113))
                action(c.unit(114))
                action(c.unit(115))
                action(c.unit(116))
                action(c.unit(117))
                action(c.unit(118))
            }
            sequence {
                action(c.unit(119))
                action(c.unit(120))
                action(c.unit(121))
                action(c.unit(122))
                action(c.unit(123))
                action(c.unit(124))
                action(c.unit(125))
            }
            sequence {
                action(c.unit(126))
                action(c.unit(127))
                action(c.unit(128))
                action(c.unit(129))
                action(c.unit(130))
                action(c.unit(131))
                action(c.unit(132))
            }
            sequence {
                action(c.unit(133))
                action(c.unit(134))
                action(c.unit(135))
                action(c.unit(136))
                action(c.unit(137))
                action(c.unit(138))
                action(c.run(139))
            }
        }
    }
}

// LEAF-2: whether an action can run is read from its type however many
// actions the tree has: each inner sequence holding a `Status` action keeps
// its cursor and resumes at that action (one whose gate said it could not
// run would start again from its first child).
#[test]
fn leaf_2_types_of_many_actions() {
    let (mut tree, mut c) = (ManyActions::new(), Calls::default());
    assert_eq!(tree.tick(&mut c), R);
    assert_eq!(c.log, (0..=6).collect::<Vec<u16>>());
    c.log.clear();
    assert_eq!(tree.tick(&mut c), R);
    assert_eq!(c.log, (6..=83).collect::<Vec<u16>>());
    c.log.clear();
    assert_eq!(tree.tick(&mut c), R);
    assert_eq!(c.log, (83..=139).collect::<Vec<u16>>());
    c.log.clear();
    assert_eq!(tree.tick(&mut c), S);
    assert_eq!(c.log, [139]);
}
