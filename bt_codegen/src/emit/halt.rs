//! Halting (docs/semantics.md HALT-1): a method per node that can run, which halts
//! the node's running children top-down, resets its own state as its row
//! says, then runs its `#[on_halted]` hook and reports the halt. Only
//! running nodes are halted: callers know which child is running.

use super::Emitter;
use crate::lower::{Kind, Runs};
use bt_grammar::{Builtin, Control, Decorator};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};

impl Emitter<'_> {
    /// The halt methods of every node that can run.
    pub(super) fn halt_methods(&self) -> TokenStream {
        let ctx = self.ctx();
        let ty = &self.tree.context;
        self.tree
            .nodes
            .iter()
            .filter(|n| n.runs != Runs::Never && !self.halted_inline(n.id))
            .map(|node| {
                let name = format_ident!("__bt_halt_{}", node.id);
                let body = self.halt_body(node.id);
                let guard = (node.hooks.has_guards()).then(|| {
                    Self::set_slot(
                        &self.field_of(node.id, super::state::GUARDED_RUNNING),
                        &quote!(bool),
                        quote!(false),
                    )
                });
                let hook = node
                    .hooks
                    .on_halted
                    .as_ref()
                    .map(|e| quote_spanned!(crate::lower::first_span(e)=> #e;));
                let n = Literal::usize_unsuffixed(node.id);
                // Whether the node can run is known at compile time: the
                // check makes the whole method vanish when it cannot.
                let gate = (node.runs == Runs::Typed).then(|| {
                    let gate = self.gate(node.id);
                    quote!(if !#gate { return; })
                });
                quote! {
                    #[inline]
                    fn #name<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, __bt_obs: &mut O) {
                        #gate
                        #body
                        #guard
                        #hook
                        __bt_obs.on_halt(#n);
                    }
                }
            })
            .collect()
    }

    /// What halting node `id` does to its children and its own state, by
    /// kind.
    fn halt_body(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        match &self.node(id).kind {
            // LEAF-4: halting forgets the start.
            Kind::Builtin(Builtin::Sleep(1..)) => quote!(self.#f = ::core::option::Option::None;),
            Kind::Condition(_) | Kind::Action { .. } | Kind::Builtin(_) => TokenStream::new(),
            Kind::Task { expr, .. } => {
                let run = self.run_task(id, expr, true);
                quote!(#run;)
            }
            Kind::Subtree { .. } => self.halt_subtree(id),
            Kind::Control(
                Control::Sequence
                | Control::Fallback
                | Control::ReactiveSequence
                | Control::ReactiveFallback,
            )
            | Kind::Switch { .. } => {
                let running = self.halt_running_child(id, 1, self.get(id), None);
                let reset = self.set(id, quote!(0));
                quote!(#running #reset)
            }
            // SEQM-2: keeps its place.
            Kind::Control(Control::SequenceWithMemory) => {
                let halt = self.halt_running_child(id, 0, quote!(self.#f), None);
                self.if_child_running(id, halt)
            }
            Kind::Control(Control::Parallel { .. } | Control::ParallelAll { .. }) => {
                self.halt_parallel(id)
            }
            Kind::Control(Control::IfThenElse) => self.halt_if_then_else(id),
            Kind::Control(Control::WhileDoElse) => self.halt_while_do_else(id),
            Kind::Decorator(d) => self.halt_decorator(id, *d),
        }
    }

    /// `halt` behind the node's "child is running" flag where it keeps one
    /// (a yielding node: the cursor alone cannot say).
    fn if_child_running(&self, id: usize, halt: TokenStream) -> TokenStream {
        if crate::lower::yields(self.node(id)) {
            self.flagged(id, halt)
        } else {
            halt
        }
    }

    /// `halt` if the node's "child is running" flag is set, then the flag
    /// cleared.
    fn flagged(&self, id: usize, halt: TokenStream) -> TokenStream {
        let flag = self.field_of(id, super::state::CHILD_RUNNING);
        let get = Self::get_slot(&flag, &quote!(bool));
        let clear = Self::set_slot(&flag, &quote!(bool), quote!(false));
        quote!(if #get { #halt } #clear)
    }

    fn halt_parallel(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        let bits = super::state::mask_type(self.node(id).children.len());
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

    /// ITE-2: the slot names the child being ticked (0 the condition).
    fn halt_if_then_else(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        let arms = self.node(id).children.iter().enumerate().map(|(i, &c)| {
            let i = Literal::u8_unsuffixed(i as u8);
            let halt = self.halt_child(c);
            quote!(#i => { #halt })
        });
        let get = Self::get_slot(&f, &quote!(u8));
        let reset = Self::set_slot(&f, &quote!(u8), quote!(0));
        quote! {
            match #get {
                #(#arms)*
                _ => {}
            }
            #reset
        }
    }

    fn halt_while_do_else(&self, id: usize) -> TokenStream {
        use super::branching::wde;
        let (f, children) = (self.field(id), &self.node(id).children);
        let cond = self.halt_child(children[0]);
        let body = self.halt_child(children[1]);
        let otherwise = children.get(2).map(|&c| self.halt_child(c));
        let get = Self::get_slot(&f, &quote!(u8));
        let reset = Self::set_slot(&f, &quote!(u8), quote!(0));
        let (branch, doing, other, condition) = wde::literals();
        quote! {
            let __bt_st: u8 = #get;
            if __bt_st & #condition != 0 { #cond }
            match __bt_st & #branch {
                #doing => { #body }
                #other => { #otherwise }
                _ => {}
            }
            #reset
        }
    }

    fn halt_decorator(&self, id: usize, d: Decorator) -> TokenStream {
        let f = self.field(id);
        let first = self.halt_child(self.node(id).children[0]);
        match d {
            Decorator::Inverter
            | Decorator::ForceSuccess
            | Decorator::ForceFailure
            | Decorator::RunOnce { .. } => first,
            Decorator::Repeat(c) | Decorator::Retry(c) => {
                let clear =
                    matches!(c, bt_grammar::Count::Times(2..)).then(|| quote!(self.#f = 0;));
                let halt = self.if_child_running(id, first);
                quote!(#halt #clear)
            }
            // KRUF-1: the flag is kept whether or not the node yields.
            Decorator::KeepRunningUntilFailure => self.flagged(id, first),
            Decorator::Delay(_) => quote! {
                if self.#f.child_running { #first }
                self.#f = __bt::DelayState { start: ::core::option::Option::None, child_running: false };
            },
            Decorator::Timeout(_) => {
                let ty = quote!(::core::option::Option<::core::time::Duration>);
                let reset = Self::set_slot(&f, &ty, quote!(::core::option::Option::None));
                quote!(#first #reset)
            }
        }
    }

    /// Halts subtree node `id` through its own tree, which also resets it.
    fn halt_subtree(&self, id: usize) -> TokenStream {
        let Kind::Subtree { tree, .. } = &self.node(id).kind else {
            return TokenStream::new();
        };
        let f = self.field(id);
        let on = self.subtree_context(id);
        let base = format_ident!("__BT_BASE_{}", id);
        let name = &self.tree.name;
        quote! {
            <#tree as ::bt::Tree>::halt_with(&mut self.#f, #on, &mut ::bt::Offset::new(__bt_obs, #name::#base));
        }
    }

    /// TICK-4: after the running nodes are halted, the idle ones are reset
    /// too, as BT.CPP's `haltTree` halts every node. Only a few fields can
    /// hold state while their node is idle; subtrees reset their own.
    pub(super) fn reset_idle(&self) -> TokenStream {
        let fields = self
            .fields()
            .into_iter()
            .filter(|f| f.held_while_idle)
            .map(|f| {
                let (name, init) = (f.name, f.init);
                quote!(self.#name = #init;)
            });
        let subtrees = self.tree.subtrees().map(|s| self.halt_subtree(s.id));
        quote!(#(#fields)* #(#subtrees)*)
    }

    /// Halts the running child that `slot` names: child `i` is named by
    /// `i + offset` (cursors store the index, reactive slots the index plus
    /// one). Children that cannot run have no arm; with `after: Some(i)`,
    /// only children after `i` do, since no other can be running there.
    pub(super) fn halt_running_child(
        &self,
        id: usize,
        offset: usize,
        slot: TokenStream,
        after: Option<usize>,
    ) -> TokenStream {
        let node = self.node(id);
        let arms: Vec<TokenStream> = node
            .children
            .iter()
            .enumerate()
            .filter(|(i, c)| self.node(**c).runs != Runs::Never && after.is_none_or(|a| *i > a))
            .filter_map(|(i, &c)| {
                let idx = self.index(id, i + offset);
                self.halt_call(c).map(|halt| quote!(#idx => #halt,))
            })
            .collect();
        if arms.is_empty() {
            return TokenStream::new();
        }
        quote! {
            match #slot {
                #(#arms)*
                _ => {}
            }
        }
    }

    /// Halts child `c`, which the caller knows is running.
    pub(super) fn halt_child(&self, c: usize) -> TokenStream {
        self.halt_call(c)
            .map(|call| quote!(#call;))
            .unwrap_or_default()
    }

    /// Whether halting node `id` is only reporting it: a plain action keeps
    /// no state and has no hook, so its parent reports the halt itself
    /// rather than calling a method (the root keeps its method, which the
    /// tree's `halt` calls).
    fn halted_inline(&self, id: usize) -> bool {
        id != 0 && self.plain_leaf(id).is_some() && self.node(id).hooks.on_halted.is_none()
    }

    /// The call that halts child `c`, if it can run at all.
    fn halt_call(&self, c: usize) -> Option<TokenStream> {
        if self.node(c).runs == Runs::Never {
            return None;
        }
        if self.halted_inline(c) {
            let n = Literal::usize_unsuffixed(c);
            return Some(quote!(__bt_obs.on_halt(#n)));
        }
        let (ctx, f) = (self.ctx(), format_ident!("__bt_halt_{}", c));
        Some(quote!(self.#f(#ctx, __bt_obs)))
    }
}
