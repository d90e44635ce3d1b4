//! The run's health limits (`[health]`): the bands the health monitor
//! ([`crate::health`]) holds each quantity to. Every key is optional; the defaults and the
//! reasons for them are in `docs/health.md`.

use serde::{Deserialize, Serialize};

/// `[health]`: overrides of the monitor's limits.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HealthSpec {
    /// Largest `|ρ/ρ0 − 1|` before a warning; default `max(3 %, Ma + 2 Ma²)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_spread: Option<f64>,
    /// The distance of two fluid particles that counts as a close pair, in dx (default
    /// 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pair_distance: Option<f64>,
    /// Largest share of the fluid particles in close pairs before a warning (default
    /// 0.01).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pair_share: Option<f64>,
    /// Smallest allowed time step as a fraction of the first step's (default 0.2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_step_fraction: Option<f64>,
    /// Deepest allowed penetration of a fluid particle's centre beyond a wall or body
    /// face, in dx (default 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_penetration: Option<f64>,
    /// Fluid particles that may leave the domain over an open side (splash over a rim)
    /// before a warning; without it splash never warns. (A particle through a wall is a
    /// leak: `wall_penetration`.)
    #[serde(
        default,
        alias = "lost_particles",
        skip_serializing_if = "Option::is_none"
    )]
    pub escaped_particles: Option<u64>,
}

impl HealthSpec {
    /// The keys holding a positive number, with their values (for validation).
    pub(crate) fn positive_keys(&self) -> [(&'static str, Option<f64>); 5] {
        [
            ("health.density_spread", self.density_spread),
            ("health.pair_distance", self.pair_distance),
            ("health.pair_share", self.pair_share),
            ("health.time_step_fraction", self.time_step_fraction),
            ("health.wall_penetration", self.wall_penetration),
        ]
    }
}
