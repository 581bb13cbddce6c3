//! Sequences and fallbacks: SEQ, SEQM, RSEQ, FB, RFB. Cursor reads and
//! `Running` paths behind children that cannot run fold away.

use super::{Emitter, block_label, status};
use crate::lower::Runs;
use bt_grammar::Control;
use proc_macro2::TokenStream;
use quote::quote;

impl Emitter<'_> {
    pub(super) fn control(&self, id: usize, c: Control) -> TokenStream {
        match c {
            Control::Sequence => self.sequence(id, true),
            Control::Fallback => self.sequence(id, false),
            Control::SequenceWithMemory => self.sequence_with_memory(id),
            Control::ReactiveSequence => self.reactive(id, true),
            Control::ReactiveFallback => self.reactive(id, false),
            Control::Parallel {
                success,
                failure,
                success_relative,
            } => self.parallel(id, success, failure, success_relative),
            Control::ParallelAll { max_failures } => self.parallel_all(id, max_failures),
            Control::IfThenElse => self.if_then_else(id),
            Control::WhileDoElse => self.while_do_else(id),
        }
    }

    /// `sequence` (SEQ-1) and its mirror `fallback` (FB-1): with `seq`, a
    /// success moves on and a failure stops; mirrored otherwise.
    fn sequence(&self, id: usize, seq: bool) -> TokenStream {
        let node = self.node(id);
        let l = block_label("", id);
        let cursor = node.runs != Runs::Never;
        let go = status(seq);
        let f = self.field(id);
        // The cursor holds the running child plus one, 0 when idle, so that
        // the node itself knows whether it is running.
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let (bind, scrutinee) = self.bind(c, self.tick(c));
            let mark = self.index(id, i + 1);
            let stop = if cursor {
                quote!(__bt::stop(&mut self.#f, __bt_c, #mark))
            } else {
                quote!(__bt_c)
            };
            let arm = quote! {
                #bind
                match #scrutinee {
                    #go => __bt_skipped = false,
                    __BtSkipped => {}
                    __bt_c => break #l #stop,
                }
            };
            if cursor {
                quote!(if __bt_from <= #mark { #arm })
            } else {
                arm
            }
        });
        let get = self.get(id);
        // A resumed sequence has seen its earlier children finish, so it is
        // not "all skipped".
        let (from, skipped) = if cursor {
            (quote!(let __bt_from = #get;), quote!(__bt_from <= 1))
        } else {
            (TokenStream::new(), quote!(true))
        };
        let done = cursor.then(|| self.set(id, quote!(0)));
        quote! {
            #l: {
                #from
                let mut __bt_skipped = #skipped;
                #(#children)*
                #done
                if __bt_skipped { __BtSkipped } else { #go }
            }
        }
    }

    /// `sequence_with_memory` (SEQM-1 to SEQM-3): the place survives
    /// failures and halts, and the node yields after each child that
    /// succeeded synchronously while more remain.
    fn sequence_with_memory(&self, id: usize) -> TokenStream {
        let node = self.node(id);
        let l = block_label("", id);
        let f = self.field(id);
        let yields = crate::lower::yields(node);
        let running_flag = self.field_of(id, "child_running");
        let set_running = |v: bool| {
            yields.then(|| {
                Self::set_slot(
                    &running_flag,
                    &quote!(bool),
                    if v { quote!(true) } else { quote!(false) },
                )
            })
        };
        let last = node.children.len() - 1;
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let (bind, scrutinee) = self.bind(c, self.tick(c));
            let idx = self.index(id, i);
            let next = self.index(id, i + 1);
            let on_success = (yields && i < last).then(|| {
                let idle = set_running(false);
                quote! {
                    // SEQM-3: a child that was idle before this tick finished
                    // within it; yield so the caller can interrupt.
                    if !(__bt_from == #idx && __bt_resumed) {
                        self.#f = #next;
                        #idle
                        *__bt_wake = true;
                        break #l __BtRunning;
                    }
                }
            });
            // A running or failed child keeps the place; only a running one
            // sets the flag.
            let flag = yields.then(|| {
                Self::set_slot(&running_flag, &quote!(bool), quote!(__bt_c == __BtRunning))
            });
            quote! {
                if __bt_from <= #idx {
                    #bind
                    match #scrutinee {
                        __BtSuccess => {
                            __bt_skipped = false;
                            #on_success
                        }
                        __BtSkipped => {}
                        __bt_c => {
                            self.#f = #idx;
                            #flag
                            break #l __bt_c;
                        }
                    }
                }
            }
        });
        let resumed = if yields {
            let get = Self::get_slot(&running_flag, &quote!(bool));
            quote!(let __bt_resumed = #get;)
        } else {
            TokenStream::new()
        };
        let idle = set_running(false);
        quote! {
            #l: {
                let __bt_from = self.#f;
                #resumed
                let mut __bt_skipped = __bt_from == 0;
                #(#children)*
                self.#f = 0;
                #idle
                if __bt_skipped { __BtSkipped } else { __BtSuccess }
            }
        }
    }

    /// `reactive_sequence` (RSEQ-1, RSEQ-2) and `reactive_fallback` (RFB-1):
    /// every tick starts at child 0; the slot holds the running child plus
    /// one. A later child left running is halted once, after the child that
    /// stopped the node (RSEQ-2's order).
    fn reactive(&self, id: usize, seq: bool) -> TokenStream {
        let node = self.node(id);
        let l = block_label("", id);
        let go = status(seq);
        let typed = node.runs != Runs::Never;
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let (bind, scrutinee) = self.bind(c, self.tick(c));
            let mark = self.index(id, i + 1);
            // A running child that finished is no longer the one to halt.
            let finished = (typed && self.node(c).runs != Runs::Never)
                .then(|| quote!(if __bt_running == #mark { __bt_running = 0; }));
            let at = typed.then(|| quote!(__bt_at = #mark;));
            quote! {
                #bind
                match #scrutinee {
                    #go => {
                        #finished
                        __bt_skipped = false;
                    }
                    __BtSkipped => { #finished }
                    __bt_c => {
                        #at
                        break #l __bt_c;
                    }
                }
            }
        });
        if !typed {
            return quote! {
                #l: {
                    let mut __bt_skipped = true;
                    #(#children)*
                    if __bt_skipped { __BtSkipped } else { #go }
                }
            };
        }
        let int = self.int(id);
        let get = self.get(id);
        let halt = self.halt_running_child(id, 1, quote!(__bt_running), None);
        let store = self.set(id, quote!(if __bt_r == __BtRunning { __bt_at } else { 0 }));
        quote! {{
            let mut __bt_running: #int = #get;
            let mut __bt_at: #int = 0;
            let __bt_r = #l: {
                let mut __bt_skipped = true;
                #(#children)*
                if __bt_skipped { __BtSkipped } else { #go }
            };
            if __bt_running != 0 && __bt_running != __bt_at {
                #halt
            }
            #store
            __bt_r
        }}
    }
}
