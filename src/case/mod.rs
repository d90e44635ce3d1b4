//! Case files: the TOML schema (serde structs, unknown keys rejected), `--set` overrides,
//! validation with key paths and line numbers, and building the initial state.
//!
//! Units are SI throughout; every key is documented in the README's case-file reference.
//!
//! The schema: [`Case`] and its small tables here, the fluid's in `fluid.rs`, the walls' in
//! `walls.rs`, the bodies' and joints' in `bodies.rs` (their shapes in `shapes.rs`), the
//! scheme's options in `scheme_spec.rs`. Then `load.rs` reads a file, `lengths.rs` refuses
//! arrays longer than their key takes, `validate.rs` and `validate_solids.rs` check it,
//! `limits.rs` refuses what the machine cannot hold, `preset.rs` fills and checks the keys of
//! `scheme.preset`, and
//! `build.rs` builds the initial state: the walls' and bodies' shapes from `geometry.rs`,
//! their particles in `build_boundary.rs`, then the fluid lattice and the domain.

mod bodies;
mod build;
mod build_boundary;
mod field;
mod field_ops;
mod fluid;
mod geometry;
mod health;
mod lengths;
mod limits;
mod load;
mod locate;
mod memory;
mod motion;
mod overrides;
mod preset;
mod regions;
mod scheme_spec;
mod shapes;
mod signals;
mod validate;
mod validate_solids;
mod wall_motion;
mod walls;
mod water;
mod waves;

pub use bodies::{BodyKind, BodyShape, BodySpec, Dof, JointSpec};
pub use build::InitialState;
pub use field::{Field, FieldSpec};
pub use fluid::{BlockSpec, EnergySpec, FillSpec, FluidSpec, InitialDensity};
pub use geometry::{BodyGeometry, WallGeometry, wall_geometry};
pub use health::HealthSpec;
pub use load::LoadedCase;
pub(crate) use locate::invalid;
pub use memory::{MAX_MEMORY_VAR, MemoryBudget, memory_budget, parse_bytes, set_memory_budget};
pub use motion::{MotionFileSpec, MotionSpec, PaddleType, WavemakerSpec};
pub use overrides::apply_overrides;
pub use preset::Preset;
pub use regions::{DampingSpec, GaugeSpec};
pub use scheme_spec::{
    ArtificialViscositySpec, DensityDiffusionSpec, DensityForm, KernelGradientSpec, Precision,
    ReinitSpec, SchemeSpec, ShiftingModel, ShiftingSpec, TransportVelocitySpec, ViscosityModel,
    XsphSpec,
};
pub use wall_motion::MovingWall;
pub use walls::{BoundarySpec, BoxSide, WallConditions, WallSpec};
pub use waves::{WaterColumn, WavemakerReport};

use crate::kernel::KernelKind;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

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
    /// The health monitor's limits.
    #[serde(default, skip_serializing_if = "is_default")]
    pub health: HealthSpec,
    /// The energy equation with heat conduction (off without this table).
    #[serde(default)]
    pub energy: Option<EnergySpec>,
    /// What to write.
    #[serde(default)]
    pub output: OutputSpec,
    /// Line probes by name, sampled at every output time into `probes/<name>.csv`.
    #[serde(default)]
    pub probes: BTreeMap<String, ProbeSpec>,
    /// Absorbing zones by name: the velocity relaxed towards zero across each.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub damping: BTreeMap<String, DampingSpec>,
    /// Wave gauges by name: the free-surface elevation at each, into `gauges.csv`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub gauges: BTreeMap<String, GaugeSpec>,
}

fn default_gravity() -> [f64; 2] {
    [0.0, -9.81]
}

impl Case {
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
    /// The time integration ([`Integrator`]).
    #[serde(default, skip_serializing_if = "is_default")]
    pub integrator: Integrator,
    /// Acoustic (CFL) constant: `dt ≤ cfl · h / (c + |v|max)`; unset, the integrator's
    /// ([`TimeSpec::cfl`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cfl: Option<f64>,
    /// Force constant: `dt ≤ force_factor · sqrt(h / |a|max)`.
    #[serde(default = "default_force_factor")]
    pub force_factor: f64,
    /// Viscous constant: `dt ≤ viscous_factor · h² ρ0 / μ`.
    #[serde(default = "default_viscous_factor")]
    pub viscous_factor: f64,
    /// The largest time step (s), below the criteria's: the same steps in two runs whose
    /// criteria differ (a tank at rest and one moving), or a step a study fixes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_dt: Option<f64>,
    /// Stop after this many steps even before `end` (for tests and benchmarks).
    #[serde(default)]
    pub max_steps: Option<u64>,
    /// Simulated time between checkpoints (s), from which `sphfsi resume` continues the
    /// run; none without it (a signal still writes one).
    #[serde(default)]
    pub checkpoint_interval: Option<f64>,
    /// Stop the run at the health monitor's first warning (exit code 3), keeping the
    /// frames written so far.
    #[serde(default, skip_serializing_if = "is_default")]
    pub stop_on_warning: bool,
}

fn is_default<T: Default + PartialEq>(v: &T) -> bool {
    *v == T::default()
}

/// The time integration of the fluid (`time.integrator`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Kick–drift–kick leapfrog with the density kicked like the velocity: one evaluation
    /// a step ([`crate::integrator`]).
    #[default]
    Leapfrog,
    /// The same with a continuity density advanced like a position, from the half-step
    /// velocity at the new positions, before the forces are evaluated: Störmer–Verlet for
    /// the pressure waves, which it keeps without damping, for a density pass a step.
    Staggered,
}

impl Integrator {
    /// The acoustic constant a case gets when it sets none. The leapfrog's is where every
    /// validated figure was measured. The staggered one's is the largest at which the
    /// 20 000-particle dam break ran to its wall impact and beyond: at 0.5 a film of
    /// particles in tension along the wall diverges there (the 1682-particle dam break runs
    /// at 0.9, where the leapfrog diverges from 0.6; docs/performance.md).
    pub fn default_cfl(self) -> f64 {
        match self {
            Integrator::Leapfrog => 0.25,
            Integrator::Staggered => 0.4,
        }
    }
}

impl TimeSpec {
    /// The acoustic time-step constant: the case's, or its integrator's default.
    pub fn cfl(&self) -> f64 {
        self.cfl.unwrap_or(self.integrator.default_cfl())
    }
}
fn default_force_factor() -> f64 {
    0.25
}
fn default_viscous_factor() -> f64 {
    0.125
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
    /// A wall whose frame the line is in (a sensor on a moving tank): `from` and `to` are
    /// the tank's, at its place at t = 0, and the line moves with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<String>,
}

fn default_probe_points() -> usize {
    101
}

/// What to write.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Write the ParaView series (`fluid.pvd`, `boundary.pvd`).
    #[serde(default = "yes")]
    pub vtk: bool,
    /// Time between the rows of `gauges.csv` (s); `time.output_interval` without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gauge_interval: Option<f64>,
    /// Average the fluid's load on each wall over every step of an output interval
    /// (`walls.csv`'s `mean_` and `peak_` columns); off, the walls' reactions are computed
    /// only at the output steps, and those columns repeat the sample.
    #[serde(default = "yes")]
    pub average_wall_loads: bool,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            vtk: true,
            gauge_interval: None,
            average_wall_loads: true,
        }
    }
}

fn yes() -> bool {
    true
}
