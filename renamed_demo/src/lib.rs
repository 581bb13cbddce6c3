//! Trees in a crate whose manifest renames the facade to `trees`: the
//! macro reads the manifest and names `::trees` in the generated code; a
//! tree that reaches the crate through a re-export names it with
//! `#![crate = PATH]`.

/// A door that opens, then reports it is open.
#[derive(Default)]
pub struct Door {
    /// Whether it is open.
    pub open: bool,
    /// Ticks spent opening.
    pub pushes: u32,
}

impl Door {
    fn push(&mut self) -> trees::Status {
        self.pushes += 1;
        if self.pushes >= 2 {
            self.open = true;
            trees::Status::Success
        } else {
            trees::Status::Running
        }
    }
}

trees::bt! {
    /// Opens the door unless it is open.
    pub tree Opener(door: Door) {
        fallback {
            condition(door.open)
            action(door.push())
            task(trees::Ticks::new(1))
        }
    }
}

/// The facade again, as a library that wraps it would re-export it.
pub mod engine {
    pub use trees as bt;
}

trees::bt! {
    #![crate = crate::engine::bt]
    /// The same tree, naming the crate through the re-export.
    pub tree Reexported(door: Door) {
        fallback {
            condition(door.open)
            action(door.push())
        }
    }
}

trees::bt_file!("src/closer.bt", crate = ::trees);
