//! `summary.json`: what ran, how far, how fast, and how it ended.

use serde::Serialize;

/// The contents of `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// sphfsi version.
    pub version: String,
    /// Case name.
    pub case: String,
    /// `completed`, `diverged`, `unhealthy` (stopped on a health warning), `interrupted` or
    /// `failed`.
    pub status: String,
    /// The error message, if the run did not complete.
    pub message: Option<String>,
    /// Fluid particles.
    pub fluid_particles: usize,
    /// Boundary particles.
    pub boundary_particles: usize,
    /// Fluid particles removed at start-up (inside or too close to a wall).
    pub removed_particles: usize,
    /// Smoothing length (m).
    pub h: f64,
    /// Particle spacing (m).
    pub dx: f64,
    /// Sound speed (m/s).
    pub sound_speed: f64,
    /// Fluid particles removed because they left the domain over an open side (splash).
    pub escaped_particles: usize,
    /// Their mass (kg/m): the fluid's mass in the domain plus this is the initial mass.
    pub escaped_mass: f64,
    /// Simulated time reached (s).
    pub end_time: f64,
    /// Steps taken.
    pub steps: u64,
    /// Frames written.
    pub frames: usize,
    /// Wall-clock time (s).
    pub wall_time_s: f64,
    /// Fluid particle-steps per second of wall time.
    pub particle_steps_per_second: f64,
    /// Threads used.
    pub threads: usize,
    /// Deepest any fluid particle's centre stood beyond a wall or body face over the run,
    /// in dx (measured after every step).
    pub max_wall_penetration: f64,
    /// When it did (s).
    pub time_of_max_wall_penetration: f64,
    /// The health monitor's warnings: the first time each quantity left its band, and the
    /// worst value after it.
    pub warnings: Vec<crate::health::Warning>,
    /// Wall time per phase of the step (s), settling included.
    pub phases: crate::profile::PhaseTimes,
    /// The last checkpoint written or resumed from (relative to the output folder), from
    /// which `sphfsi resume` continues.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub checkpoint: Option<String>,
}
