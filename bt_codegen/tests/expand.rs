//! Snapshot tests of generated code (prettyplease output, one per fixture):
//! a change in what the macro emits shows up as a reviewed diff.

use quote::quote;

/// Snapshots the prettyplease rendering of what `tokens` expand to, under
/// `name`, headed by `description` (not by the fixture's tokens).
fn snapshot(name: &str, description: &str, tokens: proc_macro2::TokenStream) {
    insta::with_settings!({ description => description, omit_expression => true }, {
        insta::assert_snapshot!(name, pretty(tokens));
    });
}

fn pretty(tokens: proc_macro2::TokenStream) -> String {
    let out = bt_codegen::expand(tokens);
    let file: syn::File = syn::parse2(out.clone())
        .unwrap_or_else(|e| panic!("expansion is not valid Rust: {e}\n{out}"));
    prettyplease::unparse(&file)
}

#[test]
fn seed_explorer() {
    snapshot(
        "seed_explorer",
        "The seed's exploration agent: nested fallbacks and sequences over conditions and actions, a label, an on_halted hook.",
        quote! {
            /// The seed's exploration agent.
            pub tree Explorer(agent: Agent) {
                fallback {
                    "unknown area": sequence {
                        condition(agent.unknown_area_detected)
                        fallback {
                            sequence {
                                condition(agent.teammate_nearby)
                                condition(agent.model_confidence > 0.7)
                                action(agent.explore(Mode::CollaborativeDetailed))
                            }
                            sequence {
                                condition(agent.teammate_nearby)
                                action(agent.explore(Mode::CollaborativeRiskReduction))
                            }
                            action(agent.explore(Mode::Solo))
                        }
                    }
                    #[on_halted(agent.stop())]
                    action(agent.patrol())
                }
            }
        },
    );
}

#[test]
fn reactive_preemption() {
    snapshot(
        "reactive_preemption",
        "A reactive fallback whose earlier children preempt a running action, halting it.",
        quote! {
            tree Guard(ctx: Robot) {
                reactive_fallback {
                    condition(ctx.battery_low)
                    sequence_with_memory {
                        inverter { condition(ctx.blocked) }
                        #[on_halted(ctx.stop())]
                        action(ctx.drive())
                    }
                }
            }
        },
    );
}

#[test]
fn subtree_on_a_place() {
    snapshot(
        "subtree_on_a_place",
        "Subtrees on the same context and on a part of it (subtree(Name, place)), with their node tables spliced.",
        quote! {
            pub(crate) tree Outer(w: World) {
                reactive_sequence {
                    condition(w.ok)
                    subtree(Inner, w.arm)
                    force_success { subtree(Inner2) }
                }
            }
            tree Inner2(w: World) { action(w.wait()) }
        },
    );
}

#[test]
fn parallel_halts() {
    snapshot(
        "parallel_halts",
        "A parallel node over plain actions and a sequence: what it halts where it finishes, and where the tree is halted.",
        quote! {
            tree Patrol(r: Robot) {
                parallel(success = 1) {
                    action(r.drive())
                    action(r.scan())
                    sequence { condition(r.clear) action(r.report()) }
                }
            }
        },
    );
}

/// Every node, guard and hook (the tree of `examples/every_node.rs`): the
/// expansion must be valid Rust for syn, so that prettyplease and
/// cargo-expand can show it.
#[test]
fn every_node() {
    snapshot(
        "every_node",
        "Every node, guard and hook of the DSL in one tree.",
        quote! {
            pub tree Every(w: World) {
                reactive_sequence {
                    condition(w.ok)
                    parallel(success = -1, failure = 1) {
                        sequence {
                            inverter { always_failure }
                            force_success { always_failure }
                            force_failure { always_success }
                            retry(2) { always_success }
                        }
                        parallel_all(max_failures = 1) { always_success sleep(10ms) }
                        fallback { always_failure selector { always_success } }
                        reactive_fallback { always_failure action(w.step()) }
                        sequence_with_memory { always_success task(Ticks::new(2)) }
                        if_then_else { condition(w.ok) always_success always_failure }
                        while_do_else { condition(w.ok) action(w.step()) always_success }
                        control(Turns::default()) { always_success action(w.step()) }
                        "passing": decorator(Passing) { always_success }
                        switch(w.mode) {
                            Mode::Search => repeat(2) { always_success }
                            Mode::Rescue { urgent } if urgent => keep_running_until_failure { always_failure }
                            _ => run_once(then_skip = false) { always_success }
                        }
                        delay(5ms) { timeout(1s) { task(Wait::ms(20)) } }
                        #[skip_if(!w.ok)] #[success_if(false)] #[failure_if(false)] #[while_(w.ok)]
                        #[on_success(w.steps += 0)] #[on_failure(())] #[post(())] #[on_halted(())]
                        run_once { subtree(Leaf) }
                    }
                }
            }
            pub tree Leaf(w: World) { repeat(forever) { action(w.step()) } }
        },
    );
}
