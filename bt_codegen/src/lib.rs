//! The code generator behind the `bt!` macro, as a plain library on
//! `proc_macro2`, so it can be tested and benchmarked without rustc.
//!
//! The phases, each in its own module: [`SourceMap::render`] turns tokens into
//! text while remembering every token's byte range; `bt_grammar` parses and
//! validates the text; `lower` numbers the nodes and takes each Rust fragment
//! back as the user's own tokens; `emit` writes the tree's struct and code.
//!
//! ```
//! let tokens: proc_macro2::TokenStream =
//!     "tree Guard(ctx: World) { fallback { condition(ctx.safe) action(ctx.hide()) } }".parse().unwrap();
//! let rust = bt_codegen::expand(tokens).to_string();
//! assert!(rust.contains("struct Guard"));
//! assert!(!rust.contains("compile_error"));
//! ```

mod diagnostics;
mod emit;
mod lower;
mod source_map;

pub use source_map::SourceMap;

use proc_macro2::TokenStream;

/// Expands the body of a `bt! { ... }` invocation into Rust items.
///
/// Never panics on user input: every mistake becomes a `compile_error!` at
/// the offending tokens, and each tree with a mistake still gets its struct
/// and API as a stub, so the rest of the user's code type-checks.
pub fn expand(input: TokenStream) -> TokenStream {
    let map = SourceMap::render(input);
    let parsed = bt_grammar::parse(map.text());
    let mut errors: Option<syn::Error> = None;
    let mut push = |e: syn::Error| match &mut errors {
        Some(all) => all.combine(e),
        None => errors = Some(e),
    };
    for e in &parsed.errors {
        push(diagnostics::error(&map, e));
    }
    let mut out = TokenStream::new();
    for tree in &parsed.file.trees {
        let lowered = tree
            .root
            .as_ref()
            .map(|root| lower::lower(tree, root, &map));
        match lowered {
            Some(Ok(t)) => out.extend(emit::tree(&t)),
            Some(Err(e)) => {
                push(e);
                out.extend(diagnostics::stub(&map, tree));
            }
            None => out.extend(diagnostics::stub(&map, tree)),
        }
    }
    if let Some(e) = errors {
        out.extend(e.to_compile_error());
    }
    out
}
