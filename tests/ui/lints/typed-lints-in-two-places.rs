#![deny(deprecated)]
// Two typed lint sites far apart in one tree, with actions before each:
// each is found by the constant analysis of its own part of the tree, and
// the quiet part in between (whose last child may run) stays quiet.
use bt::bt;

struct Npc;
impl Npc {
    // Returns `()`: always succeeds.
    fn flee(&mut self) {}
    fn fight(&mut self) -> bool {
        true
    }
    fn patrol(&mut self) -> bt::Status {
        bt::Status::Running
    }
}

bt! {
    tree Brawler(npc: Npc) {
        sequence {
            action(npc.patrol())
            fallback {
                action(npc.flee())
                action(npc.fight())
            }
            fallback {
                action(npc.fight())
                action(npc.patrol())
            }
            action(npc.patrol())
            reactive_sequence {
                action(npc.fight())
                fallback {
                    action(npc.flee())
                    action(npc.patrol())
                }
            }
        }
    }
}

fn main() {
    Brawler::new().tick(&mut Npc);
}
