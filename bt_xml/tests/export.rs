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
fn the_seed_tree_exports_with_its_rust_in_comments() {
    let out = xml(EXPLORER);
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
        // The Rust hook is a decorator around the node it hooks.
        "<!-- #[on_halted(agent.stop())] -->\n      <OnHaltedStop>\n        <Patrol/>\n      </OnHaltedStop>",
        "<Decorator ID=\"OnHaltedStop\"/>",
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
fn what_bt_cpp_cannot_express_is_an_error_at_the_node() {
    let cases = [
        (
            "tree A(ctx: C) {\n  switch(ctx.mode) { 1 => always_success 2 => always_failure }\n}",
            (2, 3),
            "end the switch with a `_ => ..` arm",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.mode) { Mode::A | Mode::B => always_success Mode::C => always_success _ => always_failure }\n}",
            (2, 22),
            "give each alternative its own arm",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.n) { n if n > 3 => always_success 1 => always_success _ => always_failure }\n}",
            (2, 19),
            "cannot have an `if` guard",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.mode) { other => always_success 1 => always_success _ => always_failure }\n}",
            (2, 22),
            "a lower-case name binds any value",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.m) { _ => always_success 1 => always_success 2 => always_failure }\n}",
            (2, 19),
            "`_` must be the last arm",
        ),
        (
            "tree A(ctx: C) {\n  switch(ctx.mode(3)) { 1 => always_success 2 => always_success _ => always_failure }\n}",
            (2, 10),
            "switch on a field of `ctx`",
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
            "tree A(ctx: C) {\n  subtree(B, ctx.items[0])\n}\ntree B(p: P) { always_success }",
            (2, 14),
            "the place must be a field of `ctx`",
        ),
        (
            "tree A(ctx: C) {\n  #[skip_if(ctx.a = 1)]\n  always_success\n}",
            (2, 3),
            "a guard must be one condition",
        ),
        (
            "tree A(ctx: C) {\n  #[skip_if(ctx.tired())]\n  always_success\n}",
            (2, 3),
            "`_skipIf` takes a script over blackboard keys",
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
fn every_refusal_of_a_file_is_reported_at_once() {
    // Each of these used to hide the ones after it: a hook's error behind
    // its node's, an arm's behind the one before, a node's behind its parent's.
    let text = "tree A(ctx: C) {
    #[skip_if(ctx.tired())]
    sequence {
        switch(ctx.mood) {
            Mood::Calm | Mood::Tired => always_success
            x => action(ctx.go(/* bad comment */ 1))
            _ => always_failure
        }
        subtree(Elsewhere)
        #[while_(ctx.busy())]
        action(ctx.rest())
    }
}
";
    let e = errors(text);
    let at: Vec<(u32, u32)> = e.iter().map(|e| (e.line, e.column)).collect();
    assert_eq!(
        at,
        [(2, 5), (5, 13), (6, 13), (6, 25), (9, 9), (10, 9)],
        "{e:#?}"
    );
}

#[test]
fn an_integer_switch_declares_its_key_an_integer() {
    let out = xml("tree Npc(npc: Npc) {
    switch(npc.mood_code) {
        1 => action(npc.shout())
        -2 => always_success
        _ => always_failure
    }
}");
    for expected in [
        r#"<Switch2 variable="{mood_code}" case_1="1" case_2="-2">"#,
        "<SubTree ID=\"Npc\">\n      <input_port name=\"mood_code\" type=\"int\" default=\"{mood_code}\"/>\n    </SubTree>",
    ] {
        assert!(out.contains(expected), "no {expected}\n{out}");
    }
}

#[test]
fn an_enum_switch_matches_the_variants_names() {
    let out = xml("tree Npc(npc: Npc) {
    sequence {
        switch(npc.mood) {
            Mood::Angry => action(npc.shout())
            crate::Mood::Calm => always_success
            _ => always_failure
        }
        switch(npc.body.state()) {
            Awake => always_success
            Asleep => always_success
            _ => always_failure
        }
        switch(npc.name.as_str()) {
            \"bob\" => always_success
            \"ann\" => always_success
            _ => always_failure
        }
    }
}");
    for expected in [
        r#"<Switch2 variable="{mood}" case_1="Angry" case_2="Calm">"#,
        // The key is the path from the binding.
        r#"<Switch2 variable="{body_state}" case_1="Awake" case_2="Asleep">"#,
        r#"<Switch2 variable="{name}" case_1="bob" case_2="ann">"#,
        // The enum's name types the key; bare variants and strings need no declaring.
        "<SubTree ID=\"Npc\">\n      <input_port name=\"mood\" type=\"Mood\" default=\"{mood}\"/>\n    </SubTree>",
    ] {
        assert!(out.contains(expected), "no {expected}\n{out}");
    }
}

#[test]
fn rust_hooks_are_decorators_registered_in_the_model() {
    let out = xml("tree A(ctx: C) {
    #[skip_if(ctx.idle)]
    #[on_success(ctx.cheer(ctx.volume, 3))]
    #[post(ctx.count += 1)]
    #[on_halted(ctx.stop())]
    \"walk\": action(ctx.walk())
}");
    // Innermost first, in the DSL's order; guards, the label and the
    // `_onHalted` a halt by `_while` needs stay on the node; a completion
    // script after a Rust hook goes on its decorator so it runs after it.
    let expected = "  <BehaviorTree ID=\"A\">
    <!-- #[on_halted(ctx.stop())] -->
    <OnHaltedStop>
      <!-- #[on_success(ctx.cheer(ctx.volume, 3))] -->
      <OnSuccessCheer volume=\"{volume}\" arg1=\"3\" _post=\"count += 1\">
        <Walk name=\"walk\" _skipIf=\"idle\"/>
      </OnSuccessCheer>
    </OnHaltedStop>
  </BehaviorTree>";
    assert!(out.contains(expected), "{out}");
    for expected in [
        "<Decorator ID=\"OnSuccessCheer\">\n      <input_port name=\"volume\"/>\n      <input_port name=\"arg1\" type=\"int\"/>\n    </Decorator>",
        "<Decorator ID=\"OnHaltedStop\"/>",
        "`#[on_success]` hook: returns its child's status; after its child succeeds, runs the Rust in the comment before the node.",
    ] {
        assert!(out.contains(expected), "no {expected}\n{out}");
    }
    // A hook the script subset covers stays an attribute.
    let out = xml("tree A(ctx: C) { #[on_halted(ctx.halted = true)] action(ctx.walk()) }");
    assert!(
        out.contains(r#"<Walk _onHalted="halted := true"/>"#),
        "{out}"
    );
    assert!(!out.contains("Decorator"), "{out}");
    // A hook that is not a call still gets an ID from its first name.
    let out = xml("tree A(ctx: C) { #[on_failure(log::warn!(\"no\"))] always_success }");
    assert!(out.contains("<OnFailureLog>"), "{out}");
}

#[test]
fn a_subtree_on_a_place_remaps_a_port_named_after_it() {
    let out = xml("tree Npc(npc: Npc) {
    sequence {
        subtree(UseItems, npc.inventory)
        subtree(Walk)
    }
}
tree UseItems(inv: Inventory) {
    action(inv.use_item(inv.slot))
}
tree Walk(npc: Npc) {
    action(npc.walk(npc.speed))
}");
    for expected in [
        // Its keys are its own context's: no `_autoremap`.
        r#"<SubTree ID="UseItems" inventory="{inventory}"/>"#,
        r#"<SubTree ID="Walk" _autoremap="true"/>"#,
        "<SubTree ID=\"UseItems\">\n      <inout_port name=\"inventory\" type=\"Inventory\" default=\"{inventory}\"/>\n    </SubTree>",
    ] {
        assert!(out.contains(expected), "no {expected}\n{out}");
    }
}

#[test]
fn the_main_tree_can_be_chosen() {
    let text = "tree Main(ctx: C) { subtree(Helper) }\ntree Helper(ctx: C) { always_success }";
    let parsed = bt_grammar::parse(text);
    let options = |main: &str| bt_xml::ExportOptions {
        main: Some(main.into()),
    };
    let out = bt_xml::export_with(&parsed.file, text, &options("Helper")).unwrap();
    assert!(out.contains(r#"main_tree_to_execute="Helper""#), "{out}");
    assert!(xml(text).contains(r#"main_tree_to_execute="Main""#));
    let e = bt_xml::export_with(&parsed.file, text, &options("Helpr")).unwrap_err();
    assert_eq!(e.len(), 1);
    assert!(
        e[0].message
            .contains("there is no tree `Helpr` to be the main tree; did you mean `Helper`?"),
        "{}",
        e[0]
    );
}

/// Export writes a kind's parameters from the catalogue by the names the
/// AST's `param_values` gives, so the two must agree, in the catalogue's
/// order, for every kind with parameters: each is written here from its
/// catalogue entry, so a new kind is checked without a case of its own.
#[test]
fn the_asts_parameter_values_are_the_catalogues_parameters() {
    use bt_nodes::{Arity, KINDS, ParamKind};
    for k in KINDS.iter().filter(|k| !k.params.is_empty()) {
        let params: Vec<String> = k
            .params
            .iter()
            .map(|p| {
                let v = match p.kind {
                    ParamKind::Count => "2",
                    ParamKind::Threshold => "1",
                    ParamKind::Duration => "5ms",
                    ParamKind::Flag => "false",
                };
                format!("{} = {v}", p.name)
            })
            .collect();
        let children = match k.arity {
            Arity::Leaf => "",
            Arity::One | Arity::Many => "{ always_success }",
            Arity::TwoOrThree => "{ always_success always_success }",
        };
        let node = format!("{}({}) {children}", k.keyword, params.join(", "));
        let text = format!("tree A(ctx: W) {{ {node} }}");
        let parsed = bt_grammar::parse(&text);
        assert!(parsed.errors.is_empty(), "{text}: {:?}", parsed.errors);
        let root = parsed.file.trees[0].root.as_ref().unwrap();
        let values = root.kind.param_values();
        let names: Vec<&str> = values.iter().map(|(n, _)| *n).collect();
        let expected: Vec<&str> = k.params.iter().map(|p| p.name).collect();
        assert_eq!(names, expected, "{text}");
    }
}
