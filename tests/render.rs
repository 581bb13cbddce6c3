//! Renderings of the seed tree and of a tree with every node kind, as
//! text, Graphviz and Mermaid, with and without recorded statuses, and of
//! a file's two trees as one drawing.

#[path = "../examples/explorer.rs"]
#[allow(dead_code)]
mod explorer;

#[path = "../examples/every_node.rs"]
mod every_node;

use bt::{ManualClock, render};
use explorer::{Agent, ExplorerWithResources};

#[test]
fn seed_tree_as_text() {
    insta::assert_snapshot!(render::text(ExplorerWithResources::NODES).to_string());
}

#[test]
fn seed_tree_as_dot() {
    insta::assert_snapshot!(render::dot(ExplorerWithResources::NODES).to_string());
}

#[test]
fn seed_tree_as_mermaid() {
    insta::assert_snapshot!(render::mermaid(ExplorerWithResources::NODES).to_string());
}

/// The statuses of one tick: teammate nearby, low confidence.
#[test]
fn seed_tree_with_statuses() {
    let mut agent = Agent::new(0.5, true, true, false);
    let mut tree = ExplorerWithResources::new();
    let mut recorder = ExplorerWithResources::recorder();
    tree.tick_with(&mut agent, &mut recorder);
    insta::assert_snapshot!(
        render::text(ExplorerWithResources::NODES)
            .with_statuses(recorder.codes())
            .to_string()
    );
}

#[test]
fn every_node_as_text_dot_and_mermaid() {
    let nodes = every_node::Every::NODES;
    insta::assert_snapshot!("every_node_text", render::text(nodes).to_string());
    insta::assert_snapshot!("every_node_dot", render::dot(nodes).to_string());
    insta::assert_snapshot!("every_node_mermaid", render::mermaid(nodes).to_string());
}

#[test]
fn every_node_with_statuses_after_three_ticks() {
    let mut w = every_node::World {
        clock: ManualClock::new(),
        mode: every_node::Mode::Search,
        ok: true,
        steps: 0,
        spins: 0,
    };
    let mut tree = every_node::Every::new();
    let mut recorder = every_node::Every::recorder();
    for _ in 0..3 {
        w.clock.advance_ms(7);
        tree.tick_with(&mut w, &mut recorder);
    }
    let nodes = every_node::Every::NODES;
    insta::assert_snapshot!(
        "every_node_statuses_text",
        render::text(nodes)
            .with_statuses(recorder.codes())
            .to_string()
    );
    insta::assert_snapshot!(
        "every_node_statuses_mermaid",
        render::mermaid(nodes)
            .with_statuses(recorder.codes())
            .to_string()
    );
}

/// The file of `every_node`: `Every` and the `Leaf` it uses, each drawn
/// once, `subtree(Leaf)` pointing at `Leaf`.
#[test]
fn every_node_file_as_text_dot_and_mermaid() {
    let file: &[&[bt::NodeInfo]] = &[every_node::Every::NODES, every_node::Leaf::NODES];
    insta::assert_snapshot!("file_text", render::text_file(file).to_string());
    insta::assert_snapshot!("file_dot", render::dot_file(file).to_string());
    insta::assert_snapshot!("file_mermaid", render::mermaid_file(file).to_string());
}

/// Graphviz accepts the DOT renderings, of one tree and of a file, where it
/// is installed (`.ci/run` installs it from Debian's `graphviz` package).
#[test]
fn graphviz_accepts_the_dot_rendering() {
    let file: &[&[bt::NodeInfo]] = &[every_node::Every::NODES, every_node::Leaf::NODES];
    for text in [
        render::dot(every_node::Every::NODES).to_string(),
        render::dot_file(file).to_string(),
    ] {
        if !graphviz_accepts(&text) {
            return;
        }
    }
}

/// Whether `dot -Tsvg` draws `text` (panicking if it refuses); false when
/// Graphviz is not installed.
fn graphviz_accepts(text: &str) -> bool {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let Ok(mut dot) = Command::new("dot")
        .arg("-Tsvg")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
    else {
        eprintln!("skipped: Graphviz `dot` is not installed");
        return false;
    };
    dot.stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    let out = dot.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "dot rejected:\n{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("<svg"));
    true
}
