//! Stateful actions: LEAF-3, with a user task and the shipped `bt::Wait` and
//! `bt::Ticks`.

use crate::calls;
use crate::script::*;
use bt::{Status, bt};

/// A user task: logs each lifecycle call through the script and returns its
/// planned statuses in order, across activations.
pub struct Probe {
    name: &'static str,
    plan: &'static [Status],
    next: usize,
}

impl Probe {
    pub fn new(name: &'static str, plan: &'static [Status]) -> Self {
        Probe {
            name,
            plan,
            next: 0,
        }
    }

    fn step(&mut self) -> Status {
        let status = *self
            .plan
            .get(self.next)
            .unwrap_or_else(|| panic!("task `{}` ticked with no status planned", self.name));
        self.next += 1;
        status
    }
}

impl bt::Task<Script> for Probe {
    fn on_start(&mut self, s: &mut Script) -> Status {
        s.note(&format!("start {}", self.name));
        self.step()
    }

    fn on_running(&mut self, s: &mut Script) -> Status {
        s.note(&format!("running {}", self.name));
        self.step()
    }

    fn on_halted(&mut self, s: &mut Script) {
        s.note(&format!("halted {}", self.name));
    }
}

bt! {
    tree Alone(s: Script) {
        task(Probe::new("x", &[R, R, S, F, S, R, S]))
    }
    tree Pair(s: Script) {
        sequence {
            task(Probe::new("x", &[S, S]))
            task(Probe::new("y", &[R, S, R]))
        }
    }
    tree Preempted(s: Script) {
        reactive_sequence {
            condition(s.check("ok"))
            task(Probe::new("x", &[R, R, R, S]))
        }
    }
    tree Earlier(s: Script) {
        // Several running children are what this tree checks.
        #[allow(reactive_running)]
        reactive_sequence {
            task(Probe::new("x", &[S, S, R]))
            #[on_halted(s.halted("b"))]
            action(s.run("b"))
        }
    }
    tree Halting(s: Script) {
        task(Probe::new("x", &[R, S, R, R]))
    }
    tree Waiting(s: Script) {
        sequence {
            task(bt::Wait::ms(100))
            action(s.run("a"))
        }
    }
    tree Counting(s: Script) {
        sequence {
            task(bt::Ticks::new(3))
            action(s.run("a"))
        }
    }
}

// LEAF-3: from idle `on_start` runs, while running `on_running`; a completed
// task (S or F) starts afresh with `on_start`.
#[test]
fn leaf_3_start_running_and_afresh_after_completion() {
    let (mut t, mut s) = (Alone::new(), Script::new());
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["running x"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["running x"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["start x"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["start x"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["running x"]);
}

// LEAF-3: each task node stores its own state; a sequence resumes the running
// one with `on_running`, and restarts the earlier one with `on_start`.
#[test]
fn leaf_3_tasks_keep_their_own_state() {
    let (mut t, mut s) = (Pair::new(), Script::new());
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x", "start y"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["running y"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x", "start y"]);
}

// LEAF-3: a task preempted by a reactive parent while running is halted
// (`on_halted`), then starts afresh.
#[test]
fn leaf_3_preempted_task_is_halted_then_starts_afresh() {
    let (mut t, mut s) = (Preempted::new(), Script::new());
    s.plan("ok", &[S, S, F, S, S]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "start x"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "running x"]);
    assert_eq!(t.tick(&mut s), F);
    calls!(s, ["ok?", "halted x"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["ok?", "start x"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["ok?", "running x"]);
    s.assert_plans_used();
}

// LEAF-3 with RSEQ-1: a finished task is reset without `on_halted` when a
// later child runs, so it starts afresh next tick; once it runs itself, the
// later running child is halted, and `t.halt()` halts the task.
#[test]
fn leaf_3_finished_task_is_reset_not_halted() {
    let (mut t, mut s) = (Earlier::new(), Script::new());
    s.plan("b", &[R, R]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x", "b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x", "b"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x", "halt b"]);
    t.halt(&mut s);
    calls!(s, ["halted x"]);
    s.assert_plans_used();
}

// LEAF-3 with TICK-4: `t.halt()` runs `on_halted` only on a running task,
// once; a completed task is not halted; a halted task starts afresh.
#[test]
fn leaf_3_tree_halt_halts_only_a_running_task() {
    let (mut t, mut s) = (Halting::new(), Script::new());
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x"]);
    t.halt(&mut s);
    t.halt(&mut s);
    calls!(s, ["halted x"]);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["start x"]);
    t.halt(&mut s);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["start x"]);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, ["running x"]);
    t.halt(&mut s);
    calls!(s, ["halted x"]);
}

// LEAF-3: the shipped `bt::Wait` runs until its duration of the context's
// clock has passed; a halted wait starts over.
#[test]
fn leaf_3_wait_task_reads_the_clock() {
    let (mut t, mut s) = (Waiting::new(), Script::new());
    s.plan("a", &[S, S]);
    assert_eq!(t.tick(&mut s), R);
    s.advance_ms(99);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(1);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    // Afresh, then halted after 60ms: the next activation waits 100ms again.
    assert_eq!(t.tick(&mut s), R);
    s.advance_ms(60);
    t.halt(&mut s);
    assert_eq!(t.tick(&mut s), R);
    s.advance_ms(60);
    assert_eq!(t.tick(&mut s), R);
    s.advance_ms(39);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    s.advance_ms(1);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}

// LEAF-3: the shipped `bt::Ticks` succeeds on its third tick, counting again
// after completing and after a halt.
#[test]
fn leaf_3_ticks_task_counts_ticks() {
    let (mut t, mut s) = (Counting::new(), Script::new());
    s.plan("a", &[S, S]);
    assert_eq!(t.tick(&mut s), R);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    assert_eq!(t.tick(&mut s), R);
    assert_eq!(t.tick(&mut s), R);
    t.halt(&mut s);
    assert_eq!(t.tick(&mut s), R);
    assert_eq!(t.tick(&mut s), R);
    calls!(s, []);
    assert_eq!(t.tick(&mut s), S);
    calls!(s, ["a"]);
    s.assert_plans_used();
}
