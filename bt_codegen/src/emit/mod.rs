//! Emission: the tree's struct, its public API, its `bt::Tree` impl and the
//! hidden items its pass uses. What each kind of node stores, does when
//! ticked and does when halted is in `kinds`, one file per family; the
//! modules here assemble it. Output order is deterministic.

mod api;
mod halt;
mod kinds;
mod meta;
mod registry;
mod state;
mod tick;

use crate::lower::{Kind, Node, Runs, Tree};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote, quote_spanned};

pub(crate) use api::Surface;
pub use meta::{kind_of, type_name};

/// Emits one lowered tree.
pub fn tree(tree: &Tree) -> TokenStream {
    let e = Emitter {
        tree,
        methods: Default::default(),
        fields: Default::default(),
        used_gates: Default::default(),
        typed: tree.typed_actions(),
    };
    let state = e.state_struct();
    let holder = e.table_holder_struct();
    let api = e.api();
    let imp = e.tree_impl();
    let hidden = e.hidden(imp);
    // Only where `bt::dynamic` is wanted: its closures cost compile time.
    let registry = if cfg!(feature = "registry") {
        e.registry()
    } else {
        TokenStream::new()
    };
    quote! {
        #state
        #holder
        #api
        #hidden
        #registry
    }
}

pub(crate) struct Emitter<'a> {
    tree: &'a Tree,
    /// The tick method of each node that has one, by node id, collected
    /// while the pass is emitted.
    methods: std::cell::RefCell<std::collections::BTreeMap<usize, TokenStream>>,
    /// The state fields, computed on first use.
    fields: std::cell::OnceCell<Vec<state::Field>>,
    /// The nodes whose `__BT_RUNS_{id}` constant some code reads, so that
    /// only those are defined (the run gates are emitted last).
    used_gates: std::cell::RefCell<std::collections::BTreeSet<usize>>,
    /// Each typed action's number, by node id (`Tree::typed_actions`).
    typed: Vec<Option<u32>>,
}

/// A completed status as tokens: the pass's short name for it, which is
/// also a safe `break` value (syn, so prettyplease and cargo-expand, misreads
/// `break 'label ::path` as a labelled expression).
fn status(success: bool) -> TokenStream {
    if success {
        quote!(__BtSuccess)
    } else {
        quote!(__BtFailure)
    }
}

/// The clippy lints node code can trigger: it is written for every shape
/// of node, so some of it is trivial for a given tree (a `match` on one
/// status, a block that only returns its binding, an `if` nested in a
/// guard's, an action returning `()` turned into a status). Nothing broader.
pub(crate) fn allowed_lints() -> TokenStream {
    quote! {
        #[allow(
            clippy::assign_op_pattern,
            clippy::blocks_in_conditions,
            clippy::collapsible_if,
            clippy::let_and_return,
            clippy::no_effect,
            clippy::single_match,
            clippy::unit_arg
        )]
    }
}

/// The name of a slot type the runtime has short accessors for.
fn typed_slot(ty: &TokenStream) -> Option<&'static str> {
    match ty.to_string().as_str() {
        "bool" => Some("bool"),
        "u8" => Some("u8"),
        "u16" => Some("u16"),
        _ => None,
    }
}

/// The function that returns the types of typed actions `128 * n` on
/// (never called), and the constant that reads them.
pub(crate) fn action_types(n: u32) -> (Ident, Ident) {
    (
        format_ident!("__bt_action_types_{}", n),
        format_ident!("__BT_ACTION_TYPES_{}", n),
    )
}

/// A condition's status through the runtime's `Entered::cond`, where
/// `entered` is the leaf's `__bt::enter(..)` or [`unobserved`]. Every copy
/// of a leaf (the tick, a guarded leaf's body, the registry) is written
/// through the same method with the expression's span, so that a mistake in
/// it is the same error at each copy, which rustc prints once. The method's
/// `bool` argument makes a condition of another type rustc's mismatched-types
/// error at the expression; an `if` would say it without the note on `cond`,
/// but prettyplease prints an `if` over five lines or more, and leaves are
/// most of a tree's lines.
pub(crate) fn condition_status(entered: TokenStream, expr: &TokenStream) -> TokenStream {
    leaf_call(entered, "cond", expr)
}

/// An action's status through the runtime's `Entered::act`, which converts
/// it with `bt::IntoStatus` (so a value of another type is that trait's
/// error at the expression): as [`condition_status`], for every copy.
pub(crate) fn action_status(entered: TokenStream, expr: &TokenStream) -> TokenStream {
    leaf_call(entered, "act", expr)
}

/// `entered.method(expr)`, the call spanned at the expression.
fn leaf_call(entered: TokenStream, method: &str, expr: &TokenStream) -> TokenStream {
    let span = crate::lower::first_span(expr);
    let method = Ident::new(method, span);
    quote_spanned!(span=> #entered.#method(#expr))
}

/// The receiver for a leaf whose events are not reported where it is
/// evaluated: the pass's `__bt` (the runtime's private module) and the
/// registry's (`bt::dynamic`'s `generated`) both have `unobserved`.
pub(crate) fn unobserved() -> TokenStream {
    quote!(__bt::unobserved(&mut ()))
}

/// Typed action `number`'s [`action_types`] constant and bit in it.
pub(crate) fn action_bit(number: u32) -> (Ident, u32) {
    let per = crate::lower::ACTIONS_PER_FUNCTION;
    (action_types(number / per).1, number % per)
}

/// A labelled block's lifetime, so a node's code can `break` out with its status.
fn block_label(prefix: &str, id: usize) -> syn::Lifetime {
    syn::Lifetime::new(
        &format!("'__bt_{prefix}{id}"),
        proc_macro2::Span::call_site(),
    )
}

impl Emitter<'_> {
    fn node(&self, id: usize) -> &Node {
        &self.tree.nodes[id]
    }

    /// The generics of a method taking the context: the header's
    /// parameters the struct does not carry, then an observer's `O` if
    /// `observer`; and their where clause.
    pub(super) fn method_generics(&self, observer: bool) -> (TokenStream, TokenStream) {
        let g = &self.tree.generics;
        let extra = if observer {
            quote!(O: ::bt::Observer)
        } else {
            TokenStream::new()
        };
        (g.method_params(extra), g.method_where())
    }

    /// The constant that says whether node `id` can run: `false` when it
    /// never can, `true` when it always can, else its `__BT_RUNS_{id}` gate.
    fn gate(&self, id: usize) -> TokenStream {
        match self.node(id).runs {
            Runs::Never => return quote!(false),
            Runs::Always => return quote!(true),
            Runs::Typed => {}
        }
        self.used_gates.borrow_mut().insert(id);
        let gate = format_ident!("__BT_RUNS_{}", id);
        quote!(Self::#gate)
    }

    /// Whether any child of `id` can run, as a constant expression.
    fn children_gate(&self, id: usize) -> TokenStream {
        self.children_gate_inlining(id, None)
    }

    /// [`children_gate`](Self::children_gate), for the gate constant of
    /// node `id` when `read` holds the gates the code outside the constants
    /// reads: the gate of each child action not among them is written out
    /// (a test of its bit in `__BT_ACTION_TYPES_{n}`) rather than named,
    /// since a constant that only its parent's reads costs rustc a body to
    /// check and evaluate for nothing.
    fn children_gate_inlining(
        &self,
        id: usize,
        read: Option<&std::collections::BTreeSet<usize>>,
    ) -> TokenStream {
        let children = &self.node(id).children;
        // One child that always can run decides it, without reading the rest.
        if children.iter().any(|&c| self.node(c).runs == Runs::Always) {
            return quote!(true);
        }
        let mut written = Vec::new();
        let mut gates: Vec<TokenStream> = (children.iter())
            .filter(|&&c| self.node(c).runs != Runs::Never)
            .filter_map(|&c| match self.typed[c] {
                Some(n) if read.is_some_and(|r| !r.contains(&c)) => {
                    written.push(n);
                    None
                }
                _ => Some(self.gate(c)),
            })
            .collect();
        gates.splice(0..0, self.can_run(&written));
        if gates.is_empty() {
            quote!(false)
        } else {
            quote!(#(#gates)||*)
        }
    }

    fn ctx(&self) -> &Ident {
        &self.tree.binding
    }

    /// The integer type of node `id`'s cursor.
    fn int(&self, id: usize) -> TokenStream {
        if self.node(id).children.len() < usize::from(u8::MAX) {
            quote!(u8)
        } else {
            quote!(u16)
        }
    }

    /// A child index as a literal of the cursor's type.
    fn index(&self, id: usize, i: usize) -> TokenStream {
        let lit = if self.node(id).children.len() < usize::from(u8::MAX) {
            proc_macro2::Literal::u8_suffixed(i as u8)
        } else {
            proc_macro2::Literal::u16_suffixed(i as u16)
        };
        quote!(#lit)
    }

    /// Reads a slot of type `ty` in field `field` (zero when compiled out).
    fn get_slot(field: &Ident, ty: &TokenStream) -> TokenStream {
        match typed_slot(ty) {
            Some(t) => {
                let get = format_ident!("get_{}", t);
                quote!(__bt::#get(&self.#field))
            }
            None => quote!(__bt::Cell::<#ty>::get(&self.#field)),
        }
    }

    /// Writes a slot.
    fn set_slot(field: &Ident, ty: &TokenStream, value: TokenStream) -> TokenStream {
        match typed_slot(ty) {
            Some(t) => {
                let set = format_ident!("set_{}", t);
                quote!(__bt::#set(&mut self.#field, #value);)
            }
            None => quote!(__bt::Cell::<#ty>::set(&mut self.#field, #value);),
        }
    }

    /// Reads node `id`'s cursor slot.
    fn get(&self, id: usize) -> TokenStream {
        Self::get_slot(&self.field(id), &self.int(id))
    }

    /// Writes node `id`'s cursor slot.
    fn set(&self, id: usize, value: TokenStream) -> TokenStream {
        Self::set_slot(&self.field(id), &self.int(id), value)
    }

    /// Whether the root is running, read off the root's own state where it
    /// has one (a cursor that is 0 when idle), so no flag is stored for it.
    fn root_state(&self) -> Option<TokenStream> {
        if !self.has_cursor(0) || !self.root_runs() {
            return None;
        }
        let get = self.get(0);
        Some(quote!(#get != 0))
    }

    fn root_runs(&self) -> bool {
        self.node(0).runs != Runs::Never
    }

    fn yields(&self) -> TokenStream {
        let own = self.tree.own_yields();
        let subs = self.tree.subtrees().map(|s| {
            let Kind::Subtree { tree, .. } = &s.kind else {
                unreachable!()
            };
            quote!(<#tree>::__BT_YIELDS)
        });
        quote!(#own #(|| #subs)*)
    }

    /// The struct: only the state the tree needs (DESIGN section 4).
    fn state_struct(&self) -> TokenStream {
        let Tree { vis, name, .. } = self.tree;
        let docs = self.docs();
        // The gates in field types are named through the tree, not `Self`,
        // so that derives which copy the types elsewhere still find them.
        let fields = self.fields().iter().map(|f| {
            let (name, ty) = (&f.name, self_to(&self.tree.name, f.ty.clone()));
            let serde = api::Surface::serde_field_attr(&f.ty, f.kind);
            quote!(#serde #name: #ty,)
        });
        let (params, clause) = (
            self.tree.generics.own_params(),
            self.tree.generics.own_where(),
        );
        let derives = self.surface().derives();
        quote! {
            #docs
            #derives
            #vis struct #name #params #clause {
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

    /// `const fn new` needs every field's idle value to be constant: not so
    /// for tasks (built by the user's expression) or for subtrees defined
    /// elsewhere, whose `new` might not be `const`.
    fn const_new(&self) -> bool {
        self.tree.subtrees().next().is_none()
            && self.tree.tasks().next().is_none()
            && self.tree.customs().next().is_none()
    }

    /// `NODE_COUNT` where a type needs it (`recorder()`'s), which cannot
    /// name a generic struct's constant: a literal for a struct with
    /// parameters, or with subtrees too, the length its table holder has.
    fn node_count(&self) -> TokenStream {
        if let Some(holder) = self.table_holder() {
            return quote!(#holder::__BT_LEN);
        }
        if self.tree.generics.carries() {
            let n = proc_macro2::Literal::usize_unsuffixed(self.tree.nodes.len());
            return quote!(#n);
        }
        let name = &self.tree.name;
        quote!(#name::NODE_COUNT)
    }

    /// The inherent API, shared with the stub.
    fn api(&self) -> TokenStream {
        let inits = self.fields().iter().map(|f| {
            let (name, init) = (&f.name, &f.init);
            quote!(#name: #init,)
        });
        self.surface()
            .inherent(self.const_new(), quote!(#(#inits)*), self.nodes_table())
    }

    /// What code outside the tree sees of it.
    fn surface(&self) -> api::Surface<'_> {
        let Tree {
            name,
            binding,
            context,
            ..
        } = self.tree;
        api::Surface {
            name,
            binding,
            context,
            generics: &self.tree.generics,
            node_count: self.node_count(),
            fields: self
                .fields()
                .iter()
                .map(|f| (f.name.clone(), f.ty.clone(), f.kind))
                .collect(),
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
        let (record, halt) = self.root_running();
        let (idle_customs, halt_idle_customs) = self.halt_idle_customs();
        let reset = self.reset_idle();
        let allowed = allowed_lints();
        let tick = self.tick_loop();
        let g = &self.tree.generics;
        let (impl_params, own, impl_where) = (g.impl_params(), g.own_params(), g.impl_where());
        quote! {
            impl #impl_params ::bt::Tree<#ty> for #name #own #impl_where {
                const NODES: &'static [::bt::NodeInfo<'static>] = <#name #own>::NODES;

                #[inline]
                fn tick_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status {
                    ::bt::Observer::on_tick(observer);
                    #tick
                }

                fn halt_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, __bt_obs: &mut O) {
                    #idle_customs
                    #halt
                    #reset
                    #halt_idle_customs
                }

                #[inline]
                #[allow(unused_mut, unused_variables, unused_assignments, unreachable_code)]
                #allowed
                fn __pass<O: ::bt::Observer>(
                    &mut self,
                    #ctx: &mut #ty,
                    __bt_obs: &mut O,
                    __bt_wake: &mut bool,
                ) -> ::bt::Status {
                    let __bt_s = #root;
                    #record
                    __bt_s
                }
            }
        }
    }

    /// How the tree knows its root is running, for `halt`: from the root's
    /// own cursor where it has one, else from a flag the pass records.
    /// Returns what the pass records and what `halt` does.
    fn root_running(&self) -> (TokenStream, TokenStream) {
        let (ctx, halt_root) = (self.ctx(), halt::halt_method(0));
        match (self.root_runs(), self.root_state()) {
            (true, Some(running)) => (
                TokenStream::new(),
                quote! {
                    if #running {
                        self.#halt_root(#ctx, __bt_obs);
                    }
                },
            ),
            (true, None) => {
                let running = state::root_running();
                let flag = quote!(bool);
                let running_now = quote!(::core::matches!(__bt_s, ::bt::Status::Running));
                let record = Self::set_slot(&running, &flag, running_now);
                let was = Self::get_slot(&running, &flag);
                let clear = Self::set_slot(&running, &flag, quote!(false));
                let halt = quote! {
                    if #was {
                        self.#halt_root(#ctx, __bt_obs);
                        #clear
                    }
                };
                (record, halt)
            }
            (false, _) => (
                TokenStream::new(),
                quote!(let _ = (&mut *#ctx, &mut *__bt_obs);),
            ),
        }
    }

    /// TICK-2: passes again while a yielding node asks to be woken; a tree
    /// with nothing that yields passes once.
    fn tick_loop(&self) -> TokenStream {
        let ctx = self.ctx();
        if self.tree.own_yields() || self.tree.subtrees().next().is_some() {
            quote! {
                loop {
                    let mut __bt_wake = false;
                    let __bt_s = ::bt::Tree::__pass(self, #ctx, observer, &mut __bt_wake);
                    if !(Self::__BT_YIELDS && __bt_wake && ::core::matches!(__bt_s, ::bt::Status::Running)) {
                        break __bt_s;
                    }
                }
            }
        } else {
            quote!(::bt::Tree::__pass(self, #ctx, observer, &mut false))
        }
    }

    /// Each node's `__BT_RUNS_{id}` gate (whether it can run), after the
    /// functions whose return types decide the actions' gates.
    fn run_gates(&self) -> Vec<TokenStream> {
        let mut items = self.action_type_functions();
        // The gates the code outside these constants reads.
        let read = self.used_gates.borrow().clone();
        // In pre-order: a parent's constant names the gates of its children
        // that have constants (marking them used before they are reached)
        // and writes out the others.
        for node in &self.tree.nodes {
            let gate = format_ident!("__BT_RUNS_{}", node.id);
            let used = self.used_gates.borrow().contains(&node.id);
            match (&node.kind, node.runs, self.typed[node.id]) {
                (_, Runs::Never, _) => {}
                (_, _, _) if !used => {}
                // A typed action's gate is its bit.
                (_, _, Some(n)) => {
                    let can_run = self.can_run(&[n]);
                    items.push(quote!(const #gate: bool = #(#can_run)||*;));
                }
                (Kind::Subtree { tree, .. }, _, _) => {
                    items.push(quote!(const #gate: bool = <#tree>::__BT_CAN_RUN;));
                }
                // A node that always can run is `true` wherever it is asked.
                (_, Runs::Always, _) => {}
                (_, _, None) => {
                    let any = self.children_gate_inlining(node.id, Some(&read));
                    items.push(quote!(const #gate: bool = #any;));
                }
            }
        }
        items
    }

    /// Whether any of the typed actions `numbers` can run, read off their
    /// types' constants: one test a run of consecutive actions (a subtree's
    /// are consecutive).
    fn can_run(&self, numbers: &[u32]) -> Vec<TokenStream> {
        let mut runs: Vec<(Ident, u32, u32)> = Vec::new();
        let mut numbers = numbers.to_vec();
        numbers.sort_unstable();
        for n in numbers {
            let (types, bit) = action_bit(n);
            match runs.last_mut() {
                Some((t, _, end)) if *t == types && *end == bit => *end = bit + 1,
                _ => runs.push((types, bit, bit + 1)),
            }
        }
        (runs.into_iter())
            .map(|(types, from, to)| {
                let (from, to) = (Literal::u32_unsuffixed(from), Literal::u32_unsuffixed(to));
                quote!(__bt::runs(Self::#types, #from, #to))
            })
            .collect()
    }

    /// The functions that return the typed actions' types (each action's
    /// expression once more, never run), a function per
    /// [`ACTIONS_PER_FUNCTION`](crate::lower::ACTIONS_PER_FUNCTION), and
    /// the constants that read them.
    fn action_type_functions(&self) -> Vec<TokenStream> {
        let Tree {
            binding: ctx,
            context: ty,
            name,
            ..
        } = self.tree;
        let typed: Vec<&TokenStream> = (self.tree.nodes.iter())
            .filter(|n| self.typed[n.id].is_some())
            .filter_map(|n| match &n.kind {
                Kind::Action { expr, .. } => Some(expr),
                _ => None,
            })
            .collect();
        let (params, clause) = self.method_generics(false);
        let per = crate::lower::ACTIONS_PER_FUNCTION as usize;
        (typed.chunks(per).zip(0..))
            .map(|(actions, n)| {
                // A statement each, so that an expression's temporaries (a
                // borrow of the context in a `Drain`, say) end with it.
                let names: Vec<Ident> = (0..actions.len())
                    .map(|i| format_ident!("__bt_t{}", i))
                    .collect();
                let values = actions.iter().zip(&names).map(|(expr, name)| {
                    let span = crate::lower::first_span(expr);
                    let typed = quote_spanned!(span=> (&__bt::value(#expr)).typed());
                    quote!(let #name = #typed;)
                });
                // Tuples of 6 names (a line each when printed), nested in
                // tuples of at most 12, which `__bt::Actions` is implemented for.
                let mut groups: Vec<TokenStream> =
                    names.chunks(6).map(|group| quote!((#(#group,)*))).collect();
                while groups.len() > 12 {
                    groups = groups
                        .chunks(12)
                        .map(|group| quote!((#(#group,)*)))
                        .collect();
                }
                let (f, types) = action_types(n);
                // The borrow decides which `typed` method lookup picks.
                // `#[inline]`: never called, so that it is never compiled to
                // machine code either (only type-checked).
                quote! {
                    #[inline]
                    #[allow(clippy::needless_borrow)]
                    fn #f #params (#ctx: &mut #ty) -> impl __bt::Actions #clause {
                        // Only a value that is no `IntoStatus` needs the fallback.
                        #[allow(unused_imports)]
                        use __bt::{ByFallback as _, ByType as _};
                        #(#values)*
                        (#(#groups,)*)
                    }
                    const #types: __bt::ActionTypes = __bt::action_types(&#name::#f);
                }
            })
            .collect()
    }

    /// Whether the tree can run and whether it yields, read by parent
    /// trees, which cannot name this tree's context.
    fn flags(&self) -> TokenStream {
        let (can_run, yields) = (self.gate(0), self.yields());
        quote! {
            #[doc(hidden)]
            pub const __BT_CAN_RUN: bool = #can_run;
            #[doc(hidden)]
            pub const __BT_YIELDS: bool = #yields;
        }
    }

    /// The actions' types (so that their return types give `CAN_RUN` at
    /// compile time), the run gates, subtree bases and the methods.
    fn hidden(&self, tree_impl: TokenStream) -> TokenStream {
        let name = &self.tree.name;
        // First: the children's code they hold registers methods and gates.
        let kids = self.kids_impls();
        let bases = self.subtree_bases();
        let halts = self.halt_methods();
        let switches: Vec<_> = (self.tree.nodes.iter())
            .filter(|n| matches!(n.kind, Kind::Switch { .. }) && self.arms_can_run(n.id))
            .map(|n| self.halt_others_method(n.id))
            .collect();
        let (meta, holder) = self.nodes_tables();
        let subtrees: Vec<_> = (self.tree.subtrees())
            .map(|s| self.subtree_method(s.id))
            .collect();
        let flags = self.flags();
        // Last, once every reader of a gate has been written: a gate that
        // only its parent's constant reads is written into it (`run_gates`),
        // so nothing may ask for one afterwards.
        let items = self.run_gates();
        let allowed = allowed_lints();
        let (own, own_where) = (
            self.tree.generics.own_params(),
            self.tree.generics.own_where(),
        );
        let ticks = self.methods.borrow();
        let ticks = ticks.values();
        // In an anonymous const, so that the prelude's short names are in
        // scope for every method without reaching the user's module.
        let prelude = prelude();
        quote! {
            const _: () = {
                #prelude

                #tree_impl

                #kids

                #holder

                #[doc(hidden)]
                #[allow(dead_code, unused_variables, unused_mut, unused_assignments, unreachable_code, non_upper_case_globals)]
                #allowed
                impl #own #name #own #own_where {
                    #(#items)*
                    #flags
                    #(#subtrees)*
                    #bases
                    #meta
                    #halts
                    #(#switches)*
                    #(#ticks)*
                }
            };
        }
    }
}

/// The short names every method of a tree uses (the statuses, the node
/// kinds, the runtime's helpers), imported in the anonymous const that
/// holds them so that they do not reach the user's module.
fn prelude() -> TokenStream {
    let module = crate::crate_path::private_module();
    quote! {
        #[allow(unused_imports)]
        use ::bt::{NodeKind as __BtKind, #module as __bt};
        #[allow(unused_imports)]
        use ::core::option::Option::Some as __BtSome;
        #[allow(unused_imports)]
        use ::bt::Status::{
            Failure as __BtFailure, Running as __BtRunning, Skipped as __BtSkipped, Success as __BtSuccess,
        };
    }
}

/// `tokens` with every `Self` replaced by `name`.
fn self_to(name: &proc_macro2::Ident, tokens: TokenStream) -> TokenStream {
    use proc_macro2::{Group, TokenTree};
    tokens
        .into_iter()
        .map(|t| match t {
            TokenTree::Ident(i) if i == "Self" => TokenTree::Ident(name.clone()),
            TokenTree::Group(g) => {
                let mut inner = Group::new(g.delimiter(), self_to(name, g.stream()));
                inner.set_span(g.span());
                TokenTree::Group(inner)
            }
            other => other,
        })
        .collect()
}
