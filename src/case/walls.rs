//! The walls of a case (`[walls.<name>]`): their shapes and conditions, and the wall model
//! (`[boundary]`).

use super::FieldSpec;
use super::motion::MotionSpec;
use crate::boundary::sampling::Side;
use serde::{Deserialize, Serialize};

/// A wall: a parry shape sampled into boundary particles, fixed or moved rigidly by its
/// `motion`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum WallSpec {
    /// A polyline through `points`; the fluid is on `fluid_side` of the direction of travel.
    Polyline {
        /// Vertices (m).
        points: Vec<[f64; 2]>,
        /// Whether the last point joins the first.
        #[serde(default)]
        closed: bool,
        /// `left`, `right` or `both`.
        #[serde(default)]
        fluid_side: Side,
        /// Present only while the fluid settles before t = 0 (a gate that is lifted).
        #[serde(default)]
        settling_only: bool,
        /// Slip, wall velocity and temperature.
        #[serde(default)]
        conditions: WallConditions,
        /// A prescribed rigid motion (a moving tank); fixed without it.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
    },
    /// A rectangle, solid with the fluid `outside` (an obstacle) or hollow with it `inside`
    /// (a closed tank).
    Box {
        /// Centre (m).
        center: [f64; 2],
        /// Half width and half height (m).
        half_extents: [f64; 2],
        /// Rotation (radians, counter-clockwise).
        #[serde(default)]
        angle: f64,
        /// `outside` or `inside`.
        #[serde(default)]
        fluid_side: BoxSide,
        /// Present only while the fluid settles before t = 0.
        #[serde(default)]
        settling_only: bool,
        /// Slip, wall velocity and temperature.
        #[serde(default)]
        conditions: WallConditions,
        /// A prescribed rigid motion (a moving tank); fixed without it.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
    },
    /// A straight segment from `a` to `b`.
    Segment {
        /// Start (m).
        a: [f64; 2],
        /// End (m).
        b: [f64; 2],
        /// `left`, `right` or `both` (default: a thin plate, both).
        #[serde(default = "default_segment_side")]
        fluid_side: Side,
        /// Present only while the fluid settles before t = 0 (a gate that is lifted).
        #[serde(default)]
        settling_only: bool,
        /// Slip, wall velocity and temperature.
        #[serde(default)]
        conditions: WallConditions,
        /// A prescribed rigid motion (a moving tank); fixed without it.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motion: Option<MotionSpec>,
    },
}

/// What a wall does to the fluid beyond keeping it out: friction, motion of its surface
/// and temperature. The default is a free-slip, fixed, adiabatic wall.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallConditions {
    /// No-slip: the wall's velocity enters the viscous stress of the fluid near it
    /// (dummy-particle walls, `boundary.model = "adami"`). Otherwise free-slip.
    #[serde(default)]
    pub no_slip: bool,
    /// Velocity of the wall surface (m/s), tangential to every segment of the wall (a lid);
    /// the wall itself stays in place.
    #[serde(default)]
    pub velocity: [f64; 2],
    /// Speed of the wall surface along the wall (m/s): positive turns the fluid of a tank
    /// counter-clockwise (the vortex spin-down's four walls). Adds to `velocity`.
    #[serde(default)]
    pub tangential_speed: f64,
    /// Prescribed wall temperature: a number or an expression of `x`, `y`, `t`; absent
    /// means adiabatic. Needs `[energy]`.
    #[serde(default)]
    pub temperature: Option<FieldSpec>,
}

fn default_segment_side() -> Side {
    Side::Both
}

/// Which side of a box the fluid is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoxSide {
    /// A solid obstacle.
    #[default]
    Outside,
    /// A hollow, closed tank.
    Inside,
}

impl WallSpec {
    /// The wall's slip, velocity and temperature conditions.
    pub fn conditions(&self) -> &WallConditions {
        match self {
            WallSpec::Polyline { conditions, .. }
            | WallSpec::Box { conditions, .. }
            | WallSpec::Segment { conditions, .. } => conditions,
        }
    }

    /// The wall's prescribed motion, if it moves.
    pub fn motion(&self) -> Option<&MotionSpec> {
        match self {
            WallSpec::Polyline { motion, .. }
            | WallSpec::Box { motion, .. }
            | WallSpec::Segment { motion, .. } => motion.as_ref(),
        }
    }

    /// The motion, to fill in a loaded signal.
    pub(super) fn motion_mut(&mut self) -> Option<&mut MotionSpec> {
        match self {
            WallSpec::Polyline { motion, .. }
            | WallSpec::Box { motion, .. }
            | WallSpec::Segment { motion, .. } => motion.as_mut(),
        }
    }

    /// Whether the wall is removed when the settling phase ends.
    pub fn settling_only(&self) -> bool {
        match self {
            WallSpec::Polyline { settling_only, .. }
            | WallSpec::Box { settling_only, .. }
            | WallSpec::Segment { settling_only, .. } => *settling_only,
        }
    }
}

/// The wall model.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundarySpec {
    /// `monaghan_kos` (the paper's repulsive particles) or `adami` (dummy particles).
    #[serde(default)]
    pub model: crate::boundary::BoundaryModel,
    /// Dummy-particle layers (Adami); default: enough to cover the kernel support.
    #[serde(default)]
    pub layers: Option<u32>,
    /// Repulsive strength `β = beta_factor · c²` (Monaghan & Kos 1999: 0.02): the
    /// Monaghan–Kos force's, or the backstop's of the missing support's pressure.
    #[serde(default = "default_beta_factor")]
    pub beta_factor: f64,
    /// The repulsive particles' force: `pressure` (the missing kernel support's, the
    /// default) or `monaghan_kos` (the paper's).
    /// (`None`: not given, the default.)
    #[serde(default)]
    pub repulsive_force: Option<crate::boundary::RepulsiveForce>,
}

impl Default for BoundarySpec {
    fn default() -> Self {
        Self {
            model: Default::default(),
            layers: None,
            beta_factor: default_beta_factor(),
            repulsive_force: None,
        }
    }
}

fn default_beta_factor() -> f64 {
    0.02
}
