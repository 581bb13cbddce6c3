//! The one error type of both directions: a message at a line and column.

use core::fmt;

/// A problem found while converting, at a line and column of the input: the
/// XML for [`import`](fn@crate::import), the `.bt` text for
/// [`export`](fn@crate::export).
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct XmlError {
    /// The line, from 1.
    pub line: u32,
    /// The column, from 1, counted in characters.
    pub column: u32,
    /// What is wrong, naming the element or node and what was expected.
    pub message: String,
    /// The file the line and column are in, for an import of files
    /// ([`import_file`](fn@crate::import_file)); `None` for the text given.
    pub file: Option<std::path::PathBuf>,
}

impl XmlError {
    /// An error at `pos`.
    pub(crate) fn at(pos: Pos, message: impl Into<String>) -> Self {
        XmlError {
            line: pos.line,
            column: pos.column,
            message: message.into(),
            file: None,
        }
    }
}

impl fmt::Display for XmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}:", file.display())?;
        }
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

impl std::error::Error for XmlError {}

/// A line and column, both from 1.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Pos {
    pub line: u32,
    pub column: u32,
}

impl Pos {
    /// The position of byte `offset` in `text` (clamped to the text).
    pub fn of(text: &str, offset: usize) -> Pos {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Pos {
            line: u32::try_from(line).unwrap_or(u32::MAX),
            column: u32::try_from(column).unwrap_or(u32::MAX),
        }
    }
}

/// Line starts of a text, for positions in time logarithmic in its size
/// (roxmltree's `text_pos_at` scans from the start each time).
pub(crate) struct Lines<'a> {
    text: &'a str,
    /// Each line's first byte, and whether the line is ASCII.
    starts: Vec<(usize, bool)>,
}

impl<'a> Lines<'a> {
    /// Indexes `text`.
    pub fn new(text: &'a str) -> Self {
        let mut starts = Vec::new();
        let mut start = 0;
        for line in text.split_inclusive('\n') {
            starts.push((start, line.is_ascii()));
            start += line.len();
        }
        if starts.is_empty() {
            starts.push((0, true));
        }
        Lines { text, starts }
    }

    /// The position of byte `offset`.
    pub fn pos(&self, offset: usize) -> Pos {
        let offset = offset.min(self.text.len());
        let i = self
            .starts
            .partition_point(|(s, _)| *s <= offset)
            .saturating_sub(1);
        let (start, ascii) = self.starts[i];
        let column = if ascii {
            offset - start
        } else {
            let mut end = offset;
            while !self.text.is_char_boundary(end) {
                end -= 1;
            }
            self.text[start..end].chars().count()
        };
        Pos {
            line: u32::try_from(i + 1).unwrap_or(u32::MAX),
            column: u32::try_from(column + 1).unwrap_or(u32::MAX),
        }
    }
}

/// Errors collected along the way; a phase fails if it added any.
#[derive(Default, Debug)]
pub(crate) struct Errors(pub Vec<XmlError>);

impl Errors {
    /// Records an error at `pos`.
    pub fn push(&mut self, pos: Pos, message: impl Into<String>) {
        self.0.push(XmlError::at(pos, message));
    }

    /// Puts the errors from the `from`th on in `file`.
    pub fn in_file(&mut self, from: usize, file: Option<&std::path::Path>) {
        for e in &mut self.0[from..] {
            e.file = file.map(std::path::Path::to_path_buf);
        }
    }

    /// How many errors so far.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// The value if no error was recorded, else every error in input order.
    pub fn finish<T>(mut self, value: T) -> Result<T, Vec<XmlError>> {
        if self.0.is_empty() {
            Ok(value)
        } else {
            self.0
                .sort_by(|a, b| (&a.file, a.line, a.column).cmp(&(&b.file, b.line, b.column)));
            self.0.dedup();
            Err(self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_agree_with_roxmltree() {
        let text = "<a>\n  <b x=\"\u{e9}\u{e9}\"/> <c/>\n\n<d/></a>";
        let doc = roxmltree::Document::parse(text).unwrap();
        let lines = Lines::new(text);
        for n in doc.descendants().filter(|n| n.is_element()) {
            let p = doc.text_pos_at(n.range().start);
            let ours = lines.pos(n.range().start);
            assert_eq!(
                (ours.line, ours.column),
                (p.row, p.col),
                "{:?}",
                n.tag_name()
            );
            assert_eq!(ours, Pos::of(text, n.range().start));
        }
    }
}
