//! `.bt` files as a source: the grammar parses the file's text; each Rust
//! fragment is lexed from its own text (a file has no tokens to keep), and
//! errors say `path:line:col` and show the line, as rustc does.

use crate::source_map::Source;
use bt_grammar::Span as Range;
use proc_macro2::{Span, TokenStream};
use quote::quote_spanned;
use std::path::{Path, PathBuf};

pub struct FileSource {
    /// The path as the user wrote it, for messages.
    shown: String,
    /// The file's absolute path, for `include_str!`.
    path: PathBuf,
    text: String,
    /// The byte offset each line after the first starts at, so that a
    /// node's line is a binary search rather than a scan of the text.
    line_starts: Vec<usize>,
    /// The `bt_file!` argument: every error and fragment points here.
    span: Span,
    /// Whether fragments are wrapped so that rustc's errors name their
    /// place: for `bt_file!`, not for text expanded outside a macro, whose
    /// output is read or written to a file where the fragment stands whole.
    locate_fragments: bool,
}

impl FileSource {
    /// A source for `text`, shown in messages as `shown`, outside any macro.
    pub fn from_text(shown: &str, text: &str) -> FileSource {
        FileSource {
            shown: shown.to_owned(),
            path: PathBuf::from(shown),
            line_starts: line_starts(text),
            text: text.to_owned(),
            span: Span::call_site(),
            locate_fragments: false,
        }
    }

    /// Reads the file named by the macro's string literal.
    pub fn open(input: TokenStream, manifest_dir: &Path) -> syn::Result<FileSource> {
        let lit: syn::LitStr = syn::parse2(input).map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected the path of a `.bt` file, as in `bt_file!(\"trees/agent.bt\")`",
            )
        })?;
        let shown = lit.value();
        let path = manifest_dir.join(&shown);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            syn::Error::new(
                lit.span(),
                format!("cannot read `{shown}` ({}): {e}", path.display()),
            )
        })?;
        let file = FileSource {
            shown,
            path,
            line_starts: line_starts(&text),
            text,
            span: lit.span(),
            locate_fragments: true,
        };
        Ok(file)
    }

    /// `include_str!` of the file, so that cargo rebuilds when it changes.
    pub fn track(&self) -> TokenStream {
        let path = self.path.to_string_lossy();
        quote_spanned!(self.span=> const _: &str = ::core::include_str!(#path);)
    }

    /// The line and column of byte `offset`, both 1-based, by binary search
    /// of `line_starts`: every fragment of a file is located, so a scan from
    /// the file's start would be quadratic.
    fn line_col(&self, offset: usize) -> (usize, usize) {
        let start = offset.min(self.text.len());
        let line = self.line(start) as usize;
        let line_start = if line == 1 {
            0
        } else {
            self.line_starts[line - 2]
        };
        (line, self.text[line_start..start].chars().count() + 1)
    }
}

impl Source for FileSource {
    fn text(&self) -> &str {
        &self.text
    }

    /// Every token of a file's fragment has the `bt_file!` argument's span
    /// (stable Rust cannot point into another file), so the fragment is
    /// expanded through a local macro named after its place: rustc's
    /// "this error originates in the macro `trees_npc_bt_line_12_col_9`"
    /// then says where to look.
    fn located(&self, range: Range, tokens: TokenStream) -> TokenStream {
        if !self.locate_fragments {
            return tokens;
        }
        let (line, col) = self.line_col(range.start);
        let place: String = self
            .shown
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        let name = format!("{}_line_{line}_col_{col}", place.trim_matches('_'));
        let name = match name.chars().next() {
            Some(c) if c.is_ascii_alphabetic() => name,
            _ => format!("bt_{name}"),
        };
        let name = proc_macro2::Ident::new(&name, self.span);
        quote_spanned! {self.span=>
            {
                macro_rules! #name { () => { #tokens } }
                #name!()
            }
        }
    }

    fn tokens(&self, range: Range) -> TokenStream {
        let text = &self.text[range.start.min(self.text.len())..range.end.min(self.text.len())];
        match text.parse::<TokenStream>() {
            Ok(tokens) => respan(tokens, self.span),
            Err(e) => self
                .error(range, &format!("this is not valid Rust: {e}"))
                .to_compile_error(),
        }
    }

    fn span_at(&self, _: usize) -> Span {
        self.span
    }

    fn line(&self, offset: usize) -> u32 {
        // The lines that start at or before `offset`, the first included.
        self.line_starts.partition_point(|&start| start <= offset) as u32 + 1
    }

    fn error(&self, range: Range, message: &str) -> syn::Error {
        syn::Error::new(
            self.span,
            format!(
                "{message}\n  --> {}",
                bt_grammar::locate(&self.text, &self.shown, range)
            ),
        )
    }

    fn fragment_error(&self, range: Range, e: syn::Error) -> syn::Error {
        self.error(range, &e.to_string())
    }
}

/// The byte offset after each newline of `text`.
fn line_starts(text: &str) -> Vec<usize> {
    text.match_indices('\n').map(|(i, _)| i + 1).collect()
}

/// Gives lexed tokens the macro call's span: tokens lexed from a string
/// would otherwise point nowhere the user can see.
pub(crate) fn respan(tokens: TokenStream, span: Span) -> TokenStream {
    tokens
        .into_iter()
        .map(|mut t| {
            if let proc_macro2::TokenTree::Group(g) = &t {
                let mut group = proc_macro2::Group::new(g.delimiter(), respan(g.stream(), span));
                group.set_span(span);
                t = proc_macro2::TokenTree::Group(group);
            } else {
                t.set_span(span);
            }
            t
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::FileSource;
    use crate::source_map::Source;

    #[test]
    fn lines_count_the_newlines_before_an_offset() {
        let file = FileSource::from_text("t.bt", "ab\ncd\n\nef");
        let lines: Vec<u32> = (0..=12).map(|offset| file.line(offset)).collect();
        // Offsets 0-2 are line 1 (2 is its newline), 3-5 line 2, 6 line 3,
        // 7 on line 4, and past the end stays on the last line.
        assert_eq!(lines, [1, 1, 1, 2, 2, 2, 3, 4, 4, 4, 4, 4, 4]);
    }

    #[test]
    fn columns_count_characters_from_the_line_start() {
        let text = "ab\n\u{e9}d\n\nef";
        let file = FileSource::from_text("t.bt", text);
        let places: Vec<_> = text
            .char_indices()
            .map(|(offset, _)| file.line_col(offset))
            .collect();
        // The grammar's locator scans the text; the file's looks its lines up.
        let scanned: Vec<_> = text
            .char_indices()
            .map(|(offset, _)| bt_grammar::line_col(text, offset))
            .collect();
        assert_eq!(places, scanned);
        assert_eq!(places[4], (2, 2), "`d` follows the two-byte `\u{e9}`");
        assert_eq!(file.line_col(text.len()), (4, 3));
    }
}
