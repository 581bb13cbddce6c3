//! Errors shown as rustc shows them: `path:line:col`, the source line and
//! carets under the range. `btc check` prints `.bt` errors this way (its
//! text comes from the code generator's file source), and so do tools that
//! load trees at run time.

use crate::{Error, Span};

/// The 1-based line and column (in characters) of byte `offset` of `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let start = floor_char_boundary(text, offset);
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line = text[..start].matches('\n').count() + 1;
    (line, text[line_start..start].chars().count() + 1)
}

/// `path:line:col`, the line, and carets under `span`, as rustc shows a
/// place; without a `path` (empty), `line:col`.
///
/// ```
/// let text = "tree T(c: C) {\n    sequense { }\n}";
/// let shown = bt_grammar::locate(text, "t.bt", bt_grammar::Span::new(19, 27));
/// assert_eq!(shown, "t.bt:2:5\n  |\n2 |     sequense { }\n  |     ^^^^^^^^");
/// ```
pub fn locate(text: &str, path: &str, span: Span) -> String {
    let start = floor_char_boundary(text, span.start);
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let (line, col) = line_col(text, start);
    let source_line = &text[line_start..line_end];
    let end = floor_char_boundary(text, span.end.clamp(start, line_end));
    let width = text[start..end].chars().count().max(1);
    let pad: String = source_line
        .chars()
        .take(col - 1)
        .map(|c| if c == '\t' { '\t' } else { ' ' })
        .collect();
    let place = if path.is_empty() {
        format!("{line}:{col}")
    } else {
        format!("{path}:{line}:{col}")
    };
    format!(
        "{place}\n{:>w$} |\n{line} | {source_line}\n{:>w$} | {pad}{}",
        "",
        "",
        "^".repeat(width),
        w = line.to_string().len()
    )
}

/// An error of `text` as `btc check` shows it after `error: `: the message,
/// `; ` and the help if there is one, then where it is ([`locate`]).
pub fn render_error(text: &str, path: &str, error: &Error) -> String {
    let message = match &error.help {
        Some(help) => format!("{}; {help}", error.message),
        None => error.message.clone(),
    };
    format!("{message}\n  --> {}", locate(text, path, error.span))
}

/// The largest char boundary of `text` at or before `offset`.
fn floor_char_boundary(text: &str, offset: usize) -> usize {
    let mut at = offset.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}
