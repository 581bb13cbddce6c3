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
//!
//! The enemy's tree ([`GameBtrs`]) is written the same way: its three inputs
//! on the blackboard, its move written back through an output port.
//!
//! The vacuum ([`VacuumBtrs`]) uses the crate's `ReactiveFallback`, which
//! re-ticks its children from the first on every tick and, when an earlier
//! child succeeds, halts the running one (`reset_children`; in this version
//! a child returning `Running` halts only the children before it, which
//! does not arise here: only the last child runs), and a
//! `StatefulActionNode` for navigation: `on_start` and `on_running` take a
//! step, `halt` cancels the route. The sensor readings go to the blackboard as the seed's inputs do;
//! the actions drive the robot through a handle given to them when they are
//! registered (`Arc<Mutex<Robot>>`), as BehaviorTree.CPP nodes get the
//! hardware they drive, because a node's context must be `'static + Send +
//! Sync` and cannot borrow the caller's robot. (Ports cannot carry the robot
//! both ways: this version drops `InOut` ports when it parses the XML.) The
//! robot is copied into the handle before each tick and back after it.

use behaviortree_rs::basic_types::{NodeStatus, PortsList};
use behaviortree_rs::macros::{define_ports, input_port, output_port, register_action_node};
use behaviortree_rs::nodes::NodeResult;
use behaviortree_rs::tree::SyncTree;
use behaviortree_rs::{Blackboard, Factory, bt_node};

use std::sync::{Arc, Mutex, MutexGuard};

use crate::scenarios::game::{Enemy, Move};
use crate::scenarios::seed::{Agent, Decision};
use crate::scenarios::vacuum::{Doing, Robot};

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

/// `game::EnemyAi` as BehaviorTree.CPP XML.
pub const GAME_XML: &str = r#"
<root main_tree_to_execute="EnemyAi">
  <BehaviorTree ID="EnemyAi">
    <Fallback>
      <Sequence>
        <IsBelowU32 value="{health}" threshold="30"/>
        <Retreat decision="{decision}"/>
      </Sequence>
      <Sequence>
        <IsTrue value="{player_visible}"/>
        <IsBelowF32 value="{player_distance}" threshold="5.0"/>
        <Attack decision="{decision}"/>
      </Sequence>
      <Patrol decision="{decision}"/>
    </Fallback>
  </BehaviorTree>
</root>
"#;

/// Condition: succeeds if the integer at port `value` is below the one at
/// port `threshold`.
#[bt_node(SyncActionNode)]
struct IsBelowU32 {}

#[bt_node(SyncActionNode, ports = ports, tick = tick)]
impl IsBelowU32 {
    async fn tick(&mut self) -> NodeResult {
        let value: u32 = node_.config.get_input("value")?;
        let threshold: u32 = node_.config.get_input("threshold")?;
        Ok(if value < threshold {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }

    fn ports() -> PortsList {
        define_ports!(input_port!("value"), input_port!("threshold"))
    }
}

/// Condition: succeeds if the number at port `value` is below the one at
/// port `threshold`.
#[bt_node(SyncActionNode)]
struct IsBelowF32 {}

#[bt_node(SyncActionNode, ports = ports, tick = tick)]
impl IsBelowF32 {
    async fn tick(&mut self) -> NodeResult {
        let value: f32 = node_.config.get_input("value")?;
        let threshold: f32 = node_.config.get_input("threshold")?;
        Ok(if value < threshold {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }

    fn ports() -> PortsList {
        define_ports!(input_port!("value"), input_port!("threshold"))
    }
}

/// Action: writes its move to the output port `decision`; always succeeds.
/// Registered once per move, under the move's name.
#[bt_node(SyncActionNode)]
struct Act {
    act: Move,
}

#[bt_node(SyncActionNode, ports = ports, tick = tick)]
impl Act {
    async fn tick(&mut self) -> NodeResult {
        node_.config.set_output("decision", self.act).await?;
        Ok(NodeStatus::Success)
    }

    fn ports() -> PortsList {
        define_ports!(output_port!("decision"))
    }
}

/// The enemy's tree as a behaviortree-rs `SyncTree`, built once, and the
/// blackboard it shares with the caller.
#[derive(Debug)]
pub struct GameBtrs {
    tree: SyncTree,
    blackboard: Blackboard,
}

impl GameBtrs {
    /// Registers the nodes and builds the tree from [`GAME_XML`].
    pub fn new() -> Self {
        let mut factory = Factory::new();
        register_action_node!(factory, "IsTrue", IsTrue);
        register_action_node!(factory, "IsBelowU32", IsBelowU32);
        register_action_node!(factory, "IsBelowF32", IsBelowF32);
        let moves = [
            ("Retreat", Move::Retreat),
            ("Attack", Move::Attack),
            ("Patrol", Move::Patrol),
        ];
        for (name, act) in moves {
            register_action_node!(factory, name, Act, act);
        }
        let blackboard = Blackboard::create();
        let tree = factory
            .create_sync_tree_from_text(GAME_XML.to_string(), &blackboard)
            .expect("the enemy's XML builds");
        GameBtrs { tree, blackboard }
    }

    /// Writes `e`'s inputs to the blackboard, ticks the tree once, and reads
    /// the move back into `e.decision`.
    #[inline]
    pub fn decide(&mut self, e: &mut Enemy) {
        let bb = &mut self.blackboard;
        bb.set("health", e.health);
        bb.set("player_distance", e.player_distance);
        bb.set("player_visible", e.player_visible);
        let status = self
            .tree
            .tick_once()
            .expect("the enemy's tree ticks without error");
        debug_assert_eq!(status, NodeStatus::Success);
        let decision = self
            .blackboard
            .get_exact::<Move>("decision")
            .expect("every branch of the tree writes a move");
        e.act(decision);
    }
}

impl Default for GameBtrs {
    fn default() -> Self {
        Self::new()
    }
}

/// `vacuum::Vacuum` as BehaviorTree.CPP XML.
pub const VACUUM_XML: &str = r#"
<root main_tree_to_execute="Vacuum">
  <BehaviorTree ID="Vacuum">
    <ReactiveFallback>
      <Sequence>
        <IsTrue value="{battery_low}"/>
        <Charge/>
      </Sequence>
      <Sequence>
        <IsTrue value="{dirt}"/>
        <Vacuum/>
      </Sequence>
      <Navigate/>
    </ReactiveFallback>
  </BehaviorTree>
</root>
"#;

/// The robot, shared by the tree's actions and the caller.
type Shared = Arc<Mutex<Robot>>;

/// Locks the shared robot.
fn lock(robot: &Shared) -> MutexGuard<'_, Robot> {
    robot.lock().expect("no tick panicked holding the robot")
}

/// Action: sets what the robot does; always succeeds. Registered once per
/// activity, under its name.
#[bt_node(SyncActionNode)]
struct SetDoing {
    robot: Shared,
    doing: Doing,
}

#[bt_node(SyncActionNode, tick = tick)]
impl SetDoing {
    async fn tick(&mut self) -> NodeResult {
        lock(&self.robot).doing = self.doing;
        Ok(NodeStatus::Success)
    }
}

/// Action over several ticks: one step of `Robot::navigate` per tick;
/// halted, it cancels the route.
#[bt_node(StatefulActionNode)]
struct Navigate {
    robot: Shared,
}

/// The crate's status for the robot's.
fn status(s: bt::Status) -> NodeStatus {
    match s {
        bt::Status::Success => NodeStatus::Success,
        bt::Status::Failure => NodeStatus::Failure,
        bt::Status::Running => NodeStatus::Running,
        bt::Status::Skipped => NodeStatus::Skipped,
    }
}

#[bt_node(
    StatefulActionNode,
    on_start = on_start,
    on_running = on_running,
    halt = halt
)]
impl Navigate {
    async fn on_start(&mut self) -> NodeResult {
        Ok(status(lock(&self.robot).navigate()))
    }

    async fn on_running(&mut self) -> NodeResult {
        Ok(status(lock(&self.robot).navigate()))
    }

    async fn halt(&mut self) {
        lock(&self.robot).cancel();
    }
}

/// The vacuum's tree as a behaviortree-rs `SyncTree`, built once and kept
/// across ticks (a running navigation stays running in it), the blackboard
/// it shares with the caller, and the robot its actions drive.
#[derive(Debug)]
pub struct VacuumBtrs {
    tree: SyncTree,
    blackboard: Blackboard,
    robot: Shared,
}

impl VacuumBtrs {
    /// Registers the nodes and builds the tree from [`VACUUM_XML`].
    pub fn new() -> Self {
        let robot = Shared::default();
        let mut factory = Factory::new();
        register_action_node!(factory, "IsTrue", IsTrue);
        for (name, doing) in [("Charge", Doing::Charge), ("Vacuum", Doing::Vacuum)] {
            register_action_node!(factory, name, SetDoing, robot.clone(), doing);
        }
        register_action_node!(factory, "Navigate", Navigate, robot.clone());
        let blackboard = Blackboard::create();
        let tree = factory
            .create_sync_tree_from_text(VACUUM_XML.to_string(), &blackboard)
            .expect("the vacuum's XML builds");
        VacuumBtrs {
            tree,
            blackboard,
            robot,
        }
    }

    /// Writes `robot`'s readings to the blackboard and the robot into the
    /// actions' handle, ticks the tree once (which halts a navigation that
    /// charge or vacuum preempt), and copies the robot back.
    #[inline]
    pub fn tick(&mut self, robot: &mut Robot) {
        let bb = &mut self.blackboard;
        bb.set("battery_low", robot.battery_low);
        bb.set("dirt", robot.dirt);
        *lock(&self.robot) = *robot;
        let status = self
            .tree
            .tick_once()
            .expect("the vacuum's tree ticks without error");
        debug_assert_ne!(status, NodeStatus::Failure);
        *robot = *lock(&self.robot);
    }
}

impl Default for VacuumBtrs {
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

    mod game {
        use super::super::GameBtrs;
        use crate::peers::check;

        #[test]
        fn decides_as_if_then_on_the_inputs() {
            let mut peer = GameBtrs::new();
            check::same_as_game_if_then(&check::game_inputs(), |e| peer.decide(e));
        }

        #[test]
        fn decides_as_if_then_on_the_grid() {
            let mut peer = GameBtrs::new();
            let grid = check::game_grid();
            check::same_as_game_if_then(&grid, |e| peer.decide(e));
            check::same_as_game_if_then(&grid, |e| peer.decide(e));
        }
    }

    mod vacuum {
        use super::super::VacuumBtrs;
        use crate::peers::check;
        use crate::scenarios::vacuum;
        use behaviortree_rs::basic_types::NodeStatus;

        #[test]
        fn ticks_as_the_state_machine_on_the_inputs() {
            let mut peer = VacuumBtrs::new();
            let cancelled = check::same_as_state_machine(&vacuum::inputs(), |r| peer.tick(r));
            assert!(cancelled > 10_000, "preemption is exercised: {cancelled}");
        }

        #[test]
        fn ticks_as_the_state_machine_on_the_script() {
            let mut peer = VacuumBtrs::new();
            let cancelled = check::same_as_state_machine(&check::vacuum_script(), |r| peer.tick(r));
            assert_eq!(cancelled, 3);
        }

        #[test]
        fn navigation_stays_running_in_the_tree() {
            let mut peer = VacuumBtrs::new();
            let mut robot = vacuum::Robot::default();
            for step in 1..=8 {
                peer.tick(&mut robot);
                assert_eq!(robot.route_left, 8 - step);
                let navigate = peer
                    .tree
                    .visit_nodes()
                    .find(|n| n.name() == "Navigate")
                    .expect("the tree has a navigation node");
                let expected = if step < 8 {
                    NodeStatus::Running
                } else {
                    // Reset by the fallback that succeeded with it.
                    NodeStatus::Idle
                };
                assert_eq!(navigate.status(), expected, "step {step}");
            }
        }
    }
}
