//! The context every generated tree runs on: leaves whose results are a
//! seeded plan, and a log of every call, hook, halt and custom node event.

use crate::generate::{KEYS, SELECTOR_VALUES, mix};
use bt::{Clock, ManualClock, Status, Task};
use core::fmt;
use core::time::Duration;

/// One entry of a [`Script`]'s log.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Call {
    /// `s.c(K)` returned this.
    Cond(u8, bool),
    /// `s.a(K)` returned this.
    Act(u8, Status),
    /// `s.u(K)` was called.
    Unit(u8),
    /// `s.b(K)` returned this.
    Bool(u8, bool),
    /// The guard `s.g(K)` returned this.
    Guard(u8, bool),
    /// The hook `s.h(K)` ran.
    Hook(u8),
    /// `s.sel()` returned this.
    Sel(u8),
    /// `Step::new(K)`'s `on_start` returned this.
    Start(u8, Status),
    /// `Step::new(K)`'s `on_running` returned this.
    Running(u8, Status),
    /// `Step::new(K)`'s `on_halted` ran.
    Halted(u8),
    /// A custom node's event.
    Custom(Custom),
    /// Something the engine must never do happened (see [`Violation`]).
    Violation(Violation),
    /// The calls after this one were made on the arm (see
    /// [`Script::since`]).
    Arm,
}

/// What the custom nodes ([`Turns`](crate::Turns),
/// [`Retick`](crate::Retick)) log.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Custom {
    /// `Turns::on_start`.
    TurnsStart,
    /// `Turns` is about to tick child `next`; whether the handle says it
    /// runs.
    TurnsTick {
        /// The child.
        next: u8,
        /// `children.is_running(next)`.
        running: bool,
    },
    /// `Turns::on_halted`.
    TurnsHalted,
    /// `Retick::on_start`.
    RetickStart,
    /// `Retick`'s child failed and is ticked again; whether the handle
    /// said it ran before the halt.
    RetickAgain {
        /// `child.is_running()` before `child.halt`.
        running: bool,
    },
    /// `Retick::on_halted`.
    RetickHalted,
    /// `Chaos::on_start`.
    ChaosStart,
    /// `Chaos` ticked child `i`, which returned this.
    ChaosTick(u8, Status),
    /// `Chaos` halted child `i`.
    ChaosHalt(u8),
    /// `Chaos` halted every child.
    ChaosHaltAll,
    /// `Chaos` asked whether child `i` runs.
    ChaosRunning(u8, bool),
    /// `Chaos` returned this.
    ChaosReturn(Status),
    /// `Chaos::on_halted`.
    ChaosHalted,
}

/// A breach of the task protocol (LEAF-3) or of HALT-1, seen by a task.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Violation {
    /// `on_start` of a task that is running.
    StartWhileRunning(u8),
    /// `on_running` of a task that is not running.
    RunningWhileIdle(u8),
    /// `on_halted` of a task that is not running.
    HaltedWhileIdle(u8),
}

impl fmt::Display for Call {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let st = |s: &Status| match s {
            Status::Success => "S",
            Status::Failure => "F",
            Status::Running => "R",
            Status::Skipped => "K",
        };
        let tf = |b: &bool| if *b { "T" } else { "F" };
        match self {
            Call::Cond(k, b) => write!(f, "c{k}:{}", tf(b)),
            Call::Act(k, s) => write!(f, "a{k}:{}", st(s)),
            Call::Unit(k) => write!(f, "u{k}"),
            Call::Bool(k, b) => write!(f, "b{k}:{}", tf(b)),
            Call::Guard(k, b) => write!(f, "g{k}:{}", tf(b)),
            Call::Hook(k) => write!(f, "h{k}"),
            Call::Sel(v) => write!(f, "sel:{v}"),
            Call::Start(k, s) => write!(f, "t{k}.start:{}", st(s)),
            Call::Running(k, s) => write!(f, "t{k}.running:{}", st(s)),
            Call::Halted(k) => write!(f, "t{k}:HALT"),
            Call::Custom(c) => write!(f, "{c:?}"),
            Call::Violation(v) => write!(f, "VIOLATION {v:?}"),
            Call::Arm => write!(f, "| arm:"),
        }
    }
}

/// What kind of leaf a plan is drawn for: part of the plan's key.
#[derive(Clone, Copy)]
enum Draw {
    Cond = 0,
    Act = 1,
    Bool = 2,
    Guard = 3,
    Sel = 4,
    Start = 5,
    Running = 6,
    Chaos = 7,
}

const DRAWS: usize = 8;

/// The context of every generated tree.
///
/// Each leaf's results are a plan drawn from the script's seed: the `n`th
/// call of `s.a(3)` returns the same status in every script of the same
/// seed, so two scripts of one seed driven by two engines that make the
/// same calls see the same results. Each leaf has its own bias (how often
/// it runs, fails, skips), drawn from the seed too.
pub struct Script {
    seed: u64,
    calls: [[u32; KEYS as usize]; DRAWS],
    /// Every call, hook, halt and custom node event, in order.
    pub log: Vec<Call>,
    /// The time `delay`, `timeout` and `sleep` read.
    pub clock: ManualClock,
    /// How many `Step::new(K)` tasks are running, for each `K`.
    pub tasks_running: [u32; KEYS as usize],
    /// The part `subtree(Name, *s.arm())` runs on, made on first use.
    arm: Option<Box<Script>>,
}

/// Where a step's calls start: in the script's log and in its arm's.
#[derive(Clone, Copy, Debug)]
pub struct Mark(usize, usize);

impl Clock for Script {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

/// How often the guard `s.g(K)` holds, in percent: low keys rarely (the
/// generator gives them to `failure_if`, `success_if`, `skip_if`), high
/// keys mostly (`while_`).
const GUARD_PERCENT: [u64; KEYS as usize] = [3, 8, 15, 25, 50, 80, 92, 97];

impl Script {
    /// A script of the plan `seed`, with the clock at zero.
    pub fn new(seed: u64) -> Self {
        Script {
            seed,
            calls: [[0; KEYS as usize]; DRAWS],
            log: Vec::new(),
            clock: ManualClock::new(),
            tasks_running: [0; KEYS as usize],
            arm: None,
        }
    }

    /// The part of the context placed subtrees run on: a script of its
    /// own seed and log, its clock following this one's.
    pub fn arm(&mut self) -> &mut Script {
        let (seed, now) = (mix(self.seed), self.clock.now());
        self.arm.get_or_insert_with(|| {
            let mut arm = Script::new(seed);
            arm.clock.set(now);
            Box::new(arm)
        })
    }

    /// Advances the clock, and the arm's.
    pub fn advance_ms(&mut self, ms: u64) {
        self.clock.advance_ms(ms);
        if let Some(arm) = &mut self.arm {
            arm.clock.advance_ms(ms);
        }
    }

    /// Where the calls of the next step will start.
    pub fn mark(&self) -> Mark {
        Mark(self.log.len(), self.arm.as_ref().map_or(0, |a| a.log.len()))
    }

    /// The calls since `mark`: this script's, then [`Call::Arm`] and the
    /// arm's, if it made any.
    pub fn since(&self, mark: Mark) -> Vec<Call> {
        let mut calls = self.log[mark.0..].to_vec();
        if let Some(arm) = self.arm.as_ref().filter(|a| a.log.len() > mark.1) {
            calls.push(Call::Arm);
            calls.extend_from_slice(&arm.log[mark.1..]);
        }
        calls
    }

    /// The tasks running, here and in the arm, if any.
    pub fn tasks_left(&self) -> Option<String> {
        let arm = self
            .arm
            .as_ref()
            .map_or([0; KEYS as usize], |a| a.tasks_running);
        let running = |t: &[u32]| t.iter().any(|&n| n > 0);
        (running(&self.tasks_running) || running(&arm))
            .then(|| format!("{:?}, in the arm {arm:?}", self.tasks_running))
    }

    /// The seed of the plan.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The next random bits of leaf `(draw, k)`, and the leaf's own bias.
    fn draw(&mut self, draw: Draw, k: u8) -> (u64, u64) {
        let leaf = (draw as u64) << 8 | u64::from(k);
        let n = &mut self.calls[draw as usize][usize::from(k)];
        *n += 1;
        let bias = mix(self.seed ^ mix(leaf << 32 | 0xFFFF_FFFF));
        (mix(self.seed ^ mix(leaf << 32 | u64::from(*n))), bias)
    }

    fn truth(&mut self, draw: Draw, k: u8) -> bool {
        let (r, bias) = self.draw(draw, k);
        r % 100 < 10 + bias % 81
    }

    /// A status of the weights the leaf's bias gives, Skipped rarely and
    /// only if `skips`.
    fn status(&mut self, draw: Draw, k: u8, skips: bool) -> Status {
        let (r, bias) = self.draw(draw, k);
        let skip = u64::from(skips && (bias >> 12) % 3 == 0);
        let w = [1 + bias % 4, 1 + (bias >> 2) % 4, (bias >> 4) % 6, skip];
        let mut x = r % w.iter().sum::<u64>();
        for (status, weight) in [S, F, R, K].into_iter().zip(w) {
            if x < weight {
                return status;
            }
            x -= weight;
        }
        unreachable!("x is below the sum of the weights")
    }

    /// The condition `s.c(K)`.
    pub fn c(&mut self, k: u8) -> bool {
        let b = self.truth(Draw::Cond, k);
        self.log.push(Call::Cond(k, b));
        b
    }

    /// The action `s.a(K)`: any status, Running and Skipped included.
    pub fn a(&mut self, k: u8) -> Status {
        let s = self.status(Draw::Act, k, true);
        self.log.push(Call::Act(k, s));
        s
    }

    /// The unit action `s.u(K)` (Success).
    pub fn u(&mut self, k: u8) {
        self.log.push(Call::Unit(k));
    }

    /// The bool action `s.b(K)`.
    pub fn b(&mut self, k: u8) -> bool {
        let b = self.truth(Draw::Bool, k);
        self.log.push(Call::Bool(k, b));
        b
    }

    /// The guard `s.g(K)`: true `GUARD_PERCENT[K]` times in a hundred.
    pub fn g(&mut self, k: u8) -> bool {
        let (r, _) = self.draw(Draw::Guard, k);
        let b = r % 100 < GUARD_PERCENT[usize::from(k)];
        self.log.push(Call::Guard(k, b));
        b
    }

    /// The hook `s.h(K)`.
    pub fn h(&mut self, k: u8) {
        self.log.push(Call::Hook(k));
    }

    /// The switch selector `s.sel()`: `0..SELECTOR_VALUES`.
    pub fn sel(&mut self) -> u8 {
        let (r, _) = self.draw(Draw::Sel, 0);
        let v = (r % u64::from(SELECTOR_VALUES)) as u8;
        self.log.push(Call::Sel(v));
        v
    }

    /// The next random bits of the plan of `Chaos` nodes.
    pub fn chaos(&mut self) -> u64 {
        self.draw(Draw::Chaos, 0).0
    }

    /// Logs a custom node's event.
    pub fn note(&mut self, event: Custom) {
        self.log.push(Call::Custom(event));
    }
}

const S: Status = Status::Success;
const F: Status = Status::Failure;
const R: Status = Status::Running;
const K: Status = Status::Skipped;

/// The task `Step::new(K)`: each `on_start` and `on_running` returns the
/// next status of its plan (Success, Failure, Running, Skipped rarely) and logs it;
/// `on_halted` logs. It knows whether it runs, and logs a [`Violation`]
/// when the engine starts it while it runs, or continues or halts it while
/// it does not; the script counts the running tasks of each key.
#[derive(Clone, Debug)]
pub struct Step {
    k: u8,
    running: bool,
}

impl Step {
    /// The task of key `k`.
    pub fn new(k: u8) -> Self {
        Step { k, running: false }
    }

    fn after(&mut self, s: &mut Script, status: Status) -> Status {
        let now = status == R;
        let count = &mut s.tasks_running[usize::from(self.k)];
        match (self.running, now) {
            (false, true) => *count += 1,
            (true, false) => *count -= 1,
            _ => {}
        }
        self.running = now;
        status
    }
}

impl Task<Script> for Step {
    fn on_start(&mut self, s: &mut Script) -> Status {
        if self.running {
            s.log
                .push(Call::Violation(Violation::StartWhileRunning(self.k)));
        }
        let status = s.status(Draw::Start, self.k, true);
        s.log.push(Call::Start(self.k, status));
        self.after(s, status)
    }

    fn on_running(&mut self, s: &mut Script) -> Status {
        if !self.running {
            s.log
                .push(Call::Violation(Violation::RunningWhileIdle(self.k)));
        }
        let status = s.status(Draw::Running, self.k, true);
        s.log.push(Call::Running(self.k, status));
        self.after(s, status)
    }

    fn on_halted(&mut self, s: &mut Script) {
        if !self.running {
            s.log
                .push(Call::Violation(Violation::HaltedWhileIdle(self.k)));
        }
        s.log.push(Call::Halted(self.k));
        self.after(s, Status::Failure);
    }
}
