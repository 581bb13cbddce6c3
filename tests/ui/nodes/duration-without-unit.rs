use bt::bt;

struct Drone;

bt! {
    tree Survey(drone: Drone) {
        timeout(250) {
            always_success
        }
    }
}

fn main() {}
