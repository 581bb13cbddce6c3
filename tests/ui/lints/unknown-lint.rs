use bt::bt;

struct Npc;

bt! {
    #[allow(unreachable_kid)]
    tree Idle(npc: Npc) {
        always_success
    }
}

fn main() {}
