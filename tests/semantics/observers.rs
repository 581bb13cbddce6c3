//! Observer events in the order docs/semantics.md gives, and the runtime's observers.
//! Compiled trees only: `Recorder`, `Stats` and `TransitionLogger`, sized
//! by `NODE_COUNT`, are the compiled tree's API; the other modules compare
//! the interpreter's observer events with the compiled tree's at every step.

use crate::script::*;
use bt::{Both, NodeStats, Observer, Stats, Status, TransitionLogger, bt};

bt! {
    tree Rseq(s: Script) {
        // Several running children are what this tree checks.
        #[allow(reactive_running)]
        reactive_sequence {
            action(s.run("a"))
            #[on_halted(s.halted("b"))]
            action(s.run("b"))
        }
    }
    tree Nested(s: Script) {
        sequence {
            action(s.run("a"))
            sequence {
                #[on_halted(s.halted("b"))]
                action(s.run("b"))
            }
        }
    }
    tree Par(s: Script) {
        parallel(success = 1) {
            action(s.run("a"))
            action(s.run("b"))
        }
    }
    tree Yielding(s: Script) {
        sequence_with_memory {
            action(s.run("a"))
            action(s.run("b"))
        }
    }
}

/// Every event, in order, as `enter 1`, `result 1 S`, `halt 2`.
#[derive(Default)]
struct Events(Vec<String>);

impl Observer for Events {
    fn on_enter(&mut self, node: usize) {
        self.0.push(format!("enter {node}"));
    }
    fn on_result(&mut self, node: usize, status: Status) {
        let s = &status.as_str()[..1];
        self.0.push(format!("result {node} {s}"));
    }
    fn on_halt(&mut self, node: usize) {
        self.0.push(format!("halt {node}"));
    }
}

impl Events {
    fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.0)
    }
}

// PAR-2, PAR-3 as events: plain actions left running are reported halted,
// in order, where the node finishes and where the tree is halted.
#[test]
fn par_3_halt_events_of_plain_actions() {
    let (mut t, mut s, mut ev) = (Par::new(), Script::default(), Events::default());
    s.plan("a", &[R, S, R]).plan("b", &[R, R]);
    t.tick_with(&mut s, &mut ev);
    ev.take();
    t.tick_with(&mut s, &mut ev);
    assert_eq!(
        ev.take(),
        ["enter 0", "enter 1", "result 1 S", "halt 2", "result 0 S"]
    );
    t.tick_with(&mut s, &mut ev);
    ev.take();
    t.halt_with(&mut s, &mut ev);
    assert_eq!(ev.take(), ["halt 1", "halt 2", "halt 0"]);
}

// RSEQ-2 as events: the earlier child is ticked first, then the later
// running child is halted, then the node returns.
#[test]
fn rseq_2_events_in_order() {
    let (mut t, mut s, mut ev) = (Rseq::new(), Script::default(), Events::default());
    s.plan("a", &[S, R]).plan("b", &[R]);
    t.tick_with(&mut s, &mut ev);
    assert_eq!(
        ev.take(),
        [
            "enter 0",
            "enter 1",
            "result 1 S",
            "enter 2",
            "result 2 R",
            "result 0 R"
        ]
    );
    t.tick_with(&mut s, &mut ev);
    assert_eq!(
        ev.take(),
        ["enter 0", "enter 1", "result 1 R", "halt 2", "result 0 R"]
    );
}

// HALT-1 as events: halting is top-down, each node after its running children.
#[test]
fn halt_1_events_innermost_first() {
    let (mut t, mut s, mut ev) = (Nested::new(), Script::default(), Events::default());
    s.plan("a", &[S]).plan("b", &[R]);
    t.tick_with(&mut s, &mut ev);
    ev.take();
    t.halt_with(&mut s, &mut ev);
    assert_eq!(ev.take(), ["halt 3", "halt 2", "halt 0"]);
    // HALT-2: nothing is left running, so a second halt reports nothing.
    t.halt_with(&mut s, &mut ev);
    assert!(ev.take().is_empty());
}

// TICK-2 as events: a yield ends a pass, and `tick` starts another at the root.
#[test]
fn tick_2_each_pass_enters_the_root() {
    let (mut t, mut s, mut ev) = (Yielding::new(), Script::default(), Events::default());
    s.plan("a", &[S]).plan("b", &[S]);
    assert_eq!(t.tick_with(&mut s, &mut ev), S);
    assert_eq!(
        ev.take(),
        [
            "enter 0",
            "enter 1",
            "result 1 S",
            "result 0 R",
            "enter 0",
            "enter 2",
            "result 2 S",
            "result 0 S"
        ]
    );
}

#[test]
fn stats_count_ticks_results_and_halts() {
    let (mut t, mut s) = (Rseq::new(), Script::default());
    let mut stats = Stats::<{ Rseq::NODE_COUNT }>::new();
    s.plan("a", &[S, S, F]).plan("b", &[R, R]);
    for _ in 0..3 {
        t.tick_with(&mut s, &mut stats);
    }
    let b = stats.node(2);
    assert_eq!(
        b,
        NodeStats {
            ticks: 2,
            running: 2,
            halts: 1,
            ..NodeStats::default()
        }
    );
    let root = stats.node(0);
    assert_eq!((root.ticks, root.running, root.failures), (3, 2, 1));
}

// The recorder shows the last pass: a node halted by a reactive parent is idle.
#[test]
fn recorder_shows_the_last_pass() {
    let (mut t, mut s) = (Rseq::new(), Script::default());
    let mut rec = Rseq::recorder();
    s.plan("a", &[S, F]).plan("b", &[R]);
    t.tick_with(&mut s, &mut rec);
    assert_eq!(rec.codes(), [1, 2, 1]);
    t.tick_with(&mut s, &mut rec);
    assert_eq!(
        (rec.status(0), rec.status(1), rec.status(2)),
        (Some(F), Some(F), None)
    );
}

// TICK-2: one `tick()` of two passes (the memory sequence yields after `a`)
// is recorded whole: `a`, ticked only in the first pass, shows its success.
#[test]
fn recorder_records_every_pass_of_one_tick() {
    let (mut t, mut s) = (Yielding::new(), Script::default());
    let mut rec = Yielding::recorder();
    s.plan("a", &[S]).plan("b", &[S]);
    assert_eq!(t.tick_with(&mut s, &mut rec), S);
    assert_eq!(s.log, ["a", "b"]);
    assert_eq!(rec.codes(), [2, 2, 2]);
    // The next tick starts the record afresh.
    s.plan("a", &[R]);
    assert_eq!(t.tick_with(&mut s, &mut rec), R);
    assert_eq!(rec.codes(), [1, 1, 0]);
}

// The transition logger writes BT.CPP's console lines, idle included.
#[test]
fn transition_logger_lines() {
    let (mut t, mut s) = (Rseq::new(), Script::default());
    let logger = TransitionLogger::<String, { Rseq::NODE_COUNT }>::new(Rseq::NODES, String::new());
    let mut both = Both(Stats::<3>::new(), logger);
    s.plan("a", &[S, F]).plan("b", &[R]);
    t.tick_with(&mut s, &mut both);
    both.1.set_time(std::time::Duration::from_millis(1500));
    t.tick_with(&mut s, &mut both);
    let lines: Vec<&str> = both.1.output().lines().collect();
    assert_eq!(
        lines,
        [
            "[0.000]: reactive_sequence         IDLE -> RUNNING",
            "[0.000]: s.run(\"a\")                IDLE -> SUCCESS",
            "[0.000]: s.run(\"b\")                IDLE -> RUNNING",
            "[1.500]: s.run(\"a\")                SUCCESS -> FAILURE",
            "[1.500]: s.run(\"b\")                RUNNING -> IDLE",
            "[1.500]: s.run(\"a\")                FAILURE -> IDLE",
            "[1.500]: reactive_sequence         RUNNING -> FAILURE",
        ]
    );
    assert_eq!(both.0.node(2).halts, 1);
}

bt! {
    tree Custom(s: Script) {
        reactive_sequence {
            condition(s.check("ok"))
            control(crate::custom::Program::new(&[
                &[crate::custom::Op::Tick(1), crate::custom::Op::Tick(0), crate::custom::Op::Return(R)],
            ])) {
                action(s.run("a"))
                action(s.run("b"))
            }
        }
    }
}

// CUSTOM-1 and CUSTOM-3 as events: a custom node is entered and reports
// its result like a built-in one, its children in the order it ticks them;
// a halt reaches its running children, in order, then the node.
#[test]
fn custom_nodes_report_their_events() {
    let (mut t, mut s, mut ev) = (Custom::new(), Script::default(), Events::default());
    s.plan("ok", &[S, F]).plan("a", &[R]).plan("b", &[R]);
    t.tick_with(&mut s, &mut ev);
    assert_eq!(
        ev.take(),
        [
            "enter 0",
            "enter 1",
            "result 1 S",
            "enter 2",
            "enter 4",
            "result 4 R",
            "enter 3",
            "result 3 R",
            "result 2 R",
            "result 0 R"
        ]
    );
    t.tick_with(&mut s, &mut ev);
    assert_eq!(
        ev.take(),
        [
            "enter 0",
            "enter 1",
            "result 1 F",
            "halt 3",
            "halt 4",
            "halt 2",
            "result 0 F"
        ]
    );
}
