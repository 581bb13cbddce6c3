//! Differential testing of bt's two engines: random trees over one
//! alphabet of leaves, compiled by `bt!` (through `btc::expand`, in the
//! build script) and interpreted by `bt::dynamic`, stepped together over
//! identical scripts and compared call by call, event by event.
//!
//! - [`generate`]: random DSL texts, deterministic from a seed, using every
//!   node kind, guard and hook.
//! - [`Script`]: the context they run on, whose leaves return a seeded
//!   plan and log every call; [`Step`], [`Turns`], [`Retick`] and
//!   [`Chaos`]: the task and custom nodes of the alphabet; [`registry`]: all of it for the
//!   interpreter.
//! - [`Twin`]: both engines over one text, compared step by step.
//! - [`solo`]: the interpreter alone, watched for the halt invariants.
//!
//! The build script compiles the corpus, 240 trees by default;
//! `tests/differential.rs` drives each over 3 scripts of 200 steps. For a
//! longer hunt, set `BT_DIFFERENTIAL_TREES` (when building),
//! `BT_DIFFERENTIAL_SCRIPTS` and `BT_DIFFERENTIAL_STEPS` (when testing):
//!
//! ```text
//! BT_DIFFERENTIAL_TREES=1500 BT_DIFFERENTIAL_SCRIPTS=10 BT_DIFFERENTIAL_STEPS=400 \
//!     cargo test -p bt_differential --test differential -- --nocapture
//! ```

mod alphabet;
mod custom;
pub mod generate;
mod script;
pub mod solo;
mod twin;

pub use alphabet::registry;
pub use custom::{Chaos, Retick, Turns};
pub use script::{Call, Custom, Mark, Script, Step, Violation};
pub use twin::{Disagreement, Driver, Event, Events, MAX_PASSES, Op, Record, Tally, Twin, plan};
