use bt::{Ticks, bt};

struct Drone;

fn three_ticks() -> Ticks {
    Ticks::new(3)
}

bt! {
    tree Survey(drone: Drone) {
        task(three_ticks())
    }
}

fn main() {
    Survey::new().tick(&mut Drone);
}
