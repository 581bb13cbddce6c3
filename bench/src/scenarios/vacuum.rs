//! A robot vacuum whose navigation runs over several ticks and is preempted
//! by a low battery or by dirt: the scenario with running actions and
//! halting, against the hand-written state machine it replaces.

use crate::inputs::{Rng, STATES};
use bt::Status;
use bt_dynamic::{DynTree, Registry};

/// What the robot did this tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Doing {
    /// Nothing yet.
    #[default]
    None,
    /// Driving to the charger.
    Charge,
    /// Vacuuming a dirty spot.
    Vacuum,
    /// One step of the route.
    Navigate,
}

/// The robot, with the sensor readings of this tick.
#[derive(Clone, Copy, Debug, Default)]
pub struct Robot {
    /// Battery below the threshold.
    pub battery_low: bool,
    /// Dirt under the robot.
    pub dirt: bool,
    /// Steps left on the current route; 0 when no route is planned.
    pub route_left: u32,
    /// Routes abandoned because something preempted them.
    pub cancelled: u32,
    /// What it did.
    pub doing: Doing,
}

impl Robot {
    /// One step of navigation: plan a route of 8 steps, then walk it.
    #[inline]
    pub fn navigate(&mut self) -> Status {
        self.doing = Doing::Navigate;
        if self.route_left == 0 {
            self.route_left = 8;
        }
        self.route_left -= 1;
        if self.route_left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }

    /// Stops the motors and forgets the route.
    #[inline]
    pub fn cancel(&mut self) {
        self.route_left = 0;
        self.cancelled += 1;
    }
}

/// The sensor readings of one tick.
#[derive(Clone, Copy, Debug)]
pub struct Reading {
    /// Battery low.
    pub battery_low: bool,
    /// Dirt detected.
    pub dirt: bool,
}

/// [`STATES`] random readings: the battery is low one tick in ten, dirt one
/// tick in five, so routes run for a few ticks and are often preempted.
pub fn inputs() -> Vec<Reading> {
    let mut rng = Rng::new(0xc1ea);
    (0..STATES)
        .map(|_| Reading {
            battery_low: rng.below(10) == 0,
            dirt: rng.below(5) == 0,
        })
        .collect()
}

/// Applies a reading to the robot before a tick.
#[inline]
pub fn sense(robot: &mut Robot, r: Reading) {
    robot.battery_low = r.battery_low;
    robot.dirt = r.dirt;
}

/// The hand-written state machine: the route is the state; a preemption
/// cancels it.
#[inline]
pub fn state_machine(robot: &mut Robot) {
    if robot.battery_low || robot.dirt {
        if robot.route_left > 0 {
            robot.cancel();
        }
        robot.doing = if robot.battery_low {
            Doing::Charge
        } else {
            Doing::Vacuum
        };
    } else {
        let _ = robot.navigate();
    }
}

bt::bt_file!("trees/vacuum.bt");

/// The text of [`Vacuum`], which `bt_file!` compiles above and the
/// interpreter loads ([`dynamic`]): one text for both.
pub const TREE: &str = include_str!("../../trees/vacuum.bt");

/// The leaves of [`TREE`], by their text, for the interpreter.
pub fn registry() -> Registry<Robot> {
    Registry::new()
        .condition("robot.battery_low", |r: &Robot| r.battery_low)
        .condition("robot.dirt", |r: &Robot| r.dirt)
        .action("robot.doing = Doing::Charge", |r: &mut Robot| {
            r.doing = Doing::Charge
        })
        .action("robot.doing = Doing::Vacuum", |r: &mut Robot| {
            r.doing = Doing::Vacuum
        })
        .action("robot.navigate()", Robot::navigate)
        .action("robot.cancel()", Robot::cancel)
}

/// [`TREE`] loaded by the interpreter over [`registry`]: the same decisions as
/// [`Vacuum`], interpreted, its halts included.
pub fn dynamic() -> DynTree<Robot> {
    DynTree::load(TREE, &registry()).expect("the tree loads")
}

/// The same tree with boxed nodes that remember a running child, as a
/// hand-rolled BT with running actions must.
pub mod boxed {
    use super::{Doing, Robot};
    use bt::Status;

    /// A node with the three BT results and a halt.
    pub trait Node {
        /// Ticks the node.
        fn tick(&mut self, r: &mut Robot) -> Status;
        /// Halts the node if it is running.
        fn halt(&mut self, r: &mut Robot);
    }

    /// Re-checks children from the first every tick; halts a running later
    /// child when an earlier one decides.
    pub struct ReactiveFallback {
        /// The children.
        pub children: Vec<Box<dyn Node>>,
        /// The running child, if any.
        pub running: Option<usize>,
    }

    impl Node for ReactiveFallback {
        fn tick(&mut self, r: &mut Robot) -> Status {
            for i in 0..self.children.len() {
                match self.children[i].tick(r) {
                    Status::Failure | Status::Skipped => {}
                    s => {
                        if let Some(j) = self.running.filter(|&j| j != i) {
                            self.children[j].halt(r);
                        }
                        self.running = (s == Status::Running).then_some(i);
                        return s;
                    }
                }
            }
            self.running = None;
            Status::Failure
        }
        fn halt(&mut self, r: &mut Robot) {
            if let Some(j) = self.running.take() {
                self.children[j].halt(r);
            }
        }
    }

    /// A test and a move that finishes at once.
    pub struct Guarded(pub fn(&Robot) -> bool, pub Doing);

    impl Node for Guarded {
        fn tick(&mut self, r: &mut Robot) -> Status {
            if (self.0)(r) {
                r.doing = self.1;
                Status::Success
            } else {
                Status::Failure
            }
        }
        fn halt(&mut self, _: &mut Robot) {}
    }

    /// Navigation, cancelled when halted.
    pub struct Navigate;

    impl Node for Navigate {
        fn tick(&mut self, r: &mut Robot) -> Status {
            r.navigate()
        }
        fn halt(&mut self, r: &mut Robot) {
            r.cancel();
        }
    }

    /// The robot's tree.
    pub fn build() -> Box<dyn Node> {
        Box::new(ReactiveFallback {
            children: vec![
                Box::new(Guarded(|r| r.battery_low, Doing::Charge)),
                Box::new(Guarded(|r| r.dirt, Doing::Vacuum)),
                Box::new(Navigate),
            ],
            running: None,
        })
    }
}
