//! Wall time per phase of the step, accumulated over a run: where the time goes
//! (`summary.json`, the benchmark). Each phase is timed once per step (a few clock reads
//! per step, nothing per particle).

use serde::Serialize;
use std::time::Instant;

/// Accumulated wall time of each phase (s).
#[derive(Debug, Clone, Copy, Default, Serialize, serde::Deserialize)]
pub struct PhaseTimes {
    /// Sorting fluid and boundary particles by cell (the neighbour search).
    pub neighbour_search: f64,
    /// Summation density, EOS pressure, rate pass (continuity, velocity gradient, XSPH),
    /// stress; and the forces when the rate pass computes them too (a fused scheme, see
    /// `Scheme::fused`: the default one).
    pub density_strain: f64,
    /// Force pass (momentum, viscosity, wall forces), when it is a pass of its own (two-pass
    /// schemes: an exact viscous stress tensor).
    pub forces: f64,
    /// Energy pass (work and conduction).
    pub energy: f64,
    /// Wall state extrapolation (dummy particles) and the reactions on boundary particles.
    pub boundaries: f64,
    /// Rigid bodies: rapier's step and moving the body particles.
    pub rigid_coupling: f64,
    /// Kicks, drift, time step, divergence checks.
    pub integration: f64,
    /// Corrections: kernel-gradient matrices, density re-initialisation, shifting.
    pub corrections: f64,
    /// Writing output (set by the time loop).
    pub output: f64,
    /// The health monitor: wall penetration, density spread, closest pair.
    #[serde(default)]
    pub health: f64,
}

impl PhaseTimes {
    /// The sum of all phases (s).
    pub fn total(&self) -> f64 {
        self.neighbour_search
            + self.density_strain
            + self.forces
            + self.energy
            + self.boundaries
            + self.rigid_coupling
            + self.integration
            + self.corrections
            + self.output
            + self.health
    }

    /// `(name, seconds)` of every phase, in a fixed order.
    pub fn entries(&self) -> [(&'static str, f64); 10] {
        [
            ("neighbour search", self.neighbour_search),
            ("density/strain pass", self.density_strain),
            ("force pass", self.forces),
            ("energy pass", self.energy),
            ("boundaries", self.boundaries),
            ("rigid coupling", self.rigid_coupling),
            ("integration", self.integration),
            ("corrections", self.corrections),
            ("output", self.output),
            ("health monitor", self.health),
        ]
    }
}

/// Adds the time since `*t` to `slot` and restarts `*t`.
#[inline]
pub fn lap(t: &mut Instant, slot: &mut f64) {
    let now = Instant::now();
    *slot += now.duration_since(*t).as_secs_f64();
    *t = now;
}
