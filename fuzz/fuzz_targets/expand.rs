//! Feeds arbitrary text to the grammar and, where it lexes as Rust tokens,
//! to the code generator: neither may panic, hang or overflow the stack.
//!
//! `cargo +nightly fuzz run expand` from the repository root (see README).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    // The grammar alone, as `.bt` files reach it.
    let _ = bt_grammar::parse(text);
    // The whole macro, as `bt!` tokens reach it.
    if let Ok(tokens) = text.parse::<proc_macro2::TokenStream>() {
        let _ = bt_codegen::expand(tokens);
    }
});
