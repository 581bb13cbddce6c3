//! Stateful actions: LEAF-3, with a user task and the shipped `bt::Wait` and
//! `bt::Ticks`.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;
use bt::Status;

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

bt::bt_file!("tests/semantics/trees/tasks.bt");
const TREES: &str = include_str!("trees/tasks.bt");

// LEAF-3: from idle `on_start` runs, while running `on_running`; a completed
// task (S or F) starts afresh with `on_start`.
#[test]
fn leaf_3_start_running_and_afresh_after_completion() {
    let mut t = Twin::<Alone>::new(TREES);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["running x"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["running x"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["start x"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["start x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["running x"]);
}

// LEAF-3: each task node stores its own state; a sequence resumes the running
// one with `on_running`, and restarts the earlier one with `on_start`.
#[test]
fn leaf_3_tasks_keep_their_own_state() {
    let mut t = Twin::<Pair>::new(TREES);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "start y"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["running y"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "start y"]);
}

// LEAF-3: a task preempted by a reactive parent while running is halted
// (`on_halted`), then starts afresh.
#[test]
fn leaf_3_preempted_task_is_halted_then_starts_afresh() {
    let mut t = Twin::<Preempted>::new(TREES);
    t.plan("ok", &[S, S, F, S, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "start x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "running x"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["ok?", "halted x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["ok?", "start x"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["ok?", "running x"]);
    t.assert_plans_used();
}

// LEAF-3 with RSEQ-1: a finished task is reset without `on_halted` when a
// later child runs, so it starts afresh next tick; once it runs itself, the
// later running child is halted, and `t.halt()` halts the task.
#[test]
fn leaf_3_finished_task_is_reset_not_halted() {
    let mut t = Twin::<Earlier>::new(TREES);
    t.plan("b", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x", "halt b"]);
    t.halt();
    calls!(t, ["halted x"]);
    t.assert_plans_used();
}

// LEAF-3 with TICK-4: `t.halt()` runs `on_halted` only on a running task,
// once; a completed task is not halted; a halted task starts afresh.
#[test]
fn leaf_3_tree_halt_halts_only_a_running_task() {
    let mut t = Twin::<Halting>::new(TREES);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x"]);
    t.halt();
    t.halt();
    calls!(t, ["halted x"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["start x"]);
    t.halt();
    calls!(t, []);
    assert_eq!(t.tick(), R);
    calls!(t, ["start x"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["running x"]);
    t.halt();
    calls!(t, ["halted x"]);
}

// LEAF-3: the shipped `bt::Wait` runs until its duration of the context's
// clock has passed; a halted wait starts over.
#[test]
fn leaf_3_wait_task_reads_the_clock() {
    let mut t = Twin::<Waiting>::new(TREES);
    t.plan("a", &[S, S]);
    assert_eq!(t.tick(), R);
    t.advance_ms(99);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    // Afresh, then halted after 60ms: the next activation waits 100ms again.
    assert_eq!(t.tick(), R);
    t.advance_ms(60);
    t.halt();
    assert_eq!(t.tick(), R);
    t.advance_ms(60);
    assert_eq!(t.tick(), R);
    t.advance_ms(39);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    t.advance_ms(1);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}

// LEAF-3: the shipped `bt::Ticks` succeeds on its third tick, counting again
// after completing and after a halt.
#[test]
fn leaf_3_ticks_task_counts_ticks() {
    let mut t = Twin::<Counting>::new(TREES);
    t.plan("a", &[S, S]);
    assert_eq!(t.tick(), R);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    assert_eq!(t.tick(), R);
    t.halt();
    assert_eq!(t.tick(), R);
    assert_eq!(t.tick(), R);
    calls!(t, []);
    assert_eq!(t.tick(), S);
    calls!(t, ["a"]);
    t.assert_plans_used();
}
