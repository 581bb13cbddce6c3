//! `<include path=".."/>`: the included documents' trees and models join
//! the main one's, each path relative to the file that includes it, and
//! every error names the file it is in.

use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/include")
        .join(name)
}

fn import(name: &str) -> Result<bt_xml::Imported, Vec<bt_xml::XmlError>> {
    bt_xml::import_file(
        &fixture(name),
        &bt_xml::Models::default(),
        &bt_xml::ImportOptions::default(),
    )
}

#[test]
fn included_trees_and_models_join_the_main_document() {
    let imported = import("main.xml").unwrap();
    // The main tree first; the included tree after; each file read once,
    // although `sub/parts.xml` includes `main.xml` back.
    let trees: Vec<&str> = imported
        .bt
        .lines()
        .filter_map(|l| l.strip_prefix("pub tree "))
        .collect();
    assert_eq!(
        trees,
        ["Main(ctx: Blackboard) {", "Part(ctx: Blackboard) {"]
    );
    // The model, two folders away from the main file, types the port.
    assert!(
        imported
            .bt
            .contains(r#"ctx.say(/* message: std::string */ "part")"#),
        "{}",
        imported.bt
    );
    assert!(imported.rust.contains("fn say(&mut self, message: &str)"));
    // And the result checks as a `.bt` file.
    assert!(bt_grammar::parse(&imported.bt).errors.is_empty());
}

#[test]
fn errors_name_the_file_they_are_in() {
    let errors = import("broken.xml").unwrap_err();
    let shown: Vec<String> = errors
        .iter()
        .map(|e| {
            let file = e.file.as_deref().unwrap();
            let name = file.strip_prefix(fixture("")).unwrap_or(file);
            format!("{}:{}:{}: {}", name.display(), e.line, e.column, e.message)
        })
        .collect();
    let expected_missing = shown
        .iter()
        .any(|e| e.starts_with("broken.xml:4:5: cannot read `") && e.contains("missing.xml"));
    assert!(expected_missing, "{shown:#?}");
    assert!(
        shown.contains(&"broken.xml:5:5: <include ros_pkg=\"..\"> needs ROS to find the package; give a `path` relative to this file instead".to_owned()),
        "{shown:#?}"
    );
    assert_eq!(shown.len(), 2, "{shown:#?}");
    // Once the includes resolve, an error inside an included file is there.
    let text = std::fs::read_to_string(fixture("broken.xml")).unwrap();
    let fixed = text
        .lines()
        .filter(|l| !l.contains("missing.xml") && !l.contains("ros_pkg"))
        .collect::<Vec<_>>()
        .join("\n");
    let dir = std::env::temp_dir().join(format!("bt_xml_include_{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::write(dir.join("fixed.xml"), fixed).unwrap();
    for f in ["sub/wrong_port.xml", "models.xml"] {
        std::fs::copy(fixture(f), dir.join(f)).unwrap();
    }
    let errors = bt_xml::import_file(
        &dir.join("fixed.xml"),
        &bt_xml::Models::default(),
        &bt_xml::ImportOptions::default(),
    )
    .unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    let e = &errors[0];
    assert!(e.file.as_deref().unwrap().ends_with("sub/wrong_port.xml"));
    assert_eq!((e.line, e.column), (5, 14));
    assert_eq!(e.message, "`Say` has no port `text` in <TreeNodesModel>");
}

#[test]
fn an_include_in_a_text_without_a_file_is_an_error() {
    let text = std::fs::read_to_string(fixture("main.xml")).unwrap();
    let errors = bt_xml::import(&text).unwrap_err();
    assert!(
        errors
            .iter()
            .any(|e| e.line == 4 && e.message.starts_with("<include> needs the file's location")),
        "{errors:#?}"
    );
}
