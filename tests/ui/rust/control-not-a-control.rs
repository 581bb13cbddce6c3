use bt::bt;

struct Robot;
impl Robot {
    fn go(&mut self) {}
}

/// A control node by name, without the trait.
struct RoundRobin;

impl RoundRobin {
    fn new() -> Self {
        RoundRobin
    }
}

bt! {
    tree Patrol(robot: Robot) {
        control(RoundRobin::new()) {
            action(robot.go())
            action(robot.go())
        }
    }
}

fn main() {
    Patrol::new().tick(&mut Robot);
}
