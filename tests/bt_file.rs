//! `bt_file!` compiles a `.bt` file exactly as `bt!` compiles its tokens.

use bt::{Status, bt_file};

/// The patrol tree's context.
#[derive(Default)]
pub struct Guard {
    /// Whether the guard heard something.
    pub heard_noise: bool,
    /// What the guard did, in order.
    pub log: Vec<&'static str>,
}

impl Guard {
    fn investigate(&mut self) {
        self.log.push("investigate");
    }
    fn walk(&mut self) -> Status {
        self.log.push("walk");
        Status::Running
    }
    fn stop(&mut self) {
        self.log.push("stop");
    }
}

bt_file!("tests/trees/patrol.bt");

#[test]
fn a_bt_file_compiles_and_ticks() {
    let mut guard = Guard::default();
    let mut tree = Patrol::new();
    assert_eq!(tree.tick(&mut guard), Status::Running);
    guard.heard_noise = true;
    // RFB-1: the earlier child succeeds and preempts the patrol.
    assert_eq!(tree.tick(&mut guard), Status::Success);
    assert_eq!(guard.log, ["walk", "investigate", "stop"]);
}

#[test]
fn a_bt_file_keeps_labels_and_lines() {
    let labels: Vec<&str> = Patrol::NODES.iter().map(|n| n.label).collect();
    assert_eq!(
        labels,
        [
            "reactive_fallback",
            "investigate",
            "guard.heard_noise",
            "guard.investigate()",
            "patrol"
        ]
    );
    // Lines are the file's own.
    let lines: Vec<u32> = Patrol::NODES.iter().map(|n| n.line).collect();
    assert_eq!(lines, [5, 6, 7, 8, 11]);
}
