//! `parallel` (PAR-1 to PAR-3, DIV-2, DIV-3) and `parallel_all` (PALL-1):
//! three bit masks of the children remember, within one activation, which
//! completed, which succeeded and which are running. The masks' own methods
//! (the runtime's `Masks`) record each child and decide; the generated code
//! only ticks the children and halts the running ones once, at the end.

use crate::crate_path::PRIVATE;
use crate::emit::Emitter;
use crate::emit::state::{Field, mask_type};
use crate::emit::tick::Body;
use crate::lower::Runs;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

impl Emitter<'_> {
    /// The masks, where the node can run.
    pub(super) fn parallel_fields(&self, id: usize) -> Vec<Field> {
        let masks = mask_type(self.node(id).children.len());
        let ty = quote!(#PRIVATE::Masks<#masks>);
        vec![Field::slot(self.field(id), ty, self.gate(id))]
    }

    /// PAR-3: halting halts every running child and clears the masks.
    pub(super) fn halt_parallel(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        let bits = mask_type(self.node(id).children.len());
        let get = self.get_masks(id);
        let halt = self.halt_masked(id);
        let clear = quote!(__bt::set_masks::<#bits>(&mut self.#f, __bt::Zero::ZERO););
        quote! {
            let __bt_m = #get;
            #halt
            #clear
        }
    }

    /// Reads the masks of parallel node `id`, their width written, as a slot
    /// compiled out has no type to infer it from.
    fn get_masks(&self, id: usize) -> TokenStream {
        let (f, bits) = (self.field(id), mask_type(self.node(id).children.len()));
        quote!(__bt::get_masks::<#bits>(&self.#f))
    }

    /// Halts every child whose bit is set in `__bt_m.running`.
    pub(super) fn halt_masked(&self, id: usize) -> TokenStream {
        self.node(id)
            .children
            .iter()
            .enumerate()
            .filter(|(_, c)| self.node(**c).runs != Runs::Never)
            .map(|(i, &c)| self.halt_if(i, c, quote!(runs)))
            .collect()
    }

    /// Halts child `c`, the parallel node's `i`th, if `__bt_m.#test(i)`.
    /// A plain action's halt only reports it, so it is one call of
    /// `__bt_m.halt_leaf`, which `Masks` and `Parallel` each implement with
    /// the same test as `runs` and `halts`.
    fn halt_if(&self, i: usize, c: usize, test: TokenStream) -> TokenStream {
        let bit = Literal::u32_unsuffixed(i as u32);
        if self.is_plain_leaf(c) && self.halted_inline(c) {
            let n = Literal::usize_unsuffixed(c);
            return quote!(__bt_m.halt_leaf(#bit, __bt_obs, #n););
        }
        let halt = self.halt_child(c);
        quote!(if __bt_m.#test(#bit) { #halt })
    }

    /// One `||` chain of the children, each ticked unless it completed
    /// earlier in the activation, decided by the runtime's `Parallel`
    /// (`init` builds it); a result halts the running children once and
    /// clears the masks, otherwise they are stored.
    fn parallel_body(&self, id: usize, init: TokenStream, init_args: TokenStream) -> Body {
        let node = self.node(id);
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let bit = Literal::u32_unsuffixed(i as u32);
            quote!(__bt_m.at(#bit) && __bt_m.go(#child))
        });
        let halts = node
            .children
            .iter()
            .enumerate()
            .filter(|(_, c)| self.node(**c).runs != Runs::Never)
            .map(|(i, &c)| self.halt_if(i, c, quote!(halts)));
        let (f, get) = (self.field(id), self.get_masks(id));
        Body {
            stmts: quote! {
                let mut __bt_m = #get.#init(#init_args);
                let __bt_stop = #(#children)||*;
                __bt_m.end(__bt_stop);
                #(#halts)*
            },
            value: quote!(__bt_m.store(&mut self.#f)),
        }
    }

    /// PAR-2: the thresholds are checked after each child. As in BT.CPP, a
    /// threshold written negative counts the children skipped in this tick
    /// toward success as soon as they are seen, so the node never starts a
    /// child it would halt in the same pass; only when every child was
    /// skipped does it return skipped instead (DIV-2). DIV-3: with a
    /// positive threshold, skipped children count as neither; the node
    /// fails once even every running child succeeding is not enough.
    pub(super) fn parallel(
        &self,
        id: usize,
        success: usize,
        failure: usize,
        relative: bool,
    ) -> Body {
        let n = Literal::usize_unsuffixed(self.node(id).children.len());
        let (success, failure) = (
            Literal::usize_unsuffixed(success),
            Literal::usize_unsuffixed(failure),
        );
        self.parallel_body(
            id,
            quote!(parallel),
            quote!(#n, #success, #failure, #relative),
        )
    }

    /// PALL-1: every child not yet completed is ticked each tick; the node
    /// finishes once every child has completed or been skipped.
    pub(super) fn parallel_all(&self, id: usize, max_failures: usize) -> Body {
        let n = Literal::usize_unsuffixed(self.node(id).children.len());
        let max_failures = Literal::usize_unsuffixed(max_failures);
        self.parallel_body(id, quote!(all), quote!(#n, #max_failures))
    }
}
