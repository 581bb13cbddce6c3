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
mod parser;
mod validate;

pub use ast::*;
pub use error::Error;
pub use validate::{KEYWORDS, suggest};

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

/// Parses and validates DSL text.
pub fn parse(text: &str) -> Parsed {
    let mut errors = Vec::new();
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
