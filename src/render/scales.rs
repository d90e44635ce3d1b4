//! The physical scales of a run that bound what its pictures can show, for a colour range
//! fixed before the frames after the first exist (`sphfsi run --render`): the flow's
//! reference speed (the health monitor's, [`crate::health::plan::reference_speed`]), its
//! dynamic pressure and its Mach number bound the fields of a weakly compressible flow.

use super::options::Field;
use super::range::auto_range;
use crate::simulation::Simulation;

/// The scales that bound a run's fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// The flow's reference speed (m/s), 0 where nothing is expected to flow.
    pub speed: f64,
    /// The reference density ρ0 (kg/m³).
    pub density: f64,
    /// The Mach number of the reference speed.
    pub mach: f64,
    /// The extremes of the prescribed wall temperatures at the start, if any.
    pub wall_temperature: Option<(f64, f64)>,
}

impl Scales {
    /// The scales of `sim`'s case.
    pub fn of(sim: &Simulation) -> Self {
        let fluid = &sim.case.fluid;
        let c0 = sim.scheme().c0;
        let speed = sim.health_plan().reference_speed;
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
    /// - speed 0 to U, vx and vy ±U (frame 0's extremes where U = 0: no flow expected);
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
            Field::Speed | Field::Vx | Field::Vy if u == 0.0 => (lo, hi),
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

#[cfg(test)]
mod tests {
    use super::*;

    fn scales() -> Scales {
        Scales {
            speed: 2.0,
            density: 1000.0,
            mach: 0.1,
            wall_temperature: Some((20.0, 60.0)),
        }
    }

    #[test]
    fn ranges_follow_the_physical_scales() {
        let s = scales();
        assert_eq!(s.range(Field::Speed, &[0.0; 3]), (0.0, 2.0));
        assert_eq!(s.range(Field::Vy, &[0.0; 3]), (-2.0, 2.0));
        // Hydrostatic frame 0 up to 1 kPa: the top is ρ0 U² = 4 kPa.
        assert_eq!(s.range(Field::Pressure, &[0.0, 1000.0]), (0.0, 4000.0));
        // A frame 0 beyond ρ0 U² keeps its own top.
        assert_eq!(s.range(Field::Pressure, &[-5.0, 9000.0]), (-5.0, 9000.0));
        assert_eq!(s.range(Field::Density, &[1000.0]), (980.0, 1020.0));
        assert_eq!(s.range(Field::Temperature, &[20.0, 20.0]), (20.0, 60.0));
        assert_eq!(s.range(Field::Id, &[0.0, 99.0]), (0.0, 99.0));
    }

    /// No flow expected (pure conduction): the velocity fields take frame 0's range, the
    /// density and pressure frame 0's extremes.
    #[test]
    fn a_fluid_at_rest_takes_frame_0_s_ranges() {
        let s = Scales {
            speed: 0.0,
            density: 1000.0,
            mach: 0.0,
            wall_temperature: None,
        };
        assert_eq!(s.range(Field::Speed, &[0.0; 3]), (0.0, 1.0));
        assert_eq!(s.range(Field::Vx, &[0.0; 3]), (-1.0, 1.0));
        assert_eq!(s.range(Field::Speed, &[0.0, 0.5]), (0.0, 0.5));
        assert_eq!(s.range(Field::Density, &[999.0, 1001.0]), (999.0, 1001.0));
        assert_eq!(s.range(Field::Pressure, &[0.0, 10.0]), (0.0, 10.0));
    }
}
