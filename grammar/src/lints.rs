//! The lints: mistakes in a tree that compile, found from the results each
//! node can return. The code generator finds them; their names are here so
//! that `#[allow(..)]` is checked where it is parsed.

/// One lint.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Lint {
    /// Its name, as `#[allow(NAME)]` writes it.
    pub name: &'static str,
    /// What it finds, in one line.
    pub summary: &'static str,
    /// Whether it is an error rather than a warning.
    pub deny: bool,
}

/// Every lint, in the order the documentation lists them.
pub const LINTS: &[Lint] = &[
    Lint {
        name: "unreachable_child",
        summary: "a child its parent can never tick, after a child that always stops it",
        deny: false,
    },
    Lint {
        name: "never_returns",
        summary: "a loop over a child that can never be running, so `tick()` may never return",
        deny: true,
    },
    Lint {
        name: "inert_halt",
        summary: "a `timeout` or `#[on_halted]` on a node that can never be running, so it never acts",
        deny: false,
    },
    Lint {
        name: "unmeetable_threshold",
        summary: "a `parallel` threshold more children than can ever succeed or fail",
        deny: false,
    },
    Lint {
        name: "reactive_running",
        summary: "a `reactive_sequence` with more than one child that can be running",
        deny: false,
    },
];

/// The lint named `name`.
pub fn lint(name: &str) -> Option<&'static Lint> {
    LINTS.iter().find(|l| l.name == name)
}
