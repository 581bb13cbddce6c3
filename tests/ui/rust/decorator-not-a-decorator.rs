use bt::{Children, Control, Status, bt};

struct Robot;
impl Robot {
    fn go(&mut self) {}
}

/// A control node, given where a decorator goes.
struct RoundRobin;

impl Control<Robot> for RoundRobin {
    fn tick<K: Children<Robot>>(&mut self, robot: &mut Robot, children: &mut K) -> Status {
        children.tick(0, robot)
    }
}

bt! {
    tree Patrol(robot: Robot) {
        decorator(RoundRobin) {
            action(robot.go())
        }
    }
}

fn main() {
    Patrol::new().tick(&mut Robot);
}
