use bt::{Status, bt};

trait Brain {
    fn low(&self) -> bool;
}

bt! {
    tree Guard<B: Brain>(b: B) {
        fallback {
            condition(!b.low())
            action(b.flee())
        }
    }
}

fn main() {
    struct Rabbit;
    impl Brain for Rabbit {
        fn low(&self) -> bool {
            true
        }
    }
    let _: Status = Guard::new().tick(&mut Rabbit);
}
