//! Properties of the interpreter alone, over trees generated from random
//! seeds (not only the corpus): every generated text is valid and lints
//! clean, it loads, and driving it never panics and keeps the halt
//! invariants (`bt_differential::solo`).

use bt_differential::generate::generate;
use bt_differential::{registry, solo};
use bt_dynamic::DynTree;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn the_interpreter_leaves_nothing_running(tree: u64, script: u64, drive: u64) {
        let g = generate(tree);
        let check = btc::check(&g.text, "generated.bt");
        prop_assert!(check.is_ok(), "{}\n{}", g.text, check.unwrap_err());
        let warnings = btc::warnings(&g.text, "generated.bt");
        prop_assert!(warnings.is_empty(), "{}\n{warnings:?}", g.text);
        let mut t = DynTree::load(&g.text, &registry()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(t.node_count(), g.nodes);
        let run = solo::drive(&mut t, script, drive, 300);
        prop_assert!(run.is_ok(), "seeds {tree} {script} {drive}: {}\n{}", run.unwrap_err(), g.text);
    }
}
