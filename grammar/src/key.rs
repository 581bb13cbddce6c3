//! Leaf names: the canonical text of a Rust fragment, so that a fragment
//! names the same leaf however it is spaced. A `.bt` file holds the text as
//! the user wrote it (`s.run("a")`); the `bt!` macro hands the grammar its
//! tokens rendered one space apart (`s . run ("a")`). Both lex to the same
//! tokens, and the tokens are printed one way.
//!
//! The lexer is iterative (a flat stream with open and close markers), so
//! no input, however deeply nested, can overflow the stack.

/// A bracket kind.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Delim {
    Paren,
    Bracket,
    Brace,
}

impl Delim {
    fn of(c: char) -> Option<(Delim, bool)> {
        match c {
            '(' => Some((Delim::Paren, true)),
            ')' => Some((Delim::Paren, false)),
            '[' => Some((Delim::Bracket, true)),
            ']' => Some((Delim::Bracket, false)),
            '{' => Some((Delim::Brace, true)),
            '}' => Some((Delim::Brace, false)),
            _ => None,
        }
    }

    fn open(self) -> char {
        match self {
            Delim::Paren => '(',
            Delim::Bracket => '[',
            Delim::Brace => '{',
        }
    }

    fn close(self) -> char {
        match self {
            Delim::Paren => ')',
            Delim::Bracket => ']',
            Delim::Brace => '}',
        }
    }
}

/// One token of the flat stream.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Tok<'a> {
    /// An identifier or keyword, raw identifiers included.
    Word(&'a str),
    /// `'a`, the quote included.
    Lifetime(&'a str),
    /// A literal, verbatim.
    Lit(&'a str),
    /// An operator (one or more punctuation characters) and whether the
    /// text's next character is punctuation too (proc_macro2's `Joint`).
    Punct(&'a str, bool),
    Open(Delim),
    Close(Delim),
}

/// The operators lexed as one token, longest first. `<-` is not one: as
/// two tokens, `a<-b` reads `a < -b`.
const OPERATORS: &[&str] = &[
    "<<=", ">>=", "...", "..=", "::", "->", "=>", "==", "!=", "<=", ">=", "&&", "||", "+=", "-=",
    "*=", "/=", "%=", "^=", "&=", "|=", "<<", ">>", "..",
];

/// The characters proc_macro2 lexes as punctuation.
fn is_punct(c: char) -> bool {
    "~!@#$%^&*-=+|;:,<.>/?'".contains(c)
}

fn ident_start(c: char) -> bool {
    c == '_' || c.is_alphabetic()
}

fn ident_continue(c: char) -> bool {
    c == '_' || c.is_alphanumeric()
}

struct Lexer<'a> {
    text: &'a str,
    at: usize,
}

impl<'a> Lexer<'a> {
    fn rest(&self) -> &'a str {
        &self.text[self.at..]
    }

    fn peek(&self, n: usize) -> Option<char> {
        self.rest().chars().nth(n)
    }

    /// The token from `start` to the current position.
    fn since(&self, start: usize) -> &'a str {
        &self.text[start..self.at]
    }

    fn bump_while(&mut self, f: impl Fn(char) -> bool) {
        let rest = self.rest();
        let n = rest.find(|c: char| !f(c)).unwrap_or(rest.len());
        self.at += n;
    }

    /// Skips whitespace and comments; false at the end of the text.
    fn skip_trivia(&mut self) -> bool {
        loop {
            let rest = self.rest();
            if rest.starts_with("//") {
                self.at += rest.find('\n').unwrap_or(rest.len());
            } else if rest.starts_with("/*") {
                self.block_comment();
            } else if let Some(c) = rest.chars().next().filter(|c| c.is_whitespace()) {
                self.at += c.len_utf8();
            } else {
                return !rest.is_empty();
            }
        }
    }

    /// A block comment, nested ones included; unterminated, it runs to the end.
    fn block_comment(&mut self) {
        let mut depth = 0usize;
        while !self.rest().is_empty() {
            let rest = self.rest();
            if rest.starts_with("/*") {
                depth += 1;
                self.at += 2;
            } else if rest.starts_with("*/") {
                self.at += 2;
                depth -= 1;
                if depth == 0 {
                    return;
                }
            } else {
                self.at += rest.chars().next().map_or(1, char::len_utf8);
            }
        }
    }

    fn next_token(&mut self) -> Option<Tok<'a>> {
        if !self.skip_trivia() {
            return None;
        }
        let start = self.at;
        let c = self.peek(0)?;
        if let Some((delim, open)) = Delim::of(c) {
            self.at += 1;
            return Some(if open {
                Tok::Open(delim)
            } else {
                Tok::Close(delim)
            });
        }
        if let Some(tok) = self.prefixed_literal() {
            return Some(tok);
        }
        if ident_start(c) {
            self.bump_while(ident_continue);
            return Some(Tok::Word(self.since(start)));
        }
        if c.is_ascii_digit() {
            self.number();
            return Some(Tok::Lit(self.since(start)));
        }
        match c {
            '"' => {
                self.at += 1;
                self.quoted('"');
                self.suffix();
                Some(Tok::Lit(self.since(start)))
            }
            '\'' => Some(self.quote()),
            _ => Some(self.punct()),
        }
    }

    /// Literals and identifiers that start with a letter: `b"..."`, `b'x'`,
    /// `c"..."`, raw strings `r#"..."#`, `br".."`, `cr".."`, and raw
    /// identifiers `r#type`.
    fn prefixed_literal(&mut self) -> Option<Tok<'a>> {
        let start = self.at;
        let rest = self.rest();
        let prefix = ["br", "cr", "r", "b", "c"]
            .into_iter()
            .find(|p| rest.starts_with(p))?;
        let after = &rest[prefix.len()..];
        if prefix.ends_with('r') && (after.starts_with('"') || after.starts_with("#\"")) {
            self.at += prefix.len();
            self.raw_string();
        } else if prefix == "r" && after.starts_with('#') && after[1..].starts_with(ident_start) {
            self.at += 2;
            self.bump_while(ident_continue);
            return Some(Tok::Word(self.since(start)));
        } else if matches!(prefix, "b" | "c") && after.starts_with('"') {
            self.at += 2;
            self.quoted('"');
        } else if prefix == "b" && after.starts_with('\'') {
            self.at += 2;
            self.quoted('\'');
        } else {
            return None;
        }
        self.suffix();
        Some(Tok::Lit(self.since(start)))
    }

    /// The rest of a quoted literal, after its opening quote.
    fn quoted(&mut self, quote: char) {
        let mut escaped = false;
        for (i, c) in self.rest().char_indices() {
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == quote {
                self.at += i + 1;
                return;
            }
        }
        self.at = self.text.len();
    }

    /// `#*"..."#*`, at the first `#` or quote.
    fn raw_string(&mut self) {
        let hashes = self.rest().len() - self.rest().trim_start_matches('#').len();
        self.at += hashes + 1;
        let close = format!("\"{}", "#".repeat(hashes));
        match self.rest().find(&close) {
            Some(i) => self.at += i + close.len(),
            None => self.at = self.text.len(),
        }
    }

    /// A literal's suffix (`1u8`, `"a"x`): identifier characters.
    fn suffix(&mut self) {
        self.bump_while(ident_continue);
    }

    /// An integer or float: `1`, `0x1F`, `1_000u32`, `1.5e-3f64`, `1.`; a `.`
    /// followed by `.` or an identifier (`1..2`, `1.max(2)`) is not its.
    fn number(&mut self) {
        let rest = self.rest();
        if rest.starts_with("0x") || rest.starts_with("0o") || rest.starts_with("0b") {
            self.at += 2;
            self.bump_while(ident_continue);
            return;
        }
        self.bump_while(|c| c.is_ascii_digit() || c == '_');
        let after = self.peek(1);
        if self.peek(0) == Some('.') && !after.is_some_and(|c| c == '.' || ident_start(c)) {
            self.at += 1;
            self.bump_while(|c| c.is_ascii_digit() || c == '_');
        }
        if matches!(self.peek(0), Some('e' | 'E')) {
            let signed = matches!(self.peek(1), Some('+' | '-'));
            let digit = self.peek(if signed { 2 } else { 1 });
            if digit.is_some_and(|c| c.is_ascii_digit()) {
                self.at += if signed { 2 } else { 1 };
                self.bump_while(|c| c.is_ascii_digit() || c == '_');
            }
        }
        self.suffix();
    }

    /// At a `'`: a character literal (`'a'`, `'\n'`), or a lifetime (`'a`).
    fn quote(&mut self) -> Tok<'a> {
        let start = self.at;
        let (c1, c2) = (self.peek(1), self.peek(2));
        if c1 == Some('\\') || (c1.is_some() && c2 == Some('\'')) {
            self.at += 1;
            self.quoted('\'');
            self.suffix();
            return Tok::Lit(self.since(start));
        }
        if c1.is_some_and(ident_start) {
            self.at += 1;
            self.bump_while(ident_continue);
            return Tok::Lifetime(self.since(start));
        }
        self.punct()
    }

    /// An operator, or any other single character.
    fn punct(&mut self) -> Tok<'a> {
        let start = self.at;
        let rest = self.rest();
        let op = OPERATORS.iter().find(|op| rest.starts_with(**op));
        self.at += op.map_or_else(
            || rest.chars().next().map_or(1, char::len_utf8),
            |op| op.len(),
        );
        let next = self.rest();
        let joint = !next.starts_with("//")
            && !next.starts_with("/*")
            && next.chars().next().is_some_and(is_punct);
        Tok::Punct(self.since(start), joint)
    }
}

fn lex(text: &str) -> Vec<Tok<'_>> {
    let mut lexer = Lexer { text, at: 0 };
    let mut out = Vec::new();
    while let Some(t) = lexer.next_token() {
        out.push(t);
    }
    out
}

/// The canonical text of a Rust fragment: how leaves are named in a
/// registry of them, so that the text a `.bt` file holds and the text the
/// `bt!` macro renders name the same leaf.
///
/// Comments are dropped, and the tokens are printed with one spacing that
/// reads like rustfmt's: binary operators spaced, paths, fields, calls,
/// unary operators, closures' parameters and generic arguments tight.
///
/// ```
/// use bt_grammar::leaf_key;
/// assert_eq!(leaf_key("s . run (\"a\")"), "s.run(\"a\")");
/// assert_eq!(leaf_key("ctx.x>=3"), "ctx.x >= 3");
/// assert_eq!(leaf_key("Vec :: < u8 > :: new ()"), "Vec::<u8>::new()");
/// assert_eq!(leaf_key("| c | c . x /* field */"), "|c| c.x");
/// ```
pub fn leaf_key(text: &str) -> String {
    let mut printer = Printer::default();
    for tok in lex(text) {
        printer.push(tok);
    }
    printer.out
}

/// What the last token printed at a bracket level was, as spacing sees it.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Prev {
    /// Nothing yet at this level.
    Start,
    /// An operand: a name, literal, closed group, `?`, generic `>`.
    Operand,
    /// A keyword after which an expression starts (`return`, `in`, `mut`).
    Keyword,
    /// A binary operator, `=`, `=>`, `@`.
    Binary,
    /// What the next token is glued to: `.`, `::`, a unary operator, a
    /// macro's `!`, a closure's or generic's opening.
    Glue,
    /// `,` or `;`.
    Separator,
    /// `:`.
    Colon,
    /// The `|` that closes a closure's parameters.
    ClosureEnd,
}

impl Prev {
    /// Whether a token after this one starts an expression, so that `-`,
    /// `!`, `*`, `&` and `|` are prefixes there.
    fn expects_operand(self) -> bool {
        !matches!(self, Prev::Operand)
    }
}

/// One bracket level's state.
#[derive(Clone, Copy, Debug)]
struct Level {
    prev: Prev,
    /// The last token was a word other than a keyword: `!` after it is a
    /// macro's.
    after_word: bool,
    /// The last word looks like a type (`Vec`): `<` after it opens generics.
    after_type: bool,
    /// Open generic `<`s.
    generics: u32,
    /// Inside a closure's parameters.
    closure: bool,
    delim: Option<Delim>,
    /// Nothing printed inside this group yet.
    empty: bool,
}

impl Level {
    fn new(delim: Option<Delim>) -> Self {
        Level {
            prev: Prev::Start,
            after_word: false,
            after_type: false,
            generics: 0,
            closure: false,
            delim,
            empty: true,
        }
    }
}

/// Keywords after which an expression starts, not a call's parentheses.
const KEYWORDS: &[&str] = &[
    "as", "async", "await", "box", "break", "const", "continue", "dyn", "else", "enum", "extern",
    "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref",
    "return", "static", "struct", "trait", "type", "unsafe", "use", "where", "while", "yield",
];

/// A word that names a type by convention: `Vec`, `HashMap`, not `MAX`.
fn looks_like_type(word: &str) -> bool {
    word.starts_with(|c: char| c.is_uppercase()) && word.chars().any(char::is_lowercase)
}

#[derive(Default)]
struct Printer {
    out: String,
    levels: Vec<Level>,
}

impl Printer {
    fn level(&mut self) -> &mut Level {
        if self.levels.is_empty() {
            self.levels.push(Level::new(None));
        }
        let last = self.levels.len() - 1;
        &mut self.levels[last]
    }

    /// Writes `text`, after a space where `space` says.
    fn write(&mut self, space: bool, text: &str) {
        if space && !self.out.is_empty() {
            self.out.push(' ');
        }
        self.out.push_str(text);
    }

    /// The space before an operand-like token (a word, literal, lifetime
    /// or opening bracket), given what came before at this level.
    fn operand_space(level: &Level) -> bool {
        match level.prev {
            Prev::Start | Prev::Glue => level.delim == Some(Delim::Brace) && level.empty,
            _ => true,
        }
    }

    fn push(&mut self, tok: Tok<'_>) {
        match tok {
            Tok::Open(d) => self.open(d),
            Tok::Close(d) => self.close(d),
            Tok::Word(w) => self.word(w),
            Tok::Lifetime(l) => self.operand(l, Prev::Operand),
            Tok::Lit(l) => self.operand(l, Prev::Operand),
            Tok::Punct(op, _) => self.punct(op),
        }
    }

    fn operand(&mut self, text: &str, prev: Prev) {
        let level = *self.level();
        self.write(Self::operand_space(&level), text);
        let level = self.level();
        level.prev = prev;
        level.empty = false;
        level.after_word = false;
        level.after_type = false;
    }

    fn word(&mut self, w: &str) {
        let keyword = KEYWORDS.contains(&w);
        self.operand(
            w,
            if keyword {
                Prev::Keyword
            } else {
                Prev::Operand
            },
        );
        let level = self.level();
        level.after_word = !keyword;
        level.after_type = looks_like_type(w);
    }

    fn open(&mut self, d: Delim) {
        let level = *self.level();
        // A call or index sticks to its callee: `f(a)`, `a[0]`, `f()()`.
        let tight = d != Delim::Brace && level.prev == Prev::Operand;
        let space = match level.prev {
            _ if tight => false,
            Prev::Keyword => true,
            _ => Self::operand_space(&level),
        };
        self.write(space, d.open().encode_utf8(&mut [0; 4]));
        self.level().empty = false;
        self.levels.push(Level::new(Some(d)));
    }

    fn close(&mut self, d: Delim) {
        let inner = self.levels.pop().filter(|l| l.delim.is_some());
        let spaced = inner.is_some_and(|l| l.delim == Some(Delim::Brace) && !l.empty);
        self.write(spaced, d.close().encode_utf8(&mut [0; 4]));
        let level = self.level();
        level.prev = Prev::Operand;
        level.after_word = false;
        level.after_type = false;
    }

    fn punct(&mut self, op: &str) {
        let level = *self.level();
        let (space, prev) = self.punct_spacing(&level, op);
        self.write(space, op);
        let after = self.level();
        after.prev = prev;
        after.empty = false;
        after.after_word = false;
        after.after_type = false;
    }

    /// The space before `op` and what it counts as afterwards; updates the
    /// level's closure and generics state.
    fn punct_spacing(&mut self, level: &Level, op: &str) -> (bool, Prev) {
        let prefix = level.prev.expects_operand();
        let before = Self::operand_space(level);
        match op {
            "." | "::" if level.prev == Prev::Operand || level.prev == Prev::Glue => {
                (false, Prev::Glue)
            }
            "." | "::" => (before, Prev::Glue),
            "?" => (false, Prev::Operand),
            "," | ";" => (false, Prev::Separator),
            ":" => (false, Prev::Colon),
            ".." | "..=" | "..." => {
                let space = matches!(level.prev, Prev::Binary | Prev::Separator | Prev::Keyword)
                    || (level.prev == Prev::Start && before);
                (space, Prev::Glue)
            }
            "!" if level.after_word => (false, Prev::Glue),
            "|" if level.closure => {
                self.level().closure = false;
                (false, Prev::ClosureEnd)
            }
            "|" if prefix => {
                self.level().closure = true;
                (before, Prev::Glue)
            }
            "||" if prefix => (before, Prev::ClosureEnd),
            "<" if prefix || level.after_type => {
                self.level().generics += 1;
                let tight = matches!(level.prev, Prev::Operand | Prev::Glue);
                (before && !tight, Prev::Glue)
            }
            ">" | ">>" if level.generics > 0 => {
                let n = if op == ">>" { 2 } else { 1 };
                let l = self.level();
                l.generics = l.generics.saturating_sub(n);
                (false, Prev::Operand)
            }
            "-" | "!" | "*" | "&" | "&&" if prefix => (before, Prev::Glue),
            "#" | "$" => (before, Prev::Glue),
            _ => (true, Prev::Binary),
        }
    }
}

/// The label compiled trees give an unlabelled fragment (`NodeInfo::label`):
/// its tokens spaced exactly as the code generator spaces them, which
/// differs from [`leaf_key`] in places (`| c | c.x`). An interpreter whose
/// node metadata must match a compiled tree's uses it.
///
/// ```
/// assert_eq!(bt_grammar::leaf_label("s . run (\"a\")"), "s.run(\"a\")");
/// assert_eq!(bt_grammar::leaf_label("!ctx.done&&x"), "!ctx.done && x");
/// ```
pub fn leaf_label(text: &str) -> String {
    let mut out = String::new();
    let mut spacers = vec![Spacer::new()];
    for tok in lex(text) {
        let spacer = spacers.last_mut().expect("the outermost level stays");
        match tok {
            Tok::Open(d) => {
                if spacer.space_before(Kind::Group(d), false) {
                    out.push(' ');
                }
                out.push(d.open());
                if d == Delim::Brace {
                    out.push(' ');
                }
                spacers.push(Spacer::new());
            }
            Tok::Close(d) => {
                if spacers.len() > 1 {
                    spacers.pop();
                }
                if d == Delim::Brace {
                    out.push(' ');
                }
                out.push(d.close());
            }
            Tok::Word(w) | Tok::Lit(w) => spacer.write(Kind::Word, false, w, &mut out),
            Tok::Lifetime(l) => {
                spacer.write(Kind::Punct('\''), true, "'", &mut out);
                spacer.write(Kind::Word, false, &l[1..], &mut out);
            }
            Tok::Punct(op, joint) => {
                let n = op.chars().count();
                for (i, c) in op.chars().enumerate() {
                    let joint = i + 1 < n || joint;
                    spacer.write(Kind::Punct(c), joint, c.encode_utf8(&mut [0; 4]), &mut out);
                }
            }
        }
    }
    out
}

/// A token as the code generator's spacing sees it.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Word,
    Punct(char),
    Group(Delim),
}

#[derive(PartialEq, Clone, Copy)]
enum Was {
    Start,
    Word,
    Op,
}

/// The code generator's label spacing (`bt_codegen`'s `tidy`), token for
/// token: the same state and the same rules, over proc_macro2's view of the
/// tokens (single punctuation characters, `Joint` when punctuation follows).
struct Spacer {
    prev: Was,
    glue: bool,
    path_sep: bool,
    joined: bool,
    range: bool,
}

impl Spacer {
    fn new() -> Self {
        Spacer {
            prev: Was::Start,
            glue: true,
            path_sep: false,
            joined: false,
            range: false,
        }
    }

    fn write(&mut self, kind: Kind, joint: bool, text: &str, out: &mut String) {
        if self.space_before(kind, joint) {
            out.push(' ');
        }
        out.push_str(text);
    }

    fn space_before(&mut self, kind: Kind, joint: bool) -> bool {
        let (space, next_glue, next_prev) = match kind {
            Kind::Punct(c) => self.punct(c, joint),
            Kind::Group(d) if d != Delim::Brace => {
                (!self.glue && self.prev != Was::Word, false, Was::Word)
            }
            _ => (!self.glue, false, Was::Word),
        };
        self.joined = matches!(kind, Kind::Punct(_)) && joint;
        self.glue = next_glue;
        self.prev = next_prev;
        space
    }

    fn punct(&mut self, c: char, joint: bool) -> (bool, bool, Was) {
        if !self.joined {
            self.range = c == '.';
        }
        if self.joined && c != ':' {
            (false, joint || self.range, Was::Op)
        } else if c == ':' && (joint || self.path_sep) {
            let second = self.path_sep;
            self.path_sep = joint;
            (false, second || joint, Was::Op)
        } else if matches!(c, '.' | ',' | ';' | '?' | ':') {
            (
                c == '.' && !self.glue && self.prev == Was::Op,
                c == '.',
                if c == '?' { Was::Word } else { Was::Op },
            )
        } else if matches!(c, '!' | '&' | '-' | '*') && self.prev != Was::Word {
            (!self.glue, true, Was::Op)
        } else {
            (!self.glue, joint, Was::Op)
        }
    }
}

/// The name of the type a `task`, `control` or `decorator` fragment builds,
/// read off its text as the code generator reads it: the last segment of
/// `Type` or `path::Type`, of `Type { .. }`, or of `Type::constructor(..)`
/// without the constructor; generic arguments are left out. `None` for any
/// other expression (`make()`, `T::new().with(1)`).
///
/// ```
/// use bt_grammar::leaf_type;
/// assert_eq!(leaf_type("Program::new(&[1, 2])").as_deref(), Some("Program"));
/// assert_eq!(leaf_type("nav::RateController::<f32> { hz: 1.0 }").as_deref(), Some("RateController"));
/// assert_eq!(leaf_type("make()"), None);
/// ```
pub fn leaf_type(text: &str) -> Option<String> {
    let toks = lex(text);
    let (segments, rest) = path_prefix(&toks)?;
    // Whether `rest` is exactly one bracketed group.
    let one_group = || {
        let mut depth = 0usize;
        for (i, t) in rest.iter().enumerate() {
            match t {
                Tok::Open(_) => depth += 1,
                Tok::Close(_) => depth = depth.saturating_sub(1),
                _ => {}
            }
            if depth == 0 {
                return i + 1 == rest.len();
            }
        }
        false
    };
    let name = match rest.first() {
        None => segments.last()?,
        Some(Tok::Open(Delim::Brace)) if one_group() => segments.last()?,
        Some(Tok::Open(Delim::Paren)) if segments.len() > 1 && one_group() => {
            &segments[segments.len() - 2]
        }
        _ => return None,
    };
    Some((*name).to_owned())
}

/// The leading path of `toks`: its segments' names (generic arguments
/// skipped) and the tokens after it.
fn path_prefix<'t, 'a>(toks: &'t [Tok<'a>]) -> Option<(Vec<&'a str>, &'t [Tok<'a>])> {
    let is_sep = |at: usize| matches!(toks.get(at), Some(Tok::Punct("::", _)));
    let mut at = usize::from(is_sep(0));
    let mut segments = Vec::new();
    loop {
        let Some(Tok::Word(w)) = toks.get(at) else {
            return None;
        };
        segments.push(*w);
        at = skip_generics(toks, at + 1);
        if !is_sep(at) {
            break;
        }
        at += 1;
        let past = skip_generics(toks, at);
        if past != at {
            at = past;
            if !is_sep(at) {
                break;
            }
            at += 1;
        }
    }
    Some((segments, &toks[at..]))
}

/// Past the `<..>` at `at`; `at` when there is none there.
fn skip_generics(toks: &[Tok<'_>], at: usize) -> usize {
    if !matches!(toks.get(at), Some(Tok::Punct("<", _))) {
        return at;
    }
    let mut depth = 0i64;
    for (i, t) in toks.iter().enumerate().skip(at) {
        match t {
            Tok::Punct("<", _) => depth += 1,
            Tok::Punct("<<", _) => depth += 2,
            Tok::Punct(">", _) => depth -= 1,
            Tok::Punct(">>", _) => depth -= 2,
            _ => {}
        }
        if depth <= 0 {
            return i + 1;
        }
    }
    toks.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each fragment as a `.bt` file holds it, as the `bt!` macro renders
    /// its tokens (one space apart, none after joint punctuation), and the
    /// key both must give.
    const CASES: &[(&str, &str, &str)] = &[
        ("s.run(\"a\")", "s . run (\"a\")", "s.run(\"a\")"),
        ("Wait::ms(500)", "Wait :: ms (500)", "Wait::ms(500)"),
        ("ctx.x>=3", "ctx . x >= 3", "ctx.x >= 3"),
        ("!ctx.done", "! ctx . done", "!ctx.done"),
        ("-1", "- 1", "-1"),
        ("a&&b", "a && b", "a && b"),
        ("f(a,b)", "f (a , b)", "f(a, b)"),
        (
            "Vec::<u8>::new()",
            "Vec ::< u8 >:: new ()",
            "Vec::<u8>::new()",
        ),
        ("|c| c.x", "| c | c . x", "|c| c.x"),
        (
            "|c: &mut Ctx| c.x += 1",
            "| c : & mut Ctx | c . x += 1",
            "|c: &mut Ctx| c.x += 1",
        ),
        ("|| go()", "|| go ()", "|| go()"),
        (
            "move |a, b| a + b",
            "move | a , b | a + b",
            "move |a, b| a + b",
        ),
        ("x.0.1", "x . 0.1", "x.0.1"),
        ("a[0] * -b", "a [0] * - b", "a[0] * -b"),
        ("*ctx.count -= 1", "* ctx . count -= 1", "*ctx.count -= 1"),
        ("&self.items[..]", "& self . items [..]", "&self.items[..]"),
        ("0..=10", "0 ..= 10", "0..=10"),
        ("(1..n).len()", "(1 .. n) . len ()", "(1..n).len()"),
        ("vec![1, 2]", "vec ! [1 , 2]", "vec![1, 2]"),
        (
            "matches!(m, Mode::A | Mode::B)",
            "matches ! (m , Mode :: A | Mode :: B)",
            "matches!(m, Mode::A | Mode::B)",
        ),
        ("x?.y()?", "x ? . y () ?", "x?.y()?"),
        (
            "Point { x: 1, ..p }",
            "Point { x : 1 , .. p }",
            "Point { x: 1, ..p }",
        ),
        (
            "HashMap::<K, Vec<V>>::new()",
            "HashMap ::< K , Vec < V >>:: new ()",
            "HashMap::<K, Vec<V>>::new()",
        ),
        ("<T as Tr>::f()", "< T as Tr >:: f ()", "<T as Tr>::f()"),
        ("a < b && c > d", "a < b && c > d", "a < b && c > d"),
        (
            "if a { 1 } else { 2 }",
            "if a { 1 } else { 2 }",
            "if a { 1 } else { 2 }",
        ),
        (
            "match m { _ => {} }",
            "match m { _ => { } }",
            "match m { _ => {} }",
        ),
        (
            "x as u8 == 'a' as u8",
            "x as u8 == 'a' as u8",
            "x as u8 == 'a' as u8",
        ),
        (
            "s.name == r#\"a\"b\"#",
            "s . name == r#\"a\"b\"#",
            "s.name == r#\"a\"b\"#",
        ),
        (
            "b\"xy\".len() > b'x' as usize",
            "b\"xy\" . len () > b'x' as usize",
            "b\"xy\".len() > b'x' as usize",
        ),
        ("f::<'a>(&'a x)", "f ::< 'a > (& 'a x)", "f::<'a>(&'a x)"),
        ("1.5e-3f64 + 2.", "1.5e-3f64 + 2.", "1.5e-3f64 + 2."),
        ("0xFF_u8 & mask", "0xFF_u8 & mask", "0xFF_u8 & mask"),
        ("r#type.len()", "r#type . len ()", "r#type.len()"),
        ("c\"hi\"", "c\"hi\"", "c\"hi\""),
        ("!!a || !b", "! ! a || ! b", "!!a || !b"),
        ("&&x", "&& x", "&&x"),
        (
            "Mode::Rescue { urgent } if urgent",
            "Mode :: Rescue { urgent } if urgent",
            "Mode::Rescue { urgent } if urgent",
        ),
        ("Some(n) if n > 3", "Some (n) if n > 3", "Some(n) if n > 3"),
        ("x @ 1..=5", "x @ 1 ..= 5", "x @ 1..=5"),
        ("[a, ..]", "[a , ..]", "[a, ..]"),
        ("\"go\"", "\"go\"", "\"go\""),
        ("_", "_", "_"),
        ("return x", "return x", "return x"),
        ("a = (b, c)", "a = (b , c)", "a = (b, c)"),
    ];

    #[test]
    fn both_renderings_give_the_key() {
        for (written, rendered, key) in CASES {
            assert_eq!(leaf_key(written), *key, "as written: {written}");
            assert_eq!(
                leaf_key(rendered),
                *key,
                "as the macro renders it: {rendered}"
            );
        }
    }

    #[test]
    fn keys_are_fixed_points() {
        for (_, _, key) in CASES {
            assert_eq!(leaf_key(key), *key);
        }
    }

    #[test]
    fn comments_and_layout_do_not_count() {
        let spread = "s . run ( // the leaf\n \"a\" /* its /* nested */ name */ )";
        assert_eq!(leaf_key(spread), "s.run(\"a\")");
        assert_eq!(leaf_key("  a\n\t+\tb  "), "a + b");
        assert_eq!(leaf_key(""), "");
    }

    #[test]
    fn broken_text_still_has_a_key() {
        for text in [
            "(",
            ")",
            "a)b(",
            "\"open",
            "r#\"open",
            "'",
            "a /* open",
            "€ x",
            "(((((((",
        ] {
            let key = leaf_key(text);
            assert_eq!(leaf_key(&key), key, "{text}");
        }
        let deep = "(".repeat(100_000);
        assert_eq!(leaf_key(&deep), deep);
    }

    #[test]
    fn literals_keep_their_text() {
        for lit in [
            "\"a \\\" b\"",
            "'\\n'",
            "'\\''",
            "br#\"x\"#",
            "1_000u32",
            "1e10",
            "b'\\x7f'",
        ] {
            assert_eq!(leaf_key(lit), lit);
            assert_eq!(lex(lit).len(), 1, "{lit}");
        }
        assert_eq!(lex("'a"), [Tok::Lifetime("'a")]);
        assert_eq!(lex("1..2").len(), 3);
        assert_eq!(lex("1.max(2)").len(), 6);
    }

    /// The code generator's labels (its `tidy`), which `leaf_label` follows.
    #[test]
    fn labels_space_as_the_code_generator_does() {
        for (text, label) in [
            ("agent.explore(Mode::Solo)", "agent.explore(Mode::Solo)"),
            (
                "agent.model_confidence > 0.7",
                "agent.model_confidence > 0.7",
            ),
            ("!a.ready && b[0]", "!a.ready && b[0]"),
            ("a.go(1, &x)", "a.go(1, &x)"),
            // Lexed text marks `?` joint before `.`, unlike `quote!`.
            ("a.b()?.c", "a.b()?. c"),
            ("Vec::<u8>::new()", "Vec::< u8 >::new()"),
            ("|c| c.x", "| c | c.x"),
            ("a<-b", "a <- b"),
            ("f::<'a>()", "f::<'a > ()"),
            ("x == 'a'", "x == 'a'"),
            ("Mood::Angry | Mood::Calm", "Mood::Angry | Mood::Calm"),
            (
                "Mode::Rescue { urgent } if urgent",
                "Mode::Rescue { urgent } if urgent",
            ),
            ("Some(n) if n > 3", "Some(n) if n > 3"),
            ("1..=3", "1..=3"),
            ("(0, _)", "(0, _)"),
            ("x @ 1..=5", "x @ 1..=5"),
            ("-1", "-1"),
            ("&[a, ..]", "&[a, ..]"),
            ("Point { x, .. }", "Point { x, .. }"),
            ("a..b", "a..b"),
            ("\"go\"", "\"go\""),
            ("_", "_"),
            ("s . run (\"a\")", "s.run(\"a\")"),
        ] {
            assert_eq!(leaf_label(text), label, "{text}");
        }
    }

    #[test]
    fn types_read_off_constructors() {
        for (text, ty) in [
            ("Program::new(&[&[Tick(2)], &[]])", Some("Program")),
            ("Twice", Some("Twice")),
            ("nav::RateController::hz(10.0)", Some("RateController")),
            ("Wait { duration: d }", Some("Wait")),
            ("B::<T>::new()", Some("B")),
            ("::a::B::new()", Some("B")),
            ("Foo(1)", None),
            ("make()", None),
            ("T::new().with(1)", None),
            ("1 + 2", None),
        ] {
            assert_eq!(leaf_type(text).as_deref(), ty, "{text}");
        }
    }
}
