//! The canonical layout of DSL text, for `btc fmt`: four spaces per level,
//! one node per line, hooks on their own lines above their node, children
//! in braces. Rust fragments keep their text; comments are kept, each
//! before the node or closing brace that follows it.

use crate::{Error, Node, NodeKind, Span, Tree, parse};

/// The text laid out canonically, or the errors that prevent it.
pub fn format(text: &str) -> Result<String, Vec<Error>> {
    let parsed = parse(text);
    if !parsed.errors.is_empty() {
        return Err(parsed.errors);
    }
    let mut f = Formatter {
        text,
        out: String::new(),
        comments: comments(text),
        next: 0,
    };
    for (i, tree) in parsed.file.trees.iter().enumerate() {
        if i > 0 {
            f.out.push('\n');
        }
        f.tree(tree);
    }
    f.comments_before(text.len(), 0);
    Ok(f.out)
}

struct Formatter<'a> {
    text: &'a str,
    out: String,
    /// Every comment, in order.
    comments: Vec<Span>,
    /// The first comment not yet written.
    next: usize,
}

impl Formatter<'_> {
    fn line(&mut self, depth: usize, s: &str) {
        for _ in 0..depth {
            self.out.push_str("    ");
        }
        self.out.push_str(s);
        self.out.push('\n');
    }

    /// Writes the comments that start before `at`.
    fn comments_before(&mut self, at: usize, depth: usize) {
        while let Some(c) = self.comments.get(self.next).copied() {
            if c.start >= at {
                break;
            }
            self.next += 1;
            let text = self.text[c.start..c.end].trim_end().to_owned();
            self.line(depth, &text);
        }
    }

    fn tree(&mut self, tree: &Tree) {
        self.comments_before(tree.span.start, 0);
        for doc in &tree.docs {
            let text = doc.text.trim_end();
            let line = if text.is_empty() {
                "///".to_owned()
            } else {
                format!("///{text}")
            };
            self.line(0, &line);
        }
        let vis = tree
            .vis
            .map(|v| format!("{} ", collapse(v.text(self.text))))
            .unwrap_or_default();
        let header = format!(
            "{vis}tree {}({}: {}) {{",
            tree.name.text,
            tree.binding.text,
            collapse(tree.context.text(self.text))
        );
        self.line(0, &header);
        if let Some(root) = &tree.root {
            self.node(root, 1, "");
        }
        self.comments_before(tree.span.end, 1);
        self.line(0, "}");
    }

    fn node(&mut self, node: &Node, depth: usize, prefix: &str) {
        let start = node
            .hooks
            .first()
            .map_or(node.span.start, |h| h.span.start.min(node.span.start));
        let start = node
            .label
            .as_ref()
            .map_or(start, |l| l.span.start.min(start));
        self.comments_before(start, depth);
        for hook in &node.hooks {
            let line = format!(
                "#[{}({})]",
                hook.kind.name(),
                collapse(hook.expr.inner.text(self.text))
            );
            self.line(depth, &line);
        }
        let label = node
            .label
            .as_ref()
            .map(|l| format!("{}: ", l.span.text(self.text)))
            .unwrap_or_default();
        let children = node.child_nodes();
        // The keyword and its parameters or Rust fragment, as written.
        let head_end = match &node.kind {
            NodeKind::Switch { expr, .. } => expr.outer.end,
            _ => children.first().map_or(node.span.end, |c| {
                let before = &self.text[node.keyword.start..c.span.start];
                node.keyword.start + before.rfind('{').unwrap_or(before.len())
            }),
        };
        let head = collapse(&self.text[node.keyword.start..head_end]);
        if children.is_empty() {
            self.line(depth, &format!("{prefix}{label}{head}"));
            return;
        }
        self.line(depth, &format!("{prefix}{label}{head} {{"));
        match &node.kind {
            NodeKind::Switch { arms, .. } => {
                for arm in arms {
                    let pattern = format!("{} => ", collapse(arm.pattern.text(self.text)));
                    self.node(&arm.node, depth + 1, &pattern);
                }
            }
            _ => {
                for child in children {
                    self.node(child, depth + 1, "");
                }
            }
        }
        self.comments_before(node.span.end, depth + 1);
        self.line(depth, "}");
    }
}

/// Runs of whitespace as one space, outside string and char literals;
/// none just inside brackets.
fn collapse(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.trim().chars().peekable();
    let mut in_string = false;
    while let Some(c) = chars.next() {
        if in_string {
            out.push(c);
            match c {
                '\\' => out.extend(chars.next()),
                '"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => {
                in_string = true;
                out.push(c);
            }
            c if c.is_whitespace() => {
                while chars.peek().is_some_and(|c| c.is_whitespace()) {
                    chars.next();
                }
                let next = chars.peek().copied();
                let after_open = out.ends_with(['(', '[']);
                if !after_open && !matches!(next, Some(')' | ']' | ',')) {
                    out.push(' ');
                }
            }
            c => out.push(c),
        }
    }
    out
}

/// The spans of `//` and `/* */` comments (not `///` docs), outside strings.
fn comments(text: &str) -> Vec<Span> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut in_string) = (0, false);
    while i < bytes.len() {
        match bytes[i] {
            b'\\' if in_string => i += 1,
            b'"' => in_string = !in_string,
            b'/' if !in_string && bytes.get(i + 1) == Some(&b'/') => {
                let end = text[i..].find('\n').map_or(text.len(), |n| i + n);
                // `///` is a doc comment: part of the syntax tree, not a comment.
                if bytes.get(i + 2) != Some(&b'/') {
                    out.push(Span::new(i, end));
                }
                i = end;
                continue;
            }
            b'/' if !in_string && bytes.get(i + 1) == Some(&b'*') => {
                let end = text[i + 2..]
                    .find("*/")
                    .map_or(text.len(), |n| i + 2 + n + 2);
                out.push(Span::new(i, end));
                i = end;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::format;

    #[test]
    fn lays_out_canonically_and_keeps_comments() {
        let text = "// The agent.\npub   tree A(c:   Ctx) { fallback{ // first\n \"x\":sequence{condition( c.ok )\n#[on_halted(c.stop())] action(c.go( 1,2 ))} repeat( 3 ){always_success} } }";
        let expected = "// The agent.\npub tree A(c: Ctx) {\n    fallback {\n        // first\n        \"x\": sequence {\n            condition(c.ok)\n            #[on_halted(c.stop())]\n            action(c.go(1,2))\n        }\n        repeat(3) {\n            always_success\n        }\n    }\n}\n";
        assert_eq!(format(text).unwrap(), expected);
        // Formatting is idempotent.
        assert_eq!(format(expected).unwrap(), expected);
    }

    #[test]
    fn switch_arms_and_docs() {
        let text = "/// Docs.\ntree S(c: C) { switch(c.m) { M::A => always_success M::B | M::C => sequence { always_failure } } }";
        let expected = "/// Docs.\ntree S(c: C) {\n    switch(c.m) {\n        M::A => always_success\n        M::B | M::C => sequence {\n            always_failure\n        }\n    }\n}\n";
        assert_eq!(format(text).unwrap(), expected);
        assert_eq!(format(expected).unwrap(), expected);
    }

    #[test]
    fn errors_are_returned() {
        assert!(format("tree A(c: C) { sequense { always_success } }").is_err());
    }
}
