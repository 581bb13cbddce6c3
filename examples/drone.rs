//! A disaster-survey drone, the seed's case ③: it patrols a corridor of
//! cells, surveys each unknown one in detail (twice as fast with a partner
//! drone nearby), gives up on a survey that outlasts its `timeout`, and
//! retreats to the safe zone when danger appears, halting whatever survey
//! was under way.
//!
//! Time is simulated: the drone's context holds a `bt::ManualClock` that the
//! simulation advances by `TICK` after every tick, so the run is exactly
//! reproducible. `cargo run --example drone` prints the mission's timeline;
//! `tests/drone.rs` flies the same simulation and checks each claim.

use bt::{Clock, ManualClock, Observer, Status, Task, bt};
use std::time::Duration;

/// Simulated time between two ticks.
pub(crate) const TICK: Duration = Duration::from_millis(500);
/// Work units of a detailed survey: one per tick alone, two with a partner,
/// so alone it needs 4 s, more than the 3 s timeout, and with a partner 2 s.
pub(crate) const SURVEY_WORK: u32 = 8;
/// The cell of the safe zone; the corridor runs east from it.
const SAFE_ZONE: usize = 0;

/// What the drone knows about a cell of its map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Cell {
    Known,
    Unknown,
    Surveyed,
    /// A survey timed out here: left for a later pass, not retried now.
    Flagged,
}

/// What happened, for the timeline and the tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Event {
    SurveyStarted {
        partner: bool,
    },
    Surveyed {
        partner: bool,
    },
    /// The survey task's `on_halted` ran, after `work` units.
    SurveyHalted {
        work: u32,
    },
    /// The timeout's `on_failure` hook ran.
    TimedOut,
    Retreating,
    Safe,
}

/// One line of the timeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Entry {
    pub(crate) at: Duration,
    pub(crate) cell: usize,
    pub(crate) event: Event,
}

/// The drone: position, map, sensors (set by the simulation before each
/// tick) and its log.
pub(crate) struct Drone {
    clock: ManualClock,
    pub(crate) pos: usize,
    pub(crate) map: [Cell; 12],
    pub(crate) danger: bool,
    pub(crate) drone_nearby: bool,
    pub(crate) log: Vec<Entry>,
}

impl Clock for Drone {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

impl Drone {
    fn note(&mut self, event: Event) {
        let (at, cell) = (self.now(), self.pos);
        self.log.push(Entry { at, cell, event });
    }

    fn patrol(&mut self) {
        self.pos = (self.pos + 1).min(self.map.len() - 1);
    }

    /// The timeout gave up: flag the cell so the patrol moves on.
    fn give_up(&mut self) {
        self.map[self.pos] = Cell::Flagged;
        self.note(Event::TimedOut);
    }
}

/// A detailed survey of the drone's cell, a task so that a halt (timeout
/// or danger) reaches it through `on_halted` with the work done so far.
pub(crate) struct Survey {
    partner: bool,
    work: u32,
}

impl Survey {
    const fn new(partner: bool) -> Self {
        Survey { partner, work: 0 }
    }
}

impl Task<Drone> for Survey {
    fn on_start(&mut self, d: &mut Drone) -> Status {
        self.work = 0;
        d.note(Event::SurveyStarted {
            partner: self.partner,
        });
        self.on_running(d)
    }

    fn on_running(&mut self, d: &mut Drone) -> Status {
        self.work += if self.partner { 2 } else { 1 };
        if self.work < SURVEY_WORK {
            return Status::Running;
        }
        d.map[d.pos] = Cell::Surveyed;
        d.note(Event::Surveyed {
            partner: self.partner,
        });
        Status::Success
    }

    fn on_halted(&mut self, d: &mut Drone) {
        d.note(Event::SurveyHalted { work: self.work });
    }
}

/// Flies back to the safe zone, two cells a tick; once started it does not
/// stop for a clear sky, since danger that was seen may come back.
pub(crate) struct Retreat;

impl Task<Drone> for Retreat {
    fn on_start(&mut self, d: &mut Drone) -> Status {
        d.note(Event::Retreating);
        self.on_running(d)
    }

    fn on_running(&mut self, d: &mut Drone) -> Status {
        d.pos = d.pos.saturating_sub(2);
        if d.pos > SAFE_ZONE {
            return Status::Running;
        }
        d.note(Event::Safe);
        Status::Success
    }
}

bt! {
    /// Survey unknown cells, retreat on danger, patrol otherwise.
    pub(crate) tree Mission(d: Drone) {
        fallback {
            "survey": sequence {
                condition(d.map[d.pos] == Cell::Unknown)
                // Success at one success (the survey finished), failure at
                // one failure (danger or the timeout); either halts the other
                // child. The watcher must stay running while the sky is
                // clear: a bare `inverter { condition(..) }` would succeed on
                // the first tick, ending the parallel at once with
                // `success = 1`, or, with `success = -1`, completing and never
                // being ticked again, so danger would go unseen (PAR-2). It
                // comes first so that on the tick danger appears the survey
                // is halted without being ticked once more.
                parallel(success = 1, failure = 1) {
                    "danger watch": keep_running_until_failure {
                        inverter { condition(d.danger) }
                    }
                    #[on_failure(d.give_up())]
                    timeout(3s) {
                        fallback {
                            "with partner": sequence {
                                condition(d.drone_nearby)
                                task(Survey::new(true))
                            }
                            "alone": task(Survey::new(false))
                        }
                    }
                }
            }
            "retreat": sequence {
                condition(d.danger)
                task(Retreat)
            }
            "patrol": action(d.patrol())
        }
    }
}

/// The world around the drone: a partner hovering over a cell, and a fire
/// that flares up at a cell at a given time. Each is sensed one cell away.
pub(crate) struct Scenario {
    pub(crate) partner: Option<usize>,
    pub(crate) fire: Option<(usize, Duration)>,
}

/// The mission in `main`: unknown cells at 3, 6 and 9, the partner over
/// cell 4, a fire at cell 10 from 11 s.
pub(crate) const MISSION: Scenario = Scenario {
    partner: Some(4),
    fire: Some((10, Duration::from_secs(11))),
};

/// Flies `scenario` until the drone is safe or 20 s have passed, reporting
/// every tick to `observer`, and returns the drone with its log.
pub(crate) fn fly(scenario: &Scenario, observer: &mut impl Observer) -> Drone {
    let mut map = [Cell::Known; 12];
    for cell in [3, 6, 9] {
        map[cell] = Cell::Unknown;
    }
    let mut d = Drone {
        clock: ManualClock::new(),
        pos: SAFE_ZONE,
        map,
        danger: false,
        drone_nearby: false,
        log: Vec::new(),
    };
    let mut tree = Mission::new();
    while d.now() <= Duration::from_secs(20) {
        d.drone_nearby = scenario.partner.is_some_and(|p| p.abs_diff(d.pos) <= 1);
        d.danger = scenario
            .fire
            .is_some_and(|(cell, from)| d.now() >= from && cell.abs_diff(d.pos) <= 1);
        tree.tick_with(&mut d, observer);
        if d.log.last().is_some_and(|e| e.event == Event::Safe) {
            break;
        }
        d.clock.advance(TICK);
    }
    tree.halt(&mut d);
    d
}

#[allow(dead_code)] // `tests/drone.rs` includes this file without using `main`.
fn main() {
    println!("unknown cells 3, 6, 9; partner drone over cell 4; fire at cell 10 from 11 s");
    println!("  time  cell  event");
    let d = fly(&MISSION, &mut bt::NoObserver);
    for Entry { at, cell, event } in d.log {
        let what = match event {
            Event::SurveyStarted { partner: true } => {
                "unknown area: survey with the partner".into()
            }
            Event::SurveyStarted { partner: false } => "unknown area: survey alone".into(),
            Event::Surveyed { partner: true } => "surveyed with the partner".into(),
            Event::Surveyed { partner: false } => "surveyed alone".into(),
            Event::SurveyHalted { work } => format!("survey halted at {work}/{SURVEY_WORK}"),
            Event::TimedOut => "timed out after 3 s: flagged for a later pass".into(),
            Event::Retreating => "danger: retreating to the safe zone".into(),
            Event::Safe => "safe".into(),
        };
        println!("{:>5.1}s  {cell:>4}  {what}", at.as_secs_f64());
    }
    println!();
    print!("{}", bt::render::text(Mission::NODES));
    println!("state: {} bytes", size_of::<Mission>());
}
