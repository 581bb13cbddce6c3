//! Watching a tree run: `cargo run --example trace` ticks a courier robot
//! whose delivery takes several ticks, prints the tree with each node's
//! status after every tick, then the transition log, as BehaviorTree.CPP's
//! console logger writes it. With `-- --btlog FILE.btlog` it also writes the
//! run in BehaviorTree.CPP's replay format, which Groot2 opens.

use bt::btlog::BtLog;
use bt::{Both, Status, TransitionLogger, bt, render};
use std::time::Duration;

/// The courier's world: a battery, and how far the current leg has got.
struct Courier {
    battery: u32,
    charging: bool,
    progress: u32,
    delivered: u32,
}

impl Courier {
    /// Driving takes three ticks and a little battery each.
    fn drive(&mut self) -> Status {
        self.battery = self.battery.saturating_sub(15);
        self.progress += 1;
        if self.progress >= 3 {
            self.progress = 0;
            Status::Success
        } else {
            Status::Running
        }
    }

    fn drop_parcel(&mut self) {
        self.delivered += 1;
    }

    fn brake(&mut self) {
        self.progress = 0;
    }

    /// Charging goes on until the battery is full.
    fn charge(&mut self) -> Status {
        self.battery = (self.battery + 40).min(100);
        self.charging = self.battery < 100;
        if self.charging {
            Status::Running
        } else {
            Status::Success
        }
    }
}

bt! {
    /// Recharge when the battery runs low, interrupting a delivery;
    /// deliver otherwise.
    tree Delivery(c: Courier) {
        reactive_fallback {
            "recharge": reactive_sequence {
                condition(c.battery <= 30 || c.charging)
                action(c.charge())
            }
            "deliver": sequence {
                #[on_halted(c.brake())]
                "drive": action(c.drive())
                "drop parcel": action(c.drop_parcel())
            }
        }
    }
}

fn main() {
    let mut courier = Courier {
        battery: 80,
        charging: false,
        progress: 0,
        delivered: 0,
    };
    let mut tree = Delivery::new();
    let logger =
        TransitionLogger::<String, { Delivery::NODE_COUNT }>::new(Delivery::NODES, String::new());
    let mut observers = Both(Delivery::recorder(), logger);
    let path = std::env::args().skip_while(|a| a != "--btlog").nth(1);
    let file = path
        .as_ref()
        .map(|p| std::fs::File::create(p).expect("create the .btlog file"));
    let mut replay = file.map(|f| {
        BtLog::new(Delivery::NODES, std::io::BufWriter::new(f)).expect("write the header")
    });

    for tick in 1..=7 {
        let now = Duration::from_millis(100 * tick);
        observers.1.set_time(now);
        let status = match &mut replay {
            Some(log) => {
                log.set_time(now);
                tree.tick_with(&mut courier, &mut Both(&mut observers, log))
            }
            None => tree.tick_with(&mut courier, &mut observers),
        };
        println!(
            "tick {tick}: {status}, battery {}%, delivered {}",
            courier.battery, courier.delivered
        );
        print!(
            "{}",
            render::text(Delivery::NODES).with_statuses(observers.0.codes())
        );
        println!();
    }
    tree.halt_with(&mut courier, &mut observers);
    if let (Some(log), Some(path)) = (replay, &path) {
        log.finish().expect("write the .btlog file");
        println!("Replay for Groot2 written to {path}\n");
    }

    println!("Transitions:");
    print!("{}", observers.1.output());
}
