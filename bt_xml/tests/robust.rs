//! Import never panics: fixtures with bytes deleted, duplicated and swapped
//! and attributes changed, and random trees of BT.CPP's nodes, give `Ok` or
//! errors. Whatever imports also parses as DSL and exports without panicking.
//! `PROPTEST_CASES=100000` for a long run.

use proptest::prelude::*;

fn fixtures() -> Vec<String> {
    files("tests/xml")
}

/// The DSL fixtures: hand-written and generated.
fn dsl() -> Vec<String> {
    let mut out = files("tests/bt");
    out.extend(
        files("tests/generated")
            .into_iter()
            .filter(|t| t.contains("tree ")),
    );
    out
}

fn files(dir: &str) -> Vec<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut out: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
        .collect();
    out.sort();
    out
}

/// Values an attribute may be changed to: each is meaningful somewhere.
const VALUES: &[&str] = &[
    "",
    "{x}",
    "{=}",
    "-1",
    "0",
    "3",
    "1.5",
    "true",
    "maybe",
    "{",
    "a ? b : c",
    "x := 1",
    "!x",
    "x == 'y'",
    "count + 1 > 2.5",
    "MainTree",
    "&lt;",
    "{move_goal}",
    "9999999999999999999999",
];

/// Snippets that may be inserted.
const SNIPPETS: &[&str] = &[
    "<Sequence>",
    "</Sequence>",
    "<AlwaysSuccess/>",
    "<SubTree ID=\"MainTree\"/>",
    "<Inverter>",
    "</Inverter>",
    " _skipIf=\"x\"",
    " name=\"n\"",
    " num_cycles=\"2\"",
    "<!-- c -->",
    "<![CDATA[x]]>",
    "<Unknown/>",
    "\"",
    "<",
    ">",
    "<Switch2 variable=\"{m}\" case_1=\"1\" case_2=\"2\">",
    "<Action ID=\"X\" p=\"{q}\"/>",
    "&amp;",
    "\u{e9}",
    "<!-- a\nb -->",
    " type=\"(\"",
    "<BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree>",
];

#[derive(Debug, Clone)]
enum Op {
    Delete(usize, usize),
    Duplicate(usize, usize),
    Swap(usize, usize, usize),
    SetValue(usize, usize),
    Insert(usize, usize),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        (any::<usize>(), 1..40usize).prop_map(|(a, n)| Op::Delete(a, n)),
        (any::<usize>(), 1..80usize).prop_map(|(a, n)| Op::Duplicate(a, n)),
        (any::<usize>(), any::<usize>(), 1..30usize).prop_map(|(a, b, n)| Op::Swap(a, b, n)),
        (any::<usize>(), 0..VALUES.len()).prop_map(|(a, v)| Op::SetValue(a, v)),
        (any::<usize>(), 0..SNIPPETS.len()).prop_map(|(a, s)| Op::Insert(a, s)),
    ]
}

fn apply(text: &str, ops: &[Op]) -> String {
    let mut b = text.as_bytes().to_vec();
    for op in ops {
        if b.is_empty() {
            break;
        }
        let len = b.len();
        match *op {
            Op::Delete(a, n) => {
                let a = a % len;
                b.drain(a..(a + n).min(len));
            }
            Op::Duplicate(a, n) => {
                let a = a % len;
                let piece = b[a..(a + n).min(len)].to_vec();
                b.splice(a..a, piece);
            }
            Op::Swap(x, y, n) => {
                let (x, y) = (x % len, y % len);
                let (lo, hi) = (x.min(y), x.max(y));
                let n = n.min(hi - lo).min(len - hi);
                if n > 0 {
                    let first = b[lo..lo + n].to_vec();
                    let second = b[hi..hi + n].to_vec();
                    b.splice(hi..hi + n, first);
                    b.splice(lo..lo + n, second);
                }
            }
            Op::SetValue(a, v) => {
                // Replace the quoted value that starts after the a-th `="`.
                let text = String::from_utf8_lossy(&b).into_owned();
                let starts: Vec<usize> = text.match_indices("=\"").map(|(i, _)| i + 2).collect();
                if let Some(&s) = starts.get(a % starts.len().max(1))
                    && let Some(e) = text[s..].find('"')
                {
                    b.splice(s..s + e, VALUES[v].bytes());
                }
            }
            Op::Insert(a, s) => {
                let a = a % (len + 1);
                b.splice(a..a, SNIPPETS[s].bytes());
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// Import, and for what imports, parse and export: none of it may panic.
fn check(xml: &str) -> Result<(), TestCaseError> {
    if let Ok(imported) = bt_xml::import(xml) {
        let parsed = bt_grammar::parse(&imported.bt);
        prop_assert!(
            parsed.errors.is_empty(),
            "{xml}\n{}\n{:?}",
            imported.bt,
            parsed.errors
        );
        let _ = bt_xml::export(&parsed.file, &imported.bt);
    }
    Ok(())
}

/// A random tree of BT.CPP nodes, leaves and attributes, as XML.
fn tree() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        Just("<AlwaysSuccess/>".to_owned()),
        Just("<Sleep msec=\"5\"/>".to_owned()),
        (0..VALUES.len())
            .prop_map(|v| format!("<Say message=\"{}\"/>", VALUES[v].replace('"', ""))),
        (0..VALUES.len()).prop_map(|v| format!("<Script code=\"{}\"/>", VALUES[v])),
        (0..VALUES.len()).prop_map(|v| format!("<IsOk _skipIf=\"{}\"/>", VALUES[v])),
        Just("<SubTree ID=\"Other\" x=\"{y}\"/>".to_owned()),
        Just("<Think text=\"{answer}\"/>".to_owned()),
    ];
    leaf.prop_recursive(6, 64, 4, |inner| {
        let names = prop_oneof![
            Just("Sequence"),
            Just("Fallback"),
            Just("ReactiveSequence"),
            Just("Parallel"),
            Just("IfThenElse"),
            Just("WhileDoElse"),
            Just("Inverter"),
            Just("Repeat num_cycles=\"2\""),
            Just("Switch2 variable=\"{m}\" case_1=\"1\" case_2=\"x\""),
            Just("RetryUntilSuccessful num_attempts=\"-1\""),
            Just("Timeout msec=\"10\""),
            Just("Parallel success_count=\"2\""),
        ];
        (names, prop::collection::vec(inner, 0..4)).prop_map(|(name, kids)| {
            let tag = name.split(' ').next().unwrap_or(name);
            format!("<{name}>{}</{tag}>", kids.concat())
        })
    })
}

proptest! {
    #[test]
    fn mutated_fixtures_never_panic(index in 0..64usize, ops in prop::collection::vec(op(), 1..8)) {
        let all = fixtures();
        let xml = apply(&all[index % all.len()], &ops);
        check(&xml)?;
    }

    #[test]
    fn mutated_dsl_never_makes_export_panic(index in 0..64usize, ops in prop::collection::vec(op(), 1..8)) {
        let all = dsl();
        let text = apply(&all[index % all.len()], &ops);
        let parsed = bt_grammar::parse(&text);
        if let Ok(xml) = bt_xml::export(&parsed.file, &text) {
            prop_assert!(roxmltree::Document::parse(&xml).is_ok(), "{text}\n{xml}");
            check(&xml)?;
        }
    }

    #[test]
    fn random_trees_never_panic(main in tree(), other in tree()) {
        let xml = format!(
            "<root BTCPP_format=\"4\"><BehaviorTree ID=\"MainTree\">{main}</BehaviorTree>\
             <BehaviorTree ID=\"Other\">{other}</BehaviorTree><TreeNodesModel>\
             <Action ID=\"Say\"><input_port name=\"message\" type=\"int\"/></Action>\
             <Action ID=\"Think\"><output_port name=\"text\"/></Action><Condition ID=\"IsOk\"/>\
             </TreeNodesModel></root>"
        );
        check(&xml)?;
    }
}
