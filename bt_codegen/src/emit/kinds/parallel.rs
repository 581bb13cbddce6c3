//! `parallel` (PAR-1 to PAR-3, DIV-2, DIV-3) and `parallel_all` (PALL-1):
//! three bit masks of the children remember, within one activation, which
//! completed, which succeeded and which are running. The masks' own methods
//! (the runtime's `Masks`) record each child and decide; the generated code
//! only ticks the children and halts the running ones once, at the end.

use crate::emit::state::{Field, mask_type};
use crate::emit::{Emitter, block_label};
use crate::lower::Runs;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

impl Emitter<'_> {
    /// The masks, where the node can run.
    pub(super) fn parallel_fields(&self, id: usize) -> Vec<Field> {
        let masks = mask_type(self.node(id).children.len());
        let ty = quote!(::bt::__private_0_1_0::Masks<#masks>);
        vec![Field::slot(self.field(id), ty, self.gate(id))]
    }

    /// PAR-3: halting halts every running child and clears the masks.
    pub(super) fn halt_parallel(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        let bits = mask_type(self.node(id).children.len());
        let ty = quote!(__bt::Masks<#bits>);
        let get = Self::get_slot(&f, &ty);
        let halt = self.halt_masked(id);
        let clear = Self::set_slot(&f, &ty, quote!(__bt::Zero::ZERO));
        quote! {
            let __bt_m = #get;
            #halt
            #clear
        }
    }

    fn masks_type(&self, id: usize) -> TokenStream {
        let bits = mask_type(self.node(id).children.len());
        quote!(__bt::Masks<#bits>)
    }

    /// Halts every child whose bit is set in `__bt_m.running`.
    pub(super) fn halt_masked(&self, id: usize) -> TokenStream {
        self.node(id)
            .children
            .iter()
            .enumerate()
            .filter(|(_, c)| self.node(**c).runs != Runs::Never)
            .map(|(i, &c)| {
                let bit = Literal::u32_unsuffixed(i as u32);
                let halt = self.halt_child(c);
                quote!(if __bt_m.runs(#bit) { #halt })
            })
            .collect()
    }

    /// Ticks each child not yet completed, recording it in `__bt_m`;
    /// `check` follows each child ticked. A child completed earlier in the
    /// activation changes nothing the check reads: the masks are as the
    /// last check (or the last tick, which returned running) left them.
    fn parallel_children(&self, id: usize, check: &TokenStream) -> TokenStream {
        self.node(id)
            .children
            .iter()
            .enumerate()
            .map(|(i, &c)| {
                let child = self.tick(c);
                let bit = Literal::u32_unsuffixed(i as u32);
                quote! {
                    if __bt_m.pending(#bit) {
                        let __bt_c = #child;
                        __bt_skipped += __bt_m.record(#bit, __bt_c);
                        #check
                    }
                }
            })
            .collect()
    }

    /// PAR-2: the thresholds are checked after each child. As in BT.CPP, a
    /// threshold written negative counts the children skipped in this tick
    /// toward success as soon as they are seen, so the node never starts a
    /// child it would halt in the same pass; only when every child was
    /// skipped does it return skipped instead (DIV-2).
    pub(super) fn parallel(
        &self,
        id: usize,
        success: usize,
        failure: usize,
        relative: bool,
    ) -> TokenStream {
        let l = block_label("", id);
        let n = Literal::usize_unsuffixed(self.node(id).children.len());
        let (success, failure) = (
            Literal::usize_unsuffixed(success),
            Literal::usize_unsuffixed(failure),
        );
        let check = quote! {
            if let __BtSome(__bt_r) = __bt_m.verdict(#n, #success, #failure, #relative, __bt_skipped) {
                break #l __bt_r;
            }
        };
        let children = self.parallel_children(id, &check);
        // DIV-3: with a positive threshold, skipped children count as
        // neither; fail once even every running child succeeding is not enough.
        let unreachable =
            (!relative).then(|| quote!(if __bt_m.unreachable(#success) { break #l __BtFailure; }));
        self.masks_block(id, children, unreachable.unwrap_or_default())
    }

    /// PALL-1: every child not yet completed is ticked each tick; the node
    /// finishes once every child has completed or been skipped.
    pub(super) fn parallel_all(&self, id: usize, max_failures: usize) -> TokenStream {
        let l = block_label("", id);
        let n = Literal::usize_unsuffixed(self.node(id).children.len());
        let max_failures = Literal::usize_unsuffixed(max_failures);
        let children = self.parallel_children(id, &TokenStream::new());
        let finish = quote! {
            if let __BtSome(__bt_r) = __bt_m.all_done(#n, #max_failures, __bt_skipped) {
                break #l __bt_r;
            }
        };
        self.masks_block(id, children, finish)
    }

    /// The code both parallel nodes share: read the masks, tick the
    /// children, skip when every child skipped, then `finish` (which may
    /// break out with a result), else run. A result halts the running
    /// children once and clears the masks; otherwise they are stored.
    fn masks_block(&self, id: usize, children: TokenStream, finish: TokenStream) -> TokenStream {
        let l = block_label("", id);
        let n = Literal::usize_unsuffixed(self.node(id).children.len());
        let (f, ty) = (self.field(id), self.masks_type(id));
        let get = Self::get_slot(&f, &ty);
        let store = Self::set_slot(&f, &ty, quote!(__bt_m));
        let clear = Self::set_slot(&f, &ty, quote!(__bt::Zero::ZERO));
        let halt = self.halt_masked(id);
        quote! {{
            let mut __bt_m = #get;
            let __bt_r = #l: {
                let mut __bt_skipped = 0;
                #children
                if __bt_skipped == #n {
                    break #l __BtSkipped;
                }
                #finish
                __BtRunning
            };
            match __bt_r {
                __BtSuccess | __BtFailure => {
                    #halt
                    #clear
                }
                _ => { #store }
            }
            __bt_r
        }}
    }
}
