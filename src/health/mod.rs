//! The run's health monitor: the quantities that tell a run gone bad from a healthy one
//! while it still completes, each held to a band ([`HealthPlan`]), with the first time
//! each leaves its band recorded as a [`Warning`] (and the worst value after it).
//!
//! After every step: the density spread `|ρ/ρ0 − 1|`, the deepest fluid particle beyond a
//! wall or body face ([`faces`], [`solids`], one pass: [`scan`]), the particles lost from
//! the domain and the time step against the first one. At output times: the share of the
//! fluid particles in close pairs ([`pairs`], a neighbour search of its own). The limits and their
//! reasons are in `docs/health.md`.

pub mod faces;
pub mod pairs;
pub mod plan;
pub mod scan;
pub mod solids;

pub use plan::HealthPlan;

use serde::{Deserialize, Serialize};

/// A quantity the monitor watches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Largest `|ρ/ρ0 − 1|` of the fluid.
    DensitySpread,
    /// Share of the fluid particles closer than the pair distance to another.
    ClosePairs,
    /// Fluid particles that left the domain over an open side (splash, not a leak).
    EscapedParticles,
    /// The time step as a fraction of the first one.
    TimeStep,
    /// Deepest a fluid particle's centre stood beyond a wall or body face, in dx.
    WallPenetration,
}

impl Quantity {
    /// The name in `summary.json` and on the terminal.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::DensitySpread => "density_spread",
            Quantity::ClosePairs => "close_pairs",
            Quantity::EscapedParticles => "escaped_particles",
            Quantity::TimeStep => "time_step",
            Quantity::WallPenetration => "wall_penetration",
        }
    }

    /// Whether a value above the limit is the bad side (below, for the time step).
    fn bad_above(self) -> bool {
        !matches!(self, Quantity::TimeStep)
    }

    fn describe(self, value: f64, limit: f64) -> String {
        match self {
            Quantity::DensitySpread => format!(
                "the density spread |rho/rho0 - 1| reached {:.1} % (limit {:.1} %): pressure waves or a flow faster than the sound speed allows",
                100.0 * value,
                100.0 * limit
            ),
            Quantity::ClosePairs => format!(
                "{:.1} % of the fluid particles stand closer than health.pair_distance to another (limit {:.1} %): the particles are clustering in pairs",
                100.0 * value,
                100.0 * limit
            ),
            Quantity::EscapedParticles => format!(
                "{value} fluid particles left the domain over an open side (limit {limit}, health.escaped_particles)"
            ),
            Quantity::TimeStep => {
                format!("the time step fell to {value:.3} of the first step's (limit {limit:.3})")
            }
            Quantity::WallPenetration => format!(
                "a fluid particle stands {value:.2} dx beyond a wall or body face (limit {limit:.2} dx)"
            ),
        }
    }
}

/// The first time a quantity left its band, and the worst value seen since.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Warning {
    /// Simulated time (s).
    pub time: f64,
    /// Step.
    pub step: u64,
    /// The quantity.
    pub quantity: Quantity,
    /// Its value then.
    pub value: f64,
    /// Its limit.
    pub limit: f64,
    /// What it means, in words.
    pub message: String,
    /// The worst value seen over the run.
    pub worst: f64,
    /// When the worst value was seen (s).
    pub time_of_worst: f64,
}

impl Warning {
    /// The warning in one line, as the CLI prints it after `warning: `.
    pub fn line(&self) -> String {
        format!(
            "t = {:.6} s (step {}): {}: {}",
            self.time,
            self.step,
            self.quantity.name(),
            self.message
        )
    }
}

/// What the monitor has seen of the run so far (kept in checkpoints).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Health {
    /// Deepest any fluid particle's centre stood beyond a wall or body face, in dx.
    pub max_wall_penetration: f64,
    /// When it did (s).
    pub time_of_max_wall_penetration: f64,
    /// The first time step of the run (s), the reference of the time-step band.
    pub first_dt: f64,
    /// One per quantity that left its band, in the order they did.
    pub warnings: Vec<Warning>,
}

impl Health {
    /// A run starting with time step `dt`.
    pub fn starting(dt: f64) -> Self {
        Health {
            first_dt: dt,
            ..Default::default()
        }
    }

    /// Records `value` of `q` at `time`, `step`; whether it is a new warning.
    pub fn observe(&mut self, q: Quantity, value: f64, limit: f64, time: f64, step: u64) -> bool {
        let worse = |a: f64, b: f64| if q.bad_above() { a > b } else { a < b };
        if let Some(w) = self.warnings.iter_mut().find(|w| w.quantity == q) {
            if worse(value, w.worst) {
                (w.worst, w.time_of_worst) = (value, time);
            }
            return false;
        }
        // NaN is out of every band.
        if !worse(value, limit) && !value.is_nan() {
            return false;
        }
        self.warnings.push(Warning {
            time,
            step,
            quantity: q,
            value,
            limit,
            message: q.describe(value, limit),
            worst: value,
            time_of_worst: time,
        });
        true
    }

    /// Records the deepest penetration of a step (in dx).
    pub fn penetration(&mut self, depth: f64, time: f64) {
        if depth > self.max_wall_penetration {
            self.max_wall_penetration = depth;
            self.time_of_max_wall_penetration = time;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quantity_warns_once_and_keeps_its_worst() {
        let mut h = Health::starting(1e-3);
        assert!(!h.observe(Quantity::TimeStep, 0.5, 0.2, 1.0, 10));
        assert!(h.observe(Quantity::TimeStep, 0.1, 0.2, 2.0, 20));
        assert!(!h.observe(Quantity::TimeStep, 0.05, 0.2, 3.0, 30));
        assert!(!h.observe(Quantity::TimeStep, 0.15, 0.2, 4.0, 40));
        assert!(h.observe(Quantity::DensitySpread, 0.2, 0.05, 5.0, 50));
        assert_eq!(h.warnings.len(), 2);
        let w = &h.warnings[0];
        assert_eq!(
            (w.step, w.value, w.worst, w.time_of_worst),
            (20, 0.1, 0.05, 3.0)
        );
    }
}
