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
fn generics_and_where_clause_are_the_header_s() {
    let text = "pub tree G<'w, B: Brain<Out = Vec<u8>> + 'w, F: Fn(u8) -> bool>(w: World<'w, B>)\nwhere B: Clone, [u8; 2]: Copy { condition(w.ok()) }";
    let tree = one_tree(text);
    assert_eq!(
        at(text, tree.generics.unwrap()),
        "<'w, B: Brain<Out = Vec<u8>> + 'w, F: Fn(u8) -> bool>"
    );
    assert_eq!(at(text, tree.context), "World<'w, B>");
    assert_eq!(
        at(text, tree.where_clause.unwrap()),
        "where B: Clone, [u8; 2]: Copy"
    );
    let plain = one_tree("tree P(c: World<'_>) { always_success }");
    assert_eq!((plain.generics, plain.where_clause), (None, None));
    // `where` is a keyword only as a word: a type named `wherever` is not one.
    let text = "tree W(c: wherever::Ctx) { always_success }";
    assert_eq!(at(text, one_tree(text).context), "wherever::Ctx");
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

const NODE_LIBRARY: &str = r#"
tree Library(c: Ctx) {
    parallel(success = 2, failure = -1) {
        parallel_all(max_failures = 2) { always_success always_failure }
        if_then_else { condition(c.a) sleep(250ms) }
        while_do_else { condition(c.a) action(c.b()) task(Wait::ms(3)) }
        switch(c.mode) {
            Mode::A | Mode::B => repeat(3) { action(c.x()) }
            Mode::C { speed } if speed > 2 => retry(forever) { action(c.y()) }
            _ => keep_running_until_failure { action(c.z()) }
        }
        run_once(then_skip = false) { delay(2s) { timeout(1min) { action(c.w()) } } }
        #[skip_if(c.off)] #[while_(c.on)] #[post(c.done())] run_once { repeat(forever) { always_success } }
    }
}
"#;

#[test]
fn node_library_parses_with_its_parameters() {
    use bt_grammar::{Builtin, Count};
    let tree = one_tree(NODE_LIBRARY);
    let text = NODE_LIBRARY;
    let root = tree.root.unwrap();
    // Thresholds are resolved: -1 of 6 children is 6.
    assert!(matches!(
        root.kind,
        NodeKind::Control(
            Control::Parallel {
                success: 2,
                failure: 6,
                success_relative: false
            },
            _
        )
    ));
    let c = root.children();
    assert!(matches!(
        c[0].kind,
        NodeKind::Control(Control::ParallelAll { max_failures: 2 }, _)
    ));
    assert!(matches!(
        c[1].children()[1].kind,
        NodeKind::Builtin(Builtin::Sleep(250))
    ));
    assert!(matches!(c[2].children()[2].kind, NodeKind::Task(_)));
    let NodeKind::Switch { expr, arms } = &c[3].kind else {
        panic!("{:?}", c[3])
    };
    assert_eq!(at(text, expr.inner), "c.mode");
    let patterns: Vec<&str> = arms.iter().map(|a| at(text, a.pattern)).collect();
    assert_eq!(
        patterns,
        ["Mode::A | Mode::B", "Mode::C { speed } if speed > 2", "_"]
    );
    assert!(matches!(
        arms[0].node.kind,
        NodeKind::Decorator(Decorator::Repeat(Count::Times(3)), _)
    ));
    assert!(matches!(
        arms[1].node.kind,
        NodeKind::Decorator(Decorator::Retry(Count::Forever), _)
    ));
    let NodeKind::Decorator(Decorator::RunOnce { then_skip: false }, delay) = &c[4].kind else {
        panic!()
    };
    assert!(matches!(
        delay.kind,
        NodeKind::Decorator(Decorator::Delay(2000), _)
    ));
    assert!(matches!(
        delay.children()[0].kind,
        NodeKind::Decorator(Decorator::Timeout(60_000), _)
    ));
    let hooks: Vec<HookKind> = c[5].hooks.iter().map(|h| h.kind).collect();
    assert_eq!(hooks, [HookKind::SkipIf, HookKind::While, HookKind::Post]);
}

#[test]
fn parameter_errors_name_what_was_expected() {
    let cases = [
        (
            "parallel(success = 3) { always_success always_success }",
            "success = 3",
            "`success = 3` needs 3 children, but the node has 2",
        ),
        (
            "parallel(sucess = 1) { always_success }",
            "sucess",
            "`parallel` has no parameter `sucess`",
        ),
        (
            "repeat(x.y) { always_success }",
            "(x.y)",
            "`repeat` expects literal parameters",
        ),
        (
            "repeat(1.5) { always_success }",
            "(1.5)",
            "`repeat` expects literal parameters",
        ),
        (
            "timeout(3) { always_success }",
            "3",
            "`timeout` expects a duration such as `250ms`, `2s` or `1min`",
        ),
        (
            "delay { always_success }",
            "delay",
            "`delay` expects a duration such as `250ms`, `2s` or `1min`",
        ),
        (
            "if_then_else { always_success }",
            "if_then_else",
            "`if_then_else` takes 2 or 3 children (condition, then, else), found 1",
        ),
        (
            "run_once(then_skip = maybe) { always_success }",
            "then_skip = maybe",
            "`run_once` expects `true` or `false` for `then_skip`",
        ),
        (
            "retry(2, 3) { always_success }",
            "3",
            "`retry` takes named parameters",
        ),
        (
            "sleep(1s) { always_success }",
            "{ always_success }",
            "`sleep` is a leaf and takes no children",
        ),
        (
            "switch(c.m) { }",
            "switch(c.m) { }",
            "`switch` needs at least one arm",
        ),
    ];
    for (node, at_text, message) in cases {
        let text = format!("tree A(c: C) {{ {node} }}");
        let (at, got, _) = first_error(&text);
        assert_eq!(
            (at.as_str(), got.as_str()),
            (at_text, message),
            "for {node}"
        );
    }
}

#[test]
fn hook_errors() {
    let (at, message, help) = first_error("tree A(c: C) { #[skip_iff(c.x)] always_success }");
    assert_eq!(
        (at.as_str(), message.as_str()),
        ("skip_iff", "unknown attribute `#[skip_iff]`")
    );
    assert_eq!(help.as_deref(), Some("did you mean `#[skip_if(...)]`?"));
    let (_, message, _) =
        first_error("tree A(c: C) { #[post(c.a())] #[post(c.b())] always_success }");
    assert_eq!(
        message,
        "`#[post]` is given twice; combine the conditions in one"
    );
    let (_, message, _) = first_error("tree A(c: C) { #[while_] always_success }");
    assert_eq!(
        message,
        "`#[while_]` needs a Rust expression, as in `#[while_(ctx.ready)]`"
    );
}
