//! No panics, no hangs, no stack overflows: huge and deep inputs give a
//! clear error quickly, and any input gives tokens back.

use proc_macro2::TokenStream;

fn expand_text(text: &str) -> String {
    let tokens: TokenStream = text.parse().expect("test input lexes");
    bt_codegen::expand(tokens).to_string()
}

/// Runs `f` on a thread with a large stack: building and dropping a token
/// tree 10,000 groups deep is recursive in proc-macro2 itself.
fn with_big_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn nesting_ten_thousand_levels_is_a_clear_error() {
    with_big_stack(|| {
        let depth = 10_000;
        let text = format!(
            "tree Deep(c: Ctx) {{ {} action(c.go()) {} }}",
            "inverter { ".repeat(depth),
            "} ".repeat(depth)
        );
        let out = expand_text(&text);
        assert!(
            out.contains("nested more than 256 brackets deep"),
            "{}",
            &out[..out.len().min(300)]
        );
    });
}

#[test]
fn nesting_within_the_limit_compiles() {
    let depth = 100;
    let text = format!(
        "tree Deep(c: Ctx) {{ {} action(c.go()) {} }}",
        "inverter { ".repeat(depth),
        "} ".repeat(depth)
    );
    let out = expand_text(&text);
    assert!(
        !out.contains("compile_error"),
        "{}",
        &out[..out.len().min(300)]
    );
    // The root's halt method halts every inverter and the action in turn,
    // innermost first.
    assert!(out.contains("__bt_halt_0"));
    let innermost = out
        .find("on_halt (100)")
        .expect("the action's halt is reported");
    assert!(
        innermost
            < out
                .find("on_halt (99)")
                .expect("the innermost inverter's too")
    );
}

#[test]
fn a_hundred_thousand_leaves_is_a_clear_error() {
    let leaves = "action(c.go()) ".repeat(100_000);
    let text = format!("tree Wide(c: Ctx) {{ sequence {{ {leaves} }} }}");
    let out = expand_text(&text);
    assert!(
        out.contains("tree `Wide` has 100001 nodes, more than the 16384 a tree may have"),
        "{}",
        &out[..300]
    );
    // The tree still gets its API as a stub, so its uses do not cascade.
    assert!(out.contains("struct Wide"));
}

mod properties {
    //! Whatever the input, `expand` returns tokens that parse as Rust items:
    //! errors are `compile_error!`s and stubs, never a panic.
    use proptest::prelude::*;
    use proptest::test_runner::Config;

    /// Words the DSL and Rust fragments are made of, mistakes included.
    const WORDS: &[&str] = &[
        "tree",
        "pub",
        "sequence",
        "fallback",
        "selector",
        "reactive_sequence",
        "reactive_fallback",
        "sequence_with_memory",
        "parallel",
        "parallel_all",
        "if_then_else",
        "while_do_else",
        "switch",
        "inverter",
        "force_success",
        "force_failure",
        "repeat",
        "retry",
        "keep_running_until_failure",
        "run_once",
        "delay",
        "timeout",
        "condition",
        "action",
        "task",
        "always_success",
        "always_failure",
        "sleep",
        "subtree",
        "forever",
        "success",
        "failure",
        "max_failures",
        "then_skip",
        "true",
        "false",
        "ctx",
        "c",
        "Ctx",
        "A",
        "B",
        "self",
        "crate",
        "sequense",
        "on_halted",
        "skip_if",
        "while_",
        "post",
        "x",
        "go",
        "Mode",
        "_",
        "if",
        "=>",
        "=",
        ",",
        ":",
        "::",
        ".",
        "#",
        "!",
        "-",
        "&&",
        "|",
        ";",
        "?",
        "3",
        "0",
        "-1",
        "250ms",
        "2s",
        "1min",
        "1.5",
        "\"label\"",
        "'c'",
        "r#\"raw\"#",
        "///",
        "\n",
    ];

    fn leaf() -> impl Strategy<Value = String> {
        prop::sample::select(WORDS).prop_map(str::to_owned)
    }

    /// Token soups with balanced groups, nested a few levels.
    fn soup() -> impl Strategy<Value = String> {
        leaf().prop_recursive(4, 64, 8, |inner| {
            (
                prop::sample::select(&["()", "{}", "[]"][..]),
                prop::collection::vec(inner, 0..8),
            )
                .prop_map(|(delims, items)| {
                    let (open, close) = delims.split_at(1);
                    format!("{open} {} {close}", items.join(" "))
                })
        })
    }

    const VALID: &[&str] = &[
        "pub tree Explorer(agent: Agent) { fallback { \"unknown\": sequence { condition(agent.a) fallback { sequence { condition(agent.t) condition(agent.c > 0.7) action(agent.go(Mode::A)) } action(agent.go(Mode::B)) } } #[on_halted(agent.stop())] action(agent.patrol()) } }",
        "tree P(w: W) { parallel(success = -2, failure = 1) { repeat(3) { action(w.a()) } retry(forever) { task(Wait::ms(3)) } timeout(2s) { delay(250ms) { sleep(1min) } } } } tree Q(w: W) { subtree(P) }",
        "tree S(c: C) { switch(c.mode) { Mode::A | Mode::B => if_then_else { condition(c.x) always_success always_failure } _ => #[skip_if(c.y)] #[post(c.z())] while_do_else { condition(c.x) run_once(then_skip = false) { keep_running_until_failure { action(c.w()) } } } } }",
    ];

    /// Splits a valid tree into tokens that re-join into the same text.
    fn pieces(text: &str) -> Vec<String> {
        let spaced: String = text
            .chars()
            .flat_map(|c| {
                if "(){}[]".contains(c) {
                    vec![' ', c, ' ']
                } else {
                    vec![c]
                }
            })
            .collect();
        spaced.split_whitespace().map(str::to_owned).collect()
    }

    #[derive(Clone, Debug)]
    enum Edit {
        Delete(usize),
        Duplicate(usize),
        Swap(usize, usize),
    }

    fn edits() -> impl Strategy<Value = Vec<Edit>> {
        let edit = prop_oneof![
            any::<usize>().prop_map(Edit::Delete),
            any::<usize>().prop_map(Edit::Duplicate),
            (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Edit::Swap(a, b)),
        ];
        prop::collection::vec(edit, 1..4)
    }

    fn mutate(text: &str, edits: &[Edit]) -> String {
        let mut p = pieces(text);
        for e in edits {
            let n = p.len();
            if n == 0 {
                break;
            }
            match *e {
                Edit::Delete(i) => {
                    p.remove(i % n);
                }
                Edit::Duplicate(i) => {
                    let t = p[i % n].clone();
                    p.insert(i % n, t);
                }
                Edit::Swap(a, b) => p.swap(a % n, b % n),
            }
        }
        p.join(" ")
    }

    /// `expand` must return, and what it returns must be Rust items.
    fn check(text: &str) -> Result<(), TestCaseError> {
        let Ok(tokens) = text.parse::<proc_macro2::TokenStream>() else {
            // Unbalanced brackets never reach a macro: rustc rejects them first.
            return Ok(());
        };
        let out = bt_codegen::expand(tokens);
        prop_assert!(
            syn::parse2::<syn::File>(out.clone()).is_ok(),
            "not Rust items for {text:?}:\n{out}"
        );
        Ok(())
    }

    proptest! {
        // 512 cases each in the normal suite; `PROPTEST_CASES=100000` for a long run.
        #![proptest_config(Config {
            cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(512),
            ..Config::default()
        })]

        #[test]
        fn token_soups_expand_to_rust(items in prop::collection::vec(soup(), 0..12)) {
            check(&items.join(" "))?;
        }

        #[test]
        fn mutated_trees_expand_to_rust(which in 0..VALID.len(), edits in edits()) {
            check(&mutate(VALID[which], &edits))?;
        }

        #[test]
        fn soups_inside_a_tree_expand_to_rust(items in prop::collection::vec(soup(), 0..8)) {
            check(&format!("tree T(c: C) {{ sequence {{ {} }} }}", items.join(" ")))?;
        }
    }

    #[test]
    fn the_valid_trees_are_valid() {
        for text in VALID {
            let out = bt_codegen::expand(text.parse().unwrap()).to_string();
            assert!(!out.contains("compile_error"), "{text}\n{out}");
        }
    }
}
