//! Building the initial state of a case: fluid lattice, wall geometry (parry shapes) and
//! their boundary particles.

use super::validate::invalid;
use super::{BoxSide, Case, FieldSpec, InitialDensity, WallConditions, WallSpec};
use crate::boundary::BoundaryModel;
use crate::boundary::dummy::sample_wall_layers;
use crate::boundary::sampling::{Sample, Side, box_corners, sample_polyline};
use crate::equations::eos::Eos;
use crate::error::CaseError;
use crate::math::{Vec2, from_parry, to_parry};
use crate::particles::{Boundary, Fluid, Owner, OwnerKind};
use parry2d_f64::math::Pose;
use parry2d_f64::shape::{Cuboid, Polyline, SharedShape};

/// One wall: its parry shape (for queries and, later, rapier colliders) and its outline.
#[derive(Clone)]
pub struct WallGeometry {
    /// The wall's name in the case.
    pub name: String,
    /// The parry shape in its local frame.
    pub shape: SharedShape,
    /// Where the shape sits.
    pub pose: Pose,
    /// Whether the shape is a solid the fluid must stay out of (a box obstacle).
    pub solid: bool,
    /// The outline (world frame).
    pub outline: Vec<Vec2>,
    /// Whether the outline is closed.
    pub closed: bool,
    /// The fluid side of the outline.
    pub side: Side,
    /// Removed when the settling phase ends.
    pub settling_only: bool,
}

impl std::fmt::Debug for WallGeometry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WallGeometry")
            .field("name", &self.name)
            .field("outline", &self.outline)
            .finish()
    }
}

/// A rigid body's shape and initial pose.
#[derive(Clone)]
pub struct BodyGeometry {
    /// The body's name in the case.
    pub name: String,
    /// The parry shape in the body frame.
    pub shape: SharedShape,
    /// The initial pose.
    pub pose: Pose,
}

impl std::fmt::Debug for BodyGeometry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BodyGeometry")
            .field("name", &self.name)
            .finish()
    }
}

/// Builds the shape and pose of each body (shapes were checked by validation).
pub fn body_geometry(case: &Case) -> Vec<BodyGeometry> {
    case.bodies
        .iter()
        .map(|(name, b)| BodyGeometry {
            name: name.clone(),
            shape: b.shape.parry().expect("validated shape"),
            pose: Pose::new(to_parry(v(b.position)), b.angle),
        })
        .collect()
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

/// Whether a fluid lattice point must go for a body. A particle stands for the square of
/// side dx around it: with dummy-particle walls it goes when its centre is inside the body
/// or within the surface backstop's reach (dx/4), which keeps fluid plus body volume nearly
/// right on average; repulsive walls need it clear of their singular force, at least dx/2
/// from the surface (`margin`).
fn inside_body(b: &BodyGeometry, p: Vec2, margin: f64) -> bool {
    let q = to_parry(p);
    b.shape.contains_point(&b.pose, q)
        || (margin > 0.0 && b.shape.distance_to_point(&b.pose, q, false) < 0.999 * margin)
}

/// Everything a simulation starts from.
#[derive(Debug)]
pub struct InitialState {
    /// Fluid particles.
    pub fluid: Fluid,
    /// Boundary particles of every wall.
    pub boundary: Boundary,
    /// The walls' geometry.
    pub walls: Vec<WallGeometry>,
    /// The bodies' geometry at the start.
    pub bodies: Vec<BodyGeometry>,
    /// Fluid particles removed because they started inside or too close to a wall.
    pub removed: usize,
    /// Lower-left corner of the domain (m).
    pub domain_min: Vec2,
    /// Upper-right corner of the domain (m).
    pub domain_max: Vec2,
    /// x of the leftmost wall (m), for the column-height diagnostic.
    pub left_wall_x: f64,
}

fn v(a: [f64; 2]) -> Vec2 {
    Vec2::new(a[0], a[1])
}

/// Builds the geometry of each wall.
pub fn wall_geometry(case: &Case) -> Vec<WallGeometry> {
    case.walls
        .iter()
        .map(|(name, w)| (w.settling_only(), name, w))
        .map(|(settling_only, name, w)| match w {
            WallSpec::Polyline {
                points,
                closed,
                fluid_side,
                ..
            } => {
                let pts: Vec<Vec2> = points.iter().map(|&p| v(p)).collect();
                let mut verts: Vec<_> = pts.iter().map(|&p| to_parry(p)).collect();
                if *closed {
                    verts.push(verts[0]);
                }
                WallGeometry {
                    name: name.clone(),
                    shape: SharedShape::new(Polyline::new(verts, None)),
                    pose: Pose::identity(),
                    solid: false,
                    outline: pts,
                    closed: *closed,
                    side: *fluid_side,
                    settling_only,
                }
            }
            WallSpec::Box {
                center,
                half_extents,
                angle,
                fluid_side,
                ..
            } => WallGeometry {
                name: name.clone(),
                shape: SharedShape::new(Cuboid::new(to_parry(v(*half_extents)))),
                pose: Pose::new(to_parry(v(*center)), *angle),
                solid: *fluid_side == BoxSide::Outside,
                outline: box_corners(v(*center), v(*half_extents), *angle),
                closed: true,
                // Corners run counter-clockwise: the interior is on the left.
                side: match fluid_side {
                    BoxSide::Outside => Side::Right,
                    BoxSide::Inside => Side::Left,
                },
                settling_only,
            },
            WallSpec::Segment {
                a, b, fluid_side, ..
            } => WallGeometry {
                name: name.clone(),
                shape: SharedShape::segment(to_parry(v(*a)), to_parry(v(*b))),
                pose: Pose::identity(),
                solid: false,
                outline: vec![v(*a), v(*b)],
                closed: false,
                side: *fluid_side,
                settling_only,
            },
        })
        .collect()
}

impl Case {
    /// Builds the initial fluid and boundary particles. `text`/`origin` locate errors.
    pub fn build(&self, text: &str, origin: &str, eos: &Eos) -> Result<InitialState, CaseError> {
        let dx = self.discretization.dx;
        let spacing = 0.5 * dx;
        let walls = wall_geometry(self);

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
        // another (a wall along the axis samples a little beyond both ends) are dropped. Where two walls meet (a
        // lid on a tank) both sample the same lattice points of the corner: the first wall
        // (in name order, permanent walls before settling-only gates, which must not take
        // a tank's floor with them when they go) keeps them, so no point carries mass twice. Massless surface
        // particles are duplicates only with the same normal too: a repulsive wall's corner
        // particle deliberately appears once per face.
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
            // A body that starts inside a wall would be pushed out violently by contact.
            for w in &walls {
                if parry2d_f64::query::intersection_test(&b.pose, &*b.shape, &w.pose, &*w.shape)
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
            // point of its surface is out of reach: at dx/2 the midpoint between two was,
            // and a particle squeezed into the contact wedge of a disc landing on the floor
            // slipped through there. (Walls keep dx/2: their dummy lattice is the tank's own,
            // with no curved face, and denser samples in a cavity's corners kicked a particle
            // pushed there hard enough to blow the Re = 100 cavity up.)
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

        // Bounding box of the walls (the fluid must start inside it).
        let (mut wmin, mut wmax) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
        for p in walls.iter().flat_map(|w| w.outline.iter()) {
            wmin = wmin.inf(p);
            wmax = wmax.sup(p);
        }

        let g = self.g();
        let rho0 = self.fluid.density;
        let mut fluid = Fluid::default();
        let mut removed = 0;
        let mut temp = Vec::new();
        for (bi, b) in self.fluid.blocks.iter().enumerate() {
            let (lo, hi) = (v(b.min), v(b.max));
            if !walls.is_empty()
                && (hi.x <= wmin.x || lo.x >= wmax.x || hi.y <= wmin.y || lo.y >= wmax.y)
            {
                return Err(invalid(
                    text,
                    origin,
                    &format!("fluid.blocks.{bi}"),
                    format!(
                        "the block [{}, {}] × [{}, {}] lies outside every wall (walls span [{}, {}] × [{}, {}])",
                        lo.x, hi.x, lo.y, hi.y, wmin.x, wmax.x, wmin.y, wmax.y
                    ),
                ));
            }
            let nx = ((hi.x - lo.x) / dx + 1e-9).floor() as usize;
            let ny = ((hi.y - lo.y) / dx + 1e-9).floor() as usize;
            let key = format!("fluid.blocks.{bi}");
            let compile = |f: &FieldSpec, k: &str| {
                f.compile(&["x", "y"])
                    .map_err(|m| invalid(text, origin, &format!("{key}.{k}"), m))
            };
            let velocity = [
                compile(&b.velocity[0], "velocity")?,
                compile(&b.velocity[1], "velocity")?,
            ];
            let pressure = match &self.fluid.initial_pressure {
                Some(p) => Some(
                    p.compile(&["x", "y"])
                        .map_err(|m| invalid(text, origin, "fluid.initial_pressure", m))?,
                ),
                None => None,
            };
            let temperature = match &self.energy {
                Some(e) => Some(compile(
                    b.temperature.as_ref().unwrap_or(&e.initial_temperature),
                    "temperature",
                )?),
                None => None,
            };
            for iy in 0..ny {
                for ix in 0..nx {
                    let p = lo + Vec2::new((ix as f64 + 0.5) * dx, (iy as f64 + 0.5) * dx);
                    if walls.iter().any(|w| too_close(w, p, spacing))
                        || bodies
                            .iter()
                            .any(|b| inside_body(b, p, if adami { 0.5 * spacing } else { spacing }))
                    {
                        removed += 1;
                        continue;
                    }
                    let rho = match (&pressure, self.fluid.initial) {
                        (Some(f), _) => eos.density(eos.pressure(rho0) + f.eval(p.x, p.y, 0.0)),
                        (None, InitialDensity::Hydrostatic) => {
                            eos.hydrostatic_density(rho0, g, hi.y - p.y)
                        }
                        (None, InitialDensity::Uniform) => rho0,
                    };
                    // An expression may be undefined somewhere (1/x at x = 0): say where.
                    let at = |key: &str, what: &str, v: f64| {
                        invalid(
                            text,
                            origin,
                            key,
                            format!("gives {what} {v} at ({}, {})", p.x, p.y),
                        )
                    };
                    if !(rho.is_finite() && rho > 0.0) {
                        let key = if pressure.is_some() {
                            "fluid.initial_pressure"
                        } else {
                            "fluid.initial"
                        };
                        return Err(at(key, "the density", rho));
                    }
                    let vel = Vec2::new(
                        velocity[0].eval(p.x, p.y, 0.0),
                        velocity[1].eval(p.x, p.y, 0.0),
                    );
                    if !(vel.x.is_finite() && vel.y.is_finite()) {
                        return Err(at(&format!("{key}.velocity"), "the velocity", vel.norm()));
                    }
                    // Mass from the initial density, so every particle starts with volume dx².
                    fluid.push(p, vel, rho, rho * dx * dx);
                    if let Some(t) = &temperature {
                        let tp = t.eval(p.x, p.y, 0.0);
                        if !tp.is_finite() {
                            return Err(at(&format!("{key}.temperature"), "the temperature", tp));
                        }
                        temp.push(tp);
                    }
                }
            }
        }
        if fluid.is_empty() {
            return Err(invalid(
                text,
                origin,
                "fluid.blocks",
                "every fluid particle starts inside or on a wall: the fluid is empty",
            ));
        }

        if self.energy.is_some() {
            fluid.set_temperature(temp);
        }
        let (mut dmin, mut dmax) = (wmin, wmax);
        for p in &fluid.pos {
            dmin = dmin.inf(p);
            dmax = dmax.sup(p);
        }
        let (mut domain_min, mut domain_max) = match &self.domain {
            Some(d) => (v(d.min), v(d.max)),
            None => {
                let pad = 0.25 * (dmax - dmin).max() + 4.0 * self.h();
                (dmin - Vec2::repeat(pad), dmax + Vec2::repeat(pad))
            }
        };
        for (a, period) in periodic.iter().enumerate() {
            if let Some((lo, hi)) = *period {
                (domain_min[a], domain_max[a]) = (lo, hi);
            }
        }
        for (name, p) in &self.probes {
            for (end, q) in [("from", p.from), ("to", p.to)] {
                if q[0] < domain_min.x
                    || q[0] > domain_max.x
                    || q[1] < domain_min.y
                    || q[1] > domain_max.y
                {
                    return Err(invalid(
                        text,
                        origin,
                        &format!("probes.{name}.{end}"),
                        format!(
                            "the point ({}, {}) lies outside the domain [{}, {}] × [{}, {}]",
                            q[0], q[1], domain_min.x, domain_max.x, domain_min.y, domain_max.y
                        ),
                    ));
                }
            }
        }
        let left_wall_x = if walls.is_empty() { dmin.x } else { wmin.x };
        Ok(InitialState {
            fluid,
            boundary,
            walls,
            bodies,
            removed,
            domain_min,
            domain_max,
            left_wall_x,
        })
    }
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

/// A lattice point inside a solid wall, or closer to a wall's line than half the boundary
/// spacing less than the lattice offset (a block that touches a wall sits `dx/2` away).
fn too_close(w: &WallGeometry, p: Vec2, spacing: f64) -> bool {
    let q = to_parry(p);
    if w.solid && w.shape.contains_point(&w.pose, q) {
        return true;
    }
    // parry signs the distance: negative inside the shape (a tank of fluid_side = inside).
    w.shape.distance_to_point(&w.pose, q, false).abs() < 0.999 * spacing
}
