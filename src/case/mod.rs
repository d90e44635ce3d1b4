//! Case files: the TOML schema (serde structs, unknown keys rejected), `--set` overrides,
//! validation with key paths and line numbers, and building the initial state.
//!
//! Units are SI throughout; every key is documented in the README's case-file reference.

mod bodies;
mod build;
mod field;
mod locate;
mod overrides;
mod validate;

pub use bodies::{BodyKind, BodyShape, BodySpec, Dof, JointSpec, MotionSpec};
pub use build::{BodyGeometry, InitialState, WallGeometry};
pub use field::{Field, FieldSpec};
pub use overrides::apply_overrides;
pub(crate) use validate::{invalid, machine_memory};

use crate::boundary::sampling::Side;
use crate::corrections::ReinitMethod;
use crate::equations::density_diffusion::DiffusionModel;
use crate::equations::eos::EosKind;
use crate::error::CaseError;
use crate::kernel::KernelKind;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// A whole case, as read from `cases/<name>.toml`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Short name; names the default output folder `out/<name>/`.
    pub name: String,
    /// One line on what the case is.
    #[serde(default)]
    pub description: String,
    /// Gravity (m/s²).
    #[serde(default = "default_gravity")]
    pub gravity: [f64; 2],
    /// The fluid.
    pub fluid: FluidSpec,
    /// Fixed walls by name.
    #[serde(default)]
    pub walls: BTreeMap<String, WallSpec>,
    /// Rigid bodies by name, moved by rapier.
    #[serde(default)]
    pub bodies: BTreeMap<String, BodySpec>,
    /// Joints between bodies (or a body and the world) by name.
    #[serde(default)]
    pub joints: BTreeMap<String, JointSpec>,
    /// Spacing, smoothing length, kernel.
    pub discretization: Discretization,
    /// End time, output interval, time-step control.
    pub time: TimeSpec,
    /// Options of the SPH scheme.
    #[serde(default)]
    pub scheme: SchemeSpec,
    /// The wall model.
    #[serde(default)]
    pub boundary: BoundarySpec,
    /// A damped settling phase before t = 0 that brings the fluid into equilibrium with the
    /// repulsive walls (whose rest distance is not the lattice's dx/2).
    #[serde(default)]
    pub settling: Option<SettlingSpec>,
    /// The region outside of which a particle counts as lost (the run stops).
    #[serde(default)]
    pub domain: Option<DomainSpec>,
    /// Periodic axes: a particle leaving one end re-enters at the other.
    #[serde(default)]
    pub periodic: PeriodicSpec,
    /// The energy equation with heat conduction (off without this table).
    #[serde(default)]
    pub energy: Option<EnergySpec>,
    /// What to write.
    #[serde(default)]
    pub output: OutputSpec,
    /// Line probes by name, sampled at every output time into `probes/<name>.csv`.
    #[serde(default)]
    pub probes: BTreeMap<String, ProbeSpec>,
}

/// A line probe: fields interpolated at `points` evenly spaced points from `from` to `to`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbeSpec {
    /// Start of the line (m).
    pub from: [f64; 2],
    /// End of the line (m).
    pub to: [f64; 2],
    /// Number of sample points (at least 2).
    #[serde(default = "default_probe_points")]
    pub points: usize,
}

fn default_probe_points() -> usize {
    101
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

fn default_gravity() -> [f64; 2] {
    [0.0, -9.81]
}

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

/// A fixed wall: a parry shape sampled into repulsive boundary particles.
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

/// Spacing and smoothing.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Discretization {
    /// Initial fluid particle spacing Δx (m); boundary particles are spaced Δx/2.
    pub dx: f64,
    /// Smoothing length as a multiple of `dx`: `h = h_factor · dx`.
    #[serde(default = "default_h_factor")]
    pub h_factor: f64,
    /// Kernel.
    #[serde(default = "default_kernel")]
    pub kernel: KernelKind,
}

fn default_h_factor() -> f64 {
    1.3
}
fn default_kernel() -> KernelKind {
    KernelKind::CubicSpline
}

/// Time control.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeSpec {
    /// End time (s).
    pub end: f64,
    /// Time between output frames and rows (s).
    pub output_interval: f64,
    /// Acoustic (CFL) constant: `dt ≤ cfl · h / (c + |v|max)`.
    #[serde(default = "default_cfl")]
    pub cfl: f64,
    /// Force constant: `dt ≤ force_factor · sqrt(h / |a|max)`.
    #[serde(default = "default_force_factor")]
    pub force_factor: f64,
    /// Viscous constant: `dt ≤ viscous_factor · h² ρ0 / μ`.
    #[serde(default = "default_viscous_factor")]
    pub viscous_factor: f64,
    /// Stop after this many steps even before `end` (for tests and benchmarks).
    #[serde(default)]
    pub max_steps: Option<u64>,
}

fn default_cfl() -> f64 {
    0.25
}
fn default_force_factor() -> f64 {
    0.25
}
fn default_viscous_factor() -> f64 {
    0.125
}

/// Density form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DensityForm {
    /// Continuity equation (Eq. 26), integrated in time.
    #[default]
    Continuity,
    /// Summation (Eq. 27), recomputed every step.
    Summation,
}

/// Physical viscosity model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ViscosityModel {
    /// Full stress tensor `σ = -P 1 + μ ε̇` (Eqs. 35–36), strain rate from a first pass.
    #[default]
    StressTensor,
    /// Morris, Fox & Zhu 1997 laminar viscosity.
    Morris,
    /// Inviscid (pressure only); artificial viscosity may still be on.
    None,
}

/// Options of the scheme; each table switches a term or correction on.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SchemeSpec {
    /// `continuity` or `summation`.
    #[serde(default)]
    pub density: DensityForm,
    /// `stress_tensor`, `morris` or `none`.
    #[serde(default)]
    pub viscosity: ViscosityModel,
    /// Monaghan 1992 artificial viscosity.
    #[serde(default)]
    pub artificial_viscosity: Option<ArtificialViscositySpec>,
    /// XSPH velocity correction (Eq. 39).
    #[serde(default)]
    pub xsph: Option<XsphSpec>,
    /// Density re-initialisation every N steps.
    #[serde(default)]
    pub density_reinit: Option<ReinitSpec>,
    /// Randles–Libersky kernel-gradient correction refreshed every N steps.
    #[serde(default)]
    pub kernel_gradient_correction: Option<KernelGradientSpec>,
    /// δ-SPH density diffusion.
    #[serde(default)]
    pub density_diffusion: Option<DensityDiffusionSpec>,
    /// Particle shifting (Lind et al. 2012), for confined flows that stretch the particle
    /// distribution.
    #[serde(default)]
    pub shifting: Option<ShiftingSpec>,
    /// `true`: the viscous stress of the momentum equation is always the one of the same
    /// evaluation (two neighbour passes). By default (`false`) it is lagged by one step
    /// where that is safe (an acoustic time step at least ten times below the viscous
    /// limit), which lets one pass compute the rates and the forces.
    #[serde(default)]
    pub exact_viscous_stress: bool,
    /// `auto` (the default): `mixed` where the scheme allows it, else `double`.
    /// `double`: every term in `f64`. `mixed`: the fluid pair terms of the one-pass scheme
    /// in `f32`, eight particles at a time (see [`crate::lanes`]); the state, the walls
    /// and the bodies stay `f64`.
    #[serde(default)]
    pub precision: Precision,
}

/// The floating-point precision of the fluid pair terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Precision {
    /// Mixed where the scheme allows it ([`crate::scheme::Scheme::mixed_obstacle`]).
    #[default]
    Auto,
    /// `f64` throughout.
    Double,
    /// `f32` pair terms in eight-wide lanes, `f64` state; an error where the scheme does
    /// not allow it.
    Mixed,
}

/// Particle shifting.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShiftingSpec {
    /// `A` of `δr = -A h |v| dt ∇C̃`. Skillen et al. (2013) use 2 without the anti-clumping
    /// term; on the Taylor–Green vortex the particles still clump below about 10, and the
    /// error is flat above it (README), hence 16.
    #[serde(default = "default_shifting")]
    pub coefficient: f64,
}

fn default_shifting() -> f64 {
    16.0
}

/// Artificial viscosity coefficients.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArtificialViscositySpec {
    /// α.
    pub alpha: f64,
    /// β.
    #[serde(default)]
    pub beta: f64,
}

/// XSPH coefficient.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XsphSpec {
    /// ε (0.25 to 0.5 in the paper).
    #[serde(default = "default_xsph")]
    pub epsilon: f64,
}

fn default_xsph() -> f64 {
    0.5
}

/// Density re-initialisation.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReinitSpec {
    /// `shepard` or `mls`.
    pub method: ReinitMethod,
    /// Every how many steps.
    #[serde(default = "default_reinit_every")]
    pub every: u64,
}

fn default_reinit_every() -> u64 {
    30
}

/// Kernel-gradient correction.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KernelGradientSpec {
    /// Every how many steps `L_i` is refreshed (the paper: 40).
    #[serde(default = "default_kgc_every")]
    pub every: u64,
}

fn default_kgc_every() -> u64 {
    40
}

/// Density diffusion.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DensityDiffusionSpec {
    /// `molteni_colagrossi` or `fourtakas`.
    #[serde(default = "default_diffusion_model")]
    pub model: DiffusionModel,
    /// δ (0.1 is usual).
    #[serde(default = "default_delta")]
    pub delta: f64,
}

fn default_diffusion_model() -> DiffusionModel {
    DiffusionModel::Fourtakas
}
fn default_delta() -> f64 {
    0.1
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
    /// Repulsive strength `β = beta_factor · c²` (Monaghan & Kos 1999: 0.02).
    #[serde(default = "default_beta_factor")]
    pub beta_factor: f64,
}

impl Default for BoundarySpec {
    fn default() -> Self {
        Self {
            model: Default::default(),
            layers: None,
            beta_factor: default_beta_factor(),
        }
    }
}

fn default_beta_factor() -> f64 {
    0.02
}

/// The settling phase.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettlingSpec {
    /// Simulated time of damped flow before t = 0 (s).
    pub duration: f64,
    /// Time constant of the velocity damping `v ← v e^{-dt/τ}` (s); default duration / 20.
    #[serde(default)]
    pub damping_time: Option<f64>,
    /// Pack the fluid against the walls and bodies while it settles (dummy-particle walls
    /// only): the first fluid row moves to dx/2 from every face, whatever the start lattice
    /// (see [`crate::corrections::shifting::packing_shift`]).
    #[serde(default)]
    pub packing: bool,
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

    /// Whether the wall is removed when the settling phase ends.
    pub fn settling_only(&self) -> bool {
        match self {
            WallSpec::Polyline { settling_only, .. }
            | WallSpec::Box { settling_only, .. }
            | WallSpec::Segment { settling_only, .. } => *settling_only,
        }
    }
}

/// Periodic axes, each given as its period `[lo, hi)` (m).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PeriodicSpec {
    /// x is periodic over `[x[0], x[1])`.
    #[serde(default)]
    pub x: Option<[f64; 2]>,
    /// y is periodic over `[y[0], y[1])`.
    #[serde(default)]
    pub y: Option<[f64; 2]>,
}

impl PeriodicSpec {
    /// The period of each axis, `None` where bounded.
    pub fn axes(&self) -> [Option<(f64, f64)>; 2] {
        [self.x.map(|a| (a[0], a[1])), self.y.map(|a| (a[0], a[1]))]
    }
}

/// An explicit domain.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DomainSpec {
    /// Lower-left corner (m).
    pub min: [f64; 2],
    /// Upper-right corner (m).
    pub max: [f64; 2],
}

/// What to write.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Write the ParaView series (`fluid.pvd`, `boundary.pvd`).
    #[serde(default = "yes")]
    pub vtk: bool,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self { vtk: true }
    }
}

fn yes() -> bool {
    true
}

/// A case read from a file, with its resolved TOML text (overrides applied).
#[derive(Debug, Clone)]
pub struct LoadedCase {
    /// The case.
    pub case: Case,
    /// The resolved TOML text (written to `case.toml` in the output folder).
    pub text: String,
    /// The file's own text, in which error messages find the line of a key.
    pub source: String,
    /// Where it came from, for messages.
    pub origin: String,
}

impl Case {
    /// Reads a case file, applies `--set` overrides and validates it.
    pub fn load(path: &Path, overrides: &[String]) -> Result<LoadedCase, CaseError> {
        let text = std::fs::read_to_string(path).map_err(|source| CaseError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let origin = path.display().to_string();
        Self::from_text(&text, &origin, overrides)
    }

    /// Parses case text, applies overrides and validates it.
    pub fn from_text(
        text: &str,
        origin: &str,
        overrides: &[String],
    ) -> Result<LoadedCase, CaseError> {
        let source = text.to_string();
        let (text, origin) = if overrides.is_empty() {
            (text.to_string(), origin.to_string())
        } else {
            (
                apply_overrides(text, overrides)?,
                format!("{origin} (with --set overrides)"),
            )
        };
        let case: Case = toml::from_str(&text).map_err(|e| CaseError::Parse {
            origin: origin.clone(),
            message: e.to_string().trim_end().to_string(),
        })?;
        case.validate(&source, &origin)?;
        Ok(LoadedCase {
            case,
            text,
            source,
            origin,
        })
    }

    /// Smoothing length `h = h_factor · dx` (m).
    pub fn h(&self) -> f64 {
        self.discretization.h_factor * self.discretization.dx
    }

    /// Dummy-particle layers of the walls and bodies (Adami): `boundary.layers`, or enough
    /// to cover the kernel support, ⌈2h/dx⌉.
    pub fn dummy_layers(&self) -> u32 {
        self.boundary
            .layers
            .unwrap_or((2.0 * self.h() / self.discretization.dx).ceil() as u32)
    }

    /// |g| (m/s²).
    pub fn g(&self) -> f64 {
        (self.gravity[0].powi(2) + self.gravity[1].powi(2)).sqrt()
    }

    /// Height of the tallest fluid block (m).
    pub fn fluid_height(&self) -> f64 {
        self.fluid
            .blocks
            .iter()
            .map(|b| b.max[1] - b.min[1])
            .fold(0.0, f64::max)
    }

    /// The sound speed: given, or `factor · sqrt(2 g H)`.
    pub fn sound_speed(&self) -> f64 {
        self.fluid.sound_speed.unwrap_or_else(|| {
            self.fluid.sound_speed_factor * (2.0 * self.g() * self.fluid_height()).sqrt()
        })
    }
}
