//! Loading and reloading: leaf names as keys in both renderings, node
//! metadata and error messages as the code generator and `btc check` make
//! them, unknown names with suggestions, reload's all-or-nothing swap, and
//! trees deeper than any recursion would survive.

use bt::{Control, Decorator, Status, Task};
use bt_dynamic::{DynTree, LoadError, Registry};
use std::cell::RefCell;
use std::time::Duration;

const S: Status = Status::Success;
const F: Status = Status::Failure;
const R: Status = Status::Running;

/// A context that counts what its leaves did.
#[derive(Default)]
struct World {
    log: Vec<String>,
    ready: bool,
}

fn world_registry() -> Registry<World> {
    Registry::new()
        .condition("w.ready", |w: &World| w.ready)
        .action("w.walk()", |w: &mut World| {
            w.log.push("walk".into());
            R
        })
        .action("w.stop()", |w: &mut World| w.log.push("stop".into()))
        .action("w.jump()", |w: &mut World| {
            w.log.push("jump".into());
            S
        })
        .action("w.rest()", |w: &mut World| {
            w.log.push("rest".into());
            R
        })
        .action("w.yawn()", |w: &mut World| w.log.push("yawn".into()))
}

const PATROL: &str = "tree Patrol(w: World) {
    reactive_fallback {
        condition(w.ready)
        #[on_halted(w.stop())]
        action(w.walk())
    }
}
";

#[test]
fn names_match_in_both_renderings() {
    // As the `bt!` macro renders its tokens, and with comments.
    let text = "tree Patrol ( w : World ) { fallback { condition ( w . ready ) \
                #[on_halted(w . stop ( ))] action ( w . /* on foot */ walk ( ) ) } }";
    let mut tree = DynTree::load(text, &world_registry()).unwrap();
    let mut w = World::default();
    assert_eq!(tree.tick(&mut w), R);
    assert_eq!(w.log, ["walk"]);
}

/// Fragments of every shape: their key is the same from their text and
/// from their tokens as the `bt!` macro renders them (bt_codegen's own
/// renderer, over proc_macro2's lexer).
#[test]
fn keys_agree_with_the_macro_rendering() {
    for text in FRAGMENTS {
        let tokens: proc_macro2::TokenStream = text.parse().unwrap();
        let rendered = bt_codegen::SourceMap::render(tokens);
        let (a, b) = (
            bt_grammar::leaf_key(text),
            bt_grammar::leaf_key(rendered.text()),
        );
        assert_eq!(a, b, "{text} rendered as {}", rendered.text());
        assert_eq!(bt_grammar::leaf_key(&a), a, "a key is its own key: {text}");
    }
}

const FRAGMENTS: &[&str] = &[
    "s.run(\"a\")",
    "Wait::ms(500)",
    "ctx.x>=3",
    "!ctx.done",
    "-1",
    "a&&b||!c",
    "f(a,b)",
    "Vec::<u8>::new()",
    "|c| c.x",
    "|c: &mut Ctx| { c.x += 1; c.x > 2 }",
    "a.b()?.c",
    "x == 'a'",
    "a<-b",
    "f::<'a>()",
    "s.g[0] && !s.g[1]",
    "matches!(m, Mode::A | Mode::B { .. })",
    "vec![1, 2, 3].len() > 2",
    "r#\"raw \"string\"\"#.len()",
    "b'x' as u32 + 0x1F",
    "(1..=n).sum::<u32>() % 7 != 0",
    "HashMap::<String, Vec<u8>>::new()",
    "<T as Trait>::f(&*x)",
    "Mode::Rescue { urgent } if urgent",
    "x @ 1..=5",
    "&[a, .., b]",
    "move || go(1.5e3)",
];

/// A registry that accepts every name of `text`, over any context: for
/// checking metadata alone.
fn accepting(text: &str) -> Registry<()> {
    use bt_grammar::NodeKind as N;
    let parsed = bt_grammar::parse(text);
    let mut r = Registry::<()>::new().clock(|_: &()| Duration::ZERO);
    let mut stack: Vec<&bt_grammar::Node> = parsed
        .file
        .trees
        .iter()
        .filter_map(|t| t.root.as_ref())
        .collect();
    while let Some(n) = stack.pop() {
        stack.extend(n.child_nodes());
        for h in &n.hooks {
            let f = h.expr.inner.text(text);
            r = r.condition(f, |_: &()| true).action(f, |_: &mut ()| ());
        }
        r = match &n.kind {
            N::Condition(f) => r.condition(f.inner.text(text), |_: &()| true),
            N::Action(f) => r.action(f.inner.text(text), |_: &mut ()| ()),
            N::Task(f) => r.task(f.inner.text(text), || bt::Ticks::new(1)),
            N::CustomControl(f, _) => r.control(f.inner.text(text), || Pass),
            N::CustomDecorator(f, _) => r.decorator(f.inner.text(text), || Pass),
            N::Switch { expr, .. } => r.switch_index(expr.inner.text(text), |_: &mut ()| 0),
            _ => r,
        };
    }
    let inner = r.clone();
    r.place("w.arm", |w: &mut ()| w, inner)
}

/// A custom node that passes its first child's status.
struct Pass;

impl<C: ?Sized> Control<C> for Pass {
    fn tick<K: bt::Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        children.tick(0, ctx)
    }
}

impl<C: ?Sized> Decorator<C> for Pass {
    fn tick<K: bt::Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status {
        child.tick(ctx)
    }
}

const EVERY_NODE: &str = r#"
tree Main(w: World) {
    sequence {
        "first": condition(w.ready)
        selector { action(a.b()?.c) action(x == 'a') action(Vec::<u8>::new()) }
        sequence_with_memory { action(|c| c.x) action(a<-b) action(f::<'a>()) }
        reactive_sequence { condition(!w.done && w.g[1]) always_success }
        reactive_fallback { always_failure sleep(500ms) }
        parallel(success = 2, failure = 1) { action(w.a()) action(w.b()) }
        parallel_all(max_failures = -1) { action(w.a()) action(w.b()) }
        if_then_else { condition(w.c) action(w.t()) action(w.e()) }
        while_do_else { condition(w.c) action(w.t()) }
        switch(w.mode) {
            Mode::A | Mode::B => inverter { action(w.a()) }
            Mode::Rescue { urgent } if urgent => force_success { action(w.b()) }
            _ => force_failure { action(w.b()) }
        }
        repeat(3) { retry(forever) { keep_running_until_failure { action(w.a()) } } }
        run_once(then_skip = false) { delay(2s) { timeout(1min) { task(Wait::ms(5)) } } }
        #[failure_if(w.bad)] #[on_success(w.yay())] #[on_halted(w.stop())]
        control(nav::RoundRobin::<u8>::new(3)) { action(w.a()) decorator(RateController { hz: 10.0 }) { action(w.b()) } }
        subtree(Leaf)
        subtree(Leaf, w.arm)
    }
}

tree Leaf(w: World) {
    "leaf": action(w.leaf())
}
"#;

/// Every node kind's metadata, as `btc render` and the compiled `NODES`
/// have it (bt_codegen describes a file as it compiles it).
#[test]
fn metadata_is_the_code_generators() {
    let described = bt_codegen::describe(EVERY_NODE, "every.bt").unwrap();
    let tree = DynTree::load(EVERY_NODE, &accepting(EVERY_NODE)).unwrap();
    let expected = &described[0].1;
    assert_eq!(tree.node_count(), expected.len());
    for (i, (got, want)) in tree.nodes().iter().zip(expected).enumerate() {
        assert_eq!(got.id, i);
        assert_eq!(
            (got.kind, &got.label, got.labelled, got.parent),
            (want.kind, &want.label, want.labelled, want.parent),
            "node {i}"
        );
        assert_eq!(
            (&got.arm, &got.type_name),
            (&want.arm, &want.type_name),
            "node {i}"
        );
        assert_eq!((got.line, &got.tree), (want.line, &want.tree), "node {i}");
    }
    let types: Vec<_> = tree
        .nodes()
        .iter()
        .filter_map(|n| n.type_name.as_deref())
        .collect();
    assert_eq!(types, ["RoundRobin", "RateController"]);
}

/// Grammar errors read as `btc check` prints them (the code generator's
/// file source formats them).
#[test]
fn grammar_errors_render_as_btc_check_does() {
    let text = "tree T(w: World) {\n    sequense {\n        action(w.walk())\n    }\n}\ntree U(w: World) { inverter { always_success always_failure } }\n";
    let err = DynTree::load(text, &world_registry()).unwrap_err();
    let ours = err.clone().in_file("t.bt").messages();
    assert_eq!(ours, bt_codegen::check_text(text, "t.bt"));
    assert_eq!(ours.len(), 2);
    let shown = err.to_string();
    assert!(
        shown.starts_with("error: unknown node `sequense`"),
        "{shown}"
    );
    assert!(
        shown.contains("--> 2:5\n  |\n2 |     sequense {\n  |     ^^^^^^^^"),
        "{shown}"
    );
}

#[test]
fn unknown_names_suggest_the_nearest_registered_one() {
    let text = "tree T(w: World) {\n    sequence {\n        condition(w.redy)\n        #[on_halted(w.stop())] action(w.walk( ))\n        action(w.ready)\n        task(Nap::new())\n    }\n}\n";
    let err = DynTree::load(text, &world_registry()).unwrap_err();
    let expected = "\
error: the registry has no condition `w.redy`; did you mean `w.ready`?
  --> 3:19
  |
3 |         condition(w.redy)
  |                   ^^^^^^

error: the registry has no action `w.ready`; `w.ready` is registered as a condition, not as an action
  --> 5:16
  |
5 |         action(w.ready)
  |                ^^^^^^^

error: the registry has no task `Nap::new()`; register it with `Registry::task`
  --> 6:14
  |
6 |         task(Nap::new())
  |              ^^^^^^^^^^
";
    assert_eq!(err.to_string(), expected);
    assert_eq!(err.errors().len(), 3);
    let in_file = err.in_file("trees/t.bt").to_string();
    assert!(in_file.contains("  --> trees/t.bt:3:19\n"), "{in_file}");
}

#[test]
fn other_load_errors() {
    let load = |text: &str| {
        DynTree::load(text, &world_registry())
            .unwrap_err()
            .to_string()
    };
    let no_clock = load("tree T(w: World) { timeout(1s) { action(w.walk()) } }");
    assert!(
        no_clock.starts_with("error: `timeout` reads the time, but the registry has no clock"),
        "{no_clock}"
    );
    let no_tree =
        load("tree T(w: World) { subtree(Wlak) }\ntree Walk(w: World) { action(w.walk()) }");
    assert!(
        no_tree.contains("this text has no tree named `Wlak`; did you mean `Walk`?"),
        "{no_tree}"
    );
    let no_place = load(
        "tree T(w: World) { subtree(Walk, w.legs) }\ntree Walk(w: World) { action(w.walk()) }",
    );
    assert!(
        no_place.contains("the registry has no place `w.legs`"),
        "{no_place}"
    );
    let in_arm = DynTree::load(
        "tree T(w: World) { switch(w.m) { _ => control(Pass) { action(w.walk()) } } }",
        &world_registry()
            .switch_index("w.m", |_: &mut World| 0)
            .control("Pass", || Pass),
    )
    .unwrap_err()
    .to_string();
    assert!(
        in_arm.contains("`control(...)` cannot be inside a `switch` arm"),
        "{in_arm}"
    );
    assert!(load("").contains("this text has no tree"));
    let named = DynTree::load_tree(PATROL, "Patorl", &world_registry()).unwrap_err();
    assert!(named.to_string().contains("did you mean `Patrol`?"));
    // `sleep(0)` reads no time, as in a compiled tree.
    assert!(DynTree::load("tree T(w: World) { sleep(0ms) }", &world_registry()).is_ok());
}

#[test]
fn a_failed_reload_leaves_the_running_tree_untouched() {
    let mut tree = DynTree::load(PATROL, &world_registry()).unwrap();
    let mut w = World::default();
    assert_eq!(tree.tick(&mut w), R);
    let err: LoadError = tree
        .reload("tree Patrol(w: World) { action(w.fly()) }", &mut w)
        .unwrap_err();
    assert!(err.to_string().contains("no action `w.fly()`"));
    // Not halted: no `stop`, and the action is still the running one.
    assert_eq!(w.log, ["walk"]);
    w.ready = true;
    assert_eq!(tree.tick(&mut w), S);
    assert_eq!(w.log, ["walk", "stop"], "the reactive check halts the walk");
}

#[test]
fn a_reload_halts_the_old_tree_then_swaps() {
    let mut tree = DynTree::load(PATROL, &world_registry()).unwrap();
    let mut w = World::default();
    assert_eq!(tree.tick(&mut w), R);
    let rest = "tree Patrol(w: World) { sequence { action(w.jump()) #[on_halted(w.yawn())] action(w.rest()) } }";
    tree.reload(rest, &mut w).unwrap();
    // HALT-2: the old tree's running action was halted, through its hook.
    assert_eq!(w.log, ["walk", "stop"]);
    assert_eq!(tree.tick(&mut w), R);
    assert_eq!(w.log, ["walk", "stop", "jump", "rest"]);
    assert_eq!(tree.nodes()[1].label, "w.jump()");
    tree.halt(&mut w);
    assert_eq!(w.log.last().map(String::as_str), Some("yawn"));
}

/// Tasks and custom nodes are built when a tree is loaded, one per node,
/// never while it ticks.
#[test]
fn factories_run_once_per_node_at_load() {
    thread_local!(static BUILT: RefCell<u32> = const { RefCell::new(0) });
    struct Nap;
    impl Task<World> for Nap {
        fn on_start(&mut self, _: &mut World) -> Status {
            R
        }
        fn on_running(&mut self, _: &mut World) -> Status {
            S
        }
    }
    let registry = world_registry().task("Nap", || {
        BUILT.with(|b| *b.borrow_mut() += 1);
        Nap
    });
    let text = "tree T(w: World) { sequence { task(Nap) task(Nap) } }";
    let mut tree = DynTree::load(text, &registry).unwrap();
    assert_eq!(BUILT.with(|b| *b.borrow()), 2);
    let mut w = World::default();
    for _ in 0..10 {
        tree.tick(&mut w);
    }
    assert_eq!(BUILT.with(|b| *b.borrow()), 2);
}

/// A chain of 10,000 inverters through 1,000 subtrees: loaded, ticked and
/// halted on a 256 KiB stack, which a recursion over the tree would
/// overflow (26 bytes a level). The text of each tree nests only 10 deep:
/// the grammar's parser recurses over the text's own nesting.
#[test]
fn a_ten_thousand_deep_tree_ticks_on_a_small_stack() {
    const TREES: usize = 1000;
    const PER_TREE: usize = 10;
    let mut text = String::new();
    for t in 0..TREES {
        text += &format!("tree T{t}(w: World) {{\n");
        text += &"inverter {\n".repeat(PER_TREE);
        text += &if t + 1 < TREES {
            format!("subtree(T{})\n", t + 1)
        } else {
            "#[on_halted(w.stop())] action(w.walk())\n".to_owned()
        };
        text += &"}\n".repeat(PER_TREE + 1);
    }
    let registry = world_registry().condition("w.ready", |w: &World| w.ready);
    std::thread::Builder::new()
        .stack_size(256 << 10)
        .spawn(move || {
            let mut tree = DynTree::load(&text, &registry).unwrap();
            assert_eq!(tree.node_count(), TREES * (PER_TREE + 1));
            let mut w = World::default();
            assert_eq!(tree.tick(&mut w), R);
            tree.halt(&mut w);
            assert_eq!(w.log, ["walk", "stop"]);
        })
        .unwrap()
        .join()
        .unwrap();
}

// INV-1 through a chain: three inversions of a condition.
#[test]
fn failure_inverted_thrice_is_success() {
    let registry = world_registry();
    let mut tree = DynTree::load(
        "tree T(w: World) { inverter { inverter { inverter { condition(w.ready) } } } }",
        &registry,
    )
    .unwrap();
    let mut w = World::default();
    assert_eq!(tree.tick(&mut w), S);
    w.ready = true;
    assert_eq!(tree.tick(&mut w), F);
}
