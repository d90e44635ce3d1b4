//! Cell-linked-list neighbour search on a uniform grid of cell size = kernel support.
//!
//! Particles are sorted by cell (row-major, counting sort, stable), so the 3 × 3 block of
//! cells around a particle is three contiguous index ranges: cells `(cx-1..=cx+1, cy+d)` are
//! adjacent in row-major order. The grid has one empty ring of cells around the domain so
//! the ranges never wrap.

use crate::math::Vec2;
use std::ops::Range;

/// The uniform cell grid over the simulation domain.
#[derive(Debug, Clone)]
pub struct CellGrid {
    origin: Vec2,
    inv_cell: f64,
    nx: usize,
    ny: usize,
}

impl CellGrid {
    /// A grid covering `[min, max]` with cells of size `cell` plus one ring of padding cells.
    pub fn new(min: Vec2, max: Vec2, cell: f64) -> Self {
        let nx = ((max.x - min.x) / cell).ceil().max(1.0) as usize + 2;
        let ny = ((max.y - min.y) / cell).ceil().max(1.0) as usize + 2;
        Self {
            origin: min - Vec2::new(cell, cell),
            inv_cell: 1.0 / cell,
            nx,
            ny,
        }
    }

    /// Number of cells, padding included.
    pub fn cell_count(&self) -> usize {
        self.nx * self.ny
    }

    /// Cell coordinates of a point, clamped into the interior cells (callers reject points
    /// outside the domain before relying on neighbour completeness).
    #[inline(always)]
    pub fn coords(&self, p: Vec2) -> (usize, usize) {
        let fx = ((p.x - self.origin.x) * self.inv_cell).floor();
        let fy = ((p.y - self.origin.y) * self.inv_cell).floor();
        let cx = (fx.max(1.0) as usize).min(self.nx - 2);
        let cy = (fy.max(1.0) as usize).min(self.ny - 2);
        (cx, cy)
    }

    /// Row-major cell index of a point.
    #[inline(always)]
    pub fn cell(&self, p: Vec2) -> usize {
        let (cx, cy) = self.coords(p);
        cy * self.nx + cx
    }

    /// The three contiguous index ranges (rows below, at and above) holding every particle
    /// of the 3 × 3 cell block around `p`, given a [`CellIndex`] built on this grid.
    #[inline(always)]
    pub fn neighbour_ranges(&self, index: &CellIndex, p: Vec2) -> [Range<usize>; 3] {
        let (cx, cy) = self.coords(p);
        let row = |cy: usize| {
            let c = cy * self.nx + cx;
            index.starts[c - 1] as usize..index.starts[c + 2] as usize
        };
        [row(cy - 1), row(cy), row(cy + 1)]
    }
}

/// Where each cell's particles start in a cell-sorted array (`starts.len() = cells + 1`).
#[derive(Debug, Clone, Default)]
pub struct CellIndex {
    starts: Vec<u32>,
    cells: Vec<u32>,
    cursor: Vec<u32>,
    perm: Vec<u32>,
}

impl CellIndex {
    /// Sorts `pos` by cell: returns the permutation (new index → old index) that puts the
    /// particles in cell order, and records the cell starts for that order. Stable, so the
    /// result depends on positions only. Reuses its buffers (no allocation once warmed up).
    pub fn sort(&mut self, grid: &CellGrid, pos: &[Vec2]) -> &[u32] {
        let ncell = grid.cell_count();
        self.starts.clear();
        self.starts.resize(ncell + 1, 0);
        self.cells.clear();
        self.cells.extend(pos.iter().map(|&p| grid.cell(p) as u32));
        for &c in &self.cells {
            self.starts[c as usize + 1] += 1;
        }
        for c in 0..ncell {
            self.starts[c + 1] += self.starts[c];
        }
        self.perm.clear();
        self.perm.resize(pos.len(), 0);
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.starts[..ncell]);
        for (i, &c) in self.cells.iter().enumerate() {
            let slot = &mut self.cursor[c as usize];
            self.perm[*slot as usize] = i as u32;
            *slot += 1;
        }
        &self.perm
    }

    /// The permutation of the last [`CellIndex::sort`].
    pub fn perm(&self) -> &[u32] {
        &self.perm
    }
}
