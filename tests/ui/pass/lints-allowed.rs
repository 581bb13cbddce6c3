// Every lint, allowed where it fires: on the node, on a parent, on the tree.
#![deny(deprecated)]
use bt::{Clock, bt};
use core::time::Duration;

struct W {
    ok: bool,
}
impl Clock for W {
    fn now(&self) -> Duration {
        Duration::ZERO
    }
}
impl W {
    fn go(&mut self) {}
}

bt! {
    #[allow(unmeetable_threshold)]
    tree Allowed(w: W) {
        parallel_all(max_failures = 4) {
            #[allow(unreachable_child)]
            fallback {
                always_success
                action(w.go())
            }
            #[allow(never_returns)]
            repeat(forever) { condition(w.ok) }
            #[allow(inert_halt)]
            timeout(1s) { condition(w.ok) }
            parallel(success = 2) { always_failure action(w.go()) }
        }
    }
}

fn main() {
    let _ = Allowed::new();
}
