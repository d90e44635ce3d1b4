//! The shapes of the bodies in the body frame: their parry shapes, areas, boundary samples,
//! dummy-particle layers and outlines.

use super::BodyShape;
use crate::boundary::sampling::{Sample, Side, box_corners, sample_polyline};
use crate::math::{Vec2, to_parry};
use parry2d_f64::shape::SharedShape;

impl BodyShape {
    /// The parry shape, or a message saying why it cannot be built.
    pub fn parry(&self) -> Result<SharedShape, String> {
        let pts = |p: &[[f64; 2]]| -> Vec<_> {
            p.iter().map(|q| to_parry(Vec2::new(q[0], q[1]))).collect()
        };
        match self {
            BodyShape::Box { half_extents: h } => Ok(SharedShape::cuboid(h[0], h[1])),
            BodyShape::Ball { radius } => Ok(SharedShape::ball(*radius)),
            BodyShape::Capsule {
                half_height,
                radius,
            } => Ok(SharedShape::capsule_y(*half_height, *radius)),
            BodyShape::ConvexPolygon { points } => {
                if points.len() < 3 {
                    return Err("a convex polygon needs at least three points".into());
                }
                let ordered = ccw(points);
                let n = ordered.len();
                // Convex and counter-clockwise: every turn is to the left.
                let convex = (0..n).all(|i| {
                    let (a, b, c) = (ordered[i], ordered[(i + 1) % n], ordered[(i + 2) % n]);
                    (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > 0.0
                });
                let not_convex = "the points do not form a convex polygon (use type = \"polygon\" for a non-convex one)";
                if !convex {
                    return Err(not_convex.into());
                }
                SharedShape::convex_polyline(pts(&ordered)).ok_or_else(|| not_convex.into())
            }
            BodyShape::Polygon { points } => {
                if points.len() < 3 {
                    return Err("a polygon needs at least three points".into());
                }
                let p = pts(&ccw(points));
                let n = p.len() as u32;
                let idx: Vec<[u32; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
                Ok(SharedShape::convex_decomposition(&p, &idx))
            }
        }
    }

    /// Area (m²).
    pub fn area(&self) -> f64 {
        match self {
            BodyShape::Box { half_extents: h } => 4.0 * h[0] * h[1],
            BodyShape::Ball { radius } => std::f64::consts::PI * radius * radius,
            BodyShape::Capsule {
                half_height,
                radius,
            } => 4.0 * half_height * radius + std::f64::consts::PI * radius * radius,
            BodyShape::ConvexPolygon { points } | BodyShape::Polygon { points } => {
                signed_area(points).abs()
            }
        }
    }

    /// Boundary samples in the body frame at spacing `spacing`, normals pointing out.
    pub fn samples(&self, spacing: f64) -> Vec<Sample> {
        match self {
            BodyShape::Box { half_extents: h } => sample_polyline(
                &box_corners(Vec2::zeros(), Vec2::new(h[0], h[1]), 0.0),
                true,
                Side::Right,
                spacing,
            ),
            BodyShape::Ball { radius } => arc(
                Vec2::zeros(),
                *radius,
                0.0,
                2.0 * std::f64::consts::PI,
                spacing,
                false,
            ),
            BodyShape::Capsule {
                half_height,
                radius,
            } => {
                let pi = std::f64::consts::PI;
                let mut s = arc(
                    Vec2::new(0.0, *half_height),
                    *radius,
                    0.0,
                    pi,
                    spacing,
                    true,
                );
                s.extend(sample_polyline(
                    &[
                        Vec2::new(-radius, *half_height),
                        Vec2::new(-radius, -half_height),
                    ],
                    false,
                    Side::Right,
                    spacing,
                ));
                s.extend(arc(
                    Vec2::new(0.0, -half_height),
                    *radius,
                    pi,
                    2.0 * pi,
                    spacing,
                    true,
                ));
                s.extend(sample_polyline(
                    &[
                        Vec2::new(*radius, -half_height),
                        Vec2::new(*radius, *half_height),
                    ],
                    false,
                    Side::Right,
                    spacing,
                ));
                s
            }
            BodyShape::ConvexPolygon { points } | BodyShape::Polygon { points } => {
                let p: Vec<Vec2> = ccw(points).iter().map(|q| Vec2::new(q[0], q[1])).collect();
                sample_polyline(&p, true, Side::Right, spacing)
            }
        }
    }

    /// Dummy-particle layers that follow a curved surface (discs and capsules): layer `k` on
    /// the outline shrunk by `(k + ½) dx`, sampled every `dx`, so the outermost layer lies
    /// dx/2 under the surface everywhere. `None` for straight-sided shapes, whose body-frame
    /// lattice already does.
    pub fn dummy_layers(&self, dx: f64, layers: u32) -> Option<Vec<Sample>> {
        let shrunk = |k: u32| ((k as f64) + 0.5) * dx;
        let inward = |s: Vec<Sample>| {
            s.into_iter().map(|s| Sample {
                pos: s.pos,
                normal: s.normal,
            })
        };
        match self {
            BodyShape::Ball { radius } => {
                let mut out = Vec::new();
                for k in 0..layers {
                    let r = radius - shrunk(k);
                    if r <= 0.25 * dx {
                        out.push(Sample {
                            pos: Vec2::zeros(),
                            normal: Vec2::new(0.0, 1.0),
                        });
                        break;
                    }
                    out.extend(inward(arc(
                        Vec2::zeros(),
                        r,
                        0.0,
                        2.0 * std::f64::consts::PI,
                        dx,
                        false,
                    )));
                }
                Some(out)
            }
            BodyShape::Capsule {
                half_height,
                radius,
            } => {
                let mut out = Vec::new();
                for k in 0..layers {
                    let r = radius - shrunk(k);
                    if r <= 0.25 * dx {
                        break;
                    }
                    out.extend(inward(
                        (BodyShape::Capsule {
                            half_height: *half_height,
                            radius: r,
                        })
                        .samples(dx),
                    ));
                }
                Some(out)
            }
            _ => None,
        }
    }

    /// The outline (body frame) for drawing.
    pub fn outline(&self, spacing: f64) -> Vec<Vec2> {
        match self {
            BodyShape::Box { half_extents: h } => {
                box_corners(Vec2::zeros(), Vec2::new(h[0], h[1]), 0.0)
            }
            BodyShape::ConvexPolygon { points } | BodyShape::Polygon { points } => {
                ccw(points).iter().map(|q| Vec2::new(q[0], q[1])).collect()
            }
            _ => self.samples(spacing).iter().map(|s| s.pos).collect(),
        }
    }

    /// The size that must be positive, for validation.
    pub(super) fn check(&self) -> Result<(), String> {
        let bad = |v: f64| !(v.is_finite() && v > 0.0);
        match self {
            BodyShape::Box { half_extents: h } if bad(h[0]) || bad(h[1]) => {
                Err("half_extents must be positive".into())
            }
            BodyShape::Ball { radius } if bad(*radius) => Err("radius must be positive".into()),
            BodyShape::Capsule {
                half_height,
                radius,
            } if bad(*radius) || half_height.is_nan() || *half_height < 0.0 => {
                Err("radius must be positive and half_height zero or positive".into())
            }
            _ => self.parry().map(|_| ()),
        }
    }
}

fn signed_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        * 0.5
}

/// The points in counter-clockwise order.
fn ccw(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut v = p.to_vec();
    if signed_area(p) < 0.0 {
        v.reverse();
    }
    v
}

/// Samples on the arc of radius `r` about `c` from angle `a0` to `a1`, normals radial.
fn arc(c: Vec2, r: f64, a0: f64, a1: f64, spacing: f64, include_end: bool) -> Vec<Sample> {
    let n = ((a1 - a0) * r / spacing).round().max(3.0) as usize;
    let count = if include_end { n + 1 } else { n };
    (0..count)
        .map(|k| {
            let a = a0 + (a1 - a0) * k as f64 / n as f64;
            let (sin, cos) = libm::sincos(a);
            let normal = Vec2::new(cos, sin);
            Sample {
                pos: c + r * normal,
                normal,
            }
        })
        .collect()
}
