//! Runtime types for behavior trees compiled by the `bt!` macro.
//!
//! This crate is `no_std` and allocation-free. Users normally depend on the
//! facade crate `bt`, which re-exports everything here together with the macro.
//!
//! ```
//! use bt_runtime::{Status, IntoStatus};
//!
//! assert_eq!(true.into_status(), Status::Success);
//! assert_eq!(().into_status(), Status::Success);
//! assert_eq!(Status::Running.wire_code(), 1);
//! ```
#![no_std]

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
pub mod btlog;

mod action;
mod clock;
mod node;
mod observe;
mod observer;
pub mod render;
mod status;
mod task;
mod tree;

#[doc(hidden)]
pub mod __private;

pub use action::IntoStatus;
pub use clock::{Clock, ManualClock};
pub use node::{NodeId, NodeInfo, NodeKind};
pub use observe::{Both, NodeStats, Recorder, Stats, TransitionLogger};
pub use observer::{NoObserver, Observer, Offset};
pub use status::{IDLE_WIRE_CODE, Status};
pub use task::{Task, Ticks, Wait};
pub use tree::{SubtreeContext, Tree};
