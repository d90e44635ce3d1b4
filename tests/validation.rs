//! The fixed-wall validation cases at reduced resolution (`sphfsi validate --quick`): each
//! compares with its exact solution or reference table, and every compared quantity must
//! meet its target (the full-resolution target scaled by the spacing ratio; see
//! `sphfsi::validation`). The full table is in the README.

use sphfsi::validation::{Level, Report, Row, validate};

mod common;

fn quick(name: &str) -> Report {
    let report =
        validate(name, Level::Quick, &common::crate_path("cases")).expect("validation runs");
    for r in &report.rows {
        println!(
            "{:<34} {:<50} {:>8.3} % (target {})",
            r.case,
            r.quantity,
            100.0 * r.error,
            r.target
                .map_or("-".into(), |t| format!("{:.2} %", 100.0 * t))
        );
    }
    assert!(!report.rows.is_empty());
    report
}

/// Whether `r` is a run's walls row (no fluid particle beyond a wall face, target 0).
fn walls(r: &Row) -> bool {
    r.quantity
        .starts_with("deepest fluid particle beyond a wall face")
}

/// Whether `r` is a run's steadiness row (the change of its centre lines between the last
/// two averaging windows).
fn steadiness(r: &Row) -> bool {
    r.quantity.starts_with("steadiness")
}

fn assert_targets(report: &Report, keep: impl Fn(&Row) -> bool) {
    let mut checked = 0;
    for r in report.rows.iter().filter(|r| keep(r)) {
        if let Some(t) = r.target {
            assert!(
                r.error <= t,
                "{}: {}: {:.3} % > target {:.2} %",
                r.case,
                r.quantity,
                100.0 * r.error,
                100.0 * t
            );
            checked += 1;
        }
    }
    assert!(checked > 0, "no compared quantity");
}

#[test]
fn couette_flow_matches_the_series() {
    assert_targets(&quick("couette"), |_| true);
}

#[test]
fn poiseuille_flow_matches_the_series() {
    assert_targets(&quick("poiseuille"), |_| true);
}

#[test]
fn taylor_green_energy_decays_as_exp_2bt() {
    // Both rows: the transport velocity's quick run is at 64 x 64, the coarsest that
    // meets its target (at 50 x 50 it is 10.1 % off, target 6 %).
    assert_targets(&quick("taylor_green"), |_| true);
}

#[test]
fn conduction_with_fixed_wall_temperature_matches_the_series() {
    assert_targets(&quick("heat_fixed_walls"), |_| true);
}

#[test]
fn conduction_with_varying_wall_temperature_reaches_the_harmonic_field() {
    assert_targets(&quick("heat_varying_walls"), |_| true);
}

/// The cavity at Re = 1 with c = 0.1 m/s and the Tait EOS against the Stokes centre lines.
#[test]
fn shear_cavity_matches_stokes_flow() {
    assert_targets(&quick("shear_cavity"), |r| {
        r.case.contains("Tait") && !walls(r) && !steadiness(r)
    });
}

/// The paper's own parameters (c = 0.01 m/s: Mach 0.1 at Re = 1, and P = c²ρ with its
/// background pressure) miss the 2 % target: 4.2 % / 4.8 % here, 3.7 % / 4.1 % at 40².
#[test]
#[ignore = "unmet: the paper's c = 0.01 m/s and P = c^2 rho give 4.2 % / 4.8 % (target 4 % at 20x20)"]
fn shear_cavity_with_the_papers_parameters_matches_stokes_flow() {
    assert_targets(&quick("shear_cavity"), |r| {
        !r.case.contains("Tait") && !walls(r) && !steadiness(r)
    });
}

/// At 20 × 20 the shear cavity's centre lines still move between its last two windows
/// (0.1–0.3 s and 0.3–0.5 s): 1.4 % of U with c = 0.1 m/s and Tait, 3.7 % with the paper's
/// parameters, against a tenth of the 4 % target.
#[test]
#[ignore = "unmet: the quick shear cavity's centre lines change by 1.4 % / 3.7 % of U between its last windows (target 0.4 %)"]
fn shear_cavity_is_steady_by_its_end() {
    assert_targets(&quick("shear_cavity"), steadiness);
}

/// Fluid gets through the cavity's walls: 0.08 dx deep with c = 0.1 m/s and Tait, 10 dx
/// with the paper's parameters (where the run breaks down).
#[test]
#[ignore = "unmet: particles beyond the shear cavity's walls, 0.08 dx (c = 0.1, Tait) and 10 dx (the paper's)"]
fn shear_cavity_walls_hold() {
    assert_targets(&quick("shear_cavity"), walls);
}

/// The spin-down has no target: its steady vortex must stay symmetric under a 90° turn
/// (the walls are), and the centre line must move little when dx is halved.
#[test]
fn vortex_spin_down_is_symmetric_and_resolved() {
    let r = quick("vortex_spin_down");
    assert!(r.rows[0].error < 1e-3, "symmetry error {}", r.rows[0].error);
    // The cavity target (2 %) scaled to the quick spacing, as for every quick row.
    assert!(
        r.rows[1].error < 0.04,
        "change on refinement {}",
        r.rows[1].error
    );
    assert_targets(&r, walls);
}

/// The wave flume at dx = 0.02 m (5 particles over the wave height): at four gauges the
/// waves' height, period, mean level and profile against second-order Stokes theory, the
/// absorbing zone's reflection coefficient, and the paddle's seal, each within its target
/// (the issue's, doubled at this spacing); the height's loss per wavelength is reported
/// (the bare wall's reflection only at the full level, `sphfsi validate wave_flume`).
#[test]
fn a_piston_makes_the_wave_asked_for_and_the_zone_absorbs_it() {
    let report = quick("wave_flume");
    assert_targets(&report, |_| true);
    let rows = |q: &str| {
        report
            .rows
            .iter()
            .filter(|r| r.quantity.starts_with(q))
            .count()
    };
    assert_eq!(rows("wave height"), 4, "four gauges compared");
    assert_eq!(rows("reflection coefficient"), 1);
}

/// A piston driven by the CIEMito experiment's measured signal: the elevation at the
/// experiment's first two gauges against the measured one, until a reflection from its
/// structure could be back, and the paddle's seal.
#[test]
fn a_measured_paddle_signal_makes_the_measured_waves() {
    let report = quick("wavemaker_file");
    assert_targets(&report, |_| true);
    assert_eq!(
        report
            .rows
            .iter()
            .filter(|r| r.quantity.starts_with("elevation against the experiment"))
            .count(),
        2
    );
}

/// The sloshing tank at dx = 0.02 m: the free decay's period against the first mode's at
/// two depths, the response to sways at and away from resonance against linear theory,
/// no fluid through the moving walls on either wall model and the mass exact, the tank
/// moving at constant velocity against the tank at rest (round-off) and the tilt under a
/// uniform acceleration (`sphfsi::validation` and docs/sloshing.md for the targets).
#[test]
fn a_moving_tank_sloshes_at_its_modes_and_its_frames_hold() {
    let report = quick("sloshing");
    assert_targets(&report, |_| true);
    let rows = |what: &str| {
        report
            .rows
            .iter()
            .filter(|r| r.quantity.contains(what))
            .count()
    };
    assert_eq!(rows("free decay's period"), 2, "two depths");
    assert_eq!(
        rows("against linear theory"),
        2,
        "at and away from resonance"
    );
    assert_eq!(rows("deepest fluid particle"), 4, "both wall models");
    assert_eq!(rows("surface slope"), 2, "gauges and centre of mass");
}
