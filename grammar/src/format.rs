//! The canonical layout of DSL text, for `btc fmt`: four spaces per level,
//! one node per line, hooks on their own lines above their node, children
//! in braces. Rust fragments keep their text. Every comment is written
//! exactly once, where it was: one that ends a line stays at the end of that
//! line, one on its own line stays on its own line before what followed it,
//! one between the tokens of a node's head stays inside the head.

use crate::{Error, Node, NodeKind, Span, Tree, parse};

/// The text laid out canonically, or the errors that prevent it.
pub fn format(text: &str) -> Result<String, Vec<Error>> {
    let parsed = parse(text);
    if !parsed.errors.is_empty() {
        return Err(parsed.errors);
    }
    let comments = comments(text);
    let mut f = Formatter {
        text,
        out: String::new(),
        used: vec![false; comments.len()],
        comments,
    };
    for (i, tree) in parsed.file.trees.iter().enumerate() {
        if i > 0 {
            f.out.push('\n');
        }
        f.tree(tree);
    }
    f.own_lines_before(text.len(), 0);
    Ok(f.out)
}

struct Formatter<'a> {
    text: &'a str,
    out: String,
    /// Every comment, in order.
    comments: Vec<Span>,
    /// Which comments are already written.
    used: Vec<bool>,
}

impl Formatter<'_> {
    fn line(&mut self, depth: usize, s: &str) {
        self.out.push_str(&indent(depth));
        self.out.push_str(s);
        self.out.push('\n');
    }

    fn comment(&self, i: usize) -> &str {
        self.comments[i].text(self.text).trim_end()
    }

    /// Writes each comment not yet written that starts before `at` on a
    /// line of its own.
    fn own_lines_before(&mut self, at: usize, depth: usize) {
        for i in 0..self.comments.len() {
            if self.comments[i].start >= at {
                break;
            }
            if !self.used[i] {
                self.used[i] = true;
                let text = self.comment(i).to_owned();
                self.line(depth, &text);
            }
        }
    }

    /// Appends to the line just written the comments that follow `end` on
    /// the same source line.
    fn trailing(&mut self, mut end: usize) {
        let first = self.comments.partition_point(|c| c.start < end);
        for i in first..self.comments.len() {
            let c = self.comments[i];
            let gap = &self.text[end..c.start];
            if self.used[i] || gap.contains('\n') || !gap.trim().is_empty() {
                break;
            }
            self.used[i] = true;
            self.out.pop();
            self.out.push(' ');
            let text = self.comment(i).to_owned();
            self.out.push_str(&text);
            self.out.push('\n');
            if text.starts_with("//") {
                break;
            }
            end = c.end;
        }
    }

    /// `start..end` moved back over trailing whitespace and comments: the
    /// end of the last token.
    fn token_end(&self, start: usize, mut end: usize) -> usize {
        loop {
            end = start + self.text[start..end].trim_end().len();
            match self.comments.binary_search_by_key(&end, |c| c.end) {
                Ok(i) if self.comments[i].start >= start => end = self.comments[i].start,
                _ => return end,
            }
        }
    }

    /// The text `start..end` with its whitespace collapsed and the comments
    /// inside it kept (and marked written); a `//` comment ends its line,
    /// which continues one level deeper.
    fn inline(&mut self, start: usize, end: usize, depth: usize) -> String {
        let mut out = String::new();
        let mut at = start;
        let first = self.comments.partition_point(|c| c.start < start);
        for i in first..self.comments.len() {
            let c = self.comments[i];
            if c.start >= end {
                break;
            }
            self.used[i] = true;
            push_collapsed(&mut out, &collapse(&self.text[at..c.start]));
            if !out.is_empty() && !out.ends_with(['\n', ' ', '(', '[']) {
                out.push(' ');
            }
            out.push_str(self.comment(i));
            if self.text[c.start..].starts_with("//") {
                out.push('\n');
                out.push_str(&indent(depth + 1));
            } else {
                out.push(' ');
            }
            at = c.end;
        }
        push_collapsed(&mut out, &collapse(&self.text[at..end]));
        // After a `//` comment the indentation of the next line stays.
        let trimmed = out.trim_end_matches(' ');
        if trimmed.ends_with('\n') {
            out
        } else {
            trimmed.to_owned()
        }
    }

    /// Whether a comment starts inside `start..end`.
    fn has_comment(&self, start: usize, end: usize) -> bool {
        let i = self.comments.partition_point(|c| c.start < start);
        self.comments.get(i).is_some_and(|c| c.start < end)
    }

    /// The position of the `{` that opens a block whose first item starts
    /// at `first` (or whose closing brace is at `first`).
    fn open_brace(&self, from: usize, first: usize) -> usize {
        self.token_end(from, first) - 1
    }

    /// Writes `head` and the `{` at `open` that starts a block, with the
    /// comments that follow it on its line.
    fn open_block(&mut self, depth: usize, head: &str, open: usize) {
        let space = if head.ends_with(' ') { "" } else { " " };
        self.line(depth, &format!("{head}{space}{{"));
        self.trailing(open + 1);
    }

    /// Writes the `}` at `close` that ends a block, after the comments still
    /// inside it.
    fn close_block(&mut self, depth: usize, close: usize) {
        self.own_lines_before(close, depth + 1);
        self.line(depth, "}");
        self.trailing(close + 1);
    }

    fn tree(&mut self, tree: &Tree) {
        self.own_lines_before(tree.span.start, 0);
        self.docs(tree);
        for (span, attribute) in allow_attributes(&tree.allows) {
            self.own_lines_before(span.start, 0);
            self.line(0, &attribute);
            self.trailing(span.end);
        }
        let head_start = match tree.vis {
            Some(v) => v.start,
            None => self.text[..tree.name.span.start]
                .rfind("tree")
                .unwrap_or(tree.name.span.start),
        };
        self.own_lines_before(head_start, 0);
        let close = self.token_end(tree.span.start, tree.span.end) - 1;
        let body = tree.root.as_ref().map_or(close, node_start);
        let open = self.open_brace(tree.where_clause.unwrap_or(tree.context).end, body);
        let header = self.header(tree, head_start, open);
        self.open_block(0, &header, open);
        if let Some(root) = &tree.root {
            self.node(root, 1, "");
        }
        self.close_block(0, close);
    }

    /// A tree's doc comments, each as `///` and its text.
    fn docs(&mut self, tree: &Tree) {
        for doc in &tree.docs {
            self.own_lines_before(doc.span.start, 0);
            let text = doc.text.trim_end();
            let line = if text.is_empty() {
                "///".to_owned()
            } else {
                format!("///{text}")
            };
            self.line(0, &line);
        }
    }

    /// `VIS tree NAME(BINDING: TYPE)`, laid out anew unless a comment inside
    /// it must be kept where it is.
    fn header(&mut self, tree: &Tree, head_start: usize, open: usize) -> String {
        if self.has_comment(head_start, open) {
            return self.inline(head_start, open, 0);
        }
        let vis = tree
            .vis
            .map(|v| format!("{} ", collapse(v.text(self.text))))
            .unwrap_or_default();
        let generics = tree
            .generics
            .map(|g| collapse(g.text(self.text)))
            .unwrap_or_default();
        let where_clause = tree
            .where_clause
            .map(|w| format!(" {}", collapse(w.text(self.text))))
            .unwrap_or_default();
        format!(
            "{vis}tree {}{generics}({}: {}){where_clause}",
            tree.name.text,
            tree.binding.text,
            collapse(tree.context.text(self.text))
        )
    }

    fn node(&mut self, node: &Node, depth: usize, prefix: &str) {
        self.own_lines_before(node_start(node), depth);
        let mut head = self.head(node, depth, prefix);
        let end = self.token_end(node.keyword.start, node.span.end);
        let Some(first) = first_inside(node) else {
            head.push_str(&self.inline(node.keyword.start, end, depth));
            self.line(depth, &head);
            self.trailing(end);
            return;
        };
        let open = self.open_brace(node.keyword.start, first);
        let head_end = self.token_end(node.keyword.start, open);
        head.push_str(&self.inline(node.keyword.start, head_end, depth));
        self.open_block(depth, &head, open);
        self.inside(node, depth + 1);
        self.close_block(depth, end - 1);
    }

    /// What precedes a node's keyword on its line: `prefix` (an arm's
    /// pattern), the hooks when there is a prefix, and the label. Without a
    /// prefix the hooks are written on lines of their own.
    fn head(&mut self, node: &Node, depth: usize, prefix: &str) -> String {
        // In a `switch` arm the hooks follow the pattern on its line: above
        // it, they would be read as part of the pattern.
        let mut head = prefix.to_owned();
        for (span, attribute) in allow_attributes(&node.allows) {
            if prefix.is_empty() {
                self.own_lines_before(span.start, depth);
                self.line(depth, &attribute);
                self.trailing(span.end);
            } else {
                head.push_str(&attribute);
                head.push(' ');
            }
        }
        for hook in &node.hooks {
            let expr = self.inline(hook.expr.inner.start, hook.expr.inner.end, depth);
            let attribute = format!("#[{}({expr})]", hook.kind.name());
            if prefix.is_empty() {
                self.own_lines_before(hook.span.start, depth);
                self.line(depth, &attribute);
                self.trailing(hook.span.end);
            } else {
                head.push_str(&attribute);
                head.push(' ');
            }
        }
        let body = node
            .label
            .as_ref()
            .map_or(node.keyword.start, |l| l.span.start);
        self.own_lines_before(body, depth);
        if let Some(label) = &node.label {
            let colon = self.inline(label.span.end, node.keyword.start, depth);
            head.push_str(label.span.text(self.text));
            head.push_str(&colon);
            if !colon.ends_with(' ') {
                head.push(' ');
            }
        }
        head
    }

    /// The nodes inside a node's braces, each arm's pattern before its node.
    fn inside(&mut self, node: &Node, depth: usize) {
        match &node.kind {
            NodeKind::Switch { arms, .. } => {
                for arm in arms {
                    self.own_lines_before(arm.pattern.start, depth);
                    let mut arrow = self.inline(arm.pattern.start, node_start(&arm.node), depth);
                    if !arrow.ends_with(' ') {
                        arrow.push(' ');
                    }
                    self.node(&arm.node, depth, &arrow);
                }
            }
            _ => {
                for child in node.children() {
                    self.node(child, depth, "");
                }
            }
        }
    }
}

/// Where the first thing inside a node's braces starts: its first arm's
/// pattern or its first child; `None` if it has no braces.
fn first_inside(node: &Node) -> Option<usize> {
    match &node.kind {
        NodeKind::Switch { arms, .. } => arms.first().map(|a| a.pattern.start),
        _ => node.children().first().map(node_start),
    }
}

/// Each `#[allow(..)]` of `allows` once, with the lints it named.
fn allow_attributes(allows: &[crate::Allow]) -> Vec<(crate::Span, String)> {
    let mut out: Vec<(crate::Span, Vec<&str>)> = Vec::new();
    for a in allows {
        match out.last_mut() {
            Some((span, names)) if *span == a.span => names.push(&a.name),
            _ => out.push((a.span, vec![&a.name])),
        }
    }
    out.into_iter()
        .map(|(span, names)| (span, format!("#[allow({})]", names.join(", "))))
        .collect()
}

/// Where a node's text starts: its first attribute, its label or its keyword.
fn node_start(node: &Node) -> usize {
    let first_allow = node.allows.first().map(|a| a.span.start);
    let start = node
        .hooks
        .first()
        .map_or(node.span.start, |h| h.span.start.min(node.span.start));
    let start = first_allow.map_or(start, |a| a.min(start));
    node.label
        .as_ref()
        .map_or(start, |l| l.span.start.min(start))
}

fn indent(depth: usize) -> String {
    "    ".repeat(depth)
}

/// Appends collapsed text, with one space where a word would otherwise
/// join the one before it.
fn push_collapsed(out: &mut String, text: &str) {
    if text.is_empty() {
        return;
    }
    if out.ends_with(' ') && text.starts_with([')', ']', ',']) {
        out.pop();
    }
    out.push_str(text);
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
        let expected = "// The agent.\npub tree A(c: Ctx) {\n    fallback { // first\n        \"x\": sequence {\n            condition(c.ok)\n            #[on_halted(c.stop())]\n            action(c.go(1,2))\n        }\n        repeat(3) {\n            always_success\n        }\n    }\n}\n";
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
    fn allow_attributes_are_kept() {
        let text = "#[allow(unmeetable_threshold)] tree A(w: W) { #[allow(unreachable_child, inert_halt)] fallback { always_success } }";
        let expected = "#[allow(unmeetable_threshold)]\ntree A(w: W) {\n    #[allow(unreachable_child, inert_halt)]\n    fallback {\n        always_success\n    }\n}\n";
        assert_eq!(format(text).unwrap(), expected);
        assert_eq!(format(expected).unwrap(), expected);
    }

    #[test]
    fn generics_and_where_clauses_are_kept() {
        // The Rust in them is written as it was, its whitespace collapsed.
        let text = "pub tree G<'w,  B: Brain + 'w,\n F: Fn(u8) -> Option<u8>>(w:World<'w, B>)\nwhere B: Clone,\n    F: Copy{always_success}";
        let expected = "pub tree G<'w, B: Brain + 'w, F: Fn(u8) -> Option<u8>>(w: World<'w, B>) where B: Clone, F: Copy {\n    always_success\n}\n";
        assert_eq!(format(text).unwrap(), expected);
        assert_eq!(format(expected).unwrap(), expected);
    }

    /// Formats, checks the result is a fixed point, and returns it.
    fn fixed(text: &str) -> String {
        let once = format(text).unwrap();
        assert_eq!(format(&once).unwrap(), once, "not idempotent on:\n{text}");
        once
    }

    #[test]
    fn an_end_of_line_comment_stays_at_the_end_of_its_line() {
        let text = "pub tree T(c: Ctx) {\n    sequence {\n        action(c.a()) // first\n        action(c.b())\n    }\n}\n";
        assert_eq!(fixed(text), text);
    }

    #[test]
    fn comments_in_every_position_are_kept_once_where_they_were() {
        let text = "// file\ntree T(c: Ctx) { // header\n    // before the root\n    sequence { /* open */\n        #[skip_if(c.x /* why */)] // after a hook\n        // between hook and node\n        repeat( /* n */ 3 ) { always_success } // after a close\n        action(c.go(1, // one\n            2))\n        switch(c.m) {\n            M::A /* arm */ => #[skip_if(c.y)] always_success\n            // before an arm\n            _ => always_failure\n        }\n        // before a close\n    }\n} // end\n// last\n";
        let expected = "// file\ntree T(c: Ctx) { // header\n    // before the root\n    sequence { /* open */\n        #[skip_if(c.x /* why */)] // after a hook\n        // between hook and node\n        repeat(/* n */ 3) {\n            always_success\n        } // after a close\n        action(c.go(1, // one\n            2))\n        switch(c.m) {\n            M::A /* arm */ => #[skip_if(c.y)] always_success\n            // before an arm\n            _ => always_failure\n        }\n        // before a close\n    }\n} // end\n// last\n";
        assert_eq!(fixed(text), expected);
    }

    #[test]
    fn a_comment_inside_the_header_stays_there() {
        let text = "tree T(c: /* the context */ Ctx) { always_success }";
        assert_eq!(
            fixed(text),
            "tree T(c: /* the context */ Ctx) {\n    always_success\n}\n"
        );
    }

    #[test]
    fn errors_are_returned() {
        assert!(format("tree A(c: C) { sequense { always_success } }").is_err());
    }
}
