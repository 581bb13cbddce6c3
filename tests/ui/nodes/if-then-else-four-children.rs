use bt::bt;

struct Drone;

bt! {
    tree Survey(drone: Drone) {
        if_then_else {
            always_success
            always_success
            always_failure
            always_failure
        }
    }
}

fn main() {}
