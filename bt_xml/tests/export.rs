//! Export of DSL written by hand, not by import: the closest BT.CPP node for
//! Rust's own constructs, or an error at the node.

use bt_xml::{XmlError, export};

fn xml(text: &str) -> String {
    let parsed = bt_grammar::parse(text);
    assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
    export(&parsed.file, text).unwrap_or_else(|e| panic!("{e:#?}"))
}

fn errors(text: &str) -> Vec<XmlError> {
    let parsed = bt_grammar::parse(text);
    export(&parsed.file, text).expect_err("expected errors")
}

/// The seed's tree, as the README writes it.
const EXPLORER: &str = r#"
/// The seed's exploration agent.
pub tree Explorer(agent: Agent) {
    fallback {
        "unknown area": sequence {
            condition(agent.unknown_area_detected)
            fallback {
                sequence {
                    condition(agent.teammate_nearby)
                    condition(agent.model_confidence > 0.7)
                    action(agent.explore(Mode::CollaborativeDetailed))
                }
                action(agent.explore(Mode::Solo))
            }
        }
        #[on_halted(agent.stop())]
        action(agent.patrol())
    }
}
"#;

#[test]
fn a_hook_that_calls_rust_has_no_script_equivalent() {
    let e = errors(EXPLORER);
    assert_eq!(e.len(), 1, "{e:#?}");
    assert_eq!((e[0].line, e[0].column), (16, 9));
    assert!(
        e[0].message
            .contains("`#[on_halted(agent.stop())]` has no BT.CPP equivalent"),
        "{}",
        e[0]
    );
}

#[test]
fn the_seed_tree_exports_with_its_rust_in_comments() {
    let text = EXPLORER.replace("#[on_halted(agent.stop())]", "");
    let out = xml(&text);
    for expected in [
        r#"<root BTCPP_format="4" main_tree_to_execute="Explorer">"#,
        "<!-- The seed's exploration agent. -->",
        r#"<Sequence name="unknown area">"#,
        // Scripts say all the Rust says: no name, no comment.
        "<Sequence>\n            <ScriptCondition code=\"teammate_nearby\"/>",
        r#"<ScriptCondition code="model_confidence &gt; 0.7"/>"#,
        // A Rust argument is kept as text, and the Rust in a comment.
        "<!-- agent.explore(Mode::Solo) -->\n          <Explore arg0=\"Mode::Solo\"/>",
        "<Action ID=\"Explore\">\n      <input_port name=\"arg0\"/>\n    </Action>",
        "      <Patrol/>\n",
    ] {
        assert!(out.contains(expected), "no {expected}\n{out}");
    }
    // An unlabelled node gets no `name`.
    assert!(!out.contains("name=\"agent."), "{out}");
    // Groot2 and BT.CPP read XML: it parses.
    roxmltree::Document::parse(&out).unwrap();
}

#[test]
fn other_leaves_get_ids_from_their_names() {
    let out = xml(
        "tree A(ctx: C) { sequence { condition(ctx.battery() < 0.2) condition(ctx.battery() > 0.9) \
         task(robot::Charge::new(3)) action(ctx.log(ctx.x + 1)) condition(ctx.sequence()) } }",
    );
    for expected in [
        "<!-- ctx.battery() < 0.2 -->\n      <Battery/>",
        "<!-- ctx.battery() > 0.9 -->\n      <Battery2/>",
        "<!-- robot::Charge::new(3) -->\n      <Charge/>",
        "<!-- ctx.log(ctx.x + 1) -->\n      <Log arg0=\"ctx.x + 1\"/>",
        // A builtin's name is not taken; a call with keys and literals says it all.
        "      <Sequence2/>\n",
        r#"<Condition ID="Battery"/>"#,
        r#"<Action ID="Charge"/>"#,
    ] {
        assert!(out.contains(expected), "no {expected}\n{out}");
    }
}

#[test]
fn labels_and_text_are_escaped() {
    let out = xml(r#"tree A(ctx: C) { "a \"quoted\" <label> & more": always_success }"#);
    let doc = roxmltree::Document::parse(&out).unwrap();
    let node = doc
        .descendants()
        .find(|n| n.has_tag_name("AlwaysSuccess"))
        .unwrap();
    assert_eq!(node.attribute("name"), Some(r#"a "quoted" <label> & more"#));
}

#[test]
fn rust_only_constructs_are_errors_at_the_node() {
    let cases = [
        (
            "tree A(ctx: C) {\n  switch(ctx.mode) { 1 => always_success 2 => always_failure }\n}",
            (2, 3),
            "end the switch with a `_ => ..` arm",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.mode) { Mode::A => always_success _ => always_failure }\n}",
            (2, 22),
            "pattern `Mode::A`",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.mode()) { 1 => always_success _ => always_failure }\n}",
            (2, 10),
            "switch on `ctx.key`",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.m) { 1 => always_success _ => always_failure }\n}",
            (2, 3),
            "this switch has 1 cases",
        ),
        (
            "tree A(ctx: C) {\n  subtree(Elsewhere)\n}",
            (2, 3),
            "names a tree outside this file",
        ),
        (
            "tree A(ctx: C) {\n  subtree(B, ctx.part)\n}\ntree B(p: P) { always_success }",
            (2, 3),
            "runs on a part of the context",
        ),
        (
            "tree A(ctx: C) {\n  #[skip_if(ctx.a = 1)]\n  always_success\n}",
            (2, 3),
            "a guard must be one condition",
        ),
        (
            "tree A(ctx: C) {\n  sequence { action(ctx.go(1)) action(ctx.go(1, 2)) }\n}",
            (2, 39),
            "called with 2 arguments here and 1 elsewhere",
        ),
        (
            "tree A(ctx: C) {\n  action(ctx.go(/* not a port name */ 1))\n}",
            (2, 10),
            "should name a port",
        ),
    ];
    for (text, at, message) in cases {
        let e = errors(text);
        assert_eq!(e.len(), 1, "{text}\n{e:#?}");
        assert!(e[0].message.contains(message), "{text}\n{}", e[0]);
        assert_eq!((e[0].line, e[0].column), at, "{text}\n{}", e[0]);
    }
}

#[test]
fn a_file_with_errors_or_no_tree_is_refused() {
    let e = errors("tree Broken(ctx: C) { inverter { } }");
    assert!(e[0].message.contains("tree `Broken` has errors"), "{e:#?}");
    assert_eq!(errors("")[0].message, "there is no tree to export");
}
