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
//!
//! A tree's state is plain data: `Guard` above is `Copy`, `Eq` and `Hash`,
//! so a save game or a rollback copies it with the world.
//!
//! ```
//! # use bt::{bt, Status};
//! # pub struct Agent { pub enemy_visible: bool }
//! bt! {
//!     tree Watch(agent: Agent) {
//!         sequence { condition(agent.enemy_visible) action(Status::Running) }
//!     }
//! }
//! let mut agent = Agent { enemy_visible: true };
//! let mut tree = Watch::new();
//! tree.tick(&mut agent);
//! let saved = tree; // mid-run: the action is running
//! assert_ne!(saved, Watch::new());
//! assert_eq!(format!("{saved:?}"), "Watch { sequence_0: 2, .. }");
//! ```
//!
//! # Custom nodes
//!
//! `control(EXPR) { .. }` and `decorator(EXPR) { .. }` take your own
//! [`Control`] or [`Decorator`]: its `tick` gets a handle on the children
//! ([`Children`], [`Child`]) that the generated code implements with a
//! `match` on the child's index.
//!
//! ```
//! use bt::{bt, Child, Decorator, Status};
//!
//! /// Fails once its child has been ticked `limit` times.
//! struct Budget {
//!     left: u32,
//! }
//!
//! impl<C: ?Sized> Decorator<C> for Budget {
//!     fn tick<K: Child<C>>(&mut self, ctx: &mut C, child: &mut K) -> Status {
//!         if self.left == 0 {
//!             return Status::Failure; // a running child is halted for us
//!         }
//!         self.left -= 1;
//!         child.tick(ctx)
//!     }
//! }
//!
//! bt! {
//!     tree Limited(count: u32) {
//!         decorator(Budget { left: 2 }) {
//!             action(*count += 1)
//!         }
//!     }
//! }
//!
//! let (mut tree, mut count) = (Limited::new(), 0);
//! let statuses: Vec<_> = (0..3).map(|_| tree.tick(&mut count)).collect();
//! assert_eq!(statuses, [Status::Success, Status::Success, Status::Failure]);
//! assert_eq!(count, 2);
//! ```
//!
//! Features: `std` (on by default) adds the `.btlog` writer; `serde` adds
//! `Serialize` and `Deserialize` of every tree's state where its tasks and
//! subtrees have them.
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub use bt_macros::{bt, bt_file};

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
pub use bt_runtime::*;
