//! `.bt` files: errors name the file, line and column and show the line;
//! a good file expands like the same text in `bt!`.

use std::path::PathBuf;

/// Writes `text` to a fresh directory and expands `bt_file!("name")` there.
fn expand_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("bt-files-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), text).unwrap();
    let input: proc_macro2::TokenStream = format!("{name:?}").parse().unwrap();
    let out = bt_codegen::expand_file(input, &dir).to_string();
    std::fs::remove_dir_all(&dir).unwrap();
    out
}

/// The messages of the `compile_error!`s in an expansion.
fn errors(out: &str) -> Vec<String> {
    let file: syn::File = syn::parse_str(out).expect("expansion parses");
    file.items
        .iter()
        .filter_map(|item| match item {
            syn::Item::Macro(m)
                if m.mac.path.is_ident("compile_error")
                    || m.mac.path.segments.last().unwrap().ident == "compile_error" =>
            {
                let lit: syn::LitStr = m.mac.parse_body().unwrap();
                Some(lit.value())
            }
            _ => None,
        })
        .collect()
}

#[test]
fn an_unknown_node_is_reported_at_its_line_and_column() {
    let text = "tree Broken(g: Guard) {\n    sequence {\n        condition(g.ok)\n        actoin(g.go())\n    }\n}\n";
    let errors = errors(&expand_file("broken.bt", text));
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(
        errors[0],
        "unknown node `actoin`; did you mean `action`?\n  --> broken.bt:4:9\n  |\n4 |         actoin(g.go())\n  |         ^^^^^^"
    );
}

#[test]
fn a_syntax_error_in_a_fragment_is_located() {
    let text = "tree T(g: G) {\n  condition(g.ok &&)\n}\n";
    let errors = errors(&expand_file("frag.bt", text));
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(errors[0].contains("--> frag.bt:2:13\n"), "{}", errors[0]);
    assert!(
        errors[0].contains("2 |   condition(g.ok &&)\n"),
        "{}",
        errors[0]
    );
}

#[test]
fn a_missing_file_names_the_path() {
    let dir = PathBuf::from("/nonexistent-bt-dir");
    let out = bt_codegen::expand_file("\"agent.bt\"".parse().unwrap(), &dir).to_string();
    assert!(
        out.contains("cannot read `agent.bt` (/nonexistent-bt-dir/agent.bt)"),
        "{out}"
    );
}

#[test]
fn a_good_file_expands_and_is_tracked() {
    let out = expand_file(
        "good.bt",
        "/// Docs.\npub tree Good(g: G) { action(g.go()) }\n",
    );
    assert!(errors(&out).is_empty());
    assert!(out.contains("pub struct Good"));
    // `include_str!` of the file makes cargo rebuild when it changes.
    assert!(out.contains("include_str !"), "{out}");
}

#[test]
fn deep_files_are_refused_before_parsing() {
    let text = format!(
        "tree Deep(g: G) {{ {} always_success {} }}",
        "inverter { ".repeat(5000),
        "} ".repeat(5000)
    );
    let errors = errors(&expand_file("deep.bt", &text));
    assert!(
        errors[0].starts_with("this tree is nested more than 256 brackets deep"),
        "{}",
        errors[0]
    );
}
