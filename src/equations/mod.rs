//! The equations of the model (docs/physics.md), one physical term per file.
//!
//! Each file holds the pair (or per-particle) formula of one term as a small `#[inline]`
//! function with its equation number; the neighbour loops that sum them are the passes
//! ([`crate::passes`], and the walls' in [`crate::boundary`]). A formula that both the `f64`
//! and the mixed-precision passes use is written once, generic over [`crate::math::Real`].

pub mod anti_clumping;
pub mod artificial_viscosity;
pub mod continuity;
pub mod density_diffusion;
pub mod energy;
pub mod eos;
pub mod heat_conduction;
pub mod momentum;
pub mod morris_viscosity;
pub mod pair_acceleration;
pub mod strain_rate;
pub mod summation;
pub mod transport_velocity;

#[cfg(test)]
mod lanes_tests;
