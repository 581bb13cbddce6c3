//! The user's own nodes, `control(EXPR)` and `decorator(EXPR)` (CUSTOM-1
//! to CUSTOM-5): the value stored inline, the mask of its running children,
//! its tick through a children handle, and the `Kids` impl that handle
//! reaches the children through (a `match` on the index per method).

use crate::crate_path::PRIVATE;
use crate::emit::state::{Field, FieldKind, mask_type};
use crate::emit::{Emitter, type_name};
use crate::lower::{Kind, Runs};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};

/// The suffix of a custom node's mask of running children.
const KIDS_RUNNING: &str = "running_children";

impl Emitter<'_> {
    /// The node's value, and the mask of its children that are running
    /// (zero-sized when none can run).
    pub(super) fn custom_fields(&self, id: usize) -> Vec<Field> {
        let Kind::Custom { expr, ty, .. } = &self.node(id).kind else {
            return Vec::new();
        };
        let span = crate::lower::first_span(expr);
        let slot = Field::plain(
            self.field(id),
            quote!(#PRIVATE::NodeSlot<#ty>),
            quote_spanned!(span=> #PRIVATE::NodeSlot::<#ty>::new(#expr)),
        )
        .of_kind(FieldKind::Task);
        let mask = Field::slot(
            self.field_of(id, KIDS_RUNNING),
            self.kids_mask(id),
            self.children_gate(id),
        );
        vec![slot, mask]
    }

    /// The children of node `id` that are custom nodes, with their indices.
    fn custom_children(&self, id: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.node(id)
            .children
            .iter()
            .copied()
            .enumerate()
            .filter(|&(_, c)| matches!(self.node(c).kind, Kind::Custom { .. }))
    }

    fn kids_mask(&self, id: usize) -> TokenStream {
        mask_type(self.node(id).children.len())
    }

    /// The node's trait, its method `method` named through it with the
    /// expression's span, so that a value of the wrong type is one error
    /// there, however many places call the node.
    fn custom_call(&self, id: usize, method: &str) -> TokenStream {
        let Kind::Custom {
            expr,
            ty,
            decorator,
        } = &self.node(id).kind
        else {
            return TokenStream::new();
        };
        let span = crate::lower::first_span(expr);
        let context = crate::file_source::respan(self.tree.context.clone(), span);
        let tr = if *decorator {
            quote_spanned!(span=> ::bt::Decorator)
        } else {
            quote_spanned!(span=> ::bt::Control)
        };
        let method = format_ident!("{}", method, span = span);
        quote_spanned!(span=> <#ty as #tr<#context>>::#method)
    }

    /// The `Kids` trait of node `id`, as the tree implements it.
    fn kids_trait(&self, id: usize) -> TokenStream {
        let ty = &self.tree.context;
        let n = Literal::usize_unsuffixed(id);
        quote!(__bt::Kids::<#ty, #n>)
    }

    /// CUSTOM-1: the value is taken out of the tree for its tick, so that
    /// the handle can lend the tree to the children; CUSTOM-2: a node that
    /// completes leaves no child running.
    pub(super) fn custom_tick(&self, id: usize) -> TokenStream {
        let (f, ctx) = (self.field(id), self.ctx());
        let tick = self.custom_call(id, "tick");
        let n = Literal::usize_unsuffixed(id);
        let kids = self.kids_trait(id);
        let resets = self.custom_children(id).next().is_some();
        let settle = (resets || self.children_gate(id).to_string() != "false").then(|| {
            quote! {
                if __bt_s != __BtRunning {
                    #kids::halt_kids(self, #ctx, __bt_obs);
                }
            }
        });
        let on_start = self.custom_call(id, "on_start");
        // CUSTOM-5: under a built-in parent, a completed node is reset (the
        // parent moves on or resets it before it is ticked again); under a
        // custom one it stays active until that node resets it.
        let keep = self
            .node(id)
            .parent
            .is_some_and(|p| matches!(self.node(p).kind, Kind::Custom { .. }));
        quote! {{
            let mut __bt_n = __bt::NodeSlot::take(&mut self.#f);
            if !__bt::NodeSlot::active(&self.#f) {
                #on_start(&mut __bt_n, #ctx);
            }
            let __bt_s = #tick(&mut __bt_n, #ctx, &mut __bt::Handle::<_, _, #n>::new(self, __bt_obs, __bt_wake));
            __bt::NodeSlot::put(&mut self.#f, __bt_n, __bt_s, #keep);
            #settle
            __bt_s
        }}
    }

    /// CUSTOM-3: the running children are halted, then the node's own hook.
    pub(super) fn halt_custom(&self, id: usize) -> TokenStream {
        let (f, ctx) = (self.field(id), self.ctx());
        let on_halted = self.custom_call(id, "on_halted");
        let kids = self.kids_trait(id);
        quote! {
            #kids::halt_kids(self, #ctx, __bt_obs);
            #on_halted(__bt::NodeSlot::halt(&mut self.#f), #ctx);
        }
    }

    /// CUSTOM-4: the tree's `halt` halts the custom nodes that were idle
    /// too, as BehaviorTree.CPP's `haltTree` does: what each records before
    /// the halt, and what runs after it.
    pub(in crate::emit) fn halt_idle_customs(&self) -> (TokenStream, TokenStream) {
        let ctx = self.ctx();
        let (mut before, mut after) = (TokenStream::new(), TokenStream::new());
        for node in self.tree.customs() {
            let f = self.field(node.id);
            let idle = format_ident!("__bt_idle_{}", node.id);
            let on_halted = self.custom_call(node.id, "on_halted");
            before.extend(quote!(let #idle = !__bt::NodeSlot::running(&self.#f);));
            after.extend(quote! {
                if #idle {
                    #on_halted(__bt::NodeSlot::halt(&mut self.#f), #ctx);
                }
            });
        }
        (before, after)
    }

    /// The `Kids` impl of every custom node: ticking, halting and asking
    /// about child `i` is a `match` on `i` over the children's own code.
    pub(in crate::emit) fn kids_impls(&self) -> TokenStream {
        self.tree
            .customs()
            .map(|node| self.kids_impl(node.id))
            .collect()
    }

    fn kids_impl(&self, id: usize) -> TokenStream {
        let tree = self.tree;
        let (name, ty) = (&tree.name, &tree.context);
        let g = &tree.generics;
        let (impl_params, own, impl_where) = (g.impl_params(), g.own_params(), g.impl_where());
        let len = Literal::usize_unsuffixed(self.node(id).children.len());
        let n = Literal::usize_unsuffixed(id);
        let label = type_name(&self.node(id).kind).unwrap_or_default();
        let (_, m, get) = self.kids_mask_read(id);
        let tick = self.tick_kid(id);
        let halt = self.halt_kids(id);
        let allowed = crate::emit::allowed_lints();
        quote! {
            #[allow(unused_variables, unused_mut, unused_assignments, unreachable_code)]
            #allowed
            impl #impl_params __bt::Kids<#ty, #n> for #name #own #impl_where {
                const LEN: usize = #len;
                const NAME: &'static str = #label;

                #tick

                #halt

                #[inline]
                fn kid_running(&self, __bt_i: usize) -> bool {
                    let __bt_m: #m = #get;
                    __bt_m >> __bt_i & 1 != 0
                }
            }
        }
    }

    /// Custom node `id`'s mask of running children: its field, its type
    /// and its read.
    fn kids_mask_read(&self, id: usize) -> (proc_macro2::Ident, TokenStream, TokenStream) {
        let (mask, m) = (self.field_of(id, KIDS_RUNNING), self.kids_mask(id));
        let get = Self::get_slot(&mask, &m);
        (mask, m, get)
    }

    /// `Kids::tick_kid`: child `i`'s code, its running bit recorded.
    fn tick_kid(&self, id: usize) -> TokenStream {
        let (ctx, ty) = (self.ctx(), &self.tree.context);
        let (mask, m, get) = self.kids_mask_read(id);
        let ticks = self.node(id).children.iter().enumerate().map(|(i, &c)| {
            let i = Literal::usize_unsuffixed(i);
            let code = self.tick(c);
            quote!(#i => #code,)
        });
        let record = Self::set_slot(
            &mask,
            &m,
            quote!(if __bt_s == __BtRunning {
                __bt_m | __bt_bit
            } else {
                __bt_m & !__bt_bit
            }),
        );
        quote! {
            #[inline]
            fn tick_kid<O: ::bt::Observer>(
                &mut self,
                __bt_i: usize,
                #ctx: &mut #ty,
                __bt_obs: &mut O,
                __bt_wake: &mut bool,
            ) -> ::bt::Status {
                let __bt_s = match __bt_i {
                    #(#ticks)*
                    _ => ::core::unreachable!(),
                };
                let (__bt_m, __bt_bit): (#m, #m) = (#get, 1 << __bt_i);
                #record
                __bt_s
            }
        }
    }

    /// `Kids::halt_kid` and `Kids::halt_kids`: a running child is halted
    /// and its bit cleared; a completed custom child is reset, so that its
    /// next tick starts afresh.
    fn halt_kids(&self, id: usize) -> TokenStream {
        let (ctx, ty) = (self.ctx(), &self.tree.context);
        let (mask, m, get) = self.kids_mask_read(id);
        let runs: Vec<(usize, usize)> = (self.node(id).children.iter().copied().enumerate())
            .filter(|&(_, c)| self.node(c).runs != Runs::Never)
            .collect();
        let halt_arms = runs.iter().map(|&(i, c)| {
            let i = Literal::usize_unsuffixed(i);
            let halt = self.halt_child(c);
            quote!(#i => { #halt })
        });
        let halt_all = runs.iter().map(|&(i, c)| {
            let bit = Literal::u128_unsuffixed(1u128 << i);
            let halt = self.halt_child(c);
            quote!(if __bt_m & #bit != 0 { #halt })
        });
        let clear = Self::set_slot(&mask, &m, quote!(__bt_m & !__bt_bit));
        let clear_all = Self::set_slot(&mask, &m, quote!(0));
        let reset_arms = self.custom_children(id).map(|(i, c)| {
            let (i, f) = (Literal::usize_unsuffixed(i), self.field(c));
            quote!(#i => __bt::NodeSlot::reset(&mut self.#f),)
        });
        let arms = |arms: Vec<TokenStream>| {
            (!arms.is_empty()).then(|| quote!(match __bt_i { #(#arms)* _ => {} }))
        };
        let halt_one = arms(halt_arms.collect());
        let reset_one = arms(reset_arms.collect()).map(|m| quote!(else { #m }));
        let reset_all = self.custom_children(id).map(|(_, c)| {
            let f = self.field(c);
            quote!(__bt::NodeSlot::reset(&mut self.#f);)
        });
        quote! {
            #[inline]
            fn halt_kid<O: ::bt::Observer>(&mut self, __bt_i: usize, #ctx: &mut #ty, __bt_obs: &mut O) {
                let (__bt_m, __bt_bit): (#m, #m) = (#get, 1 << __bt_i);
                if __bt_m & __bt_bit != 0 {
                    #clear
                    #halt_one
                } #reset_one
            }

            #[inline]
            fn halt_kids<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, __bt_obs: &mut O) {
                let __bt_m: #m = #get;
                if __bt_m != 0 {
                    #clear_all
                    #(#halt_all)*
                }
                #(#reset_all)*
            }
        }
    }
}
