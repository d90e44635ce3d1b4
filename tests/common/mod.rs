//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod cli;
pub mod outputs;
pub mod vtu;

use sphfsi::{Case, LoadedCase, Simulation};
use std::path::{Path, PathBuf};

/// Path of a file in the crate.
pub fn crate_path(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// Loads `cases/<name>.toml` with overrides, the walls' loads sampled rather than averaged:
/// the tests that step a simulation read no wall's averaged load, and averaging computes
/// every wall particle's reaction every step without changing the flow
/// (`tests/third_law.rs`). `tests/body_loads.rs` and the CLI's runs average them.
pub fn load(name: &str, overrides: &[&str]) -> LoadedCase {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let mut loaded =
        Case::load(&crate_path(&format!("cases/{name}.toml")), &o).expect("case loads");
    loaded.case.output.average_wall_loads = false;
    loaded
}

/// A settled simulation of `cases/<name>.toml`.
pub fn settled(name: &str, overrides: &[&str]) -> Simulation {
    let mut sim = Simulation::new(&load(name, overrides)).expect("case builds");
    sim.settle().expect("settling does not diverge");
    sim
}

/// Reads a reference CSV (lines starting with '#' are its source; one header line).
pub fn reference(rel: &str) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(crate_path(rel)).expect("reference file");
    sphfsi::validation::reference::table(&text)
}

/// Least-squares slope of y over x.
pub fn slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

/// Linear interpolation in a table sorted by x.
pub fn interp(pts: &[(f64, f64)], x: f64) -> f64 {
    let k = pts
        .windows(2)
        .position(|w| w[0].0 <= x && x <= w[1].0)
        .expect("x inside the table");
    let (a, b) = (pts[k], pts[k + 1]);
    a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
}

/// Martin & Moyce (1952), n² = 2: the surge front (T, Z) of Table 2.
pub fn martin_moyce_front() -> Vec<(f64, f64)> {
    sphfsi::validation::reference::martin_moyce_front()
}

/// Least-squares dZ/dT of a dam-break front over 1.5 ≤ T ≤ 3, where the front runs at a
/// steady speed in the experiment.
pub fn front_slope(pts: &[(f64, f64)]) -> f64 {
    let window: Vec<(f64, f64)> = pts
        .iter()
        .copied()
        .filter(|p| (1.5..=3.0).contains(&p.0))
        .collect();
    slope(&window)
}

/// No fluid particle's centre stood beyond a wall or body face at any step of the run so
/// far (the health monitor's deepest penetration): a wall the fluid gets through is not a
/// wall, so the target is none at all.
pub fn assert_walls_hold(sim: &Simulation, what: &str) {
    let h = &sim.health;
    let (depth, t) = (h.max_wall_penetration, h.time_of_max_wall_penetration);
    println!("{what}: deepest fluid particle beyond a wall face {depth:.3} dx (t = {t} s)");
    assert!(
        depth <= 0.0,
        "{what}: a fluid particle stood {depth:.3} dx beyond a wall face at t = {t} s"
    );
}

/// The fluid's volume, `Σ m / ρ` (m² per metre of depth): where its free surface stands
/// in a tank, without reading the surface itself.
pub fn fluid_volume(sim: &Simulation) -> f64 {
    (0..sim.fluid.len())
        .map(|i| sim.fluid.mass[i] / sim.fluid.rho[i])
        .sum()
}
