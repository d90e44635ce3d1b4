//! Boundaries: walls and bodies as lines of repulsive boundary particles.

pub mod dummy;
pub mod repulsive;
pub mod sampling;

pub use dummy::{Adami2012Sums, Adami2012SumsLanes};
pub use repulsive::MonaghanKos1999;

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
