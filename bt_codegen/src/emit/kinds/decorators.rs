//! Decorators: INV, FORCE, REP, RETRY, KRUF, ONCE, DELAY, TIMEOUT.

use crate::crate_path::PRIVATE;
use crate::emit::state::{CHILD_RUNNING, Field, count_type};
use crate::emit::{Emitter, block_label, status};
use bt_grammar::{Count, Decorator};
use proc_macro2::TokenStream;
use quote::quote;

impl Emitter<'_> {
    /// A count where one is needed (more than one round), the child's
    /// running flag where the node yields or its kind keeps one, `run_once`'s
    /// outcome, `delay`'s start and flag, `timeout`'s start.
    pub(super) fn decorator_fields(&self, id: usize, d: Decorator) -> Vec<Field> {
        let node = self.node(id);
        let field = self.field(id);
        let flag = || {
            Field::slot(
                self.field_of(id, CHILD_RUNNING),
                quote!(bool),
                self.children_gate(id),
            )
        };
        let mut out = Vec::new();
        match d {
            Decorator::Repeat(c) | Decorator::Retry(c) => {
                if let Count::Times(n) = c
                    && n > 1
                {
                    out.push(Field::plain(field, count_type(n), quote!(0)).held_while_idle());
                }
                if crate::lower::yields(node) {
                    out.push(flag());
                }
            }
            Decorator::KeepRunningUntilFailure => out.push(flag()),
            Decorator::RunOnce { .. } => out.push(Field::plain(field, quote!(u8), quote!(0))),
            Decorator::Delay(_) => out.push(Field::plain(
                field,
                quote!(#PRIVATE::DelayState),
                quote!(#PRIVATE::DelayState {
                    start: ::core::option::Option::None,
                    child_running: false
                }),
            )),
            Decorator::Timeout(_) => out.push(Field::slot(
                field,
                quote!(::core::option::Option<::core::time::Duration>),
                self.gate(id),
            )),
            Decorator::Inverter | Decorator::ForceSuccess | Decorator::ForceFailure => {}
        }
        out
    }

    /// What halting a decorator does: halt its child where it runs, and
    /// reset what the kind's row says (a count, a start time; never
    /// `run_once`'s flag).
    pub(super) fn halt_decorator(&self, id: usize, d: Decorator) -> TokenStream {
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
            Decorator::Delay(_) => {
                let first =
                    (!first.is_empty()).then(|| quote!(if self.#f.child_running { #first }));
                quote! {
                    #first
                    self.#f = __bt::DelayState { start: ::core::option::Option::None, child_running: false };
                }
            }
            Decorator::Timeout(_) => {
                let ty = quote!(::core::option::Option<::core::time::Duration>);
                let reset = Self::set_slot(&f, &ty, quote!(::core::option::Option::None));
                quote!(#first #reset)
            }
        }
    }

    pub(super) fn decorator(&self, id: usize, d: Decorator) -> TokenStream {
        let child = self.node(id).children[0];
        match d {
            Decorator::Inverter => {
                let c = self.tick(child);
                quote!(__bt::invert(#c))
            }
            Decorator::ForceSuccess => {
                let c = self.tick(child);
                quote!(__bt::force_success(#c))
            }
            Decorator::ForceFailure => {
                let c = self.tick(child);
                quote!(__bt::force_failure(#c))
            }
            Decorator::Repeat(Count::Times(0)) => quote!(__BtSuccess),
            Decorator::Retry(Count::Times(0)) => quote!(__BtFailure),
            Decorator::Repeat(count) => self.repeat(id, count, true),
            Decorator::Retry(count) => self.repeat(id, count, false),
            Decorator::KeepRunningUntilFailure => self.keep_running_until_failure(id),
            Decorator::RunOnce { then_skip } => self.run_once(id, then_skip),
            Decorator::Delay(ms) => self.delay(id, ms),
            Decorator::Timeout(ms) => self.timeout(id, ms),
        }
    }

    /// `repeat` (REP-1, REP-2) and, mirrored, `retry` (RETRY-1, RETRY-2): the
    /// counted result resets the child and goes round again in the same
    /// tick, except after a synchronous one, where the node yields.
    fn repeat(&self, id: usize, count: Count, repeat: bool) -> TokenStream {
        let l = block_label("", id);
        let node = self.node(id);
        let c = self.tick(node.children[0]);
        let (bind, scrutinee) = self.bind(node.children[0], c);
        let yields = crate::lower::yields(node);
        let (counted, other) = (status(repeat), status(!repeat));
        let r = RepeatState::new(self, id, count, yields);
        let (read, write, clear) = (&r.read, &r.write, &r.clear);
        let finish = self.repeat_finish(id, count, &r, &counted);
        let yield_now = yields.then(|| {
            let clear_flag = r.set_flag(false);
            quote! {
                if !__bt_resumed {
                    #write
                    #clear_flag
                    *__bt_wake = true;
                    break #l __BtRunning;
                }
                __bt_resumed = false;
            }
        });
        let resumed = yields.then(|| {
            let get = Self::get_slot(&r.flag, &quote!(bool));
            quote!(let mut __bt_resumed = #get;)
        });
        let (on_running, on_stop) = (r.set_flag(true), r.set_flag(false));
        quote! {
            #l: {
                #read
                #resumed
                loop {
                    #bind
                    match #scrutinee {
                        #counted => {
                            #finish
                            #yield_now
                        }
                        #other => {
                            #clear
                            #on_stop
                            break #l #other;
                        }
                        __BtRunning => {
                            #write
                            #on_running
                            break #l __BtRunning;
                        }
                        __BtSkipped => {
                            #write
                            #on_stop
                            break #l __BtSkipped;
                        }
                    }
                }
            }
        }
    }

    /// After a counted result: count it, and once the count is reached,
    /// reset and return it (`forever` never is).
    fn repeat_finish(
        &self,
        id: usize,
        count: Count,
        r: &RepeatState,
        counted: &TokenStream,
    ) -> TokenStream {
        let Count::Times(n) = count else {
            return TokenStream::new();
        };
        let l = block_label("", id);
        let (count_up, done) = if r.stored {
            let n = proc_macro2::Literal::u64_unsuffixed(n);
            (quote!(__bt_count += 1;), quote!(__bt_count >= #n))
        } else {
            (TokenStream::new(), quote!(true))
        };
        let (clear, clear_flag) = (&r.clear, r.set_flag(false));
        quote! {
            #count_up
            if #done {
                #clear
                #clear_flag
                break #l #counted;
            }
        }
    }

    /// KRUF-1: only a failure ends it; the flag says whether the child runs.
    fn keep_running_until_failure(&self, id: usize) -> TokenStream {
        let c = self.tick(self.node(id).children[0]);
        let flag = self.field_of(id, CHILD_RUNNING);
        let set = Self::set_slot(&flag, &quote!(bool), quote!(__bt_c == __BtRunning));
        quote! {{
            let __bt_c = #c;
            #set
            match __bt_c {
                __BtFailure => __BtFailure,
                _ => __BtRunning,
            }
        }}
    }

    /// ONCE-1: 0 until the child completes, then 1 for success, 2 for
    /// failure; the flag survives halts.
    fn run_once(&self, id: usize, then_skip: bool) -> TokenStream {
        let c = self.tick(self.node(id).children[0]);
        let f = self.field(id);
        let (after_success, after_failure) = if then_skip {
            (quote!(__BtSkipped), quote!(__BtSkipped))
        } else {
            (quote!(__BtSuccess), quote!(__BtFailure))
        };
        quote! {
            match self.#f {
                0 => {
                    let __bt_c = #c;
                    match __bt_c {
                        __BtSuccess => self.#f = 1,
                        __BtFailure => self.#f = 2,
                        _ => {}
                    }
                    __bt_c
                }
                1 => #after_success,
                _ => #after_failure,
            }
        }
    }

    /// DELAY-1: the first tick records the time; the child is ticked once
    /// the delay has passed, until it completes.
    fn delay(&self, id: usize, ms: u64) -> TokenStream {
        let l = block_label("", id);
        let c = self.tick(self.node(id).children[0]);
        let f = self.field(id);
        let now = self.now(id);
        quote! {
            #l: {
                let __bt_now = #now;
                match self.#f.start {
                    ::core::option::Option::None => {
                        self.#f.start = ::core::option::Option::Some(__bt_now);
                        break #l __BtRunning;
                    }
                    ::core::option::Option::Some(__bt_start)
                        if __bt_now.saturating_sub(__bt_start) < ::core::time::Duration::from_millis(#ms) =>
                    {
                        break #l __BtRunning;
                    }
                    ::core::option::Option::Some(_) => {}
                }
                let __bt_c = #c;
                self.#f.child_running = __bt_c == __BtRunning;
                if !self.#f.child_running {
                    self.#f.start = ::core::option::Option::None;
                }
                __bt_c
            }
        }
    }

    /// TIMEOUT-1: on the first tick at or after the deadline the running
    /// child is halted and the node fails, without ticking the child.
    fn timeout(&self, id: usize, ms: u64) -> TokenStream {
        let l = block_label("", id);
        let child = self.node(id).children[0];
        let c = self.tick(child);
        let halt = self.halt_child(child);
        let f = self.field(id);
        let ty = quote!(::core::option::Option<::core::time::Duration>);
        let now = self.now(id);
        let get = Self::get_slot(&f, &ty);
        let start = Self::set_slot(&f, &ty, quote!(::core::option::Option::Some(__bt_now)));
        let reset = Self::set_slot(&f, &ty, quote!(::core::option::Option::None));
        quote! {
            #l: {
                let __bt_now = #now;
                match #get {
                    ::core::option::Option::None => { #start }
                    ::core::option::Option::Some(__bt_start) => {
                        if __bt_now.saturating_sub(__bt_start) >= ::core::time::Duration::from_millis(#ms) {
                            #halt
                            #reset
                            break #l __BtFailure;
                        }
                    }
                }
                let __bt_c = #c;
                if __bt_c != __BtRunning {
                    #reset
                }
                __bt_c
            }
        }
    }
}

/// What a `repeat` or `retry` keeps: its count (stored only for more than
/// one round) and, where it yields, its child's running flag.
struct RepeatState {
    stored: bool,
    read: TokenStream,
    write: TokenStream,
    clear: TokenStream,
    flag: proc_macro2::Ident,
    yields: bool,
}

impl RepeatState {
    fn new(e: &Emitter<'_>, id: usize, count: Count, yields: bool) -> Self {
        let f = e.field(id);
        let stored = matches!(count, Count::Times(n) if n > 1);
        let (read, write, clear) = if stored {
            (
                quote!(let mut __bt_count = self.#f;),
                quote!(self.#f = __bt_count;),
                quote!(self.#f = 0;),
            )
        } else {
            Default::default()
        };
        RepeatState {
            stored,
            read,
            write,
            clear,
            flag: e.field_of(id, CHILD_RUNNING),
            yields,
        }
    }

    /// Sets the child's running flag, where the node keeps one.
    fn set_flag(&self, v: bool) -> Option<TokenStream> {
        self.yields
            .then(|| Emitter::set_slot(&self.flag, &quote!(bool), quote!(#v)))
    }
}
