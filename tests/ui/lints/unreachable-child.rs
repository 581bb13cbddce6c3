#![deny(deprecated)]
use bt::bt;

struct Npc {
    scared: bool,
}
impl Npc {
    fn fight(&mut self) {}
}

bt! {
    tree Brawler(npc: Npc) {
        fallback {
            force_success { condition(npc.scared) }
            action(npc.fight())
        }
    }
}

fn main() {
    Brawler::new().tick(&mut Npc { scared: true });
}
