//! Generated code names everything by absolute path, so it compiles without
//! the prelude and beside user types that shadow the names it uses.
#![no_implicit_prelude]

mod shadowing {
    // User types named like the ones generated code uses.
    #[allow(dead_code)]
    pub struct Result;
    #[allow(dead_code)]
    pub struct Option;
    #[allow(dead_code)]
    pub enum Status {
        Fine,
    }
    #[allow(dead_code)]
    pub struct Default;
    #[allow(dead_code)]
    pub trait Tree {}
    #[allow(dead_code)]
    pub fn drop() {}

    pub struct Ctx {
        pub ok: bool,
        pub runs: u32,
        pub halts: u32,
    }

    impl Ctx {
        pub fn work(&mut self) -> ::bt::Status {
            self.runs += 1;
            if self.runs % 2 == 1 {
                ::bt::Status::Running
            } else {
                ::bt::Status::Success
            }
        }
    }

    ::bt::bt! {
        pub tree Hygienic(ctx: Ctx) {
            reactive_fallback {
                inverter { condition(ctx.ok) }
                #[on_halted(ctx.halts += 1)]
                sequence_with_memory {
                    action(ctx.work())
                    subtree(Leafy)
                }
            }
        }
        pub tree Leafy(ctx: Ctx) { force_success { action(()) } }
    }
}

#[test]
fn compiles_without_prelude_and_beside_shadowing_types() {
    use shadowing::{Ctx, Hygienic};
    let mut ctx = Ctx {
        ok: true,
        runs: 0,
        halts: 0,
    };
    let mut tree = Hygienic::new();
    ::core::assert_eq!(tree.tick(&mut ctx), ::bt::Status::Running);
    ::core::assert_eq!(tree.tick(&mut ctx), ::bt::Status::Success);
    ::core::assert_eq!(tree.tick(&mut ctx), ::bt::Status::Running);
    ctx.ok = false;
    ::core::assert_eq!(tree.tick(&mut ctx), ::bt::Status::Success);
    ::core::assert_eq!(ctx.halts, 1);
    let _ = shadowing::Status::Fine;
}
