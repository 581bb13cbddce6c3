//! BT.CPP scripts as Rust on the context: `!door_open` becomes
//! `!ctx.door_open`, `count := count + 1` becomes `ctx.count = ctx.count + 1`,
//! with literals written for the key's type (`3.0` for an `f64`,
//! `"x".into()` for a `String`).

use super::types::Ty;
use crate::expr::{Expr, Stmt};
use crate::names::rust_string;

/// What a rendering needs to know about keys.
pub struct Env<'a> {
    /// The context's binding.
    pub binding: &'a str,
    /// A key's field, as Rust writes it (`r#type` for `type`).
    pub field: &'a dyn Fn(&str) -> String,
    /// A key's type.
    pub ty: &'a dyn Fn(&str) -> Ty,
}

/// An expression's type, with literals still open.
#[derive(Clone, PartialEq, Debug)]
enum ET {
    Ty(Ty),
    IntLit,
    StrLit,
}

impl ET {
    fn describe(&self) -> String {
        match self {
            ET::Ty(t) => t.describe(),
            ET::IntLit => "an integer".into(),
            ET::StrLit => "a string".into(),
        }
    }
}

fn unify(a: ET, b: ET) -> Result<ET, String> {
    Ok(match (a, b) {
        (x, y) if x == y => x,
        (ET::IntLit, ET::Ty(t)) | (ET::Ty(t), ET::IntLit) if t.is_number() => ET::Ty(t),
        (ET::StrLit, ET::Ty(Ty::Str)) | (ET::Ty(Ty::Str), ET::StrLit) => ET::Ty(Ty::Str),
        (x, y) => {
            return Err(format!(
                "{} and {} cannot be compared or combined in Rust",
                x.describe(),
                y.describe()
            ));
        }
    })
}

fn ty_of(e: &Expr, env: &Env<'_>) -> Result<ET, String> {
    Ok(match e {
        Expr::Key(k) => ET::Ty((env.ty)(k)),
        Expr::Int(_) => ET::IntLit,
        Expr::Float(_) => ET::Ty(Ty::Double),
        Expr::Str(_) => ET::StrLit,
        Expr::Bool(_) => ET::Ty(Ty::Bool),
        Expr::Paren(a) => ty_of(a, env)?,
        Expr::Unary("!", a) => {
            want_bool(a, env)?;
            ET::Ty(Ty::Bool)
        }
        Expr::Unary(_, a) => match ty_of(a, env)? {
            t @ (ET::IntLit | ET::Ty(Ty::Int | Ty::Double)) => t,
            t => return Err(format!("`-` needs a signed number, not {}", t.describe())),
        },
        Expr::Binary("&&" | "||", a, b) => {
            want_bool(a, env)?;
            want_bool(b, env)?;
            ET::Ty(Ty::Bool)
        }
        Expr::Binary(o, a, b) if is_comparison(o) => {
            unify(ty_of(a, env)?, ty_of(b, env)?)?;
            ET::Ty(Ty::Bool)
        }
        Expr::Binary(o, a, b) => {
            let t = unify(ty_of(a, env)?, ty_of(b, env)?)?;
            if !matches!(&t, ET::IntLit | ET::Ty(Ty::Int | Ty::UInt | Ty::Double)) {
                return Err(format!("`{o}` needs numbers, not {}", t.describe()));
            }
            t
        }
    })
}

fn want_bool(e: &Expr, env: &Env<'_>) -> Result<(), String> {
    match ty_of(e, env)? {
        ET::Ty(Ty::Bool) => Ok(()),
        t => Err(format!("expected a `bool`, found {}", t.describe())),
    }
}

fn is_comparison(o: &str) -> bool {
    matches!(o, "==" | "!=" | "<" | "<=" | ">" | ">=")
}

/// A condition: the expression must be a `bool`.
pub fn condition(e: &Expr, env: &Env<'_>) -> Result<String, String> {
    want_bool(e, env)?;
    Ok(render(e, &ET::Ty(Ty::Bool), env))
}

/// Assignments: one as an expression, several as a block.
pub fn assignments(stmts: &[Stmt], env: &Env<'_>) -> Result<String, String> {
    let mut parts = Vec::new();
    for s in stmts {
        let Stmt::Assign(k, op, value) = s else {
            return Err("a statement here must assign a key".into());
        };
        let target = (env.ty)(k);
        let vt = ty_of(value, env)?;
        // A string literal converts into a user type, as BT.CPP's convertFromString.
        let converts = matches!((&vt, &target), (ET::StrLit, Ty::User(_)));
        let t = if converts {
            ET::Ty(target.clone())
        } else {
            unify(vt.clone(), ET::Ty(target.clone())).map_err(|_| {
                format!(
                    "`{k}` is {} and cannot be given {}",
                    target.describe(),
                    vt.describe()
                )
            })?
        };
        if *op != "=" && !target.is_number() {
            return Err(format!(
                "`{op}` needs a number, and `{k}` is {}",
                target.describe()
            ));
        }
        let rendered = match value {
            Expr::Key(v) if !(env.ty)(v).is_copy() => format!("{}.clone()", render(value, &t, env)),
            Expr::Str(s) => format!("{}.into()", rust_string(s)),
            _ => render(value, &t, env),
        };
        parts.push(format!(
            "{}.{} {op} {rendered}",
            env.binding,
            (env.field)(k)
        ));
    }
    Ok(match parts.as_slice() {
        [one] => one.clone(),
        many => format!("{{ {}; }}", many.join("; ")),
    })
}

fn render(e: &Expr, target: &ET, env: &Env<'_>) -> String {
    match e {
        Expr::Key(k) => format!("{}.{}", env.binding, (env.field)(k)),
        Expr::Int(s) if *target == ET::Ty(Ty::Double) => format!("{s}.0"),
        Expr::Int(s) => s.clone(),
        Expr::Float(s) => rust_float(s).unwrap_or_else(|| s.clone()),
        Expr::Str(s) => rust_string(s),
        Expr::Bool(b) => b.to_string(),
        Expr::Paren(a) => format!("({})", render(a, target, env)),
        Expr::Unary(o, a) => format!("{o}{}", render(a, target, env)),
        Expr::Binary(o, a, b) => {
            let inner = if is_comparison(o) {
                let ta = ty_of(a, env).unwrap_or(ET::StrLit);
                let tb = ty_of(b, env).unwrap_or(ET::StrLit);
                unify(ta, tb).unwrap_or(ET::StrLit)
            } else if matches!(*o, "&&" | "||") {
                ET::Ty(Ty::Bool)
            } else {
                target.clone()
            };
            format!("{} {o} {}", render(a, &inner, env), render(b, &inner, env))
        }
    }
}

/// A float as a Rust `f64` literal: `.5` → `0.5`, `2` → `2.0`; `None` for
/// what is not a finite number.
pub fn rust_float(text: &str) -> Option<String> {
    let t = text.trim();
    let v: f64 = t.parse().ok()?;
    if !v.is_finite() {
        return None;
    }
    let (sign, digits) = t.strip_prefix('-').map_or(("", t), |d| ("-", d));
    let plain = digits.split_once('.').is_some_and(|(a, b)| {
        !a.is_empty()
            && a.bytes().all(|c| c.is_ascii_digit())
            && !b.is_empty()
            && b.bytes().all(|c| c.is_ascii_digit())
    });
    if plain {
        return Some(format!("{sign}{digits}"));
    }
    if !digits.is_empty() && digits.bytes().all(|c| c.is_ascii_digit()) {
        return Some(format!("{sign}{digits}.0"));
    }
    Some(format!("{v:?}"))
}

/// The hints a script gives about its keys' types: `(key, type)` for keys
/// used with a literal or as a condition, `(key, key)` for keys used together.
pub fn hints(stmts: &[Stmt], as_condition: bool, out: &mut Vec<Hint>) {
    for s in stmts {
        match s {
            Stmt::Assign(k, _, v) => {
                match v {
                    Expr::Key(v) => out.push(Hint::Same(k.clone(), v.clone())),
                    other => {
                        if let Some(t) = literal_ty(other) {
                            out.push(Hint::Is(k.clone(), t));
                        }
                    }
                }
                expr_hints(v, false, out);
            }
            Stmt::Expr(e) => expr_hints(e, as_condition, out),
        }
    }
}

/// One hint from a script.
#[derive(Clone, Debug)]
pub enum Hint {
    /// The key probably has this type.
    Is(String, Ty),
    /// The two keys have one type.
    Same(String, String),
}

fn expr_hints(e: &Expr, boolean: bool, out: &mut Vec<Hint>) {
    match e {
        Expr::Key(k) if boolean => out.push(Hint::Is(k.clone(), Ty::Bool)),
        Expr::Paren(a) => expr_hints(a, boolean, out),
        Expr::Unary("!", a) => expr_hints(a, true, out),
        Expr::Unary(_, a) => expr_hints(a, false, out),
        Expr::Binary(o, a, b) => {
            let logic = matches!(*o, "&&" | "||");
            if !logic {
                match (strip(a), strip(b)) {
                    (Expr::Key(x), Expr::Key(y)) => out.push(Hint::Same(x.clone(), y.clone())),
                    (Expr::Key(k), other) | (other, Expr::Key(k)) => {
                        if let Some(t) = literal_ty(other) {
                            out.push(Hint::Is(k.clone(), t));
                        }
                    }
                    _ => {}
                }
            }
            expr_hints(a, logic, out);
            expr_hints(b, logic, out);
        }
        _ => {}
    }
}

fn strip(e: &Expr) -> &Expr {
    match e {
        Expr::Paren(a) => strip(a),
        other => other,
    }
}

fn literal_ty(e: &Expr) -> Option<Ty> {
    match e {
        Expr::Int(_) => Some(Ty::Int),
        Expr::Float(_) => Some(Ty::Double),
        Expr::Str(_) => Some(Ty::Str),
        Expr::Bool(_) => Some(Ty::Bool),
        Expr::Paren(a) | Expr::Unary("-", a) => literal_ty(a),
        Expr::Unary(_, _) => Some(Ty::Bool),
        Expr::Binary(o, a, b) if !is_comparison(o) && !matches!(*o, "&&" | "||") => {
            literal_ty(a).or_else(|| literal_ty(b))
        }
        Expr::Binary(..) => Some(Ty::Bool),
        Expr::Key(_) => None,
    }
}
