//! Runs one implementation for a number of decisions, for instruction
//! counting under callgrind (`instructions.sh` runs it twice per
//! implementation and divides the difference, so setup cancels out).
//!
//! `instructions <implementation> <decisions>`; `instructions list` names them.

use bt::Observer;
use bt_bench::generated::{Gen, Generated};
use bt_bench::scenarios::{game, seed, vacuum};
use std::hint::black_box;

struct Nothing;
impl Observer for Nothing {}

/// Runs `decide` `n` times over `inputs`, cyclically.
fn run<I: Copy>(inputs: &[I], n: usize, mut decide: impl FnMut(I)) {
    for i in 0..n {
        decide(black_box(inputs[i % inputs.len()]));
    }
}

const IMPLEMENTATIONS: &[&str] = &[
    "seed/if-then",
    "seed/bt",
    "seed/bt-observed",
    "seed/bt-custom",
    "seed/dynamic",
    "seed/box-dyn",
    "seed/bonsai",
    "seed/behaviortree-rs",
    "game-ai/if-then",
    "game-ai/bt",
    "game-ai/dynamic",
    "game-ai/box-dyn",
    "game-ai/bonsai",
    "game-ai/behaviortree-rs",
    "vacuum/state-machine",
    "vacuum/bt",
    "vacuum/dynamic",
    "vacuum/box-dyn",
    "vacuum/bonsai",
    "vacuum/behaviortree-rs",
    "generated-1000/bt",
];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(which), Some(n)) = (
        args.first(),
        args.get(1).and_then(|n| n.parse::<usize>().ok()),
    ) else {
        println!("{}", IMPLEMENTATIONS.join("\n"));
        return;
    };
    match which.as_str() {
        "seed/if-then" => run(&seed::inputs(), n, |mut a| {
            seed::if_then(&mut a);
            black_box(a.decision);
        }),
        "seed/bt" => {
            let mut t = seed::Explorer::new();
            run(&seed::inputs(), n, |mut a| {
                t.tick(&mut a);
                black_box(a.decision);
            })
        }
        "seed/bt-observed" => {
            let mut t = seed::Explorer::new();
            run(&seed::inputs(), n, |mut a| {
                t.tick_with(&mut a, &mut Nothing);
                black_box(a.decision);
            })
        }
        "seed/bt-custom" => {
            let mut t = seed::ExplorerCustom::new();
            run(&seed::inputs(), n, |mut a| {
                t.tick(&mut a);
                black_box(a.decision);
            })
        }
        "seed/dynamic" => {
            let mut t = seed::dynamic();
            run(&seed::inputs(), n, |mut a| {
                t.tick(&mut a);
                black_box(a.decision);
            })
        }
        "seed/box-dyn" => {
            let t = seed::boxed::build();
            run(&seed::inputs(), n, |mut a| {
                t.run(&mut a);
                black_box(a.decision);
            })
        }
        "seed/bonsai" => {
            let mut t = bt_bench::peers::bonsai::SeedBonsai::new();
            run(&seed::inputs(), n, |mut a| {
                t.decide(&mut a);
                black_box(a.decision);
            })
        }
        "seed/behaviortree-rs" => {
            let mut t = bt_bench::peers::btrs::SeedBtrs::new();
            run(&seed::inputs(), n, |mut a| {
                t.decide(&mut a);
                black_box(a.decision);
            })
        }
        "game-ai/if-then" => run(&game::inputs(), n, |mut e| {
            game::if_then(&mut e);
            black_box(e.decision);
        }),
        "game-ai/bt" => {
            let mut t = game::EnemyAi::new();
            run(&game::inputs(), n, |mut e| {
                t.tick(&mut e);
                black_box(e.decision);
            })
        }
        "game-ai/dynamic" => {
            let mut t = game::dynamic();
            run(&game::inputs(), n, |mut e| {
                t.tick(&mut e);
                black_box(e.decision);
            })
        }
        "game-ai/box-dyn" => {
            let t = game::boxed::build();
            run(&game::inputs(), n, |mut e| {
                t.run(&mut e);
                black_box(e.decision);
            })
        }
        "game-ai/bonsai" => {
            let mut t = bt_bench::peers::bonsai::GameBonsai::new();
            run(&game::inputs(), n, |mut e| {
                t.decide(&mut e);
                black_box(e.decision);
            })
        }
        "game-ai/behaviortree-rs" => {
            let mut t = bt_bench::peers::btrs::GameBtrs::new();
            run(&game::inputs(), n, |mut e| {
                t.decide(&mut e);
                black_box(e.decision);
            })
        }
        "vacuum/state-machine" => {
            let mut r = vacuum::Robot::default();
            run(&vacuum::inputs(), n, |x| {
                vacuum::sense(&mut r, x);
                vacuum::state_machine(&mut r);
                black_box(r.doing);
            })
        }
        "vacuum/bt" => {
            let (mut r, mut t) = (vacuum::Robot::default(), vacuum::Vacuum::new());
            run(&vacuum::inputs(), n, |x| {
                vacuum::sense(&mut r, x);
                t.tick(&mut r);
                black_box(r.doing);
            })
        }
        "vacuum/dynamic" => {
            let (mut r, mut t) = (vacuum::Robot::default(), vacuum::dynamic());
            run(&vacuum::inputs(), n, |x| {
                vacuum::sense(&mut r, x);
                t.tick(&mut r);
                black_box(r.doing);
            })
        }
        "vacuum/box-dyn" => {
            let (mut r, mut t) = (vacuum::Robot::default(), vacuum::boxed::build());
            run(&vacuum::inputs(), n, |x| {
                vacuum::sense(&mut r, x);
                t.tick(&mut r);
                black_box(r.doing);
            })
        }
        "vacuum/bonsai" => {
            let mut r = vacuum::Robot::default();
            let mut t = bt_bench::peers::bonsai::VacuumBonsai::new();
            run(&vacuum::inputs(), n, |x| {
                vacuum::sense(&mut r, x);
                t.tick(&mut r);
                black_box(r.doing);
            })
        }
        "vacuum/behaviortree-rs" => {
            let mut r = vacuum::Robot::default();
            let mut t = bt_bench::peers::btrs::VacuumBtrs::new();
            run(&vacuum::inputs(), n, |x| {
                vacuum::sense(&mut r, x);
                t.tick(&mut r);
                black_box(r.doing);
            })
        }
        "generated-1000/bt" => {
            let mut rng = bt_bench::inputs::Rng::new(0x1000);
            let inputs: Vec<u64> = (0..bt_bench::inputs::STATES)
                .map(|_| rng.next_u64())
                .collect();
            let (mut g, mut t) = (Gen::default(), Generated::new());
            run(&inputs, n, |bits| {
                g.bits = bits;
                black_box(t.tick_exactly_once(&mut g));
            })
        }
        other => {
            eprintln!("unknown implementation `{other}`; `instructions list` names them");
            std::process::exit(2);
        }
    }
}
