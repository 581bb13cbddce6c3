//! The drone of `examples/drone.rs` does what its timeline claims: it
//! surveys with a nearby partner in time, a survey alone outlasts the
//! timeout, which halts it at the deadline, and danger makes the parallel
//! halt the survey so that the drone retreats to the safe zone.

#[path = "../examples/drone.rs"]
mod drone;

use bt::{NoObserver, Stats};
use drone::{Cell, Entry, Event, MISSION, Mission, SURVEY_WORK, Scenario, TICK, fly};
use std::time::Duration;

fn secs(s: f64) -> Duration {
    Duration::from_secs_f64(s)
}

/// The log's entries for `cell`, as (seconds, event).
fn at_cell(log: &[Entry], cell: usize) -> Vec<(f64, Event)> {
    log.iter()
        .filter(|e| e.cell == cell)
        .map(|e| (e.at.as_secs_f64(), e.event))
        .collect()
}

fn node(label: &str) -> usize {
    Mission::NODES
        .iter()
        .position(|n| n.label == label)
        .unwrap_or_else(|| panic!("no node labelled {label}"))
}

#[test]
fn surveys_with_a_nearby_drone_in_time() {
    let d = fly(&MISSION, &mut NoObserver);
    assert_eq!(
        at_cell(&d.log, 3),
        [
            (1.5, Event::SurveyStarted { partner: true }),
            (3.0, Event::Surveyed { partner: true }),
        ]
    );
    assert_eq!(d.map[3], Cell::Surveyed);

    // The same cell without the partner: alone, the survey needs more than
    // the timeout allows.
    let alone = fly(
        &Scenario {
            partner: None,
            fire: MISSION.fire,
        },
        &mut NoObserver,
    );
    assert_eq!(
        at_cell(&alone.log, 3),
        [
            (1.5, Event::SurveyStarted { partner: false }),
            (4.5, Event::SurveyHalted { work: 6 }),
            (4.5, Event::TimedOut),
        ]
    );
    assert_eq!(alone.map[3], Cell::Flagged);
}

#[test]
fn the_timeout_halts_the_survey_at_its_deadline() {
    let d = fly(&MISSION, &mut NoObserver);
    let cell6 = at_cell(&d.log, 6);
    assert_eq!(
        cell6,
        [
            (5.0, Event::SurveyStarted { partner: false }),
            // 3 s after the start, on the first tick at the deadline: six
            // ticks of work (5.0 s to 7.5 s), then `on_halted`, then the
            // timeout's `on_failure`, in the same tick.
            (8.0, Event::SurveyHalted { work: 6 }),
            (8.0, Event::TimedOut),
        ]
    );
    let started = d.log.iter().find(|e| e.cell == 6).map(|e| e.at);
    let halted = d
        .log
        .iter()
        .find(|e| matches!(e.event, Event::SurveyHalted { .. }));
    assert_eq!(
        halted.map(|e| e.at - started.unwrap()),
        Some(Duration::from_secs(3))
    );
    assert!(matches!(halted.unwrap().event, Event::SurveyHalted { work } if work < SURVEY_WORK));
    assert_eq!(d.map[6], Cell::Flagged);
    // The drone moved on in the tick it gave up.
    assert!(d.log.iter().any(|e| e.cell == 9 && e.at == secs(9.5)));
}

#[test]
fn danger_halts_the_survey_and_the_drone_retreats() {
    let mut stats = Stats::<{ Mission::NODE_COUNT }>::new();
    let d = fly(&MISSION, &mut stats);
    assert_eq!(
        at_cell(&d.log, 9),
        [
            (9.5, Event::SurveyStarted { partner: false }),
            // The fire is sensed at 11.0 s: the watcher fails first, so the
            // survey is halted without one more tick of work (three ticks:
            // 9.5, 10.0, 10.5) and long before its 12.5 s deadline: no
            // `TimedOut`.
            (11.0, Event::SurveyHalted { work: 3 }),
            (11.0, Event::Retreating),
        ]
    );
    assert_eq!(d.map[9], Cell::Unknown, "not surveyed, not flagged");
    // Two cells a tick from cell 9: 7, 5, 3, 1, 0.
    assert_eq!(
        d.log.last(),
        Some(&Entry {
            at: secs(13.0),
            cell: 0,
            event: Event::Safe
        })
    );

    // The tree's view: the parallel finished once with success (cell 3) and
    // twice with failure (the timeout at cell 6, the danger at cell 9); the
    // watcher failed once; the task surveying alone was halted both times.
    let parallel = stats.node(node("parallel(success = 1, failure = 1)"));
    assert_eq!((parallel.successes, parallel.failures), (1, 2));
    assert_eq!(stats.node(node("danger watch")).failures, 1);
    assert_eq!(stats.node(node("alone")).halts, 2);
    assert_eq!(stats.node(node("Survey::new(true)")).halts, 0);
    assert_eq!(stats.node(node("Retreat")).successes, 1);
}

#[test]
fn without_danger_the_drone_never_retreats() {
    let d = fly(
        &Scenario {
            partner: MISSION.partner,
            fire: None,
        },
        &mut NoObserver,
    );
    assert!(!d.log.iter().any(|e| e.event == Event::Retreating));
    // Cell 9 is surveyed alone and times out 3 s after it started.
    assert_eq!(
        at_cell(&d.log, 9),
        [
            (9.5, Event::SurveyStarted { partner: false }),
            (12.5, Event::SurveyHalted { work: 6 }),
            (12.5, Event::TimedOut),
        ]
    );
    assert_eq!(d.pos, d.map.len() - 1, "patrolled to the end");
}

#[test]
fn danger_while_patrolling_sends_the_drone_back_at_once() {
    // A fire at cell 8, sensed from cell 7, where the drone arrives at 8.0 s
    // after giving up on cell 6.
    let d = fly(
        &Scenario {
            partner: MISSION.partner,
            fire: Some((8, secs(7.5))),
        },
        &mut NoObserver,
    );
    let retreat = d.log.iter().find(|e| e.event == Event::Retreating);
    assert_eq!(
        retreat,
        Some(&Entry {
            at: secs(8.0) + TICK,
            cell: 7,
            event: Event::Retreating
        })
    );
    assert_eq!(d.log.last().map(|e| e.event), Some(Event::Safe));
}
