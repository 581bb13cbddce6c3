#![deny(deprecated)]
use bt::bt;

struct Npc;
impl Npc {
    fn flee(&mut self) {}
    fn fight(&mut self) {}
}

bt! {
    tree Brawler(npc: Npc) {
        fallback {
            force_success { action(npc.flee()) }
            action(npc.fight())
        }
    }
}

fn main() {
    Brawler::new().tick(&mut Npc);
}
