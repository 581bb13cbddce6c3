//! The one catalogue of the built-in node kinds. Every crate that needs to
//! know a kind (the grammar, the code generator, the runtime's renderings
//! and `.btlog` writer, `btc`, the BehaviorTree.CPP importer and exporter)
//! reads it here instead of keeping a table of its own.
//!
//! ```
//! use bt_nodes::{Arity, NodeKind};
//! let retry = NodeKind::from_keyword("retry").unwrap();
//! assert_eq!(retry.info().btcpp, "RetryUntilSuccessful");
//! assert_eq!(retry.info().arity, Arity::One);
//! assert_eq!(NodeKind::from_keyword("selector"), Some(NodeKind::Fallback));
//! ```
#![no_std]

pub mod analysis;

/// How many children a kind takes.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Arity {
    /// None: a leaf.
    Leaf,
    /// Exactly one: a decorator.
    One,
    /// Two or three: a condition, a branch and an optional other branch.
    TwoOrThree,
    /// One or more.
    Many,
}

impl Arity {
    /// The fewest children a node of this arity has.
    pub const fn min(self) -> usize {
        match self {
            Arity::Leaf => 0,
            Arity::One | Arity::Many => 1,
            Arity::TwoOrThree => 2,
        }
    }

    /// The most children a node of this arity has; `None` for no limit.
    pub const fn max(self) -> Option<usize> {
        match self {
            Arity::Leaf => Some(0),
            Arity::One => Some(1),
            Arity::TwoOrThree => Some(3),
            Arity::Many => None,
        }
    }

    /// Whether a node of this arity may have `n` children.
    pub const fn allows(self, n: usize) -> bool {
        n >= self.min()
            && match self.max() {
                Some(max) => n <= max,
                None => true,
            }
    }
}

/// The family a kind belongs to, for renderings and exporters.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Family {
    /// Ticks its children by a rule of its own: sequences, fallbacks, parallels.
    Control,
    /// Chooses a branch: `if_then_else`, `while_do_else`, `switch`.
    Conditional,
    /// Changes what its one child returns or when it is ticked.
    Decorator,
    /// The user's code or a built-in leaf.
    Leaf,
    /// Another tree.
    Subtree,
}

/// What a parameter's value is.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum ParamKind {
    /// A non-negative count, or `forever`.
    Count,
    /// A child count, negative counting back from the number of children.
    Threshold,
    /// A duration literal: `250ms`, `2s`, `1min`.
    Duration,
    /// `true` or `false`.
    Flag,
}

/// One parameter of a kind.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Param {
    /// Its name; the first parameter may also be written without it.
    pub name: &'static str,
    /// What its value is.
    pub kind: ParamKind,
    /// Its value when omitted, as written in the DSL; `None` if required.
    pub default: Option<&'static str>,
    /// The BehaviorTree.CPP port it maps to.
    pub btcpp: &'static str,
}

/// Whether a kind's node can return `Running`.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Runs {
    /// Never: it needs no state.
    Never,
    /// Always can (it waits or keeps running by itself).
    Always,
    /// When one of its children can, or (for actions and subtrees) when the
    /// type of what it runs says so.
    Inherited,
}

/// Everything the crates need to know about one kind.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct KindInfo {
    /// The kind.
    pub kind: NodeKind,
    /// The variant's name, as generated code writes it (`"SequenceWithMemory"`).
    pub name: &'static str,
    /// The DSL keyword.
    pub keyword: &'static str,
    /// Other spellings of the keyword.
    pub aliases: &'static [&'static str],
    /// BehaviorTree.CPP 4's element name (for leaves, the generic one).
    pub btcpp: &'static str,
    /// How many children it takes.
    pub arity: Arity,
    /// Its family.
    pub family: Family,
    /// Its parameters, in order.
    pub params: &'static [Param],
    /// Whether it can return `Running`.
    pub runs: Runs,
    /// Whether it yields after a child finished within the tick (TICK-2).
    pub yields: bool,
    /// How a node with parameters is written, for error messages; chosen by
    /// hand, since the parameters alone do not say which forms are worth
    /// showing.
    pub example: Option<&'static str>,
}

const fn param(
    name: &'static str,
    kind: ParamKind,
    default: Option<&'static str>,
    btcpp: &'static str,
) -> Param {
    Param {
        name,
        kind,
        default,
        btcpp,
    }
}

use Arity::{Leaf, Many, One, TwoOrThree};
use Family::{Conditional, Control, Decorator, Subtree as Sub};
use ParamKind::{Count, Duration, Flag, Threshold};
use Runs::{Always, Inherited, Never};

macro_rules! catalogue {
    ($(
        $(#[doc = $doc:literal])*
        $kind:ident: $keyword:literal, $aliases:expr, $btcpp:literal, $arity:expr, $family:expr,
            $params:expr, $runs:expr, $yields:literal, $example:expr;
    )*) => {
        /// What kind of node a tree's node is.
        #[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
        #[non_exhaustive]
        pub enum NodeKind {
            $($(#[doc = $doc])* $kind,)*
        }

        /// Every built-in kind, in the order of [`NodeKind`]'s variants.
        pub const KINDS: &[KindInfo] = &[$(KindInfo {
            kind: NodeKind::$kind,
            name: stringify!($kind),
            keyword: $keyword,
            aliases: $aliases,
            btcpp: $btcpp,
            arity: $arity,
            family: $family,
            params: $params,
            runs: $runs,
            yields: $yields,
            example: $example,
        }),*];
    };
}

// One row a kind: its variant, then keyword, aliases, BT.CPP element, arity,
// family, parameters, whether it can run, whether it yields, and how a node
// with parameters is written (for error messages). The enum and the table
// are both made from these rows, so they cannot disagree.
catalogue! {
    /// `sequence { ... }`
    Sequence: "sequence", &[], "Sequence", Many, Control, &[], Inherited, false, None;
    /// `sequence_with_memory { ... }`
    SequenceWithMemory: "sequence_with_memory", &[], "SequenceWithMemory", Many, Control, &[], Inherited, true, None;
    /// `reactive_sequence { ... }`
    ReactiveSequence: "reactive_sequence", &[], "ReactiveSequence", Many, Control, &[], Inherited, false, None;
    /// `fallback { ... }` (also spelled `selector`)
    Fallback: "fallback", &["selector"], "Fallback", Many, Control, &[], Inherited, false, None;
    /// `reactive_fallback { ... }`
    ReactiveFallback: "reactive_fallback", &[], "ReactiveFallback", Many, Control, &[], Inherited, false, None;
    /// `inverter { ... }`
    Inverter: "inverter", &[], "Inverter", One, Decorator, &[], Inherited, false, None;
    /// `force_success { ... }`
    ForceSuccess: "force_success", &[], "ForceSuccess", One, Decorator, &[], Inherited, false, None;
    /// `force_failure { ... }`
    ForceFailure: "force_failure", &[], "ForceFailure", One, Decorator, &[], Inherited, false, None;
    /// `parallel(success = S, failure = F) { ... }`
    Parallel: "parallel", &[], "Parallel", Many, Control, &[
        param("success", Threshold, Some("-1"), "success_count"),
        param("failure", Threshold, Some("1"), "failure_count"),
    ], Inherited, false, Some("parallel(success = 2, failure = 1) { ... }");
    /// `parallel_all(max_failures = M) { ... }`
    ParallelAll: "parallel_all", &[], "ParallelAll", Many, Control, &[
        param("max_failures", Threshold, Some("1"), "max_failures"),
    ], Inherited, false, Some("parallel_all(max_failures = 1) { ... }");
    /// `if_then_else { condition then else }`
    IfThenElse: "if_then_else", &[], "IfThenElse", TwoOrThree, Conditional, &[], Inherited, false, None;
    /// `while_do_else { condition do else }`
    WhileDoElse: "while_do_else", &[], "WhileDoElse", TwoOrThree, Conditional, &[], Inherited, false, None;
    /// `switch(EXPR) { PATTERN => NODE ... }`: its children are the arms.
    Switch: "switch", &[], "Switch", Many, Conditional, &[], Inherited, false, None;
    /// `repeat(N) { ... }`
    Repeat: "repeat", &[], "Repeat", One, Decorator, &[
        param("count", Count, None, "num_cycles"),
    ], Inherited, true, Some("repeat(3) { ... } or repeat(forever) { ... }");
    /// `retry(N) { ... }`
    Retry: "retry", &[], "RetryUntilSuccessful", One, Decorator, &[
        param("count", Count, None, "num_attempts"),
    ], Inherited, true, Some("retry(3) { ... }");
    /// `keep_running_until_failure { ... }`
    KeepRunningUntilFailure: "keep_running_until_failure", &[], "KeepRunningUntilFailure", One, Decorator, &[], Always, false, None;
    /// `run_once { ... }`
    RunOnce: "run_once", &[], "RunOnce", One, Decorator, &[
        param("then_skip", Flag, Some("true"), "then_skip"),
    ], Inherited, false, Some("run_once { ... } or run_once(then_skip = false) { ... }");
    /// `delay(D) { ... }`
    Delay: "delay", &[], "Delay", One, Decorator, &[
        param("duration", Duration, None, "delay_msec"),
    ], Always, false, Some("delay(250ms) { ... }");
    /// `timeout(D) { ... }`
    Timeout: "timeout", &[], "Timeout", One, Decorator, &[
        param("duration", Duration, None, "msec"),
    ], Inherited, false, Some("timeout(2s) { ... }");
    /// `condition(EXPR)`
    Condition: "condition", &[], "Condition", Leaf, Family::Leaf, &[], Never, false, None;
    /// `action(EXPR)`
    Action: "action", &[], "Action", Leaf, Family::Leaf, &[], Inherited, false, None;
    /// `task(EXPR)`: a stateful action.
    Task: "task", &[], "Action", Leaf, Family::Leaf, &[], Always, false, None;
    /// `control(EXPR) { ... }`: the user's control node, whose type implements `bt::Control`.
    CustomControl: "control", &[], "Control", Many, Control, &[], Always, false, Some("control(RoundRobin::new()) { ... }");
    /// `decorator(EXPR) { ... }`: the user's decorator, whose type implements `bt::Decorator`.
    CustomDecorator: "decorator", &[], "Decorator", One, Decorator, &[], Always, false, Some("decorator(RateController::hz(10.0)) { ... }");
    /// `always_success`
    AlwaysSuccess: "always_success", &[], "AlwaysSuccess", Leaf, Family::Leaf, &[], Never, false, None;
    /// `always_failure`
    AlwaysFailure: "always_failure", &[], "AlwaysFailure", Leaf, Family::Leaf, &[], Never, false, None;
    /// `sleep(D)`
    Sleep: "sleep", &[], "Sleep", Leaf, Family::Leaf, &[
        param("duration", Duration, None, "msec"),
    ], Always, false, Some("sleep(500ms)");
    /// `subtree(NAME)`: the root of the other tree is its only child.
    Subtree: "subtree", &[], "SubTree", Leaf, Sub, &[], Inherited, false, None;
}

impl NodeKind {
    /// The catalogue's entry for this kind.
    pub const fn info(self) -> &'static KindInfo {
        &KINDS[self as usize]
    }

    /// The DSL keyword for this kind.
    pub const fn keyword(self) -> &'static str {
        self.info().keyword
    }

    /// True for nodes without children of their own in the DSL (a subtree's
    /// child is the other tree's root).
    pub const fn is_leaf(self) -> bool {
        matches!(self.info().family, Family::Leaf)
    }

    /// True for decorators.
    pub const fn is_decorator(self) -> bool {
        matches!(self.info().family, Family::Decorator)
    }

    /// True for the kinds whose node is the user's code: conditions,
    /// actions, tasks and custom nodes. BehaviorTree.CPP describes such
    /// node types in a tree file's model, under their element
    /// ([`KindInfo::btcpp`]); it knows every other kind already.
    pub const fn is_users(self) -> bool {
        matches!(
            self,
            NodeKind::Condition
                | NodeKind::Action
                | NodeKind::Task
                | NodeKind::CustomControl
                | NodeKind::CustomDecorator
        )
    }

    /// The kind a DSL keyword or alias names.
    pub fn from_keyword(word: &str) -> Option<NodeKind> {
        KINDS
            .iter()
            .find(|k| k.keyword == word || k.aliases.contains(&word))
            .map(|k| k.kind)
    }

    /// The kind whose variant is named `name` (`"SequenceWithMemory"`).
    pub fn from_name(name: &str) -> Option<NodeKind> {
        KINDS.iter().find(|k| k.name == name).map(|k| k.kind)
    }

    /// The variant's name, as generated code writes it.
    pub const fn name(self) -> &'static str {
        self.info().name
    }
}

/// Every keyword and alias, for suggestions on a misspelt node.
pub fn keywords() -> impl Iterator<Item = &'static str> {
    KINDS
        .iter()
        .flat_map(|k| core::iter::once(k.keyword).chain(k.aliases.iter().copied()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_entry_sits_at_its_variants_index() {
        for (i, k) in KINDS.iter().enumerate() {
            assert_eq!(k.kind as usize, i, "{:?}", k.kind);
            assert_eq!(k.kind.info().keyword, k.keyword);
            assert_eq!(NodeKind::from_name(k.kind.name()), Some(k.kind));
        }
    }

    #[test]
    fn keywords_and_aliases_are_unique() {
        let all: [&str; 32] = {
            let mut out = [""; 32];
            for (slot, word) in out.iter_mut().zip(keywords()) {
                *slot = word;
            }
            out
        };
        let n = keywords().count();
        assert_eq!(n, KINDS.len() + 1, "one alias: selector");
        for (i, a) in all[..n].iter().enumerate() {
            assert!(!all[..i].contains(a), "{a} twice");
            assert!(NodeKind::from_keyword(a).is_some());
        }
    }
}
