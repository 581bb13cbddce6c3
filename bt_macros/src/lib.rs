//! The `bt!` and `bt_file!` procedural macros. All the work is in
//! `bt_codegen`; this crate only forwards, as proc-macro crates cannot be
//! tested as libraries, and finds the facade crate however the user's
//! manifest names it.

use proc_macro::TokenStream;
use proc_macro2::{Span, TokenStream as Tokens, TokenTree};

/// The facade's package name, which the user's manifest may rename.
const FACADE: &str = "bt-compiled";

/// Compiles behavior trees written in the DSL into structs with a `tick`
/// method.
///
/// ```text
/// bt! {
///     #![crate = PATH]                       // optional: where `bt` is
///     /// docs                               // the struct's docs
///     VIS tree NAME<GENERICS>(BINDING: CONTEXT) where .. {
///         NODE
///     }
///     ..                                     // more trees
/// }
///
/// NODE  = ATTRIBUTE* ("LABEL":)? BODY
/// BODY  = sequence { NODE.. }   | sequence_with_memory { NODE.. }
///       | reactive_sequence { NODE.. }
///       | fallback { NODE.. }   | selector { NODE.. } | reactive_fallback { NODE.. }
///       | parallel(success = N, failure = N) { NODE.. } | parallel_all(max_failures = N) { NODE.. }
///       | if_then_else { NODE NODE NODE? } | while_do_else { NODE NODE NODE? }
///       | switch(EXPR) { PATTERN => NODE .. }
///       | inverter { NODE } | force_success { NODE } | force_failure { NODE }
///       | repeat(N | forever) { NODE } | retry(N | forever) { NODE }
///       | keep_running_until_failure { NODE } | run_once(then_skip = BOOL)? { NODE }
///       | delay(DURATION) { NODE } | timeout(DURATION) { NODE }
///       | control(EXPR) { NODE.. } | decorator(EXPR) { NODE }
///       | condition(EXPR) | action(EXPR) | task(EXPR)
///       | always_success | always_failure | sleep(DURATION)
///       | subtree(PATH) | subtree(PATH, PLACE)
/// ATTRIBUTE = #[failure_if(EXPR)] | #[success_if(EXPR)] | #[skip_if(EXPR)] | #[while_(EXPR)]
///           | #[on_success(EXPR)] | #[on_failure(EXPR)] | #[post(EXPR)] | #[on_halted(EXPR)]
/// DURATION  = 250ms | 2s | 1min
/// ```
///
/// The `bt` crate's documentation explains each node, with examples, and
/// the API each tree gets. Generated code names the crate `::bt`, or what
/// the user's manifest renamed it to; `#![crate = PATH]` names it outright,
/// for a crate that re-exports it: `bt! { #![crate = ::my_lib::bt] tree .. }`.
#[proc_macro]
pub fn bt(input: TokenStream) -> TokenStream {
    match bt_codegen::crate_path::take_option(input.into()) {
        Ok((path, rest)) => finish(bt_codegen::expand(rest), path),
        Err(e) => e.to_compile_error().into(),
    }
}

/// Compiles the trees of a `.bt` file, its path relative to the crate's
/// manifest directory: `bt_file!("trees/agent.bt")`, or
/// `bt_file!("trees/agent.bt", crate = ::my_lib::bt)` to name the crate, and
/// `bt_file!("imported.bt", allow(never_returns))` to silence lints in a
/// file that cannot say `#[allow(..)]` itself (one `btc import` writes).
///
/// The file holds what a [`bt!`] block holds, with `///` doc comments and
/// `//` comments; errors name the file, line and column and show the line,
/// and cargo rebuilds the crate when the file changes.
#[proc_macro]
pub fn bt_file(input: TokenStream) -> TokenStream {
    let dir = std::env::var_os("CARGO_MANIFEST_DIR").unwrap_or_default();
    let tokens: Vec<TokenTree> = Tokens::from(input).into_iter().collect();
    // The path, then options separated by commas.
    let mut parts = tokens.split(|t| matches!(t, TokenTree::Punct(p) if p.as_char() == ','));
    let file: Tokens = parts.next().unwrap_or_default().iter().cloned().collect();
    let (mut path, mut allowed) = (None, Vec::new());
    for part in parts.filter(|p| !p.is_empty()) {
        match part {
            [TokenTree::Ident(a), TokenTree::Group(g)] if a == "allow" => {
                for lint in g.stream() {
                    match lint {
                        TokenTree::Ident(name) if bt_grammar_lint(&name.to_string()) => {
                            allowed.push(name.to_string())
                        }
                        TokenTree::Punct(p) if p.as_char() == ',' => {}
                        other => {
                            return syn_error(
                                other.span(),
                                "expected the name of a lint, as in `allow(unreachable_child)`",
                            );
                        }
                    }
                }
            }
            _ => {
                let rest: Tokens = part.iter().cloned().collect();
                match bt_codegen::crate_path::crate_arg(rest, part[0].span()) {
                    Ok(p) => path = Some(p),
                    Err(e) => return e.to_compile_error().into(),
                }
            }
        }
    }
    finish(
        bt_codegen::expand_file_allowing(file, std::path::Path::new(&dir), &allowed),
        path,
    )
}

fn bt_grammar_lint(name: &str) -> bool {
    bt_codegen::lint_names().any(|l| l == name)
}

fn syn_error(span: Span, message: &str) -> TokenStream {
    let lit = proc_macro2::Literal::string(message);
    quote::quote_spanned!(span=> ::core::compile_error!(#lit);).into()
}

/// The output with the facade named as the user's crate names it.
fn finish(out: Tokens, path: Option<Tokens>) -> TokenStream {
    match path.or_else(renamed) {
        Some(path) => bt_codegen::crate_path::rewrite(out, &path).into(),
        None => out.into(),
    }
}

/// `::name` when the user's manifest depends on the facade under another
/// name than `bt`. A dependency under the package's own name is the
/// library's name, `bt`, which proc-macro-crate cannot know: it gives the
/// package's name then.
fn renamed() -> Option<Tokens> {
    use proc_macro_crate::{FoundCrate, crate_name};
    let unrenamed = FACADE.replace('-', "_");
    match crate_name(FACADE) {
        Ok(FoundCrate::Name(name)) if name != "bt" && name != unrenamed => {
            let ident = proc_macro2::Ident::new(&name, Span::call_site());
            Some(quote::quote!(::#ident))
        }
        _ => None,
    }
}
