//! Behavior trees on a target without `std` or `alloc`: this crate is
//! `#![no_std]`, depends on the facade without its default features, and
//! defines its own panic handler, which is a duplicate lang item (E0152)
//! as soon as anything in its dependency graph links `std`. CI builds it.

#![no_std]

use bt::{Clock, Status, Task, bt};
use core::time::Duration;

/// A controller's state: a millisecond counter the firmware advances, and
/// a motor that takes a few ticks to reach its position.
pub struct Controller {
    /// Milliseconds since boot.
    pub millis: u64,
    /// Ticks the motor still needs.
    pub moving: u8,
    /// Whether the sensor sees the target.
    pub target: bool,
}

impl Clock for Controller {
    fn now(&self) -> Duration {
        Duration::from_millis(self.millis)
    }
}

impl Controller {
    fn step_motor(&mut self) -> Status {
        if self.moving == 0 {
            return Status::Success;
        }
        self.moving -= 1;
        Status::Running
    }
}

/// A calibration that takes three ticks: a stateful task, stored in the tree.
pub struct Calibrate {
    left: u8,
}

impl Task<Controller> for Calibrate {
    fn on_start(&mut self, _: &mut Controller) -> Status {
        self.left = 2;
        Status::Running
    }

    fn on_running(&mut self, _: &mut Controller) -> Status {
        self.left = self.left.saturating_sub(1);
        if self.left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }
}

bt! {
    /// Calibrates, then moves to the target within a second, pausing 10 ms
    /// between moves.
    pub tree Firmware(c: Controller) {
        sequence {
            task(Calibrate { left: 0 })
            timeout(1s) {
                fallback {
                    condition(c.target)
                    sequence {
                        action(c.step_motor())
                        sleep(10ms)
                    }
                }
            }
        }
    }
}

/// Ticks the firmware's tree once: what a main loop calls.
pub fn tick(tree: &mut Firmware, controller: &mut Controller) -> Status {
    tree.tick(controller)
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}
