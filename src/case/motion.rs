//! A kinematic body's prescribed motion in the case file (`motion = { type = ... }`): a
//! constant velocity, an oscillation, or a wavemaker (piston or flap) driven by the wave
//! it is to make.

use serde::{Deserialize, Serialize};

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

/// A measured paddle signal.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionFileSpec {
    /// The CSV file: relative to the case file (made absolute in the case as run).
    pub path: String,
    /// `"piston"` (the value is the displacement along x) or `"flap"` (the angle).
    #[serde(default)]
    pub paddle: PaddleType,
    /// The column of the value (default: the second; the first is the time).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<String>,
    /// A flap's hinge (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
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

    /// Every number of the motion, for the finiteness check.
    pub fn numbers(&self) -> Vec<f64> {
        match self {
            MotionSpec::Constant {
                velocity,
                angular_velocity,
            } => vec![velocity[0], velocity[1], *angular_velocity],
            MotionSpec::Oscillation {
                amplitude,
                angle_amplitude,
                period,
            } => vec![amplitude[0], amplitude[1], *angle_amplitude, *period],
            MotionSpec::Piston(w) | MotionSpec::Flap(w) => {
                let mut v = vec![w.height, w.period, w.depth, w.ramp, w.phase];
                v.extend(w.hinge.iter().flatten());
                v
            }
            MotionSpec::File(f) => f.hinge.iter().flatten().copied().collect(),
        }
    }
}
