//! `Name::registry()`: the tree's own leaves, guards, hooks, tasks, custom
//! nodes and switch selectors, each under the canonical text of its
//! expression (`bt_grammar::leaf_key`), so that `bt::dynamic::DynTree` can
//! load this tree's text, or an edited one, over the Rust the program was
//! built with. Behind the facade's `dynamic` feature, through its
//! `__bt_dynamic!` macro, since generated code cannot test a feature of
//! `bt` itself.

use super::Emitter;
use crate::lower::Kind;
use bt_grammar::Builtin;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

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
        let entries: Vec<TokenStream> = self
            .tree
            .nodes
            .iter()
            .flat_map(|n| self.entries(n))
            .collect();
        let timed = self.tree.nodes.iter().any(|n| {
            matches!(
                n.kind,
                Kind::Decorator(
                    bt_grammar::Decorator::Delay(_) | bt_grammar::Decorator::Timeout(_)
                ) | Kind::Builtin(Builtin::Sleep(_))
            )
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
                        // One type for every leaf of a kind: the registry's
                        // methods are then compiled once, not once a leaf.
                        type __BtIf = fn(&mut #ty) -> bool;
                        type __BtAct = fn(&mut #ty) -> ::bt::Status;
                        type __BtHook = fn(&mut #ty);
                        type __BtPick = fn(&mut #ty) -> &'static str;
                        let r = ::bt::dynamic::Registry::new();
                        #clock
                        #(let r = #entries;)*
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

    /// The registry entries node `n` brings: its guards and hooks, then
    /// what its kind names.
    fn entries(&self, n: &crate::lower::Node) -> Vec<TokenStream> {
        use bt_grammar::HookKind as H;
        let (name, ctx, ty) = (&self.tree.name, &self.tree.binding, &self.tree.context);
        let h = &n.hooks;
        let mut out = Vec::new();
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
                // The tick's own shape, so a mistake in it is one error.
                out.push(
                    quote!(r.condition_mut(#k, (|#ctx: &mut #ty| if #e { true } else { false }) as __BtIf)),
                );
            }
            if let Some(e) = hook {
                out.push(quote!(r.action(#k, (|#ctx: &mut #ty| { let _ = #e; }) as __BtHook)));
            }
        }
        if let Kind::Subtree { tree, place: None } = &n.kind {
            out.push(quote!((&&__bt::Probe::<#ty, #tree>::new()).subtree(r)));
        }
        let Some(k) = &n.keys.expr else {
            return out;
        };
        match &n.kind {
            Kind::Condition(e) => out
                .push(quote!(r.condition_mut(#k, (|#ctx: &mut #ty| if #e { true } else { false }) as __BtIf))),
            // An action's function is already there (its opaque result
            // borrows the context, hence the status).
            Kind::Action { inline: false, .. } => {
                let f = format_ident!("__bt_action_{}", n.id);
                out.push(quote! {
                    r.action(#k, (|#ctx: &mut #ty| ::bt::IntoStatus::into_status(#name::#f(#ctx))) as __BtAct)
                });
            }
            // One in a `switch` arm may use the arm's bindings, which a
            // registry cannot give it: it is there only where no arm around
            // it binds a name.
            Kind::Action { expr, inline: true } if !self.in_binding_arm(n.id) => {
                out.push(
                    quote!(r.action(#k, (|#ctx: &mut #ty| ::bt::IntoStatus::into_status(#expr)) as __BtAct)),
                );
            }
            Kind::Task { expr, ty: task } => {
                out.push(quote!((&&__bt::Probe::<#ty, #task>::new()).task(r, #k, || #expr)))
            }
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
                out.push(quote!((&&__bt::Probe::<#ty, #node>::new()).#method(r, #k, || #expr)));
            }
            Kind::Switch { expr, patterns } => {
                let names = &n.keys.patterns;
                out.push(quote! {
                    r.switch(#k, (|#ctx: &mut #ty| match #expr { #(#patterns => #names,)* }) as __BtPick)
                });
            }
            Kind::Subtree {
                tree,
                place: Some(place),
            } => {
                out.push(quote! {
                    (&&__bt::PlaceProbe::<#ty, _, #tree, _>::new(|#ctx: &mut #ty| &mut #place)).place(r, #k)
                });
            }
            _ => {}
        }
        out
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
