//! The hot-reload demo's guard, its leaves, and the loop that ticks a tree
//! and reloads it when its file changes: shared by the example (which
//! learns of changes from `notify`) and its test (which says so itself).

use bt_dynamic::{DynTree, LoadError, Registry};
use bt_runtime::Status;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

/// A guard walking between waypoints on a battery.
#[derive(Debug, Default)]
pub struct Guard {
    /// The waypoint walked to, 0 to 3.
    pub waypoint: u32,
    /// Ticks into the current leg.
    pub steps: u32,
    /// Percent.
    pub battery: u32,
    /// What the leaves did since the loop last printed.
    pub said: Vec<String>,
}

impl Guard {
    /// A guard at waypoint 0, charged.
    pub fn new() -> Self {
        Guard {
            battery: 100,
            ..Guard::default()
        }
    }

    fn say(&mut self, what: String) {
        self.said.push(what);
    }

    /// Two ticks a leg, 10% of battery each.
    fn walk_to_next(&mut self) -> Status {
        let to = (self.waypoint + 1) % 4;
        self.battery = self.battery.saturating_sub(10);
        self.steps += 1;
        if self.steps < 2 {
            self.say(format!("walking to waypoint {to}"));
            return Status::Running;
        }
        self.steps = 0;
        self.waypoint = to;
        self.say(format!("reached waypoint {to}"));
        Status::Success
    }

    fn recharge(&mut self) -> Status {
        self.battery = (self.battery + 30).min(100);
        self.say(format!("recharging: {}%", self.battery));
        if self.battery < 100 {
            Status::Running
        } else {
            Status::Success
        }
    }
}

/// Every leaf a `.bt` file may use over the guard, by its text.
pub fn registry() -> Registry<Guard> {
    Registry::new()
        .condition("g.battery_low()", |g: &Guard| g.battery <= 30)
        .condition("g.at_home()", |g: &Guard| g.waypoint == 0)
        .action("g.walk_to_next()", Guard::walk_to_next)
        .action("g.recharge()", Guard::recharge)
        .action("g.look_around()", |g: &mut Guard| {
            g.say(format!("looking around waypoint {}", g.waypoint))
        })
        .action("g.wave()", |g: &mut Guard| g.say("waving".into()))
        .action("g.stop()", |g: &mut Guard| {
            g.steps = 0;
            g.say("stopped".into());
        })
}

/// A tree loaded from a file, ticked over the guard, reloaded from the
/// file on request.
pub struct Patrol {
    /// The file the tree comes from.
    pub path: PathBuf,
    /// The tree.
    pub tree: DynTree<Guard>,
    /// Its context.
    pub guard: Guard,
    /// Ticks so far.
    pub ticks: u64,
}

impl Patrol {
    /// Loads `path`; the error is the file's, as `btc check` shows it.
    pub fn load(path: &Path) -> Result<Patrol, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("error: cannot read {}: {e}\n", path.display()))?;
        let tree = DynTree::load(&text, &registry())
            .map_err(|e| e.in_file(path.display().to_string()).to_string())?;
        Ok(Patrol {
            path: path.to_owned(),
            tree,
            guard: Guard::new(),
            ticks: 0,
        })
    }

    /// One tick, and what the leaves said during it.
    pub fn tick(&mut self, out: &mut impl Write) -> io::Result<Status> {
        self.ticks += 1;
        let status = self.tree.tick(&mut self.guard);
        let said = std::mem::take(&mut self.guard.said).join(", ");
        writeln!(out, "tick {:>3}: {status:?}: {said}", self.ticks)?;
        Ok(status)
    }

    /// Reloads the file: on success the old tree's running actions are
    /// halted (what their halts said is printed) and the new tree takes
    /// over; on an error the old tree runs on, untouched.
    pub fn reload(&mut self, out: &mut impl Write) -> io::Result<Result<(), LoadError>> {
        let shown = self.path.display().to_string();
        let text = match std::fs::read_to_string(&self.path) {
            Ok(text) => text,
            // Saved by a rename, say, and not back yet: the next change is.
            Err(e) => {
                writeln!(out, "cannot read {shown}: {e}; the old tree runs on")?;
                return Ok(Ok(()));
            }
        };
        match self.tree.reload(&text, &mut self.guard) {
            Ok(()) => {
                let halts = std::mem::take(&mut self.guard.said);
                if halts.is_empty() {
                    writeln!(out, "reloaded {shown}")?;
                } else {
                    writeln!(out, "reloaded {shown} (halted: {})", halts.join(", "))?;
                }
                Ok(Ok(()))
            }
            Err(e) => {
                let e = e.in_file(shown.clone());
                write!(out, "{shown} did not load; the old tree runs on:\n{e}")?;
                Ok(Err(e))
            }
        }
    }

    /// Ticks every `period` until `ticks` ticks (forever without), reloading
    /// first whenever `changes` says the file changed since the last tick.
    pub fn run(
        &mut self,
        period: Duration,
        ticks: Option<u64>,
        changes: &Receiver<()>,
        out: &mut impl Write,
    ) -> io::Result<()> {
        let mut next = Instant::now();
        while ticks.is_none_or(|n| self.ticks < n) {
            // A save often comes as several events: one reload for them.
            let mut changed = false;
            loop {
                let wait = next.saturating_duration_since(Instant::now());
                match changes.recv_timeout(wait) {
                    Ok(()) => changed = true,
                    Err(RecvTimeoutError::Timeout) => break,
                    // Nobody watches any more: tick on.
                    Err(RecvTimeoutError::Disconnected) => {
                        std::thread::sleep(wait);
                        break;
                    }
                }
            }
            if changed {
                let _ = self.reload(out)?;
            }
            self.tick(out)?;
            next += period;
        }
        Ok(())
    }
}
