//! The behavior-tree DSL of the `bt` crate: its pest grammar (`bt.pest`, the
//! one definition of the syntax), a syntax tree whose every piece carries a
//! byte range, the parser, and validation.
//!
//! This crate knows nothing of proc-macros: it parses text, so the `bt!`
//! macro, `.bt` files and tools all share it.
//!
//! ```
//! let parsed = bt_grammar::parse(
//!     "tree Guard(ctx: World) { fallback { condition(ctx.safe) action(ctx.hide()) } }",
//! );
//! assert!(parsed.errors.is_empty());
//! let tree = &parsed.file.trees[0];
//! assert_eq!(tree.name.text, "Guard");
//! assert_eq!(tree.root.as_ref().unwrap().children().len(), 2);
//! ```

mod ast;
mod error;
mod format;
mod key;
mod lints;
mod locate;
mod parser;
mod validate;

pub use ast::*;
pub use error::Error;
pub use format::format;
pub use key::{leaf_key, leaf_label, leaf_type};
pub use lints::{LINTS, Lint, lint};
pub use locate::{line_col, locate, render_error};
pub use validate::suggest;

/// What parsing produced: the trees that could be read, and every error.
///
/// A tree whose body has errors keeps its header (name, binding, context),
/// with `root: None`, so a caller can still emit its API and avoid cascades.
#[derive(Clone, PartialEq, Debug)]
pub struct Parsed {
    /// The trees; empty when the text is not even syntactically a list of trees.
    pub file: File,
    /// Every error found, in source order.
    pub errors: Vec<Error>,
}

/// The deepest bracket nesting the grammar accepts: it recurses on nesting,
/// so deeper text is refused before parsing (a tree about half as many node
/// levels deep is far beyond any tree a person writes).
pub const MAX_DEPTH: usize = 256;

/// Parses and validates DSL text.
pub fn parse(text: &str) -> Parsed {
    let mut errors = Vec::new();
    if let Some(at) = too_deep(text) {
        let message = format!(
            "this tree is nested more than {MAX_DEPTH} brackets deep; split it into subtrees"
        );
        errors.push(Error::new(Span::new(at, at + 1), message));
        return Parsed {
            file: File { trees: Vec::new() },
            errors,
        };
    }
    let file = match parser::parse_raw(text) {
        Ok(raw) => validate::validate(raw, &mut errors),
        Err(e) => {
            errors.push(e);
            File { trees: Vec::new() }
        }
    };
    errors.sort_by_key(|e| e.span.start);
    Parsed { file, errors }
}

/// The offset of the first bracket nested deeper than [`MAX_DEPTH`], outside
/// string literals; iterative, so the check itself cannot overflow.
fn too_deep(text: &str) -> Option<usize> {
    let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
    for (i, c) in text.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' if in_string => escaped = true,
            '"' => in_string = !in_string,
            '(' | '[' | '{' if !in_string => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Some(i);
                }
            }
            ')' | ']' | '}' if !in_string => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}
