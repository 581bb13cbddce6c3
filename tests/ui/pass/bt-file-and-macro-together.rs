//! A tree from `bt!` calls one it defines next to it, by path through a module.
mod trees {
    use bt::{Status, bt};

    pub struct Ctx {
        pub n: u32,
    }

    bt! {
        pub tree Count(c: Ctx) {
            action({ c.n += 1; Status::Success })
        }
    }
}

bt::bt! {
    tree Twice(c: trees::Ctx) {
        sequence {
            subtree(trees::Count)
            subtree(crate::trees::Count)
        }
    }
}

fn main() {
    let mut c = trees::Ctx { n: 0 };
    assert_eq!(Twice::new().tick(&mut c), bt::Status::Success);
    assert_eq!(c.n, 2);
}
