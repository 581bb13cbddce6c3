//! Errors found while parsing or validating, each at a byte range.

use crate::Span;
use core::fmt;

/// One mistake in the DSL, at the text it concerns.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Error {
    /// Where the mistake is.
    pub span: Span,
    /// What was expected, in the user's words.
    pub message: String,
    /// A suggestion, such as the keyword a misspelling was probably meant to be.
    pub help: Option<String>,
}

impl Error {
    /// An error at `span`.
    pub fn new(span: Span, message: impl Into<String>) -> Self {
        Error {
            span,
            message: message.into(),
            help: None,
        }
    }

    /// The same error with a suggestion.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)?;
        if let Some(help) = &self.help {
            write!(f, "\nhelp: {help}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}
