//! Errors at the user's own tokens, and the stub a tree with errors still
//! gets, so one mistake gives one error rather than a cascade at every use.

use crate::lower::header_ident;
use crate::source_map::Source;
use proc_macro2::{Delimiter, TokenStream, TokenTree};
use quote::quote;

/// A grammar error as a `syn::Error` spanning the tokens it is about.
pub fn error(map: &dyn Source, e: &bt_grammar::Error) -> syn::Error {
    let message = match &e.help {
        Some(help) => format!("{}; {help}", e.message),
        None => e.message.clone(),
    };
    map.error(e.span, &message)
}

/// What a stub needs: the tree's header, as the user's tokens.
pub struct Header {
    pub vis: TokenStream,
    pub name: proc_macro2::Ident,
    pub binding: proc_macro2::Ident,
    pub context: TokenStream,
    /// The header's parameters, all of them the methods' (a stub has no
    /// state to carry them).
    pub generics: crate::generics::Split,
}

impl Header {
    /// The header of a tree the grammar could read.
    pub fn of(map: &dyn Source, tree: &bt_grammar::Tree) -> Option<Header> {
        let generics = crate::lower::header_generics(tree, map).ok()?;
        Header {
            vis: tree.vis.map(|v| map.tokens(v)).unwrap_or_default(),
            name: header_ident(map, tree.name.span).ok()?,
            binding: header_ident(map, tree.binding.span).ok()?,
            context: map.tokens(tree.context),
            generics: crate::generics::Split::new(&generics, &[])
                .retain_used(&map.tokens(tree.context)),
        }
        .checked()
    }

    /// The header, if a stub made of it is valid Rust: a mistake in the
    /// header itself gets no stub rather than a second error.
    fn checked(self) -> Option<Header> {
        let vis_ok =
            self.vis.is_empty() || syn::parse2::<syn::Visibility>(self.vis.clone()).is_ok();
        let ty_ok = syn::parse2::<syn::Type>(self.context.clone()).is_ok();
        // syn refuses keywords as identifiers, as rustc would.
        let names_ok = [&self.name, &self.binding]
            .iter()
            .all(|i| syn::parse_str::<syn::Ident>(&i.to_string()).is_ok());
        (vis_ok && ty_ok && names_ok).then_some(self)
    }

    /// Headers found by scanning the tokens when the grammar could not read
    /// the input at all: `VIS? tree NAME<..>?(BINDING: TYPE) where ..?` at
    /// the top level.
    pub fn scan(input: &TokenStream) -> Vec<Header> {
        let tokens: Vec<TokenTree> = input.clone().into_iter().collect();
        let mut out = Vec::new();
        for (i, t) in tokens.iter().enumerate() {
            let TokenTree::Ident(kw) = t else { continue };
            if kw != "tree" {
                continue;
            }
            let Some(TokenTree::Ident(name)) = tokens.get(i + 1) else {
                continue;
            };
            let (generics, at) = scan_generics(&tokens, i + 2);
            let Some(TokenTree::Group(params)) = tokens.get(at) else {
                continue;
            };
            if params.delimiter() != Delimiter::Parenthesis {
                continue;
            }
            let inner: Vec<TokenTree> = params.stream().into_iter().collect();
            let (Some(TokenTree::Ident(binding)), Some(TokenTree::Punct(colon))) =
                (inner.first(), inner.get(1))
            else {
                continue;
            };
            if colon.as_char() != ':' || inner.len() < 3 {
                continue;
            }
            let vis = match (
                i.checked_sub(2).and_then(|j| tokens.get(j)),
                i.checked_sub(1).and_then(|j| tokens.get(j)),
            ) {
                (Some(TokenTree::Ident(p)), Some(g @ TokenTree::Group(_))) if p == "pub" => {
                    quote!(#p #g)
                }
                (_, Some(TokenTree::Ident(p))) if p == "pub" => quote!(#p),
                _ => TokenStream::new(),
            };
            out.extend(
                Header {
                    vis,
                    name: name.clone(),
                    binding: binding.clone(),
                    context: inner[2..].iter().cloned().collect(),
                    generics: crate::generics::Split::new(
                        &with_where(generics, &tokens[at + 1..]),
                        &[],
                    )
                    .retain_used(&inner[2..].iter().cloned().collect()),
                }
                .checked(),
            );
        }
        out
    }
}

/// The `<..>` after a tree's name at `start`, if any, and where the token
/// after it is; generics that are not valid Rust count as none.
fn scan_generics(tokens: &[TokenTree], start: usize) -> (syn::Generics, usize) {
    let opens =
        |t: Option<&TokenTree>, c: char| matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == c);
    if !opens(tokens.get(start), '<') {
        return (syn::Generics::default(), start);
    }
    let mut depth = 0usize;
    for (k, t) in tokens.iter().enumerate().skip(start) {
        let TokenTree::Punct(p) = t else { continue };
        // The `>` of `->` closes nothing.
        let arrow = k > 0 && opens(tokens.get(k - 1), '-');
        match p.as_char() {
            '<' => depth += 1,
            '>' if !arrow => {
                depth -= 1;
                if depth == 0 {
                    let text: TokenStream = tokens[start..=k].iter().cloned().collect();
                    return (syn::parse2(text).unwrap_or_default(), k + 1);
                }
            }
            _ => {}
        }
    }
    (syn::Generics::default(), start)
}

/// `generics` with the `where ..` that `rest` starts with, up to the body.
fn with_where(mut generics: syn::Generics, rest: &[TokenTree]) -> syn::Generics {
    if matches!(rest.first(), Some(TokenTree::Ident(w)) if w == "where") {
        let clause: TokenStream = rest
            .iter()
            .take_while(|t| !matches!(t, TokenTree::Group(g) if g.delimiter() == Delimiter::Brace))
            .cloned()
            .collect();
        generics.where_clause = syn::parse2(clause).ok();
    }
    generics
}

/// The tree's struct and the whole API a compiled tree has (the same
/// inherent items, and a `bt::Tree` impl whose methods do nothing), for a tree whose body had errors: code that uses the tree then
/// still type-checks.
pub fn stub(header: &Header) -> TokenStream {
    let Header {
        vis,
        name,
        binding: ctx,
        context: ty,
        generics,
    } = header;
    let surface = crate::emit::Surface {
        name,
        binding: ctx,
        context: ty,
        generics,
        node_count: quote!(#name::NODE_COUNT),
        fields: Vec::new(),
    };
    let (params, clause) = (generics.impl_params(), generics.impl_where());
    let api = surface.inherent(true, TokenStream::new(), quote!(&[]));
    let derives = surface.derives();
    quote! {
        #derives
        #vis struct #name {}

        #api

        #[doc(hidden)]
        impl #name {
            pub const __BT_CAN_RUN: bool = false;
            pub const __BT_YIELDS: bool = false;
        }

        #[allow(unused_variables)]
        impl #params ::bt::Tree<#ty> for #name #clause {
            const NODES: &'static [::bt::NodeInfo<'static>] = &[];
            fn tick_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) -> ::bt::Status {
                ::bt::Status::Failure
            }
            fn halt_with<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O) {}
            fn __pass<O: ::bt::Observer>(&mut self, #ctx: &mut #ty, observer: &mut O, wake: &mut bool) -> ::bt::Status {
                ::bt::Status::Failure
            }
        }
    }
}
