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
mod file_source;
mod limits;
mod lower;
mod source_map;

pub use source_map::{Source, SourceMap};

use proc_macro2::TokenStream;

/// Expands the body of a `bt! { ... }` invocation into Rust items.
///
/// Never panics on user input: every mistake becomes a `compile_error!` at
/// the offending tokens, and each tree with a mistake still gets its struct
/// and API as a stub, so the rest of the user's code type-checks.
pub fn expand(input: TokenStream) -> TokenStream {
    if let Err(e) = limits::check_depth(&input) {
        return e.to_compile_error();
    }
    let map = SourceMap::render(input.clone());
    generate(&map, Some(&input))
}

/// Expands `bt_file!("path")`: the trees of a `.bt` file, the path relative
/// to `manifest_dir` (the crate's `CARGO_MANIFEST_DIR`). Errors name the
/// file, line and column and show the line; the output includes the file
/// with `include_str!`, so cargo rebuilds when it changes.
pub fn expand_file(input: TokenStream, manifest_dir: &std::path::Path) -> TokenStream {
    match file_source::FileSource::open(input, manifest_dir) {
        Ok(file) => {
            let mut out = generate(&file, None);
            out.extend(file.track());
            out
        }
        Err(e) => e.to_compile_error(),
    }
}

/// Parses, lowers and emits every tree of `source`; `tokens` are the macro's
/// input, scanned for tree headers when the text does not parse at all.
fn generate(source: &dyn Source, tokens: Option<&TokenStream>) -> TokenStream {
    let parsed = bt_grammar::parse(source.text());
    let mut errors: Option<syn::Error> = None;
    let mut push = |e: syn::Error| match &mut errors {
        Some(all) => all.combine(e),
        None => errors = Some(e),
    };
    for e in &parsed.errors {
        push(diagnostics::error(source, e));
    }
    let mut out = TokenStream::new();
    let stub = |tree| {
        diagnostics::Header::of(source, tree)
            .map(|h| diagnostics::stub(&h))
            .unwrap_or_default()
    };
    let mut names = std::collections::HashSet::new();
    for tree in &parsed.file.trees {
        // A second tree of one name is an error already; emitting it too
        // would add rustc's "defined multiple times".
        if !names.insert(tree.name.text.as_str()) {
            continue;
        }
        let lowered = tree
            .root
            .as_ref()
            .map(|root| lower::lower(tree, root, source));
        match lowered {
            Some(Ok(t)) => out.extend(emit::tree(&t)),
            Some(Err(e)) => {
                push(e);
                out.extend(stub(tree));
            }
            None => out.extend(stub(tree)),
        }
    }
    // A syntax error leaves no trees: find their headers in the tokens, so
    // the code that uses them does not fail too.
    if let (true, Some(tokens)) = (parsed.file.trees.is_empty(), tokens) {
        for header in diagnostics::Header::scan(tokens) {
            out.extend(diagnostics::stub(&header));
        }
    }
    if let Some(e) = errors {
        out.extend(e.to_compile_error());
    }
    out
}
