//! Renderings of a tree from its [`NodeInfo`] metadata: an indented text
//! tree like the seed document's diagram, Graphviz DOT, and a Mermaid
//! flowchart. Each can show the statuses a [`crate::Recorder`] recorded.
//! A `switch` arm's pattern is drawn on the edge to its node (before the
//! node in the text rendering).
//!
//! ```
//! use bt_runtime::{NodeInfo, NodeKind, render};
//! const NODES: &[NodeInfo] = &[
//!     NodeInfo { id: 0, kind: NodeKind::Fallback, label: "fallback", labelled: false, parent: None, arm: None, type_name: None, line: 1, tree: "T" },
//!     NodeInfo { id: 1, kind: NodeKind::Condition, label: "ctx.safe", labelled: false, parent: Some(0), arm: None, type_name: None, line: 2, tree: "T" },
//!     NodeInfo { id: 2, kind: NodeKind::Action, label: "hide", labelled: true, parent: Some(0), arm: None, type_name: None, line: 3, tree: "T" },
//! ];
//! assert_eq!(render::text(NODES).to_string(), "fallback\n├─ ctx.safe\n└─ hide\n");
//! ```
//!
//! [`text_file`], [`dot_file`] and [`mermaid_file`] draw several trees (a
//! file's) as one drawing: each tree once, and a `subtree` of one of them as
//! a node that points at that tree instead of a copy of its nodes.

use crate::{NodeId, NodeInfo, NodeKind, Status};
use bt_nodes::Family;
use core::fmt::{self, Display, Formatter, Write};

/// The indented tree: `├─`, `│` and `└─`, one node a line.
pub fn text<'a>(nodes: &'a [NodeInfo<'a>]) -> Text<'a> {
    Text { nodes, codes: None }
}

/// Graphviz DOT: `dot -Tsvg` draws it.
pub fn dot<'a>(nodes: &'a [NodeInfo<'a>]) -> Dot<'a> {
    Dot { nodes, codes: None }
}

/// A Mermaid flowchart, for Markdown that renders Mermaid.
pub fn mermaid<'a>(nodes: &'a [NodeInfo<'a>]) -> Mermaid<'a> {
    Mermaid { nodes, codes: None }
}

/// Several trees' `NODES` as text: each tree's name and a colon, then the
/// tree, a blank line between trees. A `subtree` of one of `trees` is one
/// line, `subtree(Name)`, and is not expanded.
pub fn text_file<'a>(trees: &'a [&'a [NodeInfo<'a>]]) -> TextFile<'a> {
    TextFile { trees }
}

/// Several trees' `NODES` as one Graphviz graph: each tree a cluster, node
/// ids unique across the graph (`t1n4`), and a `subtree` of one of `trees`
/// a node with a dashed edge to that tree's root instead of a copy of it.
pub fn dot_file<'a>(trees: &'a [&'a [NodeInfo<'a>]]) -> DotFile<'a> {
    DotFile { trees }
}

/// Several trees' `NODES` as one Mermaid flowchart: each tree a subgraph,
/// node ids unique across the chart (`t1n4`), and a `subtree` of one of
/// `trees` a node with a dotted link to that tree's root instead of a copy.
pub fn mermaid_file<'a>(trees: &'a [&'a [NodeInfo<'a>]]) -> MermaidFile<'a> {
    MermaidFile { trees }
}

/// The indented text rendering; see [`text`].
#[derive(Clone, Copy, Debug)]
pub struct Text<'a> {
    nodes: &'a [NodeInfo<'a>],
    codes: Option<&'a [u8]>,
}

/// The Graphviz rendering; see [`dot`].
#[derive(Clone, Copy, Debug)]
pub struct Dot<'a> {
    nodes: &'a [NodeInfo<'a>],
    codes: Option<&'a [u8]>,
}

/// The Mermaid rendering; see [`mermaid`].
#[derive(Clone, Copy, Debug)]
pub struct Mermaid<'a> {
    nodes: &'a [NodeInfo<'a>],
    codes: Option<&'a [u8]>,
}

/// The text rendering of several trees; see [`text_file`].
#[derive(Clone, Copy, Debug)]
pub struct TextFile<'a> {
    trees: &'a [&'a [NodeInfo<'a>]],
}

/// The Graphviz rendering of several trees; see [`dot_file`].
#[derive(Clone, Copy, Debug)]
pub struct DotFile<'a> {
    trees: &'a [&'a [NodeInfo<'a>]],
}

/// The Mermaid rendering of several trees; see [`mermaid_file`].
#[derive(Clone, Copy, Debug)]
pub struct MermaidFile<'a> {
    trees: &'a [&'a [NodeInfo<'a>]],
}

macro_rules! with_statuses {
    ($($ty:ident),*) => {$(
        impl<'a> $ty<'a> {
            /// Shows each node's status: wire codes indexed by node id, as
            /// [`crate::Recorder::codes`] gives them.
            pub fn with_statuses(self, codes: &'a [u8]) -> Self {
                $ty { codes: Some(codes), ..self }
            }

            fn scope(&self) -> Scope<'a> {
                Scope { nodes: self.nodes, codes: self.codes, file: &[], index: None }
            }
        }
    )*};
}
with_statuses!(Text, Dot, Mermaid);

/// One tree as a rendering draws it: alone, or as one of a file's trees.
#[derive(Clone, Copy)]
struct Scope<'a> {
    nodes: &'a [NodeInfo<'a>],
    codes: Option<&'a [u8]>,
    /// The trees drawn together; a `subtree` of one of them is drawn as a
    /// link to it rather than with its nodes. Empty for a tree alone.
    file: &'a [&'a [NodeInfo<'a>]],
    /// This tree's place in `file`, which prefixes its node ids.
    index: Option<usize>,
}

impl<'a> Scope<'a> {
    /// The trees of `file`, each knowing its place.
    fn all(file: &'a [&'a [NodeInfo<'a>]]) -> impl Iterator<Item = Scope<'a>> {
        file.iter().enumerate().map(move |(i, nodes)| Scope {
            nodes,
            codes: None,
            file,
            index: Some(i),
        })
    }

    fn status(&self, id: NodeId) -> Option<Option<Status>> {
        self.codes
            .map(|c| c.get(id).copied().and_then(Status::from_wire_code))
    }

    /// The node's id in the drawing.
    fn id(&self, id: NodeId) -> Id {
        Id(self.index, id)
    }

    /// For a `subtree` node whose tree is another of `file`, that tree's
    /// place in `file`.
    fn link(&self, id: NodeId) -> Option<usize> {
        if self.nodes[id].kind != NodeKind::Subtree || self.file.is_empty() {
            return None;
        }
        let root = NodeInfo::children(self.nodes, id).next()?;
        self.file
            .iter()
            .position(|t| t.first().is_some_and(|r| r.tree == root.tree))
            .filter(|&j| Some(j) != self.index)
    }

    /// Whether the node is drawn: it is not inside a linked subtree.
    fn drawn(&self, id: NodeId) -> bool {
        let mut at = self.nodes[id].parent;
        while let Some(p) = at {
            if self.link(p).is_some() {
                return false;
            }
            at = self.nodes[p].parent;
        }
        true
    }

    fn drawn_nodes(self) -> impl Iterator<Item = &'a NodeInfo<'a>> {
        self.nodes.iter().filter(move |n| self.drawn(n.id))
    }

    /// The id, in the drawing, of the root of the tree at `file[j]`.
    fn root_of(&self, j: usize) -> Id {
        let root = self.file[j].iter().find(|n| n.parent.is_none());
        Id(Some(j), root.map_or(0, |n| n.id))
    }
}

/// A node's id in a drawing: `n4` alone, `t1n4` for the second of a file's
/// trees.
struct Id(Option<usize>, NodeId);

impl Display for Id {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(tree) => write!(f, "t{tree}n{}", self.1),
            None => write!(f, "n{}", self.1),
        }
    }
}

/// The name of a tree from its `NODES`.
fn tree_name<'a>(nodes: &[NodeInfo<'a>]) -> &'a str {
    nodes.first().map_or("tree", |n| n.tree)
}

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

fn is_last_child(nodes: &[NodeInfo<'_>], id: NodeId) -> bool {
    let parent = nodes[id].parent;
    !nodes.iter().any(|n| n.parent == parent && n.id > id)
}

/// What a node is called: its label, with its kind when the label is the
/// user's and the node is not a leaf (`unknown area (sequence)`).
struct Title<'a>(&'a NodeInfo<'a>);

impl Display for Title<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let n = self.0;
        match (n.labelled, n.kind) {
            (true, NodeKind::Subtree) => write!(f, "{} (subtree)", n.label),
            (true, _) if n.type_name.is_some() => {
                write!(f, "{} ({})", n.label, n.type_name.unwrap_or_default())
            }
            (true, kind) if !kind.is_leaf() => write!(f, "{} ({})", n.label, kind.keyword()),
            _ => f.write_str(n.label),
        }
    }
}

impl Display for Text<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        self.scope().text(f)
    }
}

impl Display for TextFile<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for scope in Scope::all(self.trees) {
            if scope.index != Some(0) {
                writeln!(f)?;
            }
            writeln!(f, "{}:", tree_name(scope.nodes))?;
            scope.text(f)?;
        }
        Ok(())
    }
}

impl Scope<'_> {
    fn text(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for root in self.nodes.iter().filter(|n| n.parent.is_none()) {
            self.line(f, root.id, 0)?;
        }
        Ok(())
    }

    fn line(&self, f: &mut Formatter<'_>, id: NodeId, depth: usize) -> fmt::Result {
        let node = &self.nodes[id];
        if depth > 0 {
            // One column per ancestor below the root: a bar while it has
            // siblings still to come.
            let mut ancestors = [0usize; 64];
            let mut count = 0;
            let mut at = node.parent;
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
        if let Some(arm) = node.arm {
            write!(f, "{arm} => ")?;
        }
        if let Some(j) = self.link(id) {
            let target = tree_name(self.file[j]);
            return if node.labelled {
                writeln!(f, "{} (subtree({target}))", node.label)
            } else {
                writeln!(f, "subtree({})", node.label)
            };
        }
        writeln!(f, "{}", Title(node))?;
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
    match kind.info().family {
        Family::Leaf if kind == NodeKind::Condition => "ellipse",
        Family::Leaf => "box, style=\"rounded,filled\"",
        Family::Subtree => "box3d",
        Family::Decorator => "diamond",
        Family::Control | Family::Conditional => "box",
    }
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

/// The graph's default node and edge attributes.
const DOT_DEFAULTS: &str = "  node [fontname=\"Helvetica\", style=filled, fillcolor=\"#ffffff\"];\n  edge [fontname=\"Helvetica\", fontsize=10];\n";

impl Display for Dot<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        writeln!(f, "digraph \"{}\" {{", DotEscaped(tree_name(self.nodes)))?;
        f.write_str(DOT_DEFAULTS)?;
        self.scope().dot(f, "  ")?;
        writeln!(f, "}}")
    }
}

impl Display for DotFile<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        writeln!(f, "digraph {{")?;
        writeln!(f, "  graph [fontname=\"Helvetica\"];")?;
        f.write_str(DOT_DEFAULTS)?;
        for scope in Scope::all(self.trees) {
            writeln!(f, "  subgraph cluster_{} {{", scope.index.unwrap_or(0))?;
            writeln!(f, "    label=\"{}\";", DotEscaped(tree_name(scope.nodes)))?;
            scope.dot(f, "    ")?;
            writeln!(f, "  }}")?;
        }
        // Outside the clusters: an edge inside one would pull the other
        // tree's root into it.
        for scope in Scope::all(self.trees) {
            for n in scope.drawn_nodes() {
                if let Some(j) = scope.link(n.id) {
                    let (from, to) = (scope.id(n.id), scope.root_of(j));
                    writeln!(f, "  {from} -> {to} [style=dashed];")?;
                }
            }
        }
        writeln!(f, "}}")
    }
}

impl Scope<'_> {
    /// The drawn nodes, then the edges between them, each line after `indent`.
    fn dot(&self, f: &mut Formatter<'_>, indent: &str) -> fmt::Result {
        for n in self.drawn_nodes() {
            let mut title = Buffer::new();
            let _ = write!(title, "{}", Title(n));
            write!(
                f,
                "{indent}{} [label=\"{}\", shape={}",
                self.id(n.id),
                DotEscaped(title.as_str()),
                dot_shape(n.kind)
            )?;
            if let Some(status) = self.status(n.id) {
                write!(f, ", fillcolor=\"{}\"", color(status))?;
            }
            writeln!(f, "];")?;
        }
        for n in self.drawn_nodes() {
            let Some(p) = n.parent else { continue };
            write!(f, "{indent}{} -> {}", self.id(p), self.id(n.id))?;
            if let Some(arm) = n.arm {
                write!(f, " [label=\"{}\"]", DotEscaped(arm))?;
            }
            writeln!(f, ";")?;
        }
        Ok(())
    }
}

/// Writes `s` for a Mermaid quoted label: quotes, angle brackets, `#` and
/// `|` as entities, which Mermaid would otherwise read as syntax.
struct MermaidEscaped<'a>(&'a str);

impl Display for MermaidEscaped<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '"' => f.write_str("#quot;")?,
                '<' => f.write_str("#lt;")?,
                '>' => f.write_str("#gt;")?,
                '#' => f.write_str("#35;")?,
                '|' => f.write_str("#124;")?,
                c => f.write_char(c)?,
            }
        }
        Ok(())
    }
}

impl Display for Mermaid<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        writeln!(f, "flowchart TD")?;
        let scope = self.scope();
        scope.mermaid(f, "  ")?;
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
                    .filter(|n| scope.status(n.id) == Some(status))
                {
                    writeln!(f, "  class {} {class}", scope.id(n.id))?;
                }
            }
        }
        Ok(())
    }
}

impl Display for MermaidFile<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        writeln!(f, "flowchart TD")?;
        for scope in Scope::all(self.trees) {
            writeln!(
                f,
                "  subgraph t{} [\"{}\"]",
                scope.index.unwrap_or(0),
                MermaidEscaped(tree_name(scope.nodes))
            )?;
            scope.mermaid(f, "    ")?;
            writeln!(f, "  end")?;
        }
        for scope in Scope::all(self.trees) {
            for n in scope.drawn_nodes() {
                if let Some(j) = scope.link(n.id) {
                    writeln!(f, "  {} -.-> {}", scope.id(n.id), scope.root_of(j))?;
                }
            }
        }
        Ok(())
    }
}

impl Scope<'_> {
    /// The drawn nodes, then the links between them, each line after `indent`.
    fn mermaid(&self, f: &mut Formatter<'_>, indent: &str) -> fmt::Result {
        for n in self.drawn_nodes() {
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
                "{indent}{}{open}\"{}\"{close}",
                self.id(n.id),
                MermaidEscaped(title.as_str())
            )?;
        }
        for n in self.drawn_nodes() {
            let Some(p) = n.parent else { continue };
            match n.arm {
                Some(arm) => writeln!(
                    f,
                    "{indent}{} -->|\"{}\"| {}",
                    self.id(p),
                    MermaidEscaped(arm),
                    self.id(n.id)
                )?,
                None => writeln!(f, "{indent}{} --> {}", self.id(p), self.id(n.id))?,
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

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::string::ToString;

    const fn node(
        id: NodeId,
        kind: NodeKind,
        label: &'static str,
        parent: Option<NodeId>,
        arm: Option<&'static str>,
        tree: &'static str,
    ) -> NodeInfo<'static> {
        NodeInfo {
            id,
            kind,
            label,
            labelled: false,
            parent,
            arm,
            type_name: None,
            line: 0,
            tree,
        }
    }

    /// `Main` switches on the mood; its first arm is `subtree(Door)`, whose
    /// node is spliced in after `Main`'s own, as compiled trees have it.
    const MAIN: &[NodeInfo] = &[
        node(0, NodeKind::Switch, "switch(c.mood)", None, None, "Main"),
        node(
            1,
            NodeKind::Subtree,
            "Door",
            Some(0),
            Some("Mood::Angry"),
            "Main",
        ),
        node(
            2,
            NodeKind::Action,
            "c.calm()",
            Some(0),
            Some("Mood::Calm | Mood::Sad"),
            "Main",
        ),
        node(3, NodeKind::Condition, "c.door_open", Some(1), None, "Door"),
    ];
    const DOOR: &[NodeInfo] = &[node(
        0,
        NodeKind::Condition,
        "c.door_open",
        None,
        None,
        "Door",
    )];

    #[test]
    fn arms_show_their_patterns() {
        assert_eq!(
            text(MAIN).to_string(),
            "switch(c.mood)\n├─ Mood::Angry => Door\n│  └─ c.door_open\n└─ Mood::Calm | Mood::Sad => c.calm()\n"
        );
        assert_eq!(
            text(MAIN).with_statuses(&[1, 1, 0, 2]).to_string(),
            "▶ switch(c.mood)\n├─ ▶ Mood::Angry => Door\n│  └─ ✓ c.door_open\n└─ · Mood::Calm | Mood::Sad => c.calm()\n"
        );
        let dot = dot(MAIN).to_string();
        assert!(
            dot.contains("  n0 -> n1 [label=\"Mood::Angry\"];\n"),
            "{dot}"
        );
        assert!(dot.contains("  n1 -> n3;\n"), "{dot}");
        let mermaid = mermaid(MAIN).to_string();
        assert!(
            mermaid.contains("  n0 -->|\"Mood::Angry\"| n1\n"),
            "{mermaid}"
        );
        // `|` would end the label.
        assert!(
            mermaid.contains("  n0 -->|\"Mood::Calm #124; Mood::Sad\"| n2\n"),
            "{mermaid}"
        );
    }

    #[test]
    fn a_file_draws_each_tree_once() {
        let file: &[&[NodeInfo]] = &[MAIN, DOOR];
        assert_eq!(
            text_file(file).to_string(),
            "Main:\nswitch(c.mood)\n├─ Mood::Angry => subtree(Door)\n└─ Mood::Calm | Mood::Sad => c.calm()\n\nDoor:\nc.door_open\n"
        );
        let dot = dot_file(file).to_string();
        assert_eq!(dot.matches("digraph").count(), 1, "{dot}");
        assert!(dot.contains("  subgraph cluster_1 {\n    label=\"Door\";\n    t1n0 [label=\"c.door_open\", shape=ellipse];\n  }\n"), "{dot}");
        assert!(dot.contains("  t0n1 -> t1n0 [style=dashed];\n"), "{dot}");
        assert!(!dot.contains("t0n3"), "{dot}");
        let mermaid = mermaid_file(file).to_string();
        assert_eq!(mermaid.matches("flowchart TD").count(), 1, "{mermaid}");
        assert!(
            mermaid.contains("  subgraph t0 [\"Main\"]\n    t0n0[\"switch(c.mood)\"]\n"),
            "{mermaid}"
        );
        assert!(
            mermaid.contains("    t0n0 -->|\"Mood::Angry\"| t0n1\n"),
            "{mermaid}"
        );
        assert!(mermaid.contains("  t0n1 -.-> t1n0\n"), "{mermaid}");
        assert!(!mermaid.contains("t0n3"), "{mermaid}");
    }

    #[test]
    fn a_subtree_from_elsewhere_is_drawn_inside() {
        let file: &[&[NodeInfo]] = &[MAIN];
        let text = text_file(file).to_string();
        assert!(
            text.contains("├─ Mood::Angry => Door\n│  └─ c.door_open\n"),
            "{text}"
        );
        let mermaid = mermaid_file(file).to_string();
        assert!(
            mermaid.contains("    t0n1 --> t0n3\n") && !mermaid.contains("-.->"),
            "{mermaid}"
        );
    }
}
