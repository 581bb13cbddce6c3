//! Behavior trees loaded from text at run time and interpreted, with
//! exactly the semantics of the trees the `bt!` macro compiles.
//!
//! ```
//! use bt_dynamic::{DynTree, Registry};
//! use bt_runtime::Status;
//!
//! struct Guard { noise: bool, steps: u32 }
//!
//! let registry = Registry::<Guard>::new()
//!     .condition("g.noise", |g: &Guard| g.noise)
//!     .action("g.investigate()", |g: &mut Guard| { g.noise = false; Status::Success })
//!     .action("g.walk()", |g: &mut Guard| { g.steps += 1; Status::Running });
//! let mut tree = DynTree::load(
//!     "tree Patrol(g: Guard) {
//!          reactive_fallback {
//!              sequence { condition(g.noise) action(g.investigate()) }
//!              action(g.walk())
//!          }
//!      }",
//!     &registry,
//! )?;
//! let mut guard = Guard { noise: false, steps: 0 };
//! assert_eq!(tree.tick(&mut guard), Status::Running);
//! guard.noise = true;
//! assert_eq!(tree.tick(&mut guard), Status::Success);
//! assert_eq!(guard.steps, 1);
//! # Ok::<(), bt_dynamic::LoadError>(())
//! ```
//!
//! A [`Registry`] maps each Rust fragment a tree may contain (`g.noise`,
//! `g.walk()`) to a closure, by the fragment's canonical text
//! ([`bt_grammar::leaf_key`]). [`DynTree::load`] parses the text, resolves
//! every name once and lays the tree out; a name the registry lacks is a
//! [`LoadError`] that shows where it is, with the nearest registered name.
//! [`DynTree::reload`] swaps in a new text, keeping the old tree untouched
//! if the new one does not load.
//!
//! What the interpreter cannot do as the compiler does, and does instead:
//!
//! - `switch(EXPR)` patterns are not matched: the selector registered for
//!   `EXPR` says which pattern matched, by its text ([`Registry::switch`])
//!   or by position ([`Registry::switch_index`]).
//! - `delay`, `timeout` and `sleep` read the registry's clock
//!   ([`Registry::clock`], [`Registry::with_clock`]).
//! - `subtree(Name, PLACE)` runs on the part of the context a registered
//!   place projects to, with that part's own registry ([`Registry::place`]).
//! - Node metadata is an owned table ([`NodeMeta`]) rather than `'static`
//!   [`bt_runtime::NodeInfo`]s, with the same ids, kinds and labels; it
//!   lends them ([`NodeMeta::infos`] of [`DynTree::table`]) to the
//!   runtime's renderings and observers.
//!
//! [`DynTree::load_xml`] loads BehaviorTree.CPP v4 XML, as `btc import`
//! translates it (`bt_xml`), its errors shown at the XML's lines.
//!
//! Ticking never recurses over the tree, so a tree deep through its
//! subtrees cannot overflow the stack; custom nodes (`control(..)`,
//! `decorator(..)`), which tick their children through a handle, and placed
//! subtrees are the one place it recurses, as deep as they are nested.

mod build;
mod custom;
mod engine;
mod error;
#[doc(hidden)]
pub mod generated;
mod halt;
mod inplace;
mod leaf;
mod meta;
mod place;
mod registry;
mod tick;
mod tree;
mod xml;

pub use error::LoadError;
pub use meta::NodeMeta;
pub use registry::Registry;
pub use tree::DynTree;
