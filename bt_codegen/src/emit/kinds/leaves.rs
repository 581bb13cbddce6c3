//! Leaves (LEAF-1 to LEAF-4: conditions, actions, tasks, the built-in
//! leaves) and subtrees: their state, tick and halt.

use crate::crate_path::PRIVATE;
use crate::emit::Emitter;
use crate::emit::state::{Field, FieldKind};
use crate::lower::Kind;
use bt_grammar::Builtin;
use proc_macro2::TokenStream;
use quote::{format_ident, quote, quote_spanned};

impl Emitter<'_> {
    /// A `sleep`'s start, a task object, a subtree's own state; the other
    /// leaves keep nothing.
    pub(super) fn leaf_fields(&self, id: usize) -> Vec<Field> {
        let field = self.field(id);
        let field = match &self.node(id).kind {
            Kind::Builtin(Builtin::Sleep(ms)) if *ms > 0 => Field::plain(
                field,
                quote!(::core::option::Option<::core::time::Duration>),
                quote!(::core::option::Option::None),
            ),
            Kind::Task { expr, ty } => {
                let span = crate::lower::first_span(expr);
                Field::plain(
                    field,
                    quote!(#PRIVATE::TaskSlot<#ty>),
                    quote_spanned!(span=> #PRIVATE::TaskSlot::<#ty>::new(#expr)),
                )
                .of_kind(FieldKind::Task)
            }
            Kind::Subtree { tree, .. } => Field::plain(
                field,
                tree.clone(),
                // A qualified path, so that an unknown name is one error, the same
                // as at the field's type.
                quote_spanned!(crate::lower::first_span(tree)=> <#tree as ::core::default::Default>::default()),
            )
            .of_kind(FieldKind::Subtree),
            _ => return Vec::new(),
        };
        vec![field]
    }

    /// Halting a leaf: a `sleep` forgets its start (LEAF-4), a task is
    /// halted (LEAF-3), a subtree halts through its own tree.
    pub(super) fn halt_leaf(&self, id: usize) -> TokenStream {
        let f = self.field(id);
        match &self.node(id).kind {
            Kind::Builtin(Builtin::Sleep(1..)) => quote!(self.#f = ::core::option::Option::None;),
            Kind::Task { expr, .. } => {
                let run = self.run_task(id, expr, true);
                quote!(#run;)
            }
            Kind::Subtree { .. } => self.halt_subtree(id),
            _ => TokenStream::new(),
        }
    }

    /// What a leaf or subtree node does when ticked (LEAF-1 to LEAF-4).
    pub(super) fn leaf(&self, id: usize) -> TokenStream {
        let node = self.node(id);
        let ctx = self.ctx();
        match &node.kind {
            // The node's events are reported around its guards and hooks.
            Kind::Condition(expr) => crate::emit::condition_status(crate::emit::unobserved(), expr),
            Kind::Action { expr, .. } => {
                crate::emit::action_status(crate::emit::unobserved(), expr)
            }
            Kind::Task { expr, .. } => self.run_task(id, expr, false),
            Kind::Builtin(Builtin::AlwaysSuccess) => quote!(__BtSuccess),
            Kind::Builtin(Builtin::AlwaysFailure) => quote!(__BtFailure),
            Kind::Builtin(Builtin::Sleep(0)) => quote!(__BtSuccess),
            Kind::Builtin(Builtin::Sleep(ms)) => self.sleep(id, *ms),
            Kind::Subtree { .. } => {
                let f = format_ident!("__bt_subtree_{}", id);
                quote!(self.#f(#ctx, __bt_obs, __BtSome(__bt_wake)))
            }
            // The dispatch sends the other kinds to their own families.
            Kind::Control(_) | Kind::Decorator(_) | Kind::Switch { .. } | Kind::Custom { .. } => {
                TokenStream::new()
            }
        }
    }

    /// Ticks or halts a task; both calls carry the task expression's span,
    /// so a value that is not a task is one error there.
    pub(super) fn run_task(&self, id: usize, expr: &TokenStream, halt: bool) -> TokenStream {
        let span = crate::lower::first_span(expr);
        let mut f = self.field(id);
        f.set_span(span);
        let ty = &self.tree.context;
        let mut ctx = self.ctx().clone();
        ctx.set_span(span);
        let Kind::Task { ty: task, .. } = &self.node(id).kind else {
            return TokenStream::new();
        };
        quote_spanned! {span=>
            __bt::TaskSlot::run(&mut self.#f, #ctx, #halt, (
                <#task as ::bt::Task<#ty>>::on_start,
                <#task as ::bt::Task<#ty>>::on_running,
                <#task as ::bt::Task<#ty>>::on_halted,
            ))
        }
    }

    /// LEAF-4: `sleep(D)` is running until D has passed since it started.
    fn sleep(&self, id: usize, ms: u64) -> TokenStream {
        let f = self.field(id);
        let now = self.now(id);
        quote! {{
            let __bt_now = #now;
            match self.#f {
                ::core::option::Option::None => {
                    self.#f = ::core::option::Option::Some(__bt_now);
                    __BtRunning
                }
                ::core::option::Option::Some(__bt_start)
                    if __bt_now.saturating_sub(__bt_start) >= ::core::time::Duration::from_millis(#ms) =>
                {
                    self.#f = ::core::option::Option::None;
                    __BtSuccess
                }
                ::core::option::Option::Some(_) => __BtRunning,
            }
        }}
    }

    /// Halts subtree node `id` through its own tree, which also resets it.
    pub(in crate::emit) fn halt_subtree(&self, id: usize) -> TokenStream {
        let (f, ctx) = (format_ident!("__bt_subtree_{}", id), self.ctx());
        quote!(self.#f(#ctx, __bt_obs, ::core::option::Option::None);)
    }

    /// The one method that ticks (given `wake`) or halts subtree node `id`,
    /// so that a subtree given the wrong context is one error, at its name.
    pub(in crate::emit) fn subtree_method(&self, id: usize) -> TokenStream {
        let Kind::Subtree { tree, place } = &self.node(id).kind else {
            return TokenStream::new();
        };
        let at = crate::lower::first_span(tree);
        let (ctx, ty) = (self.ctx(), &self.tree.context);
        let mut field = self.field(id);
        field.set_span(at);
        let on = self.subtree_context(id);
        let (f, base) = (
            format_ident!("__bt_subtree_{}", id),
            format_ident!("__BT_BASE_{}", id),
        );
        let offset = quote!(&mut ::bt::Offset::new(__bt_obs, Self::#base));
        // On the parent's own context, whose type is known here, the trait
        // is named with it: a wrong context is then the trait's own error.
        // A place's type is not known, so a helper takes it from the value.
        let call = match place {
            None => {
                let ty = crate::file_source::respan(ty.clone(), at);
                quote_spanned! {at=>
                    match __bt_wake {
                        __BtSome(__bt_wake) => <#tree as ::bt::Tree<#ty>>::__pass(&mut self.#field, #on, #offset, __bt_wake),
                        ::core::option::Option::None => {
                            <#tree as ::bt::Tree<#ty>>::halt_with(&mut self.#field, #on, #offset);
                            __BtSuccess
                        }
                    }
                }
            }
            Some(_) => quote_spanned! {at=>
                __bt::subtree(#on, &mut self.#field, #offset, __bt_wake)
            },
        };
        let (params, clause) = self.method_generics(true);
        quote! {
            #[inline(always)]
            fn #f #params (
                &mut self,
                #ctx: &mut #ty,
                __bt_obs: &mut O,
                __bt_wake: ::core::option::Option<&mut bool>,
            ) -> ::bt::Status #clause {
                #call
            }
        }
    }

    /// The context subtree node `id` runs on: the parent's own, or
    /// `&mut PLACE`. Its type picks the subtree's `bt::Tree` impl, so a
    /// subtree given the wrong context is one error at the subtree's name.
    pub(super) fn subtree_context(&self, id: usize) -> TokenStream {
        let Kind::Subtree { tree, place } = &self.node(id).kind else {
            return TokenStream::new();
        };
        match place {
            Some(p) => quote_spanned!(crate::lower::first_span(p)=> &mut #p),
            None => {
                let mut ctx = self.ctx().clone();
                ctx.set_span(crate::lower::first_span(tree));
                quote!(#ctx)
            }
        }
    }
}
