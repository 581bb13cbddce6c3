//! The body of a tree's pass: one nested expression per node, no recursion
//! at run time, no allocation. Each node's code is wrapped in its observer
//! events, guards and completion hooks.

use super::{Emitter, block_label};
use crate::lower::{Kind, Runs};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};

/// The size (in nodes) from which a subtree's tick method is only
/// `#[inline]`, for the optimiser to weigh: below it, `#[inline(always)]`.
const INLINE_ALWAYS_BELOW: usize = 8;

/// A node's code as statements and the expression of its status after them,
/// which reads no observer (so that it can be the argument of the report of
/// the node's result) and is written where the node's code stands.
pub(super) struct Body {
    pub stmts: TokenStream,
    pub value: TokenStream,
}

impl Body {
    /// A node's code that is one block: bound, so that its status is a
    /// value that reads no observer.
    pub(super) fn block(code: TokenStream) -> Body {
        Body {
            stmts: quote!(let __bt_s = #code;),
            value: quote!(__bt_s),
        }
    }
}

impl Emitter<'_> {
    /// The expression that ticks node `id` and evaluates to its status: a
    /// call of the node's own method, or for a plain leaf (and inside a
    /// `switch` arm, whose bindings only the arm's code sees) the code itself.
    pub(super) fn tick(&self, id: usize) -> TokenStream {
        let node = self.node(id);
        if let Some(leaf) = self.plain_leaf(id) {
            return leaf;
        }
        let n = Literal::usize_unsuffixed(id);
        let Body { stmts, value } = self.kind_tick(id);
        let hooks = &node.hooks;
        let code = if !hooks.has_guards() && !hooks.has_completion_hooks() {
            quote! {
                __bt_obs.on_enter(#n);
                #stmts
                __bt::leave(__bt_obs, #n, #value)
            }
        } else {
            let body = self.guarded(id, quote!({ #stmts #value }));
            quote! {
                __bt_obs.on_enter(#n);
                let __bt_s = #body;
                __bt_obs.on_result(#n, __bt_s);
                __bt_s
            }
        };
        // A `switch` arm's node stays in the arm, whose bindings only the
        // arm's code sees.
        if node.in_arm {
            return quote!({ #code });
        }
        // Small subtrees are inlined always, so that the optimiser sees
        // their branches in their parent's, as it would hand-written code.
        let inline = if self.tree.subtree_end(id) - id < INLINE_ALWAYS_BELOW {
            quote!(#[inline(always)])
        } else {
            quote!(#[inline])
        };
        let (ctx, ty) = (self.ctx(), &self.tree.context);
        let f = format_ident!("__bt_tick_{}", id);
        let (params, clause) = self.method_generics(true);
        self.methods.borrow_mut().insert(
            id,
            quote! {
                #inline
                fn #f #params (&mut self, #ctx: &mut #ty, __bt_obs: &mut O, __bt_wake: &mut bool) -> ::bt::Status #clause {
                    #code
                }
            },
        );
        quote!(self.#f(#ctx, __bt_obs, __bt_wake))
    }

    /// Child `c`'s code as a `match` scrutinee: a plain leaf is bound to a
    /// local first (its one long expression would otherwise be spread over
    /// the `match` line), other children are matched as they are.
    pub(super) fn bind(&self, c: usize, child: TokenStream) -> (TokenStream, TokenStream) {
        if self.is_plain_leaf(c) {
            (quote!(let __bt_c = #child;), quote!(__bt_c))
        } else {
            (TokenStream::new(), child)
        }
    }

    /// Whether node `id` is a condition or action without guards or
    /// completion hooks, which [`Self::plain_leaf`] writes as one expression.
    pub(super) fn is_plain_leaf(&self, id: usize) -> bool {
        let node = self.node(id);
        !node.hooks.has_guards()
            && !node.hooks.has_completion_hooks()
            && matches!(
                node.kind,
                Kind::Condition(_) | Kind::Action { inline: false, .. }
            )
    }

    /// A condition or action without guards or hooks, as one expression:
    /// its `on_enter` is reported before the user's code runs.
    pub(super) fn plain_leaf(&self, id: usize) -> Option<TokenStream> {
        if !self.is_plain_leaf(id) {
            return None;
        }
        let node = self.node(id);
        let n = Literal::usize_unsuffixed(id);
        let enter = quote!(__bt::enter(__bt_obs, #n));
        match &node.kind {
            Kind::Condition(expr) => Some(crate::emit::condition_status(enter, expr)),
            Kind::Action { expr, .. } => Some(crate::emit::action_status(enter, expr)),
            _ => None,
        }
    }

    /// The context's time, read where a timed node is written so that a
    /// context without `bt::Clock` is reported at that node.
    pub(super) fn now(&self, id: usize) -> TokenStream {
        let span = self.node(id).keyword;
        let mut ctx = self.ctx().clone();
        ctx.set_span(span);
        // The type is respanned too: rustc reports the missing impl at it.
        let ty = crate::file_source::respan(self.tree.context.clone(), span);
        quote_spanned!(span=> <#ty as ::bt::Clock>::now(&*#ctx))
    }

    /// GUARD-1's checks while the node is idle; with GUARD-2, only `while_`
    /// while it runs (false halts it).
    fn guard_checks(&self, id: usize) -> TokenStream {
        let node = self.node(id);
        let h = &node.hooks;
        let l = block_label("guard_", id);
        let runs = node.runs != Runs::Never;
        let flag = self.field_of(id, super::state::GUARDED_RUNNING);
        let exit = |guard: &Option<TokenStream>, when: TokenStream, status: TokenStream| {
            guard
                .as_ref()
                .map(|e| quote!(if #when #e { break #l #status; }))
        };
        let failure_if = exit(&h.failure_if, quote!(), quote!(__BtFailure));
        let success_if = exit(&h.success_if, quote!(), quote!(__BtSuccess));
        let skip_if = exit(&h.skip_if, quote!(), quote!(__BtSkipped));
        let while_idle = exit(&h.while_, quote!(!), quote!(__BtSkipped));
        let idle = quote!(#failure_if #success_if #skip_if #while_idle);
        if !runs {
            return idle;
        }
        let was = Self::get_slot(&flag, &quote!(bool));
        // GUARD-2: while running only `while_` is re-checked; false halts the node.
        let while_running = h.while_.as_ref().map(|e| {
            let halt = super::halt::halt_method(id);
            let ctx = self.ctx();
            quote! {
                else if !#e {
                    self.#halt(#ctx, __bt_obs);
                    break #l __BtSkipped;
                }
            }
        });
        quote! {
            if !#was { #idle } #while_running
        }
    }

    /// GUARD-1, GUARD-2 and HOOK-1 around a node's body.
    fn guarded(&self, id: usize, body: TokenStream) -> TokenStream {
        let node = self.node(id);
        let h = &node.hooks;
        if !h.has_guards() && !h.has_completion_hooks() {
            return body;
        }
        let l = block_label("guard_", id);
        let runs = node.runs != Runs::Never;
        let flag = self.field_of(id, super::state::GUARDED_RUNNING);
        let guards = h.has_guards().then(|| self.guard_checks(id));
        let record = (h.has_guards() && runs)
            .then(|| Self::set_slot(&flag, &quote!(bool), quote!(__bt_g == __BtRunning)));
        let on_success = h.on_success.as_ref().map(|e| quote!(#e;));
        let on_failure = h.on_failure.as_ref().map(|e| quote!(#e;));
        let post = h.post.as_ref().map(|e| quote!(#e;));
        let hooks = h.has_completion_hooks().then(|| {
            quote! {
                match __bt_g {
                    __BtSuccess => { #on_success #post }
                    __BtFailure => { #on_failure #post }
                    _ => {}
                }
            }
        });
        quote! {{
            let __bt_g: ::bt::Status = #l: {
                #guards
                #body
            };
            #record
            #hooks
            __bt_g
        }}
    }
}
