//! Sequences and fallbacks: SEQ, SEQM, RSEQ, FB, RFB. Cursor reads and
//! `Running` paths behind children that cannot run fold away.

use super::{Emitter, label, status};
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
        let l = label("", id);
        let cursor = node.runs != Runs::Never;
        let (go, stop) = (status(seq), status(!seq));
        // The cursor holds the running child plus one, 0 when idle, so that
        // the node itself knows whether it is running.
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let mark = self.index(id, i + 1);
            let running = if cursor && self.node(c).runs != Runs::Never {
                let set = self.set(id, mark.clone());
                quote!(__BtRunning => { #set break #l __bt_c; })
            } else {
                quote!(__BtRunning => break #l __bt_c,)
            };
            let reset = cursor.then(|| self.set(id, quote!(0)));
            let arm = quote! {
                let __bt_c = #child;
                match __bt_c {
                    #running
                    #stop => { #reset break #l __bt_c; }
                    #go => __bt_skipped = false,
                    __BtSkipped => {}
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
        let l = label("", id);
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
            let child = self.tick(c);
            let idx = self.index(id, i);
            let next = self.index(id, i + 1);
            let (on_running, on_stop) = (set_running(true), set_running(false));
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
            quote! {
                if __bt_from <= #idx {
                    let __bt_c = #child;
                    match __bt_c {
                        __BtRunning => {
                            self.#f = #idx;
                            #on_running
                            break #l __bt_c;
                        }
                        __BtFailure => {
                            self.#f = #idx;
                            #on_stop
                            break #l __bt_c;
                        }
                        __BtSuccess => {
                            __bt_skipped = false;
                            #on_success
                        }
                        __BtSkipped => {}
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
    /// every tick starts at child 0; the slot holds the running child plus one.
    fn reactive(&self, id: usize, seq: bool) -> TokenStream {
        let node = self.node(id);
        let l = label("", id);
        let (go, stop) = (status(seq), status(!seq));
        let typed = node.runs != Runs::Never;
        let children = node.children.iter().enumerate().map(|(i, &c)| {
            let child = self.tick(c);
            let mark = self.index(id, i + 1);
            // Only a later child can be running when child `i` is reached.
            let halt_later = self.halt_running_child(id, 1, quote!(__bt_running), Some(i));
            let set = |v: TokenStream| typed.then(|| self.set(id, v));
            let (set_running, set_idle) = (set(quote!(#mark)), set(quote!(0)));
            // Forget a running child that just finished, for the halts of
            // later children; pointless when no later child could read it.
            let read_later = node
                .children
                .iter()
                .skip(i + 2)
                .any(|&k| self.node(k).runs != Runs::Never);
            let finished = (typed && read_later)
                .then(|| quote!(if __bt_running == #mark { __bt_running = 0; }));
            quote! {
                let __bt_c = #child;
                match __bt_c {
                    __BtRunning => {
                        #halt_later
                        #set_running
                        break #l __bt_c;
                    }
                    #stop => {
                        #halt_later
                        #set_idle
                        break #l __bt_c;
                    }
                    #go => {
                        #finished
                        __bt_skipped = false;
                    }
                    __BtSkipped => {
                        #finished
                    }
                }
            }
        });
        let (read, done) = if typed {
            let get = self.get(id);
            (
                quote!(let mut __bt_running = #get;),
                self.set(id, quote!(0)),
            )
        } else {
            (TokenStream::new(), TokenStream::new())
        };
        quote! {
            #l: {
                #read
                let mut __bt_skipped = true;
                #(#children)*
                #done
                if __bt_skipped { __BtSkipped } else { #go }
            }
        }
    }
}
