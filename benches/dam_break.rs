//! Throughput of the solver on the seed paper's dam break at ~1.7 k, ~20 k and ~100 k fluid
//! particles: fluid particle-steps per second for a fixed number of steps.
//!
//! `cargo bench` (all cores) or `RAYON_NUM_THREADS=1 cargo bench` (one thread).

use sphfsi::{Case, Simulation};
use std::path::Path;
use std::time::Instant;

fn main() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/dam_break.toml");
    println!("threads: {}", rayon::current_num_threads());
    println!(
        "{:>10} {:>8} {:>10} {:>16} {:>14}",
        "particles", "steps", "wall (s)", "particle-steps/s", "ns/particle-step"
    );
    // dx = 1/29, 1/100 and 1/224 m: 1682, 20000 and 100352 particles in the 1 m × 2 m column.
    let mut breakdown = Vec::new();
    for (dx, steps) in [(1.0 / 29.0, 2000u64), (1.0 / 100.0, 300), (1.0 / 224.0, 80)] {
        let loaded = Case::load(&case, &[format!("discretization.dx={dx}")]).expect("case loads");
        let mut sim = Simulation::new(&loaded).expect("case builds");
        // A few steps to warm caches and let the flow start.
        for _ in 0..10 {
            sim.advance(f64::INFINITY).expect("no divergence");
        }
        let before = sim.phases;
        let t0 = Instant::now();
        for _ in 0..steps {
            sim.advance(f64::INFINITY).expect("no divergence");
        }
        let wall = t0.elapsed().as_secs_f64();
        breakdown.push((sim.fluid.len(), before, sim.phases, wall));
        let n = sim.fluid.len() as f64;
        let rate = n * steps as f64 / wall;
        println!(
            "{:>10} {:>8} {:>10.3} {:>16.3e} {:>14.1}",
            sim.fluid.len(),
            steps,
            wall,
            rate,
            1e9 / rate
        );
    }
    println!();
    println!("share of the step's wall time by phase (%)");
    print!("{:>10}", "particles");
    for (name, _) in sphfsi::profile::PhaseTimes::default().entries() {
        print!(" {name:>20}");
    }
    println!();
    for (n, before, after, wall) in breakdown {
        print!("{n:>10}");
        for ((_, a), (_, b)) in after.entries().iter().zip(before.entries()) {
            print!(" {:>20.1}", 100.0 * (a - b) / wall);
        }
        println!();
    }
}
