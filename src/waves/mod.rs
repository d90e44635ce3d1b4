//! Waves: the theory of regular waves, and the wavemakers that make them.

pub mod analysis;
pub mod signal;
pub mod theory;
pub mod wavemaker;

pub use theory::RegularWave;
pub use wavemaker::Paddle;
