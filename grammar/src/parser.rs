//! Parses DSL text with the pest grammar into a raw syntax tree, and turns
//! pest's errors into messages that name what was expected.

use crate::{Error, Fragment, Ident, Label, Span};
use pest::Parser as _;
use pest::iterators::Pair;

/// The parts of a rule that `bt.pest` makes mandatory. The parser reads
/// pest's pairs by position, and pest only produces a pair for a rule that
/// matched whole, so a missing part means the parser and the grammar
/// disagree: a bug here, never a user's mistake. This is the one place the
/// parser may panic; bt_codegen's property tests feed it random input to
/// keep it unreachable.
trait Required<T> {
    fn required(self, what: &'static str) -> T;
}

impl<T> Required<T> for Option<T> {
    #[track_caller]
    fn required(self, what: &'static str) -> T {
        match self {
            Some(part) => part,
            None => panic!("bt.pest guarantees that {what}; the parser disagrees with it"),
        }
    }
}

#[derive(pest_derive::Parser)]
#[grammar = "bt.pest"]
struct Grammar;

/// A tree as written, before validation gives its nodes their meaning.
#[derive(Clone, Debug)]
pub(crate) struct RawTree {
    pub docs: Vec<crate::Doc>,
    pub vis: Option<Span>,
    pub name: Ident,
    pub binding: Ident,
    pub context: Span,
    pub generics: Option<Span>,
    pub where_clause: Option<Span>,
    pub body: Vec<RawNode>,
    pub body_span: Span,
    /// `#[allow(..)]` before the tree.
    pub hooks: Vec<RawHook>,
    pub span: Span,
}

/// A node as written: a keyword with whatever shape followed it.
#[derive(Clone, Debug)]
pub(crate) struct RawNode {
    pub docs: Vec<crate::Doc>,
    pub hooks: Vec<RawHook>,
    pub label: Option<Label>,
    pub keyword: Ident,
    pub form: Form,
    pub children: Option<(Vec<RawNode>, Span)>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub(crate) struct RawHook {
    pub name: Ident,
    pub expr: Option<Fragment>,
    /// The expression's text: the lint names of `#[allow(..)]`.
    pub text: String,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub(crate) enum Form {
    /// `condition(..)`, `action(..)`, `task(..)`.
    Leaf(Fragment),
    /// `subtree(PATH[, PLACE])`.
    Subtree {
        tree: Ident,
        place: Option<Fragment>,
    },
    /// `switch(EXPR) { PATTERN => NODE ... }`.
    Switch {
        expr: Fragment,
        arms: Vec<(Span, RawNode)>,
    },
    /// Any other keyword, with parameters or a Rust group if it had them.
    Branch(Option<Args>),
}

#[derive(Clone, Debug)]
pub(crate) enum Args {
    Params(Vec<Param>, Span),
    Rust(Fragment),
}

#[derive(Clone, Debug)]
pub(crate) struct Param {
    pub name: Option<Ident>,
    pub value: Value,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub(crate) enum Value {
    Integer(i64),
    Duration { millis: u64 },
    Word(String),
}

impl Value {
    /// A catalogue default, which is written as the DSL writes a value.
    pub(crate) fn from_default(text: &str) -> Value {
        match text.parse() {
            Ok(i) => Value::Integer(i),
            Err(_) if text.starts_with(|c: char| c.is_ascii_digit()) => duration(text),
            Err(_) => Value::Word(text.to_owned()),
        }
    }
}

fn span(pair: &Pair<'_, Rule>) -> Span {
    let s = pair.as_span();
    Span::new(s.start(), s.end())
}

/// A pair's span without the whitespace pest may have consumed after it.
fn tight(pair: &Pair<'_, Rule>) -> Span {
    let s = span(pair);
    let trail = pair.as_str().len() - pair.as_str().trim_end().len();
    Span::new(s.start, s.end - trail)
}

fn ident(pair: Pair<'_, Rule>) -> Ident {
    Ident {
        text: pair.as_str().trim().to_owned(),
        span: span(&pair),
    }
}

/// Parses `text` into raw trees, or reports the first syntax error.
pub(crate) fn parse_raw(text: &str) -> Result<Vec<RawTree>, Error> {
    let mut pairs = Grammar::parse(Rule::file, text).map_err(|e| syntax_error(text, e))?;
    let file = pairs.next().required("a file is one pair");
    Ok(file
        .into_inner()
        .filter(|p| p.as_rule() == Rule::tree)
        .map(raw_tree)
        .collect())
}

fn raw_tree(pair: Pair<'_, Rule>) -> RawTree {
    let whole = tight(&pair);
    let mut docs = Vec::new();
    let mut vis = None;
    let mut name = None;
    let mut binding = None;
    let mut context = Span::default();
    let (mut generics, mut where_clause) = (None, None);
    let mut body = Vec::new();
    let mut hooks = Vec::new();
    let mut body_start = None;
    for p in pair.into_inner() {
        match p.as_rule() {
            Rule::doc_attr | Rule::doc_comment => docs.push(doc(p)),
            Rule::hook => hooks.push(raw_hook(p)),
            Rule::visibility => vis = Some(span(&p)),
            Rule::tree_name => name = Some(ident(p)),
            Rule::binding => binding = Some(ident(p)),
            Rule::context_type => context = trimmed(text_span(&p)),
            Rule::generics => generics = Some(span(&p)),
            Rule::where_clause => where_clause = Some(trimmed(text_span(&p))),
            Rule::node => {
                body_start.get_or_insert(span(&p).start);
                body.push(raw_node(p));
            }
            _ => {}
        }
    }
    let name = name.required("a tree has a name");
    let body_span = Span::new(body_start.unwrap_or(context.end), whole.end);
    RawTree {
        docs,
        vis,
        name,
        binding: binding.required("a tree has a binding"),
        context,
        generics,
        where_clause,
        body,
        body_span,
        hooks,
        span: whole,
    }
}

fn text_span(pair: &Pair<'_, Rule>) -> (Span, String) {
    (span(pair), pair.as_str().to_owned())
}

/// Drops the whitespace an atomic capture may end with.
fn trimmed((s, text): (Span, String)) -> Span {
    let lead = text.len() - text.trim_start().len();
    let trail = text.len() - text.trim_end().len();
    if lead + trail >= text.len() {
        return Span::new(
            s.start + lead.min(text.len()),
            s.start + lead.min(text.len()),
        );
    }
    Span::new(s.start + lead, s.end - trail)
}

fn doc(pair: Pair<'_, Rule>) -> crate::Doc {
    let s = span(&pair);
    let text = match pair.as_rule() {
        Rule::doc_attr => {
            let lit = pair
                .into_inner()
                .next()
                .required("doc attribute has a string");
            match lit.as_rule() {
                Rule::raw_str => raw(lit.as_str()),
                _ => unescape(lit.as_str()),
            }
        }
        _ => {
            let t = pair.into_inner().next().map(|p| p.as_str()).unwrap_or("");
            t.trim_end_matches('\r').to_owned()
        }
    };
    crate::Doc { text, span: s }
}

fn raw_node(pair: Pair<'_, Rule>) -> RawNode {
    let mut docs = Vec::new();
    let mut hooks = Vec::new();
    let mut label = None;
    let mut body = None;
    for p in pair.into_inner() {
        match p.as_rule() {
            Rule::doc_attr | Rule::doc_comment => docs.push(doc(p)),
            Rule::hook => hooks.push(raw_hook(p)),
            Rule::label => {
                let lit = p.into_inner().next().required("label has a string");
                label = Some(Label {
                    text: unescape(lit.as_str()),
                    span: span(&lit),
                });
            }
            Rule::leaf | Rule::subtree | Rule::switch | Rule::branch => body = Some(p),
            _ => {}
        }
    }
    let body = body.required("a node has a body");
    let whole = tight(&body);
    let rule = body.as_rule();
    let mut inner = body.into_inner();
    let keyword = ident(inner.next().required("a node starts with a keyword"));
    let mut children = None;
    let mut parts = Vec::new();
    for p in inner {
        if p.as_rule() == Rule::children {
            let s = span(&p);
            children = Some((p.into_inner().map(raw_node).collect(), s));
        } else {
            parts.push(p);
        }
    }
    RawNode {
        docs,
        hooks,
        label,
        keyword,
        form: form(rule, whole, parts),
        children,
        span: whole,
    }
}

/// What follows a node's keyword, apart from its children; `rule` is the
/// shape the grammar matched and `whole` the node's text.
fn form(rule: Rule, whole: Span, parts: Vec<Pair<'_, Rule>>) -> Form {
    let mut parts = parts.into_iter();
    match rule {
        Rule::leaf => {
            let whole = Fragment {
                inner: whole,
                outer: whole,
            };
            let expr = parts.find(|p| p.as_rule() == Rule::rust_group);
            Form::Leaf(expr.map_or(whole, fragment))
        }
        Rule::subtree => subtree_form(parts),
        Rule::switch => switch_form(parts),
        _ => Form::Branch(
            parts
                .filter_map(|p| match p.as_rule() {
                    Rule::params => Some(params(p)),
                    Rule::rust_group => Some(Args::Rust(fragment(p))),
                    _ => None,
                })
                .last(),
        ),
    }
}

/// `subtree(PATH[, PLACE])`.
fn subtree_form<'a>(parts: impl Iterator<Item = Pair<'a, Rule>>) -> Form {
    let mut tree = None;
    let mut place = None;
    for p in parts {
        match p.as_rule() {
            Rule::tree_path => {
                // Rendered tokens space the path out: `trees :: Count`.
                let span = span(&p);
                let text = p.as_str().split_whitespace().collect();
                tree = Some(Ident { text, span });
            }
            Rule::place => {
                let inner = trimmed(text_span(&p));
                place = Some(Fragment {
                    inner,
                    outer: inner,
                });
            }
            _ => {}
        }
    }
    Form::Subtree {
        tree: tree.required("subtree has a name"),
        place,
    }
}

/// `switch(EXPR) { PATTERN => NODE ... }`.
fn switch_form<'a>(parts: impl Iterator<Item = Pair<'a, Rule>>) -> Form {
    let mut expr = None;
    let mut arms = Vec::new();
    for p in parts {
        match p.as_rule() {
            Rule::rust_group => expr = Some(fragment(p)),
            Rule::arm => {
                let mut parts = p.into_inner();
                let pattern = parts.next().required("an arm has a pattern");
                let node = parts.next().required("an arm has a node");
                arms.push((trimmed(text_span(&pattern)), raw_node(node)));
            }
            _ => {}
        }
    }
    let expr = expr.required("switch has an expression");
    Form::Switch { expr, arms }
}

fn raw_hook(pair: Pair<'_, Rule>) -> RawHook {
    let s = tight(&pair);
    let mut inner = pair.into_inner();
    let name = ident(inner.next().required("a hook has a name"));
    let group = inner.next();
    let text = group.as_ref().map_or("", |g| g.as_str());
    let text = text
        .strip_prefix('(')
        .and_then(|t| t.strip_suffix(')'))
        .unwrap_or(text)
        .to_owned();
    let expr = group.map(fragment);
    RawHook {
        name,
        expr,
        text,
        span: s,
    }
}

fn fragment(pair: Pair<'_, Rule>) -> Fragment {
    let outer = span(&pair);
    let text = pair.into_inner().next().map(|p| text_span(&p));
    let inner = match text {
        Some(t) => trimmed(t),
        None => Span::new(outer.start + 1, outer.start + 1),
    };
    Fragment { inner, outer }
}

fn params(pair: Pair<'_, Rule>) -> Args {
    let s = span(&pair);
    let list = pair
        .into_inner()
        .map(|p| {
            let ps = span(&p);
            let mut name = None;
            let mut value = Value::Word(String::new());
            for q in p.into_inner() {
                match q.as_rule() {
                    Rule::param_name => name = Some(ident(q)),
                    Rule::integer => {
                        let digits: String =
                            q.as_str().chars().filter(|c| !c.is_whitespace()).collect();
                        value = Value::Integer(digits.parse().unwrap_or(i64::MAX));
                    }
                    Rule::duration => value = duration(q.as_str()),
                    _ => value = Value::Word(q.as_str().to_owned()),
                }
            }
            Param {
                name,
                value,
                span: ps,
            }
        })
        .collect();
    Args::Params(list, s)
}

fn duration(text: &str) -> Value {
    let digits: String = text.chars().take_while(char::is_ascii_digit).collect();
    let n: u64 = digits.parse().unwrap_or(u64::MAX);
    let millis = match &text[digits.len()..] {
        "ms" => n,
        "s" => n.saturating_mul(1_000),
        _ => n.saturating_mul(60_000),
    };
    Value::Duration { millis }
}

/// The value of a raw string literal: `r#"..."#`.
fn raw(lit: &str) -> String {
    let hashes = lit[1..].chars().take_while(|&c| c == '#').count();
    lit[2 + hashes..lit.len() - 1 - hashes].to_owned()
}

/// The value of a Rust string literal's text, quotes included.
pub(crate) fn unescape(lit: &str) -> String {
    let body = lit
        .strip_prefix('"')
        .and_then(|s| s.strip_suffix('"'))
        .unwrap_or(lit);
    let mut out = String::with_capacity(body.len());
    let mut chars = body.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('0') => out.push('\0'),
            Some('u') => {
                let code: String = chars.by_ref().skip(1).take_while(|&c| c != '}').collect();
                out.extend(u32::from_str_radix(&code, 16).ok().and_then(char::from_u32));
            }
            Some('x') => {
                let code: String = chars.by_ref().take(2).collect();
                out.extend(u8::from_str_radix(&code, 16).ok().map(char::from));
            }
            Some('\n') => {
                while chars.peek().is_some_and(|c| c.is_whitespace()) {
                    chars.next();
                }
            }
            Some(other) => out.push(other),
            None => {}
        }
    }
    out
}

/// Words a user knows for what pest expected.
fn describe(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::tree | Rule::kw_tree => "a tree such as `tree Name(ctx: Context) { ... }`",
        Rule::tree_name => "the tree's name",
        Rule::binding => "the context's name, as in `tree Name(ctx: Context)`",
        Rule::node | Rule::leaf | Rule::branch | Rule::subtree | Rule::keyword | Rule::leaf_kw => {
            "a node such as `sequence { ... }` or `action(...)`"
        }
        Rule::label => "a label such as `\"text\": node`",
        // The closing `}` is a literal, never among pest's positives:
        // `closing_expected` names it.
        Rule::children => "`{` and the node's children",
        Rule::params => "parameters in parentheses",
        Rule::param | Rule::param_name => "a parameter",
        Rule::duration | Rule::integer | Rule::word => "a parameter value",
        Rule::rust_group => "a Rust expression in parentheses",
        Rule::tree_path => "the name of a tree",
        Rule::hook | Rule::hook_name | Rule::doc_attr => "an attribute such as `#[on_halted(...)]`",
        Rule::EOI => "the end of the input",
        Rule::visibility => "a visibility such as `pub`",
        _ => return None,
    })
}

fn syntax_error(text: &str, e: pest::error::Error<Rule>) -> Error {
    use pest::error::{ErrorVariant, InputLocation};
    let at = match e.location {
        InputLocation::Pos(p) | InputLocation::Span((p, _)) => p,
    };
    let token = token_at(text, at);
    let found = if token.start == token.end {
        "the end of the input".to_owned()
    } else {
        format!("`{}`", token.text(text))
    };
    let mut expected: Vec<&str> = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            positives.iter().filter_map(|r| describe(*r)).collect()
        }
        ErrorVariant::CustomError { .. } => Vec::new(),
    };
    expected.dedup();
    let closing = closing_expected(text, at);
    if let Some(close) = closing {
        expected.push(close);
    }
    expected.sort_unstable();
    expected.dedup();
    let message = match expected.as_slice() {
        [] if closing_expected(text, at).is_none() => {
            format!("expected a tree such as `tree Name(ctx: Context) {{ ... }}`, found {found}")
        }
        [] => format!("unexpected {found}"),
        [one] => format!("expected {one}, found {found}"),
        [rest @ .., last] => format!("expected {} or {last}, found {found}", rest.join(", ")),
    };
    let error = Error::new(token, message);
    // The seed's Python and most BT libraries separate children with commas.
    match token.text(text) {
        "," => error.with_help("children follow each other without commas"),
        ":" => error.with_help("a label is a string literal, as in `\"label\": action(...)`"),
        _ => error,
    }
}

/// pest does not list literal strings among its positives; name the closing
/// delimiter the position is inside, since that is the usual fix.
fn closing_expected(text: &str, at: usize) -> Option<&'static str> {
    let mut stack = Vec::new();
    let mut chars = text[..at.min(text.len())].char_indices().peekable();
    let mut in_str = false;
    while let Some((_, c)) = chars.next() {
        match c {
            '\\' if in_str => {
                chars.next();
            }
            '"' => in_str = !in_str,
            '{' | '(' | '[' if !in_str => stack.push(c),
            '}' | ')' | ']' if !in_str => {
                stack.pop();
            }
            _ => {}
        }
    }
    match stack.last()? {
        '{' => Some("`}`"),
        '(' => Some("`)`"),
        _ => Some("`]`"),
    }
}

/// The span of the token that starts at or after `at`.
fn token_at(text: &str, at: usize) -> Span {
    let start = text[at.min(text.len())..]
        .char_indices()
        .find(|(_, c)| !c.is_whitespace())
        .map_or(text.len(), |(i, _)| at + i);
    let rest = &text[start..];
    let len = match rest.chars().next() {
        None => 0,
        Some(c) if c.is_alphanumeric() || c == '_' => rest
            .char_indices()
            .find(|(_, c)| !(c.is_alphanumeric() || *c == '_'))
            .map_or(rest.len(), |(i, _)| i),
        Some(c) => c.len_utf8(),
    };
    Span::new(start, start + len)
}
