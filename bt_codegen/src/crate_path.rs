//! Where generated code finds the facade crate. Generated code names it
//! `::bt`; a user who renamed the dependency (`trees = { package = .. }`)
//! or re-exports it gets every leading `::bt` of the output replaced by
//! the path they gave or that their manifest says.

use proc_macro2::{Delimiter, Group, Literal, Spacing, TokenStream, TokenTree};

/// The name of the runtime's module for generated code. It carries the
/// release's version, as serde's `__private` does, so that code one version
/// of the macro generated never calls another version's helpers. The
/// generator writes it only through [`PRIVATE`] and [`private_module`].
const PRIVATE_MODULE: &str = "__private_0_1_0";

/// The path `::bt::__private_X_Y_Z`, written in `quote!` as `#PRIVATE`.
pub(crate) struct Private;

/// See [`Private`].
pub(crate) const PRIVATE: Private = Private;

impl quote::ToTokens for Private {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        let module = private_module();
        tokens.extend(quote::quote!(::bt::#module));
    }
}

/// The runtime's module for generated code by its name alone, for a
/// `use ::bt::{.., NAME as __bt}`.
pub(crate) fn private_module() -> proc_macro2::Ident {
    proc_macro2::Ident::new(PRIVATE_MODULE, proc_macro2::Span::call_site())
}

/// `#![crate = PATH]` at the start of a `bt!` block: the path, and the
/// rest of the block. Without one, `None` and the block as it was.
pub fn take_option(input: TokenStream) -> Result<(Option<TokenStream>, TokenStream), syn::Error> {
    let tokens: Vec<TokenTree> = input.clone().into_iter().collect();
    let attr = match tokens.as_slice() {
        [
            TokenTree::Punct(hash),
            TokenTree::Punct(bang),
            TokenTree::Group(g),
            ..,
        ] if hash.as_char() == '#'
            && bang.as_char() == '!'
            && g.delimiter() == Delimiter::Bracket =>
        {
            g.clone()
        }
        _ => return Ok((None, input)),
    };
    let path = crate_arg(attr.stream(), attr.span())?;
    Ok((Some(path), tokens[3..].iter().cloned().collect()))
}

/// The `PATH` of `crate = PATH`, a Rust path.
pub fn crate_arg(tokens: TokenStream, span: proc_macro2::Span) -> Result<TokenStream, syn::Error> {
    let mut it = tokens.into_iter();
    let expected = "expected `crate = PATH`, the path of the `bt` crate, as in `crate = ::my_bt`";
    match (it.next(), it.next()) {
        (Some(TokenTree::Ident(k)), Some(TokenTree::Punct(eq)))
            if k == "crate" && eq.as_char() == '=' => {}
        _ => return Err(syn::Error::new(span, expected)),
    }
    let path: TokenStream = it.collect();
    syn::parse2::<syn::Path>(path.clone()).map_err(|e| syn::Error::new(e.span(), expected))?;
    Ok(path)
}

/// `tokens` with every path that starts `::bt::` starting `path::` instead,
/// and the string literals generated code names the crate in (serde's
/// bounds) likewise.
pub fn rewrite(tokens: TokenStream, path: &TokenStream) -> TokenStream {
    let mut out = Vec::new();
    let input: Vec<TokenTree> = tokens.into_iter().collect();
    let mut i = 0;
    while i < input.len() {
        // `::bt::`, where the `::` starts the path (no segment before it).
        let starts_path = match out.last() {
            // `a::bt::` continues a path; `as ::bt::` starts one.
            Some(TokenTree::Ident(prev)) => KEYWORDS.contains(&prev.to_string().as_str()),
            Some(TokenTree::Punct(p)) => p.spacing() == Spacing::Alone,
            _ => true,
        };
        if starts_path && is_leading_bt(&input[i..]) {
            let span = input[i + 2].span();
            out.extend(path.clone().into_iter().map(|mut t| {
                t.set_span(span);
                t
            }));
            i += 3;
            continue;
        }
        out.push(match &input[i] {
            TokenTree::Group(g) => {
                let mut inner = Group::new(g.delimiter(), rewrite(g.stream(), path));
                inner.set_span(g.span());
                TokenTree::Group(inner)
            }
            TokenTree::Literal(l) => TokenTree::Literal(rewrite_literal(l, path)),
            other => other.clone(),
        });
        i += 1;
    }
    out.into_iter().collect()
}

/// The keywords a path can follow.
const KEYWORDS: &[&str] = &[
    "as", "box", "break", "const", "dyn", "else", "for", "if", "impl", "in", "let", "match",
    "move", "mut", "pub", "ref", "return", "static", "type", "unsafe", "use", "where", "while",
    "yield",
];

/// `:: bt ::` at the start of `tokens`.
fn is_leading_bt(tokens: &[TokenTree]) -> bool {
    matches!(
        tokens,
        [TokenTree::Punct(a), TokenTree::Punct(b), TokenTree::Ident(bt), TokenTree::Punct(c), ..]
            if a.as_char() == ':' && a.spacing() == Spacing::Joint
                && b.as_char() == ':'
                && bt == "bt"
                && c.as_char() == ':'
    )
}

/// A string literal of generated code that names the crate's private
/// module (a serde bound), with the crate's path replaced.
fn rewrite_literal(l: &Literal, path: &TokenStream) -> Literal {
    let text = l.to_string();
    if !text.starts_with('"') || !text.contains(":: bt :: __private") {
        return l.clone();
    }
    let Ok(value) = syn::parse_str::<syn::LitStr>(&text) else {
        return l.clone();
    };
    let replaced = value
        .value()
        .replace(":: bt :: __private", &format!("{path} :: __private"));
    let mut lit = Literal::string(&replaced);
    lit.set_span(l.span());
    lit
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn leading_bt_paths_are_replaced_and_others_kept() {
        let path = quote!(::trees::inner);
        let out = rewrite(
            quote! {
                impl ::bt::Tree<C> for X { fn f() -> ::bt::Status { a::bt::b(); <T as ::bt::Task<C>>::x() } }
            },
            &path,
        );
        assert_eq!(
            out.to_string(),
            quote! {
                impl ::trees::inner::Tree<C> for X { fn f() -> ::trees::inner::Status { a::bt::b(); <T as ::trees::inner::Task<C>>::x() } }
            }
            .to_string()
        );
    }

    #[test]
    fn the_option_is_read_off_the_block() {
        let (path, rest) =
            take_option(quote!(#![crate = ::my_bt] tree A(c: C) { always_success })).unwrap();
        assert_eq!(path.unwrap().to_string(), ":: my_bt");
        assert_eq!(
            rest.to_string(),
            quote!(tree A(c: C) { always_success }).to_string()
        );
        let (none, _) = take_option(quote!(tree A(c: C) { always_success })).unwrap();
        assert!(none.is_none());
        assert!(take_option(quote!(#![krate = x] tree A(c: C) { always_success })).is_err());
    }
}
