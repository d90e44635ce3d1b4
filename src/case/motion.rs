//! A prescribed motion in the case file (`motion = { type = ... }`), of a kinematic body
//! or of a wall (a moving tank): a constant velocity, a uniform acceleration, an
//! oscillation, a measured signal, or (bodies only) a wavemaker driven by the wave it is
//! to make.

use serde::{Deserialize, Serialize};

/// Prescribed motion of a kinematic body or a wall.
///
/// A rotation turns about `pivot`: by default a body's own origin (its `position`), or the
/// centre of a wall's bounding box.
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
        /// The point the rotation turns about (m).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        pivot: Option<[f64; 2]>,
    },
    /// From rest, a translation at constant acceleration `a` (a tank braking or
    /// accelerating), reached through a raised cosine over `ramp` seconds.
    UniformAcceleration {
        /// m/s².
        acceleration: [f64; 2],
        /// Seconds over which the acceleration grows from zero (0: at once).
        #[serde(default)]
        ramp: f64,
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
        /// The point the rotation turns about (m).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        pivot: Option<[f64; 2]>,
        /// Periods after which it stops and holds its pose (a short excitation, then the
        /// free decay); without it, for ever. A whole number and a quarter (1.25, 2.75)
        /// stops it at an extreme, where its velocity is zero.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        cycles: Option<f64>,
    },
    /// A piston wavemaker: the body moves along x with the stroke that makes the wave
    /// (towards +x, the water on the body's +x side).
    Piston(WavemakerSpec),
    /// A flap wavemaker: the body turns about `hinge` with the stroke at the still level
    /// that makes the wave (towards +x).
    Flap(WavemakerSpec),
    /// A paddle driven by a measured signal: a piston's displacement (m) or a flap's angle
    /// (rad, positive with its top towards +x) from a CSV file.
    File(MotionFileSpec),
}

/// A measured signal: a paddle's or a tank's displacement or angle.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionFileSpec {
    /// The CSV file: relative to the case file (made absolute in the case as run).
    pub path: String,
    /// `"piston"` (the value is the displacement along x), `"heave"` (along y) or
    /// `"flap"` (the angle about `hinge`: a tank's roll).
    #[serde(default)]
    pub paddle: PaddleType,
    /// The column of the value (default: the second; the first is the time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<String>,
    /// A flap's hinge, or a rolling tank's pivot (m).
    #[serde(default, alias = "pivot", skip_serializing_if = "Option::is_none")]
    pub hinge: Option<[f64; 2]>,
    /// The signal, read when the case is loaded.
    #[serde(skip)]
    pub signal: Option<std::sync::Arc<crate::waves::signal::Signal>>,
}

/// What a file's signal moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PaddleType {
    /// A piston: the value is the displacement (m).
    #[default]
    Piston,
    /// A flap: the value is the angle from the vertical (rad), about `hinge`.
    Flap,
    /// A vertical displacement (m): a tank's heave.
    Heave,
}

/// The wave a wavemaker is to make.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WavemakerSpec {
    /// Wave height H, trough to crest (m).
    pub height: f64,
    /// Wave period T (s).
    pub period: f64,
    /// Still-water depth in front of the paddle (m); it must agree with the water there
    /// within dx.
    pub depth: f64,
    /// 1: linear generation; 2: second-order generation (Madsen 1971), pistons only.
    #[serde(default = "first_order")]
    pub order: u8,
    /// Periods over which the stroke grows from zero (a raised cosine).
    #[serde(default = "default_ramp")]
    pub ramp: f64,
    /// Phase of the paddle's oscillation (rad).
    #[serde(default)]
    pub phase: f64,
    /// The flap's hinge (m), for `type = "flap"`; at the bed for the linear transfer
    /// function to hold.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge: Option<[f64; 2]>,
}

fn first_order() -> u8 {
    1
}

fn default_ramp() -> f64 {
    2.0
}

impl MotionSpec {
    /// The wavemaker's wave, for `piston` and `flap`.
    pub fn wavemaker(&self) -> Option<&WavemakerSpec> {
        match self {
            MotionSpec::Piston(w) | MotionSpec::Flap(w) => Some(w),
            _ => None,
        }
    }

    /// The motion's `type`, as the case writes it.
    pub fn kind(&self) -> &'static str {
        match self {
            MotionSpec::Constant { .. } => "constant",
            MotionSpec::UniformAcceleration { .. } => "uniform_acceleration",
            MotionSpec::Oscillation { .. } => "oscillation",
            MotionSpec::Piston(_) => "piston",
            MotionSpec::Flap(_) => "flap",
            MotionSpec::File(_) => "file",
        }
    }

    /// The point a rotation turns about, where the motion names one.
    pub fn pivot(&self) -> Option<[f64; 2]> {
        match self {
            MotionSpec::Constant { pivot, .. } | MotionSpec::Oscillation { pivot, .. } => *pivot,
            MotionSpec::File(f) => f.hinge,
            _ => None,
        }
    }

    /// Every number of the motion, for the finiteness check.
    pub fn numbers(&self) -> Vec<f64> {
        match self {
            MotionSpec::Constant {
                velocity,
                angular_velocity,
                pivot,
            } => {
                let mut v = vec![velocity[0], velocity[1], *angular_velocity];
                v.extend(pivot.iter().flatten());
                v
            }
            MotionSpec::UniformAcceleration { acceleration, ramp } => {
                vec![acceleration[0], acceleration[1], *ramp]
            }
            MotionSpec::Oscillation {
                amplitude,
                angle_amplitude,
                period,
                pivot,
                cycles,
            } => {
                let mut v = vec![amplitude[0], amplitude[1], *angle_amplitude, *period];
                v.extend(pivot.iter().flatten());
                v.extend(cycles.iter());
                v
            }
            MotionSpec::Piston(w) | MotionSpec::Flap(w) => {
                let mut v = vec![w.height, w.period, w.depth, w.ramp, w.phase];
                v.extend(w.hinge.iter().flatten());
                v
            }
            MotionSpec::File(f) => f.hinge.iter().flatten().copied().collect(),
        }
    }
}
