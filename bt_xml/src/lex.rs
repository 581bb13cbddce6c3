//! A small lexer for the Rust fragments of a `.bt` file: enough to recognise
//! method calls, literals, blackboard fields and simple expressions. It
//! never fails: what it does not know becomes a one-character punctuation.

/// One token, with its byte range in the fragment.
#[derive(Clone, PartialEq, Debug)]
pub struct Token {
    /// What it is.
    pub tok: Tok,
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

/// The kinds of token.
#[derive(Clone, PartialEq, Debug)]
pub enum Tok {
    /// A name, raw (`r#move`) or not, or a keyword.
    Ident(String),
    /// An integer literal, without suffix.
    Int(String),
    /// A float literal, without suffix.
    Float(String),
    /// A literal with a suffix (`3u8`, `1.0f32`), or a byte string or char.
    OtherLit,
    /// A string literal's value (escapes decoded).
    Str(String),
    /// Punctuation: one of the operators below, or any other character.
    Punct(&'static str),
    /// `(`, `[` or `{`.
    Open(char),
    /// `)`, `]` or `}`.
    Close(char),
    /// A comment's text, without its delimiters.
    Comment(String),
    /// A character lexed as itself, such as `$`.
    Other(char),
}

const OPERATORS: &[&str] = &[
    "::", "==", "!=", "<=", ">=", "&&", "||", "+=", "-=", "*=", "/=", "=>", "->", "..", ".", ",",
    ";", ":", "!", "&", "|", "+", "-", "*", "/", "<", ">", "=", "?", "#", "@", "^", "%", "~",
];

/// The tokens of `text`, comments included.
pub fn lex(text: &str) -> Vec<Token> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let rest = &text[i..];
        let c = rest.chars().next().unwrap_or(' ');
        if c.is_whitespace() {
            i += c.len_utf8();
            continue;
        }
        let (tok, len) = token(rest, c);
        let len = len.max(c.len_utf8()).min(rest.len());
        out.push(Token {
            tok,
            start: i,
            end: i + len,
        });
        i += len;
    }
    out
}

fn token(rest: &str, c: char) -> (Tok, usize) {
    if rest.starts_with("//") {
        let len = rest.find('\n').unwrap_or(rest.len());
        return (Tok::Comment(rest[2..len].to_owned()), len);
    }
    if rest.starts_with("/*") {
        return block_comment(rest);
    }
    if c == '"' {
        return string(rest);
    }
    if let Some(raw) = raw_string(rest) {
        return raw;
    }
    if rest.starts_with("b\"") || rest.starts_with("b'") || rest.starts_with("br") {
        let (_, len) = if rest[1..].starts_with('\'') {
            char_lit(&rest[1..])
        } else {
            raw_string(&rest[1..]).unwrap_or_else(|| string(&rest[1..]))
        };
        return (Tok::OtherLit, len + 1);
    }
    if c == '\'' {
        return char_lit(rest);
    }
    if c.is_ascii_digit() {
        return number(rest);
    }
    if c.is_alphabetic() || c == '_' {
        let start = if rest.starts_with("r#") { 2 } else { 0 };
        let len = start
            + rest[start..]
                .find(|ch: char| !(ch.is_alphanumeric() || ch == '_'))
                .unwrap_or(rest.len() - start);
        return (Tok::Ident(rest[..len].to_owned()), len);
    }
    match c {
        '(' | '[' | '{' => return (Tok::Open(c), 1),
        ')' | ']' | '}' => return (Tok::Close(c), 1),
        _ => {}
    }
    for op in OPERATORS {
        if rest.starts_with(op) {
            return (Tok::Punct(op), op.len());
        }
    }
    (Tok::Other(c), c.len_utf8())
}

fn block_comment(rest: &str) -> (Tok, usize) {
    let (mut depth, mut i) = (0usize, 0usize);
    let bytes = rest.as_bytes();
    while i + 1 < bytes.len() {
        if bytes[i] == b'/' && bytes[i + 1] == b'*' {
            depth += 1;
            i += 2;
        } else if bytes[i] == b'*' && bytes[i + 1] == b'/' {
            depth -= 1;
            i += 2;
            if depth == 0 {
                return (Tok::Comment(rest[2..i - 2].to_owned()), i);
            }
        } else {
            i += 1;
        }
    }
    (
        Tok::Comment(rest.get(2..).unwrap_or("").to_owned()),
        rest.len(),
    )
}

fn string(rest: &str) -> (Tok, usize) {
    let mut value = String::new();
    let mut chars = rest.char_indices().skip(1).peekable();
    while let Some((i, c)) = chars.next() {
        match c {
            '"' => return (Tok::Str(value), i + 1),
            '\\' => match chars.next() {
                Some((_, 'n')) => value.push('\n'),
                Some((_, 't')) => value.push('\t'),
                Some((_, 'r')) => value.push('\r'),
                Some((_, '0')) => value.push('\0'),
                Some((_, 'u')) => {
                    let mut code = String::new();
                    for (_, h) in chars.by_ref() {
                        match h {
                            '{' => {}
                            '}' => break,
                            h => code.push(h),
                        }
                    }
                    value.extend(u32::from_str_radix(&code, 16).ok().and_then(char::from_u32));
                }
                Some((_, 'x')) => {
                    let code: String = chars.by_ref().take(2).map(|(_, h)| h).collect();
                    value.extend(u8::from_str_radix(&code, 16).ok().map(char::from));
                }
                Some((_, '\n')) => {
                    while chars.peek().is_some_and(|(_, w)| w.is_whitespace()) {
                        chars.next();
                    }
                }
                Some((_, other)) => value.push(other),
                None => {}
            },
            c => value.push(c),
        }
    }
    (Tok::OtherLit, rest.len())
}

fn raw_string(rest: &str) -> Option<(Tok, usize)> {
    let after_r = rest.strip_prefix('r')?;
    let hashes = after_r.chars().take_while(|&c| c == '#').count();
    let body = after_r[hashes..].strip_prefix('"')?;
    let close = format!("\"{}", "#".repeat(hashes));
    let end = body.find(&close)?;
    let len = 1 + hashes + 1 + end + close.len();
    Some((Tok::Str(body[..end].to_owned()), len))
}

fn char_lit(rest: &str) -> (Tok, usize) {
    let mut chars = rest.char_indices().skip(1);
    match chars.next() {
        Some((_, '\\')) => {
            for (i, c) in chars {
                if c == '\'' {
                    return (Tok::OtherLit, i + 1);
                }
            }
            (Tok::OtherLit, rest.len())
        }
        Some((_, c)) => {
            let after = 1 + c.len_utf8();
            if rest[after..].starts_with('\'') {
                (Tok::OtherLit, after + 1)
            } else {
                // A lifetime or label: `'a`.
                let len = rest[1..]
                    .find(|ch: char| !(ch.is_alphanumeric() || ch == '_'))
                    .map_or(rest.len(), |l| l + 1);
                (Tok::Other('\''), len)
            }
        }
        None => (Tok::Other('\''), 1),
    }
}

fn number(rest: &str) -> (Tok, usize) {
    let bytes = rest.as_bytes();
    let digits = |from: usize| {
        from + bytes[from..]
            .iter()
            .take_while(|b| b.is_ascii_digit() || **b == b'_')
            .count()
    };
    if rest.starts_with("0x") || rest.starts_with("0o") || rest.starts_with("0b") {
        let len = 2 + rest[2..]
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len() - 2);
        return (Tok::OtherLit, len);
    }
    let mut end = digits(0);
    let mut float = false;
    if bytes.get(end) == Some(&b'.') && bytes.get(end + 1).is_some_and(u8::is_ascii_digit) {
        end = digits(end + 1);
        float = true;
    }
    if matches!(bytes.get(end), Some(b'e' | b'E')) {
        let mut e = end + 1;
        if matches!(bytes.get(e), Some(b'+' | b'-')) {
            e += 1;
        }
        if bytes.get(e).is_some_and(u8::is_ascii_digit) {
            end = digits(e);
            float = true;
        }
    }
    let suffix = rest[end..]
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(rest.len() - end);
    let text = rest[..end].replace('_', "");
    if suffix > 0 {
        return (Tok::OtherLit, end + suffix);
    }
    if float {
        (Tok::Float(text), end)
    } else {
        (Tok::Int(text), end)
    }
}

/// The tokens without comments.
pub fn code(tokens: &[Token]) -> Vec<Token> {
    tokens
        .iter()
        .filter(|t| !matches!(t.tok, Tok::Comment(_)))
        .cloned()
        .collect()
}

/// The fragment as one line, without comments: tokens separated by single
/// spaces except where Rust is written tight (`a.b(c, &d)`, `!x`, `|b| b.x`).
pub fn tidy(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    // At the start, after an operator or an opening, an operand comes next,
    // so `!`, `-`, `&`, `*` and `|` there are unary or open closure parameters.
    let mut operand = true;
    let mut glue = true;
    let mut params = false;
    let mut prev: Option<Tok> = None;
    for t in code(&lex(text)) {
        let s = &text[t.start..t.end];
        let mut space = !glue;
        let mut next_glue = false;
        match &t.tok {
            Tok::Close(_) | Tok::Punct("." | "," | ";" | "?" | "::" | ":") => space = false,
            Tok::Open('(' | '[')
                if matches!(prev, Some(Tok::Ident(_) | Tok::Close(_) | Tok::Punct("!"))) =>
            {
                space = false
            }
            Tok::Punct("|") if params => space = false,
            Tok::Punct("!") if matches!(prev, Some(Tok::Ident(_))) => space = false,
            _ => {}
        }
        match &t.tok {
            Tok::Open(_) | Tok::Punct("." | "::") => next_glue = true,
            Tok::Punct("!" | "-" | "&" | "*") if operand => next_glue = true,
            Tok::Punct("|") if operand && !params => {
                params = true;
                next_glue = true;
            }
            Tok::Punct("|") if params => params = false,
            _ => {}
        }
        operand = match &t.tok {
            Tok::Ident(i) => i == "mut" || i == "return",
            Tok::Open(_) | Tok::Punct(_) => !matches!(t.tok, Tok::Punct("?")),
            _ => false,
        } || (matches!(t.tok, Tok::Punct("|")) && !params);
        if matches!(t.tok, Tok::Punct("|")) && params {
            operand = true;
        }
        if space && !out.is_empty() {
            out.push(' ');
        }
        out.push_str(s);
        glue = next_glue;
        prev = Some(t.tok);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lexes_what_leaves_use() {
        let t = lex(r#"ctx.say(/* message */ "hi\n", -3, 0.5, |b| &mut b.x) // end"#);
        let kinds: Vec<&Tok> = t.iter().map(|t| &t.tok).collect();
        assert_eq!(kinds[0], &Tok::Ident("ctx".into()));
        assert_eq!(kinds[4], &Tok::Comment(" message ".into()));
        assert_eq!(kinds[5], &Tok::Str("hi\n".into()));
        assert!(kinds.contains(&&Tok::Float("0.5".into())));
        assert_eq!(kinds.last(), Some(&&Tok::Comment(" end".into())));
    }

    #[test]
    fn tidies_like_source() {
        assert_eq!(tidy("ctx.say( /* m */ \"hi\" )"), "ctx.say(\"hi\")");
        assert_eq!(
            tidy("agent.model_confidence  >  0.7"),
            "agent.model_confidence > 0.7"
        );
        assert_eq!(tidy("!ctx.a && ctx.b"), "!ctx.a && ctx.b");
        assert_eq!(tidy("ctx.go(1, &ctx.x)"), "ctx.go(1, &ctx.x)");
        assert_eq!(tidy("ctx.x = -1"), "ctx.x = -1");
        assert_eq!(tidy("ctx.f(|b| &mut b.x)"), "ctx.f(|b| &mut b.x)");
    }
}
