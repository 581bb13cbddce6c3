//! The exploration agent of the seed document, twice: as the seed's nested
//! if-then code and as `bt!` trees, with a table showing that they decide
//! the same thing for every input.
//!
//! `Explorer` is the seed's Python behavior tree node for node;
//! `ExplorerWithResources` is the seed's larger diagram (resources, rechecking
//! data, supporting other agents). Each has an if-then twin, `act_if_then`
//! and `act_if_then_with_resources`.
//!
//! Run with `cargo run --example explorer`. `tests/explorer.rs` includes this
//! file as a module and checks the agreement on a finer grid.

use bt::{Status, bt};

/// What the agent decided to do on a tick.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Decision {
    /// Teammate nearby, model confident: "Collaborative detailed exploration"
    /// (the larger diagram's "Collaborative High-Precision Exploration").
    CollaborativeDetailed,
    /// Teammate nearby, model not confident: "Collaborative risk-reduction exploration".
    CollaborativeRiskReduction,
    /// Alone: "Solo exploration" (the seed's Python code only).
    Solo,
    /// No unknown area: "Patrolling" (the seed's Python code only).
    Patrol,
    /// Alone, with resources: "Solo Detailed Exploration".
    SoloDetailed,
    /// Alone, without resources: "Solo Basic Exploration".
    SoloBasic,
    /// No unknown area, model not confident: "Recheck Data".
    RecheckData,
    /// No unknown area, model confident: "Support Other Agents".
    SupportOthers,
}

impl Decision {
    /// The variant's name, for tables.
    pub const fn name(self) -> &'static str {
        match self {
            Decision::CollaborativeDetailed => "CollaborativeDetailed",
            Decision::CollaborativeRiskReduction => "CollaborativeRiskReduction",
            Decision::Solo => "Solo",
            Decision::Patrol => "Patrol",
            Decision::SoloDetailed => "SoloDetailed",
            Decision::SoloBasic => "SoloBasic",
            Decision::RecheckData => "RecheckData",
            Decision::SupportOthers => "SupportOthers",
        }
    }
}

/// The agent's state, as in the seed's Python `Agent`, plus what it decided.
#[derive(Clone, Debug)]
pub struct Agent {
    /// Confidence of the AI model; above 0.7 counts as high.
    pub model_confidence: f64,
    /// Whether other agents are nearby.
    pub teammate_nearby: bool,
    /// Whether an unknown area has been detected.
    pub unknown_area_detected: bool,
    /// Whether there are resources for a detailed solo exploration
    /// (used by `ExplorerWithResources` only).
    pub resources_available: bool,
    /// The last decision recorded by an action.
    pub decision: Option<Decision>,
    /// How many times an action recorded a decision.
    pub decisions_recorded: u32,
}

impl Agent {
    /// An agent that has decided nothing yet; the first three arguments are
    /// in the order of the seed's Python constructor.
    pub fn new(
        model_confidence: f64,
        teammate_nearby: bool,
        unknown_area_detected: bool,
        resources_available: bool,
    ) -> Self {
        Agent {
            model_confidence,
            teammate_nearby,
            unknown_area_detected,
            resources_available,
            decision: None,
            decisions_recorded: 0,
        }
    }

    /// Records `decision`: what every action of the trees does.
    pub fn decide(&mut self, decision: Decision) {
        self.decision = Some(decision);
        self.decisions_recorded += 1;
    }
}

/// The seed's if-then `act()`, translated line for line.
pub fn act_if_then(agent: &Agent) -> Decision {
    if agent.unknown_area_detected {
        if agent.teammate_nearby {
            if agent.model_confidence > 0.7 {
                Decision::CollaborativeDetailed
            } else {
                Decision::CollaborativeRiskReduction
            }
        } else {
            Decision::Solo
        }
    } else {
        Decision::Patrol
    }
}

/// The if-then code for the seed's larger diagram.
///
/// "Low confidence" is written as the `else` of `> 0.7` where the tree
/// inverts `> 0.7`, and as `<= 0.7` where the tree tests `<= 0.7`: the two
/// differ for NaN (`!(NaN > 0.7)` but not `NaN <= 0.7`).
pub fn act_if_then_with_resources(agent: &Agent) -> Decision {
    if agent.unknown_area_detected {
        if agent.teammate_nearby {
            if agent.model_confidence > 0.7 {
                Decision::CollaborativeDetailed
            } else {
                Decision::CollaborativeRiskReduction
            }
        } else if agent.resources_available {
            Decision::SoloDetailed
        } else {
            Decision::SoloBasic
        }
    } else if agent.model_confidence <= 0.7 {
        Decision::RecheckData
    } else {
        Decision::SupportOthers
    }
}

bt! {
    /// The seed's Python behavior tree, node for node.
    pub tree Explorer(agent: Agent) {
        fallback {
            "unknown area": sequence {
                condition(agent.unknown_area_detected)
                "choose exploration": fallback {
                    sequence {
                        condition(agent.teammate_nearby)
                        condition(agent.model_confidence > 0.7)
                        action(agent.decide(Decision::CollaborativeDetailed))
                    }
                    sequence {
                        condition(agent.teammate_nearby)
                        action(agent.decide(Decision::CollaborativeRiskReduction))
                    }
                    action(agent.decide(Decision::Solo))
                }
            }
            "patrol": action(agent.decide(Decision::Patrol))
        }
    }

    /// The seed's larger diagram, with resources, rechecking and support.
    pub tree ExplorerWithResources(agent: Agent) {
        fallback {
            "unknown area": sequence {
                condition(agent.unknown_area_detected)
                selector {
                    "collaborative high-precision": sequence {
                        condition(agent.teammate_nearby)
                        condition(agent.model_confidence > 0.7)
                        action(agent.decide(Decision::CollaborativeDetailed))
                    }
                    "collaborative risk-reduction": sequence {
                        condition(agent.teammate_nearby)
                        "low confidence": inverter {
                            condition(agent.model_confidence > 0.7)
                        }
                        action(agent.decide(Decision::CollaborativeRiskReduction))
                    }
                    "solo detailed": sequence {
                        condition(agent.resources_available)
                        action(agent.decide(Decision::SoloDetailed))
                    }
                    action(agent.decide(Decision::SoloBasic))
                }
            }
            "known area": selector {
                sequence {
                    condition(agent.model_confidence <= 0.7)
                    action(agent.decide(Decision::RecheckData))
                }
                action(agent.decide(Decision::SupportOthers))
            }
        }
    }
}

/// Ticks `tree` once on `agent` and returns what it decided and its status.
///
/// The agent's previous decision is cleared first, so a tick that records
/// nothing shows as `None`.
pub fn tick_decision<T: bt::Tree<Agent>>(
    tree: &mut T,
    agent: &mut Agent,
) -> (Option<Decision>, Status) {
    agent.decision = None;
    let status = tree.tick(agent);
    (agent.decision, status)
}

#[allow(dead_code)] // `tests/explorer.rs` includes this file without using `main`.
fn main() {
    // The trees as the seed document draws them.
    println!("Explorer:\n{}", bt::render::text(Explorer::NODES));
    println!(
        "ExplorerWithResources:\n{}",
        bt::render::text(ExplorerWithResources::NODES)
    );

    const CONFIDENCES: [f64; 4] = [0.3, 0.7, 0.71, 0.9];
    const BOOLS: [bool; 2] = [false, true];

    // One row of a table: the inputs, then the two decisions and the status.
    fn row(agent: &Agent, resources: bool, if_then: Decision, tree: (Option<Decision>, Status)) {
        let (decided, status) = tree;
        let resources_column = if resources {
            format!("{:<10}", agent.resources_available)
        } else {
            String::new()
        };
        println!(
            "{:<8} {:<9} {}{:>10}  {:<27} {:<27} {:<8} {}",
            agent.unknown_area_detected,
            agent.teammate_nearby,
            resources_column,
            agent.model_confidence,
            if_then.name(),
            decided.map_or("(nothing)", Decision::name),
            status.as_str(),
            if decided == Some(if_then) {
                "yes"
            } else {
                "NO"
            },
        );
    }

    fn header(title: &str, resources: bool) {
        println!("{title}");
        let (name, rule) = if resources {
            ("resources ", "--------- ")
        } else {
            ("", "")
        };
        println!(
            "{:<8} {:<9} {name}{:>10}  {:<27} {:<27} {:<8} agree",
            "unknown", "teammate", "confidence", "if-then", "tree", "status",
        );
        println!(
            "{:<8} {:<9} {rule}{:>10}  {:<27} {:<27} {:<8} -----",
            "-------", "--------", "----------", "-------", "----", "------",
        );
    }

    // The same tree instance ticks every row, as a game loop would.
    let mut disagreements = 0;
    let mut explorer = Explorer::new();
    header("Explorer (the seed's Python BT) vs act_if_then", false);
    for unknown in BOOLS {
        for teammate in BOOLS {
            for confidence in CONFIDENCES {
                let mut agent = Agent::new(confidence, teammate, unknown, false);
                let if_then = act_if_then(&agent);
                let tree = tick_decision(&mut explorer, &mut agent);
                disagreements += usize::from(tree.0 != Some(if_then));
                row(&agent, false, if_then, tree);
            }
        }
    }

    println!();
    let mut with_resources = ExplorerWithResources::new();
    header(
        "ExplorerWithResources (the seed's larger diagram) vs act_if_then_with_resources",
        true,
    );
    for unknown in BOOLS {
        for teammate in BOOLS {
            for resources in BOOLS {
                for confidence in CONFIDENCES {
                    let mut agent = Agent::new(confidence, teammate, unknown, resources);
                    let if_then = act_if_then_with_resources(&agent);
                    let tree = tick_decision(&mut with_resources, &mut agent);
                    disagreements += usize::from(tree.0 != Some(if_then));
                    row(&agent, true, if_then, tree);
                }
            }
        }
    }

    println!();
    if disagreements == 0 {
        println!("The trees and the if-then code agree on every row.");
    } else {
        println!("{disagreements} rows disagree.");
        std::process::exit(1);
    }
}
