//! The damped settling phase of `[settling]`: the fluid relaxes against the walls (and a
//! settling-only gate) before the run's clock starts.

use super::Simulation;
use crate::error::RunError;
use crate::math::Vec2;
use crate::profile::lap;
use crate::scheme::dispatch::Shift;
use std::time::Instant;

impl Simulation {
    /// The damped settling phase of `[settling]` (nothing without it): advances with the
    /// velocities damped, then removes the settling-only walls and restarts the clock and
    /// the step count at zero with the fluid at rest.
    pub fn settle(&mut self) -> Result<(), RunError> {
        self.settle_unless(|| None)
    }

    /// [`Simulation::settle`], stopping with [`RunError::Interrupted`] as soon as
    /// `interrupted()` names a signal (Ctrl-C during a long settling phase), after a whole
    /// settling step (damping included). The simulation is then still settling: its
    /// snapshot is a checkpoint from which this continues the phase, step for step.
    pub fn settle_unless(&mut self, interrupted: impl Fn() -> Option<i32>) -> Result<(), RunError> {
        let Some(spec) = self.case.settling.clone() else {
            return Ok(());
        };
        let tau = spec.damping_time.unwrap_or(spec.duration / 20.0);
        self.bodies_frozen = true;
        while self.time < spec.duration {
            if let Some(signal) = interrupted() {
                // Settling time counts below zero: the run had not started.
                return Err(RunError::Interrupted {
                    time: self.time - spec.duration,
                    step: self.step,
                    signal,
                });
            }
            let dt = self.dt.min(spec.duration - self.time);
            self.advance(dt)?;
            if spec.packing {
                let mut t = Instant::now();
                self.move_by(Shift::Packing);
                lap(&mut t, &mut self.phases.corrections);
            }
            let damp = libm::exp(-dt / tau);
            for v in &mut self.fluid.vel {
                *v *= damp;
            }
        }
        let owners = self.boundary.owners.clone();
        self.boundary
            .retain_owners(|o| !owners[o as usize].settling_only);
        self.sort_boundary();
        for v in &mut self.fluid.vel {
            *v = Vec2::zeros();
        }
        // A lagged viscous stress belongs to the damped settling flow, not to the fluid at
        // rest that starts the run.
        self.fluid.tau.iter_mut().for_each(|t| *t = [0.0; 3]);
        self.time = 0.0;
        self.step = 0;
        self.bodies_frozen = false;
        self.coupling.set_time(0.0);
        self.walls_due = true;
        self.loads.windows.reset();
        self.evaluate();
        self.dt = self.next_dt();
        self.health = crate::health::Health::starting(self.dt);
        Ok(())
    }
}
