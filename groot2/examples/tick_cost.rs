//! What a publisher costs the tick: `tick_cost MODE TICKS` ticks a small
//! patrol tree TICKS times inside `run_ticks`, with MODE `none` (`tick`),
//! `noop` (`tick_with` an observer that does nothing), `publisher` (a
//! publisher Groot2 is watching) or `recording` (one Groot2 records).
//! It prints the wall-clock time per tick; for instruction counts, run it
//! under callgrind counting inside `run_ticks` alone:
//!
//! ```text
//! cargo build --release -p bt-compiled-groot2 --example tick_cost
//! valgrind --tool=callgrind --toggle-collect='*run_ticks*' --callgrind-out-file=/dev/null \
//!     target/release/examples/tick_cost publisher 100000
//! ```

use bt::{Observer, Status, bt};
use bt_groot2::Publisher;
use bytes::Bytes;
use std::hint::black_box;
use std::time::Instant;
use zeromq::{ReqSocket, Socket, SocketRecv, SocketSend, ZmqMessage};

struct Rover {
    battery: u32,
    progress: u32,
}

impl Rover {
    fn drive(&mut self) -> Status {
        self.battery = self.battery.saturating_sub(1);
        self.progress += 1;
        if self.progress.is_multiple_of(8) {
            Status::Success
        } else {
            Status::Running
        }
    }

    fn scan(&mut self) -> bool {
        !self.progress.is_multiple_of(3)
    }

    fn charge(&mut self) -> Status {
        self.battery += 10;
        if self.battery >= 100 {
            Status::Success
        } else {
            Status::Running
        }
    }
}

bt! {
    tree Patrol(r: Rover) {
        reactive_fallback {
            reactive_sequence {
                condition(r.battery < 20)
                action(r.charge())
            }
            sequence {
                action(r.drive())
                action(r.scan())
            }
        }
    }
}

/// Observes nothing, through `tick_with`: the baseline of an observer.
struct Noop;
impl Observer for Noop {}

#[inline(never)]
fn run_ticks<O: Observer>(
    tree: &mut Patrol,
    rover: &mut Rover,
    obs: Option<&mut O>,
    n: u64,
) -> u64 {
    let mut successes = 0;
    match obs {
        Some(obs) => {
            for _ in 0..n {
                successes += u64::from(tree.tick_with(rover, obs) == Status::Success);
            }
        }
        None => {
            for _ in 0..n {
                successes += u64::from(tree.tick(rover) == Status::Success);
            }
        }
    }
    successes
}

/// Asks the publisher on `port` to start recording, as Groot2 does.
fn start_recording(port: u16) {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("runtime");
    rt.block_on(async {
        let mut req = ReqSocket::new();
        req.connect(&format!("tcp://127.0.0.1:{port}"))
            .await
            .expect("connect");
        let msg = ZmqMessage::try_from(vec![
            Bytes::from_static(&[2, b'r', 0, 0, 0, 0]),
            Bytes::from_static(b"start"),
        ])
        .expect("message");
        req.send(msg).await.expect("send");
        req.recv().await.expect("reply");
    });
}

/// A publisher on loopback ports found free a moment before.
fn free_publisher() -> Publisher {
    for _ in 0..20 {
        let Ok(port) = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map(|a| a.port())
        else {
            continue;
        };
        let started = Publisher::builder(Patrol::NODES)
            .address("127.0.0.1")
            .port(port)
            .start();
        if let Ok(p) = started {
            return p;
        }
    }
    panic!("no free pair of ports");
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "publisher".into());
    let n: u64 = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let mut tree = Patrol::new();
    let mut rover = Rover {
        battery: 50,
        progress: 0,
    };
    let start = Instant::now();
    let successes = match mode.as_str() {
        "none" => run_ticks::<Noop>(&mut tree, &mut rover, None, n),
        "noop" => run_ticks(&mut tree, &mut rover, Some(&mut Noop), n),
        "publisher" | "recording" => {
            let mut groot = free_publisher();
            if mode == "recording" {
                start_recording(groot.port());
                assert!(groot.recording());
            }
            let start = Instant::now();
            let s = run_ticks(&mut tree, &mut rover, Some(&mut groot), n);
            println!(
                "{mode}: {:.1} ns per tick",
                start.elapsed().as_nanos() as f64 / n as f64
            );
            black_box(s);
            return;
        }
        other => {
            eprintln!("unknown mode `{other}`: none, noop, publisher or recording");
            std::process::exit(2);
        }
    };
    black_box(successes);
    println!(
        "{mode}: {:.1} ns per tick",
        start.elapsed().as_nanos() as f64 / n as f64
    );
}
