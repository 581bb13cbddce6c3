//! The seed's tree written with the BT crates users pick today, as a user of
//! each crate would write it: the tree built once, then ticked once per
//! decision, with whatever per-decision work the crate requires.
//!
//! - [`bonsai`]: `bonsai-bt` 0.14.0, a `Behavior` enum of `Select` /
//!   `Sequence` / `Action` nodes, the agent lent to the tick's closure, and a
//!   `reset_bt` after every finished tick.
//! - [`btrs`]: `behaviortree-rs` 0.2.5-alpha3 (a port of BehaviorTree.CPP),
//!   nodes registered in a `Factory`, the tree parsed once from XML, the
//!   agent's inputs written to the blackboard before every tick and the
//!   decision read back from it; ticks run on the `futures` executor.

pub mod bonsai;
pub mod btrs;

#[cfg(test)]
pub(crate) mod check {
    //! What both peers' tests check: the same decisions as `seed::if_then`.

    use crate::scenarios::seed::{self, Agent, Decision};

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
}
