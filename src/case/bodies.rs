//! Rigid bodies and joints in the case file (`[bodies.<name>]`, `[joints.<name>]`), their
//! parry shapes and their outlines in the body frame.

use crate::boundary::sampling::{Sample, Side, box_corners, sample_polyline};
use crate::math::{Vec2, to_parry};
use parry2d_f64::shape::SharedShape;
use serde::{Deserialize, Serialize};

/// A rigid body.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// The shape, e.g. `{ type = "box", half_extents = [0.2, 0.2] }`.
    pub shape: BodyShape,
    /// Centre of the shape's frame (m).
    pub position: [f64; 2],
    /// Rotation (rad, counter-clockwise).
    #[serde(default)]
    pub angle: f64,
    /// Initial velocity (m/s).
    #[serde(default)]
    pub velocity: [f64; 2],
    /// Initial angular velocity (rad/s).
    #[serde(default)]
    pub angular_velocity: f64,
    /// Density (kg/m³); the mass per metre of depth is density × area.
    #[serde(default)]
    pub density: Option<f64>,
    /// Or the mass per metre of depth (kg/m).
    #[serde(default)]
    pub mass: Option<f64>,
    /// `dynamic` (moved by fluid, gravity and contacts), `kinematic` (prescribed motion) or
    /// `fixed`.
    #[serde(default)]
    pub kind: BodyKind,
    /// The prescribed motion of a kinematic body.
    #[serde(default)]
    pub motion: Option<MotionSpec>,
    /// Coulomb friction coefficient for contacts.
    #[serde(default = "default_friction")]
    pub friction: f64,
    /// Restitution for contacts.
    #[serde(default)]
    pub restitution: f64,
    /// Locked degrees of freedom: any of `"x"`, `"y"`, `"rotation"`.
    #[serde(default)]
    pub locked: Vec<Dof>,
}

fn default_friction() -> f64 {
    0.5
}

/// Body shapes (parry).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum BodyShape {
    /// A rectangle.
    Box {
        /// Half width and half height (m).
        half_extents: [f64; 2],
    },
    /// A disc.
    Ball {
        /// Radius (m).
        radius: f64,
    },
    /// A vertical capsule (rotate with `angle`).
    Capsule {
        /// Half the length of the straight part (m).
        half_height: f64,
        /// Radius (m).
        radius: f64,
    },
    /// A convex polygon, vertices in the body frame.
    ConvexPolygon {
        /// Vertices (m), at least three, convex.
        points: Vec<[f64; 2]>,
    },
    /// Any simple closed polygon (decomposed into convex parts for the rigid solver).
    Polygon {
        /// Vertices (m), at least three.
        points: Vec<[f64; 2]>,
    },
}

/// How a body moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyKind {
    /// Moved by the fluid, gravity and contacts.
    #[default]
    Dynamic,
    /// Follows `motion`.
    Kinematic,
    /// Never moves.
    Fixed,
}

/// A degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dof {
    /// Translation in x.
    X,
    /// Translation in y.
    Y,
    /// Rotation.
    Rotation,
}

/// Prescribed motion of a kinematic body.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MotionSpec {
    /// Constant velocity from the initial pose.
    Constant {
        /// m/s.
        #[serde(default)]
        velocity: [f64; 2],
        /// rad/s.
        #[serde(default)]
        angular_velocity: f64,
    },
    /// `x = x0 + A sin(2π t / T)`, `θ = θ0 + A_θ sin(2π t / T)`.
    Oscillation {
        /// Amplitude of the translation (m).
        #[serde(default)]
        amplitude: [f64; 2],
        /// Amplitude of the rotation (rad).
        #[serde(default)]
        angle_amplitude: f64,
        /// Period T (s).
        period: f64,
    },
}

impl MotionSpec {
    /// Offset of position and angle from the initial pose at time `t`, and their rates.
    pub fn offset(&self, t: f64) -> (Vec2, f64, Vec2, f64) {
        match *self {
            MotionSpec::Constant {
                velocity,
                angular_velocity,
            } => {
                let v = Vec2::new(velocity[0], velocity[1]);
                (v * t, angular_velocity * t, v, angular_velocity)
            }
            MotionSpec::Oscillation {
                amplitude,
                angle_amplitude,
                period,
            } => {
                let w = 2.0 * std::f64::consts::PI / period;
                let a = Vec2::new(amplitude[0], amplitude[1]);
                let (s, c) = (w * t).sin_cos();
                (
                    a * s,
                    angle_amplitude * s,
                    a * (w * c),
                    angle_amplitude * w * c,
                )
            }
        }
    }
}

/// A joint between a body and the world or another body.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum JointSpec {
    /// A hinge at `anchor` (world coordinates at the start).
    Revolute {
        /// The first body.
        body1: String,
        /// The second body; absent: the world.
        #[serde(default)]
        body2: Option<String>,
        /// The hinge point (m).
        anchor: [f64; 2],
        /// Angle limits of body1 relative to body2 (rad).
        #[serde(default)]
        limits: Option<[f64; 2]>,
    },
    /// A slider along `axis` through `anchor`.
    Prismatic {
        /// The first body.
        body1: String,
        /// The second body; absent: the world.
        #[serde(default)]
        body2: Option<String>,
        /// A point on the axis (m).
        anchor: [f64; 2],
        /// The sliding direction.
        axis: [f64; 2],
        /// Travel limits along the axis (m).
        #[serde(default)]
        limits: Option<[f64; 2]>,
    },
}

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
            let normal = Vec2::new(a.cos(), a.sin());
            Sample {
                pos: c + r * normal,
                normal,
            }
        })
        .collect()
}
