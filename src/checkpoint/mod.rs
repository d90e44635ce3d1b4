//! Checkpoints: the whole state of a run at the end of a step, from which `sphfsi resume`
//! continues it bit for bit, as if it had never stopped.
//!
//! A checkpoint holds the fluid and boundary arrays in their cell order, the bodies'
//! rapier world (rapier's own serde form, contacts and joints included), the clock, the
//! step and the next time step, and what the output writers had written (the frames
//! listed, the CSV files' lengths). Everything else a step reads (the cell indices, the
//! passes' buffers) is rebuilt from these: the buffers are written before they are read
//! in every step, and the particles are already in cell order, so the index is the same.

pub mod file;
pub mod store;

pub use file::CheckpointError;

use crate::health::Health;
use crate::math::Vec2;
use crate::particles::{Boundary, Fluid};
use crate::profile::PhaseTimes;
use crate::simulation::loads::Loads;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// What a checkpoint holds. Borrowed when written (no copy of the arrays), owned when read.
#[derive(Debug, Serialize, Deserialize)]
pub struct Checkpoint<'a> {
    /// The resolved case the run was started with (as in its `case.toml`).
    pub case_text: Cow<'a, str>,
    /// The simulation.
    pub sim: SimState<'a>,
    /// The output written so far.
    pub output: OutputState,
}

/// The state of a [`crate::Simulation`] after a step.
#[derive(Debug, Serialize, Deserialize)]
pub struct SimState<'a> {
    /// Fluid particles (in cell order).
    pub fluid: Cow<'a, Fluid>,
    /// Boundary particles (in cell order).
    pub boundary: Cow<'a, Boundary>,
    /// The fluid's force on the boundary particles, where computed.
    pub reactions: Cow<'a, [Vec2]>,
    /// Fluid particles removed at start-up.
    pub removed: usize,
    /// Fluid particles that left the domain.
    pub lost: usize,
    /// Their mass (kg/m).
    pub escaped_mass: f64,
    /// Simulated time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// The next time step (s).
    pub dt: f64,
    /// The bodies' state, encoded by the coupling (empty without bodies).
    pub bodies: Vec<u8>,
    /// Wall time per phase so far.
    pub phases: PhaseTimes,
    /// What the health monitor has seen so far.
    pub health: Cow<'a, Health>,
    /// Taken during the settling phase: the clock is the settling phase's, the
    /// settling-only walls are still there and the bodies are held; a resume goes on settling.
    pub settling: bool,
    /// The bodies' and walls' load windows of the output interval under way.
    pub loads: Cow<'a, Loads>,
}

/// What the output writers of a run had written at a checkpoint.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct OutputState {
    /// Output times written (frames and rows).
    pub frames: usize,
    /// Index of the next output time.
    pub next_output: usize,
    /// The fluid frames listed in `fluid.pvd`.
    pub fluid_frames: Vec<(f64, String)>,
    /// The body frames listed in `bodies.pvd`.
    pub body_frames: Vec<(f64, String)>,
    /// The boundary frames listed in `boundary.pvd` (one at each output when walls move).
    pub boundary_frames: Vec<(f64, String)>,
    /// Each CSV file (relative to the output folder) and its length in bytes.
    pub csv_lengths: Vec<(String, u64)>,
    /// Wall time of the run so far (s).
    pub wall_time_s: f64,
}
