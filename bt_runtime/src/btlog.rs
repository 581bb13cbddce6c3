//! BehaviorTree.CPP's `.btlog` replay format (its `FileLogger2`), so a run
//! of a compiled tree can be replayed in Groot2.
//!
//! The file is: `BTCPP4-FileLogger2`, a protocol byte (1), the tree's XML
//! with a `_uid` on every node (its length first, as a little-endian `i32`),
//! the start time in microseconds since the Unix epoch (`i64`), then one
//! 9-byte record per status change: 6 bytes of microseconds since the
//! start, the node's `u16` uid, its new status (STATUS-2 wire codes).

use crate::observe::{Event, transitions};
use crate::{NodeId, NodeInfo, NodeKind, Observer, Status};
use std::borrow::ToOwned;
use std::format;
use std::io::{self, Write};
use std::string::String;
use std::time::{Duration, SystemTime, UNIX_EPOCH};
use std::vec::Vec;

/// Writes a `.btlog` of every status change it observes.
///
/// Time is the caller's: set it with [`set_time`](Self::set_time) (the
/// simulation's clock, say) before each tick; records are stamped with it,
/// relative to the wall-clock start written in the header.
pub struct BtLog<'a, W: Write> {
    out: W,
    nodes: &'a [NodeInfo<'a>],
    /// BT.CPP's uid of each node: 1-based, pre-order, a subtree's nodes
    /// right after its `SubTree` node.
    uids: Vec<u16>,
    codes: Vec<u8>,
    now: Duration,
    error: Option<io::Error>,
}

impl<'a, W: Write> BtLog<'a, W> {
    /// Writes the header for the tree `nodes` (its `Tree::NODES`) to `out`.
    pub fn new(nodes: &'a [NodeInfo<'a>], mut out: W) -> io::Result<Self> {
        let uids = uids(nodes);
        let xml = tree_xml(nodes, &uids);
        out.write_all(b"BTCPP4-FileLogger2")?;
        out.write_all(&[1])?;
        out.write_all(&(xml.len() as i32).to_le_bytes())?;
        out.write_all(xml.as_bytes())?;
        let start = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .unwrap_or_default();
        out.write_all(&(start.as_micros() as i64).to_le_bytes())?;
        Ok(BtLog {
            out,
            nodes,
            uids,
            codes: std::vec![0; nodes.len()],
            now: Duration::ZERO,
            error: None,
        })
    }

    /// Sets the time of the next records, since the log began.
    pub fn set_time(&mut self, since_start: Duration) {
        self.now = since_start;
    }

    /// Flushes and gives the writer back, or the first write error.
    pub fn finish(mut self) -> io::Result<W> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.flush()?;
        Ok(self.out)
    }

    fn record(&mut self, node: NodeId, code: u8) {
        if self.codes[node] == code || self.error.is_some() {
            return;
        }
        self.codes[node] = code;
        let micros = (self.now.as_micros() as u64).to_le_bytes();
        let mut rec = [0u8; 9];
        rec[..6].copy_from_slice(&micros[..6]);
        rec[6..8].copy_from_slice(&self.uids[node].to_le_bytes());
        rec[8] = code;
        // An observer cannot fail the tree: the first error is kept for `finish`.
        if let Err(e) = self.out.write_all(&rec) {
            self.error = Some(e);
        }
    }
}

impl<W: Write> Observer for BtLog<'_, W> {
    fn on_enter(&mut self, node: NodeId) {
        transitions(self.nodes, Event::Enter(node), |n, code| {
            self.record(n, code)
        });
    }

    fn on_result(&mut self, node: NodeId, status: Status) {
        transitions(self.nodes, Event::Result(node, status), |n, code| {
            self.record(n, code)
        });
    }

    fn on_halt(&mut self, node: NodeId) {
        transitions(self.nodes, Event::Halt(node), |n, code| {
            self.record(n, code)
        });
    }
}

/// A compiled tree's `NODES` as BehaviorTree.CPP v4 XML, as BT.CPP's
/// `WriteTreeToXML` writes a tree with metadata (`_uid`, `_fullpath`): the
/// export of a `bt!` tree from its metadata alone, with the leaves' IDs taken
/// from their labels. For the full export of a `.bt` file, parameters and
/// ports included, use `btc export` (the `bt_xml` crate).
pub fn xml(nodes: &[NodeInfo]) -> String {
    tree_xml(nodes, &uids(nodes))
}

/// BT.CPP's uid of each node, by node id, as the XML's `_uid` and the log's
/// records name it: BT.CPP numbers nodes from 1 in pre-order, a subtree's
/// nodes right after its `SubTree` node; here they follow the tree's own
/// nodes.
pub fn uids(nodes: &[NodeInfo]) -> Vec<u16> {
    let mut uids = std::vec![0u16; nodes.len()];
    let mut next = 1u16;
    let mut stack: Vec<NodeId> = nodes
        .iter()
        .filter(|n| n.parent.is_none())
        .map(|n| n.id)
        .rev()
        .collect();
    while let Some(id) = stack.pop() {
        uids[id] = next;
        next = next.saturating_add(1);
        let kids: Vec<NodeId> = NodeInfo::children(nodes, id).map(|n| n.id).collect();
        stack.extend(kids.into_iter().rev());
    }
    uids
}

/// BT.CPP's element name for a node: the catalogue's, except for the
/// user's leaves, which are named after their source text, and custom
/// nodes, after their type.
pub fn element(n: &NodeInfo) -> String {
    match n.kind {
        NodeKind::Condition | NodeKind::Action | NodeKind::Task => leaf_id(n),
        _ if n.type_name.is_some() => n.type_name.unwrap_or_default().into(),
        kind => kind.info().btcpp.into(),
    }
}

/// A leaf's ID from its source text: the CamelCase of the last name in the
/// path it starts with (`agent.explore(Mode::Solo)` is `Explore`,
/// `agent.model_confidence > 0.7` is `ModelConfidence`).
/// A user's label gives its words instead: `"drop parcel"` is `DropParcel`.
pub fn leaf_id(n: &NodeInfo) -> String {
    let label = n.label;
    let word: String = if n.labelled {
        label
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty())
            .collect::<Vec<_>>()
            .join("_")
    } else {
        let start = label.trim_start_matches(|c: char| !(c.is_alphanumeric() || c == '_'));
        let path: String = start
            .chars()
            .take_while(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | ':'))
            .collect();
        path.rsplit(['.', ':'])
            .find(|w| !w.is_empty())
            .unwrap_or("")
            .to_owned()
    };
    let mut out = String::new();
    for part in word.split('_').filter(|p| !p.is_empty()) {
        let mut chars = part.chars();
        if let Some(c) = chars.next() {
            out.extend(c.to_uppercase());
            out.push_str(chars.as_str());
        }
    }
    if !out.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) {
        out.insert_str(0, "Leaf");
    }
    out.retain(|c| c.is_ascii_alphanumeric() || c == '_');
    out
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

/// The tree's XML as BT.CPP's `WriteTreeToXML(tree, true, true)` writes it:
/// one `<BehaviorTree>` per tree instance, `_uid` on every node, and a
/// `<TreeNodesModel>` of the leaves.
fn tree_xml(nodes: &[NodeInfo], uids: &[u16]) -> String {
    use std::fmt::Write as _;
    let mut xml = String::from("<root BTCPP_format=\"4\">\n");
    // Each root of a tree instance: the main root, and each subtree's root.
    let mut instances: Vec<(NodeId, String)> = Vec::new();
    for root in nodes.iter().filter(|n| n.parent.is_none()) {
        instances.push((root.id, String::new()));
    }
    let mut i = 0;
    while i < instances.len() {
        let (root, path) = instances[i].clone();
        let name = nodes[root].tree;
        let _ = writeln!(
            xml,
            "    <BehaviorTree ID=\"{}\" _fullpath=\"{}\">",
            escape(name),
            escape(&path)
        );
        let mut stack = std::vec![(root, 2usize)];
        let mut open: Vec<(usize, String)> = Vec::new();
        while let Some((id, depth)) = stack.pop() {
            while open.last().is_some_and(|(d, _)| *d >= depth) {
                let (d, e) = open.pop().unwrap_or_default();
                let _ = writeln!(xml, "{}</{e}>", "    ".repeat(d));
            }
            let n = &nodes[id];
            let el = element(n);
            let pad = "    ".repeat(depth);
            if n.kind == NodeKind::Subtree {
                let sub = NodeInfo::children(nodes, id).next();
                let sub_name = sub.map_or(n.label, |s| s.tree);
                let full = format!("{sub_name}::{}", uids[id]);
                let _ = writeln!(
                    xml,
                    "{pad}<SubTree ID=\"{}\" _fullpath=\"{}\" _uid=\"{}\"/>",
                    escape(sub_name),
                    escape(&full),
                    uids[id]
                );
                if let Some(s) = sub {
                    instances.push((s.id, full));
                }
                continue;
            }
            let kids: Vec<NodeId> = NodeInfo::children(nodes, id).map(|c| c.id).collect();
            let attrs = format!("name=\"{}\" _uid=\"{}\"", escape(n.label), uids[id]);
            if kids.is_empty() {
                let _ = writeln!(xml, "{pad}<{el} {attrs}/>");
            } else {
                let _ = writeln!(xml, "{pad}<{el} {attrs}>");
                open.push((depth, el));
                stack.extend(kids.into_iter().rev().map(|k| (k, depth + 1)));
            }
        }
        while let Some((d, e)) = open.pop() {
            let _ = writeln!(xml, "{}</{e}>", "    ".repeat(d));
        }
        xml.push_str("    </BehaviorTree>\n");
        i += 1;
    }
    xml.push_str("    <TreeNodesModel>\n");
    let mut seen: Vec<(String, &str)> = Vec::new();
    for n in nodes {
        if !n.kind.is_users() {
            continue;
        }
        let kind = n.kind.info().btcpp;
        let id = element(n);
        if !seen.iter().any(|(s, _)| *s == id) {
            seen.push((id, kind));
        }
    }
    seen.sort();
    for (id, kind) in seen {
        let _ = writeln!(xml, "        <{kind} ID=\"{id}\"/>");
    }
    xml.push_str("    </TreeNodesModel>\n</root>\n");
    xml
}

#[cfg(test)]
mod tests {
    use super::*;

    const NODES: &[NodeInfo] = &[
        NodeInfo {
            id: 0,
            kind: NodeKind::Sequence,
            label: "sequence",
            labelled: false,
            parent: None,
            arm: None,
            type_name: None,
            line: 1,
            tree: "Main",
        },
        NodeInfo {
            id: 1,
            kind: NodeKind::Subtree,
            label: "Door",
            labelled: false,
            parent: Some(0),
            arm: None,
            type_name: None,
            line: 2,
            tree: "Main",
        },
        NodeInfo {
            id: 2,
            kind: NodeKind::Action,
            label: "ctx.pass_through()",
            labelled: false,
            parent: Some(0),
            arm: None,
            type_name: None,
            line: 3,
            tree: "Main",
        },
        NodeInfo {
            id: 3,
            kind: NodeKind::Condition,
            label: "ctx.door_open",
            labelled: false,
            parent: Some(1),
            arm: None,
            type_name: None,
            line: 1,
            tree: "Door",
        },
    ];

    #[test]
    fn metadata_exports_as_xml() {
        let x = xml(NODES);
        assert!(x.starts_with("<root BTCPP_format=\"4\">\n    <BehaviorTree ID=\"Main\" _fullpath=\"\">\n        <Sequence name=\"sequence\" _uid=\"1\">"), "{x}");
        assert!(
            x.contains("<PassThrough name=\"ctx.pass_through()\" _uid=\"4\"/>"),
            "{x}"
        );
    }

    #[test]
    fn uids_follow_bt_cpp_preorder_through_subtrees() {
        // The subtree's root (id 3) comes right after its SubTree node.
        assert_eq!(uids(NODES), [1, 2, 4, 3]);
    }

    #[test]
    fn header_xml_and_records() {
        let mut log = BtLog::new(NODES, Vec::new()).unwrap();
        log.set_time(Duration::from_micros(1500));
        log.on_enter(0);
        log.on_result(3, Status::Success);
        let bytes = log.finish().unwrap();
        assert_eq!(&bytes[..18], b"BTCPP4-FileLogger2");
        assert_eq!(bytes[18], 1);
        let len = i32::from_le_bytes(bytes[19..23].try_into().unwrap()) as usize;
        let xml = std::str::from_utf8(&bytes[23..23 + len]).unwrap();
        assert!(
            xml.contains("<SubTree ID=\"Door\" _fullpath=\"Door::2\" _uid=\"2\"/>"),
            "{xml}"
        );
        assert!(
            xml.contains("<BehaviorTree ID=\"Door\" _fullpath=\"Door::2\">"),
            "{xml}"
        );
        assert!(
            xml.contains("<DoorOpen name=\"ctx.door_open\" _uid=\"3\"/>"),
            "{xml}"
        );
        assert!(xml.contains("<Action ID=\"PassThrough\"/>"), "{xml}");
        let records = &bytes[23 + len + 8..];
        assert_eq!(records.len(), 18);
        // Sequence (uid 1) to RUNNING at 1500 µs; the condition (uid 3) to SUCCESS.
        assert_eq!(records[..9], [0xdc, 0x05, 0, 0, 0, 0, 1, 0, 1]);
        assert_eq!(records[9..], [0xdc, 0x05, 0, 0, 0, 0, 3, 0, 2]);
    }

    #[test]
    fn leaf_ids_are_camel_case() {
        let id = |label: &'static str, labelled: bool| {
            leaf_id(&NodeInfo {
                id: 0,
                kind: NodeKind::Action,
                label,
                labelled,
                parent: None,
                arm: None,
                type_name: None,
                line: 0,
                tree: "T",
            })
        };
        assert_eq!(id("agent.explore(Mode::Solo)", false), "Explore");
        assert_eq!(id("ctx.battery_low", false), "BatteryLow");
        assert_eq!(id("agent.model_confidence > 0.7", false), "ModelConfidence");
        assert_eq!(id("!ctx.ready", false), "Ready");
        assert_eq!(id("()", false), "Leaf");
        assert_eq!(id("drop parcel", true), "DropParcel");
    }
}
