//! Halting (SEMANTICS HALT-1): a method per node that can run, which halts
//! the node's running children top-down, resets its own state, then runs its
//! `#[on_halted]` hook and reports the halt. Only running nodes are halted.

use super::Emitter;
use crate::lower::{Kind, Node, Runs};
use bt_grammar::Control;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};

impl Emitter<'_> {
    /// The halt methods of every node that can run.
    pub(super) fn halt_methods(&self) -> TokenStream {
        let ctx = &self.tree.binding;
        let ty = &self.tree.context;
        self.tree
            .nodes
            .iter()
            .filter(|n| n.runs == Runs::Typed)
            .map(|node| {
                let name = format_ident!("__bt_halt_{}", node.id);
                let body = self.halt_body(node);
                let hook = node
                    .on_halted
                    .as_ref()
                    .map(|e| quote_spanned!(crate::lower::first_span(e)=> #e;));
                let n = Literal::usize_unsuffixed(node.id);
                quote! {
                    #[inline]
                    fn #name<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, __bt_obs: &mut O) {
                        #body
                        #hook
                        ::bt::Observer::on_halt(__bt_obs, #n);
                    }
                }
            })
            .collect()
    }

    fn halt_body(&self, node: &Node) -> TokenStream {
        match &node.kind {
            Kind::Condition(_) | Kind::Action(_) => TokenStream::new(),
            Kind::Decorator(_) => self.halt_child(node.children[0]),
            Kind::Subtree { tree, place } => {
                let field = self.field(node.id);
                let ctx = match place {
                    Some(p) => quote!(&mut #p),
                    None => {
                        let b = &self.tree.binding;
                        quote!(#b)
                    }
                };
                let base = format_ident!("__BT_BASE_{}", node.id);
                let name = &self.tree.name;
                quote! {
                    <#tree as ::bt::Tree>::halt_with(&mut self.#field, #ctx, &mut ::bt::Offset::new(__bt_obs, #name::#base));
                }
            }
            Kind::Control(Control::Sequence | Control::Fallback) => {
                let running = self.halt_running_child(node, 0, self.get(node.id), None);
                let reset = self.set(node.id, quote!(0));
                quote!(#running #reset)
            }
            // SEQM-2: keeps its place.
            Kind::Control(Control::SequenceWithMemory) => {
                let f = self.field(node.id);
                self.halt_running_child(node, 0, quote!(self.#f), None)
            }
            Kind::Control(Control::ReactiveSequence | Control::ReactiveFallback) => {
                let running = self.halt_running_child(node, 1, self.get(node.id), None);
                let reset = self.set(node.id, quote!(0));
                quote!(#running #reset)
            }
        }
    }

    /// Halts the running child that `slot` names: child `i` is named by
    /// `i + offset` (cursors store the index, reactive slots the index plus
    /// one). Children that cannot run have no arm; with `after: Some(i)`,
    /// only children after `i` do, since no other can be running there.
    pub(super) fn halt_running_child(
        &self,
        node: &Node,
        offset: usize,
        slot: TokenStream,
        after: Option<usize>,
    ) -> TokenStream {
        let arms: Vec<TokenStream> = node
            .children
            .iter()
            .enumerate()
            .filter(|(i, c)| {
                self.tree.nodes[**c].runs == Runs::Typed && after.is_none_or(|a| *i > a)
            })
            .map(|(i, &c)| {
                let idx = self.index(node, i + offset);
                let halt = self.halt_child(c);
                quote!(#idx => { #halt })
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
    fn halt_child(&self, c: usize) -> TokenStream {
        let node = &self.tree.nodes[c];
        if node.runs != Runs::Typed {
            return TokenStream::new();
        }
        let ctx = &self.tree.binding;
        let f = format_ident!("__bt_halt_{}", c);
        let gate = format_ident!("__BT_RUNS_{}", c);
        let name = &self.tree.name;
        quote! {
            if #name::#gate {
                self.#f(#ctx, __bt_obs);
            }
        }
    }
}
