//! After a mistake in a tree, every item of the generated API still exists:
//! the mistake is the only error.
use bt::{Recorder, Status, Stats, bt};

struct Npc {
    hp: u32,
}

impl Npc {
    fn attack(&mut self) -> Status {
        Status::Running
    }
}

bt! {
    tree Brain(npc: Npc) {
        retyr(3) {
            action(npc.attack())
        }
    }
    tree Outer(npc: Npc) {
        subtree(Brain)
    }
}

fn main() {
    let mut npc = Npc { hp: 3 };
    let _ = npc.hp;
    const EMPTY: Brain = Brain::new();
    let mut brain = Brain::default();
    let _ = format!("{brain:?} {EMPTY:?}");
    let _: usize = Brain::NODE_COUNT;
    let _: &[bt::NodeInfo] = Brain::NODES;
    let mut rec: Recorder<{ Brain::NODE_COUNT }> = Brain::recorder();
    let _: Status = brain.tick(&mut npc);
    let _: Status = brain.tick_with(&mut npc, &mut rec);
    let _: Status = brain.tick_exactly_once(&mut npc);
    brain.halt(&mut npc);
    brain.halt_with(&mut npc, &mut Stats::<{ Brain::NODE_COUNT }>::new());
    // The trait's side, as generic code uses it.
    fn drive<C, T: bt::Tree<C>>(tree: &mut T, ctx: &mut C) -> Status {
        let _ = T::NODES.len();
        let s = tree.tick(ctx);
        tree.halt(ctx);
        s
    }
    let _ = drive(&mut brain, &mut npc);
    let _ = Outer::new().tick(&mut npc);
}
