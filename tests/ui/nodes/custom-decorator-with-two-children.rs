use bt::{Child, Decorator, Status, bt};

struct Robot;
impl Robot {
    fn go(&mut self) {}
    fn stop(&mut self) {}
}

struct Once;

impl Decorator<Robot> for Once {
    fn tick<K: Child<Robot>>(&mut self, robot: &mut Robot, child: &mut K) -> Status {
        child.tick(robot)
    }
}

bt! {
    tree Patrol(robot: Robot) {
        decorator(Once) {
            action(robot.go())
            action(robot.stop())
        }
    }
}

fn main() {}
