use bt::bt;

struct Robot;
impl Robot {
    fn go(&mut self) {}
}

fn round_robin() -> u8 {
    0
}

bt! {
    tree Patrol(robot: Robot) {
        control(round_robin()) {
            action(robot.go())
        }
    }
}

fn main() {}
