//! Cell-linked-list neighbour search on a uniform grid of cell size ≥ kernel support.
//!
//! Particles are sorted by cell (row-major, counting sort, stable), so the 3 × 3 block of
//! cells around a particle is three contiguous index ranges: cells `(cx-1..=cx+1, cy+d)` are
//! adjacent in row-major order. On a bounded axis the grid has one empty ring of padding
//! cells, so the ranges never wrap. On a periodic axis the cells tile the period exactly
//! and wrap: a row that crosses the seam is split in two ranges, and the far piece comes
//! with the shift (±period) that maps its particles to their image nearest the centre, so
//! the pair loops never test for periodicity. At most 6 ranges (3 rows × 2 pieces).
//!
//! [`grid`] holds the grid (its axes, the cell of a point, the ranges of a cell block),
//! [`index`] the cell-sorted index of the particles and its parallel counting sort,
//! [`iter`] the walk over a particle's neighbours within the support that every pair pass
//! is built on, and [`runs`] the walk of eight consecutive particles at once of the
//! mixed-precision passes.

pub mod grid;
pub mod index;
pub mod iter;
pub mod runs;

pub use grid::{CellGrid, NeighbourRanges};
pub use index::CellIndex;

/// Deterministic uniform numbers in [0, 1) (an LCG), for the tests' scrambled clouds.
#[cfg(test)]
fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}
