//! What a simulation tells about its state without advancing it: fields at points, the
//! bodies, the walls, fluid inside solids, diagnostics; and the re-evaluations that tests
//! and validation use to compare schemes on one state.

use super::Simulation;
use super::loads::{place_references, sum_wall_reactions};
use crate::case::LoadedCase;
use crate::case::{Precision, WallGeometry};
use crate::coupling::{BodyState, WallFrame};
use crate::diagnostics::Diagnostics;
use crate::error::CaseError;
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::passes;
use crate::passes::interpolation::Sample;
use crate::scheme::dispatch::Shift;
use crate::scheme::{Scheme, dispatch};

/// Particle-steps per second assumed by the cost estimates of `sphfsi check` and
/// `sphfsi sweep --plan`: the throughput on a 2-core machine (see the README's
/// Performance: 9-11 M for the dam break on two threads, 4.5 M for the floating box with its
/// dummy walls), the lower one, for every case.
pub const ESTIMATED_RATE: f64 = 4.0e6;

/// The fluid's load on one wall, and where the wall is.
#[derive(Debug, Clone)]
pub struct WallLoad {
    /// Its name in the case.
    pub name: String,
    /// Whether it is a gate removed after settling.
    pub settling_only: bool,
    /// The point the moment is taken about, where it is now (m).
    pub reference: Vec2,
    /// The wall's angle (rad, 0 for a fixed wall).
    pub angle: f64,
    /// The velocity of the reference point (m/s).
    pub velocity: Vec2,
    /// Rate of turn (rad/s).
    pub angular_velocity: f64,
    /// The fluid's force on the wall (N/m).
    pub force: Vec2,
    /// Its moment about `reference` (N·m/m).
    pub moment: f64,
    /// The impulse-averaged force and moment over the output interval (see
    /// [`super::loads`]).
    pub mean: (Vec2, f64),
    /// The force components and the moment of largest magnitude over the interval.
    pub peak: (Vec2, f64),
}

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

    /// The free surface's distance from `origin` along the unit vector `up` (see
    /// [`passes::surface::surface_along`]); `None` where the line is dry.
    pub fn surface_along(&self, origin: Vec2, up: Vec2) -> Option<f64> {
        struct At<'a>(&'a Simulation, Vec2, Vec2);
        impl dispatch::KernelFn<Option<f64>> for At<'_> {
            fn call<K: Kernel>(self, k: K) -> Option<f64> {
                passes::surface::surface_along(k, &self.0.fluid, self.1, self.2)
            }
        }
        dispatch::with_kernel(&self.scheme, At(self, origin, up))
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
        // What the run resolved into the plan beyond the case (Sun's shifting speed, from
        // the initial state) stays.
        let shifting_speed = self.scheme.shifting_speed;
        self.scheme = Scheme::for_run(&loaded)?;
        self.scheme.shifting_speed = shifting_speed;
        self.case = loaded.case;
        Ok(())
    }

    /// The shifts the flow's particle shifting would give every particle now, after a step
    /// of `dt` ending in the last evaluation (call [`Simulation::refresh_rates`] first), in
    /// the particles' current order; the particles do not move. `None` without
    /// `[scheme.shifting]`. For comparing the two precisions' shifts on one state.
    pub fn flow_shifts(&mut self, dt: f64) -> Option<&[Vec2]> {
        let coefficient = self.scheme.shifting?;
        Some(self.shifts(Shift::Flow { coefficient, dt }))
    }

    /// The plan of the scheme this run follows.
    pub fn scheme(&self) -> &Scheme {
        &self.scheme
    }

    /// The bodies' states (empty without bodies).
    pub fn bodies(&self) -> Vec<BodyState> {
        self.coupling.bodies()
    }

    /// Sets the load (force in N/m, torque about the centre of mass in N·m/m) that the
    /// dynamic body `name` takes on top of the fluid's over every following step, until set
    /// again (`(0, 0), 0` removes it). Checkpoints keep it.
    pub fn set_applied_load(&mut self, name: &str, force: Vec2, torque: f64) -> Result<(), String> {
        let Some(k) = self.case.bodies.keys().position(|n| n == name) else {
            let names: Vec<String> = self.case.bodies.keys().map(|n| format!("`{n}`")).collect();
            let names = if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            };
            return Err(format!(
                "no body `{name}` in the case (its bodies: {names})"
            ));
        };
        if !(force.x.is_finite() && force.y.is_finite() && torque.is_finite()) {
            return Err(format!(
                "the load on `{name}` is not finite: ({}, {}), {torque}",
                force.x, force.y
            ));
        }
        if self.coupling.set_applied_load(k, (force, torque)) {
            Ok(())
        } else {
            Err(format!(
                "body `{name}` is not dynamic: a load cannot move it"
            ))
        }
    }

    /// The walls' geometry (at t = 0: a moving wall is there in its own frame).
    pub fn walls(&self) -> &[WallGeometry] {
        &self.walls
    }

    /// The moving walls' frames now, in case order (empty when no wall moves).
    pub fn wall_frames(&self) -> Vec<WallFrame> {
        let mut out = Vec::new();
        self.coupling.wall_frames(&mut out);
        out
    }

    /// The frame of wall `name`, if it moves.
    pub fn wall_frame(&self, name: &str) -> Option<WallFrame> {
        let owner = self.walls.iter().position(|w| w.name == name)? as u32;
        self.wall_frames().into_iter().find(|f| f.owner == owner)
    }

    /// The fluid's load on every wall present (settling-only gates are gone after
    /// settling), in case order, from the reactions of the last evaluation: those of a
    /// step that landed on an output time, or of the initial state. The moment is taken
    /// about the wall's reference point: a moving wall's pivot, otherwise the centre of
    /// its bounding box, carried with the wall.
    pub fn wall_loads(&self) -> Vec<WallLoad> {
        let frames = self.wall_frames();
        let mut refs = Vec::new();
        place_references(&self.loads.local_refs, &frames, &mut refs);
        let mut sums = vec![(Vec2::zeros(), 0.0); refs.len()];
        sum_wall_reactions(&self.boundary, &self.reactions, &refs, &mut sums);
        let mut loads: Vec<WallLoad> = self
            .walls
            .iter()
            .enumerate()
            .map(|(k, w)| {
                let reference = refs[k];
                let (angle, velocity, angular_velocity) =
                    match frames.iter().find(|f| f.owner == k as u32) {
                        Some(f) => (
                            f.state.angle,
                            f.velocity_at(reference),
                            f.state.angular_velocity,
                        ),
                        None => (0.0, Vec2::zeros(), 0.0),
                    };
                let (force, moment) = sums[k];
                let (mean, peak) = self.loads.windows.walls[k].mean_and_peak(force, moment);
                WallLoad {
                    name: w.name.clone(),
                    settling_only: w.settling_only,
                    reference,
                    angle,
                    velocity,
                    angular_velocity,
                    force,
                    moment,
                    mean,
                    peak,
                }
            })
            .collect();
        // Output is written from t = 0, after any settling: the gates are gone by then.
        loads.retain(|l| !l.settling_only);
        loads
    }

    /// Each body's impulse-averaged fluid force and torque over the output interval so
    /// far, and the peaks, in case order (see [`super::loads`]): `(mean, peak)`, each
    /// `(force, torque)`; the sample's own values where the interval is empty (t = 0).
    /// `bodies` are [`Simulation::bodies`] (the caller has them already: they allocate).
    pub fn body_load_windows(&self, bodies: &[BodyState]) -> Vec<((Vec2, f64), (Vec2, f64))> {
        bodies
            .iter()
            .zip(&self.loads.windows.bodies)
            .map(|(b, w)| w.mean_and_peak(b.fluid_force, b.fluid_torque))
            .collect()
    }

    /// Fluid particles inside a body or a solid wall, and the first of them.
    pub fn fluid_inside_solids(&self) -> (usize, Option<Vec2>) {
        use crate::math::to_parry;
        use parry2d_f64::math::Pose;
        let frames = self.wall_frames();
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
                    .enumerate()
                    .filter(|(_, w)| w.solid)
                    .map(|(k, w)| {
                        // A moving wall's shape sits in its frame, which is now elsewhere.
                        let pose = match frames.iter().find(|f| f.owner == k as u32) {
                            Some(f) => Pose::new(to_parry(f.state.origin), f.state.angle) * w.pose,
                            None => w.pose,
                        };
                        (w.shape.clone(), pose)
                    }),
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
        d.escaped_mass = self.escaped_mass;
        d
    }
}
