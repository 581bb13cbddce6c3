use bt::bt;

struct Drone;

struct Scan;

impl Scan {
    fn new() -> Self {
        Scan
    }
}

bt! {
    tree Survey(drone: Drone) {
        task(Scan::new())
    }
}

fn main() {
    Survey::new().tick(&mut Drone);
}
