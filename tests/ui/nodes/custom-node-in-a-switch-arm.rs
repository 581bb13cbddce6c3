use bt::{Child, Decorator, Status, bt};

struct Robot {
    mode: u8,
}
impl Robot {
    fn go(&mut self, _speed: u8) {}
}

struct Once;

impl Decorator<Robot> for Once {
    fn tick<K: Child<Robot>>(&mut self, robot: &mut Robot, child: &mut K) -> Status {
        child.tick(robot)
    }
}

bt! {
    tree Patrol(robot: Robot) {
        switch(robot.mode) {
            speed @ 1..=9 => decorator(Once) {
                action(robot.go(speed))
            }
            _ => always_failure
        }
    }
}

fn main() {}
