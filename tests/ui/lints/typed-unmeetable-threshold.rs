#![deny(deprecated)]
use bt::bt;

struct Lamp;
impl Lamp {
    // Returns `()`: can never fail.
    fn blink(&mut self) {}
}

bt! {
    tree Blink(l: Lamp) {
        parallel(success = 1, failure = 1) {
            action(l.blink())
            action(l.blink())
        }
    }
}

fn main() {
    Blink::new().tick(&mut Lamp);
}
