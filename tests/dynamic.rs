//! `Name::registry()`: a compiled tree's own leaves, by their text, so its
//! `.bt` file (or an edited one) runs on `bt::dynamic::DynTree` over them,
//! with the compiled tree's semantics.

use bt::dynamic::DynTree;
use bt::{ManualClock, Status, Task, bt_file};
use core::time::Duration;

/// What the rover does at a site.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Takes a photo.
    Photo,
    /// Drills a sample.
    Sample,
}

/// The rover: what its leaves read and a log of what they did.
pub struct Probe {
    battery: u32,
    done: bool,
    mode: Mode,
    clock: ManualClock,
    log: Vec<String>,
    /// What `upload` and `drill` return next.
    upload: Status,
    drill: Vec<bool>,
}

impl Probe {
    fn new(mode: Mode) -> Self {
        Probe {
            battery: 100,
            done: false,
            mode,
            clock: ManualClock::default(),
            log: Vec::new(),
            upload: Status::Success,
            drill: Vec::new(),
        }
    }
    fn log(&mut self, what: &str) {
        self.log.push(what.to_owned());
    }
    fn charge(&mut self) -> Status {
        self.log("charge");
        self.battery += 10;
        Status::Running
    }
    fn photo(&mut self) {
        self.log("photo");
    }
    fn upload(&mut self) -> Status {
        self.log("upload");
        self.upload
    }
    fn drill(&mut self) -> bool {
        self.log("drill");
        self.drill.pop().unwrap_or(true)
    }
}

impl bt::Clock for Probe {
    fn now(&self) -> Duration {
        self.clock.now()
    }
}

/// Drives to a site in `ticks` ticks.
pub struct Drive {
    left: u32,
}

impl Drive {
    fn to(ticks: u32) -> Self {
        Drive { left: ticks }
    }
}

impl Task<Probe> for Drive {
    fn on_start(&mut self, r: &mut Probe) -> Status {
        r.log("drive start");
        self.on_running(r)
    }
    fn on_running(&mut self, r: &mut Probe) -> Status {
        r.log("drive");
        self.left = self.left.saturating_sub(1);
        if self.left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }
    fn on_halted(&mut self, r: &mut Probe) {
        r.log("drive halted");
    }
}

bt_file!("tests/trees/rover.bt");
const ROVER: &str = include_str!("trees/rover.bt");

/// Ticks both engines over equal probes, `steps` times, changing the probes
/// with `between` before each tick; asserts equal statuses and logs.
fn in_step(mode: Mode, steps: usize, between: impl Fn(usize, &mut Probe)) -> Vec<String> {
    let mut compiled = Rover::new();
    let mut dynamic = DynTree::load(ROVER, &Rover::registry()).unwrap_or_else(|e| panic!("{e}"));
    let (mut a, mut b) = (Probe::new(mode), Probe::new(mode));
    for i in 0..steps {
        between(i, &mut a);
        between(i, &mut b);
        let (x, y) = (compiled.tick(&mut a), dynamic.tick(&mut b));
        assert_eq!(x, y, "tick {i}");
        assert_eq!(a.log, b.log, "tick {i}");
    }
    compiled.halt(&mut a);
    dynamic.halt(&mut b);
    assert_eq!(a.log, b.log, "halt");
    a.log
}

#[test]
fn the_registry_runs_the_same_text_as_the_compiled_tree() {
    let log = in_step(Mode::Photo, 6, |i, r| {
        r.clock.advance_ms(100);
        // The battery drops on tick 4: charging preempts the survey (RFB-1).
        if i == 4 {
            r.battery = 10;
        }
    });
    assert!(log.contains(&"photo".to_owned()), "{log:?}");
    assert!(log.contains(&"charge halted".to_owned()), "{log:?}");
}

#[test]
fn subtrees_switches_and_guards_come_with_the_registry() {
    let log = in_step(Mode::Sample, 5, |i, r| {
        r.clock.advance_ms(200);
        r.drill = vec![true, false];
        r.done = i >= 3;
        r.upload = if i == 2 {
            Status::Running
        } else {
            Status::Success
        };
    });
    assert!(log.contains(&"sampled".to_owned()), "{log:?}");
}

#[test]
fn an_edited_text_runs_over_the_same_leaves() {
    // The survey reordered, the charge branch gone: loaded, not rebuilt.
    let edited = "tree Rover(r: Probe) {
        sequence {
            switch (r.mode) { Mode::Photo => action(r.photo()) _ => subtree(Sample) }
            task(Drive::to(3))
        }
    }
    tree Sample(r: Probe) { action(r.drill()) }";
    let mut tree = DynTree::load(edited, &Rover::registry()).unwrap_or_else(|e| panic!("{e}"));
    let mut r = Probe::new(Mode::Photo);
    assert_eq!(tree.tick(&mut r), Status::Running);
    assert_eq!(r.log, ["photo", "drive start", "drive"]);
    assert_eq!(tree.tick(&mut r), Status::Running);
    assert_eq!(tree.tick(&mut r), Status::Success);
    assert_eq!(r.log[3..], ["drive", "drive"]);
}

#[test]
fn a_leaf_the_program_was_not_built_with_is_a_load_error() {
    let text = "tree Rover(r: Probe) { action(r.self_destruct()) }";
    let Err(e) = DynTree::load(text, &Rover::registry()) else {
        panic!("a tree with an unknown leaf loaded");
    };
    assert!(e.to_string().contains("r.self_destruct()"), "{e}");
}
