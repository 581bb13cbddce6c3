//! The seed's exploration agent (seed.txt): the if-then `act()`, the same
//! decisions as a `bt!` tree, and the seed's object-oriented BT with boxed
//! nodes, as most hand-rolled BTs are written.

use crate::inputs::{Rng, STATES};
use bt::{Status, bt};
use bt_dynamic::{DynTree, Registry};

/// What the agent does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Decision {
    /// No decision yet.
    #[default]
    None,
    /// "Collaborative detailed exploration".
    CollaborativeDetailed,
    /// "Collaborative risk-reduction exploration".
    CollaborativeRiskReduction,
    /// "Solo exploration".
    Solo,
    /// "Patrolling".
    Patrol,
}

/// The seed's `Agent`: its three inputs, and the decision of the last tick.
#[derive(Clone, Copy, Debug, Default)]
pub struct Agent {
    /// Confidence of the model.
    pub model_confidence: f64,
    /// Whether other agents are nearby.
    pub teammate_nearby: bool,
    /// Whether an unknown area has been detected.
    pub unknown_area_detected: bool,
    /// What the agent decided.
    pub decision: Decision,
}

impl Agent {
    /// Records a decision: what every action does.
    #[inline]
    pub fn decide(&mut self, d: Decision) {
        self.decision = d;
    }
}

/// [`STATES`] random agents, confidence spread across the 0.7 boundary.
pub fn inputs() -> Vec<Agent> {
    let mut rng = Rng::new(0x5eed);
    (0..STATES)
        .map(|_| Agent {
            model_confidence: rng.unit(),
            teammate_nearby: rng.coin(),
            unknown_area_detected: rng.coin(),
            decision: Decision::None,
        })
        .collect()
}

/// The seed's if-then `act()`, exactly.
#[inline]
pub fn if_then(agent: &mut Agent) {
    if agent.unknown_area_detected {
        if agent.teammate_nearby {
            if agent.model_confidence > 0.7 {
                agent.decide(Decision::CollaborativeDetailed)
            } else {
                agent.decide(Decision::CollaborativeRiskReduction)
            }
        } else {
            agent.decide(Decision::Solo)
        }
    } else {
        agent.decide(Decision::Patrol)
    }
}

bt::bt_file!("trees/seed.bt");

/// The text of [`Explorer`], which `bt_file!` compiles above and the
/// interpreter loads ([`dynamic`]): one text for both.
pub const TREE: &str = include_str!("../../trees/seed.bt");

/// The leaves of [`TREE`], by their text, for the interpreter.
pub fn registry() -> Registry<Agent> {
    Registry::new()
        .condition("agent.unknown_area_detected", |a: &Agent| {
            a.unknown_area_detected
        })
        .condition("agent.teammate_nearby", |a: &Agent| a.teammate_nearby)
        .condition("agent.model_confidence > 0.7", |a: &Agent| {
            a.model_confidence > 0.7
        })
        .action(
            "agent.decide(Decision::CollaborativeDetailed)",
            |a: &mut Agent| a.decide(Decision::CollaborativeDetailed),
        )
        .action(
            "agent.decide(Decision::CollaborativeRiskReduction)",
            |a: &mut Agent| a.decide(Decision::CollaborativeRiskReduction),
        )
        .action("agent.decide(Decision::Solo)", |a: &mut Agent| {
            a.decide(Decision::Solo)
        })
        .action("agent.decide(Decision::Patrol)", |a: &mut Agent| {
            a.decide(Decision::Patrol)
        })
}

/// [`TREE`] loaded by the interpreter over [`registry`]: the same decisions as
/// [`Explorer`], interpreted.
pub fn dynamic() -> DynTree<Agent> {
    DynTree::load(TREE, &registry()).expect("the tree loads")
}

/// A sequence written as a custom node, as a user would write one, for
/// children that never run (the seed's): ticks them in order until one
/// does not succeed.
pub struct UserSequence;

impl<C: ?Sized> bt::Control<C> for UserSequence {
    #[inline]
    fn tick<K: bt::Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        for i in 0..children.len() {
            match children.tick(i, ctx) {
                Status::Success => {}
                other => return other,
            }
        }
        Status::Success
    }
}

/// A fallback written as a custom node: ticks children in order until one
/// does not fail.
pub struct UserFallback;

impl<C: ?Sized> bt::Control<C> for UserFallback {
    #[inline]
    fn tick<K: bt::Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        for i in 0..children.len() {
            match children.tick(i, ctx) {
                Status::Failure => {}
                other => return other,
            }
        }
        Status::Failure
    }
}

bt! {
    /// The seed's tree with its sequences and fallbacks as custom nodes:
    /// what a custom node costs against a built-in one.
    pub tree ExplorerCustom(agent: Agent) {
        control(UserFallback) {
            control(UserSequence) {
                condition(agent.unknown_area_detected)
                control(UserFallback) {
                    control(UserSequence) {
                        condition(agent.teammate_nearby)
                        condition(agent.model_confidence > 0.7)
                        action(agent.decide(Decision::CollaborativeDetailed))
                    }
                    control(UserSequence) {
                        condition(agent.teammate_nearby)
                        action(agent.decide(Decision::CollaborativeRiskReduction))
                    }
                    action(agent.decide(Decision::Solo))
                }
            }
            action(agent.decide(Decision::Patrol))
        }
    }
}

/// The seed's Python node classes, ported: `run` returns success as a bool.
pub mod boxed {
    use super::{Agent, Decision};

    /// A node of the seed's object-oriented tree.
    pub trait Node {
        /// Runs the node on the agent.
        fn run(&self, agent: &mut Agent) -> bool;
    }

    /// Runs children until one fails.
    pub struct Sequence(pub Vec<Box<dyn Node>>);
    /// Runs children until one succeeds.
    pub struct Selector(pub Vec<Box<dyn Node>>);
    /// A test of the agent.
    pub struct Condition(pub Box<dyn Fn(&Agent) -> bool>);
    /// Something the agent does; always succeeds.
    pub struct Action(pub Box<dyn Fn(&mut Agent)>);

    impl Node for Sequence {
        fn run(&self, agent: &mut Agent) -> bool {
            self.0.iter().all(|c| c.run(agent))
        }
    }
    impl Node for Selector {
        fn run(&self, agent: &mut Agent) -> bool {
            self.0.iter().any(|c| c.run(agent))
        }
    }
    impl Node for Condition {
        fn run(&self, agent: &mut Agent) -> bool {
            (self.0)(agent)
        }
    }
    impl Node for Action {
        fn run(&self, agent: &mut Agent) -> bool {
            (self.0)(agent);
            true
        }
    }

    fn act(d: Decision) -> Box<dyn Node> {
        Box::new(Action(Box::new(move |a: &mut Agent| a.decide(d))))
    }

    fn cond(f: fn(&Agent) -> bool) -> Box<dyn Node> {
        Box::new(Condition(Box::new(f)))
    }

    /// The seed's `build_bt`.
    pub fn build() -> Box<dyn Node> {
        Box::new(Selector(vec![
            Box::new(Sequence(vec![
                cond(|a| a.unknown_area_detected),
                Box::new(Selector(vec![
                    Box::new(Sequence(vec![
                        cond(|a| a.teammate_nearby),
                        cond(|a| a.model_confidence > 0.7),
                        act(Decision::CollaborativeDetailed),
                    ])),
                    Box::new(Sequence(vec![
                        cond(|a| a.teammate_nearby),
                        act(Decision::CollaborativeRiskReduction),
                    ])),
                    act(Decision::Solo),
                ])),
            ])),
            act(Decision::Patrol),
        ]))
    }
}

/// Ticks the `bt!` tree once; every tick completes.
#[inline]
pub fn bt_tick(tree: &mut Explorer, agent: &mut Agent) -> Status {
    tree.tick(agent)
}
