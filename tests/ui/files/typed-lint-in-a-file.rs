//! A lint that hangs on an action's type, in a `.bt` file: the span can only
//! be the `bt_file!` argument, so the note names the file, line and column.
#![deny(deprecated)]

struct Npc;
impl Npc {
    // Returns `()`: always succeeds, so the fallback never tries `fight`.
    fn flee(&mut self) {}
    fn fight(&mut self) {}
}

// trybuild builds this in target/tests/trybuild/bt, four levels below the root.
bt::bt_file!("../../../../tests/ui/files/trees/typed-lint.bt");

fn main() {
    Brawler::new().tick(&mut Npc);
}
