//! A scan for element nesting before parsing: roxmltree recurses once per
//! nested element, so a hostile document could overflow the stack.

/// The deepest element nesting a document may have: a root, its trees and
/// the deepest tree the DSL can hold fit well within it.
pub const MAX_NESTING: usize = 256;

/// The byte offset of the first element nested deeper than [`MAX_NESTING`].
pub fn too_deep(xml: &str) -> Option<usize> {
    let b = xml.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    let skip_to = |from: usize, end: &[u8]| -> Option<usize> {
        b.get(from..)?
            .windows(end.len())
            .position(|w| w == end)
            .map(|p| from + p + end.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        i = if rest.starts_with(b"<!--") {
            skip_to(i + 4, b"-->")?
        } else if rest.starts_with(b"<![CDATA[") {
            skip_to(i + 9, b"]]>")?
        } else if rest.starts_with(b"<?") {
            skip_to(i + 2, b"?>")?
        } else if rest.starts_with(b"<!") {
            skip_to(i + 2, b">")?
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            skip_to(i + 2, b">")?
        } else {
            let start = i;
            let end = tag_end(b, i + 1)?;
            if b[end - 1] != b'/' {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(start);
                }
            }
            end + 1
        };
    }
    None
}

/// The index of the `>` closing a start tag, skipping quoted values.
fn tag_end(b: &[u8], mut i: usize) -> Option<usize> {
    let mut quote = None;
    while i < b.len() {
        match (quote, b[i]) {
            (None, q @ (b'"' | b'\'')) => quote = Some(q),
            (Some(q), c) if c == q => quote = None,
            (None, b'>') => return Some(i),
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_only_open_elements() {
        assert_eq!(too_deep("<a><b/><c x='>'></c><!-- <d> --></a>"), None);
        let deep = format!("<r>{}", "<i>".repeat(MAX_NESTING));
        assert_eq!(too_deep(&deep), Some(3 * MAX_NESTING));
    }
}
