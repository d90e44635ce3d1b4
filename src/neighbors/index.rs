//! The cell-sorted index of the particles: the stable counting sort by cell (in two parts
//! at once on two or more threads), its permutation and the start of each cell.

use super::CellGrid;
use crate::math::Vec2;
use crate::particles::{CHEAP_MAX_PART, cheap_part};
use rayon::prelude::*;

/// Where each cell's particles start in a cell-sorted array: cell `c` holds
/// `starts[c + 1]..starts[c + 2]`. Slot 0 is always 0 and slot `c + 1` belongs to cell `c`
/// during the sort (it counts the cell's particles, then the prefix sum makes it the end
/// of the cell, then the placement brings it down to the start); the last slot, of a
/// cell past the grid's last, ends up holding the number of particles.
#[derive(Debug, Clone, Default)]
pub struct CellIndex {
    /// Read by the grid's range queries.
    pub(super) starts: Vec<u32>,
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
        // A plain loop a block (rayon's collect costs several instructions an element); the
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
/// the last sort's order), so the sort counts and places a run at a time: a particle at a
/// time, the particles of one cell would form a chain of dependent stores and loads
/// through their cell's count.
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
    use crate::neighbors::uniform;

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
