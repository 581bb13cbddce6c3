//! Mistakes in the XML are errors at their line and column, naming what is
//! wrong; nothing panics.

use bt_xml::{XmlError, import};

fn doc(trees: &str, model: &str) -> String {
    format!(
        "<root BTCPP_format=\"4\">\n{trees}\n<TreeNodesModel>\n{model}\n</TreeNodesModel>\n</root>\n"
    )
}

fn errors(xml: &str) -> Vec<XmlError> {
    match import(xml) {
        Ok(i) => panic!("expected errors, imported:\n{}", i.bt),
        Err(e) => e,
    }
}

/// The one error of `xml`, at `line:column`, containing `text`.
#[track_caller]
fn one(xml: &str, line: u32, column: u32, text: &str) {
    let e = errors(xml);
    assert_eq!(e.len(), 1, "{e:#?}");
    let e = &e[0];
    assert!(
        e.message.contains(text),
        "{:?} does not say {text:?}",
        e.message
    );
    assert_eq!((e.line, e.column), (line, column), "{e}");
}

#[test]
fn malformed_xml_is_reported_where_the_parser_stopped() {
    let xml = "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"A\">\n    <Sequence>\n  </BehaviorTree>\n</root>";
    let e = errors(xml);
    assert_eq!(e.len(), 1);
    assert!(e[0].message.starts_with("malformed XML"), "{}", e[0]);
    assert_eq!(e[0].line, 4);
    assert!(errors("")[0].message.starts_with("malformed XML"));
    assert_eq!(
        errors("<root BTCPP_format=\"4\"/>")[0].message,
        "the document has no <BehaviorTree>"
    );
}

#[test]
fn unknown_control_names_are_errors_with_a_suggestion() {
    let xml = doc(
        "<BehaviorTree ID=\"A\">\n  <Sequense>\n    <AlwaysSuccess/>\n  </Sequense>\n</BehaviorTree>",
        "",
    );
    one(&xml, 3, 3, "did you mean `Sequence`?");
}

#[test]
fn undeclared_leaves_are_actions() {
    let xml = doc(
        "<BehaviorTree ID=\"A\"><Sequence><OpenDoor/><Condition ID=\"IsOpen\"/></Sequence></BehaviorTree>",
        "",
    );
    let imported = import(&xml).unwrap();
    assert!(
        imported.bt.contains("action(ctx.open_door())"),
        "{}",
        imported.bt
    );
    assert!(
        imported.bt.contains("condition(ctx.is_open())"),
        "{}",
        imported.bt
    );
}

#[test]
fn wrong_child_counts() {
    let tree = |body: &str| {
        doc(
            &format!("<BehaviorTree ID=\"A\">\n{body}\n</BehaviorTree>"),
            "",
        )
    };
    one(
        &tree("<Inverter>\n<AlwaysSuccess/>\n<AlwaysFailure/>\n</Inverter>"),
        5,
        1,
        "takes exactly one child, found 2",
    );
    one(
        &tree("<IfThenElse><AlwaysSuccess/></IfThenElse>"),
        3,
        1,
        "takes 2 or 3 children (condition, then, else), found 1",
    );
    one(
        &tree("<Sequence/>"),
        3,
        1,
        "`Sequence` needs at least one child",
    );
    one(
        &tree("<AlwaysSuccess>\n<AlwaysFailure/></AlwaysSuccess>"),
        4,
        1,
        "is a leaf and takes no children",
    );
    one(
        &tree("<Switch2 variable=\"{m}\" case_1=\"a\" case_2=\"b\"><AlwaysSuccess/></Switch2>"),
        3,
        1,
        "takes 3 children (2 cases and the default), found 1",
    );
    one(&doc("<BehaviorTree ID=\"A\"/>", ""), 2, 1, "is empty");
    one(
        &tree("<AlwaysSuccess/>\n<AlwaysFailure/>"),
        4,
        1,
        "more than one root node",
    );
}

#[test]
fn parameters_are_checked_as_bt_cpp_checks_them() {
    let tree = |body: &str| {
        doc(
            &format!("<BehaviorTree ID=\"A\">\n{body}\n</BehaviorTree>"),
            "",
        )
    };
    one(
        &tree("<Parallel success_count=\"3\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>"),
        3,
        11,
        "does not fit 2 children",
    );
    one(
        &tree("<Parallel success_count=\"0\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>"),
        3,
        11,
        "the DSL refuses it: write 1",
    );
    one(
        &tree("<Parallel failure_count=\"-3\"><AlwaysSuccess/><AlwaysSuccess/></Parallel>"),
        3,
        11,
        "the DSL refuses it: write -1",
    );
    one(
        &tree("<Repeat><AlwaysSuccess/></Repeat>"),
        3,
        1,
        "`Repeat` needs `num_cycles`",
    );
    one(
        &tree("<Repeat num_cycles=\"{n}\"><AlwaysSuccess/></Repeat>"),
        3,
        9,
        "reads the blackboard",
    );
    one(
        &tree("<Delay delay_msec=\"-5\"><AlwaysSuccess/></Delay>"),
        3,
        8,
        "must not be negative",
    );
    one(
        &tree("<RunOnce then_skip=\"maybe\"><AlwaysSuccess/></RunOnce>"),
        3,
        10,
        "expected `true` or `false`",
    );
    one(
        &tree("<Sequence speed=\"3\"><AlwaysSuccess/></Sequence>"),
        3,
        11,
        "`Sequence` has no port `speed`",
    );
}

#[test]
fn ports_are_checked_against_the_model() {
    let model = "<Action ID=\"Say\"><input_port name=\"message\"/></Action>\n<Action ID=\"Think\"><output_port name=\"text\"/></Action>";
    let tree = |body: &str| {
        doc(
            &format!("<BehaviorTree ID=\"A\">\n{body}\n</BehaviorTree>"),
            model,
        )
    };
    one(
        &tree("<Say msg=\"hi\"/>"),
        3,
        6,
        "`Say` has no port `msg` in <TreeNodesModel>",
    );
    // A port neither set nor defaulted is empty in BT.CPP: here `None`.
    let unset = import(&tree("<Sequence><Say/><Say message=\"hi\"/></Sequence>")).unwrap();
    assert!(
        unset.bt.contains("ctx.say(/* message */ None)")
            && unset.bt.contains("ctx.say(/* message: _ */ Some(\"hi\"))"),
        "{}",
        unset.bt
    );
    assert!(
        unset
            .rust
            .contains("fn say(&mut self, message: Option<&str>)"),
        "{}",
        unset.rust
    );
    one(
        &tree("<Think text=\"hi\"/>"),
        3,
        8,
        "output port `text` of `Think` needs a blackboard key",
    );
    one(
        &tree("<Say message=\"hi\"><Think text=\"{t}\"/></Say>"),
        3,
        19,
        "is a leaf and takes no children",
    );
    let typed = doc(
        "<BehaviorTree ID=\"A\">\n<Count n=\"many\"/>\n</BehaviorTree>",
        "<Action ID=\"Count\"><input_port name=\"n\" type=\"int\"/></Action>",
    );
    one(&typed, 3, 8, "`n=\"many\"` of `Count` is not a valid `i64`");
    let clash = doc(
        "<BehaviorTree ID=\"A\">\n<Sequence><Count n=\"{k}\"/>\n<Name n=\"{k}\"/></Sequence>\n</BehaviorTree>",
        "<Action ID=\"Count\"><input_port name=\"n\" type=\"int\"/></Action><Action ID=\"Name\"><input_port name=\"n\" type=\"std::string\"/></Action>",
    );
    one(&clash, 4, 7, "must have one type");
}

#[test]
fn nodes_without_a_dsl_equivalent() {
    let tree = |body: &str| {
        doc(
            &format!("<BehaviorTree ID=\"A\">\n{body}\n</BehaviorTree>"),
            "<Control ID=\"MyControl\"/>",
        )
    };
    one(
        &tree("<Precondition if=\"a\" else=\"FAILURE\"><AlwaysSuccess/></Precondition>"),
        3,
        1,
        "use `_skipIf`, `_successIf` or `_failureIf`",
    );
    one(
        &tree("<SetBlackboard value=\"1\" output_key=\"k\"/>"),
        3,
        1,
        "<Script code=\"key := value\"/>",
    );
    let custom = import(&tree("<MyControl><AlwaysSuccess/></MyControl>")).unwrap();
    assert!(
        custom.bt.contains("control(MyControl::new()) {"),
        "{}",
        custom.bt
    );
    assert!(
        custom
            .rust
            .contains("pub trait NewMyControl: bt::Control<Blackboard> + Sized"),
        "{}",
        custom.rust
    );
    one(
        &tree("<MyControl/>"),
        3,
        1,
        "`MyControl` is a control node and needs at least one child",
    );
    let decorator = |body: &str| {
        doc(
            &format!("<BehaviorTree ID=\"A\">\n{body}\n</BehaviorTree>"),
            "<Decorator ID=\"Rate\"><input_port name=\"hz\" type=\"double\"/></Decorator>",
        )
    };
    one(
        &decorator("<Rate hz=\"1\"><AlwaysSuccess/>\n<AlwaysFailure/></Rate>"),
        4,
        1,
        "`Rate` is a decorator and takes exactly one child, found 2",
    );
    one(
        &decorator("<Rate hz=\"fast\"><AlwaysSuccess/></Rate>"),
        3,
        7,
        "`hz=\"fast\"` of `Rate` is not a valid `f64`",
    );
    one(
        &tree("<LoopInt queue=\"1;2\"><AlwaysSuccess/></LoopInt>"),
        3,
        1,
        "queue nodes",
    );
    one(
        &tree("<SequenceStar><AlwaysSuccess/></SequenceStar>"),
        3,
        1,
        "SequenceWithMemory",
    );
    one(
        "<root BTCPP_format=\"3\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>",
        1,
        7,
        "only BehaviorTree.CPP's version 4",
    );
    one(
        "<root BTCPP_format=\"4\"><include path=\"x.xml\"/><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>",
        1,
        24,
        "<include>",
    );
    one(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"door-closed\"><AlwaysSuccess/></BehaviorTree></root>",
        1,
        24,
        "not a Rust identifier",
    );
}

#[test]
fn scripts_outside_the_subset_name_their_attribute() {
    let tree = |body: &str| {
        doc(
            &format!("<BehaviorTree ID=\"A\">\n{body}\n</BehaviorTree>"),
            "<Action ID=\"Go\"><input_port name=\"n\" type=\"int\"/></Action>",
        )
    };
    one(
        &tree("<AlwaysSuccess _skipIf=\"a ? b : c\"/>"),
        3,
        16,
        "`_skipIf=\"a ? b : c\"`",
    );
    one(
        &tree("<AlwaysSuccess _onSuccess=\"x == 1\"/>"),
        3,
        16,
        "has no effect",
    );
    one(
        &tree("<AlwaysSuccess _while=\"x := 1\"/>"),
        3,
        16,
        "`_while` needs one condition",
    );
    one(
        &tree("<AlwaysSuccess _onHalt=\"x := 1\"/>"),
        3,
        16,
        "unknown attribute `_onHalt`",
    );
    one(
        &tree("<Script code=\"x ..= 'a'\"/>"),
        3,
        9,
        "`code=\"x ..= 'a'\"` of `Script`",
    );
    // A bool is expected, and the model makes `k` an integer.
    one(
        &tree("<Go n=\"{k}\" _skipIf=\"k\"/>"),
        3,
        13,
        "`_skipIf`: expected a `bool`, found `i64`",
    );
}

#[test]
fn subtrees_must_exist_and_remap_keys_consistently() {
    let sub = "<BehaviorTree ID=\"S\"><Log x=\"{inner}\"/></BehaviorTree>";
    one(
        &doc(
            &format!("<BehaviorTree ID=\"A\">\n<SubTree ID=\"Missing\"/>\n</BehaviorTree>{sub}"),
            "",
        ),
        3,
        1,
        "no <BehaviorTree ID=\"Missing\">",
    );
    one(
        &doc(
            &format!(
                "<BehaviorTree ID=\"A\">\n<SubTree ID=\"S\" inner=\"5\"/>\n</BehaviorTree>{sub}"
            ),
            "",
        ),
        3,
        17,
        "only keys can be remapped",
    );
    let twice = format!(
        "<BehaviorTree ID=\"A\">\n<Sequence>\n<SubTree ID=\"S\" inner=\"{{a}}\"/>\n<SubTree ID=\"S\" inner=\"{{b}}\"/>\n</Sequence>\n</BehaviorTree>{sub}"
    );
    one(
        &doc(&twice, ""),
        5,
        1,
        "differently from the call at line 4",
    );
    one(
        &doc(
            "<BehaviorTree ID=\"A\">\n<S/>\n</BehaviorTree><BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>",
            "",
        ),
        3,
        1,
        "run it with <SubTree ID=\"S\"/>",
    );
    let cycle = "<BehaviorTree ID=\"A\">\n<SubTree ID=\"B\"/>\n</BehaviorTree><BehaviorTree ID=\"B\">\n<SubTree ID=\"A\"/></BehaviorTree>";
    assert!(errors(&doc(cycle, ""))[0].message.contains("cycle"));
}

#[test]
fn errors_are_collected_not_stopped_at() {
    let xml = doc(
        "<BehaviorTree ID=\"A\">\n<Sequence>\n<Inverter/>\n<Nope><X/></Nope>\n<Repeat><AlwaysSuccess/></Repeat>\n</Sequence>\n</BehaviorTree>",
        "",
    );
    let e = errors(&xml);
    let lines: Vec<u32> = e.iter().map(|e| e.line).collect();
    assert_eq!(lines, [4, 5, 6], "{e:#?}");
}

#[test]
fn huge_inputs_are_errors_not_stack_overflows() {
    let deep = format!(
        "{}<AlwaysSuccess/>{}",
        "<Inverter>".repeat(5000),
        "</Inverter>".repeat(5000)
    );
    let e = errors(&doc(
        &format!("<BehaviorTree ID=\"A\">{deep}</BehaviorTree>"),
        "",
    ));
    assert!(e[0].message.contains("nested more than 256 deep"), "{e:#?}");
    let deep = format!(
        "{}<AlwaysSuccess/>{}",
        "<Inverter>".repeat(230),
        "</Inverter>".repeat(230)
    );
    let e = errors(&doc(
        &format!("<BehaviorTree ID=\"A\">{deep}</BehaviorTree>"),
        "",
    ));
    assert!(
        e[0].message.contains("nested more than 200 nodes deep"),
        "{e:#?}"
    );
    // As deep as allowed still imports, and the DSL text parses.
    let deep = format!(
        "{}<AlwaysSuccess/>{}",
        "<Inverter>".repeat(199),
        "</Inverter>".repeat(199)
    );
    let imported = import(&doc(
        &format!("<BehaviorTree ID=\"A\">{deep}</BehaviorTree>"),
        "",
    ))
    .unwrap();
    assert!(bt_grammar::parse(&imported.bt).errors.is_empty());
    let wide = format!("<Sequence>{}</Sequence>", "<AlwaysSuccess/>".repeat(20_000));
    let e = errors(&doc(
        &format!("<BehaviorTree ID=\"A\">{wide}</BehaviorTree>"),
        "",
    ));
    assert!(e[0].message.contains("more than 16384 nodes"), "{e:#?}");
}

#[test]
fn the_main_tree_comes_first_and_options_are_checked() {
    let xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\
        <BehaviorTree ID=\"Helper\"><AlwaysSuccess/></BehaviorTree>\
        <BehaviorTree ID=\"Main\"><SubTree ID=\"Helper\"/></BehaviorTree></root>";
    let bt = import(xml).unwrap().bt;
    assert!(
        bt.find("tree Main").unwrap() < bt.find("tree Helper").unwrap(),
        "{bt}"
    );
    one(
        &xml.replace("execute=\"Main\"", "execute=\"Nope\""),
        1,
        24,
        "there is no <BehaviorTree ID=\"Nope\">",
    );
    let options = bt_xml::ImportOptions {
        binding: "self".into(),
        ..Default::default()
    };
    let e = bt_xml::import_with(xml, &options).unwrap_err();
    assert!(
        e[0].message.contains("ImportOptions::binding `self`"),
        "{e:#?}"
    );
}

/// A `<Decorator>` export wrote for a Rust hook, around `body`.
fn hooked(body: &str, decorator: &str, attrs: &str, extra_model: &str) -> String {
    doc(
        &format!(
            "<BehaviorTree ID=\"A\">\n<!-- #[on_halted(npc.stop())] -->\n<{decorator}{attrs}>\n{body}\n</{decorator}>\n</BehaviorTree>"
        ),
        &format!("<Decorator ID=\"{decorator}\"/>{extra_model}"),
    )
}

#[test]
fn hook_decorators_become_hooks_again() {
    let imported = import(&hooked("<Walk _skipIf=\"idle\"/>", "OnHaltedStop", "", "")).unwrap();
    assert!(
        imported
            .bt
            .contains("#[skip_if(ctx.idle)]\n    #[on_halted(ctx.stop())]\n    action(ctx.walk())"),
        "{}",
        imported.bt
    );
    assert!(
        imported.rust.contains("fn stop(&mut self);"),
        "{}",
        imported.rust
    );
    // Without the comment export writes, it is a custom decorator, as any other.
    let xml =
        hooked("<Walk/>", "OnHaltedStop", "", "").replace("<!-- #[on_halted(npc.stop())] -->", "");
    let custom = import(&xml).unwrap();
    assert!(
        custom.bt.contains("decorator(OnHaltedStop::new())"),
        "{}",
        custom.bt
    );
    // A comment naming another hook than the ID does not make one either.
    let xml = hooked("<Walk/>", "OnSuccessStop", "", "");
    let custom = import(&xml).unwrap();
    assert!(
        custom.bt.contains("decorator(OnSuccessStop::new())"),
        "{}",
        custom.bt
    );
}

#[test]
fn hook_decorators_are_checked() {
    one(
        &hooked("<Walk/>\n<Run/>", "OnHaltedStop", "", ""),
        4,
        1,
        "a hook's decorator and takes exactly one child, found 2",
    );
    one(
        &hooked("<Walk/>", "OnHaltedStop", " _skipIf=\"idle\"", ""),
        4,
        15,
        "`_skipIf` on `OnHaltedStop` would guard the hook too",
    );
    one(
        &hooked("<Walk/>", "OnHaltedStop", " name=\"x\"", ""),
        4,
        15,
        "stands for a hook, which has no label",
    );
    one(
        &hooked("<Walk _onHalted=\"h := true\"/>", "OnHaltedStop", "", ""),
        4,
        1,
        "gives its node a second `#[on_halted]`",
    );
    // A leaf and a hook that call one method must agree on its parameters.
    let clash = doc(
        "<BehaviorTree ID=\"A\">\n<Sequence><Stop now=\"1\"/>\n<!-- #[on_halted(npc.stop())] -->\n<OnHaltedStop><Walk/></OnHaltedStop></Sequence>\n</BehaviorTree>",
        "<Action ID=\"Stop\"><input_port name=\"now\"/></Action><Decorator ID=\"OnHaltedStop\"/>",
    );
    let e = errors(&clash);
    assert!(
        e[0].message.contains(
            "`Stop` and `OnHaltedStop` both call the method `stop`, but with different ports"
        ),
        "{e:#?}"
    );
}

#[test]
fn a_trees_model_types_its_switch_key() {
    let switch = |model: &str| {
        doc(
            "<BehaviorTree ID=\"A\">\n<Sequence><Patrol laps=\"{laps}\"/><Switch2 variable=\"{laps}\" case_1=\"1\" case_2=\"2\">\n<AlwaysSuccess/><AlwaysSuccess/><AlwaysFailure/></Switch2></Sequence>\n</BehaviorTree>",
            model,
        )
    };
    let typed =
        "<SubTree ID=\"A\"><input_port name=\"laps\" type=\"int\" default=\"{laps}\"/></SubTree>";
    let bt = import(&switch(typed)).unwrap();
    assert!(
        bt.bt.contains("switch(ctx.laps) {\n            1 =>"),
        "{}",
        bt.bt
    );
    assert!(bt.rust.contains("pub laps: i64,"), "{}", bt.rust);
    // Without it the key is a string, as BT.CPP stores an untyped port.
    let bt = import(&switch("")).unwrap();
    assert!(
        bt.bt
            .contains("switch(ctx.laps.as_str()) {\n            \"1\" =>"),
        "{}",
        bt.bt
    );
    // A leaf's port type wins over the tree's model, as BT.CPP checks only that one.
    let both = format!(
        "{typed}<Action ID=\"Patrol\"><input_port name=\"laps\" type=\"unsigned int\"/></Action>"
    );
    let bt = import(&switch(&both)).unwrap();
    assert!(bt.rust.contains("pub laps: u64,"), "{}", bt.rust);
    // An enum's cases must be names of its variants.
    let xml = doc(
        "<BehaviorTree ID=\"A\">\n<Switch2 variable=\"{mood}\" case_1=\"Angry\" case_2=\"very calm\">\n<AlwaysSuccess/><AlwaysSuccess/><AlwaysFailure/></Switch2>\n</BehaviorTree>",
        "<SubTree ID=\"A\"><input_port name=\"mood\" type=\"Mood\"/></SubTree>",
    );
    one(
        &xml,
        3,
        1,
        "case `very calm` is not a variant's name of `Mood`",
    );
}
