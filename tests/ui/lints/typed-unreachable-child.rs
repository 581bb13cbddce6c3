#![deny(deprecated)]
use bt::bt;

struct Npc;
impl Npc {
    // Returns `()`: always succeeds.
    fn flee(&mut self) {}
    fn fight(&mut self) -> bool {
        true
    }
}

bt! {
    tree Brawler(npc: Npc) {
        fallback {
            action(npc.flee())
            action(npc.fight())
        }
    }
}

fn main() {
    Brawler::new().tick(&mut Npc);
}
