//! A tree header's generics, split by where each parameter lives.
//!
//! The tree's struct carries only the parameters its fields' types mention
//! (a task or subtree of a generic type); every other parameter, the
//! context's lifetimes above all, belongs to the methods that take the
//! context, and to the `bt::Tree` impl, which names them all. So a tree
//! over `World<'w>` is a plain struct that borrows nothing, and implements
//! `bt::Tree<World<'w>>` for every `'w`.

use proc_macro2::{TokenStream, TokenTree};
use quote::{ToTokens, quote};
use std::collections::BTreeSet;
use syn::{GenericParam, Generics, WherePredicate};

/// The header's generics, split into the struct's and the methods'.
#[derive(Clone, Default)]
pub struct Split {
    /// The struct's parameters, without bounds (their bounds are in `own_where`).
    own: Vec<GenericParam>,
    own_where: Vec<WherePredicate>,
    /// The methods' parameters, lifetimes first, without bounds.
    method: Vec<GenericParam>,
    method_where: Vec<WherePredicate>,
    /// Whether any parameter is a type or a constant: a node's state cannot
    /// then depend on its actions' types (stable Rust allows no generic
    /// expression in a type), so every action is taken to be able to run.
    pub has_types: bool,
}

/// A parameter without its bounds and default, and its bounds as a
/// predicate.
fn bare(param: &GenericParam) -> (GenericParam, Option<WherePredicate>) {
    let mut bare = param.clone();
    let bounds = match &mut bare {
        GenericParam::Lifetime(l) => {
            let (lt, bounds) = (&l.lifetime, &l.bounds);
            let pred = (!bounds.is_empty()).then(|| syn::parse_quote!(#lt: #bounds));
            l.bounds.clear();
            l.colon_token = None;
            pred
        }
        GenericParam::Type(t) => {
            let (id, bounds) = (&t.ident, &t.bounds);
            let pred = (!bounds.is_empty()).then(|| syn::parse_quote!(#id: #bounds));
            t.bounds.clear();
            t.colon_token = None;
            t.eq_token = None;
            t.default = None;
            pred
        }
        GenericParam::Const(c) => {
            c.eq_token = None;
            c.default = None;
            None
        }
    };
    (bare, bounds)
}

/// The predicates that name only the struct's own parameters, and the
/// methods' others. One bound each, so that `B: Brain + 'w` gives the
/// struct `B: Brain` even where `'w` is the methods'.
fn split_predicates(
    preds: Vec<WherePredicate>,
    own: &[GenericParam],
    generics: &Generics,
) -> (Vec<WherePredicate>, Vec<WherePredicate>) {
    let preds: Vec<WherePredicate> = preds.into_iter().flat_map(one_bound_each).collect();
    let own_names: BTreeSet<String> = own.iter().map(param_name).collect();
    let all_names: BTreeSet<String> = generics.params.iter().map(param_name).collect();
    let (mut own_where, mut method_where) = (Vec::new(), Vec::new());
    for p in preds {
        let mut used = BTreeSet::new();
        idents(&p.to_token_stream(), &mut used);
        let only_own = used
            .iter()
            .filter(|n| all_names.contains(*n))
            .all(|n| own_names.contains(n));
        if only_own && !own.is_empty() {
            own_where.push(p);
        } else {
            method_where.push(p);
        }
    }
    (own_where, method_where)
}

impl Split {
    /// Splits `generics` (with its where clause); `state` are the tokens of
    /// every field type the tree's struct will have.
    pub fn new(generics: &Generics, state: &[&TokenStream]) -> Split {
        let mut mentioned = BTreeSet::new();
        for ty in state {
            idents(ty, &mut mentioned);
        }
        let mut preds: Vec<WherePredicate> = Vec::new();
        let (mut own, mut method) = (Vec::new(), Vec::new());
        let mut has_types = false;
        for param in &generics.params {
            let (bare, bounds) = bare(param);
            preds.extend(bounds);
            has_types |= !matches!(bare, GenericParam::Lifetime(_));
            if mentioned.contains(&param_name(&bare)) {
                own.push(bare);
            } else {
                method.push(bare);
            }
        }
        if let Some(w) = &generics.where_clause {
            preds.extend(w.predicates.iter().cloned());
        }
        let (own_where, method_where) = split_predicates(preds, &own, generics);
        method.sort_by_key(|p| !matches!(p, GenericParam::Lifetime(_)));
        Split {
            own,
            own_where,
            method,
            method_where,
            has_types,
        }
    }

    /// Drops the methods' parameters that `context` does not mention, with
    /// their predicates: a stub keeps only what type-checks, as the tree's
    /// own error about such a parameter is the one to show.
    pub fn retain_used(mut self, context: &TokenStream) -> Split {
        let mut used = BTreeSet::new();
        idents(context, &mut used);
        let dropped: BTreeSet<String> = self
            .method_names()
            .map(|(n, _)| n)
            .filter(|n| !used.contains(n))
            .collect();
        self.method.retain(|p| !dropped.contains(&param_name(p)));
        self.method_where.retain(|p| {
            let mut names = BTreeSet::new();
            idents(&p.to_token_stream(), &mut names);
            names.is_disjoint(&dropped)
        });
        self
    }

    /// Whether the struct carries parameters.
    pub fn carries(&self) -> bool {
        !self.own.is_empty()
    }

    /// The names of the parameters that belong to the methods.
    pub fn method_names(&self) -> impl Iterator<Item = (String, &GenericParam)> {
        self.method.iter().map(|p| (param_name(p), p))
    }

    /// `<B, ..>` after the struct's name, in its definition and its impls.
    pub fn own_params(&self) -> TokenStream {
        let own = &self.own;
        if own.is_empty() {
            return TokenStream::new();
        }
        quote!(<#(#own),*>)
    }

    /// The struct's predicates, for an impl that adds its own.
    pub fn own_predicates(&self) -> &[WherePredicate] {
        &self.own_where
    }

    /// `where ..` for the struct and its impls.
    pub fn own_where(&self) -> TokenStream {
        let preds = &self.own_where;
        if preds.is_empty() {
            return TokenStream::new();
        }
        quote!(where #(#preds),*)
    }

    /// `<'w, .., extra>` for a method taking the context, `extra` being its
    /// own parameters (an observer's).
    pub fn method_params(&self, extra: TokenStream) -> TokenStream {
        let method = &self.method;
        match (method.is_empty(), extra.is_empty()) {
            (true, true) => TokenStream::new(),
            (true, false) => quote!(<#extra>),
            (false, true) => quote!(<#(#method),*>),
            (false, false) => quote!(<#(#method,)* #extra>),
        }
    }

    /// `where ..` for a method taking the context.
    pub fn method_where(&self) -> TokenStream {
        let preds = &self.method_where;
        if preds.is_empty() {
            return TokenStream::new();
        }
        quote!(where #(#preds),*)
    }

    /// `<..>` of the `bt::Tree` impl: every parameter, lifetimes first.
    pub fn impl_params(&self) -> TokenStream {
        let mut all: Vec<&GenericParam> = self.own.iter().chain(&self.method).collect();
        all.sort_by_key(|p| !matches!(p, GenericParam::Lifetime(_)));
        if all.is_empty() {
            return TokenStream::new();
        }
        quote!(<#(#all),*>)
    }

    /// `where ..` of the `bt::Tree` impl: every predicate.
    pub fn impl_where(&self) -> TokenStream {
        let preds: Vec<&WherePredicate> = self.own_where.iter().chain(&self.method_where).collect();
        if preds.is_empty() {
            return TokenStream::new();
        }
        quote!(where #(#preds),*)
    }
}

fn one_bound_each(p: WherePredicate) -> Vec<WherePredicate> {
    match p {
        WherePredicate::Type(t) if t.bounds.len() > 1 => t
            .bounds
            .iter()
            .map(|b| {
                let mut one = t.clone();
                one.bounds = std::iter::once(b.clone()).collect();
                WherePredicate::Type(one)
            })
            .collect(),
        p => vec![p],
    }
}

fn param_name(p: &GenericParam) -> String {
    match p {
        GenericParam::Lifetime(l) => l.lifetime.to_string(),
        GenericParam::Type(t) => t.ident.to_string(),
        GenericParam::Const(c) => c.ident.to_string(),
    }
}

/// Every identifier and lifetime (as `'name`) in `tokens`.
pub fn idents(tokens: &TokenStream, out: &mut BTreeSet<String>) {
    let mut tick = false;
    for t in tokens.clone() {
        match t {
            TokenTree::Ident(i) => {
                out.insert(if tick { format!("'{i}") } else { i.to_string() });
                tick = false;
            }
            TokenTree::Punct(p) => tick = p.as_char() == '\'',
            TokenTree::Group(g) => {
                idents(&g.stream(), out);
                tick = false;
            }
            TokenTree::Literal(_) => tick = false,
        }
    }
}
