use bt::{Status, bt};

struct Drone;

impl Drone {
    fn survey(&mut self) -> Status {
        Status::Running
    }
}

bt! {
    tree Survey(drone: Drone) {
        timeout(2s) {
            action(drone.survey())
        }
    }
}

fn main() {
    Survey::new().tick(&mut Drone);
}
