//! The differential test: every tree of the corpus (compiled ahead of time
//! by the build script) is loaded by the interpreter from the same text,
//! and both are driven over identical scripts, with random halts, clock
//! advances and selector values, comparing every status, call, halt and
//! observer event. The first disagreement of a tree is printed with the
//! text, the seeds, the step and both engines' last steps.

use bt_differential::generate::{generate, mix};
use bt_differential::{Disagreement, Driver, Tally, Twin, registry};
use bt_dynamic::DynTree;
use std::collections::BTreeSet;

/// A tree of the corpus.
struct Entry {
    seed: u64,
    nodes: usize,
    text: &'static str,
    make: fn() -> Box<dyn Driver>,
}

include!(concat!(env!("OUT_DIR"), "/corpus.rs"));

/// Scripts each tree is driven over, each with its own steps, unless
/// `BT_DIFFERENTIAL_SCRIPTS` says.
const SCRIPTS: u64 = 3;
/// Steps of each drive (ticks and halts; clock advances come on top),
/// unless `BT_DIFFERENTIAL_STEPS` says.
const STEPS: usize = 200;

/// The number the environment variable `name` holds, or `default`.
fn setting<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Every node kind the DSL has.
const KINDS: [&str; 28] = [
    "Sequence",
    "SequenceWithMemory",
    "ReactiveSequence",
    "Fallback",
    "ReactiveFallback",
    "Inverter",
    "ForceSuccess",
    "ForceFailure",
    "Parallel",
    "ParallelAll",
    "IfThenElse",
    "WhileDoElse",
    "Switch",
    "Repeat",
    "Retry",
    "KeepRunningUntilFailure",
    "RunOnce",
    "Delay",
    "Timeout",
    "Condition",
    "Action",
    "Task",
    "CustomControl",
    "CustomDecorator",
    "AlwaysSuccess",
    "AlwaysFailure",
    "Sleep",
    "Subtree",
];

/// Drives one tree over `SCRIPTS` scripts, to its first disagreement.
fn drive(
    e: &Entry,
    kinds: &mut BTreeSet<String>,
    tally: &mut Tally,
) -> Result<(), Box<Disagreement>> {
    let registry = registry();
    let steps = setting("BT_DIFFERENTIAL_STEPS", STEPS);
    for script in 0..setting("BT_DIFFERENTIAL_SCRIPTS", SCRIPTS) {
        let dynamic = DynTree::load(e.text, &registry)
            .unwrap_or_else(|err| panic!("seed {}: {err}\n{}", e.seed, e.text));
        kinds.extend(dynamic.nodes().iter().map(|n| format!("{:?}", n.kind)));
        let script_seed = mix(e.seed << 8 | script);
        let mut twin = Twin::new((e.make)(), dynamic, e.text, Some(e.seed), script_seed)?;
        let result = twin.drive(mix(script_seed), steps);
        *tally += twin.tally;
        result?;
    }
    Ok(())
}

#[test]
fn both_engines_agree_on_every_tree_of_the_corpus() {
    let mut tally = Tally::default();
    let mut kinds = BTreeSet::new();
    let mut disagreements = Vec::new();
    for e in CORPUS {
        assert_eq!(
            generate(e.seed).text,
            e.text,
            "seed {}: not the build's text",
            e.seed
        );
        if let Err(d) = drive(e, &mut kinds, &mut tally) {
            disagreements.push(d);
        }
    }
    let nodes: Vec<usize> = CORPUS.iter().map(|e| e.nodes).collect();
    println!(
        "{} trees ({}..={} nodes, {} in all), {} ticks and {} halts on each engine, {} comparisons",
        CORPUS.len(),
        nodes.iter().min().unwrap_or(&0),
        nodes.iter().max().unwrap_or(&0),
        nodes.iter().sum::<usize>(),
        tally.ticks,
        tally.halts,
        tally.comparisons
    );
    let missing: Vec<&str> = KINDS.into_iter().filter(|k| !kinds.contains(*k)).collect();
    assert!(missing.is_empty(), "kinds the corpus lacks: {missing:?}");
    if let Some(first) = disagreements.first() {
        let seeds: Vec<Option<u64>> = disagreements.iter().map(|d| d.tree_seed).collect();
        panic!(
            "{} trees disagree (seeds {seeds:?}); the first:\n{first}",
            seeds.len()
        );
    }
}

/// The harness sees a difference: an interpreter whose `s.a(0)` always
/// fails (though it logs what it was planned to return) disagrees with
/// the compiled trees that call it.
#[test]
fn a_wrong_leaf_is_caught() {
    let wrong = registry().action("s.a(0)", |s: &mut bt_differential::Script| {
        s.a(0);
        bt::Status::Failure
    });
    let mut caught = 0;
    for e in CORPUS.iter().filter(|e| e.text.contains("s.a(0)")).take(20) {
        let dynamic = DynTree::load(e.text, &wrong).expect("the tree loads");
        let mut twin =
            Twin::new((e.make)(), dynamic, e.text, Some(e.seed), e.seed).expect("same nodes");
        if let Err(d) = twin.drive(e.seed, STEPS) {
            assert!(d.what.contains("differ"), "{d}");
            caught += 1;
        }
    }
    assert!(
        caught >= 10,
        "only {caught} of 20 trees caught the wrong leaf"
    );
}
