//! The code generator behind the `bt!` macro, as a plain library on
//! `proc_macro2`, so it can be tested and benchmarked without rustc.
//!
//! The phases, each in its own module: [`SourceMap::render`] turns tokens into
//! text while remembering every token's byte range; `bt_grammar` parses and
//! validates the text; `lower` numbers the nodes and takes each Rust fragment
//! back as the user's own tokens; `emit` writes the tree's struct and code.
//!
//! ```
//! let tokens: proc_macro2::TokenStream =
//!     "tree Guard(ctx: World) { fallback { condition(ctx.safe) action(ctx.hide()) } }".parse().unwrap();
//! let rust = bt_codegen::expand(tokens).to_string();
//! assert!(rust.contains("struct Guard"));
//! assert!(!rust.contains("compile_error"));
//! ```

mod diagnostics;
mod emit;
mod file_source;
mod generics;
mod limits;
mod lints;
mod lower;
mod source_map;

pub use source_map::{Source, SourceMap};

pub mod crate_path;

use crate::crate_path::PRIVATE;
use proc_macro2::TokenStream;

/// Expands the body of a `bt! { ... }` invocation into Rust items.
///
/// Never panics on user input: every mistake becomes a `compile_error!` at
/// the offending tokens, and each tree with a mistake still gets its struct
/// and API as a stub, so the rest of the user's code type-checks.
pub fn expand(input: TokenStream) -> TokenStream {
    if let Err(e) = limits::check_depth(&input) {
        return e.to_compile_error();
    }
    let map = SourceMap::render(input.clone());
    generate(&map, Some(&input)).into_tokens()
}

/// Expands `bt_file!("path")`: the trees of a `.bt` file, the path relative
/// to `manifest_dir` (the crate's `CARGO_MANIFEST_DIR`). Errors name the
/// file, line and column and show the line; the output includes the file
/// with `include_str!`, so cargo rebuilds when it changes.
pub fn expand_file(input: TokenStream, manifest_dir: &std::path::Path) -> TokenStream {
    expand_file_allowing(input, manifest_dir, &[])
}

/// [`expand_file`] with the lints `allowed` silenced in every tree of the
/// file: `bt_file!("f.bt", allow(never_returns))`, for a file (an import)
/// that cannot say it itself.
pub fn expand_file_allowing(
    input: TokenStream,
    manifest_dir: &std::path::Path,
    allowed: &[String],
) -> TokenStream {
    match file_source::FileSource::open(input, manifest_dir) {
        Ok(file) => {
            let mut out = generate_allowing(&file, None, allowed).into_tokens();
            out.extend(file.track());
            out
        }
        Err(e) => e.to_compile_error(),
    }
}

/// Expands the trees of a `.bt` file's `text` (shown in messages as `path`)
/// outside any macro: what `btc expand` prints and a build script writes.
/// Errors are `compile_error!`s in the output, as with the macro.
pub fn expand_text(text: &str, path: &str) -> TokenStream {
    generate(&file_source::FileSource::from_text(path, text), None).into_tokens()
}

/// The trees of a `.bt` file's `text` as Rust items, or every error in it,
/// each formatted as `check_text` formats them: one run of the pipeline for
/// what `btc expand` and build scripts need.
pub fn expand_checked(text: &str, path: &str) -> Result<TokenStream, Vec<String>> {
    let out = generate(&file_source::FileSource::from_text(path, text), None);
    if out.errors.is_empty() {
        Ok(out.items)
    } else {
        Err(out.messages())
    }
}

/// Every error in a `.bt` file's `text`, each formatted as rustc formats
/// errors (`path:line:col`, the line, carets), for `btc check`. Only what
/// the macro itself checks; Rust type errors need rustc.
pub fn check_text(text: &str, path: &str) -> Vec<String> {
    generate(&file_source::FileSource::from_text(path, text), None).messages()
}

/// The names of the lints, for the macros' `allow(..)`.
pub fn lint_names() -> impl Iterator<Item = &'static str> {
    bt_grammar::LINTS.iter().map(|l| l.name)
}

/// The lints' warnings for a `.bt` file's `text`, each formatted as
/// [`check_text`] formats errors.
pub fn warnings_text(text: &str, path: &str) -> Vec<String> {
    generate(&file_source::FileSource::from_text(path, text), None).warnings
}

/// One node of a tree described without compiling it: what `btc render`
/// and exporters need.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeDescription {
    /// The node's kind.
    pub kind: bt_nodes::NodeKind,
    /// The label.
    pub label: String,
    /// Whether the label is the user's.
    pub labelled: bool,
    /// The parent's index.
    pub parent: Option<usize>,
    /// For a `switch` arm's node, the arm's pattern with its guard.
    pub arm: Option<String>,
    /// For a custom control or decorator, its type's name.
    pub type_name: Option<String>,
    /// The 1-based source line.
    pub line: u32,
    /// The name of the tree whose source defines the node.
    pub tree: String,
}

/// The nodes of every tree in a `.bt` file's `text`, numbered as the
/// compiled trees number them (subtrees of the same file spliced after the
/// tree's own nodes), or the file's errors.
pub fn describe(
    text: &str,
    path: &str,
) -> Result<Vec<(String, Vec<NodeDescription>)>, Vec<String>> {
    let generated = generate(&file_source::FileSource::from_text(path, text), None);
    if !generated.errors.is_empty() {
        return Err(generated.messages());
    }
    let own: std::collections::HashMap<String, &lower::Tree> = generated
        .trees
        .iter()
        .map(|t| (t.name.to_string(), t))
        .collect();
    let mut out = Vec::new();
    for tree in &generated.trees {
        let (name, mut nodes) = (tree.name.to_string(), Vec::new());
        splice(&own, &name, None, &mut nodes, 0);
        out.push((name, nodes));
    }
    Ok(out)
}

/// Appends `name`'s nodes, then its subtrees' (those of the same file),
/// as the runtime's `Nodes` does at compile time.
fn splice(
    trees: &std::collections::HashMap<String, &lower::Tree>,
    name: &str,
    parent: Option<usize>,
    out: &mut Vec<NodeDescription>,
    depth: usize,
) {
    let Some(tree) = trees.get(name) else { return };
    let base = out.len();
    for n in &tree.nodes {
        out.push(NodeDescription {
            kind: emit::kind_of(&n.kind),
            label: n.label.clone(),
            labelled: n.labelled,
            parent: n.parent.map(|p| p + base).or(parent),
            arm: n.arm.clone(),
            type_name: emit::type_name(&n.kind),
            line: n.line,
            tree: name.to_owned(),
        });
    }
    // Cycles are errors before this point; the depth bound is a backstop.
    if depth > 64 {
        return;
    }
    for n in tree.subtrees() {
        if let lower::Kind::Subtree { tree: path, .. } = &n.kind {
            let sub = path.to_string().replace(' ', "");
            splice(trees, &sub, Some(n.id + base), out, depth + 1);
        }
    }
}

/// What the pipeline produced: the items (each tree, or a stub for a tree
/// with errors), the errors as values, and the lowered trees.
struct Generated {
    items: TokenStream,
    errors: Vec<syn::Error>,
    /// The lints' warnings, as `btc check` prints them.
    warnings: Vec<String>,
    trees: Vec<lower::Tree>,
}

impl Generated {
    /// The items followed by one `compile_error!` per error: what a macro
    /// expands to.
    fn into_tokens(self) -> TokenStream {
        let mut out = self.items;
        out.extend(self.errors.iter().map(syn::Error::to_compile_error));
        out
    }

    /// Each error's message.
    fn messages(&self) -> Vec<String> {
        self.errors.iter().map(ToString::to_string).collect()
    }
}

/// Parses, lowers and emits every tree of `source`; `tokens` are the macro's
/// input, scanned for tree headers when the text does not parse at all.
fn generate(source: &dyn Source, tokens: Option<&TokenStream>) -> Generated {
    generate_allowing(source, tokens, &[])
}

/// [`generate`], the lints `allowed` silenced in every tree.
fn generate_allowing(
    source: &dyn Source,
    tokens: Option<&TokenStream>,
    allowed: &[String],
) -> Generated {
    let parsed = bt_grammar::parse(source.text());
    let mut errors: Vec<syn::Error> = parsed
        .errors
        .iter()
        .map(|e| diagnostics::error(source, e))
        .collect();
    let mut out = TokenStream::new();
    let mut trees = Vec::new();
    let stub = |tree| {
        diagnostics::Header::of(source, tree)
            .map(|h| diagnostics::stub(&h))
            .unwrap_or_default()
    };
    let mut names = std::collections::HashSet::new();
    let mut warnings = Vec::new();
    for tree in &parsed.file.trees {
        // A second tree of one name is an error already; emitting it too
        // would add rustc's "defined multiple times".
        if !names.insert(tree.name.text.as_str()) {
            continue;
        }
        let lowered = tree
            .root
            .as_ref()
            .map(|root| lower::lower(tree, root, source));
        match lowered {
            Some(Ok(t)) => {
                out.extend(emit::tree(&t));
                let report = lints::report(tree, allowed);
                out.extend(typed_lints(source, &t, &report));
                trees.push(t);
                out.extend(findings(source, report.known, &mut errors, &mut warnings));
            }
            Some(Err(e)) => {
                errors.extend(e);
                out.extend(stub(tree));
            }
            None => out.extend(stub(tree)),
        }
    }
    // A syntax error leaves no trees: find their headers in the tokens, so
    // the code that uses them does not fail too.
    if let (true, Some(tokens)) = (parsed.file.trees.is_empty(), tokens) {
        for header in diagnostics::Header::scan(tokens) {
            out.extend(diagnostics::stub(&header));
        }
    }
    Generated {
        items: out,
        errors,
        warnings,
        trees,
    }
}

/// The lints found without types: a denied one is an error, any other a
/// warning, whose code is returned (and whose text `warnings` gets).
fn findings(
    source: &dyn Source,
    known: Vec<lints::Finding>,
    errors: &mut Vec<syn::Error>,
    warnings: &mut Vec<String>,
) -> TokenStream {
    let mut out = TokenStream::new();
    for f in known {
        let message = format!(
            "bt::{}: {} (`#[allow({})]` on the node or the tree silences it)",
            f.lint.name, f.message, f.lint.name
        );
        if f.lint.deny {
            errors.push(source.error(f.span, &message));
        } else {
            out.extend(warning(source, &f, &message));
            warnings.push(source.error(f.span, &message).to_string());
        }
    }
    out
}

/// A lint's warning as rustc shows one on stable: the use, at the node, of
/// a deprecated constant named after the lint, its note the message.
fn warning(source: &dyn Source, f: &lints::Finding, message: &str) -> TokenStream {
    let span = source.span_at(f.span.start);
    let note = source.error(f.span, message).to_string();
    let name = proc_macro2::Ident::new(f.lint.name, span);
    quote::quote_spanned! {span=>
        const _: () = {
            #[deprecated(note = #note)]
            #[allow(non_upper_case_globals)]
            const #name: () = ();
            #name
        };
    }
}

/// The lints that depend on the actions' types: one constant runs the
/// analysis over them, and each site calls a function that is deprecated
/// only when the analysis found its mistake, or panics for an error lint.
/// A tree generic over types cannot name its actions in a constant; its
/// lints are those the text decides.
fn typed_lints(source: &dyn Source, tree: &lower::Tree, report: &lints::Report) -> TokenStream {
    use bt_nodes::analysis::RECORD;
    use quote::{format_ident, quote, quote_spanned};
    let n = tree.nodes.len();
    if report.sites.is_empty()
        || tree.generics.has_types
        || tree.generics.carries()
        || n != report.shape.len() / RECORD
    {
        return TokenStream::new();
    }
    let windows = lint_windows(tree, report);
    let constants = (windows.iter()).map(|&(root, end)| lint_constant(tree, report, root, end));
    let sites = report.sites.iter().map(|site| {
        let span = source.span_at(site.span.start);
        let &(root, _) = (windows.iter())
            .find(|(root, end)| (*root..*end).contains(&site.node))
            .expect("every site is in a window");
        let lints = format_ident!("__BT_LINTS_{}", root);
        let node = proc_macro2::Literal::usize_unsuffixed(site.node - root);
        let bit = proc_macro2::Literal::u8_unsuffixed(site.bit);
        let found = quote!(#lints[#node] & #bit != 0);
        let lint = format_ident!("{}", site.lint.name, span = span);
        let message = format!(
            "bt::{0}: {1} (`#[allow({0})]` on the node or the tree silences it)",
            site.lint.name,
            typed_message(site.bit)
        );
        let note = source.error(site.span, &message).to_string();
        if site.lint.deny {
            // The note is the panic's format string: its braces are text.
            let note = note.replace('{', "{{").replace('}', "}}");
            quote_spanned!(span=> if #found { ::core::panic!(#note) })
        } else if note != message {
            // A `.bt` file's node has no span of its own: the note says where.
            quote_spanned! {span=> {
                struct __BtLint<const FOUND: bool>;
                #[allow(dead_code)]
                impl __BtLint<true> {
                    #[deprecated(note = #note)]
                    const fn #lint() {}
                }
                #[allow(dead_code)]
                impl __BtLint<false> {
                    const fn #lint() {}
                }
                __BtLint::<{ #found }>::#lint();
            }}
        } else {
            quote_spanned!(span=> __bt::Lint::<{ #found }>::#lint();)
        }
    });
    quote! {
        const _: () = {
            use #PRIVATE as __bt;
            #(#constants)*
            #(#sites)*
        };
    }
}

/// The constant that runs the lint analysis over the subtree `root..end`
/// (pre-order), the actions it asks the types of numbered from its first.
fn lint_constant(
    tree: &lower::Tree,
    report: &lints::Report,
    root: usize,
    end: usize,
) -> TokenStream {
    use bt_nodes::analysis::RECORD;
    use quote::{format_ident, quote};
    let name = &tree.name;
    let actions: Vec<usize> = (report.actions.iter().copied())
        .filter(|a| (root..end).contains(a))
        .collect();
    let first = report.actions.iter().position(|&a| a >= root).unwrap_or(0);
    let mut shape = report.shape[root * RECORD..end * RECORD].to_vec();
    bt_nodes::analysis::renumber_actions(&mut shape, first);
    let typed = tree.typed_actions();
    let actions = actions.iter().map(|&id| match typed[id] {
        Some(n) => {
            let (types, bit) = emit::action_bit(n);
            quote!(#name::#types.results(#bit))
        }
        None => quote!(15),
    });
    let shape = proc_macro2::Literal::byte_string(&shape);
    let lints = format_ident!("__BT_LINTS_{}", root);
    let n = proc_macro2::Literal::usize_unsuffixed(end - root);
    quote!(const #lints: [u8; #n] = __bt::findings::<#n>(#shape, &[#(#actions),*]);)
}

/// The parts of the tree the typed lint sites depend on, as pre-order
/// ranges `(root, end)`: the analysis works bottom-up, so a site's finding
/// depends only on its node's subtree (its parent's, for a child found never
/// ticked). Each range is such a subtree not inside another, analysed by a
/// constant of its own: rustc evaluates constants slowly, and the sites of
/// a large tree are few and in small parts of it.
fn lint_windows(tree: &lower::Tree, report: &lints::Report) -> Vec<(usize, usize)> {
    let mut roots: Vec<usize> = (report.sites.iter())
        .map(|site| match site.bit {
            bt_nodes::analysis::UNREACHABLE => tree.nodes[site.node].parent.unwrap_or(0),
            _ => site.node,
        })
        .collect();
    roots.sort_unstable();
    roots.dedup();
    let mut windows: Vec<(usize, usize)> = Vec::new();
    for root in roots {
        // In pre-order, a root inside the last window belongs to it.
        if windows.last().is_none_or(|&(_, last)| root >= last) {
            windows.push((root, tree.subtree_end(root)));
        }
    }
    windows
}

/// The message of a lint found through the leaves' types, for `.bt` files
/// and error lints (the runtime's `Lint` carries the same words).
fn typed_message(bit: u8) -> &'static str {
    use bt_nodes::analysis as a;
    match bit {
        a::UNREACHABLE => {
            "this child is never ticked: given the types its leaves return, a child before it never lets its sequence or fallback go on"
        }
        a::NEVER_RETURNS => {
            "`tick()` may never return: given the types its leaves return, this loop's child can never be running, and the loop goes round again within the tick until the child stops it; tick the tree with `tick_exactly_once()` or give the loop a count"
        }
        a::INERT_TIMEOUT | a::INERT_HOOK => {
            "this never acts: given the types its leaves return, the node it is on can never be running, so a `timeout` never fires and an `#[on_halted]` never runs"
        }
        a::UNMEETABLE_SUCCESS | a::UNMEETABLE_FAILURE => {
            "given the types its leaves return, fewer of this `parallel`'s children can succeed, or fail, than its threshold asks"
        }
        _ => {
            "given the types its leaves return, more than one child of this `reactive_sequence` can be running: each tick starts again from its first child, so a running child is halted only after an earlier one has returned running in its place (semantics RSEQ-2); keep one child that runs, or use `sequence`"
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn generated_code_names_the_runtime_of_its_own_version() {
        let rust = super::expand_text("tree T(c: C) { always_success }", "t.bt").to_string();
        let module = format!("__private_{}", env!("CARGO_PKG_VERSION").replace('.', "_"));
        assert_eq!(crate::crate_path::private_module(), module);
        assert!(rust.contains(&module), "{rust}");
        assert!(!rust.contains("__private ::"), "{rust}");
    }
}
