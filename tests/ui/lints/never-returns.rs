use bt::bt;

struct Sensor {
    ok: bool,
}

bt! {
    tree Watch(s: Sensor) {
        repeat(forever) {
            condition(s.ok)
        }
    }
}

fn main() {
    Watch::new().tick_exactly_once(&mut Sensor { ok: true });
}
