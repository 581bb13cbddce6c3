//! The user's own nodes: CUSTOM-1 to CUSTOM-4, over a control and a
//! decorator whose every tick is a scripted program of handle calls.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;
use bt::{Child, Children, Control, Decorator, NodeKind, Status};

/// One call a scripted node makes through its handle.
#[derive(Clone, Copy, Debug)]
pub enum Op {
    /// Tick child `i`, logging `i=STATUS`.
    Tick(usize),
    /// Halt child `i`.
    Halt(usize),
    /// Halt every running child.
    HaltAll,
    /// Log which children are running, as `running=[..]`.
    Running,
    /// Return this status.
    Return(Status),
    /// Return the status the last `Tick` gave.
    ReturnLast,
}

use Op::*;

/// A control that runs one program a tick, in order, and logs what it does.
pub struct Program {
    ticks: &'static [&'static [Op]],
    next: usize,
}

impl Program {
    pub fn new(ticks: &'static [&'static [Op]]) -> Self {
        Program { ticks, next: 0 }
    }
}

impl Control<Script> for Program {
    fn tick<K: Children<Script>>(&mut self, s: &mut Script, children: &mut K) -> Status {
        let ops = self.ticks[self.next];
        self.next += 1;
        let mut last = Status::Failure;
        for op in ops {
            match *op {
                Tick(i) => {
                    last = children.tick(i, s);
                    s.note(&format!("{i}={last:?}"));
                }
                Halt(i) => children.halt(i, s),
                HaltAll => children.halt_all(s),
                Running => {
                    let running: Vec<usize> = (0..children.len())
                        .filter(|&i| children.is_running(i))
                        .collect();
                    s.note(&format!("running={running:?}"));
                }
                Return(status) => return status,
                ReturnLast => return last,
            }
        }
        unreachable!("a program ends in a return")
    }

    fn on_halted(&mut self, s: &mut Script) {
        s.note("program halted");
    }
}

/// A decorator that ticks its child `times` times a tick while it runs,
/// returning the child's status.
pub struct Twice;

impl Decorator<Script> for Twice {
    fn tick<K: Child<Script>>(&mut self, s: &mut Script, child: &mut K) -> Status {
        let first = child.tick(s);
        if first == Status::Running {
            s.note(&format!("child running: {}", child.is_running()));
            return first;
        }
        child.tick(s)
    }

    fn on_halted(&mut self, s: &mut Script) {
        s.note("twice halted");
    }
}

/// A decorator that returns Failure whatever its running child does.
pub struct Abandon;

impl Decorator<Script> for Abandon {
    fn tick<K: Child<Script>>(&mut self, s: &mut Script, child: &mut K) -> Status {
        child.tick(s);
        Status::Failure
    }
}

bt::bt_file!("tests/semantics/trees/custom.bt");
const TREES: &str = include_str!("trees/custom.bt");

// CUSTOM-1: the node ticks children in any order and any number of times
// in one tick, returns what its code returns, and a child counts as running
// from the tick that returned R until it completes.
#[test]
fn custom_1_the_node_decides_which_child_to_tick() {
    let mut t = Twin::<Order>::new(TREES);
    t.plan("c", &[R, S]).plan("a", &[S]).plan("b", &[R]);
    assert_eq!(t.tick(), S);
    calls!(
        t,
        [
            "c",
            "2=Running",
            "a",
            "0=Success",
            "c",
            "2=Success",
            "running=[]"
        ]
    );
    // Returned R: nothing is halted, the running child stays running.
    assert_eq!(t.tick(), R);
    calls!(t, ["running=[]", "b", "1=Running", "running=[1]"]);
    assert_eq!(Order::NODES[0].kind, NodeKind::CustomControl);
    assert_eq!(Order::NODES[0].type_name, Some("Program"));
    assert_eq!(Order::NODES[1].type_name, None);
    t.assert_plans_used();
}

// CUSTOM-2: a node that completes while a child runs has that child halted
// before its status reaches the parent; the next activation starts afresh.
#[test]
fn custom_2_a_completed_node_leaves_no_child_running() {
    let mut t = Twin::<Completes>::new(TREES);
    t.plan("a", &[R, S]).plan("b", &[R]).plan("after", &[S]);
    assert_eq!(t.tick(), S);
    calls!(
        t,
        [
            "a",
            "0=Running",
            "b",
            "1=Running",
            "running=[0, 1]",
            "halt a",
            "halt b",
            "after"
        ]
    );
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "0=Success"]);
    t.assert_plans_used();
}

// CUSTOM-1: halting child `i` halts it only while it runs, once; halting
// every child halts the running ones in order.
#[test]
fn custom_1_the_handle_halts_running_children_only() {
    let mut t = Twin::<Halts>::new(TREES);
    t.plan("a", &[R]).plan("b", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(
        t,
        [
            "a",
            "0=Running",
            "b",
            "1=Running",
            "halt b",
            "running=[0]",
            "b",
            "1=Running",
            "halt a",
            "halt b",
            "running=[]"
        ]
    );
    t.assert_plans_used();
}

// CUSTOM-3: a parent's halt reaches the running children in order, then the
// node's `on_halted`, then its `#[on_halted]` hook.
#[test]
fn custom_3_halting_the_node_halts_its_children_first() {
    let mut t = Twin::<Preempted>::new(TREES);
    t.plan("ok", &[S, S, F])
        .plan("a", &[R, R])
        .plan("b", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "b", "1=Running", "a", "0=Running"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "b", "1=Running", "a", "0=Running"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halt a", "halt b", "program halted", "hook"]);
    t.assert_plans_used();
}

// CUSTOM-4: the tree's halt calls `on_halted` once on every custom node,
// idle or running.
#[test]
fn custom_4_a_tree_halt_halts_idle_custom_nodes_too() {
    let mut t = Twin::<TreeHalt>::new(TREES);
    t.plan("a", &[S]).plan("b", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "0=Success", "b", "0=Running"]);
    t.halt();
    // The first node is idle, the second running: each is halted once.
    calls!(t, ["halt b", "program halted", "program halted"]);
    // A halted node starts again; the first program's second tick follows.
    t.plan("a", &[F]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "0=Failure"]);
    t.assert_plans_used();
}

// CUSTOM-1 and CUSTOM-2 for decorators: the child handle ticks, says whether
// the child runs, and a decorator that fails over a running child has the
// child halted.
#[test]
fn custom_2_decorators_tick_their_one_child() {
    let mut t = Twin::<Decorated>::new(TREES);
    t.plan("a", &[S, S, R]).plan("b", &[R]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "a", "b", "halt b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "child running: true"]);
    t.halt();
    calls!(t, ["halt a", "twice halted"]);
    assert_eq!(Decorated::NODES[1].kind, NodeKind::CustomDecorator);
    assert_eq!(Decorated::NODES[3].type_name, Some("Abandon"));
    t.assert_plans_used();
}

// CUSTOM-1: a child that is not there panics, as indexing does.
#[test]
#[should_panic(expected = "child 1 of `Program` was asked for, but it has 1")]
fn custom_1_a_child_out_of_range_panics() {
    let mut t = Twin::<OutOfRange>::new(TREES);
    t.dynamic.tick(&mut t.sd);
}

// The compiled tree panics alike.
#[test]
#[should_panic(expected = "child 1 of `Program` was asked for, but it has 1")]
fn custom_1_a_compiled_child_out_of_range_panics() {
    OutOfRange::new().tick(&mut Script::default());
}

bt::bt_file!("tests/semantics/trees/custom_2.bt");
const TREES2: &str = include_str!("trees/custom_2.bt");

// CUSTOM-1 with TICK-2 and subtrees: a child that yields makes `tick()`
// pass again, which ticks the custom node again; a subtree child is halted
// through its own tree.
#[test]
fn custom_1_children_may_yield_and_be_subtrees() {
    let mut t = Twin::<Nested>::new(TREES2);
    t.plan("a", &[S]).plan("b", &[R]).plan("inner", &[R]);
    assert_eq!(t.tick(), R);
    // Child 0 yields after `a`: the second pass runs the program's second tick.
    calls!(
        t,
        [
            "a",
            "0=Running",
            "inner",
            "1=Running",
            "running=[0, 1]",
            "b",
            "0=Running",
            "running=[0, 1]"
        ]
    );
    t.halt();
    calls!(t, ["halt inner", "program halted"]);
    t.assert_plans_used();
}

/// A decorator that logs its activations and passes its child's status.
pub struct Counted {
    name: &'static str,
}

impl Decorator<Script> for Counted {
    fn on_start(&mut self, s: &mut Script) {
        s.note(&format!("start {}", self.name));
    }

    fn tick<K: Child<Script>>(&mut self, s: &mut Script, child: &mut K) -> Status {
        child.tick(s)
    }
}

bt::bt_file!("tests/semantics/trees/custom_3.bt");
const TREES3: &str = include_str!("trees/custom_3.bt");

// CUSTOM-5: under a built-in parent, a custom node that completed starts a
// new activation on its next tick; while it runs, it continues one.
#[test]
fn custom_5_a_built_in_parent_resets_a_completed_custom_node() {
    let mut t = Twin::<UnderBuiltIn>::new(TREES3);
    t.plan("x", &[R, S, S]).plan("after", &[R, S, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["x", "after"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["after"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "x", "after"]);
    t.assert_plans_used();
}

// CUSTOM-5: under a custom parent, a completed child stays active until the
// parent resets it through the handle, or completes (CUSTOM-2).
#[test]
fn custom_5_a_custom_parent_resets_its_children_itself() {
    let mut t = Twin::<UnderCustom>::new(TREES3);
    t.plan("x", &[S, S, S, S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "x", "0=Success"]);
    // Ticked again without a reset: the activation goes on.
    assert_eq!(t.tick(), R);
    calls!(t, ["x", "0=Success"]);
    // `halt(0)` of a completed child resets it.
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "x", "0=Success"]);
    // The parent completes: its children are reset with it.
    assert_eq!(t.tick(), S);
    calls!(t, ["x", "0=Success"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["start x", "x", "0=Success"]);
    t.assert_plans_used();
}
