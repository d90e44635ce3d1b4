//! sphfsi: a 2D weakly compressible SPH solver (the model of the seed paper, restated in
//! `physics.md`) with repulsive boundary particles, coupled to rapier rigid bodies.
//!
//! A case file ([`case::Case`]) is resolved once into a [`scheme::Scheme`] and an initial
//! state; [`simulation::Simulation`] advances it; [`run::run`] drives the time loop and the
//! output. See the README's architecture section for the whole path from a case file to a
//! VTK frame.
#![warn(missing_docs)]

pub mod boundary;
pub mod case;
pub mod corrections;
pub mod coupling;
pub mod diagnostics;
pub mod equations;
pub mod error;
pub mod integrator;
pub mod kernel;
pub mod math;
pub mod neighbors;
pub mod output;
pub mod particles;
pub mod passes;
pub mod profile;
pub mod run;
pub mod scheme;
pub mod simulation;
pub mod validation;

pub use case::{Case, LoadedCase};
pub use error::{CaseError, RunError};
pub use run::{RunOptions, run};
pub use simulation::Simulation;
