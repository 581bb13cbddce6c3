#![deny(deprecated)]
use bt::{Clock, bt};
use core::time::Duration;

struct Door {
    open: bool,
}
impl Clock for Door {
    fn now(&self) -> Duration {
        Duration::ZERO
    }
}
impl Door {
    fn beep(&mut self) {}
}

bt! {
    tree Check(d: Door) {
        sequence {
            timeout(2s) { condition(d.open) }
            #[on_halted(d.beep())]
            condition(d.open)
        }
    }
}

fn main() {
    Check::new().tick(&mut Door { open: true });
}
