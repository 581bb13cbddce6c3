bt::bt_file!("tests/trees/no-such-file.bt");

fn main() {}
