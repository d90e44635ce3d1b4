//! The simulation's side of the health monitor: the measurements after each step and at
//! output times, held to the run's [`crate::health::HealthPlan`].

use super::Simulation;
use crate::health::scan::HealthScan;
use crate::health::{HealthPlan, Quantity, pairs};
use crate::neighbors::iter::Neighbours;
use crate::profile::lap;
use std::time::Instant;

impl Simulation {
    /// The monitor's limits for this run.
    pub fn health_plan(&self) -> &HealthPlan {
        &self.health_plan
    }

    /// After a step: wall penetration, density spread, lost particles, time step.
    pub(super) fn watch_step(&mut self) {
        if !self.solids.is_empty() {
            self.coupling.poses(&mut self.poses);
            for (k, &(origin, angle)) in self.poses.iter().enumerate() {
                self.solids.place(k, origin, angle);
            }
        }
        if self.faces.moves() {
            self.coupling.wall_frames(&mut self.frames);
            self.faces.place(&self.frames);
        }
        let scan = HealthScan::of(&self.fluid.pos, &self.fluid.rho, &self.faces, &self.solids);
        let plan = self.health_plan;
        let (t, step, h) = (self.time, self.step, &mut self.health);
        let depth = scan.depth / plan.dx;
        h.penetration(depth, t);
        h.observe(
            Quantity::WallPenetration,
            depth,
            plan.wall_penetration,
            t,
            step,
        );
        let spread = (scan.rho_max / plan.rho0 - 1.0).max(1.0 - scan.rho_min / plan.rho0);
        h.observe(
            Quantity::DensitySpread,
            spread,
            plan.density_spread,
            t,
            step,
        );
        let lost = self.lost as f64;
        h.observe(
            Quantity::EscapedParticles,
            lost,
            plan.escaped_particles,
            t,
            step,
        );
        let fraction = self.dt / h.first_dt;
        h.observe(
            Quantity::TimeStep,
            fraction,
            plan.time_step_fraction,
            t,
            step,
        );
    }

    /// At an output time: the share of the fluid particles in close pairs in the bulk.
    pub fn watch_output(&mut self) {
        let mut t = Instant::now();
        let nb = Neighbours {
            grid: &self.grid,
            fluid: &self.fluid_index,
            boundary: &self.boundary_index,
        };
        let dx = self.health_plan.dx;
        let reach = self.health_plan.pair_distance * dx;
        let support = 2.0 * self.scheme.h;
        // The bulk: at least half the start lattice's neighbours.
        let bulk = pairs::lattice_neighbours(dx, support).div_ceil(2);
        let (share, _) = pairs::close_pairs(nb, &self.fluid.pos, reach, support, bulk);
        let limit = self.health_plan.pair_share;
        let (time, step) = (self.time, self.step);
        self.health
            .observe(Quantity::ClosePairs, share, limit, time, step);
        lap(&mut t, &mut self.phases.health);
    }
}
