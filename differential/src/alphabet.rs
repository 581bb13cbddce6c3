//! The registry of the whole alphabet, for `DynTree::load`.

use crate::custom::{Chaos, Retick, Turns};
use crate::generate::{KEYS, SELECTOR_VALUES};
use crate::script::{Script, Step};
use bt_dynamic::Registry;

/// The text of each value `s.sel()` returns, as a switch's patterns write
/// it: the selector the registry gives the interpreter returns it, and a
/// switch with no arm of that text runs its `_` arm, as the compiled
/// `match` does.
const SELECTOR_TEXT: [&str; SELECTOR_VALUES as usize] = ["0", "1", "2", "3", "4"];

/// Every leaf, guard, hook, task, custom node, selector and place a
/// generated tree may name, under its canonical text (`s.a(3)`), with the
/// script's clock. The place `*s.arm()` has the same entries but places.
pub fn registry() -> Registry<Script> {
    let arm = leaves();
    leaves().place("*s.arm()", |s: &mut Script| s.arm(), arm)
}

/// The registry but its place.
fn leaves() -> Registry<Script> {
    let mut r = Registry::<Script>::new().with_clock();
    for k in 0..KEYS {
        r = r
            .condition_mut(&format!("s.c({k})"), move |s: &mut Script| s.c(k))
            .action(&format!("s.a({k})"), move |s: &mut Script| s.a(k))
            .action(&format!("s.u({k})"), move |s: &mut Script| s.u(k))
            .action(&format!("s.b({k})"), move |s: &mut Script| s.b(k))
            .condition_mut(&format!("s.g({k})"), move |s: &mut Script| s.g(k))
            .action(&format!("s.h({k})"), move |s: &mut Script| s.h(k))
            .task(&format!("Step::new({k})"), move || Step::new(k));
    }
    r.switch("s.sel()", |s: &mut Script| {
        SELECTOR_TEXT[usize::from(s.sel())]
    })
    .control("Turns::default()", Turns::default)
    .decorator("Retick::default()", Retick::default)
    .control("Chaos::default()", Chaos::default)
    .decorator("Chaos::default()", Chaos::default)
}
