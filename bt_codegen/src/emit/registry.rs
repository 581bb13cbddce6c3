//! `Name::registry()`: the tree's own leaves, guards, hooks, tasks, custom
//! nodes and switch selectors, each under the canonical text of its
//! expression (`bt_grammar::leaf_key`), so that `bt::dynamic::DynTree` can
//! load this tree's text, or an edited one, over the Rust the program was
//! built with. Behind the facade's `dynamic` feature, through its
//! `__bt_dynamic!` macro, since generated code cannot test a feature of
//! `bt` itself.

use super::Emitter;
use crate::lower::Kind;
use proc_macro2::TokenStream;
use quote::quote;

impl Emitter<'_> {
    /// The `registry()` method, or nothing for a tree over a context with
    /// generics or lifetimes, whose leaves cannot be `'static` closures.
    pub(super) fn registry(&self) -> TokenStream {
        let g = &self.tree.generics;
        let borrows = self.tree.context.to_string().contains('\'');
        if borrows || g.has_types || g.carries() || !g.method_params(quote!()).is_empty() {
            return TokenStream::new();
        }
        let (name, vis, ty) = (&self.tree.name, &self.tree.vis, &self.tree.context);
        let (tables, others) = self.tables();
        // A timed node (one with a duration parameter) reads the context's clock.
        let timed = self.tree.nodes.iter().any(|n| {
            (crate::emit::meta::kind_of(&n.kind).info().params.iter())
                .any(|p| p.kind == bt_nodes::ParamKind::Duration)
        });
        let allowed = super::allowed_lints();
        let clock = timed.then(|| quote!(let r = (&&__bt::Probe::<#ty, #ty>::new()).clock(r);));
        quote! {
            ::bt::__bt_dynamic! {
                impl #name {
                    /// This tree's leaves, guards, hooks, tasks, custom nodes
                    /// and selectors by their text, and its subtrees', for
                    /// `bt::dynamic::DynTree::load` of this tree's text or an
                    /// edited one.
                    // Inline, so a crate that never calls it compiles none of it.
                    #[inline]
                    #[allow(unused_variables, clippy::redundant_closure, clippy::needless_bool, clippy::let_unit_value)]
                    #allowed
                    #vis fn registry() -> ::bt::dynamic::Registry<#ty> {
                        // Entries whose types the tree's own code checks
                        // register only where those types are right, so no
                        // mistake is reported twice.
                        #[allow(unused_imports)]
                        use ::bt::dynamic::generated::{self as __bt, AddClock as _, AddControl as _, AddDecorator as _, AddPlace as _, AddSubtree as _, AddTask as _, SkipClock as _, SkipControl as _, SkipDecorator as _, SkipPlace as _, SkipSubtree as _, SkipTask as _};
                        let r = ::bt::dynamic::Registry::new();
                        #clock
                        // Leaves as tables of function pointers, one type
                        // a kind, so the registry's methods are compiled
                        // once, not once a leaf. Hooks first: an action of
                        // the same text keeps its status.
                        #(#tables)*
                        #(let r = #others;)*
                        r
                    }
                }
                impl ::bt::dynamic::generated::Registered<#ty> for #name {
                    #[inline]
                    fn registry() -> ::bt::dynamic::Registry<#ty> {
                        #name::registry()
                    }
                }
            }
        }
    }

    /// The registering of the tree's entries: one table a kind of leaf,
    /// then the tasks, custom nodes and subtrees, one call each.
    fn tables(&self) -> (Vec<TokenStream>, Vec<TokenStream>) {
        let ty = &self.tree.context;
        let mut e = Entries::default();
        for n in &self.tree.nodes {
            self.entries(n, &mut e);
        }
        let Entries {
            conditions,
            actions,
            hooks,
            switches,
            others,
        } = e;
        let tables = [
            (quote!(hooks), hooks),
            (quote!(conditions), conditions),
            (quote!(actions), actions),
            (quote!(switches), switches),
        ];
        let tables = (tables.iter())
            .filter(|(_, t)| !t.entries.is_empty())
            .map(|(register, t)| {
                let all = &t.entries;
                quote!(let r = __bt::#register::<#ty>(r, &[#((#all),)*]);)
            })
            .collect();
        (tables, others)
    }

    /// Whether node `id` lies in a `switch` arm whose pattern binds a name.
    fn in_binding_arm(&self, id: usize) -> bool {
        let nodes = &self.tree.nodes;
        let mut at = id;
        while let Some(p) = nodes[at].parent {
            if let Kind::Switch { patterns, .. } = &nodes[p].kind {
                let arm = nodes[p].children.iter().position(|&c| c == at);
                if arm.and_then(|a| patterns.get(a)).is_none_or(binds) {
                    return true;
                }
            }
            at = p;
        }
        false
    }

    /// Node `n`'s guards (as conditions) and hooks.
    fn hook_entries(&self, n: &crate::lower::Node, out: &mut Entries) {
        use bt_grammar::HookKind as H;
        let ctx = &self.tree.binding;
        let h = &n.hooks;
        for (kind, k) in &n.keys.hooks {
            let guard = match kind {
                H::FailureIf => &h.failure_if,
                H::SuccessIf => &h.success_if,
                H::SkipIf => &h.skip_if,
                H::While => &h.while_,
                _ => &None,
            };
            let hook = match kind {
                H::OnSuccess => &h.on_success,
                H::OnFailure => &h.on_failure,
                H::Post => &h.post,
                H::OnHalted => &h.on_halted,
                _ => &None,
            };
            if let Some(e) = guard {
                // The tick's own shape (an `if`), so a mistake in it is one error.
                out.conditions.add(
                    k,
                    || quote!(#k, |#ctx| __bt::holds(if #e { true } else { false })),
                );
            }
            if let Some(e) = hook {
                out.hooks.add(k, || quote!(#k, |#ctx| { let _ = #e; }));
            }
        }
    }

    /// The registry entries node `n` brings: its guards and hooks, then
    /// what its kind names.
    fn entries(&self, n: &crate::lower::Node, out: &mut Entries) {
        let (ctx, ty) = (&self.tree.binding, &self.tree.context);
        self.hook_entries(n, out);
        if let Kind::Subtree { tree, place: None } = &n.kind {
            out.others
                .push(quote!((&&__bt::Probe::<#ty, #tree>::new()).subtree(r)));
        }
        let Some(k) = &n.keys.expr else {
            return;
        };
        match &n.kind {
            Kind::Condition(e) => out.conditions.add(k, || {
                let status = crate::emit::condition_status(crate::emit::unobserved(), e);
                quote!(#k, |#ctx| #status)
            }),
            // One in a `switch` arm may use the arm's bindings, which a
            // registry cannot give it: it is there only where no arm around
            // it binds a name.
            Kind::Action { expr, inline } if !*inline || !self.in_binding_arm(n.id) => {
                let status = crate::emit::action_status(crate::emit::unobserved(), expr);
                out.actions.add(k, || quote!(#k, |#ctx| #status));
            }
            Kind::Task { expr, ty: task } => out
                .others
                .push(quote!((&&__bt::Probe::<#ty, #task>::new()).task(r, #k, || #expr))),
            Kind::Custom {
                expr,
                ty: node,
                decorator,
            } => {
                let method = if *decorator {
                    quote!(decorator)
                } else {
                    quote!(control)
                };
                out.others
                    .push(quote!((&&__bt::Probe::<#ty, #node>::new()).#method(r, #k, || #expr)));
            }
            Kind::Switch { expr, patterns } => {
                let names = &n.keys.patterns;
                out.switches.add(
                    k,
                    || quote!(#k, |#ctx| match #expr { #(#patterns => #names,)* }),
                );
            }
            Kind::Subtree {
                tree,
                place: Some(place),
            } => {
                out.others.push(quote! {
                    (&&__bt::PlaceProbe::<#ty, _, #tree, _>::new(|#ctx: &mut #ty| &mut #place)).place(r, #k)
                });
            }
            _ => {}
        }
    }
}

/// A tree's registry entries: `(key, closure)` pairs by kind, each closure
/// coerced to the kind's one function-pointer type, and the calls that
/// register the rest.
#[derive(Default)]
struct Entries {
    conditions: Table,
    actions: Table,
    hooks: Table,
    switches: Table,
    others: Vec<TokenStream>,
}

/// One kind's `(key, closure)` pairs, each key once: two leaves of the
/// same canonical text are the same expression, so one entry serves both.
#[derive(Default)]
struct Table {
    keys: std::collections::BTreeSet<String>,
    entries: Vec<TokenStream>,
}

impl Table {
    /// Adds the entry `make` writes under `key`, unless `key` is there.
    fn add(&mut self, key: &str, make: impl FnOnce() -> TokenStream) {
        if self.keys.insert(key.to_owned()) {
            self.entries.push(make());
        }
    }
}

/// Whether a pattern binds a name: by Rust's naming, a lower-case
/// identifier that is not a path segment, a field name or a keyword (an
/// `if` guard binds nothing more).
fn binds(pattern: &TokenStream) -> bool {
    use proc_macro2::TokenTree as T;
    let tokens: Vec<T> = pattern.clone().into_iter().collect();
    for (i, t) in tokens.iter().enumerate() {
        let punct =
            |j: usize, c: char| matches!(tokens.get(j), Some(T::Punct(p)) if p.as_char() == c);
        match t {
            T::Ident(id) if id == "if" => return false,
            T::Group(g) if binds(&g.stream()) => return true,
            T::Ident(id) => {
                let text = id.to_string();
                let lower = text.starts_with(|c: char| c.is_ascii_lowercase())
                    || (text.starts_with('_') && text.len() > 1);
                let keyword = matches!(text.as_str(), "ref" | "mut" | "true" | "false" | "box");
                let path = (i > 0 && punct(i - 1, ':')) || (punct(i + 1, ':') && punct(i + 2, ':'));
                let field = punct(i + 1, ':') && !punct(i + 2, ':');
                if lower && !keyword && !path && !field {
                    return true;
                }
            }
            _ => {}
        }
    }
    false
}
