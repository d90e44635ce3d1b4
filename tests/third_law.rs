//! Newton's third law: in a tank with a floating body, the fluid's momentum changes only
//! by gravity and the forces from walls and bodies, which are exactly minus the reactions
//! the walls and the body receive — for both wall models.
//!
//! Tolerance: every pair force appears once with each sign, so `Σ m_i a_i` and
//! `M g - Σ_k R_k` differ only by rounding in sums of ~10⁵ terms of size ≲ M g: far below
//! 1e-9 M g. The momentum update of the leapfrog, `P_{n+1} - P_n = dt/2 (F_n + F_{n+1})`,
//! holds to the same rounding.
//!
//! In mixed precision (the fluid pair terms in `f32`, `scheme.precision = "mixed"`) the
//! two signs of a pair force are rounded apart at `f32`'s ε = 6·10⁻⁸ of the pair force.
//! The largest pair forces are the pressure terms, `|a_ij| ~ (p/ρ²) m |∇W| ~ 100 g` at
//! this resolution, and ~10 N pair roundings of random sign add up to
//! `ε · 100 g · m · √(10 N)`, which over `M g = N m g` is `6·10⁻⁶ √(10/N)`: 5·10⁻⁷ M g for
//! the N = 1210 fluid particles here (5.3·10⁻⁷ measured). The mixed test holds it to
//! 10⁻⁵ M g, twenty times that estimate and five orders below the weight it balances.

mod common;

use sphfsi::math::Vec2;

/// In double precision, to the `f64` rounding bound.
fn check(model: &str, extra: &[&str]) -> sphfsi::Simulation {
    let mut extra = extra.to_vec();
    extra.push("scheme.precision=\"double\"");
    let sim = check_to(model, &extra, 1e-9);
    assert!(!sim.scheme().mixed);
    sim
}

/// [`check`] with the imbalance bound `bound` (in M g, and in M g dt for the momentum).
fn check_to(model: &str, extra: &[&str], bound: f64) -> sphfsi::Simulation {
    let mut overrides = vec![
        format!("boundary.model={model}"),
        "discretization.dx=0.04".to_string(),
        // Packing needs dummy particles; the balance does not depend on it.
        format!("settling.packing={}", model == "adami"),
    ];
    overrides.extend(extra.iter().map(|s| s.to_string()));
    let o: Vec<&str> = overrides.iter().map(|s| s.as_str()).collect();
    let mut sim = common::settled("floating_box_still_water", &o);
    sim.compute_reactions = true;
    let gravity = sim.scheme().gravity;
    let total = |s: &sphfsi::Simulation| {
        let mut m = 0.0;
        let mut p = Vec2::zeros();
        let mut f = Vec2::zeros();
        for i in 0..s.fluid.len() {
            m += s.fluid.mass[i];
            p += s.fluid.mass[i] * s.fluid.vel[i];
            f += s.fluid.mass[i] * s.fluid.acc[i];
        }
        (m, p, f)
    };
    // One step so that the reactions belong to the current rates.
    sim.advance(f64::INFINITY).unwrap();
    let (mass, mut p_prev, mut f_prev) = total(&sim);
    let weight = mass * gravity.norm();
    let mut worst_force = 0.0f64;
    let mut worst_momentum = 0.0f64;
    for _ in 0..300 {
        let dt = sim.dt;
        sim.advance(f64::INFINITY).unwrap();
        let (_, p, f) = total(&sim);
        let reactions: Vec2 = sim.reactions.iter().sum();
        let external = mass * gravity - reactions;
        worst_force = worst_force.max((f - external).norm() / weight);
        worst_momentum =
            worst_momentum.max(((p - p_prev) - 0.5 * dt * (f_prev + f)).norm() / (weight * dt));
        p_prev = p;
        f_prev = f;
    }
    println!(
        "{model}: |Σ m a - (M g - Σ R)| ≤ {worst_force:.2e} M g; momentum update error ≤ {worst_momentum:.2e} M g dt"
    );
    assert!(
        worst_force < bound,
        "{model}: third-law imbalance {worst_force:e} M g"
    );
    assert!(
        worst_momentum < bound,
        "{model}: momentum imbalance {worst_momentum:e} M g dt"
    );
    common::assert_walls_hold(&sim, &format!("floating box, {model}"));
    sim
}

#[test]
fn fluid_momentum_balances_wall_and_body_reactions_adami() {
    check("adami", &[]);
}

/// The same with a viscous stress that matters, lagged by one step: the tank's no-slip
/// walls slide along themselves at 0.5 m/s through an oil-like fluid (ν = 1e-3 m²/s) and
/// shear it, so the dummy walls' share of the viscous stress (`τ_i` of the fluid) is in the
/// forces and the reactions, which must both use the lagged `τ` the forces used.
#[test]
fn fluid_momentum_balances_wall_and_body_reactions_with_the_lagged_viscous_stress() {
    let sim = check(
        "adami",
        &[
            "fluid.viscosity=1.0",
            "walls.tank.conditions={no_slip=true, tangential_speed=0.5}",
        ],
    );
    assert!(sim.scheme().lagged_stress, "the stress is lagged here");
    let tau_max = sim.fluid.tau.iter().map(|t| t[2].abs()).fold(0.0, f64::max);
    println!("largest shear stress {tau_max:.3e} Pa");
    assert!(tau_max > 1.0, "the walls shear the fluid: {tau_max} Pa");
}

#[test]
fn fluid_momentum_balances_wall_and_body_reactions_monaghan_kos() {
    check("monaghan_kos", &[]);
}

/// Both wall models in mixed precision, to the `f32` rounding bound of the module's notes.
/// This checks that the pair and wall forces stay antisymmetric to rounding, not that they
/// are right: `tests/mixed_precision.rs` compares them with the `f64` ones.
#[test]
fn fluid_momentum_balances_wall_and_body_reactions_in_mixed_precision() {
    for model in ["monaghan_kos", "adami"] {
        let sim = check_to(model, &["scheme.precision=\"mixed\""], 1e-5);
        assert!(sim.scheme().mixed, "the mixed pass runs");
    }
}

/// Without `compute_reactions` the reactions are computed on the bodies' particles only
/// (the coupling reads no others): those are the same bits as when every reaction is
/// computed, and the fixed walls' are zero. Both wall models; the two runs start from the
/// same settled state (the build and settling are deterministic).
#[test]
fn bodies_only_reactions_equal_the_bodies_share_of_all_reactions() {
    use sphfsi::particles::OwnerKind;
    for model in ["monaghan_kos", "adami"] {
        let o = [
            format!("boundary.model={model}"),
            "discretization.dx=0.04".to_string(),
            format!("settling.packing={}", model == "adami"),
            // Sampled wall loads: between outputs only the bodies' reactions are computed.
            "output.average_wall_loads=false".to_string(),
        ];
        let o: Vec<&str> = o.iter().map(|s| s.as_str()).collect();
        let mut all = common::settled("floating_box_still_water", &o);
        let mut bodies = common::settled("floating_box_still_water", &o);
        all.compute_reactions = true;
        for _ in 0..20 {
            all.advance(f64::INFINITY).unwrap();
            bodies.advance(f64::INFINITY).unwrap();
        }
        let b = &all.boundary;
        let is_body = |k: usize| b.owners[b.owner[k] as usize].kind == OwnerKind::Body;
        let (mut on_bodies, mut on_walls) = (0, 0);
        for k in 0..b.len() {
            if is_body(k) {
                assert_eq!(
                    all.reactions[k], bodies.reactions[k],
                    "{model}: body particle {k}"
                );
                on_bodies += (all.reactions[k].norm() > 0.0) as usize;
            } else {
                assert_eq!(
                    bodies.reactions[k],
                    Vec2::zeros(),
                    "{model}: wall particle {k}"
                );
                on_walls += (all.reactions[k].norm() > 0.0) as usize;
            }
        }
        println!("{model}: {on_bodies} body and {on_walls} wall particles with a reaction");
        assert!(
            on_bodies > 0 && on_walls > 0,
            "{model}: both have reactions"
        );
        assert_eq!(all.fluid.pos, bodies.fluid.pos, "{model}: the same flow");
    }
}
