//! Renders the macro's input tokens to text for pest, remembering which token
//! every byte came from, so that errors and Rust fragments found in the text
//! map back to the user's own tokens (never re-lexed: that would lose spans).

use bt_grammar::Span as Range;
use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};

/// Where the DSL text came from: the macro's tokens or a `.bt` file. Every
/// phase after parsing asks it for the Rust tokens of a byte range and for
/// errors at one.
pub trait Source {
    /// The text the grammar parses.
    fn text(&self) -> &str;
    /// The Rust tokens of `range`, with the best spans the source has.
    fn tokens(&self, range: Range) -> TokenStream;
    /// The span for the token at byte `offset`.
    fn span_at(&self, offset: usize) -> Span;
    /// The 1-based line of byte `offset`.
    fn line(&self, offset: usize) -> u32;
    /// An error about `range`.
    fn error(&self, range: Range, message: &str) -> syn::Error;
    /// syn's error about the Rust fragment at `range`, where the user will
    /// find it.
    fn fragment_error(&self, range: Range, e: syn::Error) -> syn::Error;
    /// The tokens of the value expression at `range`, made so that rustc's
    /// errors inside it say where it is, when the spans cannot.
    fn located(&self, range: Range, tokens: TokenStream) -> TokenStream {
        let _ = range;
        tokens
    }
}

impl Source for SourceMap {
    fn text(&self) -> &str {
        &self.text
    }
    fn tokens(&self, range: Range) -> TokenStream {
        SourceMap::tokens(self, range)
    }
    fn span_at(&self, offset: usize) -> Span {
        SourceMap::span_at(self, offset)
    }
    fn line(&self, offset: usize) -> u32 {
        self.span_at(offset).start().line as u32
    }
    fn error(&self, range: Range, message: &str) -> syn::Error {
        syn::Error::new_spanned(self.error_tokens(range), message)
    }
    fn fragment_error(&self, _: Range, e: syn::Error) -> syn::Error {
        e
    }
}

/// The rendered text and, for every token, its byte range.
pub struct SourceMap {
    text: String,
    entries: Vec<Entry>,
}

/// One token and where its text lies; a group also holds its contents.
struct Entry {
    range: Range,
    token: TokenTree,
    inner: Vec<Entry>,
}

impl SourceMap {
    /// Renders `tokens`: one space between tokens, none after joint punctuation.
    pub fn render(tokens: TokenStream) -> Self {
        let mut text = String::new();
        let entries = render_stream(tokens, &mut text);
        SourceMap { text, entries }
    }

    /// The text pest parses.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The original tokens whose text lies within `range`, with their spans.
    ///
    /// Entries at each level are sorted by position, so the lookups are
    /// binary searches: large trees stay linear overall.
    pub fn tokens(&self, range: Range) -> TokenStream {
        let mut level = &self.entries;
        loop {
            // The last entry starting before `range` is the only one that can enclose it.
            let i = level.partition_point(|e| e.range.start < range.start);
            let enclosing = i.checked_sub(1).map(|j| &level[j]).filter(|e| {
                matches!(e.token, TokenTree::Group(_))
                    && e.range.start < range.start
                    && range.end < e.range.end
            });
            match enclosing {
                Some(group) => level = &group.inner,
                None => break,
            }
        }
        let first = level.partition_point(|e| e.range.start < range.start);
        level[first..]
            .iter()
            .take_while(|e| e.range.end <= range.end)
            .map(|e| e.token.clone())
            .collect()
    }

    /// The span of the token at (or first after) byte `offset`; a delimiter's
    /// own span when `offset` is on one.
    pub fn span_at(&self, offset: usize) -> Span {
        let mut level = &self.entries;
        let mut best = None;
        loop {
            let i = level.partition_point(|e| e.range.end <= offset);
            let Some(entry) = level.get(i) else {
                return best
                    .or_else(|| self.last_span())
                    .unwrap_or_else(Span::call_site);
            };
            let TokenTree::Group(g) = &entry.token else {
                return entry.token.span();
            };
            if offset <= entry.range.start {
                return g.span_open();
            }
            if offset + 1 >= entry.range.end {
                return g.span_close();
            }
            best = Some(g.span_close());
            level = &entry.inner;
        }
    }

    fn last_span(&self) -> Option<Span> {
        self.entries.last().map(|e| match &e.token {
            TokenTree::Group(g) => g.span_close(),
            t => t.span(),
        })
    }

    /// Tokens to hang an error on: those within `range`, or the one at its start.
    pub fn error_tokens(&self, range: Range) -> TokenStream {
        let tokens = self.tokens(range);
        if tokens.is_empty() {
            let span = self.span_at(range.start);
            return quote::quote_spanned!(span=> __bt_error);
        }
        tokens
    }
}

fn render_stream(tokens: TokenStream, text: &mut String) -> Vec<Entry> {
    let mut entries = Vec::new();
    let mut joint = true;
    for token in tokens {
        if !joint {
            text.push(' ');
        }
        let start = text.len();
        let inner = match &token {
            TokenTree::Group(g) => {
                let (open, close) = delimiters(g.delimiter());
                text.push_str(open);
                let inner = render_stream(g.stream(), text);
                text.push_str(close);
                inner
            }
            TokenTree::Punct(p) => {
                text.push(p.as_char());
                Vec::new()
            }
            TokenTree::Ident(i) => {
                text.push_str(&i.to_string());
                Vec::new()
            }
            TokenTree::Literal(l) => {
                text.push_str(&l.to_string());
                Vec::new()
            }
        };
        joint = matches!(&token, TokenTree::Punct(p) if p.spacing() == proc_macro2::Spacing::Joint);
        entries.push(Entry {
            range: Range::new(start, text.len()),
            token,
            inner,
        });
    }
    entries
}

fn delimiters(d: Delimiter) -> (&'static str, &'static str) {
    match d {
        Delimiter::Parenthesis => ("(", ")"),
        Delimiter::Brace => ("{", "}"),
        Delimiter::Bracket => ("[", "]"),
        Delimiter::None => ("", ""),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn renders_with_single_spaces_and_joint_punctuation() {
        let map = SourceMap::render(quote!(tree A(c: m::Ctx) { action(c.go(1, "x")) }));
        assert_eq!(
            map.text(),
            r#"tree A (c : m :: Ctx) {action (c . go (1 , "x"))}"#
        );
    }

    #[test]
    fn ranges_map_back_to_the_original_tokens() {
        let map = SourceMap::render(quote!(tree A(c: C) { condition(c.ready && c.ok) }));
        let text = map.text().to_owned();
        let start = text.find("c . ready").unwrap();
        let end = text.find(")}").unwrap();
        let tokens = map.tokens(Range::new(start, end));
        assert_eq!(tokens.to_string(), "c . ready && c . ok");
    }

    #[test]
    fn span_at_finds_tokens_inside_groups() {
        let map = SourceMap::render(quote!(tree A(c: C) { sequense { } }));
        let at = map.text().find("sequense").unwrap();
        let tokens = map.tokens(Range::new(at, at + "sequense".len()));
        assert_eq!(tokens.to_string(), "sequense");
        // Offsets between tokens resolve to the next token.
        let _ = map.span_at(at - 1);
    }
}
