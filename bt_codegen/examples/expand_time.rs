//! How long `expand` takes on generated trees, for a quick look before the
//! benchmarks: `cargo run --release -p bt_codegen --example expand_time -- 100 1000 10000`.
//!
//! Each tree mixes every control node, ten children per control node, with
//! conditions and actions as leaves.

use std::fmt::Write;
use std::time::Instant;

/// A tree of about `nodes` nodes.
fn generate(nodes: usize) -> String {
    fn node(budget: &mut usize, depth: usize, out: &mut String) {
        *budget = budget.saturating_sub(1);
        if *budget == 0 || depth > 5 {
            out.push_str(if budget.is_multiple_of(2) {
                "condition(c.ok) "
            } else {
                "action(c.go()) "
            });
            return;
        }
        const KINDS: [&str; 5] = [
            "sequence",
            "fallback",
            "reactive_sequence",
            "reactive_fallback",
            "sequence_with_memory",
        ];
        write!(out, "{} {{ ", KINDS[depth % KINDS.len()]).unwrap();
        for _ in 0..10 {
            if *budget == 0 {
                break;
            }
            node(budget, depth + 1, out);
        }
        out.push_str("} ");
    }
    let mut out = String::from("tree Big(c: Ctx) { sequence { ");
    let mut budget = nodes.max(2) - 1;
    while budget > 0 {
        node(&mut budget, 1, &mut out);
    }
    out.push_str("} }");
    out
}

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a node count"))
        .collect();
    let sizes = if sizes.is_empty() {
        vec![100, 1_000, 10_000]
    } else {
        sizes
    };
    for n in sizes {
        let text = generate(n);
        let runs = (100_000 / n).clamp(3, 1_000) as u32;
        let start = Instant::now();
        let mut out_bytes = 0;
        for _ in 0..runs {
            let tokens: proc_macro2::TokenStream = text.parse().expect("generated text lexes");
            out_bytes = bt_codegen::expand(tokens).to_string().len();
        }
        println!(
            "{n:>6} nodes: {:>10.2?} per expansion ({runs} runs), {out_bytes} bytes of Rust",
            start.elapsed() / runs
        );
    }
}
