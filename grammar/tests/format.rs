//! `format` on generated trees with comments in every place the grammar
//! allows one: it keeps each comment exactly once, leaves the tree itself
//! unchanged, and is a fixed point (`format(format(x)) == format(x)`).

use bt_grammar::format;
use proptest::prelude::*;

/// A token of DSL text and whether a comment may follow it (not inside the
/// hook syntax `#[`, which the formatter rebuilds).
type Tokens = Vec<(String, bool)>;

fn toks(parts: &[&str]) -> Tokens {
    parts.iter().map(|p| ((*p).to_owned(), true)).collect()
}

fn leaf() -> impl Strategy<Value = Tokens> {
    prop_oneof![
        Just(toks(&["always_success"])),
        Just(toks(&["always_failure"])),
        Just(toks(&["condition", "(c.ok)"])),
        // A gap inside a Rust fragment, between its arguments.
        Just(toks(&["action", "(c.go(1,", "2))"])),
        Just(toks(&["sleep", "(", "250ms", ")"])),
        Just(toks(&["subtree", "(", "Sub", ")"])),
    ]
}

fn wrap(head: &[&str], children: Vec<Tokens>) -> Tokens {
    let mut out = toks(head);
    out.push(("{".into(), true));
    out.extend(children.into_iter().flatten());
    out.push(("}".into(), true));
    out
}

/// Guards and a label before a node.
fn decorated(node: Tokens, hook: bool, label: bool) -> Tokens {
    let mut out = Vec::new();
    if hook {
        out.push(("#[skip_if(c.x".into(), true));
        out.push((")]".into(), true));
    }
    if label {
        out.extend(toks(&["\"step\"", ":"]));
    }
    out.extend(node);
    out
}

fn node() -> impl Strategy<Value = Tokens> {
    let leaf = (leaf(), any::<bool>(), any::<bool>()).prop_map(|(n, h, l)| decorated(n, h, l));
    leaf.prop_recursive(4, 24, 3, |inner| {
        let children = prop::collection::vec(inner.clone(), 1..4);
        let node = prop_oneof![
            children.clone().prop_map(|c| wrap(&["sequence"], c)),
            children
                .clone()
                .prop_map(|c| wrap(&["reactive_fallback"], c)),
            children
                .clone()
                .prop_map(|c| wrap(&["parallel", "(", "success", "=", "1", ")"], c)),
            inner.clone().prop_map(|c| wrap(&["inverter"], vec![c])),
            inner
                .clone()
                .prop_map(|c| wrap(&["repeat", "(", "3", ")"], vec![c])),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| {
                let mut arms = toks(&["M::A", "=>"]);
                arms.extend(a);
                arms.extend(toks(&["_", "=>"]));
                arms.extend(b);
                wrap(&["switch", "(c.m)"], vec![arms])
            }),
        ];
        (node, any::<bool>(), any::<bool>()).prop_map(|(n, h, l)| decorated(n, h, l))
    })
}

fn tree(name: &'static str) -> impl Strategy<Value = Tokens> {
    (node(), any::<bool>()).prop_map(move |(root, docs)| {
        let mut out = Vec::new();
        if docs {
            // A doc comment ends its line.
            out.push(("/// Docs.\n".into(), true));
        }
        out.extend(toks(&["tree", name, "(", "c", ":", "Ctx", ")", "{"]));
        out.extend(root);
        out.push(("}".into(), true));
        out
    })
}

/// What stands between two tokens: `None` for a space, else a comment in one
/// of its forms.
fn gaps(n: usize) -> impl Strategy<Value = Vec<Option<u8>>> {
    prop::collection::vec(prop::option::weighted(0.3, 0u8..5), n)
}

/// The text with comments, the same text without them, and the comments.
fn render(tokens: &Tokens, gaps: &[Option<u8>]) -> (String, String, Vec<String>) {
    let (mut with, mut without, mut comments) = (String::new(), String::new(), Vec::new());
    for (i, (tok, may)) in tokens.iter().enumerate() {
        with.push_str(tok);
        without.push_str(tok);
        without.push(' ');
        let id = format!("@{i}@");
        let gap = match gaps.get(i).copied().flatten().filter(|_| *may) {
            None => " ".to_owned(),
            Some(0) => format!(" /* {id} */ "),
            Some(1) => format!(" // {id}\n"),
            Some(2) => format!("\n// {id}\n"),
            Some(3) => format!("\n/* {id}\n   more */\n"),
            Some(_) => "\n".to_owned(),
        };
        if gap.contains('@') {
            comments.push(id);
        }
        with.push_str(&gap);
    }
    (with, without, comments)
}

/// The text with every generated comment removed.
fn strip(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(['/']) {
        let (before, after) = rest.split_at(i);
        out.push_str(before);
        if after.starts_with("/* @") {
            let end = after.find("*/").unwrap() + 2;
            rest = &after[end..];
        } else if after.starts_with("// @") {
            let end = after.find('\n').unwrap_or(after.len());
            rest = &after[end..];
        } else {
            out.push('/');
            rest = &after[1..];
        }
    }
    out.push_str(rest);
    out
}

fn file() -> impl Strategy<Value = Tokens> {
    (tree("T"), prop::option::of(tree("Other"))).prop_map(|(a, b)| {
        let mut out = a;
        out.extend(b.unwrap_or_default());
        out.extend(toks(&[
            "tree",
            "Sub",
            "(",
            "c",
            ":",
            "Ctx",
            ")",
            "{",
            "always_success",
            "}",
        ]));
        out
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn comments_survive_formatting_once_and_in_place(
        (tokens, gaps) in file().prop_flat_map(|t| { let n = t.len(); (Just(t), gaps(n)) })
    ) {
        let (text, bare, comments) = render(&tokens, &gaps);
        let once = format(&text).map_err(|e| TestCaseError::fail(format!("{e:?}\n{text}")))?;
        let twice = format(&once).map_err(|e| TestCaseError::fail(format!("{e:?}\n{once}")))?;
        prop_assert_eq!(&twice, &once, "not a fixed point; input:\n{}", text);
        for id in &comments {
            prop_assert_eq!(once.matches(id.as_str()).count(), 1, "comment {} in:\n{}\nfrom:\n{}", id, once, text);
        }
        prop_assert_eq!(once.matches('@').count(), 2 * comments.len());
        // The tree is what it was: without its comments, the formatted text
        // lays out as the bare text does.
        prop_assert_eq!(format(&strip(&once)).unwrap(), format(&bare).unwrap());
    }
}
