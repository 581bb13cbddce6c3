//! Errors at the user's own tokens, and the stub a tree with errors still
//! gets, so one mistake gives one error rather than a cascade at every use.

use crate::lower::header_ident;
use crate::source_map::SourceMap;
use proc_macro2::TokenStream;
use quote::quote;

/// A grammar error as a `syn::Error` spanning the tokens it is about.
pub fn error(map: &SourceMap, e: &bt_grammar::Error) -> syn::Error {
    let message = match &e.help {
        Some(help) => format!("{}; {help}", e.message),
        None => e.message.clone(),
    };
    syn::Error::new_spanned(map.error_tokens(e.span), message)
}

/// The tree's struct and API with bodies that do nothing, for a tree whose
/// body had errors: code that uses the tree then still type-checks.
pub fn stub(map: &SourceMap, tree: &bt_grammar::Tree) -> TokenStream {
    let (Ok(name), Ok(ctx)) = (
        header_ident(map, tree.name.span),
        header_ident(map, tree.binding.span),
    ) else {
        return TokenStream::new();
    };
    let vis = tree.vis.map(|v| map.tokens(v)).unwrap_or_default();
    let ty = map.tokens(tree.context);
    quote! {
        #vis struct #name {}

        #[allow(dead_code, unused_variables)]
        impl #name {
            pub const fn new() -> Self { Self {} }
            pub fn tick(&mut self, #ctx: &mut #ty) -> ::bt::Status { ::bt::Status::Failure }
            pub fn tick_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status {
                ::bt::Status::Failure
            }
            pub fn tick_exactly_once(&mut self, #ctx: &mut #ty) -> ::bt::Status { ::bt::Status::Failure }
            pub fn halt(&mut self, #ctx: &mut #ty) {}
            pub fn halt_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) {}
        }

        impl ::core::default::Default for #name {
            fn default() -> Self { Self::new() }
        }

        #[allow(unused_variables)]
        impl ::bt::Tree for #name {
            type Context = #ty;
            const NODES: &'static [::bt::NodeInfo] = &[];
            const __CAN_RUN: bool = false;
            const __YIELDS: bool = false;
            fn tick_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status {
                ::bt::Status::Failure
            }
            fn halt_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) {}
            fn __pass<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O, wake: &mut bool) -> ::bt::Status {
                ::bt::Status::Failure
            }
        }
    }
}
