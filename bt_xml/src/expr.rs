//! The expressions both sides share: BT.CPP scripts (`_skipIf="!door_open"`,
//! `code="count := count + 1"`) and the Rust they become
//! (`!ctx.door_open`, `ctx.count = ctx.count + 1`). One small syntax tree,
//! two parsers and two printers; anything outside it is an error for the
//! caller to report.

use crate::lex::{self, Tok};

/// An expression over blackboard keys and literals.
#[derive(Clone, PartialEq, Debug)]
pub enum Expr {
    /// A blackboard key.
    Key(String),
    /// An integer literal, as written.
    Int(String),
    /// A float literal, as written.
    Float(String),
    /// A string literal's value.
    Str(String),
    /// `true` or `false`.
    Bool(bool),
    /// `!e` or `-e`.
    Unary(&'static str, Box<Expr>),
    /// `a OP b`.
    Binary(&'static str, Box<Expr>, Box<Expr>),
    /// `(e)`, kept as written.
    Paren(Box<Expr>),
}

/// One statement of a script.
#[derive(Clone, PartialEq, Debug)]
pub enum Stmt {
    /// `key := value`, `key = value`, `key += value`, ...: the operator is
    /// Rust's (`=`, `+=`, ...).
    Assign(String, &'static str, Expr),
    /// A bare expression.
    Expr(Expr),
}

/// Binary operators by precedence, loosest first (the same order in Rust and
/// in BT.CPP scripts, so printing needs no parentheses that were not written).
const LEVELS: &[&[&str]] = &[
    &["||"],
    &["&&"],
    &["==", "!=", "<=", ">=", "<", ">"],
    &["+", "-"],
    &["*", "/"],
];

/// The common token stream both parsers produce.
#[derive(Clone, PartialEq, Debug)]
enum T {
    Key(String),
    Int(String),
    Float(String),
    Str(String),
    Bool(bool),
    Op(&'static str),
    Open,
    Close,
    Semi,
    Assign(&'static str),
}

/// Parses a BT.CPP script: statements separated by `;`.
pub fn parse_script(code: &str) -> Result<Vec<Stmt>, String> {
    let tokens = script_tokens(code)?;
    statements(&tokens)
}

/// Parses a Rust expression of the subset: `B.key`, literals, `!`, `-`,
/// arithmetic, comparisons, `&&`, `||`, parentheses; and, as statements,
/// `B.key = value` (also `+=` ...) or a block `{ s; s; }` of them.
pub fn parse_rust(text: &str, binding: &str) -> Result<Vec<Stmt>, String> {
    let mut tokens = lex::code(&lex::lex(text));
    if let (Some(first), Some(last)) = (tokens.first(), tokens.last())
        && first.tok == Tok::Open('{')
        && last.tok == Tok::Close('}')
        && matching_close(&tokens) == Some(tokens.len() - 1)
    {
        tokens = tokens[1..tokens.len() - 1].to_vec();
    }
    let common = rust_tokens(&tokens, binding)?;
    statements(&common)
}

/// The index of the token closing the group the first token opens.
fn matching_close(tokens: &[lex::Token]) -> Option<usize> {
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

/// Splits a BT.CPP script into common tokens.
fn script_tokens(code: &str) -> Result<Vec<T>, String> {
    let mut out = Vec::new();
    let chars: Vec<char> = code.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if chars[i].is_whitespace() {
            i += 1;
            continue;
        }
        let (t, len) = script_token(&chars[i..])?;
        out.push(t);
        i += len;
    }
    Ok(out)
}

/// The token `rest` starts with (not whitespace), and how many chars it takes.
fn script_token(rest: &[char]) -> Result<(T, usize), String> {
    let c = rest[0];
    if c == '\'' || c == '"' {
        let end = rest[1..]
            .iter()
            .position(|&d| d == c)
            .ok_or("a string is not closed")?;
        Ok((T::Str(rest[1..1 + end].iter().collect()), end + 2))
    } else if c == '{' {
        braced_key(rest)
    } else if c.is_ascii_digit() || (c == '.' && rest.get(1).is_some_and(char::is_ascii_digit)) {
        let len = run(rest, |d| d.is_ascii_alphanumeric() || d == '.');
        let text: String = rest[..len].iter().collect();
        Ok((number(&text)?, len))
    } else if c.is_alphabetic() || c == '_' || c == '@' {
        let len = run(rest, |d| d.is_alphanumeric() || d == '_' || d == '@');
        let word: String = rest[..len].iter().collect();
        let t = match word.as_str() {
            "true" => T::Bool(true),
            "false" => T::Bool(false),
            _ => T::Key(word),
        };
        Ok((t, len))
    } else {
        let two: String = rest[..rest.len().min(2)].iter().collect();
        script_op(&two, c)
    }
}

/// `{key}`, the older spelling of a key in a script: the key runs to the
/// first `}`, trimmed.
fn braced_key(rest: &[char]) -> Result<(T, usize), String> {
    let end = rest[1..]
        .iter()
        .position(|&d| d == '}')
        .ok_or("`{` is not closed")?;
    let key: String = rest[1..1 + end].iter().collect();
    Ok((T::Key(key.trim().to_owned()), end + 2))
}

/// How many chars at the start of `rest` satisfy `f`.
fn run(rest: &[char], f: impl Fn(char) -> bool) -> usize {
    rest.iter().take_while(|d| f(**d)).count()
}

fn script_op(two: &str, c: char) -> Result<(T, usize), String> {
    let t = match two {
        ":=" => T::Assign("="),
        "+=" => T::Assign("+="),
        "-=" => T::Assign("-="),
        "*=" => T::Assign("*="),
        "/=" => T::Assign("/="),
        "==" | "!=" | "<=" | ">=" | "&&" | "||" => T::Op(op(two)),
        _ => {
            let t = match c {
                '=' => T::Assign("="),
                '(' => T::Open,
                ')' => T::Close,
                ';' => T::Semi,
                '!' | '<' | '>' | '+' | '-' | '*' | '/' => T::Op(op(&c.to_string())),
                _ => return Err(format!("`{c}` is not supported")),
            };
            return Ok((t, 1));
        }
    };
    Ok((t, 2))
}

fn op(s: &str) -> &'static str {
    LEVELS
        .iter()
        .flat_map(|l| l.iter())
        .copied()
        .chain(["!"])
        .find(|o| *o == s)
        .unwrap_or("?")
}

fn number(text: &str) -> Result<T, String> {
    if text.parse::<i64>().is_ok() {
        Ok(T::Int(text.to_owned()))
    } else if text.parse::<f64>().is_ok_and(f64::is_finite) && !text.contains(['e', 'E']) {
        Ok(T::Float(text.to_owned()))
    } else {
        Err(format!("`{text}` is not a number this importer knows"))
    }
}

/// Rust tokens to common ones; `B.key[.clone()]`, `"s"[.into()]` and friends
/// become single tokens.
fn rust_tokens(tokens: &[lex::Token], binding: &str) -> Result<Vec<T>, String> {
    let r = RustTokens(tokens);
    let mut out = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        let (t, next) = match &tokens[i].tok {
            Tok::Ident(b) if b == binding && r.is(i + 1, &Tok::Punct(".")) => r.context_key(i)?,
            Tok::Ident(s) if s == "String" && r.is(i + 1, &Tok::Punct("::")) => r.string_from(i)?,
            Tok::Str(s) => {
                let conversion = r.call(i + 1, &["into", "to_owned", "to_string"]);
                (T::Str(s.clone()), if conversion { i + 5 } else { i + 1 })
            }
            other => (rust_token(other)?, i + 1),
        };
        out.push(t);
        i = next;
    }
    Ok(out)
}

/// Rust tokens, looked at by index: the multi-token forms of [`rust_tokens`].
struct RustTokens<'a>(&'a [lex::Token]);

impl RustTokens<'_> {
    /// Whether token `i` is `t`.
    fn is(&self, i: usize, t: &Tok) -> bool {
        self.0.get(i).is_some_and(|x| &x.tok == t)
    }

    /// The identifier at `i`, if it is one.
    fn ident(&self, i: usize) -> Option<String> {
        match self.0.get(i).map(|t| &t.tok) {
            Some(Tok::Ident(s)) => Some(s.clone()),
            _ => None,
        }
    }

    /// Whether `.name()` is at `i`, for one of `names`.
    fn call(&self, i: usize, names: &[&str]) -> bool {
        self.is(i, &Tok::Punct("."))
            && self
                .ident(i + 1)
                .is_some_and(|n| names.contains(&n.as_str()))
            && self.is(i + 2, &Tok::Open('('))
            && self.is(i + 3, &Tok::Close(')'))
    }

    /// `B.key` or `B.key.clone()` at `i`: the key, and the index after it.
    /// Anything called or with fields is the context's code, not a key.
    fn context_key(&self, i: usize) -> Result<(T, usize), String> {
        let key = self
            .ident(i + 2)
            .ok_or("expected a field after the context")?;
        let mut next = i + 3;
        if self.call(next, &["clone"]) {
            next += 4;
        }
        if self.is(next, &Tok::Open('(')) || self.is(next, &Tok::Punct(".")) {
            return Err(format!(
                "`{key}` is called or has fields: not a blackboard key"
            ));
        }
        Ok((T::Key(crate::names::unraw(&key).to_owned()), next))
    }

    /// `String::from("s")` at `i`: the string, and the index after it.
    fn string_from(&self, i: usize) -> Result<(T, usize), String> {
        let ok = self.ident(i + 2).as_deref() == Some("from") && self.is(i + 3, &Tok::Open('('));
        match (ok, self.0.get(i + 4).map(|t| &t.tok)) {
            (true, Some(Tok::Str(s))) if self.is(i + 5, &Tok::Close(')')) => {
                Ok((T::Str(s.clone()), i + 6))
            }
            _ => Err("a path is not a blackboard key or literal".into()),
        }
    }
}

/// A Rust token that is one common token by itself.
fn rust_token(tok: &Tok) -> Result<T, String> {
    Ok(match tok {
        Tok::Ident(s) if s == "true" => T::Bool(true),
        Tok::Ident(s) if s == "false" => T::Bool(false),
        Tok::Int(s) => T::Int(s.clone()),
        Tok::Float(s) => T::Float(s.clone()),
        Tok::Open('(') => T::Open,
        Tok::Close(')') => T::Close,
        Tok::Punct(";") => T::Semi,
        Tok::Punct(p @ ("=" | "+=" | "-=" | "*=" | "/=")) => T::Assign(p),
        Tok::Punct(p) if op(p) != "?" => T::Op(op(p)),
        Tok::Ident(s) => return Err(format!("`{s}` is not a blackboard key of the context")),
        _ => {
            let text = "this Rust";
            return Err(format!("{text} has no BT.CPP script equivalent"));
        }
    })
}

fn statements(tokens: &[T]) -> Result<Vec<Stmt>, String> {
    let mut out = Vec::new();
    for part in tokens.split(|t| *t == T::Semi) {
        if part.is_empty() {
            continue;
        }
        let stmt = match part {
            [T::Key(k), T::Assign(op), rest @ ..] => Stmt::Assign(k.clone(), op, expression(rest)?),
            _ if part.iter().any(|t| matches!(t, T::Assign(_))) => {
                return Err("only a blackboard key can be assigned to".into());
            }
            _ => Stmt::Expr(expression(part)?),
        };
        out.push(stmt);
    }
    if out.is_empty() {
        return Err("the script is empty".into());
    }
    Ok(out)
}

fn expression(tokens: &[T]) -> Result<Expr, String> {
    let mut at = 0;
    let e = binary(tokens, &mut at, 0, 0)?;
    if at != tokens.len() {
        return Err("unexpected text after the expression".into());
    }
    Ok(e)
}

/// Nesting deeper than this is refused rather than recursed into.
const MAX_DEPTH: usize = 64;

fn binary(tokens: &[T], at: &mut usize, level: usize, depth: usize) -> Result<Expr, String> {
    if depth > MAX_DEPTH {
        return Err("the expression is nested too deeply".into());
    }
    if level == LEVELS.len() {
        return unary(tokens, at, depth);
    }
    let mut left = binary(tokens, at, level + 1, depth + 1)?;
    while let Some(T::Op(o)) = tokens.get(*at) {
        if !LEVELS[level].contains(o) {
            break;
        }
        *at += 1;
        let right = binary(tokens, at, level + 1, depth + 1)?;
        // Rust does not chain comparisons; neither does the subset.
        if level == 2 && matches!(tokens.get(*at), Some(T::Op(o2)) if LEVELS[2].contains(o2)) {
            return Err("comparisons cannot be chained".into());
        }
        left = Expr::Binary(o, Box::new(left), Box::new(right));
    }
    Ok(left)
}

fn unary(tokens: &[T], at: &mut usize, depth: usize) -> Result<Expr, String> {
    let t = tokens.get(*at).ok_or("an operand is missing")?.clone();
    *at += 1;
    Ok(match t {
        T::Op(o @ ("!" | "-")) => Expr::Unary(o, Box::new(unary(tokens, at, depth + 1)?)),
        T::Key(k) => Expr::Key(k),
        T::Int(s) => Expr::Int(s),
        T::Float(s) => Expr::Float(s),
        T::Str(s) => Expr::Str(s),
        T::Bool(b) => Expr::Bool(b),
        T::Open => {
            if depth > MAX_DEPTH {
                return Err("the expression is nested too deeply".into());
            }
            let inner = binary(tokens, at, 0, depth + 1)?;
            if tokens.get(*at) != Some(&T::Close) {
                return Err("`(` is not closed".into());
            }
            *at += 1;
            Expr::Paren(Box::new(inner))
        }
        _ => return Err("an operand is missing".into()),
    })
}

/// The keys an expression reads, in order.
pub fn keys(e: &Expr, out: &mut Vec<String>) {
    match e {
        Expr::Key(k) => out.push(k.clone()),
        Expr::Unary(_, a) | Expr::Paren(a) => keys(a, out),
        Expr::Binary(_, a, b) => {
            keys(a, out);
            keys(b, out);
        }
        _ => {}
    }
}

/// Prints statements as a BT.CPP script, with `rename` applied to keys.
pub fn script(stmts: &[Stmt], rename: &dyn Fn(&str) -> String) -> Result<String, String> {
    let parts: Result<Vec<String>, String> = stmts
        .iter()
        .map(|s| match s {
            Stmt::Assign(k, op, e) => {
                let op = if *op == "=" { ":=" } else { op };
                Ok(format!("{} {op} {}", rename(k), script_expr(e, rename)?))
            }
            Stmt::Expr(e) => script_expr(e, rename),
        })
        .collect();
    Ok(parts?.join("; "))
}

/// Prints an expression as a BT.CPP script.
pub fn script_expr(e: &Expr, rename: &dyn Fn(&str) -> String) -> Result<String, String> {
    Ok(match e {
        Expr::Key(k) => rename(k),
        Expr::Int(s) | Expr::Float(s) => s.clone(),
        Expr::Str(s) if s.contains('\'') => {
            return Err(format!(
                "the string {s:?} holds `'`, which a BT.CPP script cannot quote"
            ));
        }
        Expr::Str(s) => format!("'{s}'"),
        Expr::Bool(b) => b.to_string(),
        Expr::Unary(o, a) => format!("{o}{}", script_expr(a, rename)?),
        Expr::Binary(o, a, b) => format!(
            "{} {o} {}",
            script_expr(a, rename)?,
            script_expr(b, rename)?
        ),
        Expr::Paren(a) => format!("({})", script_expr(a, rename)?),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(k: &str) -> String {
        k.to_owned()
    }

    #[test]
    fn scripts_parse_and_print() {
        for (input, output) in [
            ("!door_open", "!door_open"),
            ("{door_open}", "door_open"),
            ("count == 3 && name != 'x'", "count == 3 && name != 'x'"),
            ("a := 1; b = b + 2.5", "a := 1; b := b + 2.5"),
            ("x += -1", "x += -1"),
            ("(a || b) && c", "(a || b) && c"),
        ] {
            let stmts = parse_script(input).unwrap();
            assert_eq!(script(&stmts, &same).unwrap(), output);
        }
        assert!(parse_script("a ? b : c").is_err());
        assert!(parse_script("a < b < c").is_err());
        assert!(parse_script("").is_err());
    }

    #[test]
    fn rust_parses_into_the_same_tree() {
        let rust = parse_rust("{ ctx.a = 1; ctx.name = \"x\".into(); }", "ctx").unwrap();
        assert_eq!(rust, parse_script("a := 1; name := 'x'").unwrap());
        let rust = parse_rust("!ctx.open && ctx.n.clone() >= 2", "ctx").unwrap();
        assert_eq!(rust, parse_script("!open && n >= 2").unwrap());
        assert!(parse_rust("ctx.battery() < 0.2", "ctx").is_err());
        assert!(parse_rust("other.x", "ctx").is_err());
    }
}
