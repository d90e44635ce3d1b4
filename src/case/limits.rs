//! Every refusal of a case too large for the machine, before anything is allocated: the
//! fluid's and the boundary's memory from the case alone, the output frames, and (once the
//! domain is known) the neighbour grid's memory.

use super::bodies::BodyShape;
use super::locate::invalid;
use super::memory::memory_budget;
use super::{Case, WallSpec};
use crate::boundary::BoundaryModel;
use crate::error::CaseError;
use crate::math::Vec2;
use crate::neighbors::CellGrid;
use crate::particles::Fluid;

/// The most output times a run may have (`time.end / time.output_interval`).
const MAX_FRAMES: f64 = 1e6;

/// Bytes a boundary particle takes, for refusing a case the machine cannot hold: its
/// sixteen fields (212 B), their reorder scratch, its cell index entries and reaction,
/// with room for the samples the build makes on the way. An upper estimate, not a count.
const BOUNDARY_BYTES: u64 = 512;

impl Case {
    /// Number of lattice points the fluid blocks will hold at spacing `dx` (before removal
    /// of particles too close to walls).
    pub fn lattice_count(&self) -> u64 {
        let dx = self.discretization.dx;
        self.fluid
            .blocks
            .iter()
            .map(|b| {
                // A float beyond u64 saturates, and so do the product and the sum: a block
                // typed 1e19 m tall must count as too many, not wrap to a few.
                let nx = ((b.max[0] - b.min[0]) / dx + 1e-9).floor().max(0.0) as u64;
                let ny = ((b.max[1] - b.min[1]) / dx + 1e-9).floor().max(0.0) as u64;
                nx.saturating_mul(ny)
            })
            .fold(0, u64::saturating_add)
    }

    /// An upper estimate of the boundary particles the walls and bodies give, and the
    /// key and outline length (m) of the longest of them: on either side of every metre
    /// of outline, a line of particles dx/2 apart on walls and dx/4 apart on bodies (the
    /// repulsive particles, or the surface of dummy-particle walls) and, on dummy-particle
    /// walls, the layers, each dx apart; and at every vertex, on either side, the end
    /// points of its segments' lines and a square of `(layers + 1)²` corner particles.
    /// Used to refuse a case the machine cannot hold before the walls are sampled.
    pub fn boundary_estimate(&self) -> (u64, Option<(String, f64)>) {
        let dx = self.discretization.dx;
        let layers = match self.boundary.model {
            BoundaryModel::MonaghanKos => 0.0,
            BoundaryModel::Adami => f64::from(self.dummy_layers()),
        };
        let (wall_per_metre, body_per_metre) =
            (2.0 * (layers + 2.0) / dx, 2.0 * (layers + 4.0) / dx);
        let per_vertex = 2.0 * (4.0 + (layers + 1.0) * (layers + 1.0));
        let dist = |a: &[f64; 2], b: &[f64; 2]| libm::hypot(a[0] - b[0], a[1] - b[1]);
        let path = |pts: &[[f64; 2]], closed: bool| {
            let open: f64 = pts.windows(2).map(|w| dist(&w[0], &w[1])).sum();
            match (closed, pts.first(), pts.last()) {
                (true, Some(a), Some(b)) => open + dist(a, b),
                _ => open,
            }
        };
        // (key, outline length, particles a metre, vertices)
        let walls = self.walls.iter().map(|(name, w)| {
            let (length, vertices) = match w {
                WallSpec::Polyline { points, closed, .. } => (path(points, *closed), points.len()),
                WallSpec::Box { half_extents, .. } => {
                    (4.0 * (half_extents[0] + half_extents[1]), 4)
                }
                WallSpec::Segment { a, b, .. } => (dist(a, b), 2),
            };
            (format!("walls.{name}"), length, wall_per_metre, vertices)
        });
        let bodies = self.bodies.iter().map(|(name, b)| {
            // A curved outline counts as a few vertices: its sampling rounds up once.
            let (length, vertices) = match &b.shape {
                BodyShape::Box { half_extents } => (4.0 * (half_extents[0] + half_extents[1]), 4),
                BodyShape::Ball { radius } => (std::f64::consts::TAU * radius, 2),
                BodyShape::Capsule {
                    half_height,
                    radius,
                } => (std::f64::consts::TAU * radius + 4.0 * half_height, 4),
                BodyShape::ConvexPolygon { points } | BodyShape::Polygon { points } => {
                    (path(points, true), points.len())
                }
            };
            (format!("bodies.{name}"), length, body_per_metre, vertices)
        });
        let outlines: Vec<(String, f64, f64, usize)> = walls.chain(bodies).collect();
        let total: f64 = outlines
            .iter()
            .map(|o| o.1 * o.2 + per_vertex * o.3 as f64)
            .sum();
        let longest = outlines
            .into_iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(key, length, ..)| (key, length));
        // A float beyond u64 saturates; a NaN one (which the validation refuses before
        // this, as a non-finite coordinate) counts as too many.
        let count = if total.is_nan() {
            u64::MAX
        } else {
            total.ceil() as u64
        };
        (count, longest)
    }

    /// Refuses a case whose output times would fill the disk.
    pub(super) fn check_frames(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let t = &self.time;
        // Each output time is landed on by a step of its own and, with the ParaView series
        // on, writes a frame: an interval typed a thousand times too small would fill the
        // disk with files. (The CSV rows alone, `output.vtk = false`, may be as dense as
        // the user likes.)
        let frames = t.end / t.output_interval;
        if self.output.vtk && frames > MAX_FRAMES {
            return Err(invalid(
                text,
                o,
                "time.output_interval",
                format!(
                    "{} s over time.end = {} s would write {frames:.3e} frames (and end a step \
                     at each); at most {MAX_FRAMES:.0e} with output.vtk = true",
                    t.output_interval, t.end
                ),
            ));
        }
        Ok(())
    }

    /// Refuses a spacing whose fluid and boundary particles the machine cannot hold, before
    /// anything is allocated.
    pub(super) fn check_memory(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let d = &self.discretization;
        let n = self.lattice_count();
        let per_particle = Fluid::bytes_per_particle(
            self.energy.is_some(),
            self.scheme.kernel_gradient_correction.is_some(),
            self.scheme.xsph.is_some(),
            self.scheme.transport_velocity.is_some(),
        );
        let need = n.saturating_mul(per_particle as u64);
        let (nb, longest) = self.boundary_estimate();
        let need_boundary = nb.saturating_mul(BOUNDARY_BYTES);
        let have = memory_budget();
        if need.saturating_add(need_boundary) <= have.bytes / 10 * 8 {
            return Ok(());
        }
        let gib = |b: u64| b as f64 / (1u64 << 30) as f64;
        // Named by the larger part: the longest outline, or the spacing of the fluid.
        let err = match longest {
            Some((key, length)) if need_boundary > need => invalid(
                text,
                o,
                &key,
                format!(
                    "its outline is {length:.4e} m long: with dx = {} the walls and bodies give \
                     about {nb:.3e} boundary particles, which need about {:.1} GiB (the fluid \
                     {:.1} GiB); {} {:.1} GiB",
                    d.dx,
                    gib(need_boundary),
                    gib(need),
                    have.source,
                    have.gib()
                ),
            ),
            _ => invalid(
                text,
                o,
                "discretization.dx",
                format!(
                    "dx = {} gives {n} fluid particles, which need about {:.1} GiB (and the \
                     walls' and bodies' boundary particles up to {:.1} GiB more); {} {:.1} GiB",
                    d.dx,
                    gib(need),
                    gib(need_boundary),
                    have.source,
                    have.gib()
                ),
            ),
        };
        Err(err)
    }
}

/// Neighbour cells a fluid particle may have before a domain counts as mostly empty: the
/// cell index is rebuilt over every cell at each step, so a grid of many cells for each
/// particle costs its time and memory for nothing (and walls far larger than the fluid
/// cost the sampling of their particles too). A cell is 2h across, about 2.6 dx, and holds
/// some 7 particles where the fluid is: 1000 cells a fluid particle allow a domain several
/// thousand times the fluid's area.
const CELLS_PER_PARTICLE: f64 = 1000.0;

/// Cells any domain may have whatever its particles (8 MB of cell index).
const CELLS_FLOOR: f64 = 1e6;

/// Refuses a domain whose neighbour grid, of cells of size `cell` (2h), the machine cannot
/// hold, or which is mostly empty for its `particles` of fluid (more than
/// [`CELLS_PER_PARTICLE`] cells each, beyond [`CELLS_FLOOR`]): a domain far larger than the fluid would have the
/// sort allocate terabytes (and abort), or spend seconds on cells no particle reaches.
/// Checked once, from the case's geometry before any wall is sampled ([`Case::build`]):
/// that domain holds the built one (the fluid blocks hold every fluid particle) and the
/// lattice counts at least the fluid particles built, so the built state needs no check. The cell index may take up to 40 % of the machine's memory (a 100 m
/// flume at dx = 2 mm: 2.3 GB).
pub(super) fn check_cell_grid(
    case: &Case,
    source: &str,
    origin: &str,
    (domain_min, domain_max): (Vec2, Vec2),
    cell: f64,
    particles: f64,
) -> Result<(), CaseError> {
    let cells = CellGrid::cells_needed(domain_min, domain_max, cell, case.periodic.axes());
    let bytes = cells * CellGrid::BYTES_PER_CELL;
    let budget = memory_budget();
    let have = budget.bytes as f64;
    let most = CELLS_FLOOR.max(CELLS_PER_PARTICLE * particles);
    if cells.is_nan() || cells > CellGrid::MAX_CELLS || bytes > 0.4 * have || cells > most {
        let given = if case.domain.is_some() {
            "`domain.min`/`domain.max`"
        } else {
            "the default: the box of the walls and the fluid, padded on every side by a \
             quarter of its longest side"
        };
        let gib = |b: f64| b / (1u64 << 30) as f64;
        let sparse = || {
            if cells > most {
                format!(
                    " for {particles:.3e} fluid particles (at most {CELLS_PER_PARTICLE} cells \
                     a fluid particle, or {CELLS_FLOOR:.0e} in all)"
                )
            } else {
                String::new()
            }
        };
        // A periodic axis spans its period: when it is the grid's longer axis, the period
        // is the key to change.
        let periods = case.periodic.axes();
        let extent =
            |a: usize| periods[a].map_or(domain_max[a] - domain_min[a], |(lo, hi)| hi - lo);
        let a = if extent(0) >= extent(1) { 0 } else { 1 };
        if periods[a].is_some() {
            let key = ["periodic.x", "periodic.y"][a];
            let (lo, hi) = periods[a].unwrap_or_default();
            return Err(invalid(
                source,
                origin,
                key,
                format!(
                    "the period [{lo}, {hi}] m spans the neighbour grid on its axis, which \
                     then needs {cells:.3e} cells of 2h = {cell:.4e} m, {:.1} GiB of cell \
                     index{}; {} {:.1} GiB (and a grid at most {:.3e} cells): give the \
                     period of the flow",
                    gib(bytes),
                    sparse(),
                    budget.source,
                    gib(have),
                    CellGrid::MAX_CELLS
                ),
            ));
        }
        return Err(invalid(
            source,
            origin,
            "domain",
            format!(
                "the domain [{:.4}, {:.4}] × [{:.4}, {:.4}] m ({given}) needs {cells:.3e} \
                 neighbour cells of 2h = {:.4e} m, {:.1} GiB of cell index{}; {} {:.1} GiB \
                 (and a grid at most {:.3e} cells): give a `[domain]` that just holds the \
                 flow, or a larger dx",
                domain_min.x,
                domain_max.x,
                domain_min.y,
                domain_max.y,
                cell,
                gib(bytes),
                sparse(),
                budget.source,
                gib(have),
                CellGrid::MAX_CELLS
            ),
        ));
    }
    Ok(())
}
