//! Test helpers: XML trees compared structurally, DSL trees compared
//! modulo spans.

#![allow(dead_code)]

use std::collections::BTreeMap;

/// A model entry's ports: name, direction, type.
pub type Ports = Vec<(String, String, Option<String>)>;

/// A BT.CPP document reduced to what must survive a round trip.
#[derive(Debug)]
pub struct Doc {
    /// `main_tree_to_execute`, or the first tree.
    pub main: String,
    /// Trees by ID.
    pub trees: BTreeMap<String, N>,
    /// Model entries by ID: kind and `(port, direction, type)`.
    pub model: BTreeMap<String, (String, Ports)>,
    /// Port defaults by ID and port.
    pub defaults: BTreeMap<(String, String), String>,
}

/// An element: its tag (`<Action ID="X">` counts as `<X>`), attributes, children.
#[derive(Debug, Clone)]
pub struct N {
    pub tag: String,
    pub attrs: BTreeMap<String, String>,
    pub children: Vec<N>,
    pub line: u32,
}

pub fn parse(xml: &str) -> Doc {
    let doc = roxmltree::Document::parse(xml).unwrap();
    let root = doc.root_element();
    let mut trees = BTreeMap::new();
    let mut model = BTreeMap::new();
    let mut defaults = BTreeMap::new();
    let mut first = None;
    for c in root.children().filter(|c| c.is_element()) {
        match c.tag_name().name() {
            "BehaviorTree" => {
                let id = c.attribute("ID").unwrap().to_owned();
                first.get_or_insert(id.clone());
                let node = c.children().find(|n| n.is_element()).unwrap();
                trees.insert(id, element(&doc, node));
            }
            "TreeNodesModel" => {
                for e in c.children().filter(|n| n.is_element()) {
                    let id = e.attribute("ID").unwrap().to_owned();
                    let mut ports = Vec::new();
                    for p in e.children().filter(|n| n.is_element()) {
                        let name = p.attribute("name").unwrap().to_owned();
                        let ty = p
                            .attribute("type")
                            .filter(|t| *t != "BT::AnyTypeAllowed")
                            .map(str::to_owned);
                        if let Some(d) = p.attribute("default") {
                            defaults.insert((id.clone(), name.clone()), d.to_owned());
                        }
                        ports.push((name, p.tag_name().name().to_owned(), ty));
                    }
                    model.insert(id, (e.tag_name().name().to_owned(), ports));
                }
            }
            _ => {}
        }
    }
    let main = root
        .attribute("main_tree_to_execute")
        .map(str::to_owned)
        .or(first)
        .unwrap();
    Doc {
        main,
        trees,
        model,
        defaults,
    }
}

fn element(doc: &roxmltree::Document, e: roxmltree::Node) -> N {
    let mut tag = e.tag_name().name().to_owned();
    let mut attrs: BTreeMap<String, String> = e
        .attributes()
        .map(|a| (a.name().to_owned(), a.value().to_owned()))
        .collect();
    if matches!(
        tag.as_str(),
        "Action" | "Condition" | "Control" | "Decorator"
    ) {
        tag = attrs.remove("ID").unwrap();
    }
    N {
        tag,
        attrs,
        children: e
            .children()
            .filter(|c| c.is_element())
            .map(|c| element(doc, c))
            .collect(),
        line: doc.text_pos_at(e.range().start).row,
    }
}

/// A script in one spelling: no spaces, `:=` for `=`, keys without braces,
/// single quotes, `3` for `3.0`.
pub fn script(s: &str) -> String {
    let mut out: String = s
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '{' && *c != '}')
        .collect();
    out = out.replace('"', "'").replace(":=", "=");
    while let Some(i) = out.find(".0") {
        let after = out[i + 2..].chars().next();
        let before_digit = out[..i].chars().last().is_some_and(|c| c.is_ascii_digit());
        if before_digit && !after.is_some_and(|c| c.is_ascii_digit()) {
            out.replace_range(i..i + 2, "");
        } else {
            break;
        }
    }
    out
}

const SCRIPTS: &[&str] = &[
    "_failureIf",
    "_successIf",
    "_skipIf",
    "_while",
    "_onSuccess",
    "_onFailure",
    "_post",
    "_onHalted",
];

/// The built-in nodes' integer parameters.
const INTEGERS: &[&str] = &[
    "num_cycles",
    "num_attempts",
    "msec",
    "delay_msec",
    "success_count",
    "failure_count",
    "max_failures",
];

/// A port value in one spelling for its model type.
fn value(v: &str, ty: Option<&str>) -> String {
    let t = v.trim();
    match ty {
        Some("double") => t.parse::<f64>().map_or(v.to_owned(), |f| f.to_string()),
        Some("int" | "unsigned int" | "long") => {
            t.parse::<i64>().map_or(v.to_owned(), |i| i.to_string())
        }
        Some("bool") => match t {
            "1" | "true" | "TRUE" => "true".into(),
            "0" | "false" | "FALSE" => "false".into(),
            _ => v.to_owned(),
        },
        _ => v.to_owned(),
    }
}

/// Brings a node of `doc` to the spelling the comparison uses.
fn normal(n: &N, doc: &Doc, input: Option<&N>) -> N {
    let mut attrs = BTreeMap::new();
    let model = doc.model.get(&n.tag);
    if let Some((_, ports)) = model {
        for (p, _, _) in ports {
            if let Some(d) = doc.defaults.get(&(n.tag.clone(), p.clone())) {
                attrs.insert(p.clone(), d.clone());
            }
        }
    }
    for (k, v) in &n.attrs {
        attrs.insert(k.clone(), v.clone());
    }
    for (k, v) in attrs.iter_mut() {
        let ty = model
            .and_then(|(_, ports)| ports.iter().find(|p| p.0 == *k))
            .and_then(|p| p.2.as_deref());
        *v = if SCRIPTS.contains(&k.as_str()) || (k == "code" && n.tag.starts_with("Script")) {
            script(v)
        } else if v.trim() == "{=}" {
            format!("{{{k}}}")
        } else if INTEGERS.contains(&k.as_str()) {
            value(v, Some("int"))
        } else if n.tag == "RunOnce" || k == "_autoremap" {
            value(v, Some("bool"))
        } else {
            value(v, ty)
        };
    }
    // Export names every leaf; the input may not have.
    if input.is_some_and(|i| !i.attrs.contains_key("name")) {
        attrs.remove("name");
    }
    let children = n
        .children
        .iter()
        .enumerate()
        .map(|(i, c)| normal(c, doc, input.and_then(|x| x.children.get(i))))
        .collect();
    N {
        tag: n.tag.clone(),
        attrs,
        children,
        line: n.line,
    }
}

fn same_node(a: &N, b: &N, path: &str) {
    let here = format!("{path}/{}", a.tag);
    assert_eq!(a.tag, b.tag, "at {here} (input line {})", a.line);
    assert_eq!(
        a.attrs, b.attrs,
        "attributes at {here} (input line {})",
        a.line
    );
    assert_eq!(
        a.children.len(),
        b.children.len(),
        "children at {here} (input line {})",
        a.line
    );
    for (x, y) in a.children.iter().zip(&b.children) {
        same_node(x, y, &here);
    }
}

/// Asserts that `output` is `input` as BT.CPP reads it: same main tree,
/// same trees, nodes and attributes, same model ports for the leaves used.
pub fn assert_equivalent(input: &str, output: &str) {
    let a = parse(input);
    let b = parse(output);
    assert_eq!(a.main, b.main, "main tree");
    let ids_a: Vec<&String> = a.trees.keys().collect();
    let ids_b: Vec<&String> = b.trees.keys().collect();
    assert_eq!(ids_a, ids_b, "tree IDs");
    let mut used = Vec::new();
    for (id, ta) in &a.trees {
        let tb = &b.trees[id];
        // Both with the input's model, so defaults and types read alike.
        let na = normal(ta, &a, Some(ta));
        let nb = normal(tb, &a, Some(ta));
        same_node(&na, &nb, id);
        collect_tags(ta, &mut used);
    }
    for tag in used {
        if let Some(entry) = a.model.get(&tag) {
            assert_eq!(Some(entry), b.model.get(&tag), "model of `{tag}`");
        }
    }
}

fn collect_tags(n: &N, out: &mut Vec<String>) {
    out.push(n.tag.clone());
    for c in &n.children {
        collect_tags(c, out);
    }
}

/// A DSL file's trees as text without spans: labels, hooks (sorted), kinds
/// with parameters, fragments without comments and with spaces collapsed.
pub fn shape(text: &str) -> String {
    let parsed = bt_grammar::parse(text);
    assert!(parsed.errors.is_empty(), "{text}\n{:?}", parsed.errors);
    let mut out = String::new();
    for t in &parsed.file.trees {
        let docs: Vec<&str> = t.docs.iter().map(|d| d.text.as_str()).collect();
        out.push_str(&format!(
            "tree {} vis={} ({}: {}) docs={docs:?}\n",
            t.name.text,
            t.vis.is_some(),
            t.binding.text,
            t.context.text(text)
        ));
        node_shape(t.root.as_ref().unwrap(), text, 1, &mut out);
    }
    out
}

fn frag(f: bt_grammar::Span, text: &str) -> String {
    let mut s = f.text(text).to_owned();
    while let (Some(a), Some(b)) = (s.find("/*"), s.find("*/")) {
        if b < a {
            break;
        }
        s.replace_range(a..b + 2, "");
    }
    s.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace("( ", "(")
        .replace(" )", ")")
}

fn node_shape(n: &bt_grammar::Node, text: &str, depth: usize, out: &mut String) {
    use bt_grammar::NodeKind as K;
    let pad = "  ".repeat(depth);
    let mut hooks: Vec<(usize, String)> = n
        .hooks
        .iter()
        .map(|h| {
            (
                bt_grammar::HookKind::ALL
                    .iter()
                    .position(|k| *k == h.kind)
                    .unwrap(),
                format!("#[{}({})]", h.kind.name(), frag(h.expr.inner, text)),
            )
        })
        .collect();
    hooks.sort();
    let hooks: Vec<String> = hooks.into_iter().map(|h| h.1).collect();
    let label = n
        .label
        .as_ref()
        .map(|l| format!("{:?}: ", l.text))
        .unwrap_or_default();
    let kind = match &n.kind {
        K::Control(c, _) => format!("{c:?}"),
        K::Decorator(d, _) => format!("{d:?}"),
        K::Switch { expr, arms } => {
            let pats: Vec<&str> = arms.iter().map(|a| a.pattern.text(text)).collect();
            format!("switch({}) {pats:?}", frag(expr.inner, text))
        }
        K::Condition(f) => format!("condition({})", frag(f.inner, text)),
        K::Action(f) => format!("action({})", frag(f.inner, text)),
        K::Task(f) => format!("task({})", frag(f.inner, text)),
        K::CustomControl(f, _) => format!("control({})", frag(f.inner, text)),
        K::CustomDecorator(f, _) => format!("decorator({})", frag(f.inner, text)),
        K::Builtin(b) => format!("{b:?}"),
        K::Subtree { tree, place } => format!(
            "subtree({}, {:?})",
            tree.text,
            place.map(|p| frag(p.inner, text))
        ),
    };
    out.push_str(&format!("{pad}{}{label}{kind}\n", hooks.join(" ")));
    for c in n.child_nodes() {
        node_shape(c, text, depth + 1, out);
    }
}

/// A DSL file's trees without their Rust: names, labels, hook kinds, node
/// kinds with parameters, switch arms and subtrees' names (not places).
pub fn structure(text: &str) -> String {
    let parsed = bt_grammar::parse(text);
    assert!(parsed.errors.is_empty(), "{text}\n{:?}", parsed.errors);
    let mut out = String::new();
    for t in &parsed.file.trees {
        out.push_str(&format!("tree {}\n", t.name.text));
        structure_of(t.root.as_ref().unwrap(), 1, &mut out);
    }
    out
}

fn structure_of(n: &bt_grammar::Node, depth: usize, out: &mut String) {
    use bt_grammar::NodeKind as K;
    let mut hooks: Vec<&str> = n.hooks.iter().map(|h| h.kind.name()).collect();
    hooks.sort();
    let label = n
        .label
        .as_ref()
        .map(|l| format!("{:?}: ", l.text))
        .unwrap_or_default();
    let kind = match &n.kind {
        K::Control(c, _) => format!("{c:?}"),
        K::Decorator(d, _) => format!("{d:?}"),
        K::Switch { arms, .. } => format!("switch of {} arms", arms.len()),
        K::Builtin(b) => format!("{b:?}"),
        K::Subtree { tree, .. } => format!("subtree {}", tree.text),
        _ => n.keyword_text().to_owned(),
    };
    out.push_str(&format!("{}{hooks:?} {label}{kind}\n", "  ".repeat(depth)));
    for c in n.child_nodes() {
        structure_of(c, depth + 1, out);
    }
}
