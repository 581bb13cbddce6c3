//! Limits that keep the macro (and rustc after it) fast and within its
//! stack on any input: deeper nesting is an error, found before anything
//! recursive runs.

use proc_macro2::{TokenStream, TokenTree};

/// The deepest nesting of brackets the macro accepts: the grammar's own.
pub const MAX_DEPTH: usize = bt_grammar::MAX_DEPTH;

/// Fails at the first group nested deeper than [`MAX_DEPTH`]; iterative, so
/// the check itself cannot overflow the stack.
pub fn check_depth(input: &TokenStream) -> syn::Result<()> {
    let mut stack = vec![input.clone().into_iter()];
    while let Some(top) = stack.last_mut() {
        match top.next() {
            Some(TokenTree::Group(g)) => {
                if stack.len() > MAX_DEPTH {
                    return Err(syn::Error::new(
                        g.span_open(),
                        format!(
                            "this tree is nested more than {MAX_DEPTH} brackets deep; split it into subtrees"
                        ),
                    ));
                }
                stack.push(g.stream().into_iter());
            }
            Some(_) => {}
            None => {
                stack.pop();
            }
        }
    }
    Ok(())
}
