//! The solver's results to the bit, against checked-in digests (`tests/golden/digests.txt`).
//!
//! Each configuration runs a shipped case with options that select one of the compiled
//! pass combinations (kernel, wall model, precision, density form, viscosity form, fused or
//! two-pass stress, kernel-gradient correction, XSPH, re-initialisation, shifting, the
//! transport velocity (the Re = 1000 cavity), packing,
//! energy, bodies, joints, periodic axes, the integrator) for a few hundred steps, and hashes every state
//! and rate array, the boundary's extrapolated state, the bodies, the reactions and an
//! interpolation. A change of code that is meant to move no result (a restructuring, a
//! faster loop) must leave every digest as it is. A change that is meant to move results
//! regenerates them with `SPHFSI_BLESS=1 cargo test --release --test golden` and says so in
//! its commit.

mod common;

use sphfsi::Simulation;
use sphfsi::math::Vec2;
use std::collections::BTreeMap;
use std::fmt::Write;

/// FNV-1a over 64-bit words: a fixed, dependency-free digest.
#[derive(Default)]
struct Digest(u64);

impl Digest {
    fn word(&mut self, w: u64) {
        if self.0 == 0 {
            self.0 = 0xcbf2_9ce4_8422_2325;
        }
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn f(&mut self, x: f64) {
        self.word(x.to_bits());
    }
    fn v(&mut self, v: Vec2) {
        self.f(v.x);
        self.f(v.y);
    }
    fn fs(&mut self, xs: &[f64]) {
        self.word(xs.len() as u64);
        xs.iter().for_each(|&x| self.f(x));
    }
    fn vs(&mut self, xs: &[Vec2]) {
        self.word(xs.len() as u64);
        xs.iter().for_each(|&x| self.v(x));
    }
}

/// The digests of a simulation's whole state and of its interpolation at a few points
/// (the probes'), apart so that a change of either shows as such.
fn digest(sim: &Simulation) -> (u64, u64) {
    let mut d = Digest::default();
    let f = &sim.fluid;
    d.word(f.id.len() as u64);
    f.id.iter().for_each(|&i| d.word(u64::from(i)));
    d.vs(&f.pos);
    d.vs(&f.vel);
    d.fs(&f.rho);
    d.fs(&f.pressure);
    d.vs(&f.acc);
    d.fs(&f.drho);
    d.vs(&f.xsph);
    f.tau.iter().flatten().for_each(|&x| d.f(x));
    f.grad_corr
        .iter()
        .for_each(|m| m.iter().for_each(|&x| d.f(x)));
    d.fs(&f.temp);
    d.fs(&f.dtemp);
    let b = &sim.boundary;
    d.vs(&b.pos);
    d.vs(&b.vel);
    d.fs(&b.pressure);
    d.fs(&b.rho);
    d.vs(&b.vel_ghost);
    d.fs(&b.temp_ghost);
    d.vs(&sim.reactions);
    for body in sim.bodies() {
        d.v(body.position);
        d.f(body.angle);
        d.v(body.velocity);
        d.f(body.angular_velocity);
        d.v(body.fluid_force);
        d.f(body.fluid_torque);
    }
    d.f(sim.time);
    d.f(sim.dt);
    d.word(sim.step);
    let state = d.0;
    // The interpolation of the probes, at a few points across the fluid.
    let mut d = Digest::default();
    let (lo, hi) = sim.domain;
    let points: Vec<Vec2> = (1..8).map(|q| lo + (hi - lo) * (q as f64 / 8.0)).collect();
    for s in sim.interpolate(&points).into_iter().flatten() {
        d.v(s.velocity);
        d.f(s.pressure);
        d.f(s.density);
        d.f(s.temperature);
    }
    (state, d.0)
}

/// One configuration: a case, its overrides, steps, whether it settles first and whether
/// it computes the reactions on every boundary particle.
struct Config {
    name: &'static str,
    case: &'static str,
    overrides: &'static [&'static str],
    steps: usize,
    settle: bool,
    reactions: bool,
}

const fn c(
    name: &'static str,
    case: &'static str,
    overrides: &'static [&'static str],
    steps: usize,
) -> Config {
    Config {
        name,
        case,
        overrides,
        steps,
        settle: false,
        reactions: false,
    }
}

const DAM: &[&str] = &["discretization.dx=0.05"];
const BOX: &[&str] = &["discretization.dx=0.05"];

fn configs() -> Vec<Config> {
    vec![
        c("dam_mixed", "dam_break", DAM, 200),
        c(
            "dam_double",
            "dam_break",
            &["discretization.dx=0.05", "scheme.precision=\"double\""],
            200,
        ),
        c(
            "dam_wendland_dummy",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "discretization.kernel=\"wendland_c2\"",
                "boundary.model=\"adami\"",
            ],
            200,
        ),
        c(
            "dam_dummy_double",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "boundary.model=\"adami\"",
                "scheme.precision=\"double\"",
            ],
            200,
        ),
        c(
            "dam_kgc_xsph",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "scheme.kernel_gradient_correction.every=10",
                "scheme.xsph.epsilon=0.5",
            ],
            100,
        ),
        c(
            "dam_kgc_dummy_exact",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "boundary.model=\"adami\"",
                "scheme.kernel_gradient_correction.every=10",
                "scheme.exact_viscous_stress=true",
            ],
            100,
        ),
        c(
            "dam_shepard",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "scheme.density_reinit.method=\"shepard\"",
                "scheme.density_reinit.every=20",
            ],
            100,
        ),
        // Summation density on repulsive walls: the paper's dam break (no density
        // diffusion, which summation refuses), its preset's XSPH, correction and
        // same-step stress.
        c(
            "paper_dam_summation",
            "paper/dam_break",
            &["discretization.dx=0.05", "scheme.density=\"summation\""],
            100,
        ),
        c(
            "dam_mls_morris",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "scheme.viscosity=\"morris\"",
                "fluid.viscosity=10.0",
                "scheme.density_reinit.method=\"mls\"",
                "scheme.density_reinit.every=20",
            ],
            100,
        ),
        c(
            "dam_morris_dummy",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "boundary.model=\"adami\"",
                "scheme.viscosity=\"morris\"",
                "fluid.viscosity=10.0",
            ],
            100,
        ),
        c(
            "dam_exact_stress",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "scheme.exact_viscous_stress=true",
                "scheme.precision=\"double\"",
            ],
            100,
        ),
        Config {
            settle: true,
            reactions: true,
            ..c("main_settled_mixed", "dam_break_floating_box", BOX, 300)
        },
        c(
            "main_double",
            "dam_break_floating_box",
            &["discretization.dx=0.05", "scheme.precision=\"double\""],
            300,
        ),
        c(
            "cavity_re100",
            "cavity_re100",
            &["discretization.dx=4e-5"],
            300,
        ),
        c(
            "cavity_re1000",
            "cavity_re1000",
            &["discretization.dx=4e-5"],
            300,
        ),
        c("couette", "couette", &[], 300),
        c("poiseuille", "poiseuille", &[], 300),
        c("taylor_green", "taylor_green", &[], 200),
        c("heat_fixed", "heat_fixed_walls", &[], 200),
        c("heat_varying", "heat_varying_walls", &[], 200),
        c("spin_down", "vortex_spin_down", &[], 200),
        c("shear_cavity", "shear_cavity", &[], 200),
        c(
            "hydrostatic",
            "hydrostatic",
            &["discretization.dx=0.05"],
            200,
        ),
        Config {
            settle: true,
            ..c("still_water_packing", "floating_box_still_water", &[], 100)
        },
        Config {
            settle: true,
            ..c("sinking_cylinder", "sinking_cylinder", &[], 100)
        },
        c("flap_gate", "flap_gate", &["discretization.dx=0.05"], 200),
        c(
            "obstacle",
            "dam_break_obstacle",
            &["discretization.dx=0.05"],
            200,
        ),
        // The staggered integrator: its density pass in lanes on both wall models, and as
        // a whole evaluation in double precision.
        c(
            "dam_staggered",
            "dam_break",
            &["discretization.dx=0.05", "time.integrator=\"staggered\""],
            200,
        ),
        c(
            "dam_staggered_double",
            "dam_break",
            &[
                "discretization.dx=0.05",
                "time.integrator=\"staggered\"",
                "scheme.precision=\"double\"",
            ],
            200,
        ),
        Config {
            reactions: true,
            ..c(
                "main_staggered",
                "dam_break_floating_box",
                &["discretization.dx=0.05", "time.integrator=\"staggered\""],
                300,
            )
        },
    ]
}

fn run(cfg: &Config) -> (u64, u64) {
    let mut overrides: Vec<&str> = cfg.overrides.to_vec();
    // Short settling phases: the digest is of the code path, not of the physics.
    let short = "settling.duration=0.02";
    if cfg.settle {
        overrides.push(short);
    }
    // The CLI's default, which `common::load` turns off: the walls' loads averaged, so
    // every wall particle's reaction is computed every step and is in the digest.
    let mut loaded = common::load(cfg.case, &overrides);
    loaded.case.output.average_wall_loads = true;
    let mut sim = Simulation::new(&loaded).unwrap_or_else(|e| panic!("{}: {e}", cfg.name));
    sim.compute_reactions = cfg.reactions;
    if cfg.settle {
        sim.settle().unwrap_or_else(|e| panic!("{}: {e}", cfg.name));
    }
    for _ in 0..cfg.steps {
        sim.advance(f64::INFINITY)
            .unwrap_or_else(|e| panic!("{}: {e}", cfg.name));
    }
    sim.refresh_pressure();
    digest(&sim)
}

const DIGESTS: &str = "tests/golden/digests.txt";

#[test]
fn every_pass_combination_gives_the_checked_in_bits() {
    let got: BTreeMap<String, u64> = configs()
        .iter()
        .flat_map(|c| {
            let (state, probes) = run(c);
            [
                (format!("{}.state", c.name), state),
                (format!("{}.probes", c.name), probes),
            ]
        })
        .collect();
    let path = common::crate_path(DIGESTS);
    if std::env::var_os("SPHFSI_BLESS").is_some() {
        let mut text = String::from("# name digest (tests/golden.rs; SPHFSI_BLESS=1 rewrites)\n");
        for (name, d) in &got {
            writeln!(text, "{name} {d:016x}").unwrap();
        }
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, text).unwrap();
        return;
    }
    let text = std::fs::read_to_string(&path).expect("tests/golden/digests.txt");
    let want: BTreeMap<String, u64> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let (n, d) = l.split_once(' ').expect("name digest");
            (
                n.to_string(),
                u64::from_str_radix(d.trim(), 16).expect("hex digest"),
            )
        })
        .collect();
    let differ: Vec<&str> = got
        .iter()
        .filter(|(n, d)| want.get(*n) != Some(d))
        .map(|(n, _)| n.as_str())
        .collect();
    assert!(
        differ.is_empty() && want.len() == got.len(),
        "results moved in: {differ:?} (of {} digests)",
        got.len()
    );
}
