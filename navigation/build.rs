//! Imports the ROS 2 navigation stack's published trees, where a copy of
//! them is at hand, so that `tests/nav2_trees.rs` compiles and runs them.
//!
//! The trees are not part of this repository. The build looks for them in
//! `$BT_NAV2_TREES`, else in `../../shared/nav2` (beside the repository):
//! a folder with nav2's node models (`nav2_tree_nodes.xml`) and any of its
//! tree files. Each tree is imported with the models (`btc import
//! --models`), its `.bt` checked and expanded, and written to `OUT_DIR`
//! with stub leaves that report to the test's script; `cfg(nav2_tree_STEM)`
//! says which are there. Without the folder nothing is written, and the
//! tests say they were skipped.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo::rerun-if-env-changed=BT_NAV2_TREES");
    println!("cargo::rustc-check-cfg=cfg(nav2_trees)");
    let dir = std::env::var_os("BT_NAV2_TREES")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("../../shared/nav2"));
    println!("cargo::rerun-if-changed={}", dir.display());
    let models_path = dir.join("nav2_tree_nodes.xml");
    let mut trees: Vec<PathBuf> = match std::fs::read_dir(&dir) {
        Ok(entries) => entries
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "xml") && *p != models_path)
            .collect(),
        Err(_) => Vec::new(),
    };
    trees.sort();
    // Every tree file's cfg is declared, found or not, for the known three.
    let mut stems: Vec<String> = [
        "follow_point",
        "navigate_to_pose_w_replanning_and_recovery",
        "navigate_w_replanning_time",
    ]
    .map(String::from)
    .to_vec();
    stems.extend(trees.iter().map(|p| stem(p)));
    stems.sort();
    stems.dedup();
    for s in &stems {
        println!("cargo::rustc-check-cfg=cfg(nav2_tree_{s})");
    }
    if trees.is_empty() || !models_path.exists() {
        return;
    }
    let models_text = std::fs::read_to_string(&models_path).expect("read nav2's models");
    let models = btc::models(&models_text, &models_path.display().to_string())
        .unwrap_or_else(|e| panic!("{e}"));
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("nav2");
    std::fs::create_dir_all(&out).expect("create OUT_DIR/nav2");
    for path in &trees {
        println!("cargo::rerun-if-changed={}", path.display());
        let name = stem(path);
        let imported = btc::import_file(path, &models).unwrap_or_else(|e| panic!("{e}"));
        let shown = format!("{name}.bt");
        btc::check(&imported.bt, &shown).unwrap_or_else(|e| panic!("{e}\n{}", imported.bt));
        // The stubs return `Status` whatever the real node does, so a
        // reactive sequence of instant nodes looks as if several could run.
        let stubbed: String = imported
            .bt
            .lines()
            .map(|l| {
                let header = l.starts_with("tree ") || l.starts_with("pub tree ");
                let allow = if header {
                    "#[allow(reactive_running)]\n"
                } else {
                    ""
                };
                format!("{allow}{l}\n")
            })
            .collect();
        let trees_rust = btc::expand(&stubbed, &shown).unwrap_or_else(|e| panic!("{e}"));
        let rust = format!(
            "{}\n{}\n{}",
            with_default(&imported.rust),
            stubs(&imported.rust),
            trees_rust
        );
        std::fs::write(out.join(format!("{name}.rs")), rust).expect("write the tree");
        std::fs::write(out.join(format!("{name}.bt")), &imported.bt).expect("write the .bt");
        println!("cargo::rustc-cfg=nav2_tree_{name}");
    }
    println!("cargo::rustc-cfg=nav2_trees");
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("tree")
        .replace(['-', '.'], "_")
}

/// The blackboard with `Default`: the messages the test defines have it.
fn with_default(rust: &str) -> String {
    rust.replace(
        "pub struct Blackboard {",
        "#[derive(Default)]\npub struct Blackboard {",
    )
}

/// An `impl Leaves for Blackboard` whose every method asks the test's
/// script (`stub::action(ID)`, `stub::condition(ID)`) what to return, the
/// ID read from the method's doc comment (`/// Action `ComputePathToPose`.`).
fn stubs(rust: &str) -> String {
    let mut out = String::from("impl Leaves for Blackboard {\n");
    let mut id: Option<(bool, String)> = None;
    for line in rust.lines() {
        let t = line.trim();
        for (kind, condition) in [("/// Action `", false), ("/// Condition `", true)] {
            if let Some(rest) = t.strip_prefix(kind) {
                id = rest.split('`').next().map(|i| (condition, i.to_owned()));
            }
        }
        let Some(sig) = t.strip_prefix("fn ") else {
            continue;
        };
        let Some((condition, leaf)) = id.take() else {
            continue;
        };
        let sig = sig.trim_end_matches(';');
        let call = if condition {
            format!("crate::stub::condition(\"{leaf}\")")
        } else {
            format!("crate::stub::action(\"{leaf}\")")
        };
        let _ = writeln!(
            out,
            "    #[allow(unused_variables)]\n    fn {sig} {{ {call} }}"
        );
    }
    out.push_str("}\n");
    out
}
