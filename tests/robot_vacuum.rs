//! The robot vacuum of `examples/robot_vacuum.rs` does what the example
//! claims: it gets home before its battery dies, vacuums every dirty cell,
//! completes its map, and a battery drop halts the route in progress (its
//! `on_halted` runs once, the motors stop) before the robot heads home.

#[path = "../examples/robot_vacuum.rs"]
mod robot_vacuum;

use bt::{Both, Stats, Status};
use robot_vacuum::{CHARGER, Event, FLAT, FULL, Goal, H, LOW, Robot, Vacuum, W};

const NODES: usize = Robot::NODE_COUNT;

fn node(label: &str) -> usize {
    let mut ids = Robot::NODES.iter().filter(|n| n.label == label);
    let id = ids.next().expect("a node with this label").id;
    assert!(ids.next().is_none(), "one node labelled {label}");
    id
}

fn cells() -> impl Iterator<Item = (usize, usize)> {
    (0..H).flat_map(|y| (0..W).map(move |x| (x, y)))
}

/// A long run: far past the end of the job, ticked as the example does.
fn run(ticks: u32, mut each: impl FnMut(&Vacuum, &[(u32, Event)])) -> Vacuum {
    let mut v = Vacuum::new();
    let mut robot = Robot::new();
    for _ in 0..ticks {
        let seen = v.log.len();
        v.tick += 1;
        robot.tick(&mut v);
        each(&v, &v.log[seen..]);
    }
    v
}

#[test]
fn the_robot_reaches_the_charger_before_its_battery_dies() {
    let mut below_low_since = None;
    let v = run(3000, |v, _| {
        assert!(v.battery > 0, "battery empty at tick {}", v.tick);
        assert!(v.battery <= FULL);
        if v.at == CHARGER {
            below_low_since = None;
        } else if v.battery < LOW {
            let since = *below_low_since.get_or_insert(v.tick);
            // One tick to plan the route home, then one cell a tick.
            assert!(
                v.tick - since <= LOW,
                "not home {} ticks after the battery got low",
                v.tick - since
            );
        }
    });
    assert!(v.log.iter().any(|(_, e)| *e == Event::Charged));
    assert!(v.parked);
    assert_eq!(v.at, CHARGER);
    assert!(
        v.battery >= LOW,
        "parked with a battery that needs no charge"
    );
}

#[test]
fn the_robot_gets_home_from_anywhere_with_a_low_battery() {
    for (x, y) in cells().filter(|&(x, y)| FLAT[y].as_bytes()[x] != b'#') {
        let mut v = Vacuum::new();
        v.known = [[true; W]; H];
        v.at = (x, y);
        v.battery = LOW - 1;
        let mut robot = Robot::new();
        // One tick to plan the route, then one a cell: 16 cells at most.
        for _ in 0..LOW {
            if v.at == CHARGER {
                break;
            }
            robot.tick(&mut v);
            assert!(v.battery > 0, "battery empty on the way from ({x}, {y})");
        }
        assert_eq!(v.at, CHARGER, "home from ({x}, {y})");
    }
}

#[test]
fn every_dirty_cell_is_vacuumed_once() {
    let v = run(1000, |_, _| {});
    let mut dirty: Vec<_> = cells()
        .filter(|&(x, y)| FLAT[y].as_bytes()[x].is_ascii_digit())
        .collect();
    let mut vacuumed: Vec<_> = v
        .log
        .iter()
        .filter_map(|&(_, e)| match e {
            Event::Vacuumed(cell) => Some(cell),
            _ => None,
        })
        .collect();
    dirty.sort();
    vacuumed.sort();
    assert!(!dirty.is_empty());
    assert_eq!(vacuumed, dirty);
    assert!(v.flat.iter().flatten().all(|c| !c.is_ascii_digit()));
}

#[test]
fn the_map_gets_completed_before_the_robot_parks() {
    let mut parked_at = None;
    let v = run(1000, |v, _| {
        if v.parked && parked_at.is_none() {
            parked_at = Some(v.tick);
        }
    });
    assert!(v.map_complete());
    let completed: Vec<_> = v
        .log
        .iter()
        .filter(|(_, e)| *e == Event::MapComplete)
        .collect();
    assert_eq!(completed.len(), 1);
    assert!(completed[0].0 < parked_at.expect("parked"));
}

#[test]
fn a_battery_drop_halts_the_route_in_progress() {
    let mut v = Vacuum::new();
    let mut robot = Robot::new();
    let mut observers = Both(Robot::recorder(), Stats::<NODES>::new());
    let routes = [
        (node("to frontier"), Goal::Frontier),
        (node("to dirt"), Goal::Dirt),
    ];
    let (mut halts_for_battery, mut mid_move) = (0, 0);
    let mut halted = 0;
    for _ in 0..1000 {
        let (seen, battery, at, motors) = (v.log.len(), v.battery, v.at, v.motors);
        let was_running = routes.map(|(id, _)| observers.0.status(id) == Some(Status::Running));
        v.tick += 1;
        robot.tick_with(&mut v, &mut observers);
        let events = &v.log[seen..];
        for ((id, goal), was_running) in routes.into_iter().zip(was_running) {
            if was_running && battery < LOW {
                // The route was in progress when the battery got low.
                let t = v.tick;
                assert_eq!(
                    observers.0.status(id),
                    None,
                    "tick {t}: the route is halted"
                );
                let halts = events.iter().filter(|&&(_, e)| e == Event::Halted(goal));
                assert_eq!(halts.count(), 1, "tick {t}: on_halted ran once");
                assert!(!v.motors, "tick {t}: the motors stopped");
                assert_eq!(v.at, at, "tick {t}: the halted route moved no further");
                let home = events
                    .iter()
                    .any(|(_, e)| matches!(e, Event::Route(Goal::Charger, _)));
                assert!(home, "tick {t}: a route home replaced it");
                halts_for_battery += 1;
                mid_move += u32::from(motors);
            }
        }
        let away = |e: &Event| matches!(e, Event::Halted(Goal::Frontier | Goal::Dirt));
        halted += events.iter().filter(|(_, e)| away(e)).count() as u32;
    }
    assert!(
        halts_for_battery >= 1,
        "the run has a battery drop mid-route"
    );
    assert!(mid_move >= 1, "with the motors running when it came");
    // `on_halted` ran exactly once for every halt the tree made.
    let tree_halts: u32 = routes
        .iter()
        .map(|&(id, _)| observers.1.node(id).halts)
        .sum();
    assert_eq!(halted, tree_halts);
}
