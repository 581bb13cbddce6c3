#![deny(deprecated)]
use bt::{Status, bt};

struct Drone;
impl Drone {
    fn climb(&mut self) -> Status {
        Status::Running
    }
    fn film(&mut self) -> Status {
        Status::Running
    }
}

bt! {
    tree Survey(d: Drone) {
        reactive_sequence {
            action(d.climb())
            action(d.film())
        }
    }
}

fn main() {
    Survey::new().tick(&mut Drone);
}
