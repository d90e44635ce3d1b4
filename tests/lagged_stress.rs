//! The viscous stress lagged by one step (`Scheme::lagged_stress`, which lets one neighbour
//! pass compute the rates and the forces) against the exact two-pass scheme and the exact
//! solution, on a flow the viscous stress drives: the Taylor–Green vortex at Re = 100,
//! whose kinetic energy falls as `e^{2bt}`, `b = -8π²ν/L²`.

mod common;

use sphfsi::Simulation;
use sphfsi::validation::analytic::taylor_green_energy_ratio;

fn kinetic_energy(sim: &Simulation) -> f64 {
    let f = &sim.fluid;
    f.mass
        .iter()
        .zip(&f.vel)
        .map(|(m, v)| 0.5 * m * v.norm_squared())
        .sum()
}

/// `KE(t)/KE(0)` of the vortex with the stress tensor, lagged or exact, and the largest
/// time step taken.
fn decay(exact: bool, t: f64) -> (f64, f64) {
    let loaded = common::load(
        "taylor_green",
        &[
            "discretization.dx=0.02",
            "scheme.viscosity=\"stress_tensor\"",
            &format!("scheme.exact_viscous_stress={exact}"),
        ],
    );
    let mut sim = Simulation::new(&loaded).expect("case builds");
    // At dx = 0.02 the acoustic step is 13 × below the viscous limit: lagged by default.
    assert_eq!(sim.scheme().lagged_stress, !exact, "the scheme chosen");
    let ke0 = kinetic_energy(&sim);
    let mut dt_max: f64 = 0.0;
    sim.advance_to(t, |s| dt_max = dt_max.max(s.dt))
        .expect("runs");
    (kinetic_energy(&sim) / ke0, dt_max)
}

#[test]
fn the_lagged_viscous_stress_decays_the_vortex_as_the_exact_scheme_and_solution_do() {
    let (t, nu) = (0.5, 0.01);
    let (lagged, dt) = decay(false, t);
    let (exact, _) = decay(true, t);
    // Not the same path twice: the lag does change the result, if little.
    assert_ne!(lagged, exact, "the lagged and the exact runs differ");
    let analytic = taylor_green_energy_ratio(t, 1.0, nu);
    let lost = 1.0 - exact;
    println!(
        "KE/KE0 at t = {t}: lagged {lagged:.6}, exact scheme {exact:.6}, solution {analytic:.6}"
    );
    println!(
        "lagged - exact = {:.3e} of the lost energy; dt = {dt:.3e}",
        (lagged - exact) / lost
    );
    // The lag delays the viscous force by one step: an error of order |2b| dt on the rate
    // at which energy is lost (|2b| dt = 1e-3 here). A stress that is zero, mis-ordered
    // by the reorder, or of another particle changes the lost energy by O(1).
    let b2 = 16.0 * std::f64::consts::PI.powi(2) * nu;
    assert!(
        ((lagged - exact) / lost).abs() < 2.0 * b2 * dt,
        "lagged {lagged} against exact {exact}"
    );
    // And both decay at the exact rate, to the Taylor–Green validation's 3 % target
    // scaled to this spacing (dx 0.02 against the full 0.01: 6 %).
    for (name, ke) in [("lagged", lagged), ("exact", exact)] {
        let err = (ke / analytic - 1.0).abs();
        assert!(
            err < 0.06,
            "{name}: KE/KE0 {ke} against {analytic} ({err:.3})"
        );
    }
}
