//! Validation: exact solutions and the comparisons `sphfsi validate` and the tests make.

pub mod analytic;

use crate::Simulation;

/// Max over fluid particles of `|u_i - u(y_i, t)|`, the x-velocity against an exact
/// profile across a channel whose lower wall is at `y0`.
pub fn channel_profile_error(sim: &Simulation, y0: f64, exact: impl Fn(f64, f64) -> f64) -> f64 {
    sim.fluid
        .pos
        .iter()
        .zip(&sim.fluid.vel)
        .map(|(p, v)| (v.x - exact(p.y - y0, sim.time)).abs())
        .fold(0.0, f64::max)
}
