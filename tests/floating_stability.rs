//! Rotational stability of a floating square (the fluid's torque on a body): a square prism
//! of side `H` and relative density `s` floats upright only if its metacentric height
//! `GM = H / (12 s) - H (1 - s) / 2` is positive, `s < 0.211` or `s > 0.789`; between, it
//! rolls over, and at `s = 1/2` it floats on its diagonal (`θ = π/4`, its centre at the
//! water level), by symmetry. Each run starts 0.1 rad off upright in
//! `cases/floating_box_still_water.toml` at 10 particles across the box (dx = 0.04 m).
//!
//! The tolerance on the angle comes from the Archimedes tests' force target (the fluid's
//! force within 1 % of the weight, `tests/archimedes.rs`) carried to the torque: an error of
//! 1 % of the weight times the half side, `0.01 W H/2`, against the restoring stiffness
//! `W GM`, tilts the body by `0.01 (H/2) / GM`. The square at `s = 0.85` is stable upright
//! too, but its `GM` = 0.0092 m lets that error tilt it by 0.22 rad: no test there.

mod common;

use std::f64::consts::FRAC_PI_4;

const TANK_WIDTH: f64 = 2.0; // the case's
const H: f64 = 0.4; // the box's side (the case's)
const LEVEL: f64 = 1.0; // the still water's level (the case's block)

/// The box's mean angle and centre height over the second half of a 10 s run, released at
/// 0.1 rad with its centre at `y0`, and the water level there from the fluid's volume with
/// `submerged` (m²) of the box below it.
fn run(density: f64, y0: f64, submerged: f64) -> (f64, f64, f64) {
    let overrides = [
        "discretization.dx=0.04".to_string(),
        format!("bodies.box.density={density}"),
        format!("bodies.box.position=[1.0, {y0}]"),
        "bodies.box.angle=0.1".to_string(),
    ];
    let o: Vec<&str> = overrides.iter().map(String::as_str).collect();
    let mut sim = common::settled("floating_box_still_water", &o);
    let (t_end, t_avg) = (10.0, 5.0);
    let (mut angle, mut y, mut n) = (0.0, 0.0, 0);
    let mut t = 0.0;
    while t < t_end - 1e-9 {
        t += 0.02;
        sim.advance_to(t, |_| {}).expect("no divergence");
        if t > t_avg {
            let b = &sim.bodies()[0];
            angle += b.angle;
            y += b.position.y;
            n += 1;
        }
    }
    common::assert_walls_hold(&sim, &format!("box of density {density}"));
    let v_fluid = common::fluid_volume(&sim);
    (
        angle / n as f64,
        y / n as f64,
        (v_fluid + submerged) / TANK_WIDTH,
    )
}

/// `GM` of the upright square at relative density `s`.
fn gm_upright(s: f64) -> f64 {
    H / (12.0 * s) - 0.5 * H * (1.0 - s)
}

#[test]
fn a_square_of_half_the_waters_density_rolls_onto_its_diagonal() {
    assert!(gm_upright(0.5) < 0.0, "unstable upright");
    // On its diagonal: the waterline is the diagonal, `L = √2 H`; the buoyancy acts at the
    // centroid of the lower triangle, a third of the half diagonal below the centre.
    let half_diagonal = H / 2f64.sqrt();
    let bm = (2.0 * half_diagonal).powi(3) / 12.0 / (0.5 * H * H);
    let gm = bm - half_diagonal / 3.0;
    let tolerance = 0.01 * (0.5 * H) / gm;
    let (angle, y, level) = run(500.0, LEVEL, 0.5 * H * H);
    println!(
        "s = 0.5: mean angle {angle:.4} rad (π/4 = {FRAC_PI_4:.4}, tolerance {tolerance:.4}); centre {y:.4} m, water level {level:.4} m"
    );
    assert!((angle - FRAC_PI_4).abs() <= tolerance, "angle {angle}");
    // The centre at the water level, within the Archimedes tests' 2 % of the height.
    assert!((y - level).abs() <= 0.02 * H, "centre {y} vs level {level}");
}

#[test]
fn a_square_of_0_15_the_waters_density_rights_itself() {
    let s = 0.15;
    let gm = gm_upright(s);
    assert!(gm > 0.0, "stable upright");
    let tolerance = 0.01 * (0.5 * H) / gm;
    let draft = s * H;
    let (angle, _, _) = run(s * 1000.0, LEVEL - draft + 0.5 * H, H * draft);
    println!("s = {s}: mean angle {angle:.4} rad (upright: 0, tolerance {tolerance:.4})");
    assert!(angle.abs() <= tolerance, "angle {angle}");
}
