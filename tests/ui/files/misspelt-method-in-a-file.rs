//! A Rust error inside a `.bt` file's fragment: the span can only be the
//! `bt_file!` argument, so the message names the file, line and column.
use bt::Status;

struct Npc {
    alert: bool,
}

impl Npc {
    fn shout(&mut self) -> Status {
        Status::Success
    }
}

// trybuild builds this in target/tests/trybuild/bt, four levels below the root.
bt::bt_file!("../../../../tests/ui/files/trees/misspelt-method.bt");

fn main() {
    let mut npc = Npc { alert: true };
    npc.shout();
    Guard::new().tick(&mut npc);
}
