//! The shared scenarios (the seed, the enemy AI, the robot vacuum) written
//! with the BT crates users pick today, as a user of each crate would write
//! them: the tree built once, then ticked once per decision, with whatever
//! per-decision work the crate requires.
//!
//! - [`bonsai`]: `bonsai-bt` 0.14.0, a `Behavior` enum of `Select` /
//!   `Sequence` / `Action` nodes, the agent lent to the tick's closure, and a
//!   `reset_bt` after every finished tick. The vacuum's reactive fallback is
//!   a memoryless `Select` (`.memory(false)`); bonsai has no halt, so the
//!   preempted navigation is cancelled by the caller (see
//!   [`bonsai::VacuumBonsai`]).
//! - [`btrs`]: `behaviortree-rs` 0.2.5-alpha3 (a port of BehaviorTree.CPP),
//!   nodes registered in a `Factory`, the tree parsed once from XML, the
//!   agent's inputs written to the blackboard before every tick and the
//!   decision read back from it; ticks run on the `futures` executor. The
//!   vacuum uses the crate's `ReactiveFallback` and a `StatefulActionNode`
//!   whose `halt` cancels the route.

pub mod bonsai;
pub mod btrs;

#[cfg(test)]
pub(crate) mod check {
    //! What both peers' tests check: the same decisions as `seed::if_then`,
    //! `game::if_then` and `vacuum::state_machine`.

    use crate::scenarios::seed::{self, Agent, Decision};
    use crate::scenarios::{game, vacuum};

    /// How many of `seed::inputs()` the tests walk.
    pub const CHECKED: usize = 100_000;

    /// Every combination of the two flags with confidences at and around the
    /// 0.7 boundary (0.7 itself must not count as "above").
    pub fn grid() -> Vec<Agent> {
        let confidences = [
            0.0,
            0.5,
            0.69999,
            f64::next_down(0.7),
            0.7,
            f64::next_up(0.7),
            0.70001,
            0.9,
            1.0,
        ];
        let mut agents = Vec::new();
        for &model_confidence in &confidences {
            for teammate_nearby in [false, true] {
                for unknown_area_detected in [false, true] {
                    agents.push(Agent {
                        model_confidence,
                        teammate_nearby,
                        unknown_area_detected,
                        decision: Decision::None,
                    });
                }
            }
        }
        agents
    }

    /// Runs `decide` on each agent (one tree, ticked again and again) and
    /// checks it decides what `seed::if_then` decides.
    pub fn same_as_if_then(agents: &[Agent], mut decide: impl FnMut(&mut Agent)) {
        for (i, agent) in agents.iter().enumerate() {
            let mut expected = *agent;
            seed::if_then(&mut expected);
            assert_ne!(expected.decision, Decision::None);
            let mut got = *agent;
            decide(&mut got);
            assert_eq!(got.decision, expected.decision, "input {i}: {agent:?}");
        }
    }

    /// The first [`CHECKED`] benchmark inputs.
    pub fn inputs() -> Vec<Agent> {
        let mut agents = seed::inputs();
        agents.truncate(CHECKED);
        agents
    }

    /// Every combination of health, visibility and distance at and around
    /// the boundaries (health 30 and distance 5.0 themselves must not count
    /// as "below").
    pub fn game_grid() -> Vec<game::Enemy> {
        let healths = [0, 1, 29, 30, 31, 99, 100];
        let distances = [
            0.0,
            4.99,
            f32::next_down(5.0),
            5.0,
            f32::next_up(5.0),
            5.01,
            20.0,
        ];
        let mut enemies = Vec::new();
        for &health in &healths {
            for &player_distance in &distances {
                for player_visible in [false, true] {
                    enemies.push(game::Enemy {
                        health,
                        player_distance,
                        player_visible,
                        decision: game::Move::None,
                    });
                }
            }
        }
        enemies
    }

    /// The first [`CHECKED`] of `game::inputs()`.
    pub fn game_inputs() -> Vec<game::Enemy> {
        let mut enemies = game::inputs();
        enemies.truncate(CHECKED);
        enemies
    }

    /// Runs `decide` on each enemy (one tree, ticked again and again) and
    /// checks it decides what `game::if_then` decides.
    pub fn same_as_game_if_then(enemies: &[game::Enemy], mut decide: impl FnMut(&mut game::Enemy)) {
        for (i, enemy) in enemies.iter().enumerate() {
            let mut expected = *enemy;
            game::if_then(&mut expected);
            assert_ne!(expected.decision, game::Move::None);
            let mut got = *enemy;
            decide(&mut got);
            assert_eq!(got.decision, expected.decision, "input {i}: {enemy:?}");
        }
    }

    /// Drives one robot with `tick` and another with `vacuum::state_machine`
    /// through `readings` in order, and checks that after every tick they
    /// did the same, have the same route left and have cancelled as many
    /// routes. Returns how many routes were cancelled.
    pub fn same_as_state_machine(
        readings: &[vacuum::Reading],
        mut tick: impl FnMut(&mut vacuum::Robot),
    ) -> u32 {
        let (mut expected, mut got) = (vacuum::Robot::default(), vacuum::Robot::default());
        for (i, &reading) in readings.iter().enumerate() {
            vacuum::sense(&mut expected, reading);
            vacuum::sense(&mut got, reading);
            vacuum::state_machine(&mut expected);
            tick(&mut got);
            assert_eq!(
                (got.doing, got.route_left, got.cancelled),
                (expected.doing, expected.route_left, expected.cancelled),
                "tick {i}: {reading:?}"
            );
        }
        expected.cancelled
    }

    /// A short run that exercises every transition: navigation started,
    /// continued, finished, preempted by dirt and by the battery while
    /// running, and charge or vacuum while no route is running.
    pub fn vacuum_script() -> Vec<vacuum::Reading> {
        let r = |battery_low, dirt| vacuum::Reading { battery_low, dirt };
        let mut script = vec![r(false, false); 3]; // start, continue
        script.push(r(false, true)); // dirt preempts the route
        script.extend([r(false, false); 2]); // a new route
        script.push(r(true, false)); // the battery preempts it
        script.push(r(true, true)); // both, nothing running
        script.extend([r(false, false); 8]); // a whole route, finished
        script.push(r(false, true)); // dirt, nothing running
        script.extend([r(false, false); 9]); // a route finished, a new one
        script.push(r(true, true)); // both preempt it
        script
    }
}
