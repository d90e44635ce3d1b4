//! Coupling of the fluid with rigid bodies, behind a small interface so that fluid-only
//! cases never touch rapier.
//!
//! Each step the coupling first moves its bodies' boundary particles to the bodies' poses
//! and velocities (`update_boundaries`), and after the force pass receives the fluid's
//! forces on them (`transmit_forces`). [`NoBodies`] is the fluid-only version.

use crate::particles::{Boundary, Fluid};

/// What the time loop asks of the rigid bodies.
pub trait Coupling: Send {
    /// Moves body boundary particles to the bodies' current poses and velocities.
    /// Returns true when any boundary particle moved (the boundary grid is then rebuilt).
    fn update_boundaries(&mut self, boundary: &mut Boundary) -> bool;
    /// Hands the fluid's forces on the bodies to the rigid solver and advances it by `dt`.
    fn transmit_forces(&mut self, fluid: &Fluid, boundary: &Boundary, dt: f64);
}

/// No rigid bodies: fixed walls only.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoBodies;

impl Coupling for NoBodies {
    fn update_boundaries(&mut self, _boundary: &mut Boundary) -> bool {
        false
    }
    fn transmit_forces(&mut self, _fluid: &Fluid, _boundary: &Boundary, _dt: f64) {}
}
