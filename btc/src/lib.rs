//! The library behind the `btc` command, for build scripts and tools: what
//! each subcommand computes, as functions from text to text.
//!
//! ```
//! let rust = btc::expand("tree Guard(ctx: World) { action(ctx.hide()) }", "guard.bt").unwrap();
//! assert!(rust.contains("pub fn tick(&mut self, ctx: &mut World)"));
//! ```

use bt_runtime::NodeInfo;

/// What went wrong, ready to print: rustc-style messages for `.bt` errors.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Errors(pub Vec<String>);

impl std::fmt::Display for Errors {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            writeln!(f, "error: {e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Errors {}

/// The errors `bt_file!` would report for the file `text`, shown as `path`.
pub fn check(text: &str, path: &str) -> Result<(), Errors> {
    let errors = bt_codegen::check_text(text, path);
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Errors(errors))
    }
}

/// The lints' warnings for the file `text`, shown as `path`: each as
/// rustc prints one (file:line:col, the line, a caret).
pub fn warnings(text: &str, path: &str) -> Vec<String> {
    bt_codegen::warnings_text(text, path)
}

/// The file in its canonical layout.
pub fn format(text: &str, path: &str) -> Result<String, Errors> {
    bt_grammar::format(text).map_err(|_| Errors(bt_codegen::check_text(text, path)))
}

/// The Rust the file compiles to, formatted: what a build script writes to
/// `OUT_DIR` for `include!`, and what `btc expand` shows.
pub fn expand(text: &str, path: &str) -> Result<String, Errors> {
    let tokens = bt_codegen::expand_checked(text, path).map_err(Errors)?;
    let file: syn::File = syn::parse2(tokens).map_err(|e| Errors(vec![format!("{path}: {e}")]))?;
    Ok(unparse(file))
}

/// `file` formatted, with the items inside `::bt::__bt_dynamic! { .. }`
/// (each tree's `registry()`) formatted too, which prettyplease leaves as
/// one line: the macro stays, since a crate without `bt`'s `dynamic`
/// feature must not see them.
fn unparse(mut file: syn::File) -> String {
    let mut wrapped = Vec::new();
    for item in &mut file.items {
        if let syn::Item::Macro(m) = item
            && m.mac
                .path
                .segments
                .last()
                .is_some_and(|s| s.ident == "__bt_dynamic")
            && let Ok(inner) = syn::parse2::<syn::File>(m.mac.tokens.clone())
        {
            // A marker the formatted text is spliced into.
            let marker = format!("__bt_dynamic_{}", wrapped.len());
            wrapped.push((marker.clone(), prettyplease::unparse(&inner)));
            m.mac.tokens = marker.parse().unwrap_or_default();
        }
    }
    let mut out = prettyplease::unparse(&file);
    for (marker, inner) in wrapped {
        let body: String = inner
            .lines()
            .map(|l| {
                if l.is_empty() {
                    "\n".to_owned()
                } else {
                    format!("    {l}\n")
                }
            })
            .collect();
        out = out.replace(&format!("{{\n    {marker}\n}}"), &format!("{{\n{body}}}"));
    }
    out
}

/// BehaviorTree.CPP v4 XML as `.bt` text and the Rust its leaves need (a
/// context struct and a trait with one method per leaf ID). Errors are
/// `path:line:col: message`.
pub fn import(xml: &str, path: &str) -> Result<bt_xml::Imported, Errors> {
    import_with_models(xml, path, &bt_xml::Models::default())
}

/// [`import`] with the leaves the document does not model taken from
/// `models` (read with [`models`]).
pub fn import_with_models(
    xml: &str,
    path: &str,
    models: &bt_xml::Models,
) -> Result<bt_xml::Imported, Errors> {
    bt_xml::import_with_models(xml, models, &bt_xml::ImportOptions::default())
        .map_err(|errors| Errors(errors.iter().map(|e| format!("{path}:{e}")).collect()))
}

/// [`import_with_models`] of the file at `path`, with the files its
/// `<include path=".."/>` elements name (relative to the including file).
/// Errors are `file:line:col: message`, in the file they are in.
pub fn import_file(
    path: &std::path::Path,
    models: &bt_xml::Models,
) -> Result<bt_xml::Imported, Errors> {
    bt_xml::import_file(path, models, &bt_xml::ImportOptions::default())
        .map_err(|errors| Errors(errors.iter().map(ToString::to_string).collect()))
}

/// The node models of a document of models, its errors named by `path`.
pub fn models(xml: &str, path: &str) -> Result<bt_xml::Models, Errors> {
    bt_xml::Models::read(xml)
        .map_err(|errors| Errors(errors.iter().map(|e| format!("{path}:{e}")).collect()))
}

/// The file as BehaviorTree.CPP v4 XML, with a `<TreeNodesModel>`, for
/// Groot2 and BT.CPP; `main` names the `main_tree_to_execute` (the first
/// tree without it). Every refusal of the file is reported at once.
pub fn export(text: &str, path: &str, main: Option<&str>) -> Result<String, Errors> {
    check(text, path)?;
    let parsed = bt_grammar::parse(text);
    let options = bt_xml::ExportOptions {
        main: main.map(str::to_owned),
    };
    bt_xml::export_with(&parsed.file, text, &options)
        .map_err(|errors| Errors(errors.iter().map(|e| format!("{path}:{e}")).collect()))
}

/// The names of the file's trees, in source order.
pub fn tree_names(text: &str, path: &str) -> Result<Vec<String>, Errors> {
    check(text, path)?;
    let parsed = bt_grammar::parse(text);
    Ok(parsed
        .file
        .trees
        .iter()
        .map(|t| t.name.text.clone())
        .collect())
}

/// How `render` draws a tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// The indented tree.
    Text,
    /// Graphviz DOT.
    Dot,
    /// A Mermaid flowchart.
    Mermaid,
}

/// The file's trees drawn in `format`: all of them as one drawing, each
/// tree once and a `subtree` of another tree of the file as a reference to
/// it; or, with `only`, the tree of that name alone, its subtrees drawn
/// inside it.
pub fn render(
    text: &str,
    path: &str,
    format: Format,
    only: Option<&str>,
) -> Result<String, Errors> {
    use bt_runtime::render;
    let trees = bt_codegen::describe(text, path).map_err(Errors)?;
    if let Some(name) = only {
        let Some((_, nodes)) = trees.iter().find(|(n, _)| n == name) else {
            return Err(Errors(vec![format!("{path} has no tree named `{name}`")]));
        };
        let infos = infos(nodes);
        return Ok(match format {
            Format::Text => render::text(&infos).to_string(),
            Format::Dot => render::dot(&infos).to_string(),
            Format::Mermaid => render::mermaid(&infos).to_string(),
        });
    }
    let infos: Vec<Vec<NodeInfo<'_>>> = trees.iter().map(|(_, nodes)| infos(nodes)).collect();
    let all: Vec<&[NodeInfo<'_>]> = infos.iter().map(Vec::as_slice).collect();
    Ok(match format {
        Format::Text => render::text_file(&all).to_string(),
        Format::Dot => render::dot_file(&all).to_string(),
        Format::Mermaid => render::mermaid_file(&all).to_string(),
    })
}

/// The runtime's metadata for described nodes, borrowing their strings.
fn infos(nodes: &[bt_codegen::NodeDescription]) -> Vec<NodeInfo<'_>> {
    nodes
        .iter()
        .enumerate()
        .map(|(id, n)| NodeInfo {
            id,
            kind: n.kind,
            label: &n.label,
            labelled: n.labelled,
            parent: n.parent,
            arm: n.arm.as_deref(),
            type_name: n.type_name.as_deref(),
            line: n.line,
            tree: &n.tree,
        })
        .collect()
}
