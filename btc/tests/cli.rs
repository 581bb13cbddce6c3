//! The `btc` command as a script uses it: exit codes, standard error, output.

use std::path::PathBuf;
use std::process::{Command, Output};

fn btc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_btc"))
        .args(args)
        .output()
        .expect("btc runs")
}

/// A file in a fresh directory, removed when the test ends.
struct Temp(PathBuf);

impl Temp {
    fn new(name: &str, text: &str) -> Temp {
        let dir = std::env::temp_dir().join(format!("btc-cli-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        Temp(path)
    }
    fn path(&self) -> &str {
        self.0.to_str().unwrap()
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(self.0.parent().unwrap());
    }
}

const GOOD: &str = "/// Investigate noises.\ntree Guard(g: G) {\n    fallback {\n        sequence {\n            condition(g.heard)\n            action(g.look())\n        }\n        subtree(Walk)\n    }\n}\n\ntree Walk(g: G) {\n    action(g.walk())\n}\n";

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn check_passes_a_good_file_and_reports_a_bad_one_as_rustc_does() {
    let good = Temp::new("good.bt", GOOD);
    let o = btc(&["check", good.path()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let bad = Temp::new(
        "bad.bt",
        "tree T(g: G) {\n    sequence {\n        conditon(g.ok)\n    }\n}\n",
    );
    let o = btc(&["check", bad.path()]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.starts_with("error: unknown node `conditon`; did you mean `condition`?"),
        "{err}"
    );
    assert!(err.contains("bad.bt:3:9\n"), "{err}");
    assert!(err.contains("3 |         conditon(g.ok)\n"), "{err}");
    assert!(err.contains("  |         ^^^^^^^^"), "{err}");
}

#[test]
fn missing_files_and_bad_arguments_exit_2() {
    assert_eq!(btc(&["check", "/no/such/file.bt"]).status.code(), Some(2));
    assert_eq!(
        btc(&["render", "x.bt", "--format", "png"]).status.code(),
        Some(2)
    );
    assert_eq!(btc(&["frobnicate"]).status.code(), Some(2));
}

#[test]
fn fmt_check_and_rewrite() {
    let good = Temp::new("canonical.bt", GOOD);
    assert_eq!(btc(&["fmt", "--check", good.path()]).status.code(), Some(0));
    let messy = Temp::new("messy.bt", "tree Walk(g:G){action( g.walk() )}");
    let o = btc(&["fmt", "--check", messy.path()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is not in the canonical layout"));
    assert_eq!(btc(&["fmt", messy.path()]).status.code(), Some(0));
    assert_eq!(
        std::fs::read_to_string(&messy.0).unwrap(),
        "tree Walk(g: G) {\n    action(g.walk())\n}\n"
    );
    assert_eq!(
        btc(&["fmt", "--check", messy.path()]).status.code(),
        Some(0)
    );
}

#[test]
fn fmt_keeps_an_end_of_line_comment_once() {
    let text = "pub tree T(c: Ctx) {\n    sequence {\n        action(c.a()) // first\n        action(c.b())\n    }\n}\n";
    let file = Temp::new("commented.bt", text);
    let o = btc(&["fmt", "--check", file.path()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(btc(&["fmt", file.path()]).status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(&file.0).unwrap(), text);
}

#[test]
fn render_in_each_format() {
    let good = Temp::new("render.bt", GOOD);
    let text = stdout(&btc(&["render", good.path(), "--tree", "Guard"]));
    assert_eq!(
        text,
        "fallback\n├─ sequence\n│  ├─ g.heard\n│  └─ g.look()\n└─ Walk\n   └─ g.walk()\n"
    );
    let dot = stdout(&btc(&[
        "render",
        good.path(),
        "--format",
        "dot",
        "--tree",
        "Guard",
    ]));
    assert!(
        dot.starts_with("digraph \"Guard\" {") && dot.contains("n4 -> n5;"),
        "{dot}"
    );
    let mermaid = stdout(&btc(&[
        "render",
        good.path(),
        "--format",
        "mermaid",
        "--tree",
        "Guard",
    ]));
    assert!(
        mermaid.starts_with("flowchart TD") && mermaid.contains("n4 --> n5"),
        "{mermaid}"
    );
    // A tree the file does not have is a command-line mistake.
    let o = btc(&["render", good.path(), "--tree", "Gaurd"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("has no tree named `Gaurd`; did you mean `Guard`?"),
        "{}",
        stderr(&o)
    );
}

/// Two trees, one using the other in a `switch` arm.
const MOODS: &str = "tree Npc(n: N) {\n    switch(n.mood) {\n        Mood::Angry => subtree(Shout)\n        Mood::Calm | Mood::Sad if n.awake => sequence {\n            action(n.nod())\n            action(n.smile())\n        }\n        _ => always_success\n    }\n}\n\ntree Shout(n: N) {\n    action(n.shout())\n}\n";

#[test]
fn render_draws_a_file_as_one_diagram_with_each_tree_once() {
    let file = Temp::new("moods.bt", MOODS);
    let o = btc(&["render", file.path(), "--format", "mermaid"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let mermaid = stdout(&o);
    assert_eq!(mermaid.matches("flowchart TD").count(), 1, "{mermaid}");
    assert!(mermaid.starts_with("flowchart TD\n"), "{mermaid}");
    assert!(mermaid.contains("  subgraph t0 [\"Npc\"]\n"), "{mermaid}");
    assert!(mermaid.contains("  subgraph t1 [\"Shout\"]\n"), "{mermaid}");
    // Every node is declared once, under an id no other node has.
    let ids: Vec<&str> = mermaid
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with('t') && !l.contains("--") && !l.contains(".->"))
        .map(|l| l.split(['[', '(', '{']).next().unwrap())
        .collect();
    let unique: std::collections::HashSet<&str> = ids.iter().copied().collect();
    assert_eq!(ids.len(), unique.len(), "{mermaid}");
    // `Shout` is drawn once, in its own subgraph; `Npc` points at it.
    assert_eq!(mermaid.matches("n.shout()").count(), 1, "{mermaid}");
    assert!(mermaid.contains("    t1n0(\"n.shout()\")\n"), "{mermaid}");
    assert!(mermaid.contains("  t0n1 -.-> t1n0\n"), "{mermaid}");
    // Each arm's edge carries its pattern; `|` is an entity there.
    assert!(
        mermaid.contains("    t0n0 -->|\"Mood::Angry\"| t0n1\n"),
        "{mermaid}"
    );
    assert!(
        mermaid.contains("    t0n0 -->|\"Mood::Calm #124; Mood::Sad if n.awake\"| t0n2\n"),
        "{mermaid}"
    );
    assert!(mermaid.contains("    t0n0 -->|\"_\"| t0n5\n"), "{mermaid}");

    // The text rendering names the subtree instead of repeating it, and
    // shows each arm's pattern before its node.
    let text = stdout(&btc(&["render", file.path()]));
    assert_eq!(
        text,
        "Npc:\nswitch(n.mood)\n├─ Mood::Angry => subtree(Shout)\n├─ Mood::Calm | Mood::Sad if n.awake => sequence\n│  ├─ n.nod()\n│  └─ n.smile()\n└─ _ => always_success\n\nShout:\nn.shout()\n"
    );
    // One tree alone has its subtrees inside it.
    let text = stdout(&btc(&["render", file.path(), "--tree", "Npc"]));
    assert!(
        text.starts_with("switch(n.mood)\n├─ Mood::Angry => Shout\n│  └─ n.shout()\n"),
        "{text}"
    );
    let dot = stdout(&btc(&["render", file.path(), "--format", "dot"]));
    assert_eq!(dot.matches("digraph").count(), 1, "{dot}");
    assert!(
        dot.contains("subgraph cluster_1 {") && dot.contains("  t0n1 -> t1n0 [style=dashed];"),
        "{dot}"
    );
    assert!(
        dot.contains("t0n0 -> t0n1 [label=\"Mood::Angry\"];"),
        "{dot}"
    );
}

#[test]
fn expand_prints_formatted_rust() {
    let good = Temp::new("expand.bt", GOOD);
    let o = btc(&["expand", good.path()]);
    assert_eq!(o.status.code(), Some(0));
    let rust = stdout(&o);
    assert!(
        rust.contains("/// Investigate noises.\nstruct Guard {"),
        "{rust}"
    );
    assert!(syn::parse_file(&rust).is_ok());
}

#[test]
fn import_and_export_bt_cpp_xml() {
    let xml = Temp::new(
        "tree.xml",
        r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <CheckBattery/>
      <Action ID="OpenGripper"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="CheckBattery"/>
    <Action ID="OpenGripper"/>
  </TreeNodesModel>
</root>"#,
    );
    let dir = xml.0.parent().unwrap().to_path_buf();
    let (bt, rust) = (dir.join("tree.bt"), dir.join("leaves.rs"));
    let o = btc(&[
        "import",
        xml.path(),
        "--bt",
        bt.to_str().unwrap(),
        "--rust",
        rust.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&bt).unwrap();
    assert!(text.contains("condition(ctx.check_battery())"), "{text}");
    assert!(
        std::fs::read_to_string(&rust)
            .unwrap()
            .contains("fn open_gripper(&mut self)")
    );
    // The imported file is valid DSL, and exports back to XML.
    assert_eq!(btc(&["check", bt.to_str().unwrap()]).status.code(), Some(0));
    let o = btc(&["export", bt.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let back = stdout(&o);
    assert!(
        back.contains("<BehaviorTree ID=\"Main\">") && back.contains("<CheckBattery"),
        "{back}"
    );
    // Without `--bt`, standard output is the `.bt` text alone: redirected
    // to a file, it checks.
    let o = btc(&["import", xml.path()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let redirected = dir.join("redirected.bt");
    std::fs::write(&redirected, stdout(&o)).unwrap();
    let checked = btc(&["check", redirected.to_str().unwrap()]);
    assert_eq!(
        checked.status.code(),
        Some(0),
        "{}\n{}",
        stdout(&o),
        stderr(&checked)
    );
    assert_eq!(stdout(&o), text, "the same text as `--bt` writes");
    assert!(stderr(&o).contains("--rust"), "{}", stderr(&o));
    // `--models FILE` types leaves from another document's models.
    let models = Temp::new(
        "models.xml",
        r#"<root BTCPP_format="4"><TreeNodesModel><Action ID="Wait"><input_port name="secs" type="double"/></Action></TreeNodesModel></root>"#,
    );
    let uses = Temp::new(
        "uses.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="W"><Wait secs="0.5"/></BehaviorTree></root>"#,
    );
    let o = btc(&["import", uses.path(), "--models", models.path()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("/* secs: double */ 0.5"),
        "{}",
        stdout(&o)
    );
    // Malformed XML is an error with a line and column, exit 1.
    let broken = Temp::new(
        "broken.xml",
        "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    <Sequence>\n</root>",
    );
    let o = btc(&["import", broken.path()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("broken.xml:"), "{}", stderr(&o));
}

#[test]
fn help_explains_each_command() {
    let help = stdout(&btc(&["--help"]));
    for command in ["check", "fmt", "render", "expand", "import", "export"] {
        assert!(help.contains(command), "{help}");
    }
    let fmt = stdout(&btc(&["fmt", "--help"]));
    assert!(fmt.contains("--check") && fmt.contains("exit 1"), "{fmt}");
}

#[test]
fn export_main_picks_the_tree_bt_cpp_runs() {
    let good = Temp::new("main.bt", GOOD);
    let o = btc(&["export", good.path(), "--main", "Walk"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains(r#"main_tree_to_execute="Walk""#),
        "{}",
        stdout(&o)
    );
    let o = btc(&["export", good.path()]);
    assert!(stdout(&o).contains(r#"main_tree_to_execute="Guard""#));
    // A tree the file does not have is a command-line mistake.
    let o = btc(&["export", good.path(), "--main", "Wlak"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("has no tree named `Wlak`; did you mean `Walk`?"),
        "{}",
        stderr(&o)
    );
    assert!(stdout(&o).is_empty());
}

#[test]
fn export_reports_every_refusal_in_one_run() {
    let file = Temp::new(
        "refused.bt",
        "tree Npc(npc: Npc) {
    sequence {
        switch(npc.mood) {
            Mood::Calm | Mood::Tired => always_success
            Mood::Angry => always_success
            _ => always_failure
        }
        #[skip_if(npc.tired())]
        action(npc.rest())
        subtree(Elsewhere)
    }
}
",
    );
    let o = btc(&["export", file.path()]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("error: ")).collect();
    assert_eq!(lines.len(), 3, "{err}");
    for (at, what) in [
        ("refused.bt:4:13: ", "give each alternative its own arm"),
        (
            "refused.bt:8:9: ",
            "`#[skip_if(npc.tired())]` has no BT.CPP equivalent",
        ),
        ("refused.bt:10:9: ", "names a tree outside this file"),
    ] {
        assert!(
            lines.iter().any(|l| l.contains(at) && l.contains(what)),
            "no {at}{what}\n{err}"
        );
    }
    assert!(stdout(&o).is_empty());
}
