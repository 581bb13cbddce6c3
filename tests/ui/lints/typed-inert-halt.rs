#![deny(deprecated)]
use bt::bt;

struct Arm;
impl Arm {
    fn reach(&mut self) -> bool {
        true
    }
    fn stop(&mut self) {}
}

bt! {
    tree Grab(a: Arm) {
        #[on_halted(a.stop())]
        action(a.reach())
    }
}

fn main() {
    Grab::new().tick(&mut Arm);
}
