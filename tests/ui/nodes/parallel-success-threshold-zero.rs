use bt::{Status, bt};

struct Robot;

impl Robot {
    fn scan(&mut self) -> Status {
        Status::Running
    }
    fn drive(&mut self) -> Status {
        Status::Running
    }
}

bt! {
    tree Patrol(robot: Robot) {
        parallel(success = -3) {
            action(robot.scan())
            action(robot.drive())
        }
    }
}

fn main() {
    Patrol::new().tick(&mut Robot);
}
