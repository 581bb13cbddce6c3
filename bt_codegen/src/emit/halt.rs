//! Halting (docs/semantics.md HALT-1): a method per node that can run, which halts
//! the node's running children top-down, resets its own state as its row
//! says, then runs its `#[on_halted]` hook and reports the halt. Only
//! running nodes are halted: callers know which child is running.

use super::Emitter;
use crate::lower::Runs;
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
                let name = halt_method(node.id);
                let body = self.kind_halt(node.id);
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
                // No check of the node's run gate: a node is halted only
                // while it runs, which one whose types never let it run never
                // does. Its callers halt a child their state records as
                // running, or (a pass-through decorator, `timeout`,
                // `if_then_else` deciding its condition, a node that does not
                // yield) the one child that runs whenever they do.
                let (params, clause) = self.method_generics(true);
                quote! {
                    #[inline]
                    fn #name #params (&mut self, #ctx: &mut #ty, __bt_obs: &mut O) #clause {
                        #body
                        #guard
                        #hook
                        __bt_obs.on_halt(#n);
                    }
                }
            })
            .collect()
    }

    /// `halt` behind the node's "child is running" flag where it keeps one
    /// (a yielding node: the cursor alone cannot say).
    pub(super) fn if_child_running(&self, id: usize, halt: TokenStream) -> TokenStream {
        if crate::lower::yields(self.node(id)) {
            self.flagged(id, halt)
        } else {
            halt
        }
    }

    /// `halt` if the node's "child is running" flag is set, then the flag
    /// cleared.
    pub(super) fn flagged(&self, id: usize, halt: TokenStream) -> TokenStream {
        let flag = self.field_of(id, super::state::CHILD_RUNNING);
        let get = Self::get_slot(&flag, &quote!(bool));
        let clear = Self::set_slot(&flag, &quote!(bool), quote!(false));
        if halt.is_empty() {
            return clear;
        }
        quote!(if #get { #halt } #clear)
    }

    /// TICK-4: after the running nodes are halted, the idle ones are reset
    /// too, as BT.CPP's `haltTree` halts every node. Only a few fields can
    /// hold state while their node is idle; subtrees reset their own.
    pub(super) fn reset_idle(&self) -> TokenStream {
        let fields = self.fields().iter().filter(|f| f.held_while_idle).map(|f| {
            let (name, init) = (&f.name, &f.init);
            quote!(self.#name = #init;)
        });
        let subtrees = self.tree.subtrees().map(|s| self.halt_subtree(s.id));
        quote!(#(#fields)* #(#subtrees)*)
    }

    /// Halts the running child that `slot` names: child `i` is named by
    /// `i + offset` (cursors store the index, reactive slots the index plus
    /// one). Children that cannot run have no arm.
    pub(super) fn halt_running_child(
        &self,
        id: usize,
        offset: usize,
        slot: TokenStream,
    ) -> TokenStream {
        let node = self.node(id);
        let arms: Vec<TokenStream> = node
            .children
            .iter()
            .enumerate()
            .filter(|(_, c)| self.node(**c).runs != Runs::Never)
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

    /// The `match` arm halting child `c` where the match gives `pattern`;
    /// none for a child that cannot run.
    pub(super) fn halt_arm(&self, pattern: TokenStream, c: usize) -> TokenStream {
        self.halt_call(c)
            .map(|call| quote!(#pattern => #call,))
            .unwrap_or_default()
    }

    /// `match scrutinee` over `arms` with a catch-all that does nothing; no
    /// code at all when there is no arm.
    pub(super) fn halt_match(scrutinee: TokenStream, arms: TokenStream) -> TokenStream {
        if arms.is_empty() {
            return TokenStream::new();
        }
        quote! {
            match #scrutinee {
                #arms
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

    /// Whether node `id`'s halt is written where its parent halts it rather
    /// than as a method: a plain action (it keeps no state, so halting is
    /// only reporting it) and a decorator that only passes the halt to its
    /// child (`inverter`, `force_*`, `run_once`), when neither has a guard or
    /// an `#[on_halted]` hook. The root keeps its method, which the tree's
    /// `halt` calls.
    pub(super) fn halted_inline(&self, id: usize) -> bool {
        use bt_grammar::Decorator as D;
        let node = self.node(id);
        let passes = matches!(
            node.kind,
            crate::lower::Kind::Decorator(
                D::Inverter | D::ForceSuccess | D::ForceFailure | D::RunOnce { .. }
            )
        ) && !node.hooks.has_guards();
        id != 0 && node.hooks.on_halted.is_none() && (self.is_plain_leaf(id) || passes)
    }

    /// The call that halts child `c`, if it can run at all.
    fn halt_call(&self, c: usize) -> Option<TokenStream> {
        if self.node(c).runs == Runs::Never {
            return None;
        }
        if self.halted_inline(c) {
            let n = Literal::usize_unsuffixed(c);
            // A decorator halts its child first (HALT-1's order).
            let child = self.node(c).children.first().map(|&g| self.halt_child(g));
            return Some(match child {
                Some(child) => quote!({ #child __bt_obs.on_halt(#n); }),
                None => quote!(__bt_obs.on_halt(#n)),
            });
        }
        let (ctx, f) = (self.ctx(), halt_method(c));
        Some(quote!(self.#f(#ctx, __bt_obs)))
    }
}

/// The name of node `id`'s halt method.
pub(super) fn halt_method(id: usize) -> proc_macro2::Ident {
    format_ident!("__bt_halt_{}", id)
}
