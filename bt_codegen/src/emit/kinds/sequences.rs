//! Sequences and fallbacks: SEQ, SEQM, RSEQ, FB, RFB. Cursor reads and
//! `Running` paths behind children that cannot run fold away.

use crate::emit::Emitter;
use crate::emit::state::{CHILD_RUNNING, Field};
use crate::emit::tick::Body;
use crate::lower::Runs;
use bt_grammar::Control;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

impl Emitter<'_> {
    /// A cursor (the running child plus one) where the node can run; a
    /// `sequence_with_memory` keeps its place always, and a flag saying its
    /// child runs where it yields (the place alone cannot say then).
    pub(super) fn sequence_fields(&self, id: usize, c: Control) -> Vec<Field> {
        let node = self.node(id);
        let field = self.field(id);
        if c != Control::SequenceWithMemory {
            return if node.runs == Runs::Never {
                Vec::new()
            } else {
                vec![Field::slot(field, self.int(id), self.gate(id))]
            };
        }
        let mut out = vec![Field::plain(field, self.int(id), quote!(0))];
        if crate::lower::yields(node) {
            let flag = self.field_of(id, CHILD_RUNNING);
            out.push(Field::slot(flag, quote!(bool), self.children_gate(id)));
        }
        out
    }

    /// Halts the child a cursor names (the child plus one) and resets the
    /// cursor: sequences, fallbacks, reactive nodes and `switch`.
    pub(super) fn halt_cursor(&self, id: usize) -> TokenStream {
        let running = self.halt_running_child(id, 1, self.get(id));
        let reset = self.set(id, quote!(0));
        quote!(#running #reset)
    }

    /// SEQM-2: halting keeps the place; the child there is halted if it runs.
    pub(super) fn halt_sequence_with_memory(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        let halt = self.halt_running_child(id, 0, quote!(self.#f));
        self.if_child_running(id, halt)
    }

    /// `sequence` (SEQ-1) and its mirror `fallback` (FB-1): with `seq`, a
    /// success moves on and a failure stops; mirrored otherwise. One `||`
    /// chain of the children, a line each, decided by the runtime's `Steps`;
    /// the cursor holds the running child plus one, 0 when idle, so that the
    /// node itself knows whether it is running.
    pub(super) fn sequence(&self, id: usize, seq: bool) -> Body {
        let node = self.node(id);
        let cursor = node.runs != Runs::Never;
        let steps = if seq {
            quote!(__bt::Sequence)
        } else {
            quote!(__bt::Fallback)
        };
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            if cursor {
                let mark = proc_macro2::Literal::usize_unsuffixed(i + 1);
                quote!(__bt_k.at(#mark) && __bt_k.go(#child))
            } else {
                quote!(__bt_k.go(#child))
            }
        });
        let (from, cell) = self.cursor_slot(id, cursor);
        Body {
            stmts: quote! {
                let mut __bt_k = #steps::new(#from);
                let _ = #(#children)||*;
            },
            value: quote!(__bt_k.end(#cell)),
        }
    }

    /// A sequence's, fallback's or reactive node's cursor as its pass reads
    /// it and the slot it is stored in; without a `cursor` (no child can
    /// run), a zero of the marks' type (`u16` past 254 children) and `Off`.
    fn cursor_slot(&self, id: usize, cursor: bool) -> (TokenStream, TokenStream) {
        if cursor {
            let f = self.field(id);
            (self.get(id), quote!(&mut self.#f))
        } else {
            (self.index(id, 0), quote!(&mut __bt::Off))
        }
    }

    /// `sequence_with_memory` (SEQM-1 to SEQM-3): the place survives
    /// failures and halts, and the node yields after each child that
    /// succeeded synchronously while more remain. The runtime's `Memory`
    /// decides each step; the place (and the running child's flag, in a
    /// node that yields) is stored once, as the node returns.
    pub(super) fn sequence_with_memory(&self, id: usize) -> Body {
        let node = self.node(id);
        let f = self.field(id);
        let yields = crate::lower::yields(node);
        let flag = self.field_of(id, CHILD_RUNNING);
        let last = node.children.len() - 1;
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let idx = Literal::usize_unsuffixed(i);
            if yields && i < last {
                quote!(__bt_k.at(#idx) && __bt_k.yields(#child, __bt_wake))
            } else {
                quote!(__bt_k.at(#idx) && __bt_k.go(#child))
            }
        });
        let (resumed, cell) = if yields {
            (
                Self::get_slot(&flag, &quote!(bool)),
                quote!(&mut self.#flag),
            )
        } else {
            (quote!(false), quote!(&mut __bt::Off))
        };
        // The result bound first: written in the report of the node's
        // result, its three arguments would be printed a line each.
        Body {
            stmts: quote! {
                let mut __bt_k = __bt::Memory::new(self.#f, #resumed);
                let __bt_stop = #(#children)||*;
                let __bt_s = __bt_k.end(__bt_stop, &mut self.#f, #cell);
            },
            value: quote!(__bt_s),
        }
    }

    /// `reactive_sequence` (RSEQ-1, RSEQ-2) and `reactive_fallback` (RFB-1):
    /// every tick starts at child 0, in one `||` chain decided by the
    /// runtime's `Reactive`; the slot holds the running child plus one. A
    /// later child left running is halted once, after the child that
    /// stopped the node (RSEQ-2's order).
    pub(super) fn reactive(&self, id: usize, seq: bool) -> Body {
        let node = self.node(id);
        let steps = if seq {
            quote!(__bt::ReactiveSequence)
        } else {
            quote!(__bt::ReactiveFallback)
        };
        let cursor = node.runs != Runs::Never;
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let mark = self.index(id, i + 1);
            quote!(__bt_k.go(#mark, #child))
        });
        let (from, cell) = self.cursor_slot(id, cursor);
        let halt = self.halt_running_child(id, 1, quote!(__bt_k.halts()));
        Body {
            stmts: quote! {
                let mut __bt_k = #steps::new(#from);
                let _ = #(#children)||*;
                #halt
            },
            value: quote!(__bt_k.end(#cell)),
        }
    }
}
