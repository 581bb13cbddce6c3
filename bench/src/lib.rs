//! The benchmark scenarios, each written several ways that decide the same:
//! hand-written if-then code, a `bt!` tree, the seed's object-oriented tree
//! ported to Rust with boxed nodes, and the BT crates users pick today.
//!
//! Every implementation of a scenario is checked to decide the same as the
//! if-then code on the benchmark's inputs before anything is timed
//! (`cargo test -p bt_bench`).

pub mod generated;
pub mod inputs;
pub mod peers;
pub mod scenarios;
