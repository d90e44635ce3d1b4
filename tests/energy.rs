//! The energy equation (Eq. 31) against the conservation law it must keep: with the full
//! stress tensor and no artificial viscosity, the pair terms of the momentum and energy
//! equations cancel in `Σ m (½|v|² + C_v T)`, so the kinetic energy the viscous stress (and
//! the pressure) takes from the Taylor–Green vortex must reappear as heat, to within the
//! time-integration error. Also: a wall temperature that varies in time follows its field.

mod common;

use sphfsi::Simulation;

fn total_energy(sim: &Simulation, cv: f64) -> (f64, f64) {
    let f = &sim.fluid;
    let ke: f64 = f
        .mass
        .iter()
        .zip(&f.vel)
        .map(|(m, v)| 0.5 * m * v.norm_squared())
        .sum();
    let heat: f64 = f.mass.iter().zip(&f.temp).map(|(m, t)| m * cv * t).sum();
    (ke, heat)
}

#[test]
fn mechanical_work_turns_lost_kinetic_energy_into_heat() {
    let cv = 1.0;
    let loaded = common::load(
        "taylor_green",
        &[
            "discretization.dx=0.025",
            "scheme.viscosity=\"stress_tensor\"",
            "scheme.shifting.coefficient=0.0",
            "energy={heat_capacity=1.0, conductivity=0.0, initial_temperature=0.0}",
        ],
    );
    let mut sim = Simulation::new(&loaded).expect("case builds");
    let (ke0, heat0) = total_energy(&sim, cv);
    sim.advance_to(0.2, |_| {}).expect("runs");
    let (ke1, heat1) = total_energy(&sim, cv);
    let lost = ke0 - ke1;
    assert!(lost > 0.2 * ke0, "the vortex decays: lost {lost} of {ke0}");
    let imbalance = (ke1 + heat1) - (ke0 + heat0);
    println!(
        "KE {ke0:.6e} -> {ke1:.6e}, heat {heat0:.3e} -> {heat1:.6e}, imbalance {imbalance:.3e}"
    );
    // KDK is second order: over 200 steps the energy error is well below 1 % of the
    // exchanged energy (9e-4 of it here); a missing or mis-signed term breaks it by O(1).
    assert!(
        imbalance.abs() < 0.01 * lost,
        "energy not conserved: {imbalance:e} of {lost:e}"
    );
}

#[test]
fn a_time_dependent_wall_temperature_follows_its_field() {
    let loaded = common::load(
        "heat_fixed_walls",
        &[
            "discretization.dx=1e-4",
            "walls.square.conditions.temperature=\"20 + 1000*t + 1e4*x\"",
        ],
    );
    let mut sim = Simulation::new(&loaded).expect("case builds");
    sim.advance_to(0.01, |_| {}).expect("runs");
    common::assert_walls_hold(&sim, "heated square");
    let b = &sim.boundary;
    let mut checked = 0;
    for k in 0..b.len() {
        if b.thermal[k] > 0.0 {
            let expect = 20.0 + 1000.0 * sim.time + 1e4 * b.surface[k].x;
            assert!(
                (b.temp[k] - expect).abs() < 1e-9,
                "{} vs {expect}",
                b.temp[k]
            );
            checked += 1;
        }
    }
    assert!(checked > 100);
}
