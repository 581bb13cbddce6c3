//! The `bt!` and `bt_file!` procedural macros. All the work is in
//! `bt_codegen`; this crate only forwards, as proc-macro crates cannot be
//! tested as libraries.

use proc_macro::TokenStream;

/// Compiles behavior trees written in the DSL into structs with a `tick`
/// method. See the `bt` crate's documentation for the syntax.
#[proc_macro]
pub fn bt(input: TokenStream) -> TokenStream {
    bt_codegen::expand(input.into()).into()
}

/// Compiles the trees of a `.bt` file, its path relative to the crate's
/// manifest directory: `bt_file!("trees/agent.bt")`.
#[proc_macro]
pub fn bt_file(input: TokenStream) -> TokenStream {
    let dir = std::env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default();
    bt_codegen::expand_file(input.into(), std::path::Path::new(&dir)).into()
}
