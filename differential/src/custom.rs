//! The custom nodes of the alphabet (CUSTOM-1 to CUSTOM-5), each logging
//! its start, its halts and what its handle tells it: a simple control,
//! `control(Turns::default())`, a simple decorator,
//! `decorator(Retick::default())`, and `Chaos::default()`, either, whose
//! every tick is a random program of handle calls.

use crate::script::{Custom, Script};
use bt::{Child, Children, Control, Decorator, Status};

/// A control that ticks its children in turn, one a tick: `Running` until
/// a child completes; then the next tick goes to the next child, and the
/// node returns the completed child's status once the last child has
/// completed (`Running` before). A halt sends it back to child 0.
#[derive(Clone, Debug, Default)]
pub struct Turns {
    next: usize,
}

impl Control<Script> for Turns {
    fn on_start(&mut self, s: &mut Script) {
        s.note(Custom::TurnsStart);
    }

    fn tick<K: Children<Script>>(&mut self, s: &mut Script, children: &mut K) -> Status {
        let running = children.is_running(self.next);
        s.note(Custom::TurnsTick {
            next: self.next as u8,
            running,
        });
        let status = children.tick(self.next, s);
        if status == Status::Running {
            return status;
        }
        self.next += 1;
        if self.next == children.len() {
            self.next = 0;
            status
        } else {
            Status::Running
        }
    }

    fn on_halted(&mut self, s: &mut Script) {
        s.note(Custom::TurnsHalted);
        self.next = 0;
    }
}

/// A decorator that gives a failed child a second chance in the same
/// tick: after a failure it halts (resets) the child and ticks it again,
/// once an activation; otherwise it returns what the child returns.
#[derive(Clone, Debug, Default)]
pub struct Retick {
    used: bool,
}

impl Decorator<Script> for Retick {
    fn on_start(&mut self, s: &mut Script) {
        s.note(Custom::RetickStart);
        self.used = false;
    }

    fn tick<K: Child<Script>>(&mut self, s: &mut Script, child: &mut K) -> Status {
        let status = child.tick(s);
        if status != Status::Failure || self.used {
            return status;
        }
        self.used = true;
        s.note(Custom::RetickAgain {
            running: child.is_running(),
        });
        child.halt(s);
        child.tick(s)
    }

    fn on_halted(&mut self, s: &mut Script) {
        s.note(Custom::RetickHalted);
        self.used = false;
    }
}

/// A custom node whose every tick is a program the script draws: one to
/// four handle calls (tick, halt, halt every child, ask whether a child
/// runs), then a return, of the last tick's status or of a random one
/// (Skipped rarely). Both a control and a decorator.
#[derive(Clone, Debug, Default)]
pub struct Chaos;

/// A custom node's handle, as [`Chaos`] uses it.
trait Handle {
    fn len(&self) -> usize;
    fn tick(&mut self, i: usize, s: &mut Script) -> Status;
    fn halt(&mut self, i: usize, s: &mut Script);
    fn halt_all(&mut self, s: &mut Script);
    fn is_running(&self, i: usize) -> bool;
}

struct Many<'k, K>(&'k mut K);

impl<K: Children<Script>> Handle for Many<'_, K> {
    fn len(&self) -> usize {
        self.0.len()
    }
    fn tick(&mut self, i: usize, s: &mut Script) -> Status {
        self.0.tick(i, s)
    }
    fn halt(&mut self, i: usize, s: &mut Script) {
        self.0.halt(i, s);
    }
    fn halt_all(&mut self, s: &mut Script) {
        self.0.halt_all(s);
    }
    fn is_running(&self, i: usize) -> bool {
        self.0.is_running(i)
    }
}

struct One<'k, K>(&'k mut K);

impl<K: Child<Script>> Handle for One<'_, K> {
    fn len(&self) -> usize {
        1
    }
    fn tick(&mut self, _: usize, s: &mut Script) -> Status {
        self.0.tick(s)
    }
    fn halt(&mut self, _: usize, s: &mut Script) {
        self.0.halt(s);
    }
    fn halt_all(&mut self, s: &mut Script) {
        self.0.halt(s);
    }
    fn is_running(&self, _: usize) -> bool {
        self.0.is_running()
    }
}

impl Chaos {
    fn run(s: &mut Script, kids: &mut dyn Handle) -> Status {
        let plan = s.chaos();
        let mut last = Status::Running;
        for op in 0..=(plan & 3) {
            let bits = plan >> (2 + 6 * op);
            let i = ((bits >> 3) % kids.len() as u64) as usize;
            let n = i as u8;
            match bits & 7 {
                0..=3 => {
                    last = kids.tick(i, s);
                    s.note(Custom::ChaosTick(n, last));
                }
                4 => {
                    kids.halt(i, s);
                    s.note(Custom::ChaosHalt(n));
                }
                5 => {
                    kids.halt_all(s);
                    s.note(Custom::ChaosHaltAll);
                }
                _ => s.note(Custom::ChaosRunning(n, kids.is_running(i))),
            }
        }
        let status = match (plan >> 32) % 16 {
            0..=7 => last,
            8..=10 => Status::Running,
            11 | 12 => Status::Success,
            13 | 14 => Status::Failure,
            _ => Status::Skipped,
        };
        s.note(Custom::ChaosReturn(status));
        status
    }
}

impl Control<Script> for Chaos {
    fn on_start(&mut self, s: &mut Script) {
        s.note(Custom::ChaosStart);
    }
    fn tick<K: Children<Script>>(&mut self, s: &mut Script, children: &mut K) -> Status {
        Chaos::run(s, &mut Many(children))
    }
    fn on_halted(&mut self, s: &mut Script) {
        s.note(Custom::ChaosHalted);
    }
}

impl Decorator<Script> for Chaos {
    fn on_start(&mut self, s: &mut Script) {
        s.note(Custom::ChaosStart);
    }
    fn tick<K: Child<Script>>(&mut self, s: &mut Script, child: &mut K) -> Status {
        Chaos::run(s, &mut One(child))
    }
    fn on_halted(&mut self, s: &mut Script) {
        s.note(Custom::ChaosHalted);
    }
}
