//! Subtree port remapping over one shared context.
//!
//! BT.CPP gives each subtree its own blackboard and connects it to the
//! caller's with `port="{key}"` remappings (or shares everything with
//! `_autoremap="true"`). The DSL's subtrees run on the caller's context, so
//! a remapped key must be the same field in both trees: each tree's local
//! key names are mapped to global field names, top-down from the trees no
//! other tree calls.
//! A subtree called with different remappings cannot have one body, and
//! is an error.

use crate::error::{Errors, Pos};
use std::collections::BTreeMap;

/// One `<SubTree>` call.
#[derive(Clone, Debug)]
pub struct Call {
    /// The calling tree.
    pub caller: usize,
    /// The called tree.
    pub callee: usize,
    /// `(callee's key, caller's key)` for each remapped port.
    pub remaps: Vec<(String, String)>,
    /// `_autoremap="true"`: unremapped keys are the caller's.
    pub autoremap: bool,
    /// Where the call is.
    pub pos: Pos,
}

/// Each tree's local keys that are not global field names of the same
/// name, mapped to the field they are.
pub type Maps = Vec<BTreeMap<String, String>>;

/// Computes every tree's map from the calls; a tree no one calls keeps its
/// own names.
/// `relevant(tree, local, global)` says whether an entry matters for the
/// consistency check (keys the tree actually uses).
pub fn resolve(
    trees: usize,
    calls: &[Call],
    relevant: &dyn Fn(usize, &str, &str) -> bool,
    errors: &mut Errors,
) -> Maps {
    let mut maps: Maps = vec![BTreeMap::new(); trees];
    let Some(order) = order(trees, calls, errors) else {
        return maps;
    };
    // The first call that fixed each tree's map, for messages.
    let mut fixed: Vec<Option<Pos>> = vec![None; trees];
    for &caller in &order {
        for call in calls.iter().filter(|c| c.caller == caller) {
            let outer = &maps[caller];
            let global = |k: &str| outer.get(k).cloned().unwrap_or_else(|| k.to_owned());
            let mut map = BTreeMap::new();
            if call.autoremap {
                for (k, g) in outer {
                    map.insert(k.clone(), g.clone());
                }
            }
            for (k, p) in &call.remaps {
                map.insert(k.clone(), global(p));
            }
            map.retain(|k, g| k != g && relevant(call.callee, k, g));
            match fixed[call.callee] {
                None => {
                    fixed[call.callee] = Some(call.pos);
                    maps[call.callee] = map;
                }
                Some(first) if maps[call.callee] != map => {
                    errors.push(call.pos, format!(
                        "this subtree call maps the subtree's keys differently from the call at line {}: the DSL's subtrees share one context, so every call must remap the same keys to the same keys",
                        first.line
                    ));
                }
                Some(_) => {}
            }
        }
    }
    maps
}

/// Every tree, callers before callees (the DSL has one body per tree, so
/// every call counts, reachable from the main tree or not); `None` after reporting
/// a cycle.
fn order(trees: usize, calls: &[Call], errors: &mut Errors) -> Option<Vec<usize>> {
    let mut indegree = vec![0usize; trees];
    for c in calls {
        indegree[c.callee] += 1;
    }
    let mut ready: Vec<usize> = (0..trees).filter(|&t| indegree[t] == 0).rev().collect();
    let mut out = Vec::new();
    while let Some(t) = ready.pop() {
        out.push(t);
        for c in calls.iter().filter(|c| c.caller == t) {
            indegree[c.callee] -= 1;
            if indegree[c.callee] == 0 {
                ready.push(c.callee);
            }
        }
    }
    if out.len() < trees {
        let at = calls
            .iter()
            .find(|c| indegree[c.callee] > 0)
            .map_or(Pos::default(), |c| c.pos);
        errors.push(
            at,
            "these subtrees call each other in a cycle; a tree cannot contain itself",
        );
        return None;
    }
    Some(out)
}
