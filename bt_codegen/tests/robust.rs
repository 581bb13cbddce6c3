//! No panics, no hangs, no stack overflows: huge and deep inputs give a
//! clear error quickly, and any input gives tokens back.

use proc_macro2::TokenStream;

fn expand_text(text: &str) -> String {
    let tokens: TokenStream = text.parse().expect("test input lexes");
    bt_codegen::expand(tokens).to_string()
}

/// Runs `f` on a thread with a large stack: building and dropping a token
/// tree 10,000 groups deep is recursive in proc-macro2 itself.
fn with_big_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn nesting_ten_thousand_levels_is_a_clear_error() {
    with_big_stack(|| {
        let depth = 10_000;
        let text = format!(
            "tree Deep(c: Ctx) {{ {} action(c.go()) {} }}",
            "inverter { ".repeat(depth),
            "} ".repeat(depth)
        );
        let out = expand_text(&text);
        assert!(
            out.contains("nested more than 256 brackets deep"),
            "{}",
            &out[..out.len().min(300)]
        );
    });
}

#[test]
fn nesting_within_the_limit_compiles() {
    let depth = 100;
    let text = format!(
        "tree Deep(c: Ctx) {{ {} action(c.go()) {} }}",
        "inverter { ".repeat(depth),
        "} ".repeat(depth)
    );
    let out = expand_text(&text);
    assert!(
        !out.contains("compile_error"),
        "{}",
        &out[..out.len().min(300)]
    );
    assert!(out.contains("__bt_halt_100"));
}

#[test]
fn a_hundred_thousand_leaves_is_a_clear_error() {
    let leaves = "action(c.go()) ".repeat(100_000);
    let text = format!("tree Wide(c: Ctx) {{ sequence {{ {leaves} }} }}");
    let out = expand_text(&text);
    assert!(
        out.contains("tree `Wide` has 100001 nodes, more than the 16384 a tree may have"),
        "{}",
        &out[..300]
    );
    // The tree still gets its API as a stub, so its uses do not cascade.
    assert!(out.contains("struct Wide"));
}
