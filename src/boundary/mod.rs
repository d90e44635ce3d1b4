//! Boundaries: walls and bodies as lines of repulsive boundary particles.

pub mod repulsive;
pub mod sampling;

pub use repulsive::MonaghanKos1999;
