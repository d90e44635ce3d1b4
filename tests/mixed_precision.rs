//! The mixed-precision pass (`scheme.precision = "mixed"`, the fluid pair terms in `f32`
//! lanes) computes the rates of the `f64` pass to `f32` rounding, on a flowing state, with
//! either wall model.
//!
//! Tolerance: each rate is a sum of ~60 candidate terms (~21 nonzero) rounded at `f32`'s
//! ε = 6·10⁻⁸. The terms are at most ~100 times the rate's largest value across the fluid
//! (the pressure terms of a particle nearly cancel to `g`), so the sum's error is below
//! `21 · 100 · ε ≈ 1.3·10⁻⁴` of that value even with every rounding of one sign. The test
//! holds each rate to 3·10⁻⁴ of its largest value across the fluid (measured: 2·10⁻⁵ and
//! below), and checks the comparison is not empty (the rates are nonzero). Each term is
//! caught: without the lanes' density diffusion dρ/dt differs by 4 to 11 times its largest
//! value, without their artificial viscosity the acceleration by 0.2 to 0.7 of its
//! largest, and a 1 % error in their continuity term moves dρ/dt by 4·10⁻² (all measured
//! once by breaking the pass on purpose).

mod common;

use sphfsi::Simulation;
use sphfsi::case::Precision;
use sphfsi::kernel::{Kernel, KernelKind, WendlandC2};
use sphfsi::math::Vec2;
use sphfsi::particles::Boundary;

/// The largest difference of `a` and `b` over the largest magnitude of `b`.
fn relative_difference<T: Copy>(
    a: &[T],
    b: &[T],
    norm: impl Fn(T) -> f64,
    sub: impl Fn(T, T) -> T,
) -> (f64, f64) {
    let scale = b.iter().map(|&x| norm(x)).fold(0.0, f64::max);
    let worst = a
        .iter()
        .zip(b)
        .map(|(&x, &y)| norm(sub(x, y)))
        .fold(0.0, f64::max);
    (worst / scale, scale)
}

/// What the dummy walls' extrapolated state is compared to: a sum of a few tens of positive
/// weights and pressures (Adami Eq. 27) rounded at `f32`'s ε = 6·10⁻⁸, over the weights'
/// sum, is within ~30 ε ≈ 2·10⁻⁶ of the largest value with every rounding of one sign; the
/// hydrostatic term and the no-slip velocity's average are no larger than that. Measured:
/// see the test's output.
const WALL_STATE_TOLERANCE: f64 = 1e-5;

/// Runs `name` in double precision for `steps` steps, then evaluates the rates of that one
/// state in double and in mixed precision and compares them; with dummy walls
/// (`dummy_walls`), their extrapolated pressure, density and no-slip velocity too.
fn compare(name: &str, overrides: &[&str], steps: usize, dummy_walls: bool) {
    let mut sim: Simulation = common::settled(name, overrides);
    assert!(
        sim.scheme().mixed,
        "{name}: the mixed pass applies to this scheme"
    );
    sim.set_precision(Precision::Double).unwrap();
    for _ in 0..steps {
        sim.advance(f64::INFINITY).unwrap();
    }
    // One evaluation first, so that the particles are in cell order for both below.
    sim.refresh_rates();
    let tau0 = sim.fluid.tau.clone();
    sim.refresh_rates();
    let (acc, drho, tau) = (
        sim.fluid.acc.clone(),
        sim.fluid.drho.clone(),
        sim.fluid.tau.clone(),
    );
    let walls = sim.boundary.clone();
    sim.fluid.tau = tau0;
    sim.set_precision(Precision::Mixed).unwrap();
    sim.refresh_rates();
    if dummy_walls {
        compare_wall_state(name, sim.scheme().rho0, &sim.boundary, &walls, false);
    }
    let g = sim.scheme().gravity;
    let (da, sa) = relative_difference(&sim.fluid.acc, &acc, |a: Vec2| a.norm(), |a, b| a - b);
    // The acceleration less gravity: what the pair and wall terms make.
    let pair_acc: Vec<Vec2> = acc.iter().map(|a| a - g).collect();
    let mixed_pair_acc: Vec<Vec2> = sim.fluid.acc.iter().map(|a| a - g).collect();
    let (dp, sp) =
        relative_difference(&mixed_pair_acc, &pair_acc, |a: Vec2| a.norm(), |a, b| a - b);
    let (dd, sd) = relative_difference(&sim.fluid.drho, &drho, f64::abs, |a, b| a - b);
    let norm3 = |t: [f64; 3]| t.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let sub3 = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let (dt, st) = relative_difference(&sim.fluid.tau, &tau, norm3, sub3);
    println!(
        "{name} ({} particles): acceleration {da:.2e} of {sa:.3e} m/s², less gravity {dp:.2e} of {sp:.3e}; dρ/dt {dd:.2e} of {sd:.3e} kg/m³/s; τ {dt:.2e} of {st:.3e} Pa",
        sim.fluid.len()
    );
    let mut compared = vec![("acceleration less gravity", dp, sp), ("dρ/dt", dd, sd)];
    if sim.scheme().strain() {
        compared.push(("τ", dt, st));
    } else {
        assert!(st == 0.0 && sim.fluid.tau.iter().all(|t| *t == [0.0; 3]));
    }
    for (what, d, scale) in compared {
        assert!(scale > 0.0, "{name}: {what} is zero: nothing compared");
        assert!(
            d < 3e-4,
            "{name}: mixed {what} differs by {d:e} of its largest value"
        );
    }
}

/// The dummy walls' extrapolated state of `mixed` against `double`'s (the temperature
/// too when `temperature`), each to [`WALL_STATE_TOLERANCE`] of its largest value.
fn compare_wall_state(
    name: &str,
    rho0: f64,
    mixed: &Boundary,
    double: &Boundary,
    temperature: bool,
) {
    let (dp, sp) = relative_difference(&mixed.pressure, &double.pressure, f64::abs, |a, b| a - b);
    // The density less ρ0: what the pressure makes of it.
    let excess = |b: &Boundary| b.rho.iter().map(|r| r - rho0).collect::<Vec<_>>();
    let (dr, sr) = relative_difference(&excess(mixed), &excess(double), f64::abs, |a, b| a - b);
    let (dv, sv) = relative_difference(
        &mixed.vel_ghost,
        &double.vel_ghost,
        |v: Vec2| v.norm(),
        |a, b| a - b,
    );
    let (dt, st) = relative_difference(&mixed.temp_ghost, &double.temp_ghost, f64::abs, |a, b| {
        a - b
    });
    println!(
        "{name}, dummy walls ({} particles): pressure {dp:.2e} of {sp:.3e} Pa; density less ρ0 {dr:.2e} of {sr:.3e} kg/m³; no-slip velocity {dv:.2e} of {sv:.3e} m/s; temperature {dt:.2e} of {st:.3e}",
        double.len()
    );
    let mut compared = vec![
        ("pressure", dp, sp),
        ("density", dr, sr),
        ("no-slip velocity", dv, sv),
    ];
    if temperature {
        compared.push(("temperature", dt, st));
    }
    for (what, d, scale) in compared {
        assert!(
            scale > 0.0,
            "{name}: the walls' {what} is zero: nothing compared"
        );
        assert!(
            d < WALL_STATE_TOLERANCE,
            "{name}: the walls' mixed {what} differs by {d:e} of its largest value"
        );
    }
}

/// The paper's dam break (repulsive walls) 0.3 s after the gate lifts: a fast surge.
#[test]
fn mixed_rates_match_double_on_the_dam_break_with_repulsive_walls() {
    compare("dam_break", &[], 1500, false);
}

/// The main job (dummy walls, a floating box) at a coarse spacing, as the surge reaches
/// the box.
#[test]
fn mixed_rates_match_double_on_the_floating_box_with_dummy_walls() {
    compare(
        "dam_break_floating_box",
        &["discretization.dx=0.04"],
        1500,
        true,
    );
}

/// The dummy walls' state with the energy equation on (no standard case runs it in mixed
/// precision): the floating box with heated tank walls, and a fluid temperature that
/// varies in x and y, so that the mirrored wall temperature depends on the weights.
#[test]
fn mixed_wall_state_matches_double_with_temperature() {
    let mut sim: Simulation = common::settled(
        "dam_break_floating_box",
        &[
            "discretization.dx=0.04",
            "energy.heat_capacity=4181.3",
            "energy.conductivity=0.58",
            "energy.initial_temperature=20.0",
            "walls.tank.conditions={ temperature = 60.0 }",
        ],
    );
    assert!(
        sim.scheme().mixed,
        "the mixed pass applies with the energy equation"
    );
    sim.set_precision(Precision::Double).unwrap();
    for _ in 0..500 {
        sim.advance(f64::INFINITY).unwrap();
    }
    for (t, p) in sim.fluid.temp.iter_mut().zip(&sim.fluid.pos) {
        *t = 20.0 + 10.0 * p.x + 5.0 * (7.0 * p.y).sin();
    }
    sim.refresh_rates();
    let double = sim.boundary.clone();
    sim.set_precision(Precision::Mixed).unwrap();
    sim.refresh_rates();
    let rho0 = sim.scheme().rho0;
    compare_wall_state("heated floating box", rho0, &sim.boundary, &double, true);
}

/// The other kernel and the other viscous form of the mixed pass: Wendland C2, inviscid
/// (pressure and artificial viscosity; no velocity gradient, τ = 0).
#[test]
fn mixed_rates_match_double_with_the_wendland_kernel_and_no_viscosity() {
    compare(
        "dam_break",
        &[
            "discretization.kernel=\"wendland_c2\"",
            "scheme.viscosity=\"none\"",
        ],
        1500,
        false,
    );
}

/// The scale the mixed plan's shifts are compared on: one neighbour's largest term in a
/// shift, `A h U dt V max|∇W|` (`V = dx²`, the Wendland C2 kernel of the shifted cases).
/// The mixed rate pass sums each particle's concentration gradient in its `f32` lanes for
/// the shift after the step (the walls' terms stay `f64`). `∇C` is a sum of n ≈ 21 nonzero
/// terms (the neighbours within 2h = 2.6 dx), none much larger than that (the anti-clumping
/// factor is 1 at the lattice spacing and above), which cancel in the bulk. A recursive
/// sum's rounding is at most (n − 1) ε Σ|t_k| (Higham 2002, §4.2), ε = 6·10⁻⁸: below
/// `21² ε ≈ 2.6·10⁻⁵` of the scale. The positions' rounding (relative to a run's first
/// particle, a few cells away: 10⁻⁷ of a cell) moves each term by less than that. The bound
/// is on one term, not on the largest shift: free-surface particles are not shifted, so the
/// largest shift is a bulk sum cancelled to about a tenth of one term. A wrong volume, a
/// term left out or a wall's part missed moves a shift by a sizeable part of the scale (a
/// 1 % error in the anti-clumping ratio: 1.2·10⁻²).
const SHIFT_TOLERANCE: f64 = 21.0 * 21.0 * f32::EPSILON as f64 / 2.0;

/// Runs `name` in double precision for `steps` steps, then compares the flow shifts of
/// that one state from the `f64` shifting pass and from the mixed rate pass's sums.
fn compare_shifts(name: &str, steps: usize) {
    let mut sim: Simulation = common::settled(name, &[]);
    let s = sim.scheme();
    assert!(s.mixed && s.kernel == KernelKind::WendlandC2);
    let (a, u, h, dx) = (s.shifting.unwrap(), s.shifting_speed.unwrap(), s.h, s.dx);
    sim.set_precision(Precision::Double).unwrap();
    for _ in 0..steps {
        sim.advance(f64::INFINITY).unwrap();
    }
    // One evaluation first, so that the particles are in cell order for both below.
    sim.refresh_rates();
    sim.refresh_rates();
    let dt = 1e-4;
    let double = sim.flow_shifts(dt).expect("shifting is on").to_vec();
    let tau = sim.fluid.tau.clone();
    sim.set_precision(Precision::Mixed).unwrap();
    sim.fluid.tau = tau;
    sim.refresh_rates();
    let mixed = sim.flow_shifts(dt).expect("shifting is on").to_vec();
    let k = WendlandC2::new(h);
    let max_grad = (1..1000)
        .map(|q| k.dw_dr(q as f64 * 2e-3 * h).abs())
        .fold(0.0, f64::max);
    let scale = a * h * u * dt * dx * dx * max_grad;
    let worst = (mixed.iter().zip(&double))
        .map(|(m, d)| (m - d).norm())
        .fold(0.0, f64::max);
    let largest = double.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let moved = double.iter().filter(|v| v.norm() > 0.0).count();
    println!(
        "{name} ({} particles, {moved} shifted): shifts differ by {:.2e} of one term's {scale:.3e} m (the largest shift {largest:.3e} m)",
        double.len(),
        worst / scale
    );
    assert!(
        largest > 0.0 && moved > double.len() / 2,
        "{name}: nothing compared"
    );
    assert!(
        worst < SHIFT_TOLERANCE * scale,
        "{name}: the mixed plan's shift differs by {:e} of one term",
        worst / scale
    );
}

/// The shifted dam break (repulsive walls: the shift loses its part into a wall) as the
/// surge runs along the floor.
#[test]
fn mixed_shifts_match_double_on_the_dam_break_with_repulsive_walls() {
    compare_shifts("dam_break", 1500);
}

/// The dam break against the obstacle (dummy walls: their particles count in the
/// concentration).
#[test]
fn mixed_shifts_match_double_on_the_obstacle_with_dummy_walls() {
    compare_shifts("dam_break_obstacle", 1500);
}
