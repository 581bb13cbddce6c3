//! What code outside the tree sees: the inherent API, so calling it needs
//! no trait in scope. A tree with errors gets the same through its stub, so
//! one mistake in a tree is one error however much code uses it.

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
                pub const NODES: &'static [::bt::NodeInfo] = #nodes;

                /// A `bt::Recorder` of this tree's node statuses, for renderings.
                pub const fn recorder() -> ::bt::Recorder<{ #count }> {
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

    /// `Default` (an idle tree) and a `Debug` that names the tree without
    /// listing its state.
    fn std_impls(&self) -> TokenStream {
        let name = self.name;
        let (own, own_where) = (self.generics.own_params(), self.generics.own_where());
        quote! {
            impl #own ::core::default::Default for #name #own #own_where {
                fn default() -> Self {
                    Self::new()
                }
            }

            impl #own ::core::fmt::Debug for #name #own #own_where {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    f.debug_struct(::core::stringify!(#name)).finish_non_exhaustive()
                }
            }
        }
    }
}
