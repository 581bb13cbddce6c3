//! Tick-by-tick tests of the interpreter against docs/semantics.md, each
//! naming the row it checks. Every tree is also compiled with `bt!` from
//! the same text, and both engines are stepped together (`pair.rs`): same
//! statuses, calls, halts, observer events and node metadata throughout.
//! The scenarios are those of the facade's own semantics tests.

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
mod parallel;
mod subtrees;
mod tasks;
mod timed;
