//! Walking a particle's neighbours within the kernel support: the tools every pair pass is
//! built on.
//!
//! The candidates of a particle are the contiguous index ranges of its 3 × 3 cell block
//! ([`crate::neighbors::CellGrid::neighbour_ranges`]); these functions screen them by
//! distance without a branch per candidate and hand the hits to the pass, in index order,
//! so every sum has the same order on any thread count.

use crate::math::Vec2;
use crate::neighbors::{CellGrid, CellIndex, NeighbourRanges};

/// The neighbour search state a pass reads.
#[derive(Clone, Copy)]
pub struct Neighbours<'a> {
    /// The grid.
    pub grid: &'a CellGrid,
    /// Fluid particles by cell (the fluid arrays are in this order).
    pub fluid: &'a CellIndex,
    /// Boundary particles by cell (the boundary arrays are in this order).
    pub boundary: &'a CellIndex,
}

/// Calls `f(j, x_ij, r2, r, 1/r)` for every fluid neighbour `j ≠ i` of `x_i` within the support.
/// `r2 > 0` skips the particle itself and any neighbour at exactly the same point, whose
/// pair terms have no direction (∇W = 0 there for both kernels).
#[inline(always)]
pub(crate) fn for_each_fluid_neighbour(
    nb: Neighbours<'_>,
    pos: &[Vec2],
    i: usize,
    support2: f64,
    f: impl FnMut(usize, Vec2, f64, f64, f64),
) {
    for_each_within(
        nb.grid.neighbour_ranges(nb.fluid, pos[i]),
        pos,
        pos[i],
        support2,
        f,
    );
}

/// Candidates are screened in chunks of this many into a stack buffer.
pub(crate) const CHUNK: usize = 64;

/// Calls `f(j, x_pj, r2, r, 1/r)` for every `j` of the ranges with `0 < r2 < support2`, in index
/// order. The distance test runs first over a chunk of candidates without a branch
/// (compacting the hits into a stack buffer), and `f` then runs over the hits alone: about
/// two candidates in three of a 3 × 3 cell block are out of reach, and a per-candidate
/// branch on that is mispredicted often enough to cost more than the pair term itself.
/// The same screening as [`for_each_block`], kept apart on purpose: built on a [`Block`],
/// it would zero and fill the block's x and y arrays, more instructions in the hot rate
/// pass than the block form saves there.
#[inline(always)]
pub(crate) fn for_each_within(
    ranges: NeighbourRanges,
    pos: &[Vec2],
    p: Vec2,
    support2: f64,
    f: impl FnMut(usize, Vec2, f64, f64, f64),
) {
    let mut unused = [0; 3];
    let _ = for_each_within_recording(false, ranges, pos, p, support2, &mut unused, f);
}

/// The hits of a particle's neighbour ranges as bit masks, one `u32` per range (bit `q`:
/// candidate `range.start + q` is within the support), recorded by the rate pass and
/// replayed by the force pass of the same evaluation, which then does not screen the
/// candidates again (the screening is a large share of a pass). 12 bytes a
/// particle; only when the force pass is a pass of its own (see [`crate::scheme::Scheme::fused`]).
pub type RowMasks = [u32; 3];

/// [`for_each_within`], recording the hits in `masks` when `record` (a constant where it
/// is called: the recording is compiled out of the loop without it); false when they do
/// not fit (more than three ranges, on a periodic grid, or more than 32 candidates in one).
#[inline(always)]
pub(crate) fn for_each_within_recording(
    record: bool,
    ranges: NeighbourRanges,
    pos: &[Vec2],
    p: Vec2,
    support2: f64,
    masks: &mut RowMasks,
    mut f: impl FnMut(usize, Vec2, f64, f64, f64),
) -> bool {
    let mut hits = [0u32; CHUNK];
    let mut hit_r2 = [0.0f64; CHUNK];
    let mut fits = true;
    if record {
        *masks = [0; 3];
    }
    for (k, (range, shift)) in ranges.into_iter().enumerate() {
        let xp = p + shift;
        if record && (k >= 3 || range.len() > 32) {
            fits = false;
        }
        let mut mask = 0u32;
        let mut start = range.start;
        while start < range.end {
            let end = (start + CHUNK).min(range.end);
            // Hits are compacted without a branch (`&`, not `&&`).
            let mut n = 0;
            for (j, q) in (start..end).zip(&pos[start..end]) {
                let (dx, dy) = (xp.x - q.x, xp.y - q.y);
                let r2 = dx * dx + dy * dy;
                hits[n] = j as u32;
                hit_r2[n] = r2;
                let hit = (r2 < support2) & (r2 > 0.0);
                n += usize::from(hit);
                if record {
                    mask |= u32::from(hit) << ((j - range.start) & 31);
                }
            }
            for (&j, &r2) in hits[..n].iter().zip(&hit_r2[..n]) {
                let j = j as usize;
                // One square root and one division per pair: r = r² / r.
                let inv_r = 1.0 / r2.sqrt();
                f(j, xp - pos[j], r2, r2 * inv_r, inv_r);
            }
            start = end;
        }
        if record && k < 3 {
            masks[k] = mask;
        }
    }
    fits
}

/// The neighbours of one particle within the support, a block of up to [`CHUNK`] at a time,
/// as arrays over the neighbours: index, `x_ij` and `r²`. A pass gathers the fields it
/// needs into arrays of its own and computes its pair terms over the block in plain
/// element-wise loops, which the compiler vectorises, then sums them in neighbour order
/// (so the result does not depend on the vector width).
pub struct Block {
    /// Neighbours in the block.
    pub n: usize,
    /// Their indices.
    pub j: [u32; CHUNK],
    /// `x_ij` components.
    pub x: [f64; CHUNK],
    /// `y_ij` components.
    pub y: [f64; CHUNK],
    /// `r²`.
    pub r2: [f64; CHUNK],
}

impl Default for Block {
    fn default() -> Self {
        Self {
            n: 0,
            j: [0; CHUNK],
            x: [0.0; CHUNK],
            y: [0.0; CHUNK],
            r2: [0.0; CHUNK],
        }
    }
}

/// Calls `f(block)` for the neighbours `j` of the ranges with `0 < r² < support2`, in
/// index order, in blocks of at most [`CHUNK`] (the hits are compacted without a branch).
#[inline(always)]
pub(crate) fn for_each_block(
    ranges: NeighbourRanges,
    pos: &[Vec2],
    p: Vec2,
    support2: f64,
    b: &mut Block,
    mut f: impl FnMut(&Block),
) {
    b.n = 0;
    for (range, shift) in ranges {
        let xp = p + shift;
        let mut start = range.start;
        while start < range.end {
            if b.n == CHUNK {
                f(b);
                b.n = 0;
            }
            // At most as many hits as candidates: never more than the room left.
            let end = (start + (CHUNK - b.n)).min(range.end);
            for (j, q) in (start..end).zip(&pos[start..end]) {
                let (dx, dy) = (xp.x - q.x, xp.y - q.y);
                let r2 = dx * dx + dy * dy;
                let n = b.n.min(CHUNK - 1);
                b.j[n] = j as u32;
                b.x[n] = dx;
                b.y[n] = dy;
                b.r2[n] = r2;
                b.n += usize::from((r2 < support2) & (r2 > 0.0));
            }
            start = end;
        }
    }
    if b.n > 0 {
        f(b);
    }
}

/// [`for_each_block`] for the hits recorded in `masks` (valid ones): the same neighbours,
/// `x_ij` and `r²` in the same order, without screening the candidates.
#[inline(always)]
pub(crate) fn for_each_block_masked(
    ranges: NeighbourRanges,
    masks: [u32; 3],
    pos: &[Vec2],
    p: Vec2,
    b: &mut Block,
    mut f: impl FnMut(&Block),
) {
    b.n = 0;
    for ((range, shift), mut m) in ranges.into_iter().zip(masks) {
        let xp = p + shift;
        while m != 0 {
            let j = range.start + m.trailing_zeros() as usize;
            m &= m - 1;
            let q = pos[j];
            let (dx, dy) = (xp.x - q.x, xp.y - q.y);
            let n = b.n.min(CHUNK - 1);
            (b.j[n], b.x[n], b.y[n], b.r2[n]) = (j as u32, dx, dy, dx * dx + dy * dy);
            b.n = n + 1;
            if b.n == CHUNK {
                f(b);
                b.n = 0;
            }
        }
    }
    if b.n > 0 {
        f(b);
    }
}

/// Per-thread scratch of a block pass: the block and arrays over its neighbours for the
/// gathered fields and the pair terms (each pass names the ones it uses).
pub struct PairScratch {
    pub(crate) block: Block,
    pub(crate) a: [[f64; CHUNK]; 9],
}

impl PairScratch {
    /// A new scratch, on the stack of the rayon job that uses it (`for_each_init` makes
    /// one per job, not per particle): no heap allocation in a step.
    pub(crate) fn new() -> Self {
        Self {
            block: Block::default(),
            a: [[0.0; CHUNK]; 9],
        }
    }
}

/// Calls `f(w, x_pw, r2, r, 1/r)` for every boundary particle `w` within the support of `p`
/// (`x_pw` from the image of `p` nearest `w`, across a periodic seam), as
/// [`for_each_fluid_neighbour`] does for the fluid.
#[inline(always)]
pub(crate) fn for_each_wall_neighbour(
    nb: Neighbours<'_>,
    wall_pos: &[Vec2],
    p: Vec2,
    support2: f64,
    f: impl FnMut(usize, Vec2, f64, f64, f64),
) {
    for_each_within(
        nb.grid.neighbour_ranges(nb.boundary, p),
        wall_pos,
        p,
        support2,
        f,
    );
}
