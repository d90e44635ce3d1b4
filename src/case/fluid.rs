//! The fluid's tables of a case: material, equation of state, initial blocks and the
//! energy equation.

use super::{FieldSpec, yes};
use crate::equations::eos::EosKind;
use serde::{Deserialize, Serialize};

/// The fluid: material, equation of state and initial blocks.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Reference density ρ0 (kg/m³).
    #[serde(default = "default_density")]
    pub density: f64,
    /// Sound speed c (m/s); if absent, `sound_speed_factor · sqrt(2 g H)` with `H` the
    /// height of the tallest fluid block.
    #[serde(default)]
    pub sound_speed: Option<f64>,
    /// Multiple of the largest expected speed `sqrt(2 g H)` used for c (Mach ≤ 0.1 at 10).
    #[serde(default = "default_sound_speed_factor")]
    pub sound_speed_factor: f64,
    /// Dynamic viscosity μ (Pa·s).
    #[serde(default = "default_viscosity")]
    pub viscosity: f64,
    /// Equation of state.
    #[serde(default = "default_eos")]
    pub eos: EosKind,
    /// Tait exponent γ.
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// A body force per unit mass on the fluid only (m/s²), beside gravity: the driving
    /// pressure gradient of a periodic channel (Poiseuille flow).
    #[serde(default)]
    pub body_force: [f64; 2],
    /// Initial density field.
    #[serde(default)]
    pub initial: InitialDensity,
    /// Initial pressure field (Pa, relative to the pressure at ρ0; a number or an expression
    /// of `x`, `y`): sets the initial density through the equation of state, in place of
    /// `initial` (the Taylor–Green vortex starts in balance with its pressure field).
    #[serde(default)]
    pub initial_pressure: Option<FieldSpec>,
    /// Blocks of fluid (rectangles, polygons, fills), on a square lattice of spacing `dx`.
    #[serde(default)]
    pub blocks: Vec<BlockSpec>,
}

fn default_density() -> f64 {
    1000.0
}
fn default_sound_speed_factor() -> f64 {
    10.0
}
fn default_viscosity() -> f64 {
    1.0e-3
}
fn default_eos() -> EosKind {
    EosKind::Tait
}
fn default_gamma() -> f64 {
    7.0
}

/// How the initial density is set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialDensity {
    /// Hydrostatic in each block, from its top (Eq. 43, corrected).
    #[default]
    Hydrostatic,
    /// `ρ = ρ0` everywhere.
    Uniform,
}

/// A block of fluid: a rectangle (`min`, `max`), a polygon, or a fill of the walls up to
/// a level from a seed. For a polygon `min`/`max` are its box, for a fill the walls' box
/// up to the level (resolved when the case is read); the lattice is on `min`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "BlockInput")]
pub struct BlockSpec {
    /// Lower-left corner (m).
    pub min: [f64; 2],
    /// Upper-right corner (m).
    pub max: [f64; 2],
    /// Initial velocity (m/s): numbers or expressions of `x`, `y` (the Taylor–Green field).
    #[serde(default)]
    pub velocity: [FieldSpec; 2],
    /// Initial temperature (number or expression of `x`, `y`); default
    /// `energy.initial_temperature`.
    #[serde(default)]
    pub temperature: Option<FieldSpec>,
    /// The polygon the fluid fills (m), its vertices in order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon: Option<Vec<[f64; 2]>>,
    /// The walls' inside filled from a seed up to a level.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill: Option<FillSpec>,
}

/// A fill: the lattice points connected to `seed` without crossing a wall, up to `level`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FillSpec {
    /// A point in the water (m).
    pub seed: [f64; 2],
    /// The still level the water fills to (m).
    pub level: f64,
}

/// A block as written: a rectangle, a polygon or a fill.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BlockInput {
    min: Option<[f64; 2]>,
    max: Option<[f64; 2]>,
    #[serde(default)]
    velocity: [FieldSpec; 2],
    #[serde(default)]
    temperature: Option<FieldSpec>,
    #[serde(default)]
    polygon: Option<Vec<[f64; 2]>>,
    #[serde(default)]
    fill: Option<FillSpec>,
}

impl BlockSpec {
    /// The top of the block's water at spacing `dx` (m): its lattice's top row's upper
    /// edge, where the fluid's volume ends. A rectangle whose height is not a multiple of
    /// dx holds fewer rows than its height, and a fill holds the rows whose centres are
    /// below its level.
    pub fn water_top(&self, dx: f64) -> f64 {
        let rows = match &self.fill {
            Some(f) => ((f.level - self.min[1]) / dx - 0.5).ceil().max(0.0),
            None => ((self.max[1] - self.min[1]) / dx + 1e-9).floor().max(0.0),
        };
        self.min[1] + rows * dx
    }
}

impl TryFrom<BlockInput> for BlockSpec {
    type Error = String;

    fn try_from(b: BlockInput) -> Result<Self, String> {
        let (min, max) = match (b.min, b.max, &b.polygon, &b.fill) {
            (Some(min), Some(max), None, None) => (min, max),
            (None, None, Some(p), None) => {
                if p.len() < 3 {
                    return Err(format!(
                        "a polygon block needs at least three vertices, got {}",
                        p.len()
                    ));
                }
                let lo = p
                    .iter()
                    .fold([f64::INFINITY; 2], |a, q| [a[0].min(q[0]), a[1].min(q[1])]);
                let hi = p.iter().fold([f64::NEG_INFINITY; 2], |a, q| {
                    [a[0].max(q[0]), a[1].max(q[1])]
                });
                (lo, hi)
            }
            // The walls' box, resolved once the case is read (`Case::resolve_fills`).
            (None, None, None, Some(f)) => ([f64::NEG_INFINITY; 2], [f64::INFINITY, f.level]),
            (None, None, None, None) | (Some(_), None, None, None) => {
                return Err("missing field `max`".into());
            }
            (None, Some(_), None, None) => return Err("missing field `min`".into()),
            _ => {
                return Err(
                    "a block is a rectangle (`min` and `max`), a `polygon` or a `fill`: give one"
                        .into(),
                );
            }
        };
        Ok(BlockSpec {
            min,
            max,
            velocity: b.velocity,
            temperature: b.temperature,
            polygon: b.polygon,
            fill: b.fill,
        })
    }
}

/// The energy equation (Eq. 31) with Cleary–Monaghan conduction (Eq. 33).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnergySpec {
    /// Specific heat `C_v` (J/(kg·K)).
    pub heat_capacity: f64,
    /// Thermal conductivity `K` (W/(m·K)).
    pub conductivity: f64,
    /// Initial temperature of the fluid (number or expression of `x`, `y`), unless a block
    /// gives its own.
    #[serde(default)]
    pub initial_temperature: FieldSpec,
    /// Include the mechanical work of Eq. 31 beside conduction: pressure work, and viscous
    /// dissipation with the stress tensor (`scheme.viscosity = "stress_tensor"`); the Morris
    /// term and artificial viscosity are not in σ, so their dissipation is not heat here.
    #[serde(default = "yes")]
    pub mechanical_work: bool,
}
