//! What the case benches share: their settings from the environment, building a case
//! past its first steps, and timing a block of steps.

use sphfsi::{Case, Simulation};
use std::time::Instant;

/// `var` as a number, `default` without it.
pub fn env_or(var: &str, default: u64) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// `BENCH_SET="key=value;..."`: the case overrides.
pub fn overrides() -> Vec<String> {
    std::env::var("BENCH_SET")
        .map(|s| {
            s.split(';')
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect()
        })
        .unwrap_or_default()
}

/// The case `text` (named `name`) with `sets`, built and advanced `warm_up` steps.
pub fn build(text: &str, name: &str, sets: &[String], warm_up: usize) -> Simulation {
    let loaded = Case::from_text(text, name, sets).expect("case loads");
    let mut sim = Simulation::new(&loaded).expect("case builds");
    for _ in 0..warm_up {
        sim.advance(f64::INFINITY).expect("no divergence");
    }
    sim
}

/// Seconds per step over `steps` steps.
pub fn block(sim: &mut Simulation, steps: u64) -> f64 {
    let t = Instant::now();
    for _ in 0..steps {
        sim.advance(f64::INFINITY).expect("no divergence");
    }
    t.elapsed().as_secs_f64() / steps as f64
}
