//! The trees of a crate that renamed the facade compile and tick, whether
//! the macro found the name in the manifest or was given a path.

use bt_renamed_demo::{Closer, Door, Opener, Reexported};
use trees::Status;

#[test]
fn trees_under_a_renamed_dependency_tick() {
    let mut door = Door::default();
    let mut opener = Opener::new();
    assert_eq!(opener.tick(&mut door), Status::Running);
    assert_eq!(opener.tick(&mut door), Status::Success);
    assert!(door.open);
    assert_eq!(Closer::new().tick(&mut door), Status::Success);
    assert!(!door.open);
    let mut again = Reexported::new();
    assert_eq!(again.tick(&mut door), Status::Success);
    assert_eq!(door.pushes, 3);
    // The trait, through the renamed crate.
    fn nodes<T: trees::Tree<Door>>() -> usize {
        T::NODES.len()
    }
    assert_eq!(nodes::<Opener>(), 4);
}
