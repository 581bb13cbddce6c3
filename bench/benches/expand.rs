//! Expansion cost: `bt_codegen::expand` on generated trees of 100, 1,000
//! and 10,000 nodes (what the macro does at compile time).
//! `cargo bench -p bt_bench --bench expand`; `report` prints the growth.
#![allow(missing_docs)] // criterion's macros define undocumented items

use criterion::{BatchSize, BenchmarkId, Criterion, black_box, criterion_group, criterion_main};

fn expand(c: &mut Criterion) {
    let mut g = c.benchmark_group("expand");
    g.sample_size(10);
    for nodes in [100, 1_000, 10_000] {
        let text = bt_bench::generated::tree_text("Big", nodes);
        let tokens: proc_macro2::TokenStream = text.parse().expect("generated text lexes");
        // Only `expand` itself is timed: the input's copy is made before and
        // the output is dropped after, as rustc takes the output over.
        g.bench_with_input(BenchmarkId::from_parameter(nodes), &tokens, |b, tokens| {
            b.iter_batched(
                || tokens.clone(),
                |t| black_box(bt_codegen::expand(t)),
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, expand);
criterion_main!(benches);
