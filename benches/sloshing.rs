//! The sloshing tank (`cases/sloshing.toml`, 5000 fluid particles and 2456 wall particles
//! at its own spacing): what moving its walls costs a step. Three runs of the case step in
//! blocks that alternate (paired and interleaved on one machine, so that its drift
//! affects all alike) after a warm-up: the tank fixed with its water at rest; the tank and
//! its water moving at 0.5 m/s (the same flow, so the difference is the moving walls'
//! own work: placing their particles, re-sorting them into the cells they move to, the
//! frame's bookkeeping for the health monitor and the density diffusion); and the case as
//! it is, swaying (the sloshing flow's cost on top). Prints each one's fluid
//! particle-steps per second, the ratios of the paired blocks, and each phase a step.
//!
//! `BENCH_STEPS=n` steps per block (default 100), `BENCH_BLOCKS=n` blocks each (default
//! 5), `BENCH_SET="key=value;..."` case overrides (e.g. `discretization.dx=0.02`).

mod common;

use common::{block, env_or};
use sphfsi::Simulation;
use std::path::Path;

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    let steps = env_or("BENCH_STEPS", 100);
    let blocks = env_or("BENCH_BLOCKS", 5);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/sloshing.toml");
    let text = std::fs::read_to_string(&path).expect("the case");
    let fixed: String = text
        .lines()
        .filter(|l| !l.starts_with("motion = "))
        .map(|l| format!("{l}\n"))
        .collect();
    let sets = common::overrides();
    let gliding = fixed
        .replace(
            "fluid_side = \"inside\"\n",
            "fluid_side = \"inside\"\nmotion = { type = \"constant\", velocity = [0.5, 0.0] }\n",
        )
        .replace(
            "max = [1.0, 0.5]\n",
            "max = [1.0, 0.5]\nvelocity = [0.5, 0.0]\n",
        );
    let mut sims = [
        ("tank fixed", common::build(&fixed, "sloshing", &sets, 20)),
        (
            "tank gliding at 0.5 m/s",
            common::build(&gliding, "sloshing", &sets, 20),
        ),
        (
            "tank swaying (the case)",
            common::build(&text, "sloshing", &sets, 20),
        ),
    ];
    let n = sims[0].1.fluid.len() as f64;
    let mut times = vec![Vec::new(); sims.len()];
    for _ in 0..blocks {
        for (k, (_, sim)) in sims.iter_mut().enumerate() {
            times[k].push(block(sim, steps));
        }
    }
    let median = |v: &[f64]| {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!(
        "sloshing: {} fluid, {} boundary particles, {} threads, {steps} steps x {blocks} blocks",
        sims[0].1.fluid.len(),
        sims[0].1.boundary.len(),
        rayon::current_num_threads()
    );
    for (k, (name, _)) in sims.iter().enumerate() {
        let m = median(&times[k]);
        let ratios: Vec<f64> = times[k].iter().zip(&times[0]).map(|(a, b)| a / b).collect();
        let (lo, hi) = (
            ratios.iter().copied().fold(f64::INFINITY, f64::min),
            ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        println!(
            "{name}: {:.3e} particle-steps/s ({:.3} ms a step); against the fixed tank, \
             paired blocks: median {:.3} (range {lo:.3}-{hi:.3})",
            n / m,
            1e3 * m,
            median(&ratios)
        );
    }
    // Where the difference goes: each phase's time a step, over the whole run of each.
    let per_step = |s: &Simulation| {
        let p = &s.phases;
        let k = 1e3 / s.step as f64;
        format!(
            "neighbours {:.3}, density and forces {:.3}, walls {:.3}, moving the solids {:.3}, \
             integration {:.3}, health {:.3} ms",
            k * p.neighbour_search,
            k * (p.density_strain + p.forces),
            k * p.boundaries,
            k * p.rigid_coupling,
            k * p.integration,
            k * p.health
        )
    };
    for (name, sim) in &sims {
        println!("phases, {name}: {}", per_step(sim));
    }
}
