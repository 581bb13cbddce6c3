//! A rover patrolling and recharging, served to Groot2 while it runs:
//! `cargo run -p bt-compiled-groot2 --example monitor -- --port 1667
//! [--seconds N] [--address 0.0.0.0]`, then in Groot2, Monitor, connect to
//! the machine (localhost) with server port 1667 and publisher port 1668.

use bt::{Status, bt};
use bt_groot2::Publisher;
use std::time::{Duration, Instant};

/// The rover's world, which Groot2 shows as the tree's blackboard.
#[derive(serde::Serialize)]
struct Rover {
    battery: f64,
    charging: bool,
    /// How far the current leg has got, in ticks.
    progress: u32,
    legs: u32,
    scans: u32,
    reports: u32,
}

impl Rover {
    /// A leg takes 40 ticks and some battery each.
    fn drive(&mut self) -> Status {
        self.battery -= 0.6;
        self.progress += 1;
        if self.progress < 40 {
            return Status::Running;
        }
        self.progress = 0;
        self.legs += 1;
        Status::Success
    }

    /// Stopping mid-leg, when the battery calls.
    fn brake(&mut self) {
        self.progress = 0;
    }

    /// A scan takes 15 ticks; every fifth finds nothing worth reporting.
    fn scan(&mut self) -> Status {
        self.progress += 1;
        if self.progress < 15 {
            return Status::Running;
        }
        self.progress = 0;
        self.scans += 1;
        if self.scans.is_multiple_of(5) {
            Status::Failure
        } else {
            Status::Success
        }
    }

    fn upload(&mut self) -> Status {
        self.progress += 1;
        if self.progress < 10 {
            return Status::Running;
        }
        self.progress = 0;
        self.reports += 1;
        Status::Success
    }

    /// Charging goes on until the battery is full.
    fn charge(&mut self) -> Status {
        self.battery = (self.battery + 2.0).min(100.0);
        self.charging = self.battery < 100.0;
        if self.charging {
            Status::Running
        } else {
            Status::Success
        }
    }
}

bt! {
    /// Recharge when the battery runs low, interrupting the patrol;
    /// patrol otherwise: drive a leg, scan, report what was found.
    tree Patrol(r: Rover) {
        reactive_fallback {
            "recharge": reactive_sequence {
                "battery low": condition(r.battery < 25.0 || r.charging)
                "charge": action(r.charge())
            }
            "patrol": sequence {
                #[on_halted(r.brake())]
                "drive": action(r.drive())
                "scan": action(r.scan())
                subtree(Report)
            }
        }
    }

    tree Report(r: Rover) {
        sequence {
            "upload": action(r.upload())
        }
    }
}

fn main() {
    let mut port = bt_groot2::DEFAULT_PORT;
    let mut seconds: Option<f64> = None;
    let mut address = "0.0.0.0".to_string();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let value = args.next();
        match (arg.as_str(), value) {
            ("--port", Some(v)) => port = v.parse().unwrap_or_else(|_| usage(&arg)),
            ("--seconds", Some(v)) => seconds = Some(v.parse().unwrap_or_else(|_| usage(&arg))),
            ("--address", Some(v)) => address = v,
            _ => usage(&arg),
        }
    }

    let mut groot = match Publisher::builder(Patrol::NODES)
        .port(port)
        .address(&address)
        .blackboard(true)
        .start()
    {
        Ok(p) => p,
        Err(e) => {
            eprintln!("cannot serve Groot2 on ports {port} and {}: {e}", port + 1);
            std::process::exit(2);
        }
    };
    println!(
        "Serving Groot2 on {address}, server port {port}, publisher port {}.",
        port + 1
    );
    println!("In Groot2: Monitor, connect to localhost with those ports.");
    match seconds {
        Some(s) => println!("Ticking at 50 Hz for {s} s."),
        None => println!("Ticking at 50 Hz until stopped (Ctrl-C)."),
    }

    let mut rover = Rover {
        battery: 60.0,
        charging: false,
        progress: 0,
        legs: 0,
        scans: 0,
        reports: 0,
    };
    let mut tree = Patrol::new();
    let start = Instant::now();
    let period = Duration::from_millis(20);
    let mut next = start;
    while seconds.is_none_or(|s| start.elapsed().as_secs_f64() < s) {
        tree.tick_with(&mut rover, &mut groot);
        groot.publish_blackboard(&rover);
        next += period;
        std::thread::sleep(next.saturating_duration_since(Instant::now()));
    }
    tree.halt_with(&mut rover, &mut groot);
    println!(
        "{} legs, {} scans, {} reports; battery {:.0}%.",
        rover.legs, rover.scans, rover.reports, rover.battery
    );
}

fn usage(arg: &str) -> ! {
    eprintln!("unexpected `{arg}`");
    eprintln!("usage: monitor [--port PORT] [--seconds N] [--address ADDR]");
    std::process::exit(2);
}
