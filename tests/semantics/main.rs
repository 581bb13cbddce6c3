//! Tick-by-tick tests of both engines against docs/semantics.md, each
//! naming the row it checks. Every tree is one text (`trees/*.bt`),
//! compiled with `bt_file!` and loaded as a `bt::dynamic::DynTree` over the
//! compiled tree's own `registry()`, and both are stepped together
//! (`pair.rs`): same statuses, calls, halts, observer events and node
//! metadata throughout. Leaves are scripted (`script.rs`).

mod pair;
mod script;

mod conditional;
mod conformance;
mod control;
mod custom;
mod decorators;
mod decorators_more;
mod divergences;
mod driving;
mod guards_hooks;
mod halting;
mod leaves;
mod observers;
mod parallel;
mod subtrees;
mod tasks;
mod timed;
