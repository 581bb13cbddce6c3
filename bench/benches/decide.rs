//! Time per decision: each scenario, each implementation, over the same
//! 2^20 pseudo-random states walked in windows of 1,024 (so the branch
//! predictor cannot learn them), plus the all-same-input case.
//! `cargo bench -p bt_bench --bench decide`; `report` turns the results
//! into the README's table and chart.
#![allow(missing_docs)] // criterion's macros define undocumented items

use bt::Observer;
use bt_bench::inputs::STATES;
use bt_bench::scenarios::{game, seed, vacuum};
use criterion::{
    BenchmarkGroup, Criterion, Throughput, black_box, criterion_group, criterion_main,
    measurement::WallTime,
};

/// Decisions per measured iteration.
const WINDOW: usize = 1024;

/// An observer that does nothing, to show observation costs nothing.
struct Nothing;
impl Observer for Nothing {}

/// Times `decide` over successive windows of `inputs`.
fn walk<I: Copy>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    inputs: &[I],
    mut decide: impl FnMut(I),
) {
    let mut at = 0;
    group.bench_function(name, |b| {
        b.iter(|| {
            for &input in &inputs[at..at + WINDOW] {
                decide(black_box(input));
            }
            at = (at + WINDOW) % STATES;
        })
    });
}

fn group<'a>(c: &'a mut Criterion, name: &str) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(WINDOW as u64));
    g
}

fn seed_agent(c: &mut Criterion) {
    let inputs = seed::inputs();
    let same = vec![inputs[0]; STATES];
    for (name, inputs) in [("seed", &inputs), ("seed-same-input", &same)] {
        let mut g = group(c, name);
        walk(&mut g, "if-then", inputs, |mut a| {
            seed::if_then(&mut a);
            black_box(a.decision);
        });
        let mut tree = seed::Explorer::new();
        walk(&mut g, "bt", inputs, |mut a| {
            tree.tick(&mut a);
            black_box(a.decision);
        });
        let mut tree = seed::Explorer::new();
        walk(&mut g, "bt-observed", inputs, |mut a| {
            tree.tick_with(&mut a, &mut Nothing);
            black_box(a.decision);
        });
        let mut tree = seed::dynamic();
        walk(&mut g, "dynamic", inputs, |mut a| {
            tree.tick(&mut a);
            black_box(a.decision);
        });
        let boxed = seed::boxed::build();
        walk(&mut g, "box-dyn", inputs, |mut a| {
            boxed.run(&mut a);
            black_box(a.decision);
        });
        peers::seed(&mut g, inputs);
        g.finish();
    }
}

fn enemy_ai(c: &mut Criterion) {
    let inputs = game::inputs();
    let mut g = group(c, "game-ai");
    walk(&mut g, "if-then", &inputs, |mut e| {
        game::if_then(&mut e);
        black_box(e.decision);
    });
    let mut tree = game::EnemyAi::new();
    walk(&mut g, "bt", &inputs, |mut e| {
        tree.tick(&mut e);
        black_box(e.decision);
    });
    let mut tree = game::dynamic();
    walk(&mut g, "dynamic", &inputs, |mut e| {
        tree.tick(&mut e);
        black_box(e.decision);
    });
    let boxed = game::boxed::build();
    walk(&mut g, "box-dyn", &inputs, |mut e| {
        boxed.run(&mut e);
        black_box(e.decision);
    });
    peers::game(&mut g, &inputs);
    g.finish();
}

/// The robot's state carries across ticks: each implementation drives its
/// own robot through the readings in order.
fn robot_vacuum(c: &mut Criterion) {
    let inputs = vacuum::inputs();
    let mut g = group(c, "vacuum");
    let mut robot = vacuum::Robot::default();
    walk(&mut g, "state-machine", &inputs, |r| {
        vacuum::sense(&mut robot, r);
        vacuum::state_machine(&mut robot);
        black_box(robot.doing);
    });
    let (mut robot, mut tree) = (vacuum::Robot::default(), vacuum::Vacuum::new());
    walk(&mut g, "bt", &inputs, |r| {
        vacuum::sense(&mut robot, r);
        tree.tick(&mut robot);
        black_box(robot.doing);
    });
    let (mut robot, mut tree) = (vacuum::Robot::default(), vacuum::dynamic());
    walk(&mut g, "dynamic", &inputs, |r| {
        vacuum::sense(&mut robot, r);
        tree.tick(&mut robot);
        black_box(robot.doing);
    });
    let (mut robot, mut boxed) = (vacuum::Robot::default(), vacuum::boxed::build());
    walk(&mut g, "box-dyn", &inputs, |r| {
        vacuum::sense(&mut robot, r);
        boxed.tick(&mut robot);
        black_box(robot.doing);
    });
    peers::vacuum(&mut g, &inputs);
    g.finish();
}

fn generated_tree(c: &mut Criterion) {
    let mut rng = bt_bench::inputs::Rng::new(0x1000);
    let inputs: Vec<u64> = (0..STATES).map(|_| rng.next_u64()).collect();
    let mut g = group(c, "generated-1000");
    let (mut ctx, mut tree) = (
        bt_bench::generated::Gen::default(),
        bt_bench::generated::Generated::new(),
    );
    walk(&mut g, "bt", &inputs, |bits| {
        ctx.bits = bits;
        black_box(tree.tick_exactly_once(&mut ctx));
    });
    g.finish();
}

/// The peer crates, where they express the scenario.
mod peers {
    use super::*;

    use bt_bench::peers::bonsai::{GameBonsai, SeedBonsai, VacuumBonsai};
    use bt_bench::peers::btrs::{GameBtrs, SeedBtrs, VacuumBtrs};

    pub fn seed(g: &mut BenchmarkGroup<'_, WallTime>, inputs: &[seed::Agent]) {
        let mut bonsai = SeedBonsai::new();
        walk(g, "bonsai", inputs, |mut a| {
            bonsai.decide(&mut a);
            black_box(a.decision);
        });
        let mut btrs = SeedBtrs::new();
        walk(g, "behaviortree-rs", inputs, |mut a| {
            btrs.decide(&mut a);
            black_box(a.decision);
        });
    }

    pub fn game(g: &mut BenchmarkGroup<'_, WallTime>, inputs: &[game::Enemy]) {
        let mut bonsai = GameBonsai::new();
        walk(g, "bonsai", inputs, |mut e| {
            bonsai.decide(&mut e);
            black_box(e.decision);
        });
        let mut btrs = GameBtrs::new();
        walk(g, "behaviortree-rs", inputs, |mut e| {
            btrs.decide(&mut e);
            black_box(e.decision);
        });
    }

    /// Each peer drives its own robot through the readings in order.
    pub fn vacuum(g: &mut BenchmarkGroup<'_, WallTime>, inputs: &[vacuum::Reading]) {
        let (mut robot, mut bonsai) = (vacuum::Robot::default(), VacuumBonsai::new());
        walk(g, "bonsai", inputs, |r| {
            vacuum::sense(&mut robot, r);
            bonsai.tick(&mut robot);
            black_box(robot.doing);
        });
        let (mut robot, mut btrs) = (vacuum::Robot::default(), VacuumBtrs::new());
        walk(g, "behaviortree-rs", inputs, |r| {
            vacuum::sense(&mut robot, r);
            btrs.tick(&mut robot);
            black_box(robot.doing);
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = seed_agent, enemy_ai, robot_vacuum, generated_tree
}
criterion_main!(benches);
