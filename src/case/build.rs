//! Building the initial state of a case: the boundary particles (`build_boundary.rs`), the
//! fluid lattice, and the domain.

use super::geometry::{BodyGeometry, WallGeometry, inside_body, too_close, v, wall_geometry};
use super::limits::check_cell_grid;
use super::locate::invalid;
use super::water::lattice_mask;
use super::{Case, FieldSpec, InitialDensity};
use crate::boundary::BoundaryModel;
use crate::equations::eos::Eos;
use crate::error::CaseError;
use crate::math::Vec2;
use crate::particles::{Boundary, Fluid};

/// Everything a simulation starts from.
#[derive(Debug)]
pub struct InitialState {
    /// Fluid particles.
    pub fluid: Fluid,
    /// Boundary particles of every wall.
    pub boundary: Boundary,
    /// The walls' geometry.
    pub walls: Vec<WallGeometry>,
    /// The bodies' geometry at the start.
    pub bodies: Vec<BodyGeometry>,
    /// Fluid particles removed because they started inside or too close to a wall.
    pub removed: usize,
    /// Lower-left corner of the domain (m).
    pub domain_min: Vec2,
    /// Upper-right corner of the domain (m).
    pub domain_max: Vec2,
}

impl Case {
    /// Builds the initial fluid and boundary particles. `text`/`origin` locate errors.
    pub fn build(&self, text: &str, origin: &str, eos: &Eos) -> Result<InitialState, CaseError> {
        let dx = self.discretization.dx;
        let spacing = 0.5 * dx;
        let walls = wall_geometry(self);
        let adami = self.boundary.model == BoundaryModel::Adami;
        // The neighbour grid from the geometry alone, before a wall is sampled: a wall
        // stretched far beyond the fluid would otherwise cost seconds of sampling before
        // the grid it needs is refused.
        let cell = 2.0 * self.h();
        self.check_blocks_in_domain(text, origin)?;
        let estimate = self.domain_estimate(&walls);
        let fluid_count = self.lattice_count() as f64;
        check_cell_grid(self, text, origin, estimate, cell, fluid_count)?;
        let (boundary, bodies) = self.build_boundary(text, origin, &walls)?;
        let periodic = self.periodic.axes();

        // Bounding box of the walls (the fluid must start inside it).
        let (mut wmin, mut wmax) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
        for p in walls.iter().flat_map(|w| w.outline.iter()) {
            wmin = wmin.inf(p);
            wmax = wmax.sup(p);
        }

        let g = self.g();
        let rho0 = self.fluid.density;
        let mut fluid = Fluid::default();
        let mut removed = 0;
        let mut temp = Vec::new();
        for (bi, b) in self.fluid.blocks.iter().enumerate() {
            let (lo, hi) = (v(b.min), v(b.max));
            if !walls.is_empty()
                && (hi.x <= wmin.x || lo.x >= wmax.x || hi.y <= wmin.y || lo.y >= wmax.y)
            {
                return Err(invalid(
                    text,
                    origin,
                    &format!("fluid.blocks.{bi}"),
                    format!(
                        "the block [{}, {}] × [{}, {}] lies outside every wall (walls span [{}, {}] × [{}, {}])",
                        lo.x, hi.x, lo.y, hi.y, wmin.x, wmax.x, wmin.y, wmax.y
                    ),
                ));
            }
            let nx = ((hi.x - lo.x) / dx + 1e-9).floor() as usize;
            let ny = ((hi.y - lo.y) / dx + 1e-9).floor() as usize;
            let key = format!("fluid.blocks.{bi}");
            let compile = |f: &FieldSpec, k: &str| {
                f.compile(&["x", "y"])
                    .map_err(|m| invalid(text, origin, &format!("{key}.{k}"), m))
            };
            let velocity = [
                compile(&b.velocity[0], "velocity")?,
                compile(&b.velocity[1], "velocity")?,
            ];
            let pressure = match &self.fluid.initial_pressure {
                Some(p) => Some(
                    p.compile(&["x", "y"])
                        .map_err(|m| invalid(text, origin, "fluid.initial_pressure", m))?,
                ),
                None => None,
            };
            let temperature = match &self.energy {
                Some(e) => Some(compile(
                    b.temperature.as_ref().unwrap_or(&e.initial_temperature),
                    "temperature",
                )?),
                None => None,
            };
            let mask = lattice_mask(
                b,
                (&walls, &bodies),
                (lo, nx, ny),
                dx,
                spacing,
                text,
                origin,
                &key,
            )?;
            for iy in 0..ny {
                for ix in 0..nx {
                    if mask.as_ref().is_some_and(|m| !m[iy * nx + ix]) {
                        continue;
                    }
                    let p = lo + Vec2::new((ix as f64 + 0.5) * dx, (iy as f64 + 0.5) * dx);
                    if walls.iter().any(|w| too_close(w, p, spacing))
                        || bodies
                            .iter()
                            .any(|b| inside_body(b, p, if adami { 0.5 * spacing } else { spacing }))
                    {
                        removed += 1;
                        continue;
                    }
                    let rho = match (&pressure, self.fluid.initial) {
                        (Some(f), _) => eos.density(eos.pressure(rho0) + f.eval(p.x, p.y, 0.0)),
                        (None, InitialDensity::Hydrostatic) => {
                            eos.hydrostatic_density(rho0, g, hi.y - p.y)
                        }
                        (None, InitialDensity::Uniform) => rho0,
                    };
                    // An expression may be undefined somewhere (1/x at x = 0): say where.
                    let at = |key: &str, what: &str, v: f64| {
                        invalid(
                            text,
                            origin,
                            key,
                            format!("gives {what} {v} at ({}, {})", p.x, p.y),
                        )
                    };
                    if !(rho.is_finite() && rho > 0.0) {
                        let key = if pressure.is_some() {
                            "fluid.initial_pressure"
                        } else {
                            "fluid.initial"
                        };
                        return Err(at(key, "the density", rho));
                    }
                    let vel = Vec2::new(
                        velocity[0].eval(p.x, p.y, 0.0),
                        velocity[1].eval(p.x, p.y, 0.0),
                    );
                    if !(vel.x.is_finite() && vel.y.is_finite()) {
                        return Err(at(&format!("{key}.velocity"), "the velocity", vel.norm()));
                    }
                    // Mass from the initial density, so every particle starts with volume dx².
                    fluid.push(p, vel, rho, rho * dx * dx);
                    if let Some(t) = &temperature {
                        let tp = t.eval(p.x, p.y, 0.0);
                        if !tp.is_finite() {
                            return Err(at(&format!("{key}.temperature"), "the temperature", tp));
                        }
                        temp.push(tp);
                    }
                }
            }
        }
        if fluid.is_empty() {
            return Err(invalid(
                text,
                origin,
                "fluid.blocks",
                "every fluid particle starts inside or on a wall: the fluid is empty",
            ));
        }

        if self.energy.is_some() {
            fluid.set_temperature(temp);
        }
        let (mut dmin, mut dmax) = (wmin, wmax);
        // A moving wall's domain covers all the space it sweeps.
        if let Some((lo, hi)) = self.swept_by_walls(&walls) {
            dmin = dmin.inf(&lo);
            dmax = dmax.sup(&hi);
        }
        for p in &fluid.pos {
            dmin = dmin.inf(p);
            dmax = dmax.sup(p);
        }
        let (mut domain_min, mut domain_max) = match &self.domain {
            Some(d) => (v(d.min), v(d.max)),
            None => self.padded(dmin, dmax),
        };
        for (a, period) in periodic.iter().enumerate() {
            if let Some((lo, hi)) = *period {
                (domain_min[a], domain_max[a]) = (lo, hi);
            }
        }
        self.check_regions_in_domain(text, origin, (domain_min, domain_max))?;
        Ok(InitialState {
            fluid,
            boundary,
            walls,
            bodies,
            removed,
            domain_min,
            domain_max,
        })
    }
}

impl Case {
    /// The default domain around the box `[lo, hi]` of the walls and the fluid: padded on
    /// every side by a quarter of its longest side and 4h.
    fn padded(&self, lo: Vec2, hi: Vec2) -> (Vec2, Vec2) {
        let pad = 0.25 * (hi - lo).max() + 4.0 * self.h();
        (lo - Vec2::repeat(pad), hi + Vec2::repeat(pad))
    }

    /// Refuses a fluid block that reaches beyond a given domain (on an axis that is not
    /// periodic): its particles there would leave at the first step, and until then sit in
    /// the grid's border cells, every one of them a neighbour candidate of every other.
    fn check_blocks_in_domain(&self, text: &str, origin: &str) -> Result<(), CaseError> {
        let Some(d) = &self.domain else {
            return Ok(());
        };
        let periodic = self.periodic.axes();
        for (bi, b) in self.fluid.blocks.iter().enumerate() {
            let beyond = (0..2)
                .any(|a| periodic[a].is_none() && (b.min[a] < d.min[a] || b.max[a] > d.max[a]));
            if beyond {
                return Err(invalid(
                    text,
                    origin,
                    &format!("fluid.blocks.{bi}"),
                    format!(
                        "the block [{}, {}] × [{}, {}] reaches beyond the domain [{}, {}] × \
                         [{}, {}]: its particles there would leave at the first step",
                        b.min[0],
                        b.max[0],
                        b.min[1],
                        b.max[1],
                        d.min[0],
                        d.max[0],
                        d.min[1],
                        d.max[1]
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The domain from the geometry before any particle exists: the given one, or the
    /// default around the walls' outlines and the fluid blocks (which hold every fluid
    /// particle, so it covers the built domain).
    fn domain_estimate(&self, walls: &[WallGeometry]) -> (Vec2, Vec2) {
        if let Some(d) = &self.domain {
            return (v(d.min), v(d.max));
        }
        let (mut lo, mut hi) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
        let outlines = walls.iter().flat_map(|w| w.outline.iter().copied());
        let blocks = self.fluid.blocks.iter().flat_map(|b| [v(b.min), v(b.max)]);
        let swept = self
            .swept_by_walls(walls)
            .into_iter()
            .flat_map(|(a, b)| [a, b]);
        for p in outlines.chain(blocks).chain(swept) {
            lo = lo.inf(&p);
            hi = hi.sup(&p);
        }
        self.padded(lo, hi)
    }
}
