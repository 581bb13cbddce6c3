//! Renderings of a tree from its [`NodeInfo`] metadata: an indented text
//! tree like the seed document's diagram, Graphviz DOT, and a Mermaid
//! flowchart. Each can show the statuses a [`crate::Recorder`] recorded.
//!
//! ```
//! use bt_runtime::{NodeInfo, NodeKind, render};
//! const NODES: &[NodeInfo] = &[
//!     NodeInfo { id: 0, kind: NodeKind::Fallback, label: "fallback", labelled: false, parent: None, arm: None, line: 1, tree: "T" },
//!     NodeInfo { id: 1, kind: NodeKind::Condition, label: "ctx.safe", labelled: false, parent: Some(0), arm: None, line: 2, tree: "T" },
//!     NodeInfo { id: 2, kind: NodeKind::Action, label: "hide", labelled: true, parent: Some(0), arm: None, line: 3, tree: "T" },
//! ];
//! assert_eq!(render::text(NODES).to_string(), "fallback\n├─ ctx.safe\n└─ hide\n");
//! ```

use crate::{NodeId, NodeInfo, NodeKind, Status};
use core::fmt::{self, Display, Formatter, Write};

/// The indented tree: `├─`, `│` and `└─`, one node a line.
pub fn text(nodes: &[NodeInfo]) -> Text<'_> {
    Text { nodes, codes: None }
}

/// Graphviz DOT: `dot -Tsvg` draws it.
pub fn dot(nodes: &[NodeInfo]) -> Dot<'_> {
    Dot { nodes, codes: None }
}

/// A Mermaid flowchart, for Markdown that renders Mermaid.
pub fn mermaid(nodes: &[NodeInfo]) -> Mermaid<'_> {
    Mermaid { nodes, codes: None }
}

/// The indented text rendering; see [`text`].
#[derive(Clone, Copy, Debug)]
pub struct Text<'a> {
    nodes: &'a [NodeInfo],
    codes: Option<&'a [u8]>,
}

/// The Graphviz rendering; see [`dot`].
#[derive(Clone, Copy, Debug)]
pub struct Dot<'a> {
    nodes: &'a [NodeInfo],
    codes: Option<&'a [u8]>,
}

/// The Mermaid rendering; see [`mermaid`].
#[derive(Clone, Copy, Debug)]
pub struct Mermaid<'a> {
    nodes: &'a [NodeInfo],
    codes: Option<&'a [u8]>,
}

macro_rules! with_statuses {
    ($($ty:ident),*) => {$(
        impl<'a> $ty<'a> {
            /// Shows each node's status: wire codes indexed by node id, as
            /// [`crate::Recorder::codes`] gives them.
            pub fn with_statuses(self, codes: &'a [u8]) -> Self {
                $ty { codes: Some(codes), ..self }
            }

            fn status(&self, id: NodeId) -> Option<Option<Status>> {
                self.codes.map(|c| c.get(id).copied().and_then(Status::from_wire_code))
            }
        }
    )*};
}
with_statuses!(Text, Dot, Mermaid);

/// The mark the text rendering puts before a node with a status.
pub fn mark(status: Option<Status>) -> char {
    match status {
        Some(Status::Success) => '✓',
        Some(Status::Failure) => '✗',
        Some(Status::Running) => '▶',
        Some(Status::Skipped) => '↷',
        None => '·',
    }
}

fn is_last_child(nodes: &[NodeInfo], id: NodeId) -> bool {
    let parent = nodes[id].parent;
    !nodes.iter().any(|n| n.parent == parent && n.id > id)
}

/// What a node is called: its label, with its kind when the label is the
/// user's and the node is not a leaf (`unknown area (sequence)`).
struct Title<'a>(&'a NodeInfo);

impl Display for Title<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let n = self.0;
        match (n.labelled, n.kind) {
            (true, NodeKind::Subtree) => write!(f, "{} (subtree)", n.label),
            (true, kind) if !kind.is_leaf() => write!(f, "{} ({})", n.label, kind.keyword()),
            _ => f.write_str(n.label),
        }
    }
}

impl Display for Text<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for root in self.nodes.iter().filter(|n| n.parent.is_none()) {
            self.line(f, root.id, 0)?;
        }
        Ok(())
    }
}

impl Text<'_> {
    fn line(&self, f: &mut Formatter<'_>, id: NodeId, depth: usize) -> fmt::Result {
        if depth > 0 {
            // One column per ancestor below the root: a bar while it has
            // siblings still to come.
            let mut ancestors = [0usize; 64];
            let mut count = 0;
            let mut at = self.nodes[id].parent;
            while let Some(p) = at {
                if self.nodes[p].parent.is_some() && count < ancestors.len() {
                    ancestors[count] = p;
                    count += 1;
                }
                at = self.nodes[p].parent;
            }
            for &a in ancestors[..count].iter().rev() {
                f.write_str(if is_last_child(self.nodes, a) {
                    "   "
                } else {
                    "│  "
                })?;
            }
            f.write_str(if is_last_child(self.nodes, id) {
                "└─ "
            } else {
                "├─ "
            })?;
        }
        if let Some(status) = self.status(id) {
            write!(f, "{} ", mark(status))?;
        }
        writeln!(f, "{}", Title(&self.nodes[id]))?;
        for c in NodeInfo::children(self.nodes, id) {
            self.line(f, c.id, depth + 1)?;
        }
        Ok(())
    }
}

/// Writes `s` with `"` and `\` escaped, for DOT strings.
struct DotEscaped<'a>(&'a str);

impl Display for DotEscaped<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '"' => f.write_str("\\\"")?,
                '\\' => f.write_str("\\\\")?,
                '\n' => f.write_str("\\n")?,
                c => f.write_char(c)?,
            }
        }
        Ok(())
    }
}

fn dot_shape(kind: NodeKind) -> &'static str {
    match kind {
        NodeKind::Condition => "ellipse",
        NodeKind::Action
        | NodeKind::Task
        | NodeKind::AlwaysSuccess
        | NodeKind::AlwaysFailure
        | NodeKind::Sleep => "box, style=\"rounded,filled\"",
        NodeKind::Subtree => "box3d",
        k if is_decorator(k) => "diamond",
        _ => "box",
    }
}

fn is_decorator(kind: NodeKind) -> bool {
    matches!(
        kind,
        NodeKind::Inverter
            | NodeKind::ForceSuccess
            | NodeKind::ForceFailure
            | NodeKind::Repeat
            | NodeKind::Retry
            | NodeKind::KeepRunningUntilFailure
            | NodeKind::RunOnce
            | NodeKind::Delay
            | NodeKind::Timeout
    )
}

fn color(status: Option<Status>) -> &'static str {
    match status {
        Some(Status::Success) => "#a6e3a1",
        Some(Status::Failure) => "#f38ba8",
        Some(Status::Running) => "#f9e2af",
        Some(Status::Skipped) => "#bac2de",
        None => "#ffffff",
    }
}

impl Display for Dot<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let name = self.nodes.first().map_or("tree", |n| n.tree);
        writeln!(f, "digraph \"{}\" {{", DotEscaped(name))?;
        writeln!(
            f,
            "  node [fontname=\"Helvetica\", style=filled, fillcolor=\"#ffffff\"];"
        )?;
        for n in self.nodes {
            let mut title = Buffer::new();
            let _ = write!(title, "{}", Title(n));
            write!(
                f,
                "  n{} [label=\"{}\", shape={}",
                n.id,
                DotEscaped(title.as_str()),
                dot_shape(n.kind)
            )?;
            if let Some(status) = self.status(n.id) {
                write!(f, ", fillcolor=\"{}\"", color(status))?;
            }
            writeln!(f, "];")?;
        }
        for n in self.nodes {
            if let Some(p) = n.parent {
                writeln!(f, "  n{p} -> n{};", n.id)?;
            }
        }
        writeln!(f, "}}")
    }
}

/// Writes `s` for a Mermaid quoted label: quotes and angle brackets as
/// entities, which Mermaid would otherwise read as syntax.
struct MermaidEscaped<'a>(&'a str);

impl Display for MermaidEscaped<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '"' => f.write_str("#quot;")?,
                '<' => f.write_str("#lt;")?,
                '>' => f.write_str("#gt;")?,
                c => f.write_char(c)?,
            }
        }
        Ok(())
    }
}

impl Display for Mermaid<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        writeln!(f, "flowchart TD")?;
        for n in self.nodes {
            let mut title = Buffer::new();
            let _ = write!(title, "{}", Title(n));
            let (open, close) = match n.kind {
                NodeKind::Condition => ("{{", "}}"),
                NodeKind::Subtree => ("[[", "]]"),
                k if k.is_leaf() => ("(", ")"),
                _ => ("[", "]"),
            };
            writeln!(
                f,
                "  n{}{open}\"{}\"{close}",
                n.id,
                MermaidEscaped(title.as_str())
            )?;
        }
        for n in self.nodes {
            if let Some(p) = n.parent {
                writeln!(f, "  n{p} --> n{}", n.id)?;
            }
        }
        if self.codes.is_some() {
            for (class, status) in [
                ("success", Some(Status::Success)),
                ("failure", Some(Status::Failure)),
                ("running", Some(Status::Running)),
                ("skipped", Some(Status::Skipped)),
            ] {
                writeln!(f, "  classDef {class} fill:{}", color(status))?;
                for n in self
                    .nodes
                    .iter()
                    .filter(|n| self.status(n.id) == Some(status))
                {
                    writeln!(f, "  class n{} {class}", n.id)?;
                }
            }
        }
        Ok(())
    }
}

/// A fixed buffer for a node's title inside another rendering; a title
/// longer than it is cut, never an error.
struct Buffer {
    bytes: [u8; 256],
    len: usize,
}

impl Buffer {
    fn new() -> Self {
        Buffer {
            bytes: [0; 256],
            len: 0,
        }
    }

    fn as_str(&self) -> &str {
        // Only whole characters are copied in, so this cannot fail.
        core::str::from_utf8(&self.bytes[..self.len]).unwrap_or("")
    }
}

impl Write for Buffer {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for c in s.chars() {
            let mut tmp = [0; 4];
            let encoded = c.encode_utf8(&mut tmp).as_bytes();
            if self.len + encoded.len() > self.bytes.len() {
                break;
            }
            self.bytes[self.len..self.len + encoded.len()].copy_from_slice(encoded);
            self.len += encoded.len();
        }
        Ok(())
    }
}
