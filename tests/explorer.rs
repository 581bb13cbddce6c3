//! The seed's exploration agent: the `bt!` trees of `examples/explorer.rs`
//! decide exactly what their if-then twins decide, on every combination of
//! the boolean inputs and on confidences around the 0.7 boundary, whether the
//! tree is fresh or has ticked before.

#[path = "../examples/explorer.rs"]
mod explorer;

use bt::{NodeId, NodeKind, Observer, Status, Tree};
use explorer::{
    Agent, Decision, Explorer, ExplorerWithResources, act_if_then, act_if_then_with_resources,
    tick_decision,
};

/// Confidences on both sides of 0.7, the boundary itself, its neighbours in
/// `f64`, and values no comparison with 0.7 is true for (NaN) or that are
/// extreme.
fn confidences() -> Vec<f64> {
    vec![
        0.0,
        -0.0,
        0.5,
        0.69999,
        0.7_f64.next_down(),
        0.7,
        0.7_f64.next_up(),
        0.70001,
        0.71,
        1.0,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ]
}

/// One input of the agent.
#[derive(Clone, Copy, Debug)]
struct Input {
    unknown_area_detected: bool,
    teammate_nearby: bool,
    resources_available: bool,
    model_confidence: f64,
}

impl Input {
    fn agent(self) -> Agent {
        let mut agent = Agent::new(0.0, false, false, false);
        self.apply(&mut agent);
        agent
    }

    /// Sets the agent's inputs, keeping its decision and counter.
    fn apply(self, agent: &mut Agent) {
        agent.unknown_area_detected = self.unknown_area_detected;
        agent.teammate_nearby = self.teammate_nearby;
        agent.resources_available = self.resources_available;
        agent.model_confidence = self.model_confidence;
    }
}

/// Every combination of the three bools with every confidence.
fn inputs() -> Vec<Input> {
    let mut all = Vec::new();
    for unknown_area_detected in [false, true] {
        for teammate_nearby in [false, true] {
            for resources_available in [false, true] {
                for model_confidence in confidences() {
                    all.push(Input {
                        unknown_area_detected,
                        teammate_nearby,
                        resources_available,
                        model_confidence,
                    });
                }
            }
        }
    }
    all
}

/// Ticks `tree` on `agent` and checks the tick against `if_then`: Success,
/// one decision recorded, and the same decision.
fn check_tick<T: Tree<Agent>>(
    tree: &mut T,
    agent: &mut Agent,
    if_then: fn(&Agent) -> Decision,
    context: &str,
) {
    let expected = if_then(agent);
    let before = agent.decisions_recorded;
    let (decided, status) = tick_decision(tree, agent);
    assert_eq!(status, Status::Success, "{context}: status for {agent:?}");
    assert_eq!(
        agent.decisions_recorded - before,
        1,
        "{context}: decisions recorded in one tick for {agent:?}"
    );
    assert_eq!(
        decided,
        Some(expected),
        "{context}: the if-then code decides {} for {agent:?}",
        expected.name()
    );
}

/// A fresh tree and a fresh agent for every input.
fn agrees_when_fresh<T: Tree<Agent>>(new: fn() -> T, if_then: fn(&Agent) -> Decision) {
    for input in inputs() {
        let mut agent = input.agent();
        check_tick(&mut new(), &mut agent, if_then, "fresh tree");
        assert_eq!(agent.decisions_recorded, 1);
    }
}

/// One tree and one agent for everything: every input is ticked right after
/// every input (including itself), so each transition between two inputs is
/// seen by a tree that has already ticked.
fn agrees_when_reused<T: Tree<Agent>>(new: fn() -> T, if_then: fn(&Agent) -> Decision) {
    let inputs = inputs();
    let mut tree = new();
    let mut agent = Agent::new(0.0, false, false, false);
    let mut ticks = 0;
    for first in &inputs {
        for second in &inputs {
            first.apply(&mut agent);
            check_tick(&mut tree, &mut agent, if_then, "reused tree, first");
            second.apply(&mut agent);
            check_tick(&mut tree, &mut agent, if_then, "reused tree, second");
            ticks += 2;
        }
    }
    assert_eq!(agent.decisions_recorded, ticks);
}

#[test]
fn explorer_agrees_with_if_then_when_fresh() {
    agrees_when_fresh(Explorer::new, act_if_then);
}

#[test]
fn explorer_agrees_with_if_then_when_reused() {
    agrees_when_reused(Explorer::new, act_if_then);
}

#[test]
fn explorer_with_resources_agrees_with_if_then_when_fresh() {
    agrees_when_fresh(ExplorerWithResources::new, act_if_then_with_resources);
}

#[test]
fn explorer_with_resources_agrees_with_if_then_when_reused() {
    agrees_when_reused(ExplorerWithResources::new, act_if_then_with_resources);
}

/// Counts what an observer sees during one tick.
#[derive(Default)]
struct Counts {
    nodes: &'static [bt::NodeInfo<'static>],
    entered: usize,
    results: usize,
    actions: usize,
    halts: usize,
}

impl Observer for Counts {
    fn on_enter(&mut self, _: NodeId) {
        self.entered += 1;
    }
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.results += 1;
        if self.nodes[node].kind == NodeKind::Action {
            assert_eq!(status, Status::Success, "action {}", self.nodes[node].label);
            self.actions += 1;
        }
    }
    fn on_halt(&mut self, _: NodeId) {
        self.halts += 1;
    }
}

/// Exactly one action node runs per tick, every node entered returns a
/// result, and nothing is halted (no node is ever left running).
fn one_action_per_tick<T: Tree<Agent>>(new: fn() -> T) {
    let mut tree = new();
    for input in inputs() {
        let mut agent = input.agent();
        let mut counts = Counts {
            nodes: T::NODES,
            ..Counts::default()
        };
        assert_eq!(tree.tick_with(&mut agent, &mut counts), Status::Success);
        assert_eq!(counts.actions, 1, "action nodes ticked for {input:?}");
        assert_eq!(agent.decisions_recorded, 1, "decisions for {input:?}");
        assert_eq!(counts.entered, counts.results, "for {input:?}");
        assert_eq!(counts.halts, 0, "for {input:?}");
    }
}

#[test]
fn explorer_runs_one_action_per_tick() {
    one_action_per_tick(Explorer::new);
}

#[test]
fn explorer_with_resources_runs_one_action_per_tick() {
    one_action_per_tick(ExplorerWithResources::new);
}

/// What the seed's text says, independently of the if-then code, so that
/// the agreement above is not the agreement of two wrong answers.
#[test]
fn decisions_follow_the_seed() {
    use Decision::*;
    // (unknown area, teammate, resources, confidence, Explorer, ExplorerWithResources)
    let cases = [
        // The seed's example execution: Agent(0.8, True, True).
        (
            true,
            true,
            false,
            0.8,
            CollaborativeDetailed,
            CollaborativeDetailed,
        ),
        (
            true,
            true,
            true,
            0.7,
            CollaborativeRiskReduction,
            CollaborativeRiskReduction,
        ),
        (
            true,
            true,
            true,
            0.70001,
            CollaborativeDetailed,
            CollaborativeDetailed,
        ),
        (
            true,
            true,
            false,
            0.69999,
            CollaborativeRiskReduction,
            CollaborativeRiskReduction,
        ),
        // NaN is not high confidence, so it is the `else` of `> 0.7`.
        (
            true,
            true,
            false,
            f64::NAN,
            CollaborativeRiskReduction,
            CollaborativeRiskReduction,
        ),
        (true, false, true, 0.9, Solo, SoloDetailed),
        (true, false, false, 0.9, Solo, SoloBasic),
        (false, true, true, 0.7, Patrol, RecheckData),
        (false, false, false, 0.71, Patrol, SupportOthers),
        // NaN is not `<= 0.7` either, so it does not trigger a recheck.
        (false, false, false, f64::NAN, Patrol, SupportOthers),
    ];
    for (unknown, teammate, resources, confidence, seed, larger) in cases {
        let agent = Agent::new(confidence, teammate, unknown, resources);
        assert_eq!(act_if_then(&agent), seed, "{agent:?}");
        assert_eq!(act_if_then_with_resources(&agent), larger, "{agent:?}");
        let mut a = agent.clone();
        assert_eq!(
            tick_decision(&mut Explorer::new(), &mut a),
            (Some(seed), Status::Success)
        );
        let mut a = agent.clone();
        assert_eq!(
            tick_decision(&mut ExplorerWithResources::new(), &mut a),
            (Some(larger), Status::Success)
        );
    }
}

/// Every action of the explorer trees returns `()`, so no node can be
/// running: the compiled trees store no cursor and no flag at all.
#[test]
fn explorer_trees_have_no_state() {
    assert_eq!(core::mem::size_of::<Explorer>(), 0);
    assert_eq!(core::mem::size_of::<ExplorerWithResources>(), 0);
}
