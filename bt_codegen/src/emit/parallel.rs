//! `parallel` (PAR-1 to PAR-3, DIV-2, DIV-3) and `parallel_all` (PALL-1):
//! three bit masks of the children remember, within one activation, which
//! completed, which succeeded and which are running.

use super::state::mask_type;
use super::{Emitter, label};
use crate::lower::Runs;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

impl Emitter<'_> {
    fn masks_field(&self, id: usize) -> (proc_macro2::Ident, TokenStream) {
        let bits = mask_type(self.node(id).children.len());
        (self.field(id), quote!(::bt::__private::Masks<#bits>))
    }

    /// Halts every child whose bit is set in `__bt_m.running`.
    pub(super) fn halt_masked(&self, id: usize) -> TokenStream {
        let bits = mask_type(self.node(id).children.len());
        self.node(id)
            .children
            .iter()
            .enumerate()
            .filter(|(_, c)| self.node(**c).runs != Runs::Never)
            .map(|(i, &c)| {
                let bit = Literal::usize_unsuffixed(i);
                let halt = self.halt_child(c);
                quote!(if __bt_m.running & ((1 as #bits) << #bit) != 0 { #halt })
            })
            .collect()
    }

    /// Ticks each child not yet completed, updating `__bt_m` and `__bt_skipped`;
    /// `check(i)` follows child `i`.
    fn parallel_children(&self, id: usize, check: impl Fn(usize) -> TokenStream) -> TokenStream {
        let bits = mask_type(self.node(id).children.len());
        self.node(id)
            .children
            .iter()
            .enumerate()
            .map(|(i, &c)| {
                let child = self.tick(c);
                let bit = Literal::usize_unsuffixed(i);
                let check_i = check(i);
                quote! {
                    let __bt_bit: #bits = (1 as #bits) << #bit;
                    if __bt_m.done & __bt_bit == 0 {
                        match #child {
                            __BtSuccess => {
                                __bt_m.done |= __bt_bit;
                                __bt_m.ok |= __bt_bit;
                                __bt_m.running &= !__bt_bit;
                            }
                            __BtFailure => {
                                __bt_m.done |= __bt_bit;
                                __bt_m.running &= !__bt_bit;
                            }
                            __BtRunning => __bt_m.running |= __bt_bit,
                            __BtSkipped => {
                                __bt_m.running &= !__bt_bit;
                                __bt_skipped += 1;
                            }
                        }
                    }
                    #check_i
                }
            })
            .collect()
    }

    /// PAR-2: the thresholds are checked after each child; either result
    /// halts the running children and clears the masks.
    pub(super) fn parallel(
        &self,
        id: usize,
        success: usize,
        failure: usize,
        relative: bool,
    ) -> TokenStream {
        let l = label("", id);
        let n = self.node(id).children.len();
        let (f, ty) = self.masks_field(id);
        let halt = self.halt_masked(id);
        let finish = |result: TokenStream| {
            let clear = Self::set_slot(&f, &ty, quote!(::bt::__private::Zero::ZERO));
            quote!({ #halt #clear break #l #result; })
        };
        let (succeed, fail) = (finish(quote!(__BtSuccess)), finish(quote!(__BtFailure)));
        // As in BT.CPP, a threshold written negative counts the children
        // skipped in this tick toward success as soon as they are seen, so
        // the node never starts a child it would halt in the same pass. Only
        // after the last child can every child have been skipped; then the
        // node returns skipped instead (DIV-2).
        let check = |i: usize| {
            let skipped_succeed = relative.then(|| {
                let not_all = (i + 1 == n).then(|| quote!(__bt_skipped < #n &&));
                quote!(|| (#not_all __bt_skipped + __bt_successes >= #success))
            });
            quote! {
                let __bt_successes = __bt_m.ok.count_ones() as usize;
                let __bt_failures = (__bt_m.done & !__bt_m.ok).count_ones() as usize;
                if __bt_successes >= #success #skipped_succeed #succeed
                if __bt_failures >= #failure || #n - __bt_failures < #success #fail
            }
        };
        let children = self.parallel_children(id, check);
        // DIV-3: with a positive threshold, skipped children count as
        // neither; fail once even every running child succeeding is not enough.
        let unreachable = (!relative).then(|| {
            quote! {
                if (__bt_m.ok.count_ones() + __bt_m.running.count_ones()) < #success as u32 #fail
            }
        });
        self.masks_block(id, children, unreachable.unwrap_or_default())
    }

    /// The block both parallel nodes share: read the masks, tick the
    /// children, skip when every child skipped, then `finish` (which may
    /// break out with a result), else store the masks and run.
    fn masks_block(&self, id: usize, children: TokenStream, finish: TokenStream) -> TokenStream {
        let l = label("", id);
        let n = self.node(id).children.len();
        let (f, ty) = self.masks_field(id);
        let get = Self::get_slot(&f, &ty);
        let store = Self::set_slot(&f, &ty, quote!(__bt_m));
        quote! {
            #l: {
                let mut __bt_m = #get;
                let mut __bt_skipped: usize = 0;
                #children
                if __bt_skipped == #n {
                    break #l __BtSkipped;
                }
                #finish
                #store
                __BtRunning
            }
        }
    }

    /// PALL-1: every child not yet completed is ticked each tick; the node
    /// finishes once every child has completed or been skipped.
    pub(super) fn parallel_all(&self, id: usize, max_failures: usize) -> TokenStream {
        let l = label("", id);
        let n = self.node(id).children.len();
        let (f, ty) = self.masks_field(id);
        let children = self.parallel_children(id, |_| TokenStream::new());
        let clear = Self::set_slot(&f, &ty, quote!(::bt::__private::Zero::ZERO));
        let finish = quote! {
            if __bt_skipped + __bt_m.done.count_ones() as usize >= #n {
                let __bt_failures = (__bt_m.done & !__bt_m.ok).count_ones() as usize;
                #clear
                break #l if __bt_failures >= #max_failures { __BtFailure } else { __BtSuccess };
            }
        };
        self.masks_block(id, children, finish)
    }
}
