//! Runs of eight consecutive particles (one per `f32` lane) and their merged cell blocks:
//! the neighbour walk of the mixed-precision passes ([`crate::passes::mixed`] and the
//! lane extrapolation of [`crate::boundary::extrapolation`]).

use crate::math::{F8, V8, Vec2};

/// The eight lanes `f(i)` for the particles `i0 + l` (`l < len`; the lanes past the end of
/// the last chunk repeat its last particle, and their results are dropped).
#[inline(always)]
pub(crate) fn gather(i0: usize, len: usize, f: impl Fn(usize) -> f32) -> F8 {
    F8::from_array(std::array::from_fn(|l| f(i0 + l.min(len - 1))))
}

/// A run of a chunk's lanes (see `for_each_run!`).
pub(crate) struct Run {
    /// The run's row of cells, and its first and last column.
    pub(crate) row: usize,
    pub(crate) first: usize,
    pub(crate) last: usize,
    /// The run's first particle: positions relative to it keep `f32`'s 24 bits over the
    /// run's few cells, wherever the run is in the domain.
    pub(crate) origin: Vec2,
    /// Every lane's position relative to `origin`.
    pub(crate) x: V8,
    /// All bits set in the run's lanes, zero in the others.
    pub(crate) active: F8,
}

/// Runs `$body` with `$run` bound to each run of the chunk of the particles
/// `$i0..$i0 + $len` (the chunk's lanes) of `$pos`, which are in cell order. A run is a
/// stretch of lanes in one row of cells with at most one empty column between two of
/// them: its cells are a few neighbouring ones, which span the columns of its first and
/// last lane (one run a chunk, but at a row's end or where a sparse row leaves a gap:
/// spray, a free surface). The 3 × 3 cell blocks of a run's cells merge row by row into
/// three contiguous ranges of candidates
/// ([`crate::neighbors::CellGrid::row_block_ranges`]). A macro, so that the body is the
/// caller's own loop: as a function taking a closure, the pass's sums are reached through
/// the closure's references and it runs slower (docs/performance.md), as it does with a
/// function returning the runs.
macro_rules! for_each_run {
    ($grid:expr, $pos:expr, $i0:expr, $len:expr, |$run:ident| $body:block) => {{
        let (grid, pos, i0, len): (&$crate::neighbors::CellGrid, &[$crate::math::Vec2], usize, usize) = ($grid, $pos, $i0, $len);
        let cells: [(usize, usize); $crate::math::LANES] =
            std::array::from_fn(|l| grid.coords(pos[i0 + l.min(len - 1)]));
        debug_assert!(
            cells
                .windows(2)
                .all(|w| (w[0].1, w[0].0) <= (w[1].1, w[1].0))
        );
        let mut l0 = 0;
        while l0 < $crate::math::LANES {
            let row = cells[l0].1;
            let l1 = (l0 + 1..$crate::math::LANES)
                .find(|&l| cells[l].1 != row || cells[l].0 > cells[l - 1].0 + 2)
                .unwrap_or($crate::math::LANES);
            let origin = pos[i0 + l0.min(len - 1)];
            let $run = &$crate::neighbors::runs::Run {
                row,
                first: cells[l0].0,
                last: cells[l1 - 1].0,
                origin,
                x: $crate::math::V8 {
                    x: $crate::neighbors::runs::gather(i0, len, |i| (pos[i].x - origin.x) as f32),
                    y: $crate::neighbors::runs::gather(i0, len, |i| (pos[i].y - origin.y) as f32),
                },
                active: $crate::math::F8::from_array(std::array::from_fn(|l| {
                    if (l0..l1).contains(&l) {
                        f32::from_bits(u32::MAX)
                    } else {
                        0.0
                    }
                })),
            };
            $body
            l0 = l1;
        }
    }};
}

pub(crate) use for_each_run;
