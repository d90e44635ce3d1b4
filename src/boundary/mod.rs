//! Boundaries: walls and bodies sampled into boundary particles, and all the wall physics
//! the fluid feels: the dummy particles' state ([`extrapolation`]) and their terms in the
//! fluid's equations with the backstop ([`dummy_terms`]), the repulsive force
//! ([`repulsive`]), the sum of either over a particle's wall neighbours
//! ([`wall_acceleration`]) and the fluid's force on every boundary particle
//! ([`reactions`]).

pub mod dummy;
pub mod dummy_terms;
pub mod extrapolation;
pub mod reactions;
pub mod repulsive;
pub mod sampling;
pub mod wall_acceleration;

pub use dummy::{Adami2012Sums, Adami2012SumsLanes};
pub use repulsive::{RepulsiveForce, RepulsiveWall};

use serde::{Deserialize, Serialize};

/// The wall model of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryModel {
    /// One line of repulsive particles at dx/2 (Monaghan & Kos 1999), the paper's.
    #[default]
    MonaghanKos,
    /// Layers of dummy particles with extrapolated pressure (Adami et al. 2012).
    Adami,
}
