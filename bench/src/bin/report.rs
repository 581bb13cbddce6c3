//! The README's benchmark table and chart: times from criterion's results
//! (run `cargo bench -p bt_bench --bench decide` first), allocations per
//! decision counted here with a counting allocator (so timings stay clean),
//! and the size of each tree's state.
//!
//! `cargo run --release -p bt_bench --bin report` prints the Markdown table
//! and writes `bench/chart.svg`.

use bt_bench::scenarios::{game, seed, vacuum};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};
use std::alloc::System;
use std::fmt::Write;
use std::hint::black_box;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// An observer that does nothing.
struct Nothing;
impl bt::Observer for Nothing {}

/// Decisions per criterion iteration (benches/decide.rs).
const WINDOW: f64 = 1024.0;

/// One row: what a decision costs one implementation of one scenario.
struct Row {
    scenario: &'static str,
    implementation: &'static str,
    nanos: Option<f64>,
    allocations: f64,
    /// Bytes of state: the tree struct, or the heap its construction took.
    state: String,
}

/// The mean time per decision criterion measured, in nanoseconds.
fn nanos(scenario: &str, implementation: &str) -> Option<f64> {
    let path = format!(
        "{}/../target/criterion/{scenario}/{implementation}/new/estimates.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).ok()?;
    // The file is criterion's JSON: {"mean":{"confidence_interval":{...},"point_estimate":N,...
    let mean = &text[text.find("\"mean\"")?..];
    let at = mean.find("\"point_estimate\":")? + "\"point_estimate\":".len();
    let number: String = mean[at..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == 'e' || *c == '-')
        .collect();
    Some(number.parse::<f64>().ok()? / WINDOW)
}

/// Allocations per decision over `n` decisions.
fn allocations(n: usize, mut decide: impl FnMut(usize)) -> f64 {
    let region = Region::new(GLOBAL);
    for i in 0..n {
        decide(i);
    }
    region.change().allocations as f64 / n as f64
}

/// Bytes allocated while building something: the heap a boxed tree holds.
fn heap<T>(build: impl FnOnce() -> T) -> (T, usize) {
    let region = Region::new(GLOBAL);
    let value = build();
    let change = region.change();
    (
        value,
        change
            .bytes_allocated
            .saturating_sub(change.bytes_deallocated),
    )
}

fn rows() -> Vec<Row> {
    const N: usize = 10_000;
    let mut rows = Vec::new();
    let mut row = |scenario, implementation, allocations, state: String| {
        rows.push(Row {
            scenario,
            implementation,
            nanos: nanos(scenario, implementation),
            allocations,
            state,
        });
    };
    let inputs = seed::inputs();
    row(
        "seed",
        "if-then",
        allocations(N, |i| seed::if_then(&mut black_box(inputs[i]))),
        "0 B".into(),
    );
    let mut t = seed::Explorer::new();
    row(
        "seed",
        "bt",
        allocations(N, |i| forget(t.tick(&mut black_box(inputs[i])))),
        bytes(size_of::<seed::Explorer>()),
    );
    let mut t = seed::Explorer::new();
    let mut nothing = Nothing;
    let a = allocations(N, |i| {
        forget(t.tick_with(&mut black_box(inputs[i]), &mut nothing))
    });
    row("seed", "bt-observed", a, bytes(size_of::<seed::Explorer>()));
    let (boxed, size) = heap(seed::boxed::build);
    row(
        "seed",
        "box-dyn",
        allocations(N, |i| forget(boxed.run(&mut black_box(inputs[i])))),
        format!("{} heap", bytes(size)),
    );
    let (mut bonsai, size) = heap(bt_bench::peers::bonsai::SeedBonsai::new);
    row(
        "seed",
        "bonsai",
        allocations(N, |i| bonsai.decide(&mut black_box(inputs[i]))),
        format!("{} heap", bytes(size)),
    );
    let (mut btrs, size) = heap(bt_bench::peers::btrs::SeedBtrs::new);
    row(
        "seed",
        "behaviortree-rs",
        allocations(N, |i| btrs.decide(&mut black_box(inputs[i]))),
        format!("{} heap", bytes(size)),
    );

    let inputs = game::inputs();
    row(
        "game-ai",
        "if-then",
        allocations(N, |i| game::if_then(&mut black_box(inputs[i]))),
        "0 B".into(),
    );
    let mut t = game::EnemyAi::new();
    row(
        "game-ai",
        "bt",
        allocations(N, |i| forget(t.tick(&mut black_box(inputs[i])))),
        bytes(size_of::<game::EnemyAi>()),
    );
    let (boxed, size) = heap(game::boxed::build);
    row(
        "game-ai",
        "box-dyn",
        allocations(N, |i| forget(boxed.run(&mut black_box(inputs[i])))),
        format!("{} heap", bytes(size)),
    );
    let (mut bonsai, size) = heap(bt_bench::peers::bonsai::GameBonsai::new);
    row(
        "game-ai",
        "bonsai",
        allocations(N, |i| bonsai.decide(&mut black_box(inputs[i]))),
        format!("{} heap", bytes(size)),
    );
    let (mut btrs, size) = heap(bt_bench::peers::btrs::GameBtrs::new);
    row(
        "game-ai",
        "behaviortree-rs",
        allocations(N, |i| btrs.decide(&mut black_box(inputs[i]))),
        format!("{} heap", bytes(size)),
    );

    let inputs = vacuum::inputs();
    let mut r = vacuum::Robot::default();
    let sm = allocations(N, |i| {
        vacuum::sense(&mut r, inputs[i]);
        vacuum::state_machine(&mut r);
    });
    row("vacuum", "state-machine", sm, "0 B".into());
    let (mut r, mut t) = (vacuum::Robot::default(), vacuum::Vacuum::new());
    let a = allocations(N, |i| {
        vacuum::sense(&mut r, inputs[i]);
        t.tick(&mut r);
    });
    row("vacuum", "bt", a, bytes(size_of::<vacuum::Vacuum>()));
    let (mut boxed, size) = heap(vacuum::boxed::build);
    let mut r = vacuum::Robot::default();
    let a = allocations(N, |i| {
        vacuum::sense(&mut r, inputs[i]);
        boxed.tick(&mut r);
    });
    row("vacuum", "box-dyn", a, format!("{} heap", bytes(size)));
    let (mut bonsai, size) = heap(bt_bench::peers::bonsai::VacuumBonsai::new);
    let mut r = vacuum::Robot::default();
    let a = allocations(N, |i| {
        vacuum::sense(&mut r, inputs[i]);
        bonsai.tick(&mut r);
    });
    row("vacuum", "bonsai", a, format!("{} heap", bytes(size)));
    let (mut btrs, size) = heap(bt_bench::peers::btrs::VacuumBtrs::new);
    let mut r = vacuum::Robot::default();
    let a = allocations(N, |i| {
        vacuum::sense(&mut r, inputs[i]);
        btrs.tick(&mut r);
    });
    row(
        "vacuum",
        "behaviortree-rs",
        a,
        format!("{} heap", bytes(size)),
    );

    let mut rng = bt_bench::inputs::Rng::new(0x1000);
    let bits: Vec<u64> = (0..N).map(|_| rng.next_u64()).collect();
    let (mut g, mut t) = (
        bt_bench::generated::Gen::default(),
        bt_bench::generated::Generated::new(),
    );
    let a = allocations(N, |i| {
        g.bits = bits[i];
        t.tick_exactly_once(&mut g);
    });
    row(
        "generated-1000",
        "bt",
        a,
        bytes(size_of::<bt_bench::generated::Generated>()),
    );
    rows
}

/// Keeps a result alive so the decision is not optimised away.
fn forget<T>(value: T) {
    black_box(value);
}

fn bytes(n: usize) -> String {
    format!("{n} B")
}

fn table(rows: &[Row]) -> String {
    let mut out = String::from(
        "| scenario | implementation | time / decision | vs baseline | allocations / decision | state |\n",
    );
    out.push_str("| --- | --- | ---: | ---: | ---: | ---: |\n");
    for r in rows {
        let base = rows
            .iter()
            .find(|b| b.scenario == r.scenario)
            .and_then(|b| b.nanos);
        let time = r.nanos.map_or("–".into(), |t| format!("{t:.1} ns"));
        let ratio = match (r.nanos, base) {
            (Some(t), Some(b)) => format!("{:.2}x", t / b),
            _ => "–".into(),
        };
        let allocations = if r.allocations == 0.0 {
            "0".to_owned()
        } else {
            format!("{:.1}", r.allocations)
        };
        let _ = writeln!(
            out,
            "| {} | {} | {time} | {ratio} | {allocations} | {} |",
            r.scenario, r.implementation, r.state
        );
    }
    out
}

/// Horizontal bars on a log scale, one group per scenario.
fn chart(rows: &[Row]) -> String {
    let timed: Vec<&Row> = rows.iter().filter(|r| r.nanos.is_some()).collect();
    let (left, width, bar, gap) = (260.0, 520.0, 18.0, 6.0);
    let (lo, hi) = (0.1f64, 10_000.0f64);
    let x = |ns: f64| {
        left + width * (ns.clamp(lo, hi).log10() - lo.log10()) / (hi.log10() - lo.log10())
    };
    let height = 60.0 + timed.len() as f64 * (bar + gap) + 40.0;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{height}\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n",
        left + width + 120.0
    );
    let _ = writeln!(svg, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    let _ = writeln!(
        svg,
        "<text x=\"10\" y=\"22\" font-size=\"15\">Time per decision (ns, log scale; lower is faster)</text>"
    );
    for decade in [0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0] {
        let px = x(decade);
        let _ = writeln!(
            svg,
            "<line x1=\"{px:.1}\" y1=\"40\" x2=\"{px:.1}\" y2=\"{:.1}\" stroke=\"#ddd\"/>",
            height - 30.0
        );
        let _ = writeln!(
            svg,
            "<text x=\"{px:.1}\" y=\"{:.1}\" text-anchor=\"middle\" fill=\"#666\">{decade}</text>",
            height - 14.0
        );
    }
    for (i, r) in timed.iter().enumerate() {
        let y = 50.0 + i as f64 * (bar + gap);
        let ns = r.nanos.unwrap_or(lo);
        let fill = if r.implementation.starts_with("bt") {
            "#1e66f5"
        } else {
            "#9ca0b0"
        };
        let _ = writeln!(
            svg,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{} / {}</text>",
            left - 8.0,
            y + 13.0,
            r.scenario,
            r.implementation
        );
        let _ = writeln!(
            svg,
            "<rect x=\"{left}\" y=\"{y:.1}\" width=\"{:.1}\" height=\"{bar}\" fill=\"{fill}\"/>",
            (x(ns) - left).max(1.0)
        );
        let _ = writeln!(
            svg,
            "<text x=\"{:.1}\" y=\"{:.1}\">{ns:.1} ns</text>",
            x(ns) + 6.0,
            y + 13.0
        );
    }
    svg.push_str("</svg>\n");
    svg
}

/// The seed's implementations again on one state repeated: branches
/// predicted perfectly, the best case for branchy code.
fn with_same_input(rows: Vec<Row>) -> Vec<Row> {
    let mut out = Vec::new();
    for r in rows {
        let same = (r.scenario == "seed").then(|| Row {
            scenario: "seed-same-input",
            implementation: r.implementation,
            nanos: nanos("seed-same-input", r.implementation),
            allocations: r.allocations,
            state: r.state.clone(),
        });
        out.push(r);
        out.extend(same);
    }
    // Keep each scenario's rows together, in first-seen order.
    let mut order: Vec<&str> = Vec::new();
    for r in &out {
        if !order.contains(&r.scenario) {
            order.push(r.scenario);
        }
    }
    let mut sorted: Vec<Row> = Vec::new();
    for s in order {
        sorted.extend(out.iter().filter(|r| r.scenario == s).map(|r| Row {
            state: r.state.clone(),
            ..*r
        }));
    }
    sorted
}

/// The growth of expansion time with tree size, from the `expand` bench.
fn expansion() -> Option<String> {
    let at = |n: &str| nanos("expand", n).map(|t| t * WINDOW);
    let (a, b, c) = (at("100")?, at("1000")?, at("10000")?);
    Some(format!(
        "| 100 nodes | 1,000 nodes | 10,000 nodes | 10x growth (100 to 1,000) | 10x growth (1,000 to 10,000) |\n| ---: | ---: | ---: | ---: | ---: |\n| {:.2} ms | {:.1} ms | {:.0} ms | {:.1}x | {:.1}x |\n",
        a / 1e6,
        b / 1e6,
        c / 1e6,
        b / a,
        c / b
    ))
}

fn main() {
    let rows = with_same_input(rows());
    print!("{}", table(&rows));
    if let Some(expansion) = expansion() {
        println!();
        print!("{expansion}");
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/chart.svg");
    std::fs::write(path, chart(&rows)).expect("write the chart");
    eprintln!("wrote {path}");
}
