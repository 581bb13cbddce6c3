//! Generated trees: the 1,000-node benchmark tree (committed as
//! `trees/generated.bt`, compiled with `bt_file!`) and the trees whose
//! expansion time the `expand` bench measures.

use crate::inputs::Rng;
use std::fmt::Write;

/// The control nodes the generated trees mix, with the parameters each takes.
const CONTROLS: &[&str] = &[
    "sequence",
    "fallback",
    "reactive_sequence",
    "reactive_fallback",
    "sequence_with_memory",
    "parallel(success = 1)",
    "parallel_all(max_failures = 1)",
    "if_then_else",
    "while_do_else",
];

const DECORATORS: &[&str] = &[
    "inverter",
    "force_success",
    "force_failure",
    "retry(2)",
    "run_once",
];

/// The text of a tree of about `nodes` nodes, deterministic for a size.
/// Leaves read bits of the context (`g.bit(i)`) and act on it
/// (`g.work(i)`, which may keep running); ten children per control node.
pub fn tree_text(name: &str, nodes: usize) -> String {
    let mut rng = Rng::new(nodes as u64 ^ 0xb7);
    // Random shapes put children after ones that always end their parent
    // (a `force_success` in a fallback), and running actions side by side
    // in reactive sequences: the lints are right, and silenced.
    let mut out = format!(
        "#[allow(unreachable_child, reactive_running)]\npub tree {name}(g: Gen) {{\n  sequence {{\n"
    );
    let mut budget = nodes.saturating_sub(2);
    while budget > 0 {
        node(&mut rng, &mut budget, 2, &mut out);
    }
    out.push_str("  }\n}\n");
    out
}

fn node(rng: &mut Rng, budget: &mut usize, depth: usize, out: &mut String) {
    let pad = "  ".repeat(depth);
    *budget = budget.saturating_sub(1);
    let leaf = *budget == 0 || depth > 5 || rng.below(4) == 0;
    if leaf {
        let i = rng.below(64);
        if rng.coin() {
            let _ = writeln!(out, "{pad}condition(g.bit({i}))");
        } else {
            let _ = writeln!(out, "{pad}action(g.work({i}))");
        }
        return;
    }
    if rng.below(5) == 0 {
        let d = DECORATORS[rng.below(DECORATORS.len() as u32) as usize];
        let _ = writeln!(out, "{pad}{d} {{");
        node(rng, budget, depth + 1, out);
        let _ = writeln!(out, "{pad}}}");
        return;
    }
    let c = CONTROLS[rng.below(CONTROLS.len() as u32) as usize];
    let children = if c.starts_with("if_then_else") || c.starts_with("while_do_else") {
        3
    } else {
        2 + rng.below(9) as usize
    };
    let _ = writeln!(out, "{pad}{c} {{");
    for _ in 0..children {
        node(rng, budget, depth + 1, out);
    }
    let _ = writeln!(out, "{pad}}}");
}

/// The generated tree's context: 64 input bits per tick, and the work done.
#[derive(Clone, Copy, Debug, Default)]
pub struct Gen {
    /// This tick's inputs.
    pub bits: u64,
    /// Actions run, a checksum of the path taken.
    pub work: u64,
}

impl Gen {
    /// Input bit `i`.
    #[inline]
    pub fn bit(&self, i: u32) -> bool {
        self.bits >> i & 1 == 1
    }

    /// An action: succeeds, fails or keeps running by its input bits.
    #[inline]
    pub fn work(&mut self, i: u32) -> bt::Status {
        self.work = self.work.wrapping_mul(31).wrapping_add(u64::from(i));
        match (self.bits >> i) & 3 {
            0 => bt::Status::Running,
            1 => bt::Status::Failure,
            _ => bt::Status::Success,
        }
    }
}

bt::bt_file!("trees/generated.bt");

#[cfg(test)]
mod tests {
    #[test]
    fn the_committed_tree_is_the_generated_one() {
        let committed = include_str!("../trees/generated.bt");
        assert_eq!(
            committed,
            super::tree_text("Generated", 1000),
            "regenerate: cargo run -p bt_bench --bin generate"
        );
        let nodes = super::Generated::NODES.len();
        assert!((990..=1030).contains(&nodes), "{nodes} nodes");
    }
}
