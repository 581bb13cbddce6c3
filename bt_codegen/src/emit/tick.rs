//! The body of a tree's pass: one nested expression per node, no recursion,
//! no allocation. Cursor reads and `Running` paths behind leaves that cannot
//! run are gated by constants and fold away.

use super::{Emitter, status};
use crate::lower::{Kind, Node, Runs};
use bt_grammar::{Control, Decorator};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};

impl Emitter<'_> {
    /// The expression that ticks node `id` and evaluates to its status.
    pub(super) fn tick(&self, id: usize) -> TokenStream {
        let node = &self.tree.nodes[id];
        let body = match &node.kind {
            Kind::Condition(expr) => quote! {
                if #expr { ::bt::Status::Success } else { ::bt::Status::Failure }
            },
            Kind::Action(_) => {
                let f = format_ident!("__bt_action_{}", id);
                let ctx = &self.tree.binding;
                let name = &self.tree.name;
                quote!(::bt::IntoStatus::into_status(#name::#f(#ctx)))
            }
            Kind::Control(c) => match c {
                Control::Sequence => self.sequence(node, Status::Success),
                Control::Fallback => self.sequence(node, Status::Failure),
                Control::SequenceWithMemory => self.sequence_with_memory(node),
                Control::ReactiveSequence => self.reactive(node, Status::Success),
                Control::ReactiveFallback => self.reactive(node, Status::Failure),
            },
            Kind::Decorator(d) => self.decorator(*d, node),
            Kind::Subtree { tree, place } => {
                let field = self.field(id);
                let ctx = match place {
                    Some(p) => quote_spanned!(crate::lower::first_span(p)=> &mut #p),
                    None => {
                        let b = &self.tree.binding;
                        quote!(#b)
                    }
                };
                let base = format_ident!("__BT_BASE_{}", id);
                let name = &self.tree.name;
                quote_spanned! {crate::lower::first_span(tree)=>
                    <#tree as ::bt::Tree>::__pass(
                        &mut self.#field,
                        #ctx,
                        &mut ::bt::Offset::new(__bt_obs, #name::#base),
                    )
                }
            }
        };
        let n = Literal::usize_unsuffixed(id);
        quote! {{
            ::bt::Observer::on_enter(__bt_obs, #n);
            let __bt_s: ::bt::Status = #body;
            ::bt::Observer::on_result(__bt_obs, #n, __bt_s);
            __bt_s
        }}
    }

    /// `sequence` (SEQ-1) and its mirror `fallback` (FB-1): `proceed` is the
    /// child result that moves on to the next child.
    fn sequence(&self, node: &Node, proceed: Status) -> TokenStream {
        let label = label(node.id);
        let cursor = node.runs == Runs::Typed;
        let stop = proceed.other();
        let (go, halt) = (status(proceed), status(stop));
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let idx = self.index(node, i);
            let running = if cursor && self.tree.nodes[c].runs == Runs::Typed {
                let set = self.set(node.id, idx.clone());
                quote! {
                    ::bt::Status::Running => {
                        #set
                        break #label __bt_c;
                    }
                }
            } else {
                quote!(::bt::Status::Running => break #label __bt_c,)
            };
            let reset = cursor.then(|| self.set(node.id, quote!(0)));
            let arm = quote! {
                let __bt_c = #child;
                match __bt_c {
                    #running
                    #halt => {
                        #reset
                        break #label __bt_c;
                    }
                    #go => __bt_skipped = false,
                    ::bt::Status::Skipped => {}
                }
            };
            match (cursor, i) {
                (true, 0) => quote!(if __bt_from == 0 { #arm }),
                (true, _) => quote!(if __bt_from <= #idx { #arm }),
                (false, _) => arm,
            }
        });
        let get = self.get(node.id);
        let from = cursor.then(|| quote!(let __bt_from = #get;));
        let done = cursor.then(|| self.set(node.id, quote!(0)));
        quote! {
            #label: {
                #from
                let mut __bt_skipped = true;
                #(#children)*
                #done
                if __bt_skipped { ::bt::Status::Skipped } else { #go }
            }
        }
    }

    /// `sequence_with_memory` (SEQM-1, SEQM-2): the place survives failures
    /// and halts; only finishing every child brings it back to the start.
    fn sequence_with_memory(&self, node: &Node) -> TokenStream {
        let label = label(node.id);
        let f = self.field(node.id);
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let idx = self.index(node, i);
            let keep = quote!(self.#f = #idx;);
            quote! {
                if __bt_from <= #idx {
                    let __bt_c = #child;
                    match __bt_c {
                        ::bt::Status::Running | ::bt::Status::Failure => {
                            #keep
                            break #label __bt_c;
                        }
                        ::bt::Status::Success => __bt_skipped = false,
                        ::bt::Status::Skipped => {}
                    }
                }
            }
        });
        quote! {
            #label: {
                let __bt_from = self.#f;
                let mut __bt_skipped = true;
                #(#children)*
                self.#f = 0;
                if __bt_skipped { ::bt::Status::Skipped } else { ::bt::Status::Success }
            }
        }
    }

    /// `reactive_sequence` (RSEQ-1, RSEQ-2) and `reactive_fallback` (RFB-1):
    /// every tick starts at child 0; the slot holds the running child plus one.
    fn reactive(&self, node: &Node, proceed: Status) -> TokenStream {
        let label = label(node.id);
        let stop = proceed.other();
        let (go, halt) = (status(proceed), status(stop));
        let typed = node.runs == Runs::Typed;
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let mark = self.index(node, i + 1);
            // Only a later child can be running when child `i` is reached.
            let halt_later = self.halt_running_child(node, 1, quote!(__bt_running), Some(i));
            let set = |v: TokenStream| typed.then(|| self.set(node.id, v));
            let (set_running, set_idle) = (set(quote!(#mark)), set(quote!(0)));
            // Forget a running child that just finished, for the halts of later
            // children; pointless when no later child could read it.
            let read_later = node
                .children
                .iter()
                .skip(i + 2)
                .any(|&k| self.tree.nodes[k].runs == Runs::Typed);
            let finished = (typed && read_later)
                .then(|| quote!(if __bt_running == #mark { __bt_running = 0; }));
            quote! {
                let __bt_c = #child;
                match __bt_c {
                    ::bt::Status::Running => {
                        #halt_later
                        #set_running
                        break #label __bt_c;
                    }
                    #halt => {
                        #halt_later
                        #set_idle
                        break #label __bt_c;
                    }
                    #go => {
                        #finished
                        __bt_skipped = false;
                    }
                    ::bt::Status::Skipped => {
                        #finished
                    }
                }
            }
        });
        let (read, done) = if typed {
            let get = self.get(node.id);
            (
                quote!(let mut __bt_running = #get;),
                self.set(node.id, quote!(0)),
            )
        } else {
            (TokenStream::new(), TokenStream::new())
        };
        quote! {
            #label: {
                #read
                let mut __bt_skipped = true;
                #(#children)*
                #done
                if __bt_skipped { ::bt::Status::Skipped } else { #go }
            }
        }
    }

    /// INV-1 and FORCE-1: a completed child's result is mapped; R and K pass.
    fn decorator(&self, d: Decorator, node: &Node) -> TokenStream {
        let child = self.tick(node.children[0]);
        match d {
            Decorator::Inverter => quote! {
                match #child {
                    ::bt::Status::Success => ::bt::Status::Failure,
                    ::bt::Status::Failure => ::bt::Status::Success,
                    __bt_other => __bt_other,
                }
            },
            Decorator::ForceSuccess | Decorator::ForceFailure => {
                let forced = status(if d == Decorator::ForceSuccess {
                    Status::Success
                } else {
                    Status::Failure
                });
                quote! {
                    match #child {
                        ::bt::Status::Success | ::bt::Status::Failure => #forced,
                        __bt_other => __bt_other,
                    }
                }
            }
        }
    }

    /// A child index as a literal of the cursor's type.
    pub(super) fn index(&self, node: &Node, i: usize) -> TokenStream {
        let lit = if node.children.len() < usize::from(u8::MAX) {
            Literal::u8_suffixed(i as u8)
        } else {
            Literal::u16_suffixed(i as u16)
        };
        quote!(#lit)
    }
}

/// The two completed statuses.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Status {
    Success,
    Failure,
}

impl Status {
    fn other(self) -> Status {
        match self {
            Status::Success => Status::Failure,
            Status::Failure => Status::Success,
        }
    }
}

fn label(id: usize) -> syn::Lifetime {
    syn::Lifetime::new(&format!("'__bt_{id}"), proc_macro2::Span::call_site())
}
