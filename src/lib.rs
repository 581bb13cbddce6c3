#![doc = include_str!("reference.md")]
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub use bt_macros::{bt, bt_file};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
pub use bt_runtime::*;

/// Trees loaded from text at run time and interpreted, with the compiled
/// trees' semantics: see the crate's own documentation.
#[cfg(feature = "dynamic")]
#[cfg_attr(docsrs, doc(cfg(feature = "dynamic")))]
pub use bt_dynamic as dynamic;

/// Live monitoring of a running tree in Groot2, over BehaviorTree.CPP's
/// Groot2 protocol: see the crate's own documentation.
#[cfg(feature = "groot2")]
#[cfg_attr(docsrs, doc(cfg(feature = "groot2")))]
pub use bt_groot2 as groot2;

/// What generated code wraps the trees' `registry()` methods in: they
/// exist only where `bt::dynamic` does, and the code `bt!` writes cannot
/// ask which features of `bt` are on.
#[cfg(feature = "dynamic")]
#[doc(hidden)]
#[macro_export]
macro_rules! __bt_dynamic {
    ($($items:tt)*) => { $($items)* };
}

/// Without the `dynamic` feature, trees have no `registry()`.
#[cfg(not(feature = "dynamic"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __bt_dynamic {
    ($($items:tt)*) => {};
}
