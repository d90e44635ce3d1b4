//! salva2d (DFSPH) on the seed paper's dam break, for comparison with `cases/dam_break.toml`:
//! a 1 m × 2 m water column against the left wall of a 4 m wide tank, released at t = 0.
//!
//! Prints, at the Martin & Moyce (1952) table's times T = t sqrt(2g/a), the surge front
//! Z = x_front/a (x_front: the rightmost particle plus dx/2, sphfsi's definition), the
//! front's RMS deviation from the experiment, and the wall time per simulated second.
//!
//! `cargo run --release -- [dx] [end]` (defaults: dx = 0.01 m, 20 000 particles; end = 1 s);
//! `cargo run --release -- --sphfsi out/dam_break/timeseries.csv [end]` gives the same front
//! measure for a sphfsi run.
//! `RAYON_NUM_THREADS` sets the threads.

use salva2d::LiquidWorld;
use salva2d::kernel::CubicSplineKernel;
use salva2d::math::Vector;
use salva2d::object::interaction_groups::InteractionGroups;
use salva2d::object::{Boundary, Fluid};
use salva2d::solver::{DFSPHSolver, XSPHViscosity};
use std::time::Instant;

const G: f32 = 9.81;
const A: f32 = 1.0; // column width (m)
const H: f32 = 2.0; // column height (m)
const TANK: f32 = 4.0;

/// Martin & Moyce (1952), Table 2, n² = 2: the table sphfsi's tests compare with.
const EXPERIMENT: &str =
    include_str!("../../../assets/reference/martin_moyce1952_front_n2_2_table2.csv");

fn experiment() -> Vec<(f32, f32)> {
    EXPERIMENT
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .filter_map(|l| {
            let mut c = l.split(',');
            Some((c.next()?.parse().ok()?, c.next()?.parse().ok()?))
        })
        .collect()
}

/// The delay of the experiment's release in T, as the literature corrects for it: Lethe's
/// dam-break example (chaos-polymtl/lethe, examples/multiphysics/dam-break) shifts the
/// simulated time by +0.175 in T before comparing with this table. A published value,
/// not fitted here: the second RMS below uses it as it is, for both codes.
const RELEASE_DELAY_T: f32 = 0.175;

/// The front measures of sphfsi's `tests/dam_break.rs`: the RMS of the relative deviation
/// from the experiment at the table's times up to T = 3 (as the columns are, and with the
/// simulated clock started [`RELEASE_DELAY_T`] late: Z_sim(T - 0.175) against Z_exp(T)),
/// and the least-squares slope dZ/dT over 1.5 ≤ T ≤ 3 against the experiment's (the slope
/// does not see the delay of the experiment's gate, which the offset does).
fn deviation(samples: &[(f32, f32)]) -> String {
    let interp = |t: f32| {
        samples
            .windows(2)
            .find(|w| w[0].0 <= t && t <= w[1].0)
            .map(|w| w[0].1 + (t - w[0].0) / (w[1].0 - w[0].0) * (w[1].1 - w[0].1))
    };
    let exp = experiment();
    let rms_with_delay = |delay: f32| {
        let rel: Vec<f64> = exp
            .iter()
            .filter(|p| p.0 <= 3.0)
            .filter_map(|&(t, z)| Some(((interp(t - delay)? - z) / z) as f64))
            .collect();
        let rms = (rel.iter().map(|e| e * e).sum::<f64>() / rel.len().max(1) as f64).sqrt();
        (rms, rel.len())
    };
    // The front at the table's own times, for a side-by-side table of the two codes.
    let at_table: Vec<String> = exp
        .iter()
        .filter(|p| p.0 <= 3.0)
        .map(|&(t, z)| match interp(t) {
            Some(zs) => format!("T = {t:.2}: Z = {zs:.3} (experiment {z:.2})"),
            None => format!("T = {t:.2}: no sample (experiment {z:.2})"),
        })
        .collect();
    println!("front at the experiment's times: {}", at_table.join("; "));
    let (rms, points) = rms_with_delay(0.0);
    let (rms_delayed, points_delayed) = rms_with_delay(RELEASE_DELAY_T);
    let slope = |pts: &[(f32, f32)]| {
        let p: Vec<(f64, f64)> = pts
            .iter()
            .filter(|p| (1.5..=3.0).contains(&p.0))
            .map(|&(t, z)| (t as f64, z as f64))
            .collect();
        let n = p.len() as f64;
        let (mt, mz) = (
            p.iter().map(|q| q.0).sum::<f64>() / n,
            p.iter().map(|q| q.1).sum::<f64>() / n,
        );
        p.iter().map(|q| (q.0 - mt) * (q.1 - mz)).sum::<f64>()
            / p.iter().map(|q| (q.0 - mt).powi(2)).sum::<f64>()
    };
    let (s_sim, s_exp) = (slope(samples), slope(&exp));
    format!(
        "front vs Martin & Moyce: RMS relative deviation (T <= 3, {points} points) {:.1} %, with the release delay of {RELEASE_DELAY_T} in T ({points_delayed} points) {:.1} %; slope dZ/dT over 1.5-3 {:.3} vs {:.3} ({:+.1} %)",
        100.0 * rms,
        100.0 * rms_delayed,
        s_sim,
        s_exp,
        100.0 * (s_sim / s_exp - 1.0)
    )
}

/// `--sphfsi <timeseries.csv> [end]`: the same front measure for a sphfsi run (its
/// `front_x` column, which is the rightmost particle plus dx/2), up to `end` s.
fn sphfsi(path: &str, end: f32) {
    let text = std::fs::read_to_string(path).expect("timeseries.csv readable");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect("column");
    let (ct, cf) = (col("time"), col("front_x"));
    let scale = (2.0 * G / A).sqrt();
    let samples: Vec<(f32, f32)> = lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter_map(|c| Some((c[ct].parse::<f32>().ok()?, c[cf].parse::<f32>().ok()?)))
        .filter(|(t, _)| *t <= end + 1e-6)
        .map(|(t, x)| (t * scale, x / A))
        .collect();
    for &(t, z) in samples.iter().step_by(5) {
        println!("{:.3}, {t:.3}, {z:.4}", t / scale);
    }
    println!("{}", deviation(&samples));
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("--sphfsi") {
        let end = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1.0);
        sphfsi(args.get(2).expect("--sphfsi <timeseries.csv> [end]"), end);
        return;
    }
    let dx: f32 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let end: f32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let r = dx / 2.0;
    // salva's kernel radius is 2 · smoothing_factor · r: 2 dx, as in salva's examples.
    // Cubic spline kernels for density and gradients, as sphfsi.
    let solver: DFSPHSolver<CubicSplineKernel, CubicSplineKernel> = DFSPHSolver::new();
    let mut world = LiquidWorld::new(solver, r, 2.0, 1.0);

    let (nx, ny) = ((A / dx).round() as usize, (H / dx).round() as usize);
    let mut fluid_points = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            fluid_points.push(Vector::new((i as f32 + 0.5) * dx, (j as f32 + 0.5) * dx));
        }
    }
    let n = fluid_points.len();
    let mut fluid = Fluid::new(fluid_points, r, 1000.0, InteractionGroups::default());
    fluid
        .nonpressure_forces
        .push(Box::new(XSPHViscosity::new(0.5, 0.0)));
    world.add_fluid(fluid);

    // Three layers of boundary particles at spacing dx under the floor and outside the
    // side walls (x = 0 and x = 4 m), up to 4 m.
    let mut wall = Vec::new();
    let layers = 3;
    let (mx, my) = ((TANK / dx).round() as i32, (TANK / dx).round() as i32);
    for l in 0..layers {
        let off = (l as f32 + 0.5) * dx;
        for i in -layers..mx + layers {
            wall.push(Vector::new((i as f32 + 0.5) * dx, -off));
        }
        for j in 0..my {
            let y = (j as f32 + 0.5) * dx;
            wall.push(Vector::new(-off, y));
            wall.push(Vector::new(TANK + off, y));
        }
    }
    world.add_boundary(Boundary::new(wall, InteractionGroups::default()));

    // DFSPH takes large steps: CFL 0.4 on the particle diameter at the largest speed of
    // the surge, sqrt(2 g H).
    let dt = 0.4 * dx / (2.0 * G * H).sqrt();
    let gravity = Vector::new(0.0, -G);
    let scale = (2.0 * G / A).sqrt();
    println!(
        "salva2d 0.11 DFSPH, dx = {dx} m, {n} particles, dt = {dt:.3e} s, {} threads",
        rayon_threads()
    );
    println!("t (s), T, Z = front/a");
    let mut samples = Vec::new();
    let mut t = 0.0f32;
    let mut steps = 0u64;
    let started = Instant::now();
    let mut next_sample = 0.01f32;
    while t < end - 0.5 * dt {
        world.step(dt, &gravity);
        t += dt;
        steps += 1;
        if t >= next_sample - 0.5 * dt {
            let f = &world.fluids().iter().next().expect("one fluid").1;
            let front = f
                .positions
                .iter()
                .map(|p| p.x)
                .fold(f32::NEG_INFINITY, f32::max)
                + 0.5 * dx;
            samples.push((t * scale, front / A));
            if samples.len() % 5 == 1 {
                println!("{t:.3}, {:.3}, {:.4}", t * scale, front / A);
            }
            next_sample += 0.01;
        }
    }
    let wall = started.elapsed().as_secs_f64();
    println!(
        "steps {steps}, wall {wall:.1} s, {:.1} s per simulated second, {:.3e} particle-steps/s",
        wall / end as f64,
        n as f64 * steps as f64 / wall
    );
    println!("{}", deviation(&samples));
}

fn rayon_threads() -> String {
    std::env::var("RAYON_NUM_THREADS").unwrap_or_else(|_| "all".into())
}
