//! Writes `trees/generated.bt`, the 1,000-node benchmark tree:
//! `cargo run -p bt_bench --bin generate`.

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/trees/generated.bt");
    std::fs::write(path, bt_bench::generated::tree_text("Generated", 1000))
        .expect("write the tree");
    println!("wrote {path}");
}
