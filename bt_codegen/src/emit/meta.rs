//! Static `NODES` metadata (DESIGN section 4): the tree's own nodes, then
//! each subtree's, renumbered at compile time by const evaluation.

use super::Emitter;
use crate::lower::Kind;
use bt_nodes::NodeKind;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

impl Emitter<'_> {
    /// The tree's own nodes: one line each, numbered at compile time.
    fn own_table(&self) -> TokenStream {
        let tree_name = self.tree.name.to_string();
        let infos = self.tree.nodes.iter().map(|n| {
            let catalogued = kind_of(&n.kind);
            let kind = format_ident!("{}", catalogued.name());
            let parent = Literal::usize_unsuffixed(n.parent.unwrap_or(0));
            let (label, line) = (&n.label, Literal::u32_unsuffixed(n.line));
            // Most control nodes are labelled with their keyword, which the
            // runtime reads from the catalogue instead of its copy here.
            let mut info = if !n.labelled && *label == catalogued.keyword() {
                quote!(__bt::keyword_node(__BtKind::#kind, #parent, #line))
            } else {
                quote!(__bt::node(__BtKind::#kind, #label, #parent, #line))
            };
            if n.labelled {
                info = quote!(__bt::labelled(#info));
            }
            if let Some(pattern) = &n.arm {
                info = quote!(__bt::arm(#info, #pattern));
            }
            if let Some(name) = type_name(&n.kind) {
                info = quote!(__bt::typed(#info, #name));
            }
            info
        });
        let own = Literal::usize_unsuffixed(self.tree.nodes.len());
        quote! {
            const __BT_OWN: [::bt::NodeInfo<'static>; #own] = __bt::numbered(#tree_name, [#(#infos),*]);
        }
    }

    /// The `NODES` table: the tree's own nodes, or with subtrees the
    /// spliced table.
    pub(super) fn nodes_table(&self) -> TokenStream {
        let name = &self.tree.name;
        match (self.tree.subtrees().next(), self.table_holder()) {
            (None, _) => quote!(&Self::__BT_OWN),
            (Some(_), Some(holder)) => quote!(&#holder::__BT_SPLICED),
            (Some(_), None) => quote!(&#name::__BT_SPLICED),
        }
    }

    /// For a struct with parameters and subtrees, the hidden unit struct
    /// that holds the node tables: their lengths are types, which cannot
    /// name a generic struct's constants on stable Rust, and the tables do
    /// not depend on the parameters.
    pub(super) fn table_holder(&self) -> Option<proc_macro2::Ident> {
        let subtrees = self.tree.subtrees().next().is_some();
        (subtrees && self.tree.generics.carries())
            .then(|| format_ident!("__BtNodesOf{}", self.tree.name))
    }

    /// The holder's definition, beside the tree's struct.
    pub(super) fn table_holder_struct(&self) -> TokenStream {
        let Some(holder) = self.table_holder() else {
            return TokenStream::new();
        };
        let vis = &self.tree.vis;
        quote! {
            #[doc(hidden)]
            #[allow(non_camel_case_types)]
            #vis struct #holder;
        }
    }

    /// The tables in the tree's hidden impl, or for a holder, `(impl of the
    /// holder)` to be placed beside it.
    pub(super) fn nodes_tables(&self) -> (TokenStream, TokenStream) {
        match self.table_holder() {
            None => (self.tables_of(&self.tree.name), TokenStream::new()),
            Some(holder) => {
                let tables = self.tables_of(&holder);
                (
                    TokenStream::new(),
                    quote!(#[allow(non_upper_case_globals)] impl #holder { #tables }),
                )
            }
        }
    }

    /// With subtrees, the table is assembled from the trees' own tables,
    /// named through `name`, the type whose impl holds them.
    fn tables_of(&self, name: &proc_macro2::Ident) -> TokenStream {
        let table = self.own_table();
        if self.tree.subtrees().next().is_none() {
            return table;
        }
        let own = Literal::usize_unsuffixed(self.tree.nodes.len());
        let lens = self.tree.subtrees().map(|s| {
            let Kind::Subtree { tree, .. } = &s.kind else {
                unreachable!()
            };
            quote!(<#tree>::NODES.len())
        });
        let splices = self.tree.subtrees().map(|s| {
            let Kind::Subtree { tree, .. } = &s.kind else {
                unreachable!()
            };
            let at = Literal::usize_unsuffixed(s.id);
            quote!(.splice(<#tree>::NODES, #at))
        });
        quote! {
            #table
            const __BT_LEN: usize = #own #(+ #lens)*;
            const __BT_SPLICED: [::bt::NodeInfo<'static>; #name::__BT_LEN] =
                __bt::Nodes::<{ #name::__BT_LEN }>::new().own(&#name::__BT_OWN) #(#splices)* .finish();
        }
    }

    /// `__BT_BASE_{id}`: where each subtree's nodes start in `NODES`.
    pub(super) fn subtree_bases(&self) -> TokenStream {
        let own = Literal::usize_unsuffixed(self.tree.nodes.len());
        let mut before: Vec<TokenStream> = Vec::new();
        let mut out = TokenStream::new();
        for s in self.tree.subtrees() {
            let Kind::Subtree { tree, .. } = &s.kind else {
                continue;
            };
            let base = format_ident!("__BT_BASE_{}", s.id);
            out.extend(quote!(const #base: usize = #own #(+ #before)*;));
            before.push(quote!(<#tree>::NODES.len()));
        }
        out
    }
}

/// The catalogue's kind of a node.
pub fn kind_of(kind: &Kind) -> NodeKind {
    match kind {
        Kind::Control(c) => c.kind(),
        Kind::Decorator(d) => d.kind(),
        Kind::Builtin(b) => b.kind(),
        Kind::Switch { .. } => NodeKind::Switch,
        Kind::Condition(_) => NodeKind::Condition,
        Kind::Action { .. } => NodeKind::Action,
        Kind::Task { .. } => NodeKind::Task,
        Kind::Custom {
            decorator: false, ..
        } => NodeKind::CustomControl,
        Kind::Custom {
            decorator: true, ..
        } => NodeKind::CustomDecorator,
        Kind::Subtree { .. } => NodeKind::Subtree,
    }
}

/// A custom node's type name, as `NODES` shows it: the last segment of its
/// path without generic arguments (`RecoveryNode`).
pub fn type_name(kind: &Kind) -> Option<String> {
    let Kind::Custom { ty, .. } = kind else {
        return None;
    };
    let path: syn::Path = syn::parse2(ty.clone()).ok()?;
    path.segments.last().map(|s| s.ident.to_string())
}
