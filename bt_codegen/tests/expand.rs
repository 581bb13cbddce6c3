//! Snapshot tests of generated code (prettyplease output, one per fixture):
//! a change in what the macro emits shows up as a reviewed diff.

use quote::quote;

fn pretty(tokens: proc_macro2::TokenStream) -> String {
    let out = bt_codegen::expand(tokens);
    let file: syn::File = syn::parse2(out.clone())
        .unwrap_or_else(|e| panic!("expansion is not valid Rust: {e}\n{out}"));
    prettyplease::unparse(&file)
}

#[test]
fn seed_explorer() {
    insta::assert_snapshot!(pretty(quote! {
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
    }));
}

#[test]
fn reactive_preemption() {
    insta::assert_snapshot!(pretty(quote! {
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
    }));
}

#[test]
fn subtree_on_a_place() {
    insta::assert_snapshot!(pretty(quote! {
        pub(crate) tree Outer(w: World) {
            reactive_sequence {
                condition(w.ok)
                subtree(Inner, w.arm)
                force_success { subtree(Inner2) }
            }
        }
        tree Inner2(w: World) { action(w.wait()) }
    }));
}
