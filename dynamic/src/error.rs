//! Why a text could not be loaded.

use bt_grammar::Error;
use std::fmt;

/// Every mistake that kept a text from loading: the grammar's errors, and
/// the leaves, custom nodes, selectors, places and subtrees it names that
/// the registry or the text does not have.
///
/// It shows each as `btc check` does: the message (with a suggestion where
/// a name is close to one that exists), `line:col` (`path:line:col` after
/// [`in_file`](Self::in_file)), the source line and carets under the place.
#[derive(Clone, PartialEq, Eq)]
pub struct LoadError {
    text: String,
    path: String,
    errors: Vec<Error>,
}

impl LoadError {
    pub(crate) fn new(text: &str, mut errors: Vec<Error>) -> Self {
        errors.sort_by_key(|e| e.span.start);
        errors.dedup();
        LoadError {
            text: text.to_owned(),
            path: String::new(),
            errors,
        }
    }

    /// The same errors, shown as being in the file `path`.
    #[must_use]
    pub fn in_file(mut self, path: impl Into<String>) -> Self {
        self.path = path.into();
        self
    }

    /// The errors, in source order, each at its byte range of the text.
    pub fn errors(&self) -> &[Error] {
        &self.errors
    }

    /// Each error as `btc check` prints it after `error: `.
    pub fn messages(&self) -> Vec<String> {
        self.errors
            .iter()
            .map(|e| bt_grammar::render_error(&self.text, &self.path, e))
            .collect()
    }
}

// The messages, not the whole text they are about.
impl fmt::Debug for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LoadError")
            .field("path", &self.path)
            .field("errors", &self.messages())
            .finish()
    }
}

// The layout of `btc check`'s output: one `error: ` block each, a blank
// line between them.
impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, message) in self.messages().iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            writeln!(f, "error: {message}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadError {}
