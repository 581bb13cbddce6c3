#![deny(deprecated)]
use bt::bt;

struct Drone {
    clock: bt::ManualClock,
}
impl bt::Clock for Drone {
    fn now(&self) -> core::time::Duration {
        self.clock.now()
    }
}

bt! {
    tree Survey(d: Drone) {
        reactive_sequence {
            task(bt::Wait::ms(100))
            task(bt::Wait::ms(200))
        }
    }
}

fn main() {
    Survey::new().tick(&mut Drone { clock: bt::ManualClock::default() });
}
