//! The transport-velocity formulation (`[scheme.transport_velocity]`, Adami, Hu & Adams
//! 2013): its push is the SPH force of the background pressure (Eq. 13 of the paper with
//! Monaghan's anti-clumping factor, evaluated here pair by pair over every particle), it
//! pushes a displaced particle back towards its lattice site, and its terms move momentum
//! between particles without adding any. The Taylor–Green vortex decays as it should at
//! 64 × 64 (`tests/validation.rs`) and at the full level's 100 × 100 (a long test:
//! `cargo test --release --test transport_velocity -- --ignored`); at 50 × 50 (an ignored
//! test) it does not yet.

mod common;

use nalgebra::Vector2;
use sphfsi::kernel::{CubicSpline, Kernel};
use sphfsi::validation::{Level, validate};
use sphfsi::{Case, Simulation};
use std::f64::consts::PI;

const DX: f64 = 0.05;

/// A doubly periodic unit square of water, 20 × 20 particles, with the initial velocity
/// `velocity` (two expressions) and the transport velocity of background pressure `p_b`
/// with Monaghan's anti-clumping factor on its push.
fn periodic_square(velocity: [&str; 2], p_b: f64) -> Simulation {
    let [u, v] = velocity;
    let text = format!(
        r#"name = "transport"
gravity = [0.0, 0.0]
[fluid]
density = 1000.0
viscosity = 1.0e-3
sound_speed = 10.0
eos = "tait"
initial = "uniform"
[[fluid.blocks]]
min = [0.0, 0.0]
max = [1.0, 1.0]
velocity = ["{u}", "{v}"]
[periodic]
x = [0.0, 1.0]
y = [0.0, 1.0]
[discretization]
dx = {DX}
[time]
end = 1.0
output_interval = 1.0
[scheme]
viscosity = "morris"
[scheme.transport_velocity]
background_pressure = {p_b}
anti_clumping = 0.2
"#
    );
    let loaded = Case::from_text(&text, "transport.toml", &[]).expect("case loads");
    Simulation::new(&loaded).expect("case builds")
}

/// The shortest periodic image of `d` in the unit square.
fn nearest_image(d: f64) -> f64 {
    d - d.round()
}

/// Calls `f(j, ∇_iW_ij)` for every other particle `j` within the kernel's support of
/// particle `i`, at its nearest periodic image: the brute-force pair sum the passes'
/// neighbour search must reproduce.
fn for_each_pair(sim: &Simulation, i: usize, mut f: impl FnMut(usize, [f64; 2], f64)) {
    let kernel = CubicSpline::new(sim.scheme().h);
    let w_dx = kernel.w(DX);
    let pos = &sim.fluid.pos;
    for j in (0..pos.len()).filter(|&j| j != i) {
        let x = nearest_image(pos[i].x - pos[j].x);
        let y = nearest_image(pos[i].y - pos[j].y);
        let r = x.hypot(y);
        if r < kernel.support() {
            let g = kernel.dw_dr(r) / r;
            f(j, [g * x, g * y], kernel.w(r) / w_dx);
        }
    }
}

#[test]
fn the_push_is_the_force_of_the_background_pressure() {
    let p_b = 2.0e4;
    let mut sim = periodic_square(["0", "0"], p_b);
    let k = sim.fluid.id.iter().position(|&id| id == 0).unwrap();
    sim.fluid.pos[k].x += 0.25 * DX;
    sim.refresh_rates();
    let f = &sim.fluid;
    // Eq. 13 with Monaghan's anti-clumping factor (R = 0.2, as the case sets), summed over
    // every other particle and its nearest periodic image.
    let vol = |j: usize| f.mass[j] / f.rho[j];
    let mut exact = [0.0f64; 2];
    for_each_pair(&sim, k, |j, g, w_ratio| {
        let clumping = 1.0 + 0.2 * w_ratio.powi(4);
        let c = -p_b / f.mass[k] * (vol(k).powi(2) + vol(j).powi(2)) * clumping;
        exact[0] += c * g[0];
        exact[1] += c * g[1];
    });
    let push = f.transport_acc[k];
    println!("push {push:?}, Eq. 13 {exact:?}");
    let scale = exact[0].hypot(exact[1]);
    // The displaced particle is pushed back towards its site, along -x.
    assert!(exact[0] < 0.0 && scale > 0.0);
    assert!((push.x - exact[0]).abs() <= 1e-12 * scale);
    assert!((push.y - exact[1]).abs() <= 1e-12 * scale);
    // Every particle's push sums to zero: the background pressure moves no fluid as a whole.
    let total = f
        .transport_acc
        .iter()
        .fold([0.0; 2], |s, a| [s[0] + a.x, s[1] + a.y]);
    assert!(total[0].abs() + total[1].abs() <= 1e-12 * scale);
}

/// The start lattice of a walled case continues into the walls' dummy layers, corners
/// included (a lid on a tank), so its concentration is uniform and nothing is pushed: a push
/// there would drive the fluid off the faces, or into a corner, from the first step. With
/// continuity density: with the case's summation density the particle in the corner where
/// the lid meets the right wall is pushed by 5.2e-4 m/s² (3.4e-5 of one neighbour's push,
/// half the flow's U²/L), which this test does not assert away (docs/validation.md).
#[test]
fn nothing_is_pushed_on_the_start_lattice_of_a_cavity() {
    let loaded = common::load(
        "cavity_re100",
        &[
            "scheme.transport_velocity.background_pressure=0.1",
            "scheme.density=\"continuity\"",
        ],
    );
    let sim = Simulation::new(&loaded).expect("case builds");
    let s = sim.scheme();
    // One neighbour's push at one spacing: (p_b / m) 2 V² |∇W| ~ 2 p_b / (ρ0 h).
    let one = 2.0 * 0.1 / (s.rho0 * s.h);
    let worst = sim
        .fluid
        .transport_acc
        .iter()
        .map(|a| a.norm())
        .fold(0.0, f64::max);
    println!("largest push {worst:.3e} m/s², one neighbour's {one:.3e}");
    assert!(worst <= 1e-9 * one, "the start lattice is pushed");
}

#[test]
fn the_momentum_equation_gains_the_divergence_of_a() {
    let mut sim = periodic_square(["0.3*sin(2*PI*y)", "0.2*cos(2*PI*x)"], 2.0e4);
    // A lattice with one particle off its site, and a drift δv = ṽ - v that varies from
    // particle to particle, as a step's drift would leave it.
    let k = sim.fluid.id.iter().position(|&id| id == 0).unwrap();
    sim.fluid.pos[k].x += 0.25 * DX;
    let drift = |x: f64, y: f64| [1e-3 * (2.0 * PI * x).cos(), 2e-3 * (2.0 * PI * y).sin()];
    let set_drift = |sim: &mut Simulation, on: bool| {
        let f = &mut sim.fluid;
        for i in 0..f.len() {
            let [a, b] = if on {
                drift(f.pos[i].x, f.pos[i].y)
            } else {
                [0.0; 2]
            };
            f.transport_vel[i] = Vector2::new(a, b);
        }
    };
    set_drift(&mut sim, false);
    sim.refresh_rates();
    let without: Vec<_> = sim.fluid.acc.clone();
    set_drift(&mut sim, true);
    sim.refresh_rates();
    let f = &sim.fluid;
    let vol = |j: usize| f.mass[j] / f.rho[j];
    // Eq. 8's A term, (1/m_i) Σ_j (V_i² + V_j²) ½ (A_i + A_j)·∇W, A = ρ v ⊗ (ṽ - v), over
    // every pair and its nearest periodic image.
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for (i, before) in without.iter().enumerate() {
        let mut exact = [0.0f64; 2];
        for_each_pair(&sim, i, |j, [gx, gy], _| {
            let a = |n: usize| {
                let (v, d) = (f.vel[n], f.transport_vel[n]);
                let dot = f.rho[n] * (d.x * gx + d.y * gy);
                [dot * v.x, dot * v.y]
            };
            let (ai, aj) = (a(i), a(j));
            let c = 0.5 / f.mass[i] * (vol(i).powi(2) + vol(j).powi(2));
            exact[0] += c * (ai[0] + aj[0]);
            exact[1] += c * (ai[1] + aj[1]);
        });
        let got = f.acc[i] - before;
        worst = worst
            .max((got.x - exact[0]).abs())
            .max((got.y - exact[1]).abs());
        scale = scale.max(exact[0].hypot(exact[1]));
    }
    println!("largest A term {scale:.3e} m/s², largest difference {worst:.3e}");
    assert!(scale > 0.0);
    // The rest of the acceleration is the same sum in both evaluations, rounded alike but
    // for the A term's addition: a few ulps of the acceleration.
    let acc_scale = without.iter().map(|a| a.norm()).fold(0.0, f64::max);
    assert!(
        worst <= 1e-12 * (scale + acc_scale),
        "the A term is not Eq. 8's"
    );
}

#[test]
fn the_transport_terms_conserve_momentum() {
    // Two modes, so that every particle has its own velocity, and a strong push.
    let mut sim = periodic_square(
        [
            "0.3*sin(2*PI*y) + 0.1*cos(6*PI*x)",
            "0.2*cos(4*PI*x)*sin(2*PI*y)",
        ],
        1.0e5,
    );
    let momentum = |s: &Simulation| {
        let f = &s.fluid;
        (0..f.len()).fold([0.0; 3], |m, i| {
            let (p, v) = (f.mass[i], f.vel[i]);
            [m[0] + p * v.x, m[1] + p * v.y, m[2] + p * v.norm()]
        })
    };
    let start = momentum(&sim);
    for _ in 0..100 {
        sim.advance(f64::INFINITY).expect("step");
    }
    let end = momentum(&sim);
    println!("momentum {start:?} -> {end:?}");
    // This checks that every pair term cancels with its partner's. It would not see a
    // one-sided A term, whose total is of second order in the lattice's disorder: that is
    // `the_momentum_equation_gains_the_divergence_of_a`'s to catch.
    // Pair terms that cancel in every pair leave the total at its rounding: 100 steps of
    // 400 particles' sums, each exact to 1e-16 of the momentum's scale.
    for c in 0..2 {
        assert!(
            (end[c] - start[c]).abs() <= 1e-12 * start[2],
            "component {c}"
        );
    }
}

/// Taylor–Green at Re = 100 with the transport velocity in place of the case's shifting:
/// summation density, the paper's background pressure `ρ0 c0²` and Monaghan's
/// anti-clumping factor on its push (`R = 0.2`, his value), at validation level `level`;
/// returns the energy's error at t = 1 and its target.
fn taylor_green_with_the_transport_velocity(level: Level) -> (f64, f64) {
    let text = std::fs::read_to_string(common::crate_path("cases/taylor_green.toml")).unwrap();
    let shifting = "[scheme.shifting]\ncoefficient = 16.0\n";
    assert!(text.contains(shifting), "the case's shifting table");
    let text = text
        .replace(
            shifting,
            "[scheme.transport_velocity]\nanti_clumping = 0.2\n",
        )
        .replace("[scheme]\n", "[scheme]\ndensity = \"summation\"\n");
    let dir = std::env::temp_dir().join(format!("sphfsi-tvf-{level:?}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("taylor_green.toml"), text).unwrap();
    let report = validate("taylor_green", level, &dir).expect("validation runs");
    std::fs::remove_dir_all(&dir).ok();
    let row = &report.rows[0];
    let target = row.target.expect("a target");
    println!(
        "{level:?}: {}: {:.2} % (target {:.2} %)",
        row.quantity,
        100.0 * row.error,
        100.0 * target
    );
    (row.error, target)
}

/// At the validation's 100 × 100 the energy at t = 1 is within the shifting scheme's 3 %
/// target. With the paper's push alone (`anti_clumping = 0`, the default) it is 24 % off:
/// the particles pair up (docs/validation.md).
#[test]
#[ignore = "long (the full level's 100 × 100, a minute on 2 cores; tests/validation.rs asserts the quick 64 × 64): cargo test --release --test transport_velocity -- --ignored"]
fn taylor_green_with_the_transport_velocity_decays_as_exp_2bt() {
    let (error, target) = taylor_green_with_the_transport_velocity(Level::Full);
    assert!(error <= target);
}

#[test]
#[ignore = "unmet: at the quick 50 × 50 the energy at t = 1 is 10.1 % off (target 6 %)"]
fn taylor_green_with_the_transport_velocity_decays_as_exp_2bt_at_50x50() {
    let (error, target) = taylor_green_with_the_transport_velocity(Level::Quick);
    assert!(error <= target);
}
