//! The boundary particles of the initial state: the walls' (sampled, given their conditions,
//! wrapped into the periodic axes and rid of duplicates) and the bodies'.

use super::geometry::{BodyGeometry, WallGeometry, body_geometry, v};
use super::locate::invalid;
use super::{BodyKind, Case, WallConditions};
use crate::boundary::BoundaryModel;
use crate::boundary::dummy::sample_wall_layers;
use crate::boundary::sampling::{Sample, Side, sample_polyline};
use crate::error::CaseError;
use crate::math::{Vec2, from_parry, to_parry};
use crate::particles::{Boundary, Owner, OwnerKind};
use parry2d_f64::math::Pose;
use parry2d_f64::shape::SharedShape;

impl Case {
    /// The boundary particles of the walls (`walls`, the case's wall geometry) and of the
    /// bodies, and the bodies' geometry. `text`/`origin` locate errors.
    pub(super) fn build_boundary(
        &self,
        text: &str,
        origin: &str,
        walls: &[WallGeometry],
    ) -> Result<(Boundary, Vec<BodyGeometry>), CaseError> {
        let dx = self.discretization.dx;
        let spacing = 0.5 * dx;

        let mut boundary = Boundary::default();
        boundary.spacing = spacing;
        let adami = self.boundary.model == BoundaryModel::Adami;
        let rho0 = self.fluid.density;
        let dummy_mass = rho0 * dx * dx;
        let layers = self.dummy_layers();
        let thickness = layers as f64 * dx;
        // The massless surface particles of dummy-particle bodies (the backstop, reach dx/4).
        let backstop_spacing = 0.25 * dx;
        if adami {
            boundary.spacing = dx;
        }
        for (k, (w, spec)) in walls.iter().zip(self.walls.values()).enumerate() {
            let first = boundary.len();
            boundary.owners.push(Owner {
                name: w.name.clone(),
                kind: OwnerKind::Wall,
                settling_only: w.settling_only,
            });
            if adami {
                if w.side == Side::Both {
                    return Err(invalid(
                        text,
                        origin,
                        &format!("walls.{}.fluid_side", w.name),
                        "a dummy-particle (adami) wall needs a solid side: use fluid_side = \"left\" or \"right\", or a box",
                    ));
                }
                for (p, n) in sample_wall_layers(&w.outline, w.closed, w.side, dx, thickness) {
                    boundary.push(k as u32, p, n, p, n, rho0, dummy_mass);
                }
                // Massless particles on the surface itself carry only the backstop, so a
                // fluid particle cannot slip inside where the dummy lattice is coarse
                // (corners, curved faces).
                for s in sample_polyline(&w.outline, w.closed, w.side, spacing) {
                    boundary.push(k as u32, s.pos, s.normal, s.pos, s.normal, rho0, 0.0);
                }
            } else {
                for s in sample_polyline(&w.outline, w.closed, w.side, spacing) {
                    boundary.push(k as u32, s.pos, s.normal, s.pos, s.normal, rho0, 0.0);
                }
            }
            for k in first..boundary.len() {
                let q = to_parry(boundary.pos[k]);
                boundary.surface[k] = from_parry(w.shape.project_point(&w.pose, q, false).point);
            }
            apply_wall_conditions(&mut boundary, first, spec.conditions(), 0.0);
            if let Some(k) = (first..boundary.len()).find(|&k| !boundary.temp[k].is_finite()) {
                let s = boundary.surface[k];
                return Err(invalid(
                    text,
                    origin,
                    &format!("walls.{}.conditions.temperature", w.name),
                    format!(
                        "gives {} at the wall point ({}, {}) at t = 0",
                        boundary.temp[k], s.x, s.y
                    ),
                ));
            }
        }
        // On a periodic axis wall particles are wrapped into the period `[lo, hi)`, where
        // the neighbour search supplies their images across the seam; those that land on
        // another (a wall along the axis samples a little beyond both ends) are dropped.
        // Where two walls meet (a lid on a tank) both sample the same lattice points of the
        // corner: the first wall (in name order, permanent walls before settling-only gates,
        // which must not take a tank's floor with them when they go) keeps them, so no point
        // carries mass twice. Massless surface particles are duplicates only with the same
        // normal too: a repulsive wall's corner particle deliberately appears once per face.
        let periodic = self.periodic.axes();
        for (a, period) in periodic.iter().enumerate() {
            if let Some((lo, hi)) = *period {
                for k in 0..boundary.len() {
                    let wrap = |x: f64| lo + (x - lo).rem_euclid(hi - lo);
                    boundary.pos[k][a] = wrap(boundary.pos[k][a]);
                    boundary.local[k][a] = wrap(boundary.local[k][a]);
                    boundary.surface[k][a] = wrap(boundary.surface[k][a]);
                }
            }
        }
        // Lattice points compared to a millionth of dx (a wrapped point is computed
        // differently from the one it lands on).
        let q = |x: f64| (x / dx * 1e6).round() as i64;
        let mut seen = std::collections::HashSet::new();
        let mut order: Vec<u32> = (0..boundary.len() as u32).collect();
        order.sort_by_key(|&k| boundary.owners[boundary.owner[k as usize] as usize].settling_only);
        let mut keep: Vec<u32> = order
            .into_iter()
            .filter(|&k| {
                let k = k as usize;
                let p = boundary.pos[k];
                let n = if boundary.mass[k] > 0.0 {
                    Vec2::repeat(f64::NAN)
                } else {
                    boundary.normal[k]
                };
                let key = (q(p.x), q(p.y), n.x.to_bits(), n.y.to_bits());
                seen.insert(key)
            })
            .collect();
        keep.sort_unstable();
        if keep.len() < boundary.len() {
            boundary.permute(&keep);
        }
        let bodies = body_geometry(self);
        for b in &bodies {
            // A dynamic body that starts inside a wall would be pushed out violently by
            // contact. A kinematic or fixed one is not moved by contacts: it may reach into
            // a wall, as a wavemaker's paddle reaches into the floor to seal it.
            let dynamic = self.bodies[&b.name].kind == BodyKind::Dynamic;
            for w in walls.iter().filter(|_| dynamic) {
                let (shape, pose) = w.collider();
                if parry2d_f64::query::intersection_test(&b.pose, &*b.shape, &pose, &*shape)
                    .map(|i| i.intersecting)
                    .unwrap_or(false)
                {
                    return Err(invalid(
                        text,
                        origin,
                        &format!("bodies.{}.position", b.name),
                        format!("the body overlaps the wall `{}`", w.name),
                    ));
                }
            }
            let k = boundary.owners.len() as u32;
            boundary.owners.push(Owner {
                name: b.name.clone(),
                kind: OwnerKind::Body,
                settling_only: false,
            });
            let samples = if adami {
                self.bodies[&b.name]
                    .shape
                    .dummy_layers(dx, layers)
                    .unwrap_or_else(|| body_layers(&b.shape, dx, thickness))
            } else {
                self.bodies[&b.name].shape.samples(spacing)
            };
            let mass = if adami { dummy_mass } else { 0.0 };
            // With dummy particles, the massless surface samples carry only the backstop.
            // A body's are dx/4 apart, the backstop's reach, so their reaches overlap and no
            // point of its surface is out of reach: at dx/2 the midpoint between two is, and
            // a particle squeezed into the contact wedge of a disc landing on the floor slips
            // through there. (Walls keep dx/2: their dummy lattice is the tank's own, with no
            // curved face, and denser samples in a cavity's corners kick a particle pushed
            // there hard enough to blow the Re = 100 cavity up.)
            let surface = if adami {
                self.bodies[&b.name].shape.samples(backstop_spacing)
            } else {
                Vec::new()
            };
            let weighted = samples.into_iter().map(|s| (s, mass));
            for (s, m) in weighted.chain(surface.into_iter().map(|s| (s, 0.0))) {
                let pos = from_parry(b.pose.transform_point(to_parry(s.pos)));
                let normal = from_parry(b.pose.rotation.transform_vector(to_parry(s.normal)));
                boundary.push(k, pos, normal, s.pos, s.normal, rho0, m);
            }
        }
        Ok((boundary, bodies))
    }
}

/// Dummy particles of a body: the lattice `(i + ½) dx` of the body frame inside the shape,
/// within `thickness` of its surface, with the outward normal of the closest surface point.
fn body_layers(shape: &SharedShape, dx: f64, thickness: f64) -> Vec<Sample> {
    let aabb = shape.compute_local_aabb();
    let (lo, hi) = (from_parry(aabb.mins), from_parry(aabb.maxs));
    let (i0, i1) = (
        (lo.x / dx).floor() as i64 - 1,
        (hi.x / dx).ceil() as i64 + 1,
    );
    let (j0, j1) = (
        (lo.y / dx).floor() as i64 - 1,
        (hi.y / dx).ceil() as i64 + 1,
    );
    let id = Pose::identity();
    let mut out = Vec::new();
    for j in j0..=j1 {
        for i in i0..=i1 {
            let p = Vec2::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            let q = to_parry(p);
            if !shape.contains_point(&id, q) {
                continue;
            }
            let proj = shape.project_point(&id, q, false);
            let to_surface = from_parry(proj.point) - p;
            let dist = to_surface.norm();
            if dist <= thickness && dist > 0.0 {
                out.push(Sample {
                    pos: p,
                    normal: to_surface / dist,
                });
            }
        }
    }
    out
}

/// Sets the velocity, slip weight and temperature of the wall particles from `first` on
/// (one wall's) from its conditions, the temperature at time `t`.
pub fn apply_wall_conditions(b: &mut Boundary, first: usize, c: &WallConditions, t: f64) {
    let field = c
        .temperature
        .as_ref()
        .map(|f| f.compile(&["x", "y", "t"]).expect("validated field"));
    for k in first..b.len() {
        let n = b.normal[k];
        // Tangent with the fluid on its left: counter-clockwise around a tank's fluid.
        let tangent = Vec2::new(n.y, -n.x);
        b.vel[k] = v(c.velocity) + c.tangential_speed * tangent;
        b.no_slip[k] = if c.no_slip { 1.0 } else { 0.0 };
        if let Some(f) = &field {
            b.thermal[k] = 1.0;
            b.temp[k] = f.eval(b.surface[k].x, b.surface[k].y, t);
        }
    }
}
