//! The imported trees compile with `bt::bt_file!` against the generated
//! Rust, and tick as BT.CPP's tutorials say they do.

use bt::Status;
use std::cell::RefCell;

thread_local! {
    /// What the leaves did, in order.
    static LOG: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

fn log(entry: impl Into<String>) {
    LOG.with(|l| l.borrow_mut().push(entry.into()));
}

fn take_log() -> Vec<String> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

/// BT.CPP's tutorial type, converted from text as `convertFromString` does.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Pose2D {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// Heading.
    pub theta: f64,
}

impl From<&str> for Pose2D {
    fn from(text: &str) -> Self {
        let v: Vec<f64> = text
            .split(';')
            .map(|p| p.trim().parse().unwrap_or(0.0))
            .collect();
        Pose2D {
            x: v[0],
            y: v[1],
            theta: v.get(2).copied().unwrap_or(0.0),
        }
    }
}

mod first_tree {
    use super::*;
    include!("generated/t01_first_tree.rs");
    bt::bt_file!("tests/generated/t01_first_tree.bt");

    impl Leaves for Blackboard {
        fn check_battery(&self) -> bool {
            log("battery ok");
            true
        }
        fn open_gripper(&mut self) -> Status {
            log("open");
            Status::Success
        }
        fn approach_object(&mut self) -> Status {
            log("approach");
            Status::Success
        }
        fn close_gripper(&mut self) -> Status {
            log("close");
            Status::Success
        }
    }

    #[test]
    fn ticks_every_leaf_in_order() {
        take_log();
        let mut tree = MainTree::new();
        assert_eq!(tree.tick(&mut Blackboard::default()), Status::Success);
        assert_eq!(take_log(), ["battery ok", "open", "approach", "close"]);
        let labels: Vec<&str> = MainTree::NODES.iter().map(|n| n.label).collect();
        assert_eq!(
            labels,
            [
                "root_sequence",
                "check_battery",
                "open_gripper",
                "approach_object",
                "close_gripper"
            ]
        );
    }
}

mod ports {
    use super::*;
    include!("generated/t02_ports.rs");
    bt::bt_file!("tests/generated/t02_ports.bt");

    impl Leaves for Blackboard {
        fn say_something(&mut self, message: &str) -> Status {
            log(message);
            Status::Success
        }
        fn think_what_to_say(&mut self, text: Output<String>) -> Status {
            *text(self) = "The answer is 42".into();
            Status::Success
        }
    }

    #[test]
    fn an_output_port_is_read_by_a_later_input() {
        take_log();
        let mut bb = Blackboard::default();
        assert_eq!(MainTree::new().tick(&mut bb), Status::Success);
        assert_eq!(take_log(), ["hello", "The answer is 42"]);
        assert_eq!(bb.the_answer, "The answer is 42");
    }
}

mod generic_ports {
    use super::*;
    /// The tutorial's other type.
    pub type Position2D = Pose2D;
    include!("generated/t03_generic_ports.rs");
    bt::bt_file!("tests/generated/t03_generic_ports.bt");

    impl Leaves for Blackboard {
        fn calculate_goal(&mut self, goal: Output<Position2D>) -> Status {
            *goal(self) = Pose2D {
                x: 1.1,
                y: 2.3,
                theta: 0.0,
            };
            Status::Success
        }
        fn print_target(&mut self, target: Position2D) -> Status {
            log(format!("{} {}", target.x, target.y));
            Status::Success
        }
    }

    #[test]
    fn typed_keys_pass_between_leaves_and_scripts() {
        take_log();
        let mut bb = Blackboard {
            GoalPosition: Pose2D::default(),
            OtherGoal: Pose2D::default(),
        };
        assert_eq!(MainTree::new().tick(&mut bb), Status::Success);
        assert_eq!(take_log(), ["1.1 2.3", "-1 3"]);
    }
}

mod reactive {
    use super::*;
    include!("generated/t04_reactive.rs");
    bt::bt_file!("tests/generated/t04_reactive.bt");

    impl Leaves for Blackboard {
        fn BatteryOK(&self) -> bool {
            true
        }
        fn say_something(&mut self, message: &str) -> Status {
            log(message);
            Status::Success
        }
        fn move_base(&mut self, goal: Pose2D) -> Status {
            log(format!("move to {}", goal.theta));
            Status::Success
        }
    }

    #[test]
    fn the_mission_runs() {
        take_log();
        assert_eq!(MainTree::new().tick(&mut Blackboard {}), Status::Success);
        assert_eq!(
            take_log(),
            ["mission started...", "move to 3", "mission completed!"]
        );
    }
}

mod subtrees {
    use super::*;
    include!("generated/t05_subtrees.rs");
    bt::bt_file!("tests/generated/t05_subtrees.bt");

    impl Leaves for Blackboard {
        fn is_door_closed(&self) -> bool {
            true
        }
        fn pass_through_door(&mut self) -> Status {
            log("pass");
            Status::Success
        }
        fn open_door(&mut self) -> Status {
            log("open");
            Status::Failure
        }
        fn pick_lock(&mut self) -> Status {
            log("pick");
            Status::Failure
        }
        fn smash_door(&mut self) -> Status {
            log("smash");
            Status::Success
        }
    }

    #[test]
    fn a_locked_door_is_picked_five_times_then_smashed() {
        take_log();
        assert_eq!(MainTree::new().tick(&mut Blackboard {}), Status::Success);
        let mut expected = vec!["open"];
        expected.extend(["pick"; 5]);
        expected.extend(["smash", "pass"]);
        assert_eq!(take_log(), expected);
    }
}

mod remapping {
    use super::*;
    include!("generated/t06_remapping.rs");
    bt::bt_file!("tests/generated/t06_remapping.bt");

    impl Leaves for Blackboard {
        fn say_something(&mut self, message: &str) -> Status {
            log(message);
            Status::Success
        }
        fn move_base(&mut self, goal: Pose2D) -> Status {
            log(format!("move to {};{};{}", goal.x, goal.y, goal.theta));
            Status::Success
        }
    }

    #[test]
    fn the_subtree_reads_and_writes_the_callers_keys() {
        take_log();
        let mut bb = Blackboard {
            move_goal: Pose2D::default(),
            move_result: String::new(),
        };
        assert_eq!(MainTree::new().tick(&mut bb), Status::Success);
        assert_eq!(take_log(), ["move to 1;2;3", "goal reached"]);
    }
}

mod every_node {
    use super::*;
    use std::time::Duration;
    include!("generated/every_node.rs");
    // Every node BT.CPP has, in trees whose oddities the lints find.
    bt::bt_file!(
        "tests/generated/every_node.bt",
        allow(unmeetable_threshold, unreachable_child, never_returns)
    );

    thread_local! {
        static NOW: std::cell::Cell<Duration> = const { std::cell::Cell::new(Duration::ZERO) };
    }

    impl bt::Clock for Blackboard {
        fn now(&self) -> Duration {
            NOW.with(|n| n.get())
        }
    }

    impl Leaves for Blackboard {
        fn charge(&mut self, level: i64) -> Status {
            log(format!("charge {level}"));
            Status::Success
        }
        fn is_safe(&self) -> bool {
            true
        }
        fn patrol(&mut self, speed: f64, laps: u64) -> Status {
            log(format!("patrol {speed} {laps}"));
            Status::Success
        }
        fn log(&mut self, text: &str, done: Output<bool>) -> Status {
            log(text);
            *done(self) = true;
            Status::Success
        }
    }

    #[test]
    fn compiles_and_ticks() {
        take_log();
        let mut bb = Blackboard {
            armed: true,
            battery: 50,
            mode: "patrol".into(),
            laps: 2,
            speed: 2.5,
            ..Blackboard::default()
        };
        let mut tree = Everything::new();
        // PAR-2: with one child failed, "all three succeed" can no longer be reached.
        assert_eq!(tree.tick(&mut bb), Status::Failure);
        assert_eq!(take_log(), ["charge 50", "patrol 1.5 3", "patrol 2.5 2"]);
        assert_eq!(Everything::NODES.len(), Everything::NODE_COUNT);
    }
}

mod exported_npc {
    use super::*;

    /// The enum export named in the tree's model: the switch matches its variants.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Mood {
        /// Shouts.
        Angry,
        /// Does nothing.
        Calm,
        /// The default arm.
        Tired,
    }

    /// The part of the context the subtree ran on; import makes it a field.
    #[derive(Debug, Default)]
    pub struct Inventory;

    include!("generated/exported_npc.rs");
    bt::bt_file!("tests/generated/exported_npc.bt");

    impl Leaves for Blackboard {
        fn shout(&mut self, text: &str) -> Status {
            log(format!("shout {text}"));
            Status::Success
        }
        fn sigh(&mut self) -> Status {
            log("sigh");
            Status::Success
        }
        fn cheer(&mut self, times: i64) {
            log(format!("cheer {times}"));
        }
        fn stop(&mut self) {
            log("stop");
        }
        fn patrol(&mut self) -> Status {
            log("patrol");
            if self.slot < 0 {
                Status::Running
            } else {
                Status::Success
            }
        }
        fn use_item(&mut self, slot: i64) -> Status {
            log(format!("use {slot}"));
            Status::Success
        }
    }

    fn npc(mood_code: i64, mood: Mood, slot: i64) -> Blackboard {
        Blackboard {
            inventory: Inventory,
            mood,
            mood_code,
            slot,
        }
    }

    #[test]
    fn integer_and_enum_switches_pick_their_arms() {
        take_log();
        let mut tree = Npc::new();
        assert_eq!(tree.tick(&mut npc(1, Mood::Angry, 4)), Status::Success);
        assert_eq!(
            take_log(),
            ["shout grr", "shout angry", "patrol", "cheer 2", "use 4"]
        );
        assert_eq!(tree.tick(&mut npc(2, Mood::Calm, 1)), Status::Success);
        assert_eq!(take_log(), ["sigh", "patrol", "cheer 2", "use 1"]);
        // The default arms: any other integer, any other variant.
        assert_eq!(tree.tick(&mut npc(7, Mood::Tired, 1)), Status::Failure);
        assert!(take_log().is_empty());
    }

    #[test]
    fn the_halted_hook_runs_when_the_running_action_is_halted() {
        take_log();
        let mut tree = Npc::new();
        let mut bb = npc(0, Mood::Calm, -1);
        assert_eq!(tree.tick(&mut bb), Status::Running);
        tree.halt(&mut bb);
        assert_eq!(take_log(), ["patrol", "stop"]);
        // The subtree's place came back as a field of its type.
        let Inventory = bb.inventory;
        // Labels are the ones the XML gave, and only those.
        let labelled: Vec<&str> = Npc::NODES
            .iter()
            .filter(|n| n.labelled)
            .map(|n| n.label)
            .collect();
        assert_eq!(labelled, ["calm down"]);
    }
}

/// Custom controls and decorators from the model: the `.bt` builds them
/// with `Type::new(ports)`, which the generated `NewType` traits declare and
/// the types here implement.
mod custom_nodes {
    use super::*;
    use bt::{Child, Children, Control, Decorator};
    include!("generated/custom_nodes.rs");
    bt::bt_file!("tests/generated/custom_nodes.bt");

    /// Ticks its children in turn, one a tick.
    pub struct Turns {
        next: usize,
    }

    impl NewTurns for Turns {
        fn new() -> Self {
            Turns { next: 0 }
        }
    }

    impl Control<Blackboard> for Turns {
        fn tick<K: Children<Blackboard>>(&mut self, b: &mut Blackboard, kids: &mut K) -> Status {
            let status = kids.tick(self.next, b);
            if status != Status::Running {
                self.next = (self.next + 1) % kids.len();
            }
            status
        }
    }

    /// Keeps the rate it was built with.
    pub struct Throttle {
        hz: f64,
    }

    impl NewThrottle for Throttle {
        fn new(hz: f64) -> Self {
            Throttle { hz }
        }
    }

    impl Decorator<Blackboard> for Throttle {
        fn tick<K: Child<Blackboard>>(&mut self, b: &mut Blackboard, child: &mut K) -> Status {
            log(format!("throttle {}", self.hz));
            child.tick(b)
        }
    }

    /// Its first child, then on failure its second and the first again, up
    /// to `number_of_retries` times (nav2's `RecoveryNode`, simplified).
    pub struct Retrying {
        retries: i64,
    }

    impl NewRetrying for Retrying {
        fn new(number_of_retries: i64) -> Self {
            Retrying {
                retries: number_of_retries,
            }
        }
    }

    impl Control<Blackboard> for Retrying {
        fn tick<K: Children<Blackboard>>(&mut self, b: &mut Blackboard, kids: &mut K) -> Status {
            for _ in 0..=self.retries {
                match kids.tick(0, b) {
                    Status::Failure => {
                        kids.tick(1, b);
                    }
                    other => return other,
                }
            }
            Status::Failure
        }
    }

    /// Reads its target through the accessor it was given, and writes
    /// whether its child reached it; the ports without a default are
    /// optional, as in BT.CPP.
    pub struct Follow {
        target: Option<Input<Pose2D>>,
        distance: f64,
        reached: Option<Output<bool>>,
    }

    impl NewFollow for Follow {
        fn new(
            target: Option<Input<Pose2D>>,
            distance: f64,
            reached: Option<Output<bool>>,
        ) -> Self {
            Follow {
                target,
                distance,
                reached,
            }
        }
    }

    impl Decorator<Blackboard> for Follow {
        fn tick<K: Child<Blackboard>>(&mut self, b: &mut Blackboard, child: &mut K) -> Status {
            let Some(target) = self.target.map(|t| t(b).clone()) else {
                return Status::Failure;
            };
            log(format!(
                "follow {};{} within {}",
                target.x, target.y, self.distance
            ));
            let status = child.tick(b);
            if let Some(reached) = self.reached {
                *reached(b) = status == Status::Success;
            }
            status
        }
    }

    impl Leaves for Blackboard {
        fn scan(&mut self, range: Output<f64>) -> Status {
            *range(self) = 7.5;
            log("scan");
            Status::Success
        }
        fn move_to(&mut self, goal: Pose2D, speed: Option<f64>) -> Status {
            log(format!("move to {};{} at {speed:?}", goal.x, goal.y));
            if speed.is_some() {
                Status::Failure
            } else {
                Status::Success
            }
        }
        fn clear_costmap(&mut self) -> Status {
            log("clear");
            Status::Success
        }
    }

    #[test]
    fn custom_nodes_get_their_ports_and_run_their_children() {
        take_log();
        let mut b = Blackboard {
            goal: Pose2D::from("1;2"),
            range: 0.0,
            reached: false,
        };
        let mut tree = Patrol::new();
        assert_eq!(tree.tick(&mut b), Status::Success);
        assert_eq!(take_log(), ["throttle 2.5", "scan"]);
        assert_eq!(b.range, 7.5);
        // The retries: the first child fails each time, the second clears.
        assert_eq!(tree.tick(&mut b), Status::Failure);
        let mut expected = Vec::new();
        for _ in 0..4 {
            expected.extend(["move to 1;2 at Some(0.5)", "clear"]);
        }
        assert_eq!(take_log(), expected);
        assert_eq!(tree.tick(&mut b), Status::Success);
        assert_eq!(take_log(), ["follow 1;2 within 1.5", "move to 1;2 at None"]);
        assert!(b.reached);
        assert_eq!(Patrol::NODES[0].type_name, Some("Turns"));
    }
}
