//! A robot vacuum in a small flat: vacuum when dirt is detected, return to
//! the charger when the battery is low, explore while the map is incomplete.
//! `cargo run --example robot_vacuum` prints each event, and the map as the
//! robot knows it every 30 ticks and at the key events.
//!
//! Navigation is a `bt::Task`: it plans a route when it starts and moves one
//! cell per tick. When the battery drops mid-route, the reactive fallback
//! halts it (the motors stop, the route is forgotten) and the robot heads
//! home. `tests/robot_vacuum.rs` runs the robot and checks it.

use bt::{Status, Task, bt};
use std::collections::VecDeque;

pub(crate) const W: usize = 12;
pub(crate) const H: usize = 6;
/// `#` walls, digits dirt (the ticks it takes to vacuum), `C` the charger.
pub(crate) const FLAT: [&str; H] = [
    "C....#..2...",
    "..1..#......",
    "..........#.",
    ".###....3.#.",
    "......#.....",
    ".2....#...1.",
];
pub(crate) const CHARGER: Cell = (0, 0);
pub(crate) const FULL: u32 = 60;
/// Below this the robot turns back. The longest way home in `FLAT` is 16
/// cells; the margin covers the tick spent planning and the detours of a
/// route through a map that is not complete yet.
pub(crate) const LOW: u32 = 22;

/// `(x, y)`.
pub(crate) type Cell = (usize, usize);

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Goal {
    Charger,
    Dirt,
    Frontier,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Event {
    Route(Goal, usize),
    Halted(Goal),
    Vacuumed(Cell),
    Charged,
    MapComplete,
}

/// The robot and the flat: the context its tree runs on.
pub(crate) struct Vacuum {
    pub(crate) tick: u32,
    pub(crate) at: Cell,
    pub(crate) battery: u32,
    pub(crate) motors: bool,
    pub(crate) parked: bool,
    charging: bool,
    /// `FLAT`, with each digit counting down as it is vacuumed.
    pub(crate) flat: [[u8; W]; H],
    pub(crate) known: [[bool; W]; H],
    pub(crate) log: Vec<(u32, Event)>,
}

impl Vacuum {
    pub(crate) fn new() -> Self {
        let mut v = Vacuum {
            tick: 0,
            at: CHARGER,
            battery: FULL,
            motors: false,
            parked: false,
            charging: false,
            flat: FLAT.map(|row| row.as_bytes().try_into().expect("W cells a row")),
            known: [[false; W]; H],
            log: Vec::new(),
        };
        v.sense();
        v
    }

    fn note(&mut self, event: Event) {
        self.log.push((self.tick, event));
    }

    /// The cell and its 8 neighbours, inside the flat.
    fn around((x, y): Cell) -> impl Iterator<Item = Cell> {
        let ys = move || y.saturating_sub(1)..=(y + 1).min(H - 1);
        (x.saturating_sub(1)..=(x + 1).min(W - 1)).flat_map(move |x| ys().map(move |y| (x, y)))
    }

    /// The bumper and dirt sensors reach the cells around the robot.
    fn sense(&mut self) {
        let was_complete = self.map_complete();
        for (x, y) in Self::around(self.at) {
            self.known[y][x] = true;
        }
        if !was_complete && self.map_complete() {
            self.note(Event::MapComplete);
        }
    }

    pub(crate) fn map_complete(&self) -> bool {
        self.known.iter().flatten().all(|&k| k)
    }

    pub(crate) fn dirty(&self, (x, y): Cell) -> bool {
        self.flat[y][x].is_ascii_digit()
    }

    fn dirt_known(&self) -> bool {
        (0..H).any(|y| (0..W).any(|x| self.known[y][x] && self.dirty((x, y))))
    }

    fn vacuum(&mut self) -> Status {
        let (x, y) = self.at;
        self.battery -= 1;
        self.flat[y][x] -= 1;
        if self.flat[y][x] > b'0' {
            return Status::Running;
        }
        self.flat[y][x] = b'.';
        self.note(Event::Vacuumed(self.at));
        Status::Success
    }

    fn charge(&mut self) -> Status {
        self.battery = (self.battery + 5).min(FULL);
        self.charging = self.battery < FULL;
        if self.charging {
            return Status::Running;
        }
        self.note(Event::Charged);
        Status::Success
    }

    /// Breadth-first over the cells known to be free, to the nearest one
    /// that meets `goal`; the route comes last cell first, to be popped.
    fn route(&self, goal: Goal) -> Option<Vec<Cell>> {
        let meets = |c: Cell| match goal {
            Goal::Charger => c == CHARGER,
            Goal::Dirt => self.dirty(c),
            Goal::Frontier => Self::around(c).any(|(x, y)| !self.known[y][x]),
        };
        let mut from = [[None; W]; H];
        let mut queue = VecDeque::from([self.at]);
        while let Some((x, y)) = queue.pop_front() {
            if meets((x, y)) {
                let (mut c, mut route) = ((x, y), vec![]);
                while c != self.at {
                    route.push(c);
                    c = from[c.1][c.0]?;
                }
                return Some(route);
            }
            let next = [
                (x.wrapping_sub(1), y),
                (x + 1, y),
                (x, y.wrapping_sub(1)),
                (x, y + 1),
            ];
            for (nx, ny) in next {
                let free = nx < W && ny < H && self.known[ny][nx] && self.flat[ny][nx] != b'#';
                if free && from[ny][nx].is_none() && (nx, ny) != self.at {
                    from[ny][nx] = Some((x, y));
                    queue.push_back((nx, ny));
                }
            }
        }
        None
    }

    /// The flat as the robot knows it, blank where unexplored, under a
    /// status line.
    fn render(&self) -> String {
        let known = self.known.iter().flatten().filter(|&&k| k).count();
        let (tick, battery) = (self.tick, self.battery);
        let edge = format!("\n   +{}+", "-".repeat(W));
        let mut s = format!(
            "tick {tick:>3}  battery {battery:>2}  map {known}/{}",
            W * H
        ) + &edge;
        for y in 0..H {
            s += "\n   |";
            for x in 0..W {
                s.push(match (x, y) {
                    c if c == self.at => 'R',
                    _ if self.known[y][x] => char::from(self.flat[y][x]),
                    _ => ' ',
                });
            }
            s += "|";
        }
        s + &edge
    }
}

/// Drives the robot to the nearest cell that meets its goal.
pub(crate) struct Navigate {
    goal: Goal,
    route: Vec<Cell>,
}

impl Navigate {
    pub(crate) const fn new(goal: Goal) -> Self {
        Navigate {
            goal,
            route: Vec::new(),
        }
    }
}

impl Task<Vacuum> for Navigate {
    fn on_start(&mut self, v: &mut Vacuum) -> Status {
        match v.route(self.goal) {
            None => Status::Failure,
            Some(route) if route.is_empty() => Status::Success,
            Some(route) => {
                v.note(Event::Route(self.goal, route.len()));
                self.route = route;
                Status::Running
            }
        }
    }

    /// The motors are switched here, not in `on_start`: a reactive fallback
    /// ticks the branch that preempts before it halts the one preempted
    /// (semantics RFB-1), so the old route's `on_halted` runs after the new
    /// route's `on_start`, and would stop motors the new route had started.
    fn on_running(&mut self, v: &mut Vacuum) -> Status {
        let Some(next) = self.route.pop() else {
            return Status::Failure;
        };
        v.at = next;
        v.battery -= 1;
        v.sense();
        v.motors = !self.route.is_empty();
        if v.motors {
            Status::Running
        } else {
            Status::Success
        }
    }

    fn on_halted(&mut self, v: &mut Vacuum) {
        v.motors = false;
        self.route.clear();
        v.note(Event::Halted(self.goal));
    }
}

bt! {
    /// Home to the charger, unless already there.
    pub(crate) tree GoHome(v: Vacuum) {
        #[success_if(v.at == CHARGER)]
        "to charger": task(Navigate::new(Goal::Charger))
    }

    /// The robot's priorities, highest first, re-checked on every tick: a
    /// low battery preempts everything, dirt preempts exploring.
    pub(crate) tree Robot(v: Vacuum) {
        reactive_fallback {
            // Charging runs while `GoHome` is checked again on every tick: if
            // the robot is moved off the charger, `GoHome` runs again and
            // halts `charge`, which is what a reactive sequence is for.
            #[allow(reactive_running)]
            "recharge": reactive_sequence {
                condition(v.battery < LOW || v.charging)
                subtree(GoHome)
                "charge": action(v.charge())
            }
            "vacuum": sequence {
                condition(v.dirty(v.at))
                action(v.vacuum())
            }
            "clean known dirt": sequence {
                condition(v.dirt_known())
                "to dirt": task(Navigate::new(Goal::Dirt))
            }
            "explore": sequence {
                condition(!v.map_complete())
                "to frontier": task(Navigate::new(Goal::Frontier))
            }
            "park": sequence {
                subtree(GoHome)
                "stay docked": action(v.parked = true)
            }
        }
    }
}

#[allow(dead_code)] // tests/robot_vacuum.rs runs the robot, not `main`
fn main() {
    println!("{}", bt::render::text(Robot::NODES));
    let mut v = Vacuum::new();
    let mut robot = Robot::new();
    println!("{}", v.render());
    while v.tick < 1000 {
        let seen = v.log.len();
        v.tick += 1;
        robot.tick(&mut v);
        let mut show = v.tick.is_multiple_of(30) || v.parked;
        for &(tick, event) in &v.log[seen..] {
            let what = match event {
                // Exploring goes mostly one cell at a time: the maps show it.
                Event::Route(Goal::Frontier, _) => continue,
                Event::Route(goal, cells) => format!("route to {goal:?}: {cells} cells"),
                Event::Halted(goal) => format!("  route to {goal:?} halted, motors off"),
                Event::Vacuumed((x, y)) => format!("vacuumed ({x}, {y})"),
                Event::Charged => "charged".to_string(),
                Event::MapComplete => "map complete".to_string(),
            };
            println!("tick {tick:>3}  battery {:>2}  {what}", v.battery);
            show |= !matches!(event, Event::Route(..) | Event::Vacuumed(_));
        }
        if show {
            println!("{}", v.render());
        }
        if v.parked {
            println!("tick {:>3}  parked: the flat is clean", v.tick);
            break;
        }
    }
}
