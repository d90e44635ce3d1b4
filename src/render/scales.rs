//! The physical scales of a run that bound what its pictures can show, for a colour range
//! fixed before the frames after the first exist (`sphfsi run --render`): the weakly
//! compressible scheme chooses its sound speed as about ten times the fastest flow it
//! expects, so that speed, its dynamic pressure and its Mach number bound the fields.

use super::options::Field;
use super::range::auto_range;
use crate::simulation::Simulation;

/// The scales that bound a run's fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// The flow's reference speed (m/s): the sound speed over its factor (10 when the
    /// case gives the sound speed itself).
    pub speed: f64,
    /// The reference density ρ0 (kg/m³).
    pub density: f64,
    /// The Mach number of the reference speed.
    pub mach: f64,
    /// The extremes of the prescribed wall temperatures at the start, if any.
    pub wall_temperature: Option<(f64, f64)>,
}

/// The sound speed's factor over the fastest expected flow when a case gives the sound
/// speed itself: the usual weakly compressible choice, which keeps density variations
/// near 1 %.
const DEFAULT_SOUND_SPEED_FACTOR: f64 = 10.0;

impl Scales {
    /// The scales of `sim`'s case.
    pub fn of(sim: &Simulation) -> Self {
        let fluid = &sim.case.fluid;
        let c0 = sim.scheme().c0;
        let factor = if fluid.sound_speed.is_some() {
            DEFAULT_SOUND_SPEED_FACTOR
        } else {
            fluid.sound_speed_factor
        };
        let speed = c0 / factor;
        let b = &sim.boundary;
        let wall_temperature = b
            .temp
            .iter()
            .zip(&b.thermal)
            .filter(|(t, w)| **w > 0.0 && t.is_finite())
            .fold(None, |acc: Option<(f64, f64)>, (&t, _)| {
                Some(acc.map_or((t, t), |(lo, hi)| (lo.min(t), hi.max(t))))
            });
        Self {
            speed,
            density: fluid.density,
            mach: speed / c0,
            wall_temperature,
        }
    }

    /// The colour range of `field`, whose values in frame 0 are `first`:
    /// - speed 0 to U, vx and vy ±U;
    /// - pressure from the lower of 0 and frame 0's minimum to the higher of frame 0's
    ///   maximum and ρ0 U² (a stagnation or impact pressure of the reference flow);
    /// - density frame 0's extremes widened to ρ0 (1 ± 2 Ma²), twice the variation the
    ///   Mach number allows;
    /// - temperature frame 0's extremes and the prescribed wall temperatures;
    /// - id frame 0's extremes.
    pub fn range(&self, field: Field, first: &[f32]) -> (f64, f64) {
        let (lo, hi) = first
            .iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v as f64), hi.max(v as f64))
            });
        let u = self.speed;
        let (lo, hi) = match field {
            Field::Speed => (0.0, u),
            Field::Vx | Field::Vy => (-u, u),
            Field::Pressure => (lo.min(0.0), hi.max(self.density * u * u)),
            Field::Density => {
                let d = 2.0 * self.mach * self.mach * self.density;
                (lo.min(self.density - d), hi.max(self.density + d))
            }
            Field::Temperature => match self.wall_temperature {
                Some((a, b)) => (lo.min(a), hi.max(b)),
                None => (lo, hi),
            },
            Field::Id => (lo, hi),
        };
        auto_range(field, (lo, hi))
    }
}
