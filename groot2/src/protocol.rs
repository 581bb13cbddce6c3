//! BehaviorTree.CPP 4.10's Groot2 protocol (`groot2_protocol.h`), and the
//! replies its `Groot2Publisher::serverLoop` gives.
//!
//! A request is a multipart message whose first frame is a 6-byte header:
//! the protocol byte ([`PROTOCOL_ID`]), the request type (one of the
//! constants below) and a `u32` id chosen by the client, little-endian. A
//! reply echoes the header (the protocol byte always 2, whatever the request
//! said), adds the tree's 16-byte UUID to the same frame, and carries the
//! answer in the frames after it. A request the publisher cannot serve is
//! answered with two frames, `error` and why, and no header.

use crate::{Shared, msgpack};
use bytes::Bytes;
use std::sync::atomic::Ordering;
use std::time::{SystemTime, UNIX_EPOCH};

/// The protocol byte of BT.CPP 4's Groot2 messages.
pub const PROTOCOL_ID: u8 = 2;
/// The length of a request's header frame.
pub const REQUEST_HEADER_LEN: usize = 6;
/// The length of a reply's header frame: the request's header and the UUID.
pub const REPLY_HEADER_LEN: usize = 22;

/// The whole tree as XML, with `_uid` and `_fullpath` on its nodes.
pub const FULL_TREE: u8 = b'T';
/// Every node's status: 3 bytes each, the `u16` uid and the status byte.
pub const STATUS: u8 = b'S';
/// The blackboards named in the second frame (`;`-separated), as
/// MessagePack.
pub const BLACKBOARD: u8 = b'B';
/// Insert a breakpoint or hook (not supported: an error reply).
pub const HOOK_INSERT: u8 = b'I';
/// Remove a hook.
pub const HOOK_REMOVE: u8 = b'R';
/// Sent by the program when a breakpoint is reached (never a request).
pub const BREAKPOINT_REACHED: u8 = b'N';
/// Unlock a breakpoint.
pub const BREAKPOINT_UNLOCK: u8 = b'U';
/// The hooks, as a JSON array.
pub const HOOKS_DUMP: u8 = b'D';
/// Remove every hook.
pub const REMOVE_ALL_HOOKS: u8 = b'A';
/// Disable every hook.
pub const DISABLE_ALL_HOOKS: u8 = b'X';
/// Start (second frame `start`) or stop (`stop`) recording transitions.
pub const TOGGLE_RECORDING: u8 = b'r';
/// The transitions recorded since the last such request: 9 bytes each.
pub const GET_TRANSITIONS: u8 = b't';

/// A status byte in the status reply: BT.CPP's status code, or for a node
/// that went idle, 10 plus the code it had before (so Groot2 can still
/// colour it by how it finished).
pub const IDLE_AFTER: u8 = 10;

/// The server side of the protocol, over what the tick path publishes.
pub(crate) struct Replier {
    pub shared: std::sync::Arc<Shared>,
    /// Where the next transitions request starts reading the ring.
    pub read_from: u64,
}

/// The error reply: `error`, then why, as BT.CPP's `sendErrorReply`.
fn error(why: &'static str) -> Vec<Bytes> {
    vec![
        Bytes::from_static(b"error"),
        Bytes::from_static(why.as_bytes()),
    ]
}

impl Replier {
    /// The reply to the request made of `frames`.
    pub fn reply(&mut self, frames: &[Bytes]) -> Vec<Bytes> {
        let Some(head) = frames.first().filter(|f| f.len() == REQUEST_HEADER_LEN) else {
            return error("wrong request header");
        };
        let kind = head[1];
        let mut header = Vec::with_capacity(REPLY_HEADER_LEN);
        header.push(PROTOCOL_ID);
        header.extend_from_slice(&head[1..]);
        header.extend_from_slice(&self.shared.uuid);
        let mut reply = vec![Bytes::from(header)];
        // The second frame, where the request needs exactly one.
        let arg = (frames.len() == 2).then(|| &frames[1]);
        let shared = &self.shared;
        match kind {
            FULL_TREE => reply.push(Bytes::from(shared.xml.clone())),
            STATUS => {
                let mut out = Vec::with_capacity(3 * shared.status_order.len());
                for &id in &shared.status_order {
                    out.extend_from_slice(&shared.uids[id].to_le_bytes());
                    out.push(shared.codes[id].load(Ordering::Relaxed));
                }
                reply.push(Bytes::from(out));
            }
            BLACKBOARD => {
                let Some(names) = arg else {
                    return error("must be 2 parts message");
                };
                reply.push(Bytes::from(self.blackboards(names)));
            }
            HOOK_INSERT => {
                if arg.is_none() {
                    return error("must be 2 parts message");
                }
                return error("breakpoints and hooks are not supported");
            }
            // What BT.CPP answers while it has no hooks: nothing to unlock
            // or remove, an empty list, and nothing to do.
            BREAKPOINT_UNLOCK | HOOK_REMOVE => {
                if arg.is_none() {
                    return error("must be 2 parts message");
                }
                return error("Node ID not found");
            }
            HOOKS_DUMP => reply.push(Bytes::from_static(b"[]")),
            REMOVE_ALL_HOOKS | DISABLE_ALL_HOOKS => {}
            TOGGLE_RECORDING => {
                let Some(cmd) = arg else {
                    return error("must be 2 parts message");
                };
                if &cmd[..] == b"start" {
                    // The order the tick path reads them in, reversed: it
                    // records only once the flag is up, with this start.
                    let now = shared.epoch.elapsed().as_micros() as u64;
                    shared.recording_since.store(now, Ordering::Relaxed);
                    self.read_from = shared.ring.head();
                    shared.recording.store(true, Ordering::Release);
                    let wall = SystemTime::now()
                        .duration_since(UNIX_EPOCH)
                        .unwrap_or_default()
                        .as_micros();
                    reply.push(Bytes::from(wall.to_string()));
                } else if &cmd[..] == b"stop" {
                    shared.recording.store(false, Ordering::Release);
                }
            }
            GET_TRANSITIONS => {
                let mut out = Vec::new();
                self.read_from = shared.ring.read_since(self.read_from, &mut out);
                reply.push(Bytes::from(out));
            }
            _ => return error("Request not recognized"),
        }
        reply
    }

    /// BT.CPP's blackboard dump: a JSON object with an entry per requested
    /// name it knows (here the main tree's, the context), as MessagePack;
    /// `null` when it knows none.
    fn blackboards(&self, names: &[u8]) -> Vec<u8> {
        let mut json = serde_json::Value::Null;
        if let Some(bb) = &self.shared.blackboard {
            let snapshot = bb.json.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(ctx) = snapshot.as_ref() {
                for name in names.split(|&b| b == b';') {
                    if name == self.shared.main_tree.as_bytes() {
                        let mut map = serde_json::Map::new();
                        map.insert(self.shared.main_tree.clone(), ctx.clone());
                        json = serde_json::Value::Object(map);
                    }
                }
            }
        }
        let mut out = Vec::new();
        msgpack::encode(&json, &mut out);
        out
    }
}
