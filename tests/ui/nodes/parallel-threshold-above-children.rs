use bt::bt;

struct Drone;

bt! {
    tree Survey(drone: Drone) {
        parallel(success = 3) {
            always_success
            always_success
        }
    }
}

fn main() {}
