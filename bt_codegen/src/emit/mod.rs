//! Emission: the tree's struct, its public API, its `bt::Tree` impl and the
//! hidden items its pass uses. Output order is deterministic.

mod halt;
mod meta;
mod tick;

use crate::lower::{Kind, Runs, Tree};
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote, quote_spanned};

/// Emits one lowered tree.
pub fn tree(tree: &Tree) -> TokenStream {
    let e = Emitter { tree };
    let state = e.state_struct();
    let api = e.api();
    let imp = e.tree_impl();
    let hidden = e.hidden();
    quote! {
        #state
        #api
        #imp
        #hidden
    }
}

pub(crate) struct Emitter<'a> {
    tree: &'a Tree,
}

/// `::bt::Status::Success` or `::bt::Status::Failure`.
fn status(s: tick::Status) -> TokenStream {
    match s {
        tick::Status::Success => quote!(::bt::Status::Success),
        tick::Status::Failure => quote!(::bt::Status::Failure),
    }
}

impl Emitter<'_> {
    /// The state field of node `id`, named after its kind.
    fn field(&self, id: usize) -> Ident {
        let kind = match &self.tree.nodes[id].kind {
            Kind::Control(c) => c.keyword(),
            Kind::Subtree { .. } => "subtree",
            Kind::Decorator(d) => d.keyword(),
            Kind::Condition(_) => "condition",
            Kind::Action(_) => "action",
        };
        format_ident!("{}_{}", kind, id)
    }

    /// The integer type of node `id`'s cursor.
    fn int(&self, id: usize) -> TokenStream {
        if self.tree.nodes[id].children.len() < usize::from(u8::MAX) {
            quote!(u8)
        } else {
            quote!(u16)
        }
    }

    /// Reads node `id`'s slot (zero when the slot is compiled out).
    fn get(&self, id: usize) -> TokenStream {
        let (f, int) = (self.field(id), self.int(id));
        quote!(::bt::__private::Cell::<#int>::get(&self.#f))
    }

    /// Writes node `id`'s slot.
    fn set(&self, id: usize, value: TokenStream) -> TokenStream {
        let (f, int) = (self.field(id), self.int(id));
        quote!(::bt::__private::Cell::<#int>::set(&mut self.#f, #value);)
    }

    fn root_runs(&self) -> bool {
        self.tree.nodes[0].runs == Runs::Typed
    }

    /// The struct: only the state the tree needs (DESIGN section 4).
    fn state_struct(&self) -> TokenStream {
        let Tree { vis, name, .. } = self.tree;
        let docs = self.docs();
        let fields = self.fields().into_iter().map(|(f, ty, _)| quote!(#f: #ty,));
        quote! {
            #docs
            #vis struct #name {
                #(#fields)*
            }
        }
    }

    fn docs(&self) -> TokenStream {
        if self.tree.docs.is_empty() {
            let text = format!(
                " The behavior tree `{}`, compiled by `bt!`.",
                self.tree.name
            );
            return quote!(#[doc = #text]);
        }
        let docs = &self.tree.docs;
        quote!(#(#[doc = #docs])*)
    }

    /// Each state field with its type and idle value.
    fn fields(&self) -> Vec<(Ident, TokenStream, TokenStream)> {
        let name = &self.tree.name;
        let mut out = Vec::new();
        if self.root_runs() {
            out.push((
                format_ident!("running"),
                quote!(::bt::__private::Slot<bool, { #name::__BT_RUNS_0 }>),
                quote!(::bt::__private::idle::<bool, _>()),
            ));
        }
        for node in &self.tree.nodes {
            let gate = format_ident!("__BT_RUNS_{}", node.id);
            let int = self.int(node.id);
            let slot = quote!(::bt::__private::Slot<#int, { #name::#gate }>);
            let field = self.field(node.id);
            match &node.kind {
                Kind::Control(bt_grammar::Control::SequenceWithMemory) => {
                    out.push((field, int, quote!(0)))
                }
                Kind::Control(_) if node.runs == Runs::Typed => {
                    out.push((field, slot, quote!(::bt::__private::idle::<#int, _>())));
                }
                Kind::Subtree { tree, .. } => out.push((
                    field,
                    tree.clone(),
                    quote_spanned!(crate::lower::first_span(tree)=> #tree::new()),
                )),
                _ => {}
            }
        }
        out
    }

    /// `const fn new` needs every field's idle value to be constant: true
    /// unless a subtree's `new` (defined elsewhere) might not be `const`.
    fn const_new(&self) -> bool {
        self.tree.subtrees().next().is_none()
    }

    /// The inherent API, so calling it needs no trait in scope.
    fn api(&self) -> TokenStream {
        let Tree {
            name,
            binding: ctx,
            context: ty,
            ..
        } = self.tree;
        let inits = self
            .fields()
            .into_iter()
            .map(|(f, _, init)| quote!(#f: #init,));
        let constness = self.const_new().then(|| quote!(const));
        quote! {
            #[allow(dead_code)]
            impl #name {
                /// A tree with every node idle.
                #[must_use]
                pub #constness fn new() -> Self {
                    Self { #(#inits)* }
                }

                /// Ticks the tree once from the root and returns the root's status.
                #[inline]
                pub fn tick(&mut self, #ctx: &mut #ty) -> ::bt::Status {
                    <Self as ::bt::Tree>::tick(self, #ctx)
                }

                /// Ticks the tree, reporting each node's events to `observer`.
                #[inline]
                pub fn tick_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status {
                    <Self as ::bt::Tree>::tick_with(self, #ctx, observer)
                }

                /// Exactly one pass from the root (SEMANTICS TICK-1).
                #[inline]
                pub fn tick_exactly_once(&mut self, #ctx: &mut #ty) -> ::bt::Status {
                    <Self as ::bt::Tree>::tick_exactly_once(self, #ctx)
                }

                /// Halts every running node, so that no action is left running.
                #[inline]
                pub fn halt(&mut self, #ctx: &mut #ty) {
                    <Self as ::bt::Tree>::halt(self, #ctx)
                }

                /// Halts every running node, reporting each halt to `observer`.
                #[inline]
                pub fn halt_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) {
                    <Self as ::bt::Tree>::halt_with(self, #ctx, observer)
                }
            }

            impl ::core::default::Default for #name {
                fn default() -> Self {
                    Self::new()
                }
            }

            impl ::core::fmt::Debug for #name {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                    f.debug_struct(::core::stringify!(#name)).finish_non_exhaustive()
                }
            }
        }
    }

    fn tree_impl(&self) -> TokenStream {
        let Tree {
            name,
            binding: ctx,
            context: ty,
            ..
        } = self.tree;
        let root = self.tick(0);
        let nodes = self.nodes_const();
        let (record, halt) = if self.root_runs() {
            (
                quote!(::bt::__private::Cell::<bool>::set(&mut self.running, ::core::matches!(__bt_s, ::bt::Status::Running));),
                quote! {
                    if ::bt::__private::Cell::<bool>::get(&self.running) {
                        self.__bt_halt_0(#ctx, __bt_obs);
                        ::bt::__private::Cell::<bool>::set(&mut self.running, false);
                    }
                },
            )
        } else {
            (TokenStream::new(), TokenStream::new())
        };
        let unused = (!self.root_runs()).then(|| quote!(let _ = (#ctx, __bt_obs);));
        let can_run = if self.root_runs() {
            quote!(#name::__BT_RUNS_0)
        } else {
            quote!(false)
        };
        quote! {
            impl ::bt::Tree for #name {
                type Context = #ty;
                #nodes
                const __CAN_RUN: bool = #can_run;

                #[inline]
                fn tick_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status {
                    ::bt::Tree::__pass(self, #ctx, observer)
                }

                fn halt_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, __bt_obs: &mut O) {
                    #unused
                    #halt
                }

                #[inline]
                #[allow(unused_mut, unused_variables, unused_assignments, unreachable_code, clippy::all)]
                fn __pass<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, __bt_obs: &mut O) -> ::bt::Status {
                    let __bt_s = #root;
                    #record
                    __bt_s
                }
            }
        }
    }

    /// Actions as functions (so their return type gives `CAN_RUN` at compile
    /// time), the run gates, subtree bases and the halt methods.
    fn hidden(&self) -> TokenStream {
        let Tree {
            name,
            binding: ctx,
            context: ty,
            ..
        } = self.tree;
        let mut items = Vec::new();
        for node in &self.tree.nodes {
            let gate = format_ident!("__BT_RUNS_{}", node.id);
            match &node.kind {
                Kind::Action(expr) => {
                    let f = format_ident!("__bt_action_{}", node.id);
                    let span = crate::lower::first_span(expr);
                    let ret = quote_spanned!(span=> impl ::bt::IntoStatus);
                    items.push(quote! {
                        #[inline(always)]
                        fn #f(#ctx: &mut #ty) -> #ret {
                            #expr
                        }
                        const #gate: bool = ::bt::__private::can_run(&#name::#f);
                    });
                }
                Kind::Subtree { tree, .. } => {
                    items.push(quote!(const #gate: bool = <#tree as ::bt::Tree>::__CAN_RUN;));
                }
                _ if node.runs == Runs::Typed => {
                    let any = node
                        .children
                        .iter()
                        .filter(|&&c| self.tree.nodes[c].runs == Runs::Typed)
                        .map(|c| format_ident!("__BT_RUNS_{}", c));
                    items.push(quote!(const #gate: bool = #(#name::#any)||*;));
                }
                _ => {}
            }
        }
        let bases = self.subtree_bases();
        let halts = self.halt_methods();
        let meta = self.nodes_tables();
        quote! {
            #[doc(hidden)]
            #[allow(dead_code, unused_variables, non_upper_case_globals, clippy::all)]
            impl #name {
                #(#items)*
                #bases
                #meta
                #halts
            }
        }
    }
}
