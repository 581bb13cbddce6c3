//! The `bt!` procedural macro. All the work is in `bt_codegen`; this crate
//! only forwards, as proc-macro crates cannot be tested as libraries.

use proc_macro::TokenStream;

/// Compiles behavior trees written in the DSL into structs with a `tick`
/// method. See the `bt` crate's documentation for the syntax.
#[proc_macro]
pub fn bt(input: TokenStream) -> TokenStream {
    bt_codegen::expand(input.into()).into()
}
