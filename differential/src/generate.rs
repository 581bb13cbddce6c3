//! Random trees over the alphabet of [`Script`](crate::Script),
//! deterministic from a `u64` seed.
//!
//! Every node kind of the DSL appears, with guards, hooks and labels, and
//! small subtrees in the same text. The trees are valid (they compile with
//! `bt!` without warnings, the lints that point at suspicious trees being
//! allowed) and never tick forever: no `repeat(forever)` or
//! `retry(forever)`. This file is also a module of the build script, which
//! compiles the corpus from it.

use std::fmt::Write as _;

/// The smallest tree [`generate`] returns, in nodes (subtrees spliced in).
pub const MIN_NODES: usize = 5;
/// The largest tree [`generate`] returns, in nodes (subtrees spliced in).
pub const MAX_NODES: usize = 60;
/// Leaves and guards are numbered `0..KEYS`: `s.a(0)` to `s.a(7)`.
pub const KEYS: u8 = 8;
/// The lints every generated tree allows: the generator makes trees with
/// unreachable children and unmeetable thresholds on purpose.
pub const ALLOW: &str = "#[allow(unreachable_child, never_returns, inert_halt, unmeetable_threshold, reactive_running)]";

/// SplitMix64's finaliser: a well-mixed `u64` of any `u64`.
pub const fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A small deterministic random number generator (SplitMix64).
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// The generator of `seed`.
    pub fn new(seed: u64) -> Self {
        Rng { state: mix(seed) }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.state)
    }

    /// A number in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// A number in `lo..=hi`.
    pub fn between(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next_u64() % (hi - lo + 1) as u64) as i64
    }

    /// True `percent` times in a hundred.
    pub fn chance(&mut self, percent: u64) -> bool {
        self.next_u64() % 100 < percent
    }

    /// One of `items` (not empty).
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// A generated text: a main tree (the first, named `Main`) and the
/// subtrees it reaches.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The seed it was generated from.
    pub seed: u64,
    /// The DSL text.
    pub text: String,
    /// The main tree's node count, subtrees spliced in (its `NODES.len()`).
    pub nodes: usize,
}

/// The text of seed `seed`: a tree of `MIN_NODES..=MAX_NODES` nodes.
pub fn generate(seed: u64) -> Generated {
    let mut rng = Rng::new(seed);
    loop {
        let (text, nodes) = attempt(&mut rng);
        if (MIN_NODES..=MAX_NODES).contains(&nodes) {
            return Generated { seed, text, nodes };
        }
    }
}

/// A subtree generated for a text: its body, its node count (its own
/// subtrees spliced in) and the subtrees it names.
struct Sub {
    body: String,
    nodes: usize,
    uses: Vec<usize>,
}

/// One text: up to three subtrees (each may name the earlier ones), then
/// the main tree; only the subtrees the main tree reaches are written.
fn attempt(rng: &mut Rng) -> (String, usize) {
    let mut subs: Vec<Sub> = Vec::new();
    for _ in 0..rng.below(4) {
        let budget = 1 + rng.below(8);
        let mut g = Gen::new(rng, subs.iter().map(|s| s.nodes).collect());
        let (body, nodes) = g.node(budget, 1);
        let uses = g.uses;
        subs.push(Sub { body, nodes, uses });
    }
    let budget = MIN_NODES + rng.below(MAX_NODES - MIN_NODES + 1);
    let mut g = Gen::new(rng, subs.iter().map(|s| s.nodes).collect());
    g.places = true;
    let (body, nodes) = g.node(budget, 1);
    let mut reached = vec![false; subs.len()];
    let mut todo = g.uses;
    while let Some(j) = todo.pop() {
        if !reached[j] {
            reached[j] = true;
            todo.extend(&subs[j].uses);
        }
    }
    let mut text = format!("{ALLOW}\ntree Main(s: Script) {{\n{body}}}\n");
    for (j, sub) in subs.iter().enumerate().filter(|(j, _)| reached[*j]) {
        let _ = write!(text, "{ALLOW}\ntree Sub{j}(s: Script) {{\n{}}}\n", sub.body);
    }
    (text, nodes)
}

/// The controls, by keyword and how many children they take.
const CONTROLS: &[&str] = &[
    "sequence",
    "sequence_with_memory",
    "reactive_sequence",
    "fallback",
    "selector",
    "reactive_fallback",
    "parallel",
    "parallel_all",
    "if_then_else",
    "while_do_else",
    "switch",
    "control",
];

/// The decorators.
const DECORATORS: &[&str] = &[
    "inverter",
    "force_success",
    "force_failure",
    "repeat",
    "retry",
    "keep_running_until_failure",
    "run_once",
    "delay",
    "timeout",
    "decorator",
];

/// The durations of `delay`, `timeout` and `sleep`.
const DURATIONS: &[&str] = &["0ms", "1ms", "4ms", "10ms", "25ms", "60ms"];

/// The hooks, each with the range of keys its expression takes: guards
/// that end a node read keys that are rarely true, `while_` one that is
/// mostly true (see `Script::g`).
const HOOKS: &[(&str, u8, u8)] = &[
    ("on_success", 0, KEYS),
    ("on_failure", 0, KEYS),
    ("post", 0, KEYS),
    ("on_halted", 0, KEYS),
    ("failure_if", 0, 5),
    ("success_if", 0, 5),
    ("skip_if", 0, 5),
    ("while_", 3, KEYS),
];

/// The generator of one tree's body.
struct Gen<'r> {
    rng: &'r mut Rng,
    /// The node count of each subtree this tree may name.
    subtrees: Vec<usize>,
    /// The subtrees it named.
    uses: Vec<usize>,
    /// How many `switch` nodes the node being generated is under: custom
    /// nodes may not be (their children are ticked outside the `match`).
    in_switch: usize,
    /// Whether this tree may place a subtree on the arm (only the main
    /// tree does: the arm has no arm).
    places: bool,
}

impl<'r> Gen<'r> {
    fn new(rng: &'r mut Rng, subtrees: Vec<usize>) -> Self {
        Gen {
            rng,
            subtrees,
            uses: Vec::new(),
            in_switch: 0,
            places: false,
        }
    }

    /// One of `kinds`, `custom` (a custom node's keyword) excepted under
    /// a switch.
    fn kind(&mut self, kinds: &[&'static str], custom: &str) -> &'static str {
        loop {
            let kind = *self.rng.pick(kinds);
            if kind != custom || self.in_switch == 0 {
                return kind;
            }
        }
    }

    /// `fragment` (a call such as `s.a(3)`), one time in ten written
    /// otherwise with the same tokens: other spacing, a comment. The
    /// interpreter's names are the canonical text (`leaf_key`).
    fn spelled(&mut self, fragment: String) -> String {
        if !self.rng.chance(10) {
            return fragment;
        }
        match self.rng.below(3) {
            0 => fragment.replace('.', " . ").replace('(', " ( "),
            1 => fragment.replacen('(', "( /* again */ ", 1),
            _ => fragment.replace(')', " )"),
        }
    }

    fn key(&mut self) -> u8 {
        self.rng.below(usize::from(KEYS)) as u8
    }

    /// A node of at most `budget` nodes (at least 1), written at `depth`:
    /// its text, one line or more, each line ending in a newline, and its
    /// node count.
    fn node(&mut self, budget: usize, depth: usize) -> (String, usize) {
        let pad = "    ".repeat(depth);
        let mut head = String::new();
        if self.rng.chance(30) {
            head.push_str(&self.attributes());
        }
        if self.rng.chance(5) {
            let _ = write!(head, "\"n{}\": ", self.rng.below(100));
        }
        let leaf = budget == 1 || depth > 7 || self.rng.chance(20);
        let (body, nodes) = if leaf {
            self.leaf(budget)
        } else if budget < 4 || self.rng.chance(35) {
            self.decorator(budget, depth)
        } else {
            self.control(budget, depth)
        };
        (format!("{pad}{head}{body}"), nodes)
    }

    /// One or two hooks of different kinds, each followed by a space.
    fn attributes(&mut self) -> String {
        let first = self.rng.below(HOOKS.len());
        let mut kinds = vec![first];
        if self.rng.chance(30) {
            let second = self.rng.below(HOOKS.len());
            if second != first {
                kinds.push(second);
            }
        }
        let mut out = String::new();
        for i in kinds {
            let (name, lo, hi) = HOOKS[i];
            let k = lo + self.rng.below(usize::from(hi - lo)) as u8;
            let f = if i < 4 { "h" } else { "g" };
            let expr = self.spelled(format!("s.{f}({k})"));
            let _ = write!(out, "#[{name}({expr})] ");
        }
        out
    }

    /// A leaf, or a subtree that fits in `budget`.
    fn leaf(&mut self, budget: usize) -> (String, usize) {
        let fitting: Vec<usize> = (0..self.subtrees.len())
            .filter(|&j| self.subtrees[j] < budget)
            .collect();
        if !fitting.is_empty() && self.rng.chance(25) {
            let j = *self.rng.pick(&fitting);
            self.uses.push(j);
            let place = self.places && self.in_switch == 0 && self.rng.chance(50);
            let place = if place { ", *s.arm()" } else { "" };
            return (format!("subtree(Sub{j}{place})\n"), 1 + self.subtrees[j]);
        }
        let k = self.key();
        let (keyword, fragment) = match self.rng.below(20) {
            0..=3 => ("condition", format!("s.c({k})")),
            4..=8 => ("action", format!("s.a({k})")),
            9 | 10 => ("action", format!("s.u({k})")),
            11 | 12 => ("action", format!("s.b({k})")),
            13..=16 => ("task", format!("Step::new({k})")),
            n => return (self.builtin(n) + "\n", 1),
        };
        let fragment = self.spelled(fragment);
        (format!("{keyword}({fragment})\n"), 1)
    }

    /// A built-in leaf.
    fn builtin(&mut self, n: usize) -> String {
        match n {
            17 => "always_success".to_owned(),
            18 => "always_failure".to_owned(),
            _ => format!("sleep({})", self.rng.pick(DURATIONS)),
        }
    }

    /// A decorator over a node of `budget - 1` nodes at most.
    fn decorator(&mut self, budget: usize, depth: usize) -> (String, usize) {
        let head = match self.kind(DECORATORS, "decorator") {
            "repeat" => format!("repeat({})", self.rng.below(4)),
            "retry" => format!("retry({})", self.rng.below(4)),
            "run_once" if self.rng.chance(50) => "run_once(then_skip = false)".to_owned(),
            "delay" => format!("delay({})", self.rng.pick(DURATIONS)),
            "timeout" => format!("timeout({})", self.rng.pick(DURATIONS)),
            "decorator" if self.rng.chance(50) => "decorator(Chaos::default())".to_owned(),
            "decorator" => "decorator(Retick::default())".to_owned(),
            other => other.to_owned(),
        };
        let (child, nodes) = self.node(budget - 1, depth + 1);
        let pad = "    ".repeat(depth);
        (format!("{head} {{\n{child}{pad}}}\n"), 1 + nodes)
    }

    /// A control node over children that share `budget - 1` nodes.
    fn control(&mut self, budget: usize, depth: usize) -> (String, usize) {
        let keyword = self.kind(CONTROLS, "control");
        let most = (budget - 1).min(4);
        let count = match keyword {
            "if_then_else" | "while_do_else" => self.rng.between(2, 3.min(most as i64)) as usize,
            "switch" => self.rng.between(2, most as i64) as usize,
            _ => self.rng.between(1, most as i64) as usize,
        };
        let shares = self.split(budget - 1, count);
        let mut children = Vec::new();
        let mut nodes = 1;
        let switch = usize::from(keyword == "switch");
        self.in_switch += switch;
        for share in shares {
            let (child, n) = self.node(share, depth + 1);
            children.push(child);
            nodes += n;
        }
        self.in_switch -= switch;
        let pad = "    ".repeat(depth);
        let head = match keyword {
            "switch" => return (self.switch(children, &pad), nodes),
            "parallel" => self.parallel(count),
            "parallel_all" => self.parallel_all(count),
            "control" if self.rng.chance(50) => "control(Chaos::default())".to_owned(),
            "control" => "control(Turns::default())".to_owned(),
            other => other.to_owned(),
        };
        (format!("{head} {{\n{}{pad}}}\n", children.concat()), nodes)
    }

    /// `count` shares of `total` nodes, each at least 1.
    fn split(&mut self, total: usize, count: usize) -> Vec<usize> {
        let mut shares = vec![1; count];
        for _ in count..total {
            let i = self.rng.below(count);
            shares[i] += 1;
        }
        shares
    }

    /// A threshold of a node of `n` children: `1..=n` or `-n..=-1`.
    fn threshold(&mut self, n: usize) -> i64 {
        let t = self.rng.between(1, n as i64);
        if self.rng.chance(40) { -t } else { t }
    }

    fn parallel(&mut self, n: usize) -> String {
        match self.rng.below(4) {
            0 => "parallel".to_owned(),
            1 => format!("parallel(success = {})", self.threshold(n)),
            2 => format!("parallel(failure = {})", self.threshold(n)),
            _ => {
                let (s, f) = (self.threshold(n), self.threshold(n));
                format!("parallel(success = {s}, failure = {f})")
            }
        }
    }

    fn parallel_all(&mut self, n: usize) -> String {
        if self.rng.chance(25) {
            return "parallel_all".to_owned();
        }
        let m = self.rng.between(-(n as i64), n as i64);
        format!("parallel_all(max_failures = {m})")
    }

    /// `switch(s.sel())` with one arm a child: distinct integer patterns,
    /// in any order, then `_`.
    fn switch(&mut self, children: Vec<String>, pad: &str) -> String {
        let mut patterns: Vec<u8> = (0..SELECTOR_VALUES).collect();
        for i in (1..patterns.len()).rev() {
            patterns.swap(i, self.rng.below(i + 1));
        }
        let last = children.len() - 1;
        let mut arms = String::new();
        for (i, child) in children.into_iter().enumerate() {
            let pattern = if i == last {
                "_".to_owned()
            } else {
                patterns[i].to_string()
            };
            let child = child.trim_start();
            let _ = write!(arms, "{pad}    {pattern} => {child}");
        }
        format!("switch(s.sel()) {{\n{arms}{pad}}}\n")
    }
}

/// `s.sel()` returns `0..SELECTOR_VALUES`; a switch has at most three
/// integer arms, so some values go to its `_` arm.
pub const SELECTOR_VALUES: u8 = 5;
