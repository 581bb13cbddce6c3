//! Tick-by-tick tests of every node against SEMANTICS.md. Each test names
//! the row it checks; leaves are scripted (see `script.rs`).

mod script;

mod control;
mod decorators;
mod driving;
mod halting;
mod leaves;
mod subtrees;
