//! The results each node of a tree can return, and the mistakes they show
//! (the lints). One analysis, written as `const fn`s so that it runs in
//! two places: in the code generator, over what the DSL text says, and in
//! rustc's constant evaluation, over the types the leaves really return.
//!
//! A tree is given as its *shape*: one 8-byte record per node in pre-order,
//! `[op, flags, kids, kids, a, a, b, b]` (little-endian `u16`s), with the
//! ops and flags below. Children follow their parent, so a backward sweep
//! sees every child before its parent and needs no recursion.
//!
//! ```
//! use bt_nodes::analysis::{self as a, StatusSet};
//! // fallback { action(..) action(..) }, the first action returning `()`.
//! let shape = [
//!     a::record(a::CHAIN_FAILURE, 0, 2, 0, 0),
//!     a::record(a::ACTION, 0, 0, 0, 0),
//!     a::record(a::ACTION, 0, 0, 1, 0),
//! ]
//! .concat();
//! let actions = [StatusSet::SUCCESS.0, StatusSet::ANY.0];
//! let findings: [u8; 3] = a::findings(&shape, &actions);
//! assert_eq!(findings[2], a::UNREACHABLE);
//! ```

/// A set of statuses a node can return: one bit each for success, failure,
/// running and skipped.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct StatusSet(pub u8);

impl StatusSet {
    /// No status.
    pub const NONE: StatusSet = StatusSet(0);
    /// `Success`.
    pub const SUCCESS: StatusSet = StatusSet(1);
    /// `Failure`.
    pub const FAILURE: StatusSet = StatusSet(2);
    /// `Running`.
    pub const RUNNING: StatusSet = StatusSet(4);
    /// `Skipped`.
    pub const SKIPPED: StatusSet = StatusSet(8);
    /// `Success` or `Failure`: what a `bool` gives.
    pub const DONE: StatusSet = StatusSet(3);
    /// Any status.
    pub const ANY: StatusSet = StatusSet(15);

    /// Both sets' statuses.
    pub const fn or(self, other: StatusSet) -> StatusSet {
        StatusSet(self.0 | other.0)
    }

    /// Whether the sets share a status.
    pub const fn has(self, other: StatusSet) -> bool {
        self.0 & other.0 != 0
    }
}

const S: u8 = 1;
const F: u8 = 2;
const R: u8 = 4;
const K: u8 = 8;

/// Op: a node whose results are `a` whatever its children do (a condition,
/// `always_*`, `sleep`, a task, a subtree, a custom node).
pub const KNOWN: u8 = 0;
/// Op: an action; `a` is its index in the actions' results.
pub const ACTION: u8 = 1;
/// Op: a sequence of any kind, which goes on while its children succeed.
pub const CHAIN_SUCCESS: u8 = 2;
/// Op: a fallback of any kind, which goes on while its children fail.
pub const CHAIN_FAILURE: u8 = 3;
/// Op: `parallel`; `a` and `b` are its success and failure thresholds.
pub const PARALLEL: u8 = 4;
/// Op: `parallel_all`.
pub const PARALLEL_ALL: u8 = 5;
/// Op: `if_then_else`.
pub const IF_THEN_ELSE: u8 = 6;
/// Op: `while_do_else`.
pub const WHILE_DO_ELSE: u8 = 7;
/// Op: `switch`, which returns what the arm it picks returns.
pub const SWITCH: u8 = 8;
/// Op: `inverter`.
pub const INVERTER: u8 = 9;
/// Op: `force_success`.
pub const FORCE_SUCCESS: u8 = 10;
/// Op: `force_failure`.
pub const FORCE_FAILURE: u8 = 11;
/// Op: `repeat(forever)`.
pub const REPEAT_FOREVER: u8 = 12;
/// Op: `retry(forever)`.
pub const RETRY_FOREVER: u8 = 13;
/// Op: `repeat(N)` or `retry(N)`, which may yield between rounds.
pub const LOOP: u8 = 14;
/// Op: `keep_running_until_failure`.
pub const KEEP_RUNNING: u8 = 15;
/// Op: `run_once`.
pub const RUN_ONCE: u8 = 16;
/// Op: `delay`.
pub const DELAY: u8 = 17;
/// Op: `timeout`.
pub const TIMEOUT: u8 = 18;

/// Flags: the low four bits are the statuses the node's guards add.
pub const GUARDS: u8 = 15;
/// Flag: the node has an `#[on_halted]` hook.
pub const ON_HALTED: u8 = 16;
/// Flag: a reactive sequence, which ticks its children again on every tick.
pub const REACTIVE: u8 = 32;
/// Flag: a `parallel` whose success threshold counts skipped children too.
pub const RELATIVE: u8 = 64;
/// Flag: a node that may yield (TICK-2): a pass may end there with running,
/// whatever its children return.
pub const YIELDS: u8 = 128;

/// Finding: this child is never ticked.
pub const UNREACHABLE: u8 = 1;
/// Finding: this loop goes round within a tick until its child stops it.
pub const NEVER_RETURNS: u8 = 2;
/// Finding: this `timeout` never fires.
pub const INERT_TIMEOUT: u8 = 4;
/// Finding: this node's `#[on_halted]` never runs.
pub const INERT_HOOK: u8 = 8;
/// Finding: this `parallel` can never reach its success threshold.
pub const UNMEETABLE_SUCCESS: u8 = 16;
/// Finding: this `parallel` can never reach its failure threshold.
pub const UNMEETABLE_FAILURE: u8 = 32;
/// Finding: this reactive sequence has more than one child that can run.
pub const REACTIVE_RUNNING: u8 = 64;

/// Bytes per node in a shape.
pub const RECORD: usize = 8;

/// One node's record.
pub const fn record(op: u8, flags: u8, kids: u16, a: u16, b: u16) -> [u8; RECORD] {
    let (k, a, b) = (kids.to_le_bytes(), a.to_le_bytes(), b.to_le_bytes());
    [op, flags, k[0], k[1], a[0], a[1], b[0], b[1]]
}

/// Counts the actions of a part of a shape from its first: each action's
/// index in the actions' results, less `first`.
pub fn renumber_actions(shape: &mut [u8], first: usize) {
    for record in shape.chunks_mut(RECORD) {
        if record[0] == ACTION {
            let at = word(record, 4) - first;
            record[4..6].copy_from_slice(&(at as u16).to_le_bytes());
        }
    }
}

const fn word(shape: &[u8], at: usize) -> usize {
    shape[at] as usize | (shape[at + 1] as usize) << 8
}

/// The statuses of every node, and what the lints found at each: a node's
/// `results` are its own rule's with what its guards add.
pub struct Analysis<'a> {
    /// The tree.
    pub shape: &'a [u8],
    /// Each action's results, in pre-order.
    pub actions: &'a [u8],
    /// Each node's results (written by [`Analysis::run`]).
    pub results: &'a mut [u8],
    /// Each node's findings (written by [`Analysis::run`]).
    pub findings: &'a mut [u8],
    /// Each node's subtree size, itself included (scratch).
    pub sizes: &'a mut [u16],
}

impl Analysis<'_> {
    /// Fills `results` and `findings`; the slices hold one entry per node.
    pub const fn run(&mut self) {
        let mut i = self.shape.len() / RECORD;
        while i > 0 {
            i -= 1;
            self.node(i);
        }
    }

    const fn node(&mut self, i: usize) {
        let at = i * RECORD;
        let (op, flags) = (self.shape[at], self.shape[at + 1]);
        let kids = word(self.shape, at + 2);
        let (a, b) = (word(self.shape, at + 4), word(self.shape, at + 6));
        let mut size = 1;
        let mut k = 0;
        while k < kids {
            size += self.sizes[i + size] as usize;
            k += 1;
        }
        self.sizes[i] = size as u16;
        let first = if kids > 0 { self.results[i + 1] } else { 0 };
        let own = match op {
            KNOWN => a as u8,
            ACTION => self.actions[a],
            CHAIN_SUCCESS => self.chain(i, kids, S, flags & REACTIVE != 0),
            CHAIN_FAILURE => self.chain(i, kids, F, false),
            PARALLEL => self.parallel(i, kids, (a, b), flags & RELATIVE != 0),
            PARALLEL_ALL => S | F | (self.union(i, kids) & R),
            IF_THEN_ELSE | WHILE_DO_ELSE => self.branch(i, kids, op == WHILE_DO_ELSE),
            SWITCH => self.union(i, kids),
            INVERTER => (first & (R | K)) | swap(first),
            FORCE_SUCCESS => force(first, S),
            FORCE_FAILURE => force(first, F),
            REPEAT_FOREVER | RETRY_FOREVER => self.forever(i, first, op == REPEAT_FOREVER),
            LOOP | DELAY => first | R,
            KEEP_RUNNING => R | (first & F),
            RUN_ONCE => first | K,
            TIMEOUT => {
                if first & R == 0 {
                    self.findings[i] |= INERT_TIMEOUT;
                }
                first | F
            }
            _ => S | F | R | K,
        };
        let own = if flags & YIELDS != 0 { own | R } else { own };
        if flags & ON_HALTED != 0 && own & R == 0 {
            self.findings[i] |= INERT_HOOK;
        }
        self.results[i] = own | (flags & GUARDS);
    }

    /// The node of child `k` of node `i`.
    const fn child(&self, i: usize, k: usize) -> usize {
        let mut c = i + 1;
        let mut n = 0;
        while n < k {
            c += self.sizes[c] as usize;
            n += 1;
        }
        c
    }

    const fn union(&self, i: usize, kids: usize) -> u8 {
        let (mut r, mut k, mut c) = (0, 0, i + 1);
        while k < kids {
            r |= self.results[c];
            c += self.sizes[c] as usize;
            k += 1;
        }
        r
    }

    /// A sequence (`go` = S) or fallback (`go` = F): each child reached only
    /// if every child before it can let the node go on.
    const fn chain(&mut self, i: usize, kids: usize, go: u8, reactive: bool) -> u8 {
        let (mut r, mut k, mut c, mut all_skip, mut running) = (0, 0, i + 1, true, 0);
        while k < kids {
            let kid = self.results[c];
            r |= kid & !(go | K);
            all_skip &= kid & K != 0;
            if kid & R != 0 {
                running += 1;
            }
            if kid & (go | K) == 0 {
                if k + 1 < kids {
                    self.findings[c + self.sizes[c] as usize] |= UNREACHABLE;
                }
                return self.reactive(i, reactive, running, r);
            }
            c += self.sizes[c] as usize;
            k += 1;
        }
        let r = r | go | if all_skip { K } else { 0 };
        self.reactive(i, reactive, running, r)
    }

    const fn reactive(&mut self, i: usize, reactive: bool, running: usize, r: u8) -> u8 {
        if reactive && running > 1 {
            self.findings[i] |= REACTIVE_RUNNING;
        }
        r
    }

    /// `parallel(success = a, failure = b)`: a threshold more children than
    /// can ever reach it never decides.
    const fn parallel(&mut self, i: usize, kids: usize, at: (usize, usize), relative: bool) -> u8 {
        let (success, failure) = at;
        let counts = if relative { S | K } else { S };
        let (mut succeed, mut fail, mut all_skip) = (0, 0, true);
        let (mut k, mut c) = (0, i + 1);
        while k < kids {
            let kid = self.results[c];
            succeed += (kid & counts != 0) as usize;
            fail += (kid & F != 0) as usize;
            all_skip &= kid & K != 0;
            c += self.sizes[c] as usize;
            k += 1;
        }
        let mut r = self.union(i, kids) & R;
        if success > succeed {
            self.findings[i] |= UNMEETABLE_SUCCESS;
        } else {
            r |= S;
        }
        if failure > fail {
            self.findings[i] |= UNMEETABLE_FAILURE;
        } else {
            r |= F;
        }
        if all_skip { r | K } else { r }
    }

    /// `if_then_else` and `while_do_else`: the condition's S picks the
    /// branch, its F the other branch (or F), its R and K pass through.
    const fn branch(&self, i: usize, kids: usize, looping: bool) -> u8 {
        let cond = self.results[i + 1];
        let mut r = cond & (R | K);
        if cond & S != 0 {
            r |= self.results[self.child(i, 1)];
        }
        if cond & F != 0 {
            r |= if kids > 2 {
                self.results[self.child(i, 2)]
            } else {
                F
            };
        }
        if looping { r | R } else { r }
    }

    /// `repeat(forever)` and `retry(forever)`: round again within the tick
    /// on S (repeat) or F (retry), which never ends if the child cannot be
    /// running.
    const fn forever(&mut self, i: usize, child: u8, repeat: bool) -> u8 {
        let (again, stop) = if repeat { (S, F) } else { (F, S) };
        if child & R == 0 && child & again != 0 {
            self.findings[i] |= NEVER_RETURNS;
        }
        (child & stop) | R
    }
}

const fn swap(r: u8) -> u8 {
    (if r & S != 0 { F } else { 0 }) | if r & F != 0 { S } else { 0 }
}

const fn force(r: u8, to: u8) -> u8 {
    (r & (R | K)) | if r & (S | F) != 0 { to } else { 0 }
}

/// What the lints find at each of the `N` nodes of `shape`, given each
/// action's results: what the generated code asks at compile time, so that
/// a warning can depend on the types the leaves return.
pub const fn findings<const N: usize>(shape: &[u8], actions: &[u8]) -> [u8; N] {
    let (mut results, mut findings, mut sizes) = ([0; N], [0; N], [0; N]);
    Analysis {
        shape,
        actions,
        results: &mut results,
        findings: &mut findings,
        sizes: &mut sizes,
    }
    .run();
    findings
}
