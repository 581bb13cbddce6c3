//! The seed's tree exactly as DESIGN.md section 3 writes it.
use bt::{Status, bt};

#[derive(Clone, Copy)]
pub enum Mode {
    CollaborativeDetailed,
    CollaborativeRiskReduction,
    Solo,
}

pub struct Agent {
    unknown_area_detected: bool,
    teammate_nearby: bool,
    model_confidence: f64,
}

impl Agent {
    fn explore(&mut self, _mode: Mode) {}
    fn patrol(&mut self) -> Status {
        Status::Running
    }
    fn stop(&mut self) {}
}

bt! {
    /// Doc comments become the struct's docs.
    pub tree Explorer(agent: Agent) {
        fallback {
            "unknown area": sequence {
                condition(agent.unknown_area_detected)
                fallback {
                    sequence {
                        condition(agent.teammate_nearby)
                        condition(agent.model_confidence > 0.7)
                        action(agent.explore(Mode::CollaborativeDetailed))
                    }
                    sequence {
                        condition(agent.teammate_nearby)
                        action(agent.explore(Mode::CollaborativeRiskReduction))
                    }
                    action(agent.explore(Mode::Solo))
                }
            }
            #[on_halted(agent.stop())]
            action(agent.patrol())
        }
    }
}

fn main() {
    let mut agent = Agent { unknown_area_detected: false, teammate_nearby: true, model_confidence: 0.9 };
    let mut tree = Explorer::new();
    assert_eq!(tree.tick(&mut agent), Status::Running);
    agent.unknown_area_detected = true;
    // A plain fallback resumes its running child (FB-1) ...
    assert_eq!(tree.tick(&mut agent), Status::Running);
    // ... until it is halted.
    tree.halt(&mut agent);
    assert_eq!(tree.tick(&mut agent), Status::Success);
    // The metadata needs no trait in scope.
    assert_eq!(Explorer::NODES.len(), Explorer::NODE_COUNT);
    assert_eq!(Explorer::NODES[1].label, "unknown area");
}
