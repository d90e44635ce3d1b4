//! Particle storage, struct of arrays: one `Vec` per field, indexed by particle.
//!
//! Fluid particles are kept sorted by neighbour-grid cell (see [`crate::neighbors`]), so the
//! neighbours of a particle are a few contiguous index ranges; [`Fluid::permute`] applies a
//! new order to the state (and, unless they are about to be recomputed, to the rates) at
//! once. `id` keeps each particle's original number across reorders.
//!
//! `fluid.rs` holds the fluid's fields, `boundary.rs` the walls' and bodies' particles and
//! their owners, `reorder.rs` the permutation of both, made of the parallel gathers of
//! `gather.rs`; this file the part length of the cheap element-wise loops and the
//! kernel-gradient correction's accessor, which the passes share.

mod boundary;
mod fluid;
mod gather;
mod reorder;

pub use boundary::{Boundary, Owner, OwnerKind};
pub use fluid::Fluid;
pub use reorder::{Lent, PermuteScratch, Rates};

use crate::math::Mat2;

/// The most particles one rayon job of a cheap element-wise loop gets (a kick, a reorder,
/// the pressures, the step's scan: a few ns a particle), so that a large fluid's loops
/// still balance between the threads.
pub const CHEAP_MAX_PART: usize = 4096;

/// The fewest: waking the second worker and joining it costs a few µs, more than such a
/// loop over a few hundred particles.
const CHEAP_MIN_PART: usize = 512;

/// The part length of a cheap element-wise loop over `n` particles: `n` split evenly over
/// the threads, within [`CHEAP_MIN_PART`, `CHEAP_MAX_PART`]. A small fluid (1682 particles
/// on two threads) splits in two halves, the halves the pair passes share out: each core
/// then writes the particles it reads in the passes, which stay in its own cache. Kept on
/// one thread, the loops run slower on two threads than on one, fetching the other core's
/// half. The result of an element-wise loop does not depend on its split.
pub fn cheap_part(n: usize) -> usize {
    n.div_ceil(rayon::current_num_threads())
        .clamp(CHEAP_MIN_PART, CHEAP_MAX_PART)
}

/// `L_i` of particle `i`: the identity when the kernel-gradient correction is off.
#[inline(always)]
pub fn correction(grad_corr: &[Mat2], i: usize) -> Mat2 {
    grad_corr.get(i).copied().unwrap_or_else(Mat2::identity)
}
