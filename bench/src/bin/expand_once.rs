//! Expands one generated tree of the given size, for instruction counting:
//! `bash bench/instructions.sh expand` runs it under callgrind.

fn main() {
    let nodes: usize = std::env::args()
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(1_000);
    let tokens: proc_macro2::TokenStream = bt_bench::generated::tree_text("Big", nodes)
        .parse()
        .expect("generated text lexes");
    // rustc takes the output over; dropping it is not the macro's work.
    std::mem::forget(bt_codegen::expand(tokens));
}
