//! The time integrators on the one flow whose step limit they set: a standing pressure wave
//! in a periodic box with no dissipation at all (no viscosity, artificial viscosity or
//! density diffusion), against the linear acoustic solution `p = P sin(kx) cos(ω t)`,
//! `ω = c k`.
//!
//! The staggered integrator (`time.integrator = "staggered"`) advances the density from
//! the half-step velocity before the forces, Störmer–Verlet for the pair (ρ, v): neutrally
//! stable for `ω dt < 2`. The leapfrog kicks the density with the velocity from the same
//! evaluation, which amplifies every acoustic mode a little each step (by `1 + (ω dt)⁴/4`
//! to leading order) and leaves the shortest waves the lattice carries unstable near
//! `ω dt ≈ 0.8`: at `time.cfl = 0.75` it needs the dissipation the cases have.

use sphfsi::Simulation;
use sphfsi::case::Case;
use sphfsi::validation::sloshing::tilt_slopes;
use std::f64::consts::PI;

/// A 1 m × 0.2 m periodic box of water-like fluid (ρ0 = 1000 kg/m³, c = 10 m/s, the linear
/// Tait EOS γ = 1), 40 × 8 particles, a pressure wave of amplitude `P` = 100 Pa (a density
/// change of 10⁻³, so the wave is linear), the fluid at rest.
const CASE: &str = r#"
name = "standing_wave"
gravity = [0.0, 0.0]

[fluid]
density = 1000.0
viscosity = 0.0
sound_speed = 10.0
eos = "tait"
gamma = 1.0
initial_pressure = "100.0*sin(2*PI*x)"

[[fluid.blocks]]
min = [0.0, 0.0]
max = [1.0, 0.2]

[periodic]
x = [0.0, 1.0]
y = [0.0, 0.2]

[discretization]
dx = 0.025
h_factor = 1.3

[time]
end = 0.5
output_interval = 0.5
"#;

const P: f64 = 100.0;
const K: f64 = 2.0 * PI;
const C: f64 = 10.0;

/// The wave's amplitude now: the pressure's projection on `sin(kx)`, `2 Σ p_i sin(k x_i) / n`.
fn amplitude(sim: &Simulation, eos: impl Fn(f64) -> f64) -> f64 {
    let f = &sim.fluid;
    let s: f64 = (0..f.len())
        .map(|i| eos(f.rho[i]) * (K * f.pos[i].x).sin())
        .sum();
    2.0 * s / f.len() as f64
}

/// Runs the wave for five periods with `sets`, sampling its amplitude after every step:
/// `(t, a)`, or the time it diverged.
fn run(sets: &[&str]) -> Result<Vec<(f64, f64)>, f64> {
    let o: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let loaded = Case::from_text(CASE, "standing_wave", &o).expect("case loads");
    let mut sim = Simulation::new(&loaded).expect("case builds");
    // γ = 1: p = c² (ρ − ρ0).
    let eos = |rho: f64| C * C * (rho - 1000.0);
    let mut out = vec![(0.0, amplitude(&sim, eos))];
    while sim.time < 0.5 - 1e-12 {
        if sim.advance(0.5 - sim.time).is_err() {
            return Err(sim.time);
        }
        let a = amplitude(&sim, eos);
        if !a.is_finite() || a.abs() > 10.0 * P {
            return Err(sim.time);
        }
        out.push((sim.time, a));
    }
    Ok(out)
}

/// The wave's period from its upward and downward zero crossings (linearly interpolated),
/// and its largest and smallest peak magnitude over the run.
fn period_and_peaks(samples: &[(f64, f64)]) -> (f64, f64, f64) {
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].1 * w[1].1 < 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    assert!(crossings.len() >= 8, "{} zero crossings", crossings.len());
    let half = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // The peaks between successive crossings.
    let peaks: Vec<f64> = crossings
        .windows(2)
        .map(|w| {
            samples
                .iter()
                .filter(|(t, _)| *t > w[0] && *t < w[1])
                .map(|(_, a)| a.abs())
                .fold(0.0, f64::max)
        })
        .collect();
    let max = peaks.iter().copied().fold(0.0, f64::max);
    let min = peaks.iter().copied().fold(f64::INFINITY, f64::min);
    (2.0 * half, max, min)
}

/// At its default step (`time.cfl = 0.4`), at 0.5 and at 0.75 (three times the leapfrog's
/// default), the staggered integrator keeps the wave's period and amplitude for five
/// periods.
///
/// Tolerances, from the discretisation: the kernel smooths the pressure gradient and the
/// divergence each by about `1 − k²⟨x²⟩/2`, `⟨x²⟩ ≈ h²/3` (the cubic B-spline's variance),
/// which moves the SPH wave's speed by some 0.7 % at kh = 0.2; the time step's own error is
/// `(ω dt)²/24` < 0.1 % of the period. The period must be within 2 % of `2π/(c k)`. A
/// symplectic step keeps a modified energy within `(ω dt)²` = 2.4 % of the exact one at
/// `cfl = 0.75`, and the wave is linear to 10⁻³: every peak within 3 % of `P`.
#[test]
fn the_staggered_integrator_keeps_a_standing_pressure_wave() {
    let exact = 2.0 * PI / (C * K);
    for cfl in ["time.cfl=0.4", "time.cfl=0.5", "time.cfl=0.75"] {
        let samples = run(&["time.integrator=\"staggered\"", cfl]).expect("runs");
        let (period, max, min) = period_and_peaks(&samples);
        println!(
            "staggered, {cfl}: {} steps, period {period:.5} s (exact {exact:.5}, {:+.2} %), peaks {:.2}–{:.2} Pa",
            samples.len() - 1,
            100.0 * (period / exact - 1.0),
            min,
            max
        );
        assert!((period / exact - 1.0).abs() < 0.02, "period {period}");
        assert!(max < 1.03 * P && min > 0.97 * P, "peaks {min}–{max}");
    }
}

/// The same wave with the leapfrog: at its default step it keeps the wave too (its growth,
/// `(ω dt)⁴/4` a step for this mode, is 10⁻³ over the run); at `time.cfl = 0.75`, with no
/// dissipation, it does not: the shortest waves of the lattice grow from round-off until
/// the run diverges or the wave is lost.
#[test]
fn the_leapfrog_needs_dissipation_at_the_staggered_step() {
    let samples = run(&[]).expect("runs at the default step");
    let (period, max, min) = period_and_peaks(&samples);
    let exact = 2.0 * PI / (C * K);
    println!(
        "leapfrog, default step: period {:+.2} %, peaks {min:.2}–{max:.2} Pa",
        100.0 * (period / exact - 1.0)
    );
    assert!((period / exact - 1.0).abs() < 0.02 && max < 1.03 * P && min > 0.97 * P);
    match run(&["time.cfl=0.75"]) {
        Err(t) => println!("leapfrog at cfl 0.75: diverged at t = {t:.4} s"),
        Ok(s) => {
            let (_, max, min) = period_and_peaks(&s);
            println!("leapfrog at cfl 0.75: peaks {min:.2}–{max:.2} Pa");
            assert!(max > 1.03 * P || min < 0.97 * P, "kept the wave");
        }
    }
}

/// The staggered density update reads the walls' velocity at the half step, the time level
/// of the fluid's `v½` (`v_w − dt/2 a_w`). With the velocity of the step's end, a wall that
/// accelerates compresses the fluid ahead of it by `a dt/2` too much every step: in this
/// tank the water's tilt came out 2.7 % steep (and at `time.cfl = 0.4` a piston's seal let
/// the fluid through).
///
/// `cases/sloshing.toml` at dx = 0.02 m (h = 0.5 m, L = 1 m) under a uniform acceleration
/// `a = 0.05 g`, ramped over three periods of the first mode and averaged over the two
/// after the next, as `sphfsi validate sloshing` runs it: the surface slope from the water's
/// centre of mass in the tank's frame ([`tilt_slopes`]) against `a/g`, within the
/// validation's 1 % (which it holds the leapfrog to).
#[test]
fn the_staggered_density_follows_an_accelerating_tank() {
    let g = 9.81;
    let (width, depth) = (1.0, 0.5);
    let k = PI / width;
    let t1 = 2.0 * PI / (g * k * (k * depth).tanh()).sqrt();
    let a = 0.05 * g;
    let ramp = 3.0 * t1;
    let (from, to) = (ramp + t1, ramp + 3.0 * t1);
    let sets = [
        format!(
            "walls.tank.motion={{ type = \"uniform_acceleration\", acceleration = [{a}, 0.0], ramp = {ramp} }}"
        ),
        "discretization.dx=0.02".to_string(),
        "time.integrator=\"staggered\"".to_string(),
        format!("time.end={to}"),
    ];
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/sloshing.toml");
    let loaded = Case::load(std::path::Path::new(path), &sets).expect("case loads");
    let mut sim = Simulation::new(&loaded).expect("case builds");
    let gauge = |name: &str| loaded.case.gauges[name].x;
    let (by_gauges, slope) = tilt_slopes(
        &mut sim,
        (gauge("left"), gauge("right")),
        (from, to),
        0.01 * t1,
    )
    .expect("runs");
    let error = (slope.abs() - a / g).abs() / (a / g);
    println!(
        "staggered, tank at a = {a:.4} m/s²: slope {slope:.5} against a/g = {:.3} ({:.2} %); by the gauges {by_gauges:.5}",
        a / g,
        100.0 * error,
    );
    assert!(error < 0.01, "tilt {:.2} % off", 100.0 * error);
}
