#![deny(deprecated)]
use bt::bt;

struct Team;
impl Team {
    fn scout(&mut self) -> bt::Status {
        bt::Status::Running
    }
}

bt! {
    tree Raid(t: Team) {
        parallel(success = 2, failure = 2) {
            always_success
            action(t.scout())
        }
    }
}

fn main() {
    Raid::new().tick(&mut Team);
}
