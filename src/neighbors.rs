//! Cell-linked-list neighbour search on a uniform grid of cell size ≥ kernel support.
//!
//! Particles are sorted by cell (row-major, counting sort, stable), so the 3 × 3 block of
//! cells around a particle is three contiguous index ranges: cells `(cx-1..=cx+1, cy+d)` are
//! adjacent in row-major order. On a bounded axis the grid has one empty ring of padding
//! cells, so the ranges never wrap. On a periodic axis the cells tile the period exactly
//! and wrap: a row that crosses the seam is split in two ranges, and the far piece comes
//! with the shift (±period) that maps its particles to their image nearest the centre, so
//! the pair loops never test for periodicity. At most 6 ranges (3 rows × 2 pieces).

pub mod iter;
pub mod runs;

use crate::math::Vec2;
use crate::particles::{CHEAP_MAX_PART, cheap_part};
use rayon::prelude::*;
use std::ops::Range;

/// One axis of the grid.
#[derive(Debug, Clone, Copy)]
struct Axis {
    origin: f64,
    inv_cell: f64,
    /// Cells, padding included on a bounded axis.
    n: usize,
    /// The period (m) on a periodic axis.
    period: Option<f64>,
}

impl Axis {
    fn bounded(min: f64, max: f64, cell: f64) -> Self {
        let n = ((max - min) / cell).ceil().max(1.0) as usize + 2;
        Self {
            origin: min - cell,
            inv_cell: 1.0 / cell,
            n,
            period: None,
        }
    }

    /// A periodic axis over `[min, max)`: `floor(period / cell)` cells (at least 3, which
    /// the case validation guarantees), each at least `cell` wide.
    fn periodic(min: f64, max: f64, cell: f64) -> Self {
        let period = max - min;
        let n = ((period / cell).floor() as usize).max(3);
        Self {
            origin: min,
            inv_cell: n as f64 / period,
            n,
            period: Some(period),
        }
    }

    #[inline(always)]
    fn coord(&self, x: f64) -> usize {
        let f = ((x - self.origin) * self.inv_cell).floor();
        match self.period {
            None => (f.max(1.0) as usize).min(self.n - 2),
            Some(_) => (f.max(0.0) as usize).min(self.n - 1),
        }
    }
}

/// The uniform cell grid over the simulation domain.
#[derive(Debug, Clone)]
pub struct CellGrid {
    x: Axis,
    y: Axis,
}

/// The index ranges (and their periodic shifts) of a 3 × 3 cell block.
#[derive(Debug, Clone, Copy)]
pub struct NeighbourRanges {
    ranges: [(u32, u32, Vec2); 6],
    len: usize,
}

impl NeighbourRanges {
    #[inline(always)]
    fn push(&mut self, start: u32, end: u32, shift: Vec2) {
        if end > start {
            self.ranges[self.len] = (start, end, shift);
            self.len += 1;
        }
    }
}

impl IntoIterator for NeighbourRanges {
    type Item = (Range<usize>, Vec2);
    type IntoIter = std::iter::Map<
        std::iter::Take<std::array::IntoIter<(u32, u32, Vec2), 6>>,
        fn((u32, u32, Vec2)) -> (Range<usize>, Vec2),
    >;
    /// `(range, shift)`: the particles `j` in `range` are neighbours of a point `p` through
    /// `x_pj = (p + shift) - x_j` (the shift is zero except across a periodic seam).
    #[inline(always)]
    fn into_iter(self) -> Self::IntoIter {
        self.ranges
            .into_iter()
            .take(self.len)
            .map(|(a, b, s)| (a as usize..b as usize, s))
    }
}

impl CellGrid {
    /// The most cells a grid may have: cell indices, and the slots the sort keeps a cell
    /// for the fluid and for the boundary, are `u32`s (whose last values the sort uses as
    /// its past-the-end cells). Memory may bound it lower (`Simulation::new`).
    pub const MAX_CELLS: f64 = (u32::MAX - 2) as f64;

    /// Bytes the sorts keep a cell: a `u32` slot for the fluid's and one for the
    /// boundary's.
    pub const BYTES_PER_CELL: f64 = 8.0;

    /// How many cells [`CellGrid::new`] would make over `[min, max]` with cells of size
    /// `cell` (padding included), as a float, so that a domain far too large for the
    /// neighbour search can be refused before anything is allocated (an infinite or NaN
    /// extent gives an infinite or NaN count).
    pub fn cells_needed(min: Vec2, max: Vec2, cell: f64) -> f64 {
        let axis = |a: usize| ((max[a] - min[a]) / cell).ceil().max(1.0) + 2.0;
        axis(0) * axis(1)
    }

    /// A grid covering `[min, max]` with cells of size `cell` plus one ring of padding
    /// cells; `periodic[axis] = Some((lo, hi))` makes that axis periodic over `[lo, hi)`.
    pub fn new(min: Vec2, max: Vec2, cell: f64, periodic: [Option<(f64, f64)>; 2]) -> Self {
        let axis = |a: usize| match periodic[a] {
            Some((lo, hi)) => Axis::periodic(lo, hi, cell),
            None => Axis::bounded(min[a], max[a], cell),
        };
        Self {
            x: axis(0),
            y: axis(1),
        }
    }

    /// Number of cells, padding included.
    pub fn cell_count(&self) -> usize {
        self.x.n * self.y.n
    }

    /// Cell coordinates of a point, clamped into the interior cells (callers reject points
    /// outside the domain, and wrap periodic coordinates, before relying on neighbour
    /// completeness).
    #[inline(always)]
    pub fn coords(&self, p: Vec2) -> (usize, usize) {
        (self.x.coord(p.x), self.y.coord(p.y))
    }

    /// Row-major cell index of a point.
    #[inline(always)]
    pub fn cell(&self, p: Vec2) -> usize {
        let (cx, cy) = self.coords(p);
        cy * self.x.n + cx
    }

    /// `cells[k] = self.cell(pos[k])` for every point. On a bounded grid without the
    /// per-axis branch of [`CellGrid::coords`], and clamped before the conversion, which
    /// is then to `u32` (to `usize` it has no vector instruction): the loop vectorises,
    /// with the same cells (`floor` gives whole numbers; a NaN coordinate still lands on
    /// coordinate 1 of its axis, as `max` ignores it).
    pub fn cells(&self, pos: &[Vec2], cells: &mut [u32]) {
        let (x, y) = (&self.x, &self.y);
        if x.period.is_some() || y.period.is_some() {
            for (c, &p) in cells.iter_mut().zip(pos) {
                *c = self.cell(p) as u32;
            }
            return;
        }
        let (x_hi, y_hi) = ((x.n - 2) as f64, (y.n - 2) as f64);
        let nx = x.n as u32;
        for (c, &p) in cells.iter_mut().zip(pos) {
            let cx = ((p.x - x.origin) * x.inv_cell).floor().max(1.0).min(x_hi);
            let cy = ((p.y - y.origin) * y.inv_cell).floor().max(1.0).min(y_hi);
            *c = cy as u32 * nx + cx as u32;
        }
    }

    /// The index ranges holding every particle of the 3 × 3 cell block around `p`, given a
    /// [`CellIndex`] built on this grid, each with the shift to add to `p`.
    #[inline(always)]
    pub fn neighbour_ranges(&self, index: &CellIndex, p: Vec2) -> NeighbourRanges {
        let (cx, cy) = self.coords(p);
        let nx = self.x.n;
        let mut out = NeighbourRanges {
            ranges: [(0, 0, Vec2::zeros()); 6],
            len: 0,
        };
        // `st[c]..st[c + 1]` are the particles of cell `c`.
        let st = &index.starts[1..];
        for dy in [-1i64, 0, 1] {
            // The row and its shift in y.
            let (row, sy) = match self.y.period {
                None => ((cy as i64 + dy) as usize, 0.0),
                Some(period) => {
                    let r = cy as i64 + dy;
                    if r < 0 {
                        (self.y.n - 1, period)
                    } else if r >= self.y.n as i64 {
                        (0, -period)
                    } else {
                        (r as usize, 0.0)
                    }
                }
            };
            let base = row * nx;
            match self.x.period {
                None => out.push(st[base + cx - 1], st[base + cx + 2], Vec2::new(0.0, sy)),
                Some(period) => {
                    let lo = cx.saturating_sub(1);
                    let hi = (cx + 1).min(nx - 1);
                    out.push(st[base + lo], st[base + hi + 1], Vec2::new(0.0, sy));
                    if cx == 0 {
                        out.push(st[base + nx - 1], st[base + nx], Vec2::new(period, sy));
                    } else if cx == nx - 1 {
                        out.push(st[base], st[base + 1], Vec2::new(-period, sy));
                    }
                }
            }
        }
        out
    }

    /// The index ranges of the cells `cxa - 1 ..= cxb + 1` of the rows `cy - 1 ..= cy + 1`:
    /// the 3 × 3 blocks of every cell from `(cxa, cy)` to `(cxb, cy)`, merged row by row
    /// into one contiguous range each. Non-periodic grids only (the interior cells have a
    /// ring of cells around them, so no index leaves the grid).
    #[inline(always)]
    pub fn row_block_ranges(
        &self,
        index: &CellIndex,
        cy: usize,
        cxa: usize,
        cxb: usize,
    ) -> [std::ops::Range<usize>; 3] {
        debug_assert!(!self.is_periodic() && cxa <= cxb);
        let st = &index.starts[1..];
        let nx = self.x.n;
        std::array::from_fn(|k| {
            let base = (cy + k - 1) * nx;
            st[base + cxa - 1] as usize..st[base + cxb + 2] as usize
        })
    }

    /// Wraps `p` into the period on each periodic axis.
    #[inline(always)]
    pub fn wrap(&self, p: &mut Vec2) {
        for (a, axis) in [(0, &self.x), (1, &self.y)] {
            if let Some(period) = axis.period {
                let lo = axis.origin;
                if p[a] < lo {
                    p[a] += period;
                } else if p[a] >= lo + period {
                    p[a] -= period;
                }
            }
        }
    }

    /// Whether any axis is periodic.
    pub fn is_periodic(&self) -> bool {
        self.x.period.is_some() || self.y.period.is_some()
    }
}

/// Where each cell's particles start in a cell-sorted array: cell `c` holds
/// `starts[c + 1]..starts[c + 2]`. Slot 0 is always 0 and slot `c + 1` belongs to cell `c`
/// during the sort (it counts the cell's particles, then the prefix sum makes it the end
/// of the cell, then the placement brings it down to the start); the last slot, of a
/// cell past the grid's last, ends up holding the number of particles.
#[derive(Debug, Clone, Default)]
pub struct CellIndex {
    starts: Vec<u32>,
    cells: Vec<u32>,
    perm: Vec<u32>,
}

impl CellIndex {
    /// Sorts `pos` by cell: finds the permutation (new index → old index, [`CellIndex::perm`])
    /// that puts the particles in cell order, and records the cell starts for that order.
    /// Returns whether the permutation moves any particle (it is the identity when none
    /// changed its place: still water, or a body that moved no particle to another cell,
    /// and the reorder by it can be skipped). Stable, so the result depends on positions
    /// only (not on the thread count). Reuses its buffers (no allocation once warmed up).
    ///
    /// A counting sort with no per-cell cursor (on a 1 M particle dam break the grid
    /// covers the whole domain, 3 M cells, and each array over the cells is 12 MB): the
    /// cells of the particles are found in parallel, `starts[c + 1]` then counts the
    /// particles of cell `c`, the prefix sum makes it the end of cell `c`, and placing the
    /// particles in reverse order, each at `--starts[c + 1]`, leaves it at the start of
    /// cell `c`, with the order within a cell that of the particles.
    ///
    /// The counts and the placement run in two parts at once on two or more threads: the
    /// cells below the cell of the middle particle, and the rest. Each part owns its
    /// cells' slots of `starts` and its stretch of the permutation (the particles of the
    /// cells below it come first), so the parts write nothing in common; each scans all
    /// the particles but skips, with one vectorised test, a block with none of its cells
    /// (the particles are still almost in cell order, so nearly every block of the other
    /// part's half).
    pub fn sort(&mut self, grid: &CellGrid, pos: &[Vec2]) -> bool {
        let two = rayon::current_num_threads() > 1 && pos.len() >= 2 * CHEAP_MAX_PART;
        self.sort_in_parts(grid, pos, two)
    }

    /// [`CellIndex::sort`] in two parts (`two`) or one: the same result.
    fn sort_in_parts(&mut self, grid: &CellGrid, pos: &[Vec2], two: bool) -> bool {
        let n = pos.len();
        let ncell = grid.cell_count();
        // A plain loop a block (rayon's collect costs ~12 instructions an element); the
        // resize writes nothing when the buffer already has this length (it comes back
        // from the reorder of the particles' ids with it).
        self.cells.resize(n, 0);
        let part = cheap_part(n);
        self.cells
            .par_chunks_mut(part)
            .zip(pos.par_chunks(part))
            .for_each(|(cells, pos)| grid.cells(pos, cells));
        // Slot `c + 1` of `starts` belongs to cell `c`, for the cells 0..=ncell (cell
        // `ncell` is empty: its slot ends up holding `n`); slot 0 is always 0.
        self.starts.resize(ncell + 2, 0);
        self.starts[0] = 0;
        // The parts' cell bounds are u32s (as the cells are).
        debug_assert!(ncell < u32::MAX as usize);
        self.perm.resize(n, 0);
        let cells = &self.cells[..];
        let slots = &mut self.starts[1..];
        let moved = if !two || n == 0 {
            let count = count_part(cells, 0, slots);
            place_part(cells, 0, 0, count, slots, &mut self.perm)
        } else {
            // The cell of the middle particle splits the cells (and so the particles)
            // about in half.
            let mid = cells[n / 2] as usize;
            let (low, high) = slots.split_at_mut(mid);
            let (n_low, n_high) = rayon::join(
                || count_part(cells, 0, low),
                || count_part(cells, mid, high),
            );
            let (perm_low, perm_high) = self.perm.split_at_mut(n_low.0);
            let (a, b) = rayon::join(
                || place_part(cells, 0, 0, n_low, low, perm_low),
                || place_part(cells, mid, n_low.0, n_high, high, perm_high),
            );
            a || b
        };
        debug_assert_eq!(self.starts[ncell + 1] as usize, n);
        moved
    }

    /// The permutation of the last sort (new index → old index).
    pub fn perm(&self) -> &[u32] {
        &self.perm
    }

    /// The permutation of the last sort, and the particles' cells buffer, which the sort
    /// no longer needs, lent as u32 scratch (for the reorder of the particles' ids).
    pub fn perm_and_scratch(&mut self) -> (&[u32], &mut Vec<u32>) {
        (&self.perm, &mut self.cells)
    }

    /// The cells buffer lent as u32 scratch (see [`CellIndex::perm_and_scratch`]); the
    /// next sort refills it.
    pub fn scratch(&mut self) -> &mut Vec<u32> {
        &mut self.cells
    }
}

/// Particles a block of [`for_each_run`]'s scan: a block with none of the part's cells is
/// skipped after one vectorised test.
const SCAN_BLOCK: usize = 64;

/// Whether any of `cells` is in `lo..hi`.
#[inline(always)]
fn any_in(cells: &[u32], lo: u32, hi: u32) -> bool {
    // Wrapping: `c - lo < hi - lo` is `lo <= c < hi` in one unsigned test, which
    // vectorises as a minimum over the block.
    let width = hi.wrapping_sub(lo);
    cells
        .iter()
        .map(|&c| c.wrapping_sub(lo))
        .min()
        .is_some_and(|m| m < width)
}

/// Calls `f(k, start, len)` for each run of particles `start..start + len` in one cell
/// `first + k` of the part's cells `first..first + width`, in index order, or from the
/// last run back when `REV`. Most stretches of particles share a cell (they are still in
/// the last sort's order), so the sort counts and places a run at a time: where it did so
/// a particle at a time, the particles of one cell formed a chain of dependent stores and
/// loads through their cell's count.
#[inline(always)]
fn for_each_run<const REV: bool>(
    cells: &[u32],
    first: usize,
    width: usize,
    mut f: impl FnMut(usize, usize, usize),
) {
    let (lo, hi) = (first as u32, (first + width) as u32);
    let mut block = |b: usize| {
        let start = b * SCAN_BLOCK;
        let chunk = &cells[start..(start + SCAN_BLOCK).min(cells.len())];
        if !any_in(chunk, lo, hi) {
            return;
        }
        let mut run = |run_start: usize, run: &[u32]| {
            let k = (run[0] as usize).wrapping_sub(first);
            if k < width {
                f(k, run_start, run.len());
            }
        };
        let runs = chunk.chunk_by(|a, b| a == b);
        if REV {
            let mut end = start + chunk.len();
            for r in runs.rev() {
                end -= r.len();
                run(end, r);
            }
        } else {
            let mut at = start;
            for r in runs {
                run(at, r);
                at += r.len();
            }
        }
    };
    let blocks = cells.len().div_ceil(SCAN_BLOCK);
    if REV {
        (0..blocks).rev().for_each(&mut block);
    } else {
        (0..blocks).for_each(&mut block);
    }
}

/// The part of the counting sort of the cells `first..first + slots.len()`: fills `slots`
/// (slot `k` for cell `first + k`) with the number of particles in each, and returns how
/// many particles the part holds and its lowest and highest occupied cell (relative to
/// `first`; `lo > hi` when it holds none).
fn count_part(cells: &[u32], first: usize, slots: &mut [u32]) -> (usize, usize, usize) {
    slots.fill(0);
    let (mut count, mut lo, mut hi) = (0, usize::MAX, 0);
    for_each_run::<false>(cells, first, slots.len(), |k, _, len| {
        slots[k] += len as u32;
        count += len;
        lo = lo.min(k);
        hi = hi.max(k);
    });
    (count, lo, hi)
}

/// The rest of the part's sort: the prefix sum of `slots` from `base` (the particles of
/// the cells below the part), then the placement of the part's particles, the last run
/// first, each at the end of what is left of its cell, into `perm` (the permutation's
/// entries `base..base + perm.len()`). `counted` is [`count_part`]'s result. Returns
/// whether any particle of the part moved.
fn place_part(
    cells: &[u32],
    first: usize,
    base: usize,
    counted: (usize, usize, usize),
    slots: &mut [u32],
    perm: &mut [u32],
) -> bool {
    let (count, lo, hi) = counted;
    let base32 = base as u32;
    if lo > hi {
        slots.fill(base32);
        return false;
    }
    // The occupied cells are a small part of the grid (a dam break's tank and the air
    // above it: 3 cells a particle at 20 k), so the prefix sum runs over the occupied
    // span only, with its sum in a register.
    slots[..lo].fill(base32);
    let mut sum = base32;
    for s in &mut slots[lo..=hi] {
        sum += *s;
        *s = sum;
    }
    slots[hi + 1..].fill(sum);
    debug_assert_eq!(sum as usize, base + count);
    let mut moved = false;
    let width = slots.len();
    for_each_run::<true>(cells, first, width, |k, start, len| {
        slots[k] -= len as u32;
        let at = (slots[k] - base32) as usize;
        moved |= at + base != start;
        for (j, p) in perm[at..at + len].iter_mut().enumerate() {
            *p = (start + j) as u32;
        }
    });
    moved
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic uniform numbers in [0, 1) (an LCG), for scrambled clouds.
    fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Every pair within the support is found exactly once, with the minimum-image
    /// separation, on grids periodic in x, y, both or neither.
    #[test]
    fn ranges_find_every_pair_once_with_minimum_image() {
        let (lo, hi, support) = (Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.7), 0.11);
        // A scrambled cloud, positions in [lo, hi).
        let mut rnd = uniform(12345);
        let pos: Vec<Vec2> = (0..600)
            .map(|_| Vec2::new(rnd() * 1.0, rnd() * 0.7))
            .collect();
        for periodic in [[false, false], [true, false], [false, true], [true, true]] {
            let axes = [
                periodic[0].then_some((0.0, 1.0)),
                periodic[1].then_some((0.0, 0.7)),
            ];
            let grid = CellGrid::new(lo, hi, support, axes);
            let mut index = CellIndex::default();
            index.sort(&grid, &pos);
            let perm = index.perm().to_vec();
            let sorted: Vec<Vec2> = perm.iter().map(|&k| pos[k as usize]).collect();
            let image = |mut d: Vec2| {
                for (a, p) in [(0, 1.0), (1, 0.7)] {
                    if periodic[a] {
                        d[a] -= p * (d[a] / p).round();
                    }
                }
                d
            };
            for (i, &xi) in sorted.iter().enumerate() {
                let mut found: Vec<(usize, Vec2)> = Vec::new();
                for (range, shift) in grid.neighbour_ranges(&index, xi) {
                    for j in range {
                        let d = xi + shift - sorted[j];
                        if d.norm() < support {
                            found.push((j, d));
                        }
                    }
                }
                found.sort_by_key(|p| p.0);
                let brute: Vec<(usize, Vec2)> = (0..sorted.len())
                    .map(|j| (j, image(xi - sorted[j])))
                    .filter(|p| p.1.norm() < support)
                    .collect();
                assert_eq!(
                    found.len(),
                    brute.len(),
                    "particle {i}, periodic {periodic:?}"
                );
                for (f, b) in found.iter().zip(&brute) {
                    assert_eq!(f.0, b.0);
                    assert!((f.1 - b.1).norm() < 1e-12);
                }
            }
        }
    }

    /// The vectorised cells of a bounded grid are [`CellGrid::cell`]'s, for points inside,
    /// on the cell edges, outside on every side (clamped into the interior cells) and NaN;
    /// a periodic grid takes `cell`'s own loop.
    #[test]
    fn cells_of_many_points_are_those_of_each() {
        let bounded = CellGrid::new(Vec2::new(-0.5, 0.0), Vec2::new(1.0, 2.0), 0.1, [None, None]);
        let periodic = CellGrid::new(
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 1.0),
            0.1,
            [Some((0.0, 1.0)), None],
        );
        let mut rnd = uniform(24680);
        let mut pos: Vec<Vec2> = (0..2000)
            .map(|_| Vec2::new(4.0 * rnd() - 2.0, 5.0 * rnd() - 1.5))
            .collect();
        pos.extend((0..=20).map(|k| Vec2::new(-0.5 + 0.1 * k as f64, 0.1 * k as f64)));
        pos.extend([
            Vec2::new(f64::NAN, 0.5),
            Vec2::new(0.5, f64::NAN),
            Vec2::new(f64::INFINITY, f64::NEG_INFINITY),
            Vec2::new(f64::NEG_INFINITY, f64::INFINITY),
            Vec2::new(-1e30, 1e30),
        ]);
        for grid in [bounded, periodic] {
            let mut cells = vec![u32::MAX; pos.len()];
            grid.cells(&pos, &mut cells);
            for (p, &c) in pos.iter().zip(&cells) {
                assert_eq!(c as usize, grid.cell(*p), "{p:?}");
            }
        }
    }

    /// The sort in two parts gives the one-part sort's permutation and cell starts, which
    /// are the stable order by cell: for a scrambled cloud, the same cloud almost in cell
    /// order (sorted, then a few particles moved to far cells, as between two steps),
    /// clouds whose middle particle is in the first or the last occupied cell, no particle
    /// and one, and on a periodic grid (where the first and last cells are occupied) with
    /// particles at the seams. Each index is reused from cloud to cloud, larger to
    /// smaller, so stale counts or permutation entries would show.
    #[test]
    fn two_part_sort_equals_one_part_sort() {
        let bounded = CellGrid::new(Vec2::new(0.0, 0.0), Vec2::new(1.0, 1.0), 0.05, [None, None]);
        let periodic = CellGrid::new(
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 1.0),
            0.05,
            [Some((0.0, 1.0)), Some((0.0, 1.0))],
        );
        let mut rnd = uniform(987654321);
        let scrambled: Vec<Vec2> = (0..3000).map(|_| Vec2::new(rnd(), rnd())).collect();
        let mut index = CellIndex::default();
        index.sort_in_parts(&bounded, &scrambled, false);
        let perm = index.perm().to_vec();
        let mut nearly: Vec<Vec2> = perm.iter().map(|&k| scrambled[k as usize]).collect();
        for k in (0..nearly.len()).step_by(97) {
            nearly[k] = Vec2::new(rnd(), rnd());
        }
        let mut corner = |x: f64, y: f64| -> Vec<Vec2> {
            (0..500)
                .map(|k| {
                    if k < 300 {
                        Vec2::new(x, y)
                    } else {
                        Vec2::new(0.5 + 0.4 * rnd(), 0.5 + 0.4 * rnd())
                    }
                })
                .collect()
        };
        let (low, high) = (corner(0.01, 0.01), corner(0.99, 0.99));
        // At the seams of the periodic grid: its first and last cells, both axes.
        let seams: Vec<Vec2> = (0..400)
            .map(|k| {
                let e = 1e-3 * (k % 7) as f64;
                match k % 4 {
                    0 => Vec2::new(e, 0.5),
                    1 => Vec2::new(1.0 - e - 1e-9, 0.5),
                    2 => Vec2::new(0.3, e),
                    _ => Vec2::new(0.7, 1.0 - e - 1e-9),
                }
            })
            .collect();
        let scrambled_copy = scrambled.clone();
        let clouds = [
            (&bounded, scrambled),
            (&bounded, nearly),
            (&bounded, low),
            (&bounded, high),
            (&bounded, vec![Vec2::new(0.5, 0.5)]),
            (&bounded, Vec::new()),
            (&periodic, scrambled_copy),
            (&periodic, seams),
            (&periodic, Vec::new()),
        ];
        let mut one = CellIndex::default();
        let mut two = CellIndex::default();
        for (grid, cloud) in clouds {
            let m1 = one.sort_in_parts(grid, &cloud, false);
            let m2 = two.sort_in_parts(grid, &cloud, true);
            let (p1, p2) = (one.perm().to_vec(), two.perm().to_vec());
            assert_eq!(p1, p2);
            assert_eq!(one.starts, two.starts);
            // The stable order by cell, and each cell's start.
            let mut expected: Vec<u32> = (0..cloud.len() as u32).collect();
            expected.sort_by_key(|&i| grid.cell(cloud[i as usize]));
            assert_eq!(p1, expected);
            let n = grid.cell_count();
            assert_eq!(two.starts.len(), n + 2);
            assert_eq!(two.starts[0], 0);
            for c in 0..n {
                let count = cloud.iter().filter(|&&p| grid.cell(p) == c).count();
                let (a, b) = (two.starts[c + 1], two.starts[c + 2]);
                assert_eq!((b - a) as usize, count, "cell {c}");
            }
            assert_eq!(two.starts[n + 1] as usize, cloud.len());
            // "Moved": exactly when the permutation is not the identity; sorting the
            // sorted cloud again moves nothing, in both modes.
            let identity = p1.iter().enumerate().all(|(i, &k)| k as usize == i);
            assert_eq!(m1, !identity);
            assert_eq!(m2, !identity);
            let sorted: Vec<Vec2> = p1.iter().map(|&k| cloud[k as usize]).collect();
            assert!(!one.sort_in_parts(grid, &sorted, false));
            assert!(!two.sort_in_parts(grid, &sorted, true));
        }
    }

    /// The sort's cell starts equal the full prefix sum of the per-cell counts (the sort
    /// sums over the occupied span only): for no particle, one, and a few in far apart
    /// cells of a large grid, with the permutation stable.
    #[test]
    fn cell_starts_are_the_full_prefix_sum() {
        let grid = CellGrid::new(
            Vec2::new(0.0, 0.0),
            Vec2::new(10.0, 10.0),
            0.1,
            [None, None],
        );
        let clouds: [&[(f64, f64)]; 4] = [
            &[],
            &[(5.0, 5.0)],
            &[
                (9.95, 9.95),
                (0.01, 0.01),
                (5.0, 0.02),
                (0.01, 0.015),
                (9.9, 0.1),
            ],
            &[(3.33, 7.77), (3.33, 7.77), (3.331, 7.771)],
        ];
        for cloud in clouds {
            let pos: Vec<Vec2> = cloud.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
            let mut index = CellIndex::default();
            index.sort(&grid, &pos);
            let perm = index.perm().to_vec();
            let n = grid.cell_count();
            let mut counts = vec![0u32; n];
            for p in &pos {
                counts[grid.cell(*p)] += 1;
            }
            let mut end = 0;
            for (c, &count) in counts.iter().enumerate() {
                assert_eq!(index.starts[c + 1], end, "start of cell {c}");
                end += count;
                let cell: Vec<u32> = (index.starts[c + 1]..index.starts[c + 2])
                    .map(|k| perm[k as usize])
                    .collect();
                let expected: Vec<u32> = (0..pos.len() as u32)
                    .filter(|&i| grid.cell(pos[i as usize]) == c)
                    .collect();
                assert_eq!(cell, expected, "particles of cell {c}");
            }
            assert_eq!(index.starts[n + 1] as usize, pos.len());
        }
    }
}
