//! The conservation equations of `physics.md`, one physical term per file.
//!
//! Each file holds the pair (or per-particle) formula of one term as a small `#[inline]`
//! function with its equation number; the neighbour loops that sum them live in
//! [`crate::scheme`], so a term is written once and the loops stay free of options.

pub mod artificial_viscosity;
pub mod continuity;
pub mod density_diffusion;
pub mod energy;
pub mod eos;
pub mod heat_conduction;
pub mod momentum;
pub mod morris_viscosity;
pub mod strain_rate;
pub mod summation;
