//! sphfsi: a 2D weakly compressible SPH solver (the model of the seed paper, stated in
//! `docs/physics.md`) with repulsive or dummy-particle walls, coupled to rapier rigid
//! bodies.
//!
//! The modules follow the pipeline: a case file ([`case`]) is resolved once into an
//! immutable plan ([`scheme::plan`]) and an initial state of particles ([`particles`]); each
//! step sorts them by cell ([`neighbors`]), runs the passes the plan selects
//! ([`scheme::dispatch`]) over the equations ([`equations`], [`kernel`]) and corrections
//! ([`corrections`]), with the walls' terms ([`boundary`]) and the bodies ([`coupling`]),
//! and advances them ([`integrator`]); [`simulation::Simulation`] holds the state and the
//! step, [`run::run`] the time loop and the output ([`output`]). docs/architecture.md
//! walks the whole path.
#![warn(missing_docs)]

pub mod boundary;
pub mod case;
pub mod checkpoint;
pub mod corrections;
pub mod coupling;
pub mod diagnostics;
pub mod equations;
pub mod error;
pub mod health;
pub mod integrator;
pub mod kernel;
pub mod math;
pub mod neighbors;
pub mod output;
pub mod particles;
pub mod passes;
pub mod plot;
pub mod profile;
pub mod render;
pub mod run;
pub mod scheme;
pub mod simulation;
pub mod sweep;
pub mod validation;
pub mod waves;

pub use case::{Case, LoadedCase};
pub use error::{CaseError, RunError};
pub use run::{RunOptions, run};
pub use simulation::Simulation;
