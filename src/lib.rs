//! Behavior trees compiled to allocation-free Rust at compile time.
//!
//! ```
//! use bt::{bt, Status};
//!
//! pub struct Agent {
//!     pub enemy_visible: bool,
//!     pub shots: u32,
//! }
//!
//! bt! {
//!     /// Shoot at a visible enemy, otherwise wait.
//!     pub tree Guard(agent: Agent) {
//!         fallback {
//!             sequence {
//!                 condition(agent.enemy_visible)
//!                 action(agent.shots += 1)
//!             }
//!             action(Status::Running)
//!         }
//!     }
//! }
//!
//! let mut agent = Agent { enemy_visible: true, shots: 0 };
//! let mut tree = Guard::new();
//! assert_eq!(tree.tick(&mut agent), Status::Success);
//! agent.enemy_visible = false;
//! assert_eq!(tree.tick(&mut agent), Status::Running);
//! assert_eq!(agent.shots, 1);
//! ```
#![no_std]

pub use bt_macros::{bt, bt_file};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
pub use bt_runtime::*;
