//! What code outside the tree sees: the inherent API, so calling it needs
//! no trait in scope. A tree with errors gets the same through its stub, so
//! one mistake in a tree is one error however much code uses it.

use super::state::FieldKind;
use crate::crate_path::PRIVATE;
use crate::generics::Split;
use proc_macro2::{Ident, TokenStream};
use quote::quote;

/// A tree's header: all the public API depends on.
pub(crate) struct Surface<'a> {
    pub name: &'a Ident,
    pub binding: &'a Ident,
    pub context: &'a TokenStream,
    pub generics: &'a Split,
    /// The node count as a constant expression `Recorder` can take: a
    /// literal for a struct with parameters, whose own constants a type
    /// cannot name on stable Rust.
    pub node_count: TokenStream,
    /// The state's fields: name, type and whose type it is.
    pub fields: Vec<(Ident, TokenStream, FieldKind)>,
}

impl Surface<'_> {
    /// The inherent constants and methods, and `Default` and `Debug`.
    /// `inits` are the state fields' idle values, `nodes` the expression of
    /// the `NODES` table.
    pub(crate) fn inherent(
        &self,
        constant: bool,
        inits: TokenStream,
        nodes: TokenStream,
    ) -> TokenStream {
        let name = self.name;
        let constness = constant.then(|| quote!(const));
        let (ticks, std) = (self.ticks(), self.std_impls());
        let (own, own_where, count) = (
            self.generics.own_params(),
            self.generics.own_where(),
            &self.node_count,
        );
        quote! {
            #[allow(dead_code)]
            impl #own #name #own #own_where {
                /// How many nodes the tree has, subtrees included: the size
                /// of `bt::Recorder`, `bt::Stats` and other observers.
                pub const NODE_COUNT: usize = Self::NODES.len();

                /// Every node's metadata, numbered in pre-order with subtrees
                /// spliced in (the same table as `bt::Tree::NODES`).
                pub const NODES: &'static [::bt::NodeInfo<'static>] = #nodes;

                /// A `bt::Recorder` of this tree's node statuses, for renderings.
                pub const fn recorder() -> ::bt::Recorder<'static, { #count }> {
                    ::bt::Recorder::new(Self::NODES)
                }

                /// A tree with every node idle.
                #[must_use]
                pub #constness fn new() -> Self {
                    Self { #inits }
                }

                #ticks
            }

            #std
        }
    }

    /// The tick and halt methods, which forward to `bt::Tree` so that
    /// calling them needs no trait in scope.
    fn ticks(&self) -> TokenStream {
        let Surface {
            binding: ctx,
            context: ty,
            generics,
            ..
        } = self;
        let (plain, clause) = (
            generics.method_params(TokenStream::new()),
            generics.method_where(),
        );
        let observed = generics.method_params(quote!(O: ::bt::Observer));
        quote! {
                /// Ticks the tree from the root and returns the root's status
                /// (passes again while a yielding node asks to be woken: TICK-2 of bt's semantics).
                #[inline]
                pub fn tick #plain (&mut self, #ctx: &mut #ty) -> ::bt::Status #clause {
                    <Self as ::bt::Tree<#ty>>::tick(self, #ctx)
                }

                /// Ticks the tree, reporting each node's events to `observer`.
                #[inline]
                pub fn tick_with #observed (&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status #clause {
                    <Self as ::bt::Tree<#ty>>::tick_with(self, #ctx, observer)
                }

                /// Exactly one pass from the root (TICK-1 of bt's semantics).
                #[inline]
                pub fn tick_exactly_once #plain (&mut self, #ctx: &mut #ty) -> ::bt::Status #clause {
                    <Self as ::bt::Tree<#ty>>::tick_exactly_once(self, #ctx)
                }

                /// Halts every running node, so that no action is left running, then
                /// resets every other node as a halt does (TICK-4).
                #[inline]
                pub fn halt #plain (&mut self, #ctx: &mut #ty) #clause {
                    <Self as ::bt::Tree<#ty>>::halt(self, #ctx)
                }

                /// Halts every running node, reporting each halt to `observer`.
                #[inline]
                pub fn halt_with #observed (&mut self, #ctx: &mut #ty, observer: &mut O) #clause {
                    <Self as ::bt::Tree<#ty>>::halt_with(self, #ctx, observer)
                }
        }
    }

    /// Whether the state holds only the runtime's types: it then derives
    /// `Clone`, `Copy`, `PartialEq`, `Eq` and `Hash`.
    fn plain_data(&self) -> bool {
        self.fields.iter().all(|f| f.2 == FieldKind::Runtime)
    }

    /// Whether the state is plain data and the struct has no parameters:
    /// `Clone` is then a copy and `Eq` an empty impl, which rustc checks
    /// faster than the derives' assertions on every field.
    fn plain_copy(&self) -> bool {
        self.plain_data() && self.generics.own_params().is_empty()
    }

    /// The derives the struct carries.
    pub(crate) fn derives(&self) -> TokenStream {
        let std = self.plain_data().then(|| {
            // Without parameters, `Clone` and `Eq` are written (`std_impls`).
            let derived = (!self.plain_copy()).then(|| quote!(::core::clone::Clone, ::core::cmp::Eq,));
            quote!(#[derive(#derived ::core::marker::Copy, ::core::cmp::PartialEq, ::core::hash::Hash)])
        });
        let serde = cfg!(feature = "serde").then(|| self.serde_derives());
        quote!(#std #serde)
    }

    /// `Serialize` and `Deserialize` through the runtime's serde, bounded
    /// as the other impls are by what the tasks and subtrees have.
    fn serde_derives(&self) -> TokenStream {
        let serde = quote!(#PRIVATE::serde);
        let krate = serde.to_string();
        quote! {
            #[derive(#serde::Serialize, #serde::Deserialize)]
            #[serde(crate = #krate)]
        }
    }

    /// With the `serde` feature, a task's or subtree's field is bounded by
    /// its own type's serde impls (higher-ranked, as the other impls are).
    /// The bound is a string, which serde reads with the string's span: it
    /// is given the type's, so a mistake in the type is reported once.
    pub(crate) fn serde_field_attr(ty: &TokenStream, kind: FieldKind) -> TokenStream {
        if !cfg!(feature = "serde") || kind == FieldKind::Runtime {
            return TokenStream::new();
        }
        let serde = quote!(#PRIVATE::serde);
        let span = crate::lower::first_span(ty);
        let lit = |tr: TokenStream| {
            let mut l = proc_macro2::Literal::string(&quote!(for<'__bt> #ty: #tr).to_string());
            l.set_span(span);
            l
        };
        let (ser, de) = (
            lit(quote!(#serde::Serialize)),
            lit(quote!(#serde::Deserialize<'de>)),
        );
        quote!(#[serde(bound(serialize = #ser, deserialize = #de))])
    }

    /// `Default` (an idle tree), and the state as plain data: `Clone`,
    /// `Copy`, `PartialEq`, `Eq`, `Hash` and a `Debug` that shows only what
    /// is not idle (the running nodes' state). Each holds where the tasks
    /// and subtrees allow it: their bounds are higher-ranked so that a
    /// task that is not `Clone` makes the impl not apply rather than an
    /// error.
    fn std_impls(&self) -> TokenStream {
        let name = self.name;
        let (own, own_where) = (self.generics.own_params(), self.generics.own_where());
        let data = self.data_impls();
        let debug = self.debug_impl();
        quote! {
            impl #own ::core::default::Default for #name #own #own_where {
                fn default() -> Self {
                    Self::new()
                }
            }

            #data

            #debug
        }
    }

    /// The where clause of a std trait's impl: the tree's own predicates,
    /// `tr` of every task and subtree, and `sub` of every subtree.
    fn bounds(&self, tr: TokenStream, sub: TokenStream) -> TokenStream {
        let preds: Vec<TokenStream> = self
            .fields
            .iter()
            .filter_map(|(_, ty, kind)| match kind {
                FieldKind::Runtime => None,
                FieldKind::Task => Some(quote!(for<'__bt> #ty: #tr)),
                FieldKind::Subtree => Some(quote!(for<'__bt> #ty: #tr #sub)),
            })
            .collect();
        let own = self.generics.own_predicates();
        match (own.is_empty(), preds.is_empty()) {
            (true, true) => TokenStream::new(),
            _ => quote!(where #(#own,)* #(#preds),*),
        }
    }

    /// `Clone`, `Copy`, `PartialEq`, `Eq` and `Hash`. A state of the
    /// runtime's types only derives them, as rustc builds derives faster
    /// than written impls, except for the two a copy makes trivial.
    fn data_impls(&self) -> TokenStream {
        let name = self.name;
        if self.plain_copy() {
            return quote! {
                impl ::core::clone::Clone for #name {
                    #[inline]
                    fn clone(&self) -> Self {
                        *self
                    }
                }

                impl ::core::cmp::Eq for #name {}
            };
        }
        if self.plain_data() {
            return TokenStream::new();
        }
        let own = self.generics.own_params();
        let names: Vec<&Ident> = self.fields.iter().map(|f| &f.0).collect();
        let std = |tr: TokenStream| self.bounds(tr, TokenStream::new());
        let clone_where = std(quote!(::core::clone::Clone));
        let copy_where = std(quote!(::core::marker::Copy));
        let eq_where = std(quote!(::core::cmp::PartialEq));
        let full_eq_where = std(quote!(::core::cmp::Eq));
        let hash_where = std(quote!(::core::hash::Hash));
        let eq = if names.is_empty() {
            quote!(let _ = other; true)
        } else {
            quote!(#(self.#names == other.#names)&&*)
        };
        let hash = if names.is_empty() {
            quote!(let _ = state;)
        } else {
            quote!(#(::core::hash::Hash::hash(&self.#names, state);)*)
        };
        quote! {
            #[allow(clippy::non_canonical_clone_impl)]
            impl #own ::core::clone::Clone for #name #own #clone_where {
                #[inline]
                fn clone(&self) -> Self {
                    Self { #(#names: ::core::clone::Clone::clone(&self.#names),)* }
                }
            }

            impl #own ::core::marker::Copy for #name #own #copy_where {}

            impl #own ::core::cmp::PartialEq for #name #own #eq_where {
                #[inline]
                fn eq(&self, other: &Self) -> bool {
                    #eq
                }
            }

            impl #own ::core::cmp::Eq for #name #own #full_eq_where {}

            impl #own ::core::hash::Hash for #name #own #hash_where {
                fn hash<H: ::core::hash::Hasher>(&self, state: &mut H) {
                    #hash
                }
            }
        }
    }

    /// A `Debug` that shows only the state that is not idle.
    fn debug_impl(&self) -> TokenStream {
        let name = self.name;
        let own = self.generics.own_params();
        // A subtree is shown when it is not idle, which asks for its `==`.
        let debug_where = self.bounds(
            quote!(::core::fmt::Debug),
            quote!(+ ::core::cmp::PartialEq + ::core::default::Default),
        );
        // A task or subtree is shown through its own impls, named with its
        // type, so that the impl's own bounds are what proves them.
        let shown = self.fields.iter().map(|(f, ty, kind)| {
            let label = f.to_string();
            match kind {
                FieldKind::Runtime => quote!(__bt_show(&mut s, #label, &self.#f);),
                FieldKind::Task => quote!(if self.#f.running() { s.field(#label, &self.#f); }),
                FieldKind::Subtree => quote! {
                    if self.#f != <#ty as ::core::default::Default>::default() { s.field(#label, &self.#f); }
                },
            }
        });
        quote! {
            impl #own ::core::fmt::Debug for #name #own #debug_where {
                // Inline, so that it is compiled only where a state is shown.
                #[inline]
                #[allow(unused_mut)]
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    #[allow(unused_imports)]
                    use #PRIVATE::show as __bt_show;
                    let mut s = f.debug_struct(::core::stringify!(#name));
                    #(#shown)*
                    s.finish_non_exhaustive()
                }
            }
        }
    }
}
