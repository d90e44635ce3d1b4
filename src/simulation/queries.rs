//! What a simulation tells about its state without advancing it: fields at points, the
//! bodies, the walls, fluid inside solids, diagnostics; and the re-evaluations that tests
//! and validation use to compare schemes on one state.

use super::Simulation;
use crate::case::LoadedCase;
use crate::case::{Precision, WallGeometry};
use crate::coupling::BodyState;
use crate::diagnostics::Diagnostics;
use crate::error::CaseError;
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::passes;
use crate::passes::interpolation::Sample;
use crate::scheme::{Scheme, dispatch};

/// Particle-steps per second assumed by the cost estimates of `sphfsi check` and
/// `sphfsi sweep --plan`: the throughput on a 2-core machine (see the README's
/// Performance: 9-11 M for the dam break on two threads, 4.5 M for the floating box with its
/// dummy walls), the lower one, for every case.
pub const ESTIMATED_RATE: f64 = 4.0e6;

impl Simulation {
    /// The number of steps to the end time at the first time step: the estimate behind
    /// the cost that `sphfsi check` prints.
    pub fn estimated_steps(&self) -> f64 {
        (self.case.time.end / self.dt).ceil()
    }

    /// Estimated fluid particle-steps of the whole run.
    pub fn estimated_cost(&self) -> f64 {
        self.estimated_steps() * self.fluid.len() as f64
    }

    /// The fluid's fields at `points` (see [`passes::interpolation`]); `None` where no
    /// fluid particle is within the kernel support.
    pub fn interpolate(&self, points: &[Vec2]) -> Vec<Option<Sample>> {
        struct At<'a>(&'a Simulation, &'a [Vec2]);
        impl dispatch::KernelFn<Vec<Option<Sample>>> for At<'_> {
            fn call<K: Kernel>(self, k: K) -> Vec<Option<Sample>> {
                let s = self.0;
                passes::interpolation::interpolate(k, &s.grid, &s.fluid_index, &s.fluid, self.1)
            }
        }
        dispatch::with_kernel(&self.scheme, At(self, points))
    }

    /// The free surface's height at `x` (see [`passes::surface`]); `None` where no fluid
    /// is within the kernel support of the vertical line there.
    pub fn surface_height(&self, x: f64) -> Option<f64> {
        struct At<'a>(&'a Simulation, f64);
        impl dispatch::KernelFn<Option<f64>> for At<'_> {
            fn call<K: Kernel>(self, k: K) -> Option<f64> {
                passes::surface::surface_height(k, &self.0.fluid, self.1)
            }
        }
        dispatch::with_kernel(&self.scheme, At(self, x))
    }

    /// Pressure from the current (full-step) density, for output.
    pub fn refresh_pressure(&mut self) {
        passes::density::update_pressure(&self.scheme.eos, &mut self.fluid);
    }

    /// Evaluates every rate again at the current state (positions, velocities, densities,
    /// and the lagged `τ` where the scheme lags it), replacing the last step's rates; the
    /// time does not advance. For comparing schemes on one state. Like a step's evaluation,
    /// it re-sorts the fluid by cell (particle indices may change; `Fluid::id` does not),
    /// replaces the lagged `τ` with the new one, and recomputes the forces on the bodies.
    pub fn refresh_rates(&mut self) {
        self.evaluate();
    }

    /// Runs the pair passes in `precision` from the next evaluation on, with the plan
    /// rebuilt from the case for it: for comparing the two precisions on one state.
    /// Refused (as in a case file) where mixed precision is not available.
    pub fn set_precision(&mut self, precision: Precision) -> Result<(), CaseError> {
        let mut loaded = LoadedCase {
            case: self.case.clone(),
            text: String::new(),
            source: String::new(),
            origin: format!("{} (precision set by the caller)", self.case.name),
        };
        loaded.case.scheme.precision = precision;
        self.scheme = Scheme::for_run(&loaded)?;
        self.case = loaded.case;
        Ok(())
    }

    /// The plan of the scheme this run follows.
    pub fn scheme(&self) -> &Scheme {
        &self.scheme
    }

    /// The bodies' states (empty without bodies).
    pub fn bodies(&self) -> Vec<BodyState> {
        self.coupling.bodies()
    }

    /// The walls' geometry.
    pub fn walls(&self) -> &[WallGeometry] {
        &self.walls
    }

    /// Fluid particles inside a body or a solid wall, and the first of them.
    pub fn fluid_inside_solids(&self) -> (usize, Option<Vec2>) {
        use crate::math::to_parry;
        use parry2d_f64::math::Pose;
        let shapes: Vec<(parry2d_f64::shape::SharedShape, Pose)> = self
            .bodies()
            .iter()
            .map(|b| {
                let shape = self.case.bodies[&b.name]
                    .shape
                    .parry()
                    .expect("validated shape");
                (shape, Pose::new(to_parry(b.position), b.angle))
            })
            .chain(
                self.walls
                    .iter()
                    .filter(|w| w.solid)
                    .map(|w| (w.shape.clone(), w.pose)),
            )
            .collect();
        let inside: Vec<Vec2> = self
            .fluid
            .pos
            .iter()
            .copied()
            .filter(|&p| {
                shapes
                    .iter()
                    .any(|(s, pose)| s.contains_point(pose, to_parry(p)))
            })
            .collect();
        (inside.len(), inside.first().copied())
    }

    /// The diagnostics of the current state.
    pub fn diagnostics(&self) -> Diagnostics {
        let mut d = Diagnostics::measure(&self.fluid, self.scheme.gravity, self.scheme.dx);
        d.time = self.time;
        d.step = self.step;
        d.dt = self.dt;
        d
    }
}
