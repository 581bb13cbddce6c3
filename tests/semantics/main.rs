//! Tick-by-tick tests of every node against docs/semantics.md. Each test names
//! the row it checks; leaves are scripted (see `script.rs`).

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
