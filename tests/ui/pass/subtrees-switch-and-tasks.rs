//! Subtrees on a part of the context, a switch whose arms bind values, and
//! a task, together.
use bt::{Status, Ticks, bt};

#[derive(Clone, Copy)]
enum Order {
    Hold,
    Move { speed: u8 },
}

struct Arm {
    closed: bool,
}

struct Robot {
    order: Order,
    arm: Arm,
    moved: u32,
}

impl Robot {
    fn drive(&mut self, speed: u8) -> Status {
        self.moved += u32::from(speed);
        if self.moved > 5 { Status::Success } else { Status::Running }
    }
}

bt! {
    tree Grip(arm: Arm) {
        action(arm.closed = true)
    }
    tree Control(robot: Robot) {
        switch(robot.order) {
            Order::Hold => subtree(Grip, robot.arm)
            Order::Move { speed } if speed > 0 => sequence {
                task(Ticks::new(2))
                action(robot.drive(speed))
            }
            Order::Move { .. } => always_failure
        }
    }
}

fn main() {
    let mut robot = Robot { order: Order::Hold, arm: Arm { closed: false }, moved: 0 };
    let mut tree = Control::new();
    assert_eq!(tree.tick(&mut robot), Status::Success);
    assert!(robot.arm.closed);
    robot.order = Order::Move { speed: 3 };
    assert_eq!(tree.tick(&mut robot), Status::Running);
    assert_eq!(tree.tick(&mut robot), Status::Running);
    assert_eq!(tree.tick(&mut robot), Status::Success);
    robot.order = Order::Move { speed: 0 };
    assert_eq!(tree.tick(&mut robot), Status::Failure);
}
