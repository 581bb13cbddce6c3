use bt::bt;

struct Ctx {
    ready: bool,
}

bt! {
    tree Lonely<'a, T: Clone>(c: Ctx) {
        condition(c.ready)
    }
}

fn main() {
    // The tree's API is there: the mistake is one error, at `T`.
    let _ = Lonely::new().tick(&mut Ctx { ready: true });
}
