//! The seed's tree in `behaviortree-rs` 0.2.5-alpha3, a port of
//! BehaviorTree.CPP, written the way that library is used: leaf nodes
//! defined with `#[bt_node]` and registered in a `Factory`, the tree built
//! once from XML, and the outside world reaching the nodes through the
//! blackboard and the nodes' ports.
//!
//! Before each tick the agent's three inputs are written to the blackboard
//! (`model_confidence`, `teammate_nearby`, `unknown_area_detected`); the
//! condition nodes read them through input ports remapped to those keys
//! (`value="{teammate_nearby}"`), the action nodes write the decision through
//! an output port (`decision="{decision}"`), and it is read back from the
//! blackboard after the tick. Every node's tick is an `async fn` returning a
//! boxed future; `SyncTree::tick_once` drives the root's future to completion
//! with `futures::executor::block_on`.
//!
//! The crate's `Sequence` and `Fallback` reset their children themselves when
//! they finish, and the tree resets the root's status after a finished tick,
//! so no reset is needed between decisions.

use behaviortree_rs::basic_types::{NodeStatus, PortsList};
use behaviortree_rs::macros::{define_ports, input_port, output_port, register_action_node};
use behaviortree_rs::nodes::NodeResult;
use behaviortree_rs::tree::SyncTree;
use behaviortree_rs::{Blackboard, Factory, bt_node};

use crate::scenarios::seed::{Agent, Decision};

/// The seed's `build_bt` as BehaviorTree.CPP XML: `Fallback` is the seed's
/// selector.
pub const XML: &str = r#"
<root main_tree_to_execute="Explorer">
  <BehaviorTree ID="Explorer">
    <Fallback>
      <Sequence>
        <IsTrue value="{unknown_area_detected}"/>
        <Fallback>
          <Sequence>
            <IsTrue value="{teammate_nearby}"/>
            <IsAbove value="{model_confidence}" threshold="0.7"/>
            <CollaborativeDetailed decision="{decision}"/>
          </Sequence>
          <Sequence>
            <IsTrue value="{teammate_nearby}"/>
            <CollaborativeRiskReduction decision="{decision}"/>
          </Sequence>
          <Solo decision="{decision}"/>
        </Fallback>
      </Sequence>
      <Patrol decision="{decision}"/>
    </Fallback>
  </BehaviorTree>
</root>
"#;

/// Condition: succeeds if the boolean at port `value` is true.
#[bt_node(SyncActionNode)]
struct IsTrue {}

#[bt_node(SyncActionNode, ports = ports, tick = tick)]
impl IsTrue {
    async fn tick(&mut self) -> NodeResult {
        let value: bool = node_.config.get_input("value")?;
        Ok(if value {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }

    fn ports() -> PortsList {
        define_ports!(input_port!("value"))
    }
}

/// Condition: succeeds if the number at port `value` is above the one at
/// port `threshold`.
#[bt_node(SyncActionNode)]
struct IsAbove {}

#[bt_node(SyncActionNode, ports = ports, tick = tick)]
impl IsAbove {
    async fn tick(&mut self) -> NodeResult {
        let value: f64 = node_.config.get_input("value")?;
        let threshold: f64 = node_.config.get_input("threshold")?;
        Ok(if value > threshold {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }

    fn ports() -> PortsList {
        define_ports!(input_port!("value"), input_port!("threshold"))
    }
}

/// Action: writes its decision to the output port `decision`; always
/// succeeds. Registered once per decision, under the decision's name.
#[bt_node(SyncActionNode)]
struct Decide {
    decision: Decision,
}

#[bt_node(SyncActionNode, ports = ports, tick = tick)]
impl Decide {
    async fn tick(&mut self) -> NodeResult {
        node_.config.set_output("decision", self.decision).await?;
        Ok(NodeStatus::Success)
    }

    fn ports() -> PortsList {
        define_ports!(output_port!("decision"))
    }
}

/// The seed's tree as a behaviortree-rs `SyncTree`, built once, and the
/// blackboard it shares with the caller.
#[derive(Debug)]
pub struct SeedBtrs {
    tree: SyncTree,
    blackboard: Blackboard,
}

impl SeedBtrs {
    /// Registers the nodes and builds the tree from [`XML`].
    pub fn new() -> Self {
        let mut factory = Factory::new();
        register_action_node!(factory, "IsTrue", IsTrue);
        register_action_node!(factory, "IsAbove", IsAbove);
        let decisions = [
            ("CollaborativeDetailed", Decision::CollaborativeDetailed),
            (
                "CollaborativeRiskReduction",
                Decision::CollaborativeRiskReduction,
            ),
            ("Solo", Decision::Solo),
            ("Patrol", Decision::Patrol),
        ];
        for (name, decision) in decisions {
            register_action_node!(factory, name, Decide, decision);
        }
        let blackboard = Blackboard::create();
        let tree = factory
            .create_sync_tree_from_text(XML.to_string(), &blackboard)
            .expect("the seed's XML builds");
        SeedBtrs { tree, blackboard }
    }

    /// Writes `agent`'s inputs to the blackboard, ticks the tree once, and
    /// reads the decision back into `agent.decision`.
    #[inline]
    pub fn decide(&mut self, agent: &mut Agent) {
        let bb = &mut self.blackboard;
        bb.set("model_confidence", agent.model_confidence);
        bb.set("teammate_nearby", agent.teammate_nearby);
        bb.set("unknown_area_detected", agent.unknown_area_detected);
        let status = self
            .tree
            .tick_once()
            .expect("the seed's tree ticks without error");
        debug_assert_eq!(status, NodeStatus::Success);
        let decision = self
            .blackboard
            .get_exact::<Decision>("decision")
            .expect("every branch of the tree writes a decision");
        agent.decide(decision);
    }
}

impl Default for SeedBtrs {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::SeedBtrs;
    use crate::peers::check;

    #[test]
    fn decides_as_if_then_on_the_inputs() {
        let mut peer = SeedBtrs::new();
        check::same_as_if_then(&check::inputs(), |a| peer.decide(a));
    }

    #[test]
    fn decides_as_if_then_on_the_grid() {
        let mut peer = SeedBtrs::new();
        // Twice over, so every grid point is also decided by a tree that has
        // already been ticked.
        let grid = check::grid();
        check::same_as_if_then(&grid, |a| peer.decide(a));
        check::same_as_if_then(&grid, |a| peer.decide(a));
    }
}
