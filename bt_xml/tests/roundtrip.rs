//! Round trips: import then export gives the XML back (compared as trees),
//! and export then import gives the DSL back (compared as syntax trees).

mod common;

use std::path::{Path, PathBuf};

fn files(dir: &str, ext: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(dir);
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    out.sort();
    out
}

fn import(xml: &str, path: &Path) -> bt_xml::Imported {
    bt_xml::import(xml).unwrap_or_else(|e| panic!("{}: {e:#?}", path.display()))
}

#[test]
fn every_xml_fixture_imports_to_dsl_that_parses() {
    for path in files("xml", "xml") {
        let imported = import(&std::fs::read_to_string(&path).unwrap(), &path);
        let parsed = bt_grammar::parse(&imported.bt);
        assert!(
            parsed.errors.is_empty(),
            "{}\n{}\n{:?}",
            path.display(),
            imported.bt,
            parsed.errors
        );
    }
}

#[test]
fn import_then_export_gives_the_same_xml() {
    for path in files("xml", "xml") {
        let xml = std::fs::read_to_string(&path).unwrap();
        let imported = import(&xml, &path);
        let parsed = bt_grammar::parse(&imported.bt);
        let exported = bt_xml::export(&parsed.file, &imported.bt)
            .unwrap_or_else(|e| panic!("{}: {e:#?}\n{}", path.display(), imported.bt));
        common::assert_equivalent(&xml, &exported);
        // And the exported XML imports to the same DSL text: a fixed point.
        let again = import(&exported, &path);
        assert_eq!(again.bt, imported.bt, "{}", path.display());
    }
}

/// The generated texts of each XML fixture are kept in `tests/generated/`,
/// where `compiled.rs` compiles and ticks them; `BT_XML_BLESS=1` rewrites them.
#[test]
fn generated_fixtures_are_up_to_date() {
    let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/generated");
    let bless = std::env::var_os("BT_XML_BLESS").is_some();
    for path in files("xml", "xml") {
        let imported = import(&std::fs::read_to_string(&path).unwrap(), &path);
        let stem = path.file_stem().unwrap().to_str().unwrap();
        for (ext, text) in [("bt", &imported.bt), ("rs", &imported.rust)] {
            let file = out.join(format!("{stem}.{ext}"));
            if bless {
                std::fs::create_dir_all(&out).unwrap();
                std::fs::write(&file, text).unwrap();
            } else {
                let kept = std::fs::read_to_string(&file).unwrap_or_default();
                assert_eq!(
                    &kept,
                    text,
                    "{} is stale: run with BT_XML_BLESS=1 and read the diff",
                    file.display()
                );
            }
        }
    }
}

#[test]
fn export_then_import_gives_the_same_dsl() {
    for path in files("bt", "bt") {
        let text = std::fs::read_to_string(&path).unwrap();
        let parsed = bt_grammar::parse(&text);
        assert!(
            parsed.errors.is_empty(),
            "{}: {:?}",
            path.display(),
            parsed.errors
        );
        let xml = bt_xml::export(&parsed.file, &text)
            .unwrap_or_else(|e| panic!("{}: {e:#?}", path.display()));
        let tree = &parsed.file.trees[0];
        let options = bt_xml::ImportOptions {
            binding: tree.binding.text.clone(),
            context: tree.context.text(&text).to_owned(),
            ..bt_xml::ImportOptions::default()
        };
        let imported = bt_xml::import_with(&xml, &options)
            .unwrap_or_else(|e| panic!("{}: {e:#?}\n{xml}", path.display()));
        assert_eq!(
            common::shape(&imported.bt),
            common::shape(&text),
            "{}\n{xml}\n{}",
            path.display(),
            imported.bt
        );
    }
}

const REPEAT: &str = r#"<root BTCPP_format="4"><BehaviorTree ID="A"><Repeat num_cycles="3"><Say message="hi"/></Repeat></BehaviorTree>
<TreeNodesModel><Action ID="Say"><input_port name="message" type="std::string" default="hi"/></Action></TreeNodesModel></root>"#;

#[test]
#[should_panic(expected = "attributes at A/Repeat")]
fn the_comparison_sees_a_changed_attribute() {
    common::assert_equivalent(REPEAT, &REPEAT.replace("\"3\"", "\"4\""));
}

#[test]
#[should_panic(expected = "model of `Say`")]
fn the_comparison_sees_a_changed_model() {
    common::assert_equivalent(REPEAT, &REPEAT.replace("std::string", "int"));
}

#[test]
#[should_panic(expected = "at A/Repeat")]
fn the_comparison_sees_a_changed_node() {
    common::assert_equivalent(
        REPEAT,
        &REPEAT
            .replace("Repeat num_cycles=\"3\"", "Inverter")
            .replace("/Repeat", "/Inverter"),
    );
}

#[test]
fn the_comparison_reads_xml_as_bt_cpp_does() {
    // Explicit form, a defaulted port, and a script in another spelling.
    let other = REPEAT
        .replace(
            "<Say message=\"hi\"/>",
            "<Action ID=\"Say\" _skipIf=\"{x} == 1.0\"/>",
        )
        .replace(
            "<Repeat num_cycles=\"3\">",
            "<Repeat num_cycles=\" 3\" name=\"r\">",
        );
    let input = REPEAT.replace(
        "<Say message=\"hi\"/>",
        "<Say _skipIf=\"x==1\" message=\"hi\"/>",
    );
    common::assert_equivalent(
        &input.replace(
            "<Repeat num_cycles=\"3\">",
            "<Repeat num_cycles=\"3\" name=\"r\">",
        ),
        &other,
    );
}

/// The DSL's own features, exported and imported with import's default
/// names (the binding becomes `ctx`): each comes back as what it means.
#[test]
fn exported_dsl_features_import_as_what_they_mean() {
    let text = r#"pub tree Npc(npc: Npc) {
    sequence {
        switch(npc.mood_code) {
            1 => action(npc.shout())
            2 => "calm down": action(npc.sigh())
            _ => always_success
        }
        switch(npc.mood) {
            Mood::Angry => action(npc.shout())
            Mood::Calm => condition(npc.rested)
            _ => always_failure
        }
        #[on_halted(npc.stop())]
        action(npc.patrol())
        subtree(UseItems, npc.inventory)
    }
}

pub tree UseItems(inv: Inventory) {
    action(inv.use_item(inv.slot))
}
"#;
    let parsed = bt_grammar::parse(text);
    let xml = bt_xml::export(&parsed.file, text).unwrap_or_else(|e| panic!("{e:#?}"));
    let imported = bt_xml::import(&xml).unwrap_or_else(|e| panic!("{e:#?}\n{xml}"));
    let (bt, rust) = (&imported.bt, &imported.rust);
    // The same trees, nodes, hooks and labels: none added, the one kept.
    assert_eq!(
        common::structure(bt),
        common::structure(text),
        "{xml}\n{bt}"
    );
    assert!(!bt.contains("\"npc."), "a default label came back:\n{bt}");
    // The integer switch stays an integer switch on an integer field.
    assert!(
        bt.contains("switch(ctx.mood_code) {\n            1 => action(ctx.shout())\n            2 => \"calm down\": action(ctx.sigh())"),
        "{bt}"
    );
    assert!(rust.contains("pub mood_code: i64,"), "{rust}");
    // The enum switch matches the enum's variants on a field of the enum.
    assert!(
        bt.contains("switch(ctx.mood) {\n            Mood::Angry =>"),
        "{bt}"
    );
    assert!(rust.contains("pub mood: Mood,"), "{rust}");
    // The Rust hook is a hook again, and the trait has its method.
    assert!(
        bt.contains("#[on_halted(ctx.stop())]\n        action(ctx.patrol())"),
        "{bt}"
    );
    assert!(rust.contains("fn stop(&mut self);"), "{rust}");
    // The place is a remapped port; import's one context makes it a field.
    assert!(
        bt.contains(r#"subtree(UseItems /* inventory="{inventory}" */)"#),
        "{bt}"
    );
    assert!(rust.contains("pub inventory: Inventory,"), "{rust}");
    // And the imported DSL exports to the same XML.
    let again = bt_grammar::parse(bt);
    let xml_again = bt_xml::export(&again.file, bt).unwrap();
    common::assert_equivalent(&xml, &xml_again);
}

/// Export writes `name` only for a label, so import takes every `name` as
/// one, even one equal to the node's own text: both directions keep labels.
#[test]
fn a_name_is_a_label_both_ways() {
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="A"><Sequence>
        <Shout name="ctx.shout()"/><Shout/></Sequence></BehaviorTree></root>"#;
    let imported = bt_xml::import(xml).unwrap();
    assert!(
        imported
            .bt
            .contains("\"ctx.shout()\": action(ctx.shout())\n        action(ctx.shout())\n"),
        "{}",
        imported.bt
    );
    let parsed = bt_grammar::parse(&imported.bt);
    let out = bt_xml::export(&parsed.file, &imported.bt).unwrap();
    assert!(
        out.contains("<Shout name=\"ctx.shout()\"/>\n      <Shout/>\n"),
        "{out}"
    );
}

/// BT.CPP's XML has no generics: export keeps a generic tree's header in a
/// comment before its `<BehaviorTree>`, and import writes it back, with the
/// header's binding used throughout the tree's body.
#[test]
fn a_generic_tree_s_header_survives_export_and_import() {
    let text = "/// Guards.\npub tree Guard<'w, B: Brain + 'w>(b: World<'w, B>) where B: Clone {\n    fallback {\n        condition(b.safe())\n        action(b.flee())\n    }\n}\n";
    let parsed = bt_grammar::parse(text);
    assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
    let xml = bt_xml::export(&parsed.file, text).unwrap_or_else(|e| panic!("{e:#?}"));
    assert!(
        xml.contains("<!-- bt header: <'w, B: Brain + 'w>(b: World<'w, B>) where B: Clone -->"),
        "{xml}"
    );
    let imported = bt_xml::import(&xml).unwrap_or_else(|e| panic!("{e:#?}\n{xml}"));
    let back = bt_grammar::parse(&imported.bt);
    assert!(back.errors.is_empty(), "{}\n{:?}", imported.bt, back.errors);
    let tree = &back.file.trees[0];
    let at = |s: bt_grammar::Span| s.text(&imported.bt).to_owned();
    assert_eq!(at(tree.generics.unwrap()), "<'w, B: Brain + 'w>");
    assert_eq!(at(tree.where_clause.unwrap()), "where B: Clone");
    assert_eq!(tree.binding.text, "b");
    assert_eq!(at(tree.context), "World<'w, B>");
    assert!(
        imported.bt.contains("b.safe()") && imported.bt.contains("b.flee()"),
        "{}",
        imported.bt
    );
    assert_eq!(
        tree.docs
            .iter()
            .map(|d| d.text.as_str())
            .collect::<Vec<_>>(),
        [" Guards."],
        "the header is not a doc line"
    );
}

/// Literal ports take the model's type: a `double` is an `f64` literal, a
/// `bool` a `bool`, a `std::chrono::milliseconds` (or nav2's
/// `chrono::milliseconds`) a `Duration`, and export gives each back as the
/// text BT.CPP reads.
#[test]
fn literal_ports_take_the_model_s_types_both_ways() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Wait hz="1.5" pause="250" timeout="2" strict="true"/>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Wait">
      <input_port name="hz" type="double"/>
      <input_port name="pause" type="std::chrono::milliseconds"/>
      <input_port name="timeout" type="chrono::seconds"/>
      <input_port name="strict" type="bool"/>
    </Action>
  </TreeNodesModel>
</root>"#;
    let imported = bt_xml::import(xml).unwrap_or_else(|e| panic!("{e:#?}"));
    for arg in [
        "/* hz: double */ 1.5",
        "/* pause: std::chrono::milliseconds */ ::core::time::Duration::from_millis(250)",
        "/* timeout: chrono::seconds */ ::core::time::Duration::from_secs(2)",
        "/* strict: bool */ true",
    ] {
        assert!(imported.bt.contains(arg), "{arg}\n{}", imported.bt);
    }
    assert!(
        imported.rust.contains("pause: ::core::time::Duration"),
        "{}",
        imported.rust
    );
    let parsed = bt_grammar::parse(&imported.bt);
    let back = bt_xml::export(&parsed.file, &imported.bt).unwrap_or_else(|e| panic!("{e:#?}"));
    common::assert_equivalent(xml, &back);

    // A literal that is not its port's type is an error at its line.
    let bad = xml.replace("pause=\"250\"", "pause=\"soon\"");
    let errors = bt_xml::import(&bad).expect_err("`soon` is not a duration");
    let text = format!("{errors:?}");
    assert!(
        text.contains("pause") && text.contains("duration"),
        "{text}"
    );
    assert_eq!(errors[0].line, 3, "{text}");
}

/// Models from another document, as nav2 keeps them: the tree's leaves get
/// their ports' types from there; a model the document has itself wins.
#[test]
fn leaves_modelled_in_another_document_take_its_types() {
    let models = r#"<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="Spin">
      <input_port name="spin_dist" type="double"/>
      <input_port name="server_timeout" type="chrono::milliseconds"/>
    </Action>
    <Condition ID="GoalReached">
      <input_port name="goal" type="geometry_msgs::msg::PoseStamped"/>
    </Condition>
    <Control ID="PersistentSequence">
      <bidirectional_port name="current_child_idx" type="int"/>
    </Control>
  </TreeNodesModel>
</root>"#;
    let tree = r#"<root BTCPP_format="4" main_tree_to_execute="Recover">
  <BehaviorTree ID="Recover">
    <Fallback>
      <GoalReached goal="{goal}"/>
      <Spin spin_dist="1.57" server_timeout="20"/>
    </Fallback>
  </BehaviorTree>
</root>"#;
    let models = bt_xml::Models::read(models).unwrap_or_else(|e| panic!("{e:#?}"));
    // nav2's `bidirectional_port` is an inout port.
    assert_eq!(models.len(), 3);
    let options = bt_xml::ImportOptions::default();
    let imported =
        bt_xml::import_with_models(tree, &models, &options).unwrap_or_else(|e| panic!("{e:#?}"));
    assert!(
        imported.bt.contains("/* spin_dist: double */ 1.57")
            && imported
                .bt
                .contains("::core::time::Duration::from_millis(20)"),
        "{}",
        imported.bt
    );
    // The key takes the C++ type's name, for the user to define.
    assert!(
        imported.rust.contains("goal: PoseStamped"),
        "{}",
        imported.rust
    );
    // Without the models, the same literal is a string: the type came
    // from the other document.
    let alone = bt_xml::import(tree).unwrap_or_else(|e| panic!("{e:#?}"));
    assert!(alone.bt.contains("\"1.57\""), "{}", alone.bt);

    // A models document without models is an error, at its root.
    let empty = bt_xml::Models::read("<root BTCPP_format=\"4\"/>").expect_err("no models");
    assert!(empty[0].message.contains("TreeNodesModel"), "{empty:?}");
}

/// nav2's models write C++ defaults: `numeric_limits<double>::infinity()`
/// and an empty string as `""`. They import as Rust's constants and export
/// as what `std::stod` reads back.
#[test]
fn cpp_defaults_import_as_rust_constants() {
    let xml = r#"<root BTCPP_format="4">
  <BehaviorTree ID="A">
    <Truncate/>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Truncate">
      <input_port name="reach" type="double" default="numeric_limits&lt;double&gt;::infinity()"/>
      <input_port name="layer" type="string" default="&quot;&quot;"/>
    </Action>
  </TreeNodesModel>
</root>"#;
    let imported = bt_xml::import(xml).unwrap();
    assert!(
        imported
            .bt
            .contains("ctx.truncate(/* reach: double */ f64::INFINITY, /* layer: string */ \"\")"),
        "{}",
        imported.bt
    );
    let parsed = bt_grammar::parse(&imported.bt);
    let exported = bt_xml::export(&parsed.file, &imported.bt).unwrap();
    assert!(
        exported.contains(r#"<Truncate reach="inf" layer=""/>"#),
        "{exported}"
    );
}
