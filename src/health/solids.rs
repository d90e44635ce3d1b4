//! The bodies' solids, and how deep a point stands inside one.
//!
//! The shapes are read once from their parry forms into plain data (a ball's radius, a
//! box's half extents, a capsule's axis, a convex polygon's vertices and normals), so the
//! per-particle test has no dynamic dispatch; only a non-convex polygon (a parry compound)
//! asks parry, for the few particles within its reach.

use crate::case::BodyGeometry;
use crate::math::{Vec2, from_parry, to_parry};
use parry2d_f64::shape::SharedShape;

/// A body's shape in its own frame.
#[derive(Clone)]
enum Core {
    Ball(f64),
    Cuboid(Vec2),
    /// Axis from `(0, -half)` to `(0, half)`, radius.
    Capsule(f64, f64),
    /// Counter-clockwise vertices and outward unit normals of the edges from each.
    Convex(Vec<Vec2>, Vec<Vec2>),
    Other(SharedShape),
}

impl Core {
    fn of(shape: &SharedShape) -> Self {
        if let Some(b) = shape.as_ball() {
            Core::Ball(b.radius)
        } else if let Some(c) = shape.as_cuboid() {
            Core::Cuboid(from_parry(c.half_extents))
        } else if let Some(c) = shape.as_capsule()
            && c.segment.a.x == 0.0
            && c.segment.b.x == 0.0
            && c.segment.a.y == -c.segment.b.y
        {
            Core::Capsule(c.segment.b.y.abs(), c.radius)
        } else if let Some(p) = shape.as_convex_polygon() {
            Core::Convex(
                p.points().iter().map(|&q| from_parry(q)).collect(),
                p.normals().iter().map(|&q| from_parry(q)).collect(),
            )
        } else {
            Core::Other(shape.clone())
        }
    }

    /// Depth of the body-frame point `q` inside the shape (m); 0 outside.
    #[inline]
    fn depth(&self, q: Vec2) -> f64 {
        match self {
            Core::Ball(r) => (r - q.norm()).max(0.0),
            Core::Cuboid(h) => (h.x - q.x.abs()).min(h.y - q.y.abs()).max(0.0),
            Core::Capsule(half, r) => {
                let y = q.y.clamp(-half, *half);
                (r - Vec2::new(q.x, q.y - y).norm()).max(0.0)
            }
            Core::Convex(pts, normals) => pts
                .iter()
                .zip(normals)
                .map(|(p, n)| (p - q).dot(n))
                .fold(f64::INFINITY, f64::min)
                .max(0.0),
            Core::Other(shape) => {
                let pr = shape.project_local_point(to_parry(q), false);
                if pr.is_inside {
                    (q - from_parry(pr.point)).norm()
                } else {
                    0.0
                }
            }
        }
    }
}

/// The bodies' solids and their current poses, struct-of-arrays.
#[derive(Clone, Default)]
pub struct BodySolids {
    cores: Vec<Core>,
    /// Squared radius of the circle about the body origin that holds the shape.
    reach2: Vec<f64>,
    /// Body origin (m), and the cosine and sine of the body's angle.
    origin: Vec<Vec2>,
    cos_sin: Vec<(f64, f64)>,
}

impl std::fmt::Debug for BodySolids {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BodySolids")
            .field("bodies", &self.cores.len())
            .finish()
    }
}

impl BodySolids {
    /// The solids of `bodies`, at their initial poses.
    pub fn of(bodies: &[BodyGeometry]) -> Self {
        let mut s = BodySolids::default();
        for b in bodies {
            let aabb = b.shape.compute_local_aabb();
            let (lo, hi) = (from_parry(aabb.mins), from_parry(aabb.maxs));
            let r = lo.abs().sup(&hi.abs()).norm();
            s.cores.push(Core::of(&b.shape));
            s.reach2.push(r * r);
            s.origin.push(from_parry(b.pose.translation));
            let a = b.pose.rotation.angle();
            let (sin, cos) = libm::sincos(a);
            s.cos_sin.push((cos, sin));
        }
        s
    }

    /// Whether there are no bodies.
    pub fn is_empty(&self) -> bool {
        self.cores.is_empty()
    }

    /// Moves body `k` to `origin`, turned by `angle`.
    pub fn place(&mut self, k: usize, origin: Vec2, angle: f64) {
        self.origin[k] = origin;
        let (sin, cos) = libm::sincos(angle);
        self.cos_sin[k] = (cos, sin);
    }

    /// How deep `p` stands inside any body (m); 0 outside all.
    #[inline]
    pub fn depth(&self, p: Vec2) -> f64 {
        let mut deepest = 0.0f64;
        for k in 0..self.cores.len() {
            let d = p - self.origin[k];
            if d.norm_squared() >= self.reach2[k] {
                continue;
            }
            let (c, s) = self.cos_sin[k];
            let q = Vec2::new(c * d.x + s * d.y, -s * d.x + c * d.y);
            deepest = deepest.max(self.cores[k].depth(q));
        }
        deepest
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d_f64::math::Pose;

    fn body(shape: SharedShape, at: Vec2, angle: f64) -> BodyGeometry {
        BodyGeometry {
            name: "b".into(),
            shape,
            pose: Pose::new(to_parry(at), angle),
        }
    }

    #[test]
    fn depths_inside_balls_turned_boxes_capsules_and_polygons() {
        let quarter = std::f64::consts::FRAC_PI_2;
        let tri = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]].map(|p| to_parry(Vec2::new(p[0], p[1])));
        let s = BodySolids::of(&[
            body(SharedShape::ball(0.5), Vec2::new(0.0, 0.0), 0.0),
            // 0.2 wide and 1 tall once turned a quarter turn.
            body(SharedShape::cuboid(0.5, 0.1), Vec2::new(5.0, 0.0), quarter),
            body(SharedShape::capsule_y(0.5, 0.2), Vec2::new(10.0, 0.0), 0.0),
            body(
                SharedShape::convex_polyline(tri.to_vec()).unwrap(),
                Vec2::new(20.0, 0.0),
                0.0,
            ),
        ]);
        let d = |x: f64, y: f64| s.depth(Vec2::new(x, y));
        assert!((d(0.1, 0.0) - 0.4).abs() < 1e-12);
        assert_eq!(d(0.6, 0.0), 0.0);
        assert!((d(5.05, 0.3) - 0.05).abs() < 1e-12);
        assert_eq!(d(5.3, 0.0), 0.0, "outside the turned box");
        assert!((d(10.05, 0.3) - 0.15).abs() < 1e-12);
        assert!((d(10.0, 0.6) - 0.1).abs() < 1e-12, "in the cap");
        assert!((d(20.1, 0.1) - 0.1).abs() < 1e-12);
        assert_eq!(d(20.6, 0.6), 0.0);
    }

    #[test]
    fn a_body_moves_with_its_pose() {
        let mut s = BodySolids::of(&[body(SharedShape::ball(0.5), Vec2::zeros(), 0.0)]);
        s.place(0, Vec2::new(3.0, 0.0), 1.0);
        assert_eq!(s.depth(Vec2::new(0.1, 0.0)), 0.0);
        assert!((s.depth(Vec2::new(3.1, 0.0)) - 0.4).abs() < 1e-12);
    }
}
