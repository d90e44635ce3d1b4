//! A free-slip wall does not brake a flow along it: `cases/free_slip_layer.toml`, a 0.5 m
//! layer sliding at 1 m/s over a free-slip floor, periodic in x, with the dam break's scheme.
//! Its exact solution is that nothing changes, so its momentum along the wall and its kinetic
//! energy must stay as they start. The tolerance, 0.5 % over 2 s, is the issue's; with the
//! artificial viscosity acting on the wall particles' full relative velocity the dummy walls
//! lost 25 % of the kinetic energy in 1 s.

mod common;

use sphfsi::Simulation;

/// `(Σ m v_x, Σ ½ m |v|²)` at t = 0 and after `end` s.
fn run(overrides: &[&str], end: f64) -> ((f64, f64), (f64, f64)) {
    let mut sim = Simulation::new(&common::load("free_slip_layer", overrides)).expect("builds");
    let measure = |sim: &Simulation| {
        let d = sim.diagnostics();
        (d.momentum_x, d.kinetic_energy)
    };
    let start = measure(&sim);
    sim.advance_to(end, |_| {})
        .expect("the layer does not diverge");
    common::assert_walls_hold(&sim, &format!("free-slip layer {overrides:?}"));
    (start, measure(&sim))
}

fn change(a: f64, b: f64) -> f64 {
    (b - a) / a
}

fn check(label: &str, overrides: &[&str], energy_too: bool) {
    let ((p0, e0), (p1, e1)) = run(overrides, 2.0);
    let (dp, de) = (change(p0, p1), change(e0, e1));
    println!(
        "{label}: momentum {p0:.4} → {p1:.4} kg/s/m ({:+.3} %), kinetic energy {e0:.3} → {e1:.3} J/m ({:+.3} %)",
        100.0 * dp,
        100.0 * de
    );
    assert!(
        dp.abs() <= 0.005,
        "{label}: momentum along the wall changed by {:.3} % in 2 s",
        100.0 * dp
    );
    if energy_too {
        assert!(
            de.abs() <= 0.005,
            "{label}: kinetic energy changed by {:.3} % in 2 s",
            100.0 * de
        );
    }
}

#[test]
fn dummy_walls_do_not_brake_a_layer_sliding_along_them() {
    check("dummy walls, α = 0.1", &[], true);
    check(
        "dummy walls, no artificial viscosity",
        &["scheme.artificial_viscosity.alpha=0.0"],
        true,
    );
}

/// The repulsive force is normal to the wall, so the momentum along it is kept. The layer
/// does not start at rest on the repulsive wall (it stands off the wall by more than the
/// dx/2 it is placed at, and bounces), so its kinetic energy is reported, not asserted.
#[test]
fn repulsive_walls_do_not_brake_a_layer_sliding_along_them() {
    let repulsive = "boundary.model=\"monaghan_kos\"";
    check("repulsive walls, α = 0.1", &[repulsive], false);
    check(
        "repulsive walls, no artificial viscosity",
        &[repulsive, "scheme.artificial_viscosity.alpha=0.0"],
        false,
    );
}
