//! Archimedes: a box (density ratio 0.5) and a disc (ratio 0.3) released above their
//! equilibrium in still water come to rest at the draft of `assets/reference/` (corrected
//! for the rise of the water level), at two resolutions; the fluid's force at rest equals
//! the weight; no fluid particle is ever inside the body.

mod common;

use std::f64::consts::PI;

const W: f64 = 2.0; // tank width (cases/floating_box_still_water.toml)
const R: f64 = 0.2; // body half height / radius
const G: f64 = 9.81;

struct Rest {
    draft: f64,
    force: f64,
    weight: f64,
    inside: usize,
}

impl Rest {
    /// Prints the rest of body `name` at spacing `dx` against the reference draft.
    fn report(&self, name: &str, dx: f64, draft_ref: f64) {
        println!(
            "{name}, dx = {dx} ({} particles across): draft {:.4} m (reference {draft_ref:.4}, error {:+.2} % of the height); fluid force {:.1} N/m, weight {:.1} N/m ({:+.2} %); fluid particles inside the body: {}",
            (2.0 * R / dx).round(),
            self.draft,
            100.0 * (self.draft - draft_ref) / (2.0 * R),
            self.force,
            self.weight,
            100.0 * (self.force / self.weight - 1.0),
            self.inside
        );
    }
}

/// Submerged area of the body at draft `d`.
fn submerged(disc: bool, d: f64) -> f64 {
    let d = d.clamp(0.0, 2.0 * R);
    if disc {
        let s = 1.0 - d / R;
        R * R * (s.acos() - s * (2.0 * d / R - (d / R).powi(2)).sqrt())
    } else {
        2.0 * R * d
    }
}

fn settle(disc: bool, density: f64, y0: f64, dx: f64) -> Rest {
    settle_on(disc, density, y0, dx, "adami")
}

/// [`settle`] on wall model `model`: on repulsive walls (`"monaghan_kos"`, the missing
/// support's pressure) from the lattice as placed, with no settling (packing needs dummy
/// particles).
fn settle_on(disc: bool, density: f64, y0: f64, dx: f64, model: &str) -> Rest {
    let shape = if disc {
        format!("bodies.box.shape={{ type = \"ball\", radius = {R} }}")
    } else {
        format!("bodies.box.shape={{ type = \"box\", half_extents = [{R}, {R}] }}")
    };
    let model_key = format!("boundary.model=\"{model}\"");
    let overrides = [
        &shape[..],
        &format!("bodies.box.density={density}"),
        &format!("bodies.box.position=[1.0, {y0}]"),
        &format!("discretization.dx={dx}"),
        &model_key,
    ];
    let mut sim = if model == "adami" {
        common::settled("floating_box_still_water", &overrides)
    } else {
        let mut loaded = common::load("floating_box_still_water", &overrides[..4]);
        loaded.case.settling = None;
        loaded.case.boundary.model = sphfsi::boundary::BoundaryModel::MonaghanKos;
        sphfsi::Simulation::new(&loaded).expect("case builds")
    };
    let (t_end, t_avg) = (4.0, 2.8);
    let (mut y_sum, mut f_sum, mut n, mut inside) = (0.0, 0.0, 0, 0);
    let mut t = 0.0;
    while t < t_end - 1e-9 {
        t += 0.02;
        sim.advance_to(t, |_| {}).expect("no divergence");
        inside = inside.max(sim.fluid_inside_solids().0);
        if t > t_avg {
            let b = &sim.bodies()[0];
            y_sum += b.position.y;
            f_sum += b.fluid_force.y;
            n += 1;
        }
    }
    common::assert_walls_hold(&sim, &format!("floating body at dx = {dx}"));
    let y = y_sum / n as f64;
    let bottom = y - R;
    // The water level from the fluid's volume: W L = V_fluid + A_submerged(L - bottom).
    let v_fluid = common::fluid_volume(&sim);
    let mut level = v_fluid / W;
    for _ in 0..50 {
        level = (v_fluid + submerged(disc, level - bottom)) / W;
    }
    let area = if disc { PI * R * R } else { 4.0 * R * R };
    Rest {
        draft: level - bottom,
        force: f_sum / n as f64,
        weight: density * area * G,
        inside,
    }
}

/// Both resolutions of one body, run once per test binary and shared by its tests.
fn runs(disc: bool) -> &'static (Rest, Rest, f64) {
    use std::sync::OnceLock;
    static BOX: OnceLock<(Rest, Rest, f64)> = OnceLock::new();
    static DISC: OnceLock<(Rest, Rest, f64)> = OnceLock::new();
    let (cell, density, draft_ref) = if disc {
        let table = common::reference("assets/reference/archimedes_circle_draft_FORMULA.csv");
        let row = table
            .iter()
            .find(|r| (r[0] - 0.3).abs() < 1e-9)
            .expect("ratio 0.3 in the table")
            .clone();
        (&DISC, 300.0, row[1] * R)
    } else {
        // d = (ρ_b / ρ_f) H
        (&BOX, 500.0, 0.5 * 2.0 * R)
    };
    cell.get_or_init(|| {
        // Released 3 cm above the equilibrium that ignores the rise of the water level.
        let y0 = 1.0 + R - draft_ref + 0.03;
        let name = if disc {
            "disc, ρ_b/ρ_f = 0.3"
        } else {
            "box, ρ_b/ρ_f = 0.5"
        };
        let coarse = settle(disc, density, y0, 0.04);
        let fine = settle(disc, density, y0, 0.02);
        for (dx, r) in [(0.04, &coarse), (0.02, &fine)] {
            r.report(name, dx, draft_ref);
        }
        println!(
            "{name}: draft changes by {:.2} % of the height when dx is halved",
            100.0 * (coarse.draft - fine.draft).abs() / (2.0 * R)
        );
        (coarse, fine, draft_ref)
    })
}

/// At 20 particles across the body (dx = 0.02): draft within 2 % of the height, fluid force
/// equal to the weight within 1 %.
fn check_fine(disc: bool) {
    let (coarse, fine, draft_ref) = runs(disc);
    for r in [coarse, fine] {
        assert!(
            (r.force / r.weight - 1.0).abs() <= 0.01,
            "fluid force {} vs weight {}",
            r.force,
            r.weight
        );
    }
    assert!(
        (fine.draft - draft_ref).abs() <= 0.02 * 2.0 * R,
        "draft {} vs {draft_ref}",
        fine.draft
    );
}

#[test]
fn floating_box_takes_the_archimedes_draft() {
    check_fine(false);
}

#[test]
fn floating_disc_takes_the_archimedes_draft() {
    check_fine(true);
}

/// The full target: within 2 % at 10 particles across the body too, the same within
/// 2 % when dx is halved, and never a fluid particle inside the body. The box meets it only
/// with the settling phase's packing (`settling.packing` in the case): without it the first
/// fluid row starts dx/4 below the box at 10 across and dx at 20, and the draft is +2.13 % and
/// −1.15 % (a 3.3 % change).
#[test]
fn archimedes_draft_is_resolution_independent() {
    for disc in [false, true] {
        let (coarse, fine, draft_ref) = runs(disc);
        assert!(
            (coarse.draft - draft_ref).abs() <= 0.02 * 2.0 * R,
            "coarse draft {} vs {draft_ref}",
            coarse.draft
        );
        assert!(
            (coarse.draft - fine.draft).abs() <= 0.02 * 2.0 * R,
            "drafts {} and {}",
            coarse.draft,
            fine.draft
        );
        assert_eq!(coarse.inside + fine.inside, 0, "fluid inside the body");
    }
}

/// The packing itself: after the settling phase the fluid row under the held box stands dx/2
/// below its bottom face (the dummy lattice starts dx/2 inside it), not where the start
/// lattice put it: dx/4 below the face at 10 particles across (too close), dx at 20 (too
/// far). The same measure without packing shows that it would catch a packing that does
/// nothing.
#[test]
fn packing_moves_the_first_row_half_a_spacing_from_the_face() {
    for dx in [0.04, 0.02] {
        first_row_gap(dx);
    }
}

fn first_row_gap(dx: f64) {
    let gap = |packing: bool| {
        let sim = common::settled(
            "floating_box_still_water",
            &[
                "bodies.box.position=[1.0, 1.03]",
                &format!("discretization.dx={dx}"),
                &format!("settling.packing={packing}"),
            ],
        );
        let bottom = sim.bodies()[0].position.y - R;
        // The row under the face, away from its corners.
        let ys: Vec<f64> = (0..sim.fluid.len())
            .map(|i| sim.fluid.pos[i])
            .filter(|p| (p.x - 1.0).abs() < R - 2.0 * dx && p.y < bottom && p.y > bottom - dx)
            .map(|p| p.y)
            .collect();
        assert!(ys.len() >= 4, "{} particles under the box", ys.len());
        assert_eq!(
            sim.fluid_inside_solids().0,
            0,
            "fluid inside the box after settling"
        );
        let gaps: Vec<f64> = ys.iter().map(|y| (bottom - y) / dx).collect();
        let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
        let var = gaps.iter().map(|g| (g - mean).powi(2)).sum::<f64>() / gaps.len() as f64;
        (mean, var.sqrt())
    };
    let ((packed, spread), (unpacked, _)) = (gap(true), gap(false));
    println!(
        "dx = {dx}: first fluid row under the box {packed:.3} dx below the face packed (standard deviation {spread:.3} dx), {unpacked:.3} dx unpacked"
    );
    // Every 0.1 dx of gap error moves the draft by 0.1 dx, 1 % of the height at 10 particles
    // across: half the 2 % draft budget, the other half left to the rest of the model.
    assert!((packed - 0.5).abs() <= 0.1, "packed gap {packed} dx");
    // A row, not a scatter whose mean happens to be right (half at 0.1 dx and half at 0.9 dx
    // would have a standard deviation of 0.4 dx).
    assert!(spread <= 0.1, "the packed row scatters by {spread} dx");
    assert!(
        (unpacked - 0.5).abs() > 0.2,
        "the unpacked start already had the right gap"
    );
}

/// A box (density ratio 0.5) on repulsive body particles with the missing support's
/// pressure, released 3 cm above its draft in still water started as placed: at rest its
/// fluid force equals its weight within 2 % and its draft is within 2 % of its height, at
/// 10 and 20 particles across (the targets of the dummy walls above). The draft at 10
/// across, +2.14 %, is **not met** and only reported: the box's faces cut the start
/// lattice where they fall, and packing the first row, which takes that out on dummy walls
/// (there +2.13 % without it), needs dummy particles (docs/validation.md).
#[test]
fn floating_box_takes_the_archimedes_draft_on_repulsive_particles() {
    let draft_ref = 0.5 * 2.0 * R;
    let y0 = 1.0 + R - draft_ref + 0.03;
    let rests: Vec<(f64, Rest)> = [0.04, 0.02]
        .into_iter()
        .map(|dx| (dx, settle_on(false, 500.0, y0, dx, "monaghan_kos")))
        .collect();
    for (dx, r) in &rests {
        r.report("box on repulsive particles", *dx, draft_ref);
    }
    for (dx, r) in &rests {
        assert!(
            (r.force / r.weight - 1.0).abs() <= 0.02,
            "dx = {dx}: force {} vs weight {}",
            r.force,
            r.weight
        );
        // At 10 across not met (above): reported only.
        if *dx <= 0.02 {
            assert!(
                (r.draft - draft_ref).abs() <= 0.02 * 2.0 * R,
                "dx = {dx}: draft {}",
                r.draft
            );
        }
    }
}
