//! BT.CPP v4 XML to the DSL: read the document, check it as BT.CPP would,
//! map keys and types, and write the `.bt` and Rust texts.

mod analyze;
mod builtins;
mod depth;
mod emit_bt;
mod emit_rust;
mod ir;
mod model;
mod read;
mod rustify;
mod types;

use crate::error::{Errors, Pos, XmlError};
use crate::{ImportOptions, Imported};
pub(crate) use model::LeafDecl;
use roxmltree::{Document, Node as X, ParsingOptions};
use std::collections::{BTreeMap, BTreeSet};

/// The most XML nodes a document may have: far beyond any tree, and a bound
/// on the work a hostile input can cause.
const MAX_XML_NODES: u32 = 1_000_000;

/// Whether `id` is a node BT.CPP builds in (a leaf ID must not be one).
pub fn is_builtin(id: &str) -> bool {
    id == "SubTree" || builtins::builtin(id).is_some()
}

/// The `<TreeNodesModel>` entries of a document of models.
pub fn read_models(xml: &str) -> Result<BTreeMap<String, LeafDecl>, Vec<XmlError>> {
    let mut errors = Errors::default();
    let Some(doc) = parse(xml, &mut errors) else {
        return errors.finish(BTreeMap::new());
    };
    let pos = positions(&doc);
    let root = doc.root_element();
    let mut decls = BTreeMap::new();
    for model in root.children().filter(|c| c.has_tag_name("TreeNodesModel")) {
        model::read(model, &pos, &mut decls, &mut errors);
    }
    if decls.is_empty() && errors.len() == 0 {
        errors.push(
            pos(root.range().start),
            "the document has no <TreeNodesModel> entries",
        );
    }
    errors.finish(decls)
}

/// Imports `xml` with the names of `opts`, the leaves it does not model
/// taken from `models`. An `<include>` is an error: it needs a file's
/// location, which [`import_file`] has.
pub fn import(
    xml: &str,
    models: &crate::Models,
    opts: &ImportOptions,
) -> Result<Imported, Vec<XmlError>> {
    let sources = [Source {
        path: None,
        text: xml.to_owned(),
    }];
    import_sources(&sources, false, models, opts)
}

/// Imports the file at `path` and the files its `<include path=".."/>`
/// elements name, each relative to the file that includes it, as
/// BehaviorTree.CPP resolves them; every error names its file.
pub fn import_file(
    path: &std::path::Path,
    models: &crate::Models,
    opts: &ImportOptions,
) -> Result<Imported, Vec<XmlError>> {
    let mut errors = Errors::default();
    let sources = load(path, &mut errors);
    if errors.len() > 0 {
        return errors.finish(Imported::default());
    }
    import_sources(&sources, true, models, opts)
}

/// One document to import.
struct Source {
    /// Its file, when imported from files.
    path: Option<std::path::PathBuf>,
    text: String,
}

/// The most files one import reads through `<include>`.
const MAX_FILES: usize = 256;

/// The file at `path` and every file its includes reach, in the order
/// they are first included; a file included twice is read once.
fn load(path: &std::path::Path, errors: &mut Errors) -> Vec<Source> {
    let mut out: Vec<Source> = Vec::new();
    let mut seen = BTreeSet::new();
    // Each file to read, with the include that names it: (file index, offset).
    let mut queue = std::collections::VecDeque::from([(path.to_path_buf(), None)]);
    while let Some((file, from)) = queue.pop_front() {
        let key = std::fs::canonicalize(&file).unwrap_or_else(|_| file.clone());
        if !seen.insert(key) {
            continue;
        }
        let fail = |errors: &mut Errors, message: String| {
            let (pos, at) = match from {
                Some((i, offset)) => {
                    let s: &Source = &out[i];
                    (Pos::of(&s.text, offset), s.path.as_deref())
                }
                None => (Pos::default(), Some(file.as_path())),
            };
            let before = errors.len();
            errors.push(pos, message);
            errors.in_file(before, at);
        };
        if out.len() == MAX_FILES {
            fail(errors, format!("more than {MAX_FILES} files are included"));
            break;
        }
        let text = match std::fs::read_to_string(&file) {
            Ok(t) => t,
            Err(e) => {
                fail(errors, format!("cannot read `{}`: {e}", file.display()));
                continue;
            }
        };
        let before = errors.len();
        if let Some(doc) = parse(&text, errors) {
            let dir = file.parent().unwrap_or(std::path::Path::new(""));
            let pos = positions(&doc);
            for inc in doc
                .root_element()
                .children()
                .filter(|c| c.has_tag_name("include"))
            {
                let at = pos(inc.range().start);
                if inc.attribute("ros_pkg").is_some() {
                    errors.push(at, "<include ros_pkg=\"..\"> needs ROS to find the package; give a `path` relative to this file instead");
                    continue;
                }
                match inc.attribute("path") {
                    Some(p) => queue.push_back((dir.join(p), Some((out.len(), inc.range().start)))),
                    None => errors.push(at, "<include> needs a `path`"),
                }
            }
        }
        errors.in_file(before, Some(&file));
        out.push(Source {
            path: Some(file),
            text,
        });
    }
    out
}

/// Imports the documents of `sources`, the first the main one; `files`
/// says whether their includes were read (else an `<include>` is an error).
fn import_sources(
    sources: &[Source],
    files: bool,
    models: &crate::Models,
    opts: &ImportOptions,
) -> Result<Imported, Vec<XmlError>> {
    let mut errors = Errors::default();
    check_options(opts, &mut errors);
    let mut docs = Vec::new();
    for s in sources {
        let before = errors.len();
        let doc = parse(&s.text, &mut errors);
        errors.in_file(before, s.path.as_deref());
        docs.extend(doc.map(|d| (s.path.as_deref(), d)));
    }
    if docs.len() < sources.len() {
        return errors.finish(Imported::default());
    }
    let (mut parts, main_attr) = read_roots(&docs, files, &mut errors);
    if errors.len() > 0 {
        return errors.finish(Imported::default());
    }
    for (id, decl) in models.decls() {
        parts
            .decls
            .entry(id.clone())
            .or_insert_with(|| decl.clone());
    }
    let (trees, decls, errors) = read_trees(&docs, parts, main_attr, errors);
    if errors.len() > 0 {
        return errors.finish(Imported::default());
    }
    emit(opts, trees, &decls, errors)
}

/// A parsed document and the file it came from.
type Doc<'p, 'input> = (Option<&'p std::path::Path>, Document<'input>);

/// Every document's `<root>`: its trees (unread) and models, and the main
/// document's `main_tree_to_execute`.
fn read_roots<'a, 'input>(
    docs: &'a [Doc<'_, 'input>],
    files: bool,
    errors: &mut Errors,
) -> (RootParts<'a, 'input>, Option<(String, Pos)>) {
    let mut parts = RootParts {
        decls: BTreeMap::new(),
        trees: Vec::new(),
        ids: BTreeSet::new(),
    };
    let mut main_attr = None;
    for (i, (path, doc)) in docs.iter().enumerate() {
        let before = errors.len();
        let pos = positions(doc);
        let root = doc.root_element();
        if root.tag_name().name() != "root" {
            errors.push(
                pos(root.range().start),
                format!(
                    "expected <root BTCPP_format=\"4\">, found <{}>",
                    root.tag_name().name()
                ),
            );
        } else {
            // An included document's `main_tree_to_execute` is not the import's.
            let main = root_attributes(root, &pos, errors);
            if i == 0 {
                main_attr = main;
            }
            parts.read(i, root, &pos, files, errors);
        }
        errors.in_file(before, *path);
    }
    (parts, main_attr)
}

/// Reads every `<BehaviorTree>` of `parts`, the main one first; returns
/// them with the models they use and the errors so far.
fn read_trees(
    docs: &[Doc<'_, '_>],
    parts: RootParts<'_, '_>,
    main_attr: Option<(String, Pos)>,
    mut errors: Errors,
) -> (Vec<ir::Tree>, BTreeMap<String, model::LeafDecl>, Errors) {
    if parts.trees.is_empty() {
        let before = errors.len();
        errors.push(
            positions(&docs[0].1)(docs[0].1.root_element().range().start),
            "the document has no <BehaviorTree>",
        );
        errors.in_file(before, docs[0].0);
    }
    let mut reader = read::Reader::new(&docs[0].1, parts.decls, parts.ids, errors);
    let mut trees: Vec<ir::Tree> = Vec::new();
    for (i, (path, doc)) in docs.iter().enumerate() {
        reader.move_to(doc);
        let before = reader.errors.len();
        for (_, e, id, d) in parts.trees.iter().filter(|t| t.0 == i) {
            trees.push(reader.tree(*e, id.clone(), d.clone()));
        }
        reader.errors.in_file(before, *path);
    }
    let read::Reader {
        decls, mut errors, ..
    } = reader;
    let before = errors.len();
    main_first(&mut trees, main_attr, &mut errors);
    errors.in_file(before, docs[0].0);
    (trees, decls, errors)
}

/// The line and column of a byte offset of `doc`'s text.
fn positions<'d>(doc: &'d Document<'_>) -> impl Fn(usize) -> Pos + 'd {
    |offset| {
        let p = doc.text_pos_at(offset);
        Pos {
            line: p.row,
            column: p.col,
        }
    }
}

/// The parsed document; `None` after an error. Nesting is checked before
/// parsing, so a hostile input cannot make the parser recurse deeply.
fn parse<'x>(xml: &'x str, errors: &mut Errors) -> Option<Document<'x>> {
    if let Some(at) = depth::too_deep(xml) {
        let message = format!(
            "elements are nested more than {} deep; split the tree into subtrees",
            depth::MAX_NESTING
        );
        errors.push(Pos::of(xml, at), message);
        return None;
    }
    let options = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_XML_NODES,
    };
    match Document::parse_with_options(xml, options) {
        Ok(doc) => Some(doc),
        Err(e) => {
            let p = e.pos();
            errors.push(
                Pos {
                    line: p.row,
                    column: p.col,
                },
                format!("malformed XML: {e}"),
            );
            None
        }
    }
}

/// What `<root>`'s children declare.
struct RootParts<'a, 'input> {
    /// The leaves of `<TreeNodesModel>`.
    decls: BTreeMap<String, model::LeafDecl>,
    /// Each `<BehaviorTree>` with its document's index, its ID and the doc
    /// comments before it.
    trees: Vec<(usize, X<'a, 'input>, String, Vec<String>)>,
    /// The trees' IDs.
    ids: BTreeSet<String>,
}

impl<'a, 'input> RootParts<'a, 'input> {
    /// Reads the `<root>` of document `doc`: its trees (still unread) and
    /// its model. `<include>`s were read already when `files`.
    fn read(
        &mut self,
        doc: usize,
        root: X<'a, 'input>,
        pos: &dyn Fn(usize) -> Pos,
        files: bool,
        errors: &mut Errors,
    ) {
        // The comments right before a tree document it; a blank line or any
        // other element in between cuts them off.
        let mut docs = Vec::new();
        for child in root.children() {
            if child.is_comment() {
                let text = child.text().unwrap_or("");
                docs.extend(text.trim().lines().map(|l| format!(" {}", l.trim())));
                continue;
            }
            if child.is_text() {
                if child.text().is_some_and(|t| t.matches('\n').count() > 1) {
                    docs.clear();
                }
                continue;
            }
            if !child.is_element() {
                continue;
            }
            let at = pos(child.range().start);
            match child.tag_name().name() {
            "BehaviorTree" => self.tree(doc, child, at, std::mem::take(&mut docs), errors),
            "TreeNodesModel" => model::read(child, pos, &mut self.decls, errors),
            "include" if files => {}
            "include" => errors.push(at, "<include> needs the file's location: import the file itself (`btc import FILE`, `bt_xml::import_file`)"),
            other => errors.push(at, format!("unknown element <{other}> in <root>; expected <BehaviorTree> or <TreeNodesModel>")),
        }
            docs.clear();
        }
    }
}

impl<'a, 'input> RootParts<'a, 'input> {
    /// Records a `<BehaviorTree>`, whose ID names a DSL tree: a Rust
    /// identifier, unique in the document.
    fn tree(
        &mut self,
        doc: usize,
        e: X<'a, 'input>,
        at: Pos,
        docs: Vec<String>,
        errors: &mut Errors,
    ) {
        match e.attribute("ID") {
            Some(id) if !crate::names::is_ident(id) || crate::names::is_keyword(id) => {
                errors.push(
                    at,
                    format!(
                        "tree ID `{id}` is not a Rust identifier, which a DSL tree's name must be"
                    ),
                );
            }
            Some(id) if !self.ids.insert(id.to_owned()) => {
                errors.push(at, format!("two trees have the ID `{id}`"));
            }
            Some(id) => self.trees.push((doc, e, id.to_owned(), docs)),
            None => errors.push(at, "<BehaviorTree> needs an `ID`"),
        }
    }
}

/// Moves the main tree first: export makes the first tree the main one.
fn main_first(trees: &mut Vec<ir::Tree>, main_attr: Option<(String, Pos)>, errors: &mut Errors) {
    let main = match &main_attr {
        Some((name, at)) => match trees.iter().position(|t| &t.id == name) {
            Some(i) => i,
            None => {
                errors.push(*at, format!("`main_tree_to_execute=\"{name}\"`: there is no <BehaviorTree ID=\"{name}\">"));
                0
            }
        },
        None => 0,
    };
    if main > 0 {
        let t = trees.remove(main);
        trees.insert(0, t);
    }
}

/// Analyses trees read without errors and writes the `.bt` and Rust texts.
fn emit(
    opts: &ImportOptions,
    mut trees: Vec<ir::Tree>,
    decls: &BTreeMap<String, model::LeafDecl>,
    mut errors: Errors,
) -> Result<Imported, Vec<XmlError>> {
    let (used, customs, timed) = used_leaves(&trees);
    let Some(analysis) = analyze::analyze(&mut trees, &used, decls, &mut errors) else {
        return errors.finish(Imported::default());
    };
    let mut emitter = emit_bt::Emitter::new(opts, decls, &analysis, &mut errors);
    emitter
        .out
        .push_str("// Generated by bt_xml from BehaviorTree.CPP XML.\n");
    for (i, t) in trees.iter().enumerate() {
        emitter.out.push('\n');
        emitter.tree(i, t);
    }
    let bt = std::mem::take(&mut emitter.out);
    let origins = std::mem::take(&mut emitter.origins);
    let rust = emit_rust::rust(opts, decls, &used, &customs, &analysis, timed);
    errors.finish(Imported { bt, rust, origins })
}

fn check_options(opts: &ImportOptions, errors: &mut Errors) {
    for (what, name) in [
        ("binding", &opts.binding),
        ("context", &opts.context),
        ("trait_name", &opts.trait_name),
    ] {
        if !crate::names::is_ident(name) || crate::names::is_keyword(name) {
            errors.push(
                Pos { line: 1, column: 1 },
                format!("ImportOptions::{what} `{name}` is not a Rust identifier"),
            );
        }
    }
}

/// Checks `<root>`'s attributes; returns `main_tree_to_execute`.
fn root_attributes(
    root: X<'_, '_>,
    pos: &dyn Fn(usize) -> Pos,
    errors: &mut Errors,
) -> Option<(String, Pos)> {
    let mut main = None;
    for a in root.attributes() {
        let at = pos(a.range().start);
        match a.name() {
            "BTCPP_format" if a.value().trim() == "4" => {}
            "BTCPP_format" => errors.push(at, format!("`BTCPP_format=\"{}\"`: only BehaviorTree.CPP's version 4 format can be imported", a.value())),
            "main_tree_to_execute" => main = Some((a.value().to_owned(), at)),
            other => errors.push(at, format!("<root> has no attribute `{other}`")),
        }
    }
    main
}

/// Whether a built-in's DSL head names a kind that reads the clock: one
/// with a duration among its parameters (`delay`, `timeout`, `sleep`).
fn is_timed(head: &str) -> bool {
    let keyword = head.split('(').next().unwrap_or(head);
    bt_nodes::NodeKind::from_keyword(keyword).is_some_and(|k| {
        k.info()
            .params
            .iter()
            .any(|p| p.kind == bt_nodes::ParamKind::Duration)
    })
}

/// The leaf and hook IDs the trees use, then the custom nodes' IDs, each in
/// first-use order, and whether any node is timed.
fn used_leaves(trees: &[ir::Tree]) -> (Vec<String>, Vec<String>, bool) {
    let mut used = Vec::new();
    let mut customs = Vec::new();
    let mut timed = false;
    let mut stack: Vec<&ir::Node> = trees.iter().filter_map(|t| t.root.as_ref()).rev().collect();
    while let Some(n) = stack.pop() {
        for h in &n.hooks {
            if let ir::HookBody::Call { id, .. } = &h.body
                && !used.contains(id)
            {
                used.push(id.clone());
            }
        }
        match &n.kind {
            ir::Kind::Leaf { id, .. } if !used.contains(id) => used.push(id.clone()),
            ir::Kind::Custom { id, .. } if !customs.contains(id) => customs.push(id.clone()),
            ir::Kind::Branch { head, .. } | ir::Kind::Builtin(head) if is_timed(head) => {
                timed = true
            }
            _ => {}
        }
        stack.extend(n.children().iter().rev());
    }
    (used, customs, timed)
}
