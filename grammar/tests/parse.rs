//! The grammar on text: every construct parses into the right node, spans
//! land on the right bytes, and mistakes are reported where they are.

use bt_grammar::{Control, Decorator, HookKind, Node, NodeKind, Span, parse};

fn one_tree(text: &str) -> bt_grammar::Tree {
    let parsed = parse(text);
    assert!(parsed.errors.is_empty(), "{text}\n{:?}", parsed.errors);
    assert_eq!(parsed.file.trees.len(), 1);
    parsed.file.trees.into_iter().next().unwrap()
}

fn at(text: &str, span: Span) -> &str {
    span.text(text)
}

const EVERY_CONSTRUCT: &str = r##"
/// Docs on the tree.
/// Second line.
pub(crate) tree Every(ctx: my::Ctx<'static>) {
    sequence {
        sequence_with_memory { condition(ctx.a) }
        reactive_sequence { condition(ctx.b && !ctx.c) }
        fallback { action(ctx.go("(not a paren", ')')) }
        selector { action(ctx.go(r#"raw ) "#, '\'')) }
        reactive_fallback { action({ let x = [1, 2]; x[0] == 1 }) }
        "a label": inverter { condition(ctx.d) }
        force_success { subtree(Other) }
        #[on_halted(ctx.stop())]
        force_failure { subtree(crate::trees::Other, ctx.arm) }
    }
}
"##;

#[test]
fn every_construct_parses() {
    let tree = one_tree(EVERY_CONSTRUCT);
    let text = EVERY_CONSTRUCT;
    assert_eq!(
        tree.docs
            .iter()
            .map(|d| d.text.as_str())
            .collect::<Vec<_>>(),
        [" Docs on the tree.", " Second line."]
    );
    assert_eq!(at(text, tree.vis.unwrap()), "pub(crate)");
    assert_eq!(at(text, tree.name.span), "Every");
    assert_eq!(at(text, tree.binding.span), "ctx");
    assert_eq!(at(text, tree.context), "my::Ctx<'static>");
    let root = tree.root.unwrap();
    let NodeKind::Control(Control::Sequence, children) = &root.kind else {
        panic!("{root:?}")
    };
    let kinds: Vec<&str> = children.iter().map(Node::keyword_text).collect();
    assert_eq!(
        kinds,
        [
            "sequence_with_memory",
            "reactive_sequence",
            "fallback",
            "fallback",
            "reactive_fallback",
            "inverter",
            "force_success",
            "force_failure"
        ]
    );
    // `selector` is written as such but is a fallback.
    assert_eq!(at(text, children[3].keyword), "selector");
    // Rust fragments keep strings and chars with parentheses whole.
    let NodeKind::Action(f) = &children[2].children()[0].kind else {
        panic!()
    };
    assert_eq!(at(text, f.inner), r#"ctx.go("(not a paren", ')')"#);
    assert_eq!(at(text, f.outer), r#"(ctx.go("(not a paren", ')'))"#);
    let NodeKind::Action(f) = &children[3].children()[0].kind else {
        panic!()
    };
    assert_eq!(at(text, f.inner), r##"ctx.go(r#"raw ) "#, '\'')"##);
    let NodeKind::Action(f) = &children[4].children()[0].kind else {
        panic!()
    };
    assert_eq!(at(text, f.inner), "{ let x = [1, 2]; x[0] == 1 }");
    // Labels and hooks.
    assert_eq!(children[5].label.as_ref().unwrap().text, "a label");
    assert_eq!(
        at(text, children[5].label.as_ref().unwrap().span),
        "\"a label\""
    );
    assert!(matches!(
        children[5].kind,
        NodeKind::Decorator(Decorator::Inverter, _)
    ));
    let hook = &children[7].hooks[0];
    assert_eq!(hook.kind, HookKind::OnHalted);
    assert_eq!(at(text, hook.expr.inner), "ctx.stop()");
    // Subtrees, by name and by path with a place.
    let NodeKind::Subtree { tree, place } = &children[6].children()[0].kind else {
        panic!()
    };
    assert_eq!((tree.text.as_str(), place.is_none()), ("Other", true));
    let NodeKind::Subtree { tree, place } = &children[7].children()[0].kind else {
        panic!()
    };
    assert_eq!(tree.text, "crate::trees::Other");
    assert_eq!(at(text, place.unwrap().inner), "ctx.arm");
    // Node spans cover the node from its keyword to its closing brace.
    assert_eq!(
        at(text, children[0].span),
        "sequence_with_memory { condition(ctx.a) }"
    );
}

#[test]
fn token_rendered_text_parses_the_same() {
    // What the macro hands the grammar: one space between tokens, none
    // after joint punctuation, doc comments as attributes.
    let text = r#"# [doc = " Docs."] pub tree T (c : C) {sequence {condition (c . a) # [on_halted (c . stop ())] action (c . go ())}}"#;
    let tree = one_tree(text);
    assert_eq!(tree.docs[0].text, " Docs.");
    let root = tree.root.unwrap();
    assert_eq!(root.children().len(), 2);
    let NodeKind::Condition(f) = &root.children()[0].kind else {
        panic!()
    };
    assert_eq!(at(text, f.inner), "c . a");
    assert_eq!(root.children()[1].hooks.len(), 1);
}

#[test]
fn several_trees_and_comments() {
    let text =
        "// a comment\ntree A(c: C) { action(c.a()) } /* block */ pub tree B(c: C) { subtree(A) }";
    let parsed = parse(text);
    assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
    let names: Vec<&str> = parsed
        .file
        .trees
        .iter()
        .map(|t| t.name.text.as_str())
        .collect();
    assert_eq!(names, ["A", "B"]);
}

fn first_error(text: &str) -> (String, String, Option<String>) {
    let parsed = parse(text);
    let e = parsed
        .errors
        .first()
        .unwrap_or_else(|| panic!("no error for {text}"));
    (
        e.span.text(text).to_owned(),
        e.message.clone(),
        e.help.clone(),
    )
}

#[test]
fn misspelt_keyword_suggests_the_nearest() {
    let (at, message, help) = first_error("tree A(c: C) { sequense { action(c.a()) } }");
    assert_eq!(at, "sequense");
    assert_eq!(message, "unknown node `sequense`");
    assert_eq!(help.as_deref(), Some("did you mean `sequence`?"));
    let (_, _, help) = first_error("tree A(c: C) { fallbak { action(c.a()) } }");
    assert_eq!(help.as_deref(), Some("did you mean `fallback`?"));
}

#[test]
fn arity_errors_name_the_rule() {
    let (at, message, _) = first_error("tree A(c: C) { inverter { action(c.a()) action(c.b()) } }");
    assert_eq!(at, "action(c.b())");
    assert_eq!(
        message,
        "`inverter` is a decorator and takes exactly one child, found 2"
    );
    let (at, message, _) = first_error("tree A(c: C) { sequence { } }");
    assert_eq!(at, "{ }");
    assert_eq!(message, "`sequence` needs at least one child");
    let (at, message, _) = first_error("tree A(c: C) { condition(c.a) { action(c.b()) } }");
    assert_eq!(at, "{ action(c.b()) }");
    assert_eq!(message, "`condition` is a leaf and takes no children");
    let (_, message, _) = first_error("tree A(c: C) { action(c.a()) action(c.b()) }");
    assert_eq!(message, "tree `A` has more than one root node");
}

#[test]
fn syntax_errors_say_what_was_expected() {
    let (at, message, _) = first_error("tree A(c: C) { sequence { action(c.a()) }");
    assert_eq!(at, "");
    assert!(message.contains("`}`"), "{message}");
    let (at, message, _) = first_error("tree A(c: C) { action(c.a()) } trailing");
    assert_eq!(at, "trailing");
    assert!(message.starts_with("expected "), "{message}");
}

#[test]
fn duplicate_names_and_cycles_are_errors() {
    let parsed = parse(
        "tree A(c: C) { subtree(B) } tree B(c: C) { subtree(A) } tree A(c: C) { action(c.x()) }",
    );
    let messages: Vec<&str> = parsed.errors.iter().map(|e| e.message.as_str()).collect();
    assert!(
        messages.contains(&"a tree named `A` is already defined in this block"),
        "{messages:?}"
    );
    assert!(
        messages
            .iter()
            .any(|m| m.starts_with("subtree cycle: A -> B -> A")),
        "{messages:?}"
    );
}
