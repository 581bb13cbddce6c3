use bt::{Status, bt};

trait Brain {
    fn ready(&self) -> bool;
}

bt! {
    // The parent's `B` is only a `Brain`; the subtree asks for `Clone` too.
    tree Top<B: Brain>(b: B) {
        sequence {
            condition(b.ready())
            subtree(Copycat)
        }
    }
    tree Copycat<B: Brain + Clone>(b: B) {
        action({ let _twin = b.clone(); Status::Success })
    }
}

fn main() {}
