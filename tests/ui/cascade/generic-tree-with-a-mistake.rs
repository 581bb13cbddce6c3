// A generic tree with a mistake still gets its whole API, generics and
// all: each mistake below is one error, and the uses in `main` none.
use bt::{Status, bt};

trait Brain {
    fn low(&self) -> bool;
}

struct Rabbit;

impl Brain for Rabbit {
    fn low(&self) -> bool {
        true
    }
}

struct World<'w> {
    hp: &'w mut u32,
}

bt! {
    // The grammar cannot read this block: the header is found by scanning.
    tree Guard<B: Brain>(b: B) where B: 'static {
        fallback {
            condition(!b.low()),
        }
    }
}

bt! {
    // This one reads, but a node is misspelt.
    tree Medic<'w>(w: World<'w>) {
        retyr(3) {
            condition(*w.hp > 5)
        }
    }
}

fn main() {
    let _: Status = Guard::new().tick(&mut Rabbit);
    let mut hp = 1;
    let _: Status = Medic::new().tick(&mut World { hp: &mut hp });
}
