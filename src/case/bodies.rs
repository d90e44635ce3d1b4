//! Rigid bodies and joints in the case file (`[bodies.<name>]`, `[joints.<name>]`): their
//! schema. A kinematic body's prescribed motion is in `motion.rs`, their shapes' geometry
//! in `shapes.rs`.

use super::motion::MotionSpec;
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

impl BodySpec {
    /// The motion the body moves by: a kinematic body's; on a dynamic or fixed body a
    /// `motion` is not followed (the fluid, gravity and contacts move the one, nothing the
    /// other).
    pub fn prescribed_motion(&self) -> Option<&MotionSpec> {
        self.motion
            .as_ref()
            .filter(|_| self.kind == BodyKind::Kinematic)
    }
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
