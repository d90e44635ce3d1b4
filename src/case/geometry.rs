//! The geometry of the walls and bodies (parry shapes, poses, outlines), and the tests of a
//! fluid lattice point against it.

use super::{BoxSide, Case, WallSpec};
use crate::boundary::sampling::{Side, box_corners};
use crate::math::{Vec2, to_parry};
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

impl WallGeometry {
    /// The shape a body meets (rapier's collider, the overlap check): a tank is hollow,
    /// its closed outline, where `shape` is the solid cuboid whose surface its particles
    /// sample and the fluid is projected on.
    pub fn collider(&self) -> (SharedShape, Pose) {
        if self.solid || !self.closed || self.shape.as_cuboid().is_none() {
            return (self.shape.clone(), self.pose);
        }
        let mut verts: Vec<_> = self.outline.iter().map(|&p| to_parry(p)).collect();
        verts.push(verts[0]);
        (
            SharedShape::new(Polyline::new(verts, None)),
            Pose::identity(),
        )
    }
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

/// Whether a fluid lattice point must go for a body. A particle stands for the square of
/// side dx around it: with dummy-particle walls it goes when its centre is inside the body
/// or within the surface backstop's reach (dx/4), which keeps fluid plus body volume nearly
/// right on average; repulsive walls need it clear of their singular force, at least dx/2
/// from the surface (`margin`).
pub(super) fn inside_body(b: &BodyGeometry, p: Vec2, margin: f64) -> bool {
    let q = to_parry(p);
    b.shape.contains_point(&b.pose, q)
        || (margin > 0.0 && b.shape.distance_to_point(&b.pose, q, false) < 0.999 * margin)
}

/// A lattice point inside a solid wall, or closer to a wall's line than half the boundary
/// spacing less than the lattice offset (a block that touches a wall sits `dx/2` away).
pub(super) fn too_close(w: &WallGeometry, p: Vec2, spacing: f64) -> bool {
    let q = to_parry(p);
    if w.solid && w.shape.contains_point(&w.pose, q) {
        return true;
    }
    // parry signs the distance: negative inside the shape (a tank of fluid_side = inside).
    w.shape.distance_to_point(&w.pose, q, false).abs() < 0.999 * spacing
}

pub(super) fn v(a: [f64; 2]) -> Vec2 {
    Vec2::new(a[0], a[1])
}
