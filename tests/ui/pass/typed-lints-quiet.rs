//! The lints that hang on the actions' types are quiet where the types are
//! right, and `#[allow(..)]` silences them where they are not.
#![deny(deprecated)]
use bt::{Status, bt};

struct Npc;
impl Npc {
    fn flee(&mut self) -> bool {
        false
    }
    fn fight(&mut self) {}
    fn walk(&mut self) -> Status {
        Status::Running
    }
    fn stop(&mut self) {}
}

bt! {
    tree Quiet(npc: Npc) {
        sequence {
            // A `bool` can fail: the fallback goes on to `fight`.
            fallback { action(npc.flee()) action(npc.fight()) }
            // A `Status` can run: the loop waits, and the hook can run.
            repeat(forever) { #[on_halted(npc.stop())] action(npc.walk()) }
        }
    }
    tree Allowed(npc: Npc) {
        sequence {
            #[allow(unreachable_child)]
            fallback { action(npc.fight()) action(npc.flee()) }
            #[allow(never_returns)]
            retry(2) { #[allow(inert_halt)] #[on_halted(npc.stop())] action(npc.flee()) }
        }
    }
}

fn main() {
    Quiet::new().tick_exactly_once(&mut Npc);
    Allowed::new().tick(&mut Npc);
}
