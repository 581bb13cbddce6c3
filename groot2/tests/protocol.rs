//! A Groot2 client, written against the protocol as BehaviorTree.CPP 4.10
//! defines it (`groot2_protocol.h`, `Groot2Publisher::serverLoop`), talking
//! to a publisher over loopback TCP while a real tree ticks. Every byte the
//! client expects is spelled out here, not taken from the crate. Every
//! receive has a timeout, so a broken server fails the test instead of
//! hanging it.

use bt::btlog::BtLog;
use bt::{Both, Status, bt};
use bt_groot2::Publisher;
use bytes::Bytes;
use std::io::Write;
use std::net::{TcpListener, TcpStream};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};
use zeromq::{ReqSocket, Socket, SocketRecv, SocketSend, ZmqMessage};

#[derive(serde::Serialize)]
struct Bot {
    door_open: bool,
    steps: u32,
    goal: u32,
}

impl Bot {
    fn new() -> Bot {
        Bot {
            door_open: false,
            steps: 0,
            goal: 2,
        }
    }

    fn walk(&mut self) -> Status {
        self.steps += 1;
        if self.steps.is_multiple_of(self.goal) {
            Status::Success
        } else {
            Status::Running
        }
    }

    fn open(&mut self) {
        self.door_open = true;
    }
}

bt! {
    /// Ids: 0 sequence, 1 fallback, 2 door_open, 3 subtree, 4 walk, then
    /// the subtree's 5 sequence, 6 open. BT.CPP's uids: 1, 2, 3, 4, 7, 5, 6.
    tree Errand(b: Bot) {
        sequence {
            fallback {
                condition(b.door_open)
                subtree(OpenDoor)
            }
            "walk": action(b.walk())
        }
    }

    tree OpenDoor(b: Bot) {
        sequence { action(b.open()) }
    }

    /// Errand with one node more: a different tree to Groot2.
    tree LongErrand(b: Bot) {
        sequence {
            fallback {
                condition(b.door_open)
                subtree(OpenDoor)
            }
            "walk": action(b.walk())
            "walk back": action(b.walk())
        }
    }
}

const RECV_TIMEOUT: Duration = Duration::from_secs(10);

/// A publisher on a free pair of loopback ports (another process may take
/// a port between the probe and the bind, so it tries again).
fn publisher(nodes: &[bt::NodeInfo], blackboard: bool) -> Publisher {
    let mut last = None;
    for _ in 0..20 {
        let port = TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
            .unwrap();
        if port == u16::MAX {
            continue;
        }
        match Publisher::builder(nodes)
            .address("127.0.0.1")
            .port(port)
            .blackboard(blackboard)
            .start()
        {
            Ok(p) => return p,
            Err(e) => last = Some(e),
        }
    }
    panic!("no free port pair: {last:?}");
}

/// A REQ client, as Groot2 connects.
struct Client {
    rt: tokio::runtime::Runtime,
    req: ReqSocket,
}

impl Client {
    fn new(port: u16) -> Client {
        let rt = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap();
        let mut req = ReqSocket::new();
        rt.block_on(async {
            tokio::time::timeout(
                RECV_TIMEOUT,
                req.connect(&format!("tcp://127.0.0.1:{port}")),
            )
            .await
            .expect("connect timed out")
            .unwrap()
        });
        Client { rt, req }
    }

    /// Sends `frames` and returns the reply's frames.
    fn ask(&mut self, frames: &[&[u8]]) -> Vec<Vec<u8>> {
        let msg = ZmqMessage::try_from(
            frames
                .iter()
                .map(|f| Bytes::copy_from_slice(f))
                .collect::<Vec<_>>(),
        )
        .unwrap();
        let req = &mut self.req;
        self.rt.block_on(async {
            tokio::time::timeout(RECV_TIMEOUT, req.send(msg))
                .await
                .expect("send timed out")
                .unwrap();
            let reply = tokio::time::timeout(RECV_TIMEOUT, req.recv())
                .await
                .expect("no reply in time")
                .unwrap();
            reply.into_vec().into_iter().map(|b| b.to_vec()).collect()
        })
    }

    /// A request of type `kind` with id `id`, and its reply.
    fn request(&mut self, kind: u8, id: u32, more: &[&[u8]]) -> Vec<Vec<u8>> {
        let head = header(2, kind, id);
        let mut frames: Vec<&[u8]> = vec![&head];
        frames.extend_from_slice(more);
        self.ask(&frames)
    }
}

/// BT.CPP's `SerializeHeader(RequestHeader)`: protocol, type, id (LE).
fn header(protocol: u8, kind: u8, id: u32) -> [u8; 6] {
    let id = id.to_le_bytes();
    [protocol, kind, id[0], id[1], id[2], id[3]]
}

/// The reply header BT.CPP sends for that request: protocol 2, the same
/// type and id, the tree's UUID.
fn reply_header(kind: u8, id: u32, uuid: [u8; 16]) -> Vec<u8> {
    let mut h = header(2, kind, id).to_vec();
    h.extend_from_slice(&uuid);
    h
}

fn error(why: &str) -> Vec<Vec<u8>> {
    vec![b"error".to_vec(), why.as_bytes().to_vec()]
}

/// The status reply's payload: `(uid, status)` as 3 bytes each.
fn status_bytes(records: &[(u16, u8)]) -> Vec<u8> {
    records
        .iter()
        .flat_map(|&(uid, s)| {
            let u = uid.to_le_bytes();
            [u[0], u[1], s]
        })
        .collect()
}

/// Errand's uids by node id.
const UIDS: [u16; 7] = [1, 2, 3, 4, 7, 5, 6];

/// The status payload for Errand's statuses by node id, in BT.CPP's order:
/// the main tree's nodes, then the subtree's.
fn errand_status(by_id: [u8; 7]) -> Vec<u8> {
    let order = [0, 1, 2, 3, 4, 5, 6];
    status_bytes(&order.map(|id| (UIDS[id], by_id[id])))
}

/// The `(uid, status)` records of a `.btlog`: the runtime's own account of
/// the status changes BT.CPP's loggers see, to check the publisher's
/// against.
fn btlog_records(bytes: &[u8]) -> Vec<(u16, u8)> {
    let len = i32::from_le_bytes(bytes[19..23].try_into().unwrap()) as usize;
    bytes[23 + len + 8..]
        .chunks(9)
        .map(|r| (u16::from_le_bytes([r[6], r[7]]), r[8]))
        .collect()
}

#[test]
fn full_tree_reply_echoes_the_header_and_carries_the_xml() {
    let groot = publisher(Errand::NODES, false);
    let mut c = Client::new(groot.port());
    let reply = c.request(b'T', 0x0403_0201, &[]);
    assert_eq!(reply.len(), 2);
    assert_eq!(reply[0].len(), 22);
    assert_eq!(reply[0][..6], [2, b'T', 1, 2, 3, 4]);
    assert_eq!(reply[0][6..], groot.uuid());
    assert_eq!(reply[0], reply_header(b'T', 0x0403_0201, groot.uuid()));
    let xml = String::from_utf8(reply[1].clone()).unwrap();
    assert_eq!(xml, bt::btlog::xml(Errand::NODES));
    assert!(
        xml.contains("<BehaviorTree ID=\"Errand\" _fullpath=\"\">"),
        "{xml}"
    );
    assert!(
        xml.contains("<SubTree ID=\"OpenDoor\" _fullpath=\"OpenDoor::4\" _uid=\"4\"/>"),
        "{xml}"
    );
    assert!(xml.contains("name=\"walk\" _uid=\"7\""), "{xml}");

    // BT.CPP reads no protocol byte: a request saying 1 is answered as 2.
    let reply = c.ask(&[&header(1, b'T', 7)]);
    assert_eq!(reply[0], reply_header(b'T', 7, groot.uuid()));
}

#[test]
fn the_uuid_is_the_same_for_the_same_tree_and_new_for_another() {
    let first = publisher(Errand::NODES, false);
    let mut c = Client::new(first.port());
    let a = c.request(b'S', 1, &[]);
    let b = c.request(b'T', 2, &[]);
    assert_eq!(a[0][6..], b[0][6..], "one UUID across requests");
    let uuid = a[0][6..].to_vec();
    drop(c);
    drop(first);

    // A second run of the same tree: the same UUID (random in BT.CPP).
    let again = publisher(Errand::NODES, false);
    let mut c = Client::new(again.port());
    assert_eq!(c.request(b'S', 3, &[])[0][6..], uuid[..]);

    // The tree with a node more is another tree.
    let other = publisher(LongErrand::NODES, false);
    let mut c = Client::new(other.port());
    let reply = c.request(b'S', 4, &[]);
    assert_ne!(reply[0][6..], uuid[..]);
    assert_eq!(reply[1].len(), 3 * LongErrand::NODES.len());
}

#[test]
fn status_reply_has_each_node_with_its_current_status() {
    let mut groot = publisher(Errand::NODES, false);
    let mut c = Client::new(groot.port());
    let mut bot = Bot::new();
    let mut tree = Errand::new();

    // Before any tick, every node idle, in BT.CPP's order.
    let reply = c.request(b'S', 9, &[]);
    assert_eq!(reply.len(), 2);
    assert_eq!(reply[0], reply_header(b'S', 9, groot.uuid()));
    assert_eq!(reply[1], errand_status([0; 7]));

    // Tick 1: the door is shut, so the subtree opens it; the fallback
    // succeeds (2) and resets its children: the condition idle after
    // failure (13), the subtree idle after success (12). The walk runs, and
    // so does the sequence.
    assert_eq!(tree.tick_with(&mut bot, &mut groot), Status::Running);
    let reply = c.request(b'S', 10, &[]);
    assert_eq!(reply[1], errand_status([1, 2, 13, 12, 1, 12, 12]));

    // Tick 2: the walk succeeds, and so does the sequence, which resets its
    // children; the condition was not ticked again and keeps its 13.
    assert_eq!(tree.tick_with(&mut bot, &mut groot), Status::Success);
    let reply = c.request(b'S', 11, &[]);
    assert_eq!(reply[1], errand_status([2, 12, 13, 12, 12, 12, 12]));

    // Tick 3: the door is open now.
    assert_eq!(tree.tick_with(&mut bot, &mut groot), Status::Running);
    let reply = c.request(b'S', 12, &[]);
    assert_eq!(reply[1], errand_status([1, 2, 12, 12, 1, 12, 12]));

    // A halt: the running walk and sequence are idle after running (11);
    // the finished fallback keeps its success, as the runtime's observers
    // see a halt (only running nodes are halted).
    tree.halt_with(&mut bot, &mut groot);
    let reply = c.request(b'S', 13, &[]);
    assert_eq!(reply[1], errand_status([11, 2, 12, 12, 11, 12, 12]));
}

#[test]
fn statuses_agree_with_the_btlog_of_the_same_ticks() {
    let mut groot = publisher(LongErrand::NODES, false);
    let mut c = Client::new(groot.port());
    let mut bot = Bot::new();
    bot.goal = 3;
    let mut tree = LongErrand::new();
    let mut log = BtLog::new(LongErrand::NODES, Vec::new()).unwrap();
    for tick in 0..20 {
        if tick == 7 {
            bot.door_open = false;
        }
        tree.tick_with(&mut bot, &mut Both(&mut groot, &mut log));
    }
    let records = btlog_records(&log.finish().unwrap());
    // Replayed as BT.CPP's publisher keeps them: idle after X is 10 + X.
    let mut expected = std::collections::BTreeMap::new();
    for uid in 1..=LongErrand::NODES.len() as u16 {
        expected.insert(uid, 0u8);
    }
    for (uid, code) in records {
        let was = expected[&uid] % 10;
        expected.insert(uid, if code == 0 { 10 + was } else { code });
    }
    let reply = c.request(b'S', 1, &[]);
    let got: std::collections::BTreeMap<u16, u8> = reply[1]
        .chunks(3)
        .map(|r| (u16::from_le_bytes([r[0], r[1]]), r[2]))
        .collect();
    assert_eq!(got, expected);
}

#[test]
fn recording_returns_the_transitions_since_the_start() {
    let mut groot = publisher(Errand::NODES, false);
    let mut c = Client::new(groot.port());
    let mut bot = Bot::new();
    let mut tree = Errand::new();
    // Not recording yet: nothing is kept. Two ticks finish the errand, so
    // that only the root is not idle, as for the fresh .btlog below.
    tree.tick_with(&mut bot, &mut groot);
    assert_eq!(tree.tick_with(&mut bot, &mut groot), Status::Success);
    let reply = c.request(b't', 1, &[]);
    assert_eq!(reply, [reply_header(b't', 1, groot.uuid()), vec![]]);

    // Start: the reply is the wall-clock time in microseconds, in decimal.
    let before = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap()
        .as_micros();
    let reply = c.request(b'r', 2, &[b"start"]);
    let after = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .unwrap()
        .as_micros();
    assert_eq!(reply.len(), 2);
    assert_eq!(reply[0], reply_header(b'r', 2, groot.uuid()));
    let start: u128 = std::str::from_utf8(&reply[1]).unwrap().parse().unwrap();
    assert!(
        before <= start && start <= after,
        "{before} {start} {after}"
    );
    assert!(groot.recording());

    let started = Instant::now();
    let mut log = BtLog::new(Errand::NODES, Vec::new()).unwrap();
    for _ in 0..3 {
        tree.tick_with(&mut bot, &mut Both(&mut groot, &mut log));
    }
    let elapsed = started.elapsed().as_micros() as u64;
    let reply = c.request(b't', 3, &[]);
    assert_eq!(reply[0], reply_header(b't', 3, groot.uuid()));
    let records = &reply[1];
    assert_eq!(records.len() % 9, 0);
    let got: Vec<(u16, u8)> = records
        .chunks(9)
        .map(|r| (u16::from_le_bytes([r[6], r[7]]), r[8]))
        .collect();
    // The same changes, in the same order, as the runtime's .btlog (whose
    // idle is 0 too: transitions carry the new status, not 10 + X).
    assert_eq!(got, btlog_records(&log.finish().unwrap()));
    assert!(!got.is_empty());
    let mut last = 0;
    for r in records.chunks(9) {
        let mut t = [0u8; 8];
        t[..6].copy_from_slice(&r[..6]);
        let t = u64::from_le_bytes(t);
        assert!(last <= t && t <= elapsed + 1000, "{last} {t} {elapsed}");
        last = t;
    }
    // Each transition is returned once.
    assert_eq!(c.request(b't', 4, &[])[1], Vec::<u8>::new());

    // Stop: header alone; what follows is not recorded.
    assert_eq!(
        c.request(b'r', 5, &[b"stop"]),
        [reply_header(b'r', 5, groot.uuid())]
    );
    assert!(!groot.recording());
    tree.tick_with(&mut bot, &mut groot);
    assert_eq!(c.request(b't', 6, &[])[1], Vec::<u8>::new());

    // An unknown command changes nothing; no command is an error.
    assert_eq!(
        c.request(b'r', 7, &[b"pause"]),
        [reply_header(b'r', 7, groot.uuid())]
    );
    assert_eq!(c.request(b'r', 8, &[]), error("must be 2 parts message"));
}

#[test]
fn recording_keeps_the_latest_thousand_transitions() {
    let mut groot = publisher(Errand::NODES, false);
    let mut c = Client::new(groot.port());
    let mut bot = Bot::new();
    let mut tree = Errand::new();
    c.request(b'r', 1, &[b"start"]);
    let mut log = BtLog::new(Errand::NODES, Vec::new()).unwrap();
    for _ in 0..400 {
        tree.tick_with(&mut bot, &mut Both(&mut groot, &mut log));
    }
    let all = btlog_records(&log.finish().unwrap());
    assert!(all.len() > 1000, "{}", all.len());
    let reply = c.request(b't', 2, &[]);
    assert_eq!(reply[1].len(), 9 * 1000);
    let got: Vec<(u16, u8)> = reply[1]
        .chunks(9)
        .map(|r| (u16::from_le_bytes([r[6], r[7]]), r[8]))
        .collect();
    assert_eq!(got, all[all.len() - 1000..]);
}

#[test]
fn blackboard_reply_is_the_context_as_messagepack() {
    let groot = publisher(Errand::NODES, true);
    let port = groot.port();
    let uuid = groot.uuid();
    let bot = Bot {
        door_open: true,
        steps: 300,
        goal: 2,
    };
    let client = std::thread::spawn(move || {
        let mut c = Client::new(port);
        let found = c.request(b'B', 5, &[b"Nothing;Errand"]);
        let unknown = c.request(b'B', 6, &[b"OpenDoor::4"]);
        let one_part = c.request(b'B', 7, &[]);
        (found, unknown, one_part)
    });
    // The ticking thread hands the server a snapshot when asked.
    while !client.is_finished() {
        groot.publish_blackboard(&bot);
        std::thread::sleep(Duration::from_millis(1));
    }
    let (found, unknown, one_part) = client.join().unwrap();
    assert_eq!(found[0], reply_header(b'B', 5, uuid));
    // {"Errand": {"door_open": true, "goal": 2, "steps": 300}}: keys sorted,
    // as nlohmann's json keeps them, the smallest integer forms.
    let mut expected = vec![0x81, 0xa6];
    expected.extend_from_slice(b"Errand");
    expected.extend_from_slice(&[0x83, 0xa9]);
    expected.extend_from_slice(b"door_open");
    expected.extend_from_slice(&[0xc3, 0xa4]);
    expected.extend_from_slice(b"goal");
    expected.extend_from_slice(&[0x02, 0xa5]);
    expected.extend_from_slice(b"steps");
    expected.extend_from_slice(&[0xcd, 0x01, 0x2c]);
    assert_eq!(found[1], expected);
    // No blackboard of that name: `null`.
    assert_eq!(unknown, [reply_header(b'B', 6, uuid), vec![0xc0]]);
    assert_eq!(one_part, error("must be 2 parts message"));

    // Without `blackboard(true)`, the main tree's name is unknown too.
    let quiet = publisher(Errand::NODES, false);
    let mut c = Client::new(quiet.port());
    quiet.publish_blackboard(&bot);
    assert_eq!(c.request(b'B', 8, &[b"Errand"])[1], [0xc0]);
}

#[test]
fn unsupported_requests_get_bt_cpp_replies() {
    let groot = publisher(Errand::NODES, false);
    let mut c = Client::new(groot.port());
    let uuid = groot.uuid();
    let hook = br#"{"uid":2,"position":0,"enabled":true,"mode":0,"once":false,"desired_status":"SUCCESS"}"#;
    assert_eq!(
        c.request(b'I', 1, &[hook]),
        error("breakpoints and hooks are not supported")
    );
    assert_eq!(c.request(b'I', 2, &[]), error("must be 2 parts message"));
    // What a BT.CPP program without hooks answers.
    assert_eq!(
        c.request(b'R', 3, &[br#"{"uid":2,"position":0}"#]),
        error("Node ID not found")
    );
    assert_eq!(c.request(b'U', 4, &[hook]), error("Node ID not found"));
    assert_eq!(c.request(b'U', 5, &[]), error("must be 2 parts message"));
    assert_eq!(
        c.request(b'D', 6, &[]),
        [reply_header(b'D', 6, uuid), b"[]".to_vec()]
    );
    assert_eq!(c.request(b'A', 7, &[]), [reply_header(b'A', 7, uuid)]);
    assert_eq!(c.request(b'X', 8, &[]), [reply_header(b'X', 8, uuid)]);
    // A notification type, and types that do not exist.
    for kind in [b'N', b'Z', 0, 0xff] {
        assert_eq!(c.request(kind, 9, &[]), error("Request not recognized"));
    }
}

#[test]
fn malformed_requests_and_vanishing_clients_stop_neither_server_nor_tick() {
    let mut groot = publisher(Errand::NODES, false);
    let port = groot.port();
    let uuid = groot.uuid();
    let abuse = std::thread::spawn(move || {
        let mut c = Client::new(port);
        // Headers of the wrong size, and an empty one.
        assert_eq!(c.ask(&[&[2, b'S', 0, 0, 0]]), error("wrong request header"));
        assert_eq!(
            c.ask(&[&[2, b'S', 0, 0, 0, 0, 0]]),
            error("wrong request header")
        );
        assert_eq!(c.ask(&[b""]), error("wrong request header"));
        assert_eq!(c.ask(&[b"", b"", b""]), error("wrong request header"));
        // Frames after a request that takes none are ignored, as BT.CPP does.
        let reply = c.ask(&[&header(2, b'S', 1), b"\xff\x00garbage", &[0; 300]]);
        assert_eq!(reply[0], reply_header(b'S', 1, uuid));
        assert_eq!(reply[1].len(), 3 * 7);

        // A connection that never says anything, open all along.
        let silent = TcpStream::connect(("127.0.0.1", port)).unwrap();
        for _ in 0..3 {
            // Not ZeroMQ at all.
            let mut raw = TcpStream::connect(("127.0.0.1", port)).unwrap();
            let _ = raw.write_all(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n\x00\xff\x13garbage");
            drop(raw);
            // Half a ZeroMQ greeting, then gone.
            let mut raw = TcpStream::connect(("127.0.0.1", port)).unwrap();
            let _ = raw.write_all(&[0xff, 0, 0, 0, 0, 0, 0, 0, 1, 0x7f, 3]);
            drop(raw);
            // A client that asks and leaves before the reply.
            let mut gone = Client::new(port);
            let msg = ZmqMessage::from(header(2, b'T', 2).to_vec());
            let req = &mut gone.req;
            gone.rt
                .block_on(async { tokio::time::timeout(RECV_TIMEOUT, req.send(msg)).await })
                .expect("send timed out")
                .unwrap();
            drop(gone);
        }
        // Still serving, the old client and a new one alike.
        let reply = c.request(b'T', 3, &[]);
        assert_eq!(reply[0], reply_header(b'T', 3, uuid));
        let mut fresh = Client::new(port);
        assert_eq!(fresh.request(b'S', 4, &[])[0], reply_header(b'S', 4, uuid));
        drop(silent);
    });
    // The tree ticks all along, and no tick waits for the server.
    let mut bot = Bot::new();
    let mut tree = Errand::new();
    let mut slowest = Duration::ZERO;
    let mut ticks = 0u32;
    while !abuse.is_finished() {
        let t = Instant::now();
        tree.tick_with(&mut bot, &mut groot);
        slowest = slowest.max(t.elapsed());
        ticks += 1;
        std::thread::sleep(Duration::from_micros(200));
    }
    abuse.join().unwrap();
    assert!(ticks > 0);
    assert!(
        slowest < Duration::from_millis(50),
        "a tick took {slowest:?}"
    );
}

#[test]
fn a_dynamic_tree_is_served_from_its_table() {
    let text = "tree Errand(b: Bot) {
        sequence {
            condition(b.door_open)
            \"walk\": action(b.walk())
        }
    }";
    let registry = bt::dynamic::Registry::<Bot>::new()
        .condition("b.door_open", |b: &Bot| b.door_open)
        .action("b.walk()", |b: &mut Bot| b.walk());
    let mut tree = bt::dynamic::DynTree::load(text, &registry).unwrap();
    let table = tree.table();
    let infos = bt::dynamic::NodeMeta::infos(&table);
    let mut groot = publisher(&infos, false);
    let mut c = Client::new(groot.port());
    let mut bot = Bot::new();
    bot.door_open = true;
    tree.tick_with(&mut bot, &mut groot);
    let reply = c.request(b'T', 1, &[]);
    assert_eq!(reply[1], bt::btlog::xml(&infos).into_bytes());
    let reply = c.request(b'S', 2, &[]);
    assert_eq!(reply[1], status_bytes(&[(1, 1), (2, 2), (3, 1)]));
}
