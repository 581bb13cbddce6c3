#![doc = include_str!("reference.md")]
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub use bt_macros::{bt, bt_file};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
pub use bt_runtime::*;
