//! The floating box in waves (`cases/floating_box_waves.toml`, ~22 k fluid particles at its
//! own spacing): the step's cost, and what its wave parts add to it, an absorbing zone
//! (one is added over the beach, x = 8 to 12 m) and the gauges' reading.
//!
//! Steps of the case with the zone and without it alternate in blocks (paired and
//! interleaved on one machine, so that its drift affects both alike) after a warm-up;
//! the gauges' three readings are timed on their own and charged at the case's gauge
//! interval. Prints the fluid particle-steps per second, the zone's and the gauges' share
//! of a step, and both together.
//!
//! `BENCH_STEPS=n` steps per block (default 40), `BENCH_BLOCKS=n` blocks each (default 5),
//! `BENCH_SET="key=value;..."` case overrides (e.g. `discretization.dx=0.02`).

mod common;

use common::{block, env_or};
use std::path::Path;
use std::time::Instant;

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let steps = env_or("BENCH_STEPS", 40);
    let blocks = env_or("BENCH_BLOCKS", 5);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/floating_box_waves.toml");
    let text = std::fs::read_to_string(&path).expect("the case");
    let zoned = format!("{text}\n[damping.beach]\nx = [8.0, 12.0]\n");
    let sets = common::overrides();
    let mut plain = common::build(&text, "floating_box_waves", &sets, 3);
    let mut with_zone = common::build(&zoned, "floating_box_waves", &sets, 3);
    let (mut t_plain, mut t_zone) = (Vec::new(), Vec::new());
    for _ in 0..blocks {
        t_plain.push(block(&mut plain, steps));
        t_zone.push(block(&mut with_zone, steps));
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (step, step_zone) = (median(&mut t_plain), median(&mut t_zone));
    // The gauges' readings, as `gauges.csv` takes them.
    let xs: Vec<f64> = plain.case.gauges.values().map(|g| g.x).collect();
    let reads = 50;
    let t = Instant::now();
    for _ in 0..reads {
        for &x in &xs {
            std::hint::black_box(plain.surface_height(x));
        }
    }
    let reading = t.elapsed().as_secs_f64() / reads as f64;
    let interval = plain
        .case
        .output
        .gauge_interval
        .unwrap_or(plain.case.time.output_interval);
    let per_step = reading * (plain.dt / interval).min(1.0);
    let n = plain.fluid.len();
    println!(
        "floating_box_waves: {n} fluid particles, {} threads, {blocks} × {steps} steps each",
        rayon::current_num_threads()
    );
    println!(
        "  step {:.3} ms ({:.3e} particle-steps/s); with the zone {:.3} ms: zone {:+.2} % of a step",
        1e3 * step,
        n as f64 / step,
        1e3 * step_zone,
        100.0 * (step_zone / step - 1.0)
    );
    println!(
        "  {} gauges read in {:.3} ms; every {interval} s (a step is {:.3e} s): {:.3} % of a step",
        xs.len(),
        1e3 * reading,
        plain.dt,
        100.0 * per_step / step
    );
    println!(
        "  zone and gauges together: {:.2} % of a step",
        100.0 * ((step_zone - step) + per_step) / step
    );
}
