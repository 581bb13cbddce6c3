use bt::bt;

struct Robot;
impl Robot {
    fn go(&mut self) {}
}

bt! {
    tree Patrol(robot: Robot) {
        sequence {
            control {
                action(robot.go())
            }
            decorator() {
                action(robot.go())
            }
        }
    }
}

fn main() {}
