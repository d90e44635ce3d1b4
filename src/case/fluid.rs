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
    /// Rectangular blocks of fluid, filled on a square lattice of spacing `dx`.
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

/// A rectangle of fluid.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
