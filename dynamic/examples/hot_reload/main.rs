//! A tree reloaded on every save: `cargo run -p bt-compiled-dynamic
//! --example hot_reload [-- FILE.bt] [--ticks N]` loads the file (by
//! default `examples/patrol.bt`), ticks it over a patrolling guard twice a
//! second, printing what the guard does, and reloads it whenever the file
//! is saved. A file that does not load is reported as `btc check` reports
//! it, and the old tree runs on. `--ticks N` stops after N ticks.

mod demo;

use notify::{EventKind, RecursiveMode, Watcher};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::mpsc;
use std::time::Duration;

fn main() -> ExitCode {
    let mut path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/patrol.bt"));
    let mut ticks = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--ticks" => match args.next().and_then(|n| n.parse().ok()) {
                Some(n) => ticks = Some(n),
                None => return usage("--ticks needs a number"),
            },
            "--help" | "-h" => return usage(""),
            _ if arg.starts_with('-') => return usage(&format!("unknown option `{arg}`")),
            _ => path = PathBuf::from(arg),
        }
    }
    let mut patrol = match demo::Patrol::load(&path) {
        Ok(patrol) => patrol,
        Err(e) => {
            eprint!("{e}");
            return ExitCode::from(1);
        }
    };

    // Editors save by writing the file or by renaming a new one over it,
    // so the folder is watched, and the events on the file are passed on.
    let (tx, changes) = mpsc::channel();
    let name = path.file_name().map(ToOwned::to_owned);
    let mut watcher =
        match notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
            if let Ok(event) = event
                && matches!(event.kind, EventKind::Create(_) | EventKind::Modify(_))
                && event.paths.iter().any(|p| p.file_name() == name.as_deref())
            {
                let _ = tx.send(());
            }
        }) {
            Ok(watcher) => watcher,
            Err(e) => {
                eprintln!("error: cannot watch files: {e}");
                return ExitCode::from(2);
            }
        };
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_owned(),
        _ => PathBuf::from("."),
    };
    if let Err(e) = watcher.watch(&folder, RecursiveMode::NonRecursive) {
        eprintln!("error: cannot watch {}: {e}", folder.display());
        return ExitCode::from(2);
    }

    println!(
        "ticking {} twice a second; edit and save it to reload",
        path.display()
    );
    let mut out = std::io::stdout();
    match patrol.run(Duration::from_millis(500), ticks, &changes, &mut out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn usage(problem: &str) -> ExitCode {
    if !problem.is_empty() {
        eprintln!("error: {problem}");
    }
    eprintln!("usage: hot_reload [FILE.bt] [--ticks N]");
    ExitCode::from(if problem.is_empty() { 0 } else { 2 })
}
