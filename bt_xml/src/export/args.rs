//! The arguments of a call on the context, as BT.CPP can carry them: a
//! literal, a blackboard key, an output, or Rust kept as text; and the IDs
//! given to leaves that are not such calls.

use crate::lex::{self, Tok, Token};
use crate::names::{camel, is_snake, unraw};

/// An argument of a call, as BT.CPP can carry it.
pub enum Arg {
    /// A literal's text, and the model type it implies.
    Literal(String, Option<&'static str>),
    /// `ctx.key` (also `&ctx.key`, `ctx.key.clone()`): an input from a key.
    Key(String),
    /// `|b| &mut b.key` or `&mut ctx.key`: an output to a key.
    Out(String),
    /// Any other Rust, kept as text in an untyped port.
    Rust(String),
    /// `None` for an optional port: no attribute.
    Unset,
}

/// A `/* name: inout type */` comment before an argument.
pub struct Meta {
    /// The port's name.
    pub name: String,
    /// `inout`: an output port that is also read.
    pub inout: bool,
    /// `None` when the comment gives no type, `Some(None)` for `_` (untyped).
    pub ty: Option<Option<String>>,
    /// The model's default, after ` = ` (custom nodes' ports).
    pub default: Option<String>,
}

pub fn meta(comment: &str) -> Option<Meta> {
    let (c, default) = match comment.split_once(" = ") {
        Some((c, d)) => (c.trim(), Some(d.trim().to_owned())),
        None => (comment.trim(), None),
    };
    let (name, rest) = match c.split_once(':') {
        Some((n, r)) => (n.trim(), Some(r.trim())),
        None => (c, None),
    };
    // BT.CPP's port names: a letter, then letters, digits and `_`.
    let port_name = name.starts_with(|c: char| c.is_ascii_alphabetic())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !port_name {
        return None;
    }
    let (inout, ty) = match rest {
        Some(r) => match r.strip_prefix("inout") {
            Some(t) if t.is_empty() || t.starts_with(' ') => (true, t.trim()),
            _ => (false, r),
        },
        None => (false, ""),
    };
    let ty = match ty {
        "" => None,
        "_" => Some(None),
        t => Some(Some(t.to_owned())),
    };
    Some(Meta {
        name: name.to_owned(),
        inout,
        ty,
        default,
    })
}

/// The index (in `tokens`) of the token closing the group `tokens[0]` opens.
pub fn group_end(tokens: &[Token]) -> Option<usize> {
    let mut depth = 0usize;
    for (i, t) in tokens.iter().enumerate() {
        match t.tok {
            Tok::Open(_) => depth += 1,
            Tok::Close(_) => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => {}
        }
    }
    None
}

/// Splits argument tokens at commas outside brackets.
pub fn split_args(tokens: &[Token]) -> Vec<&[Token]> {
    let mut out = Vec::new();
    let (mut depth, mut start) = (0i32, 0usize);
    for (i, t) in tokens.iter().enumerate() {
        match t.tok {
            Tok::Open(_) => depth += 1,
            Tok::Close(_) => depth -= 1,
            Tok::Punct(",") if depth == 0 => {
                out.push(&tokens[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    if start < tokens.len() {
        out.push(&tokens[start..]);
    }
    out
}

/// What a call's argument is, from its code tokens and its text.
pub fn argument(code: &[Token], text: &str, binding: &str) -> Arg {
    let toks: Vec<&Tok> = code.iter().map(|t| &t.tok).collect();
    if let Some(literal) = literal(&toks, text) {
        return literal;
    }
    let field = |t: &[&Tok]| context_field(t, binding);
    match toks.as_slice() {
        // An optional port, as import writes it.
        [n] if ident(n, "None") => return Arg::Unset,
        [s, Tok::Open('('), .., Tok::Close(')')]
            if ident(s, "Some") && super::args::group_end(&code[1..]) == Some(code.len() - 2) =>
        {
            let inner = &code[2..code.len() - 1];
            if let (Some(first), Some(last)) = (inner.first(), inner.last()) {
                let offset = code[0].start;
                let inner_text = &text[first.start - offset..last.end - offset];
                return argument(inner, inner_text, binding);
            }
        }
        // `|b| &b.key`: a custom node's input read through an accessor.
        [
            Tok::Punct("|"),
            Tok::Ident(x),
            Tok::Punct("|"),
            Tok::Punct("&"),
            Tok::Ident(y),
            Tok::Punct("."),
            Tok::Ident(k),
        ] if x == y => {
            return Arg::Key(unraw(k).to_owned());
        }
        [
            Tok::Punct("|"),
            Tok::Ident(x),
            Tok::Punct("|"),
            Tok::Punct("&"),
            m,
            Tok::Ident(y),
            Tok::Punct("."),
            Tok::Ident(k),
        ] if ident(m, "mut") && x == y => {
            return Arg::Out(unraw(k).to_owned());
        }
        [Tok::Punct("&"), m, rest @ ..] if ident(m, "mut") => {
            if let Some(k) = field(rest) {
                return Arg::Out(k);
            }
        }
        [Tok::Punct("&"), rest @ ..] => {
            if let Some(k) = field(rest) {
                return Arg::Key(k);
            }
        }
        all => {
            if let Some(k) = field(all) {
                return Arg::Key(k);
            }
        }
    }
    Arg::Rust(lex::tidy(text))
}

/// A literal argument, with the model type it implies: a string converted
/// with `.into()` and the like implies none, since its type is the port's.
fn literal(toks: &[&Tok], text: &str) -> Option<Arg> {
    Some(match toks {
        [Tok::Int(i)] => Arg::Literal(i.clone(), Some("int")),
        [Tok::Punct("-"), Tok::Int(i)] => Arg::Literal(format!("-{i}"), Some("int")),
        [Tok::Float(f)] => Arg::Literal(f.clone(), Some("double")),
        [Tok::Punct("-"), Tok::Float(f)] => Arg::Literal(format!("-{f}"), Some("double")),
        [b] if ident(b, "true") || ident(b, "false") => Arg::Literal(text.to_owned(), Some("bool")),
        [Tok::Str(s)] => Arg::Literal(s.clone(), Some("std::string")),
        // `f64::INFINITY` and its kin, as `std::stod` reads them back.
        [f, Tok::Punct("::"), Tok::Ident(c)] if ident(f, "f64") => {
            let v = match c.as_str() {
                "INFINITY" => "inf".to_owned(),
                "NEG_INFINITY" => "-inf".to_owned(),
                "MAX" => format!("{:e}", f64::MAX),
                "MIN" => format!("{:e}", f64::MIN),
                _ => return None,
            };
            Arg::Literal(v, Some("double"))
        }
        // `::core::time::Duration::from_millis(500)`, as import writes a
        // chrono port: the count, in the constructor's unit.
        [
            ..,
            Tok::Ident(d),
            Tok::Punct("::"),
            Tok::Ident(ctor),
            Tok::Open('('),
            Tok::Int(n),
            Tok::Close(')'),
        ] if d == "Duration" && chrono_type(ctor).is_some() => {
            Arg::Literal(n.clone(), chrono_type(ctor))
        }
        [
            Tok::Str(s),
            Tok::Punct("."),
            Tok::Ident(m),
            Tok::Open('('),
            Tok::Close(')'),
        ] if matches!(m.as_str(), "into" | "to_owned" | "to_string") => {
            Arg::Literal(s.clone(), None)
        }
        _ => return None,
    })
}

/// The chrono type of a `Duration` constructor: `from_millis` is
/// `std::chrono::milliseconds`.
fn chrono_type(ctor: &str) -> Option<&'static str> {
    crate::names::CHRONO
        .iter()
        .find(|(_, c)| *c == ctor)
        .map(|(cpp, _)| *cpp)
}

/// Whether `t` is the identifier `s`.
fn ident(t: &Tok, s: &str) -> bool {
    matches!(t, Tok::Ident(i) if i == s)
}

/// `B.key` or `B.key.clone()`: the key.
fn context_field(t: &[&Tok], binding: &str) -> Option<String> {
    match t {
        [b, Tok::Punct("."), Tok::Ident(k)] if ident(b, binding) => Some(unraw(k).to_owned()),
        [
            b,
            Tok::Punct("."),
            Tok::Ident(k),
            Tok::Punct("."),
            c,
            Tok::Open('('),
            Tok::Close(')'),
        ] if ident(b, binding) && ident(c, "clone") => Some(unraw(k).to_owned()),
        _ => None,
    }
}

/// The ID a leaf's first name gives: `ctx.battery() < 0.2` → `Battery`.
pub fn first_name(code: &[Token], binding: &str) -> Option<String> {
    let member = code
        .windows(3)
        .find_map(|w| match (&w[0].tok, &w[1].tok, &w[2].tok) {
            (Tok::Ident(b), Tok::Punct("."), Tok::Ident(m)) if b == binding => Some(m.clone()),
            _ => None,
        });
    let name = member.or_else(|| {
        code.iter().find_map(|t| match &t.tok {
            Tok::Ident(i) if i != binding && !crate::names::is_keyword(i) => Some(i.clone()),
            _ => None,
        })
    })?;
    let n = unraw(&name);
    Some(if is_snake(n) { camel(n) } else { n.to_owned() })
}

/// A task's type: `Charge::new(..)` → `Charge`, `bt::Wait::new(..)` → `Wait`.
pub fn task_name(code: &[Token]) -> Option<String> {
    let mut last = None;
    for t in code {
        match &t.tok {
            Tok::Ident(i) if i.starts_with(|c: char| c.is_ascii_uppercase()) => {
                last = Some(i.clone())
            }
            Tok::Ident(_) | Tok::Punct("::") => {}
            _ => break,
        }
    }
    last
}

/// The blackboard key a place names: `B.mood` → `mood`, `B.body.mood()` →
/// `body_mood` (fields and argument-less methods from the binding, a final
/// `.as_str()` dropped); `None` for any other expression.
pub fn path_key(code: &[Token], binding: &str) -> Option<String> {
    let toks: Vec<&Tok> = code.iter().map(|t| &t.tok).collect();
    let rest = match toks.as_slice() {
        [Tok::Ident(b), rest @ ..] if b == binding && !rest.is_empty() => rest,
        _ => return None,
    };
    let mut segments: Vec<String> = Vec::new();
    let mut i = 0;
    while i < rest.len() {
        let (Tok::Punct("."), Some(Tok::Ident(name))) = (rest[i], rest.get(i + 1)) else {
            return None;
        };
        i += 2;
        let call = matches!(
            (rest.get(i), rest.get(i + 1)),
            (Some(Tok::Open('(')), Some(Tok::Close(')')))
        );
        if call {
            i += 2;
        }
        if call && name == "as_str" && i == rest.len() && !segments.is_empty() {
            break;
        }
        segments.push(unraw(name).to_owned());
    }
    Some(segments.join("_"))
}
