use bt::bt;

struct Door;
impl Door {
    // A `bool` can fail but never run: `retry(forever)` tries again at once.
    fn open(&mut self) -> bool {
        false
    }
}

bt! {
    tree Knock(d: Door) {
        retry(forever) {
            action(d.open())
        }
    }
}

fn main() {
    Knock::new().tick_exactly_once(&mut Door);
}
