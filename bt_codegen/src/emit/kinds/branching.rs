//! Conditional controls: `if_then_else` (ITE-1, ITE-2), `while_do_else`
//! (WDE-1) and `switch` (SW-1), with DIV-1 for a skipped condition.

use crate::emit::state::Field;
use crate::emit::{Emitter, block_label};
use crate::lower::{Kind, Runs};
use proc_macro2::{Literal, TokenStream};
use quote::{ToTokens, quote};

/// The state byte of `while_do_else`: the low two bits name the running
/// branch, one more bit says the condition is running.
pub(in crate::emit) mod wde {
    use proc_macro2::Literal;

    /// The mask of the branch bits.
    pub const BRANCH: u8 = 3;
    /// The `do` branch runs.
    pub const DO: u8 = 1;
    /// The `else` branch runs.
    pub const ELSE: u8 = 2;
    /// The condition runs.
    pub const CONDITION: u8 = 4;

    /// The branch mask, `do`, `else` and condition bits as literals for
    /// generated code.
    pub fn literals() -> (Literal, Literal, Literal, Literal) {
        let lit = Literal::u8_unsuffixed;
        (lit(BRANCH), lit(DO), lit(ELSE), lit(CONDITION))
    }
}

impl Emitter<'_> {
    /// One byte for `if_then_else` and `while_do_else` (the phase, or the
    /// running branch and condition bits), a cursor for `switch`; none
    /// needed where the node cannot run.
    pub(super) fn branching_fields(&self, id: usize) -> Vec<Field> {
        let int = match self.node(id).kind {
            Kind::Switch { .. } => self.int(id),
            _ => quote!(u8),
        };
        vec![Field::slot(self.field(id), int, self.gate(id))]
    }

    /// ITE-2: the slot names the child being ticked (0 the condition).
    pub(super) fn halt_if_then_else(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        let arms: TokenStream = (self.node(id).children.iter().enumerate())
            .map(|(i, &c)| self.halt_arm(Literal::u8_unsuffixed(i as u8).into_token_stream(), c))
            .collect();
        let get = Self::get_slot(&f, &quote!(u8));
        let reset = Self::set_slot(&f, &quote!(u8), quote!(0));
        let halt = Self::halt_match(get, arms);
        quote!(#halt #reset)
    }

    /// WDE-1: the state byte says which of the condition and the branches run.
    pub(super) fn halt_while_do_else(&self, id: usize) -> TokenStream {
        let (f, children) = (self.field(id), &self.node(id).children);
        let cond = self.halt_child(children[0]);
        let get = Self::get_slot(&f, &quote!(u8));
        let reset = Self::set_slot(&f, &quote!(u8), quote!(0));
        let (branch, _, _, condition) = wde::literals();
        let cond = (!cond.is_empty()).then(|| quote!(if __bt_st & #condition != 0 { #cond }));
        let branches = self.halt_branches(id, quote!(__bt_st & #branch));
        quote! {
            let __bt_st: u8 = #get;
            #cond
            #branches
            #reset
        }
    }

    /// WDE-1: halts whichever branch of `while_do_else` `id` the branch
    /// bits (`branch`) say runs.
    fn halt_branches(&self, id: usize, branch: TokenStream) -> TokenStream {
        let (_, doing, other, _) = wde::literals();
        let children = &self.node(id).children;
        let arms = [Some(children[1]), children.get(2).copied()]
            .into_iter()
            .zip([doing, other])
            .filter_map(|(c, at)| c.map(|c| self.halt_arm(at.into_token_stream(), c)))
            .collect();
        Self::halt_match(branch, arms)
    }

    /// The slot holds 0 while the condition is being ticked, else the
    /// branch: 1 for `then`, 2 for `else`.
    pub(super) fn if_then_else(&self, id: usize) -> TokenStream {
        let l = block_label("", id);
        let children = &self.node(id).children;
        let f = self.field(id);
        let ty = quote!(u8);
        let (bind, scrutinee) = self.bind(children[0], self.tick(children[0]));
        let then = self.tick(children[1]);
        let on_failure = if children.len() == 3 {
            quote!(__bt_phase = 2)
        } else {
            quote!(break #l __BtFailure)
        };
        let branch = match children.get(2) {
            Some(&e) => {
                let otherwise = self.tick(e);
                quote!(if __bt_phase == 1 { #then } else { #otherwise })
            }
            None => then,
        };
        let get = Self::get_slot(&f, &ty);
        quote! {
            #l: {
                let mut __bt_phase: u8 = #get;
                if __bt_phase == 0 {
                    #bind
                    match #scrutinee {
                        __BtRunning => break #l __BtRunning,
                        __BtSuccess => __bt_phase = 1,
                        __BtFailure => #on_failure,
                        __BtSkipped => break #l __BtSkipped,
                    }
                }
                let __bt_b: ::bt::Status = #branch;
                __bt::stop(&mut self.#f, __bt_b, __bt_phase)
            }
        }
    }

    /// The slot's low two bits name the running branch (1 `do`, 2 `else`);
    /// bit 2 says the condition is running.
    pub(super) fn while_do_else(&self, id: usize) -> TokenStream {
        let l = block_label("", id);
        let (branch, doing, other, condition) = wde::literals();
        let children = &self.node(id).children;
        let f = self.field(id);
        let ty = quote!(u8);
        let (bind, scrutinee) = self.bind(children[0], self.tick(children[0]));
        let body = self.tick(children[1]);
        let halt_do = self.halt_child(children[1]);
        let halt_else = children
            .get(2)
            .map(|&e| self.halt_child(e))
            .unwrap_or_default();
        let reset = Self::set_slot(&f, &ty, quote!(0));
        let halt_branches = self.halt_branches(id, quote!(__bt_branch));
        // Halting a branch that cannot run is nothing, so no test for it.
        let halt_if = |at: &Literal, halt: &TokenStream| {
            (!halt.is_empty()).then(|| quote!(if __bt_branch == #at { #halt }))
        };
        let (stop_do, stop_else) = (halt_if(&doing, &halt_do), halt_if(&other, &halt_else));
        let on_failure = match children.get(2) {
            Some(&e) => {
                let otherwise = self.tick(e);
                quote! {{
                    #stop_do
                    (#other, #otherwise)
                }}
            }
            None => quote! {{
                #stop_do
                #reset
                break #l __BtFailure;
            }},
        };
        let get = Self::get_slot(&f, &ty);
        let mark_cond = Self::set_slot(&f, &ty, quote!(__bt_branch | #condition));
        quote! {
            #l: {
                let __bt_branch: u8 = #get & #branch;
                #bind
                let (__bt_which, __bt_b): (u8, ::bt::Status) = match #scrutinee {
                    __BtRunning => {
                        #mark_cond
                        break #l __BtRunning;
                    }
                    __BtSkipped => {
                        #halt_branches
                        #reset
                        break #l __BtSkipped;
                    }
                    __BtSuccess => {
                        #stop_else
                        (#doing, #body)
                    }
                    __BtFailure => #on_failure,
                };
                __bt::stop(&mut self.#f, __bt_b, __bt_which)
            }
        }
    }

    /// SW-1: the running arm (plus one) is remembered, so that choosing a
    /// different arm halts it first, through one method per switch (the
    /// arms' patterns may bind names, so the arm is chosen and ticked in one
    /// `match`).
    pub(super) fn switch(
        &self,
        id: usize,
        expr: &TokenStream,
        patterns: &[TokenStream],
    ) -> TokenStream {
        let can_halt = self.arms_can_run(id);
        let (ctx, others) = (self.ctx(), Self::halt_others(id));
        let arms =
            self.node(id)
                .children
                .iter()
                .zip(patterns)
                .enumerate()
                .map(|(i, (&c, pattern))| {
                    let mark = self.index(id, i + 1);
                    let child = self.tick(c);
                    let halt = can_halt
                        .then(|| quote!(self.#others(#ctx, __bt_obs, __bt_running, #mark);));
                    quote! {
                        #pattern => {
                            #halt
                            (#mark, #child)
                        }
                    }
                });
        let get = self.get(id);
        let f = self.field(id);
        quote! {{
            let __bt_running = #get;
            let (__bt_arm, __bt_b) = match #expr {
                #(#arms)*
            };
            __bt::stop(&mut self.#f, __bt_b, __bt_arm)
        }}
    }

    /// Whether any arm of switch `id` can run, so that there is ever an arm
    /// to halt.
    pub(in crate::emit) fn arms_can_run(&self, id: usize) -> bool {
        let children = &self.node(id).children;
        children.iter().any(|&c| self.node(c).runs != Runs::Never)
    }

    /// The name of switch `id`'s method that halts its running arm unless
    /// it is the one chosen.
    fn halt_others(id: usize) -> proc_macro2::Ident {
        quote::format_ident!("__bt_halt_others_{}", id)
    }

    /// Switch `id`'s method halting the running arm (`running`, the arm plus
    /// one, 0 for none) when the arm chosen (`chosen`) is another.
    pub(in crate::emit) fn halt_others_method(&self, id: usize) -> TokenStream {
        let halt = self.halt_running_child(id, 1, quote!(__bt_running));
        let (ctx, ty, int) = (self.ctx(), &self.tree.context, self.int(id));
        let f = Self::halt_others(id);
        let (params, clause) = self.method_generics(true);
        quote! {
            #[inline]
            fn #f #params (&mut self, #ctx: &mut #ty, __bt_obs: &mut O, __bt_running: #int, __bt_chosen: #int) #clause {
                if __bt_running != __bt_chosen {
                    #halt
                }
            }
        }
    }
}
