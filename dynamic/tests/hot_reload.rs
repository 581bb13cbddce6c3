//! The hot-reload example's loop: a saved file is reloaded between ticks,
//! halting the old tree's running actions, and a broken one is reported
//! while the old tree runs on. The test says when the file changed, as the
//! example's file watcher does.

#[path = "../examples/hot_reload/demo.rs"]
mod demo;

use std::path::PathBuf;
use std::sync::mpsc;
use std::time::Duration;

const PATROL: &str = include_str!("../examples/patrol.bt");

/// A file of this test's own, so that parallel runs do not share it.
fn scratch(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("bt-hot-reload-{}-{name}.bt", std::process::id()))
}

#[test]
fn a_saved_file_reloads_and_a_broken_one_leaves_the_old_tree_running() {
    let path = scratch("patrol");
    std::fs::write(&path, PATROL).unwrap();
    let mut patrol = demo::Patrol::load(&path).unwrap();
    let (changed, changes) = mpsc::channel();
    let mut out = Vec::new();
    patrol
        .run(Duration::ZERO, Some(1), &changes, &mut out)
        .unwrap();

    // The guard waves instead of looking around; its walk was running.
    let waving = PATROL.replace("g.look_around()", "g.wave()");
    std::fs::write(&path, &waving).unwrap();
    changed.send(()).unwrap();
    changed.send(()).unwrap();
    patrol
        .run(Duration::ZERO, Some(3), &changes, &mut out)
        .unwrap();

    // A leaf the registry lacks: the waving tree goes on.
    std::fs::write(&path, waving.replace("g.wave()", "g.fly()")).unwrap();
    changed.send(()).unwrap();
    patrol
        .run(Duration::ZERO, Some(5), &changes, &mut out)
        .unwrap();
    std::fs::remove_file(&path).unwrap();

    let shown = path.display();
    let expected = format!(
        "tick   1: Running: walking to waypoint 1
reloaded {shown} (halted: stopped)
tick   2: Running: walking to waypoint 1
tick   3: Success: reached waypoint 1, waving
{shown} did not load; the old tree runs on:
error: the registry has no action `g.fly()`; register it with `Registry::action`
  --> {shown}:14:20
   |
14 |             action(g.fly())
   |                    ^^^^^^^
tick   4: Running: walking to waypoint 2
tick   5: Success: reached waypoint 2, waving
"
    );
    assert_eq!(String::from_utf8(out).unwrap(), expected);
    assert_eq!(patrol.guard.waypoint, 2);
}

#[test]
fn a_file_that_does_not_load_is_shown_as_btc_check_shows_it() {
    let path = scratch("broken");
    std::fs::write(&path, "tree Patrol(g: Guard) {\n    sequense { }\n}\n").unwrap();
    let e = demo::Patrol::load(&path).err().unwrap();
    std::fs::remove_file(&path).unwrap();
    assert!(e.starts_with("error: unknown node `sequense`"), "{e}");
    assert!(e.contains(&format!("--> {}:2:5", path.display())), "{e}");
}
