//! Checks that a parsed case is possible and consistent, naming the key and its line.

use super::bodies::BodyShape;
use super::locate::line_of;
use super::{Case, WallSpec};
use crate::boundary::BoundaryModel;
use crate::error::CaseError;
use crate::particles::Fluid;

/// Builds [`CaseError::Invalid`] for `key`, with its line in `text`.
pub(crate) fn invalid(
    text: &str,
    origin: &str,
    key: &str,
    message: impl Into<String>,
) -> CaseError {
    CaseError::Invalid {
        origin: origin.to_string(),
        key: key.to_string(),
        line: line_of(text, key),
        message: message.into(),
    }
}

fn positive(text: &str, origin: &str, key: &str, v: f64) -> Result<(), CaseError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            text,
            origin,
            key,
            format!("must be a positive number, got {v}"),
        ))
    }
}

fn in_range(
    text: &str,
    origin: &str,
    key: &str,
    v: f64,
    lo: f64,
    hi: f64,
) -> Result<(), CaseError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(invalid(
            text,
            origin,
            key,
            format!("must be between {lo} and {hi}, got {v}"),
        ))
    }
}

/// The most output times a run may have (`time.end / time.output_interval`).
const MAX_FRAMES: f64 = 1e6;

/// Bytes a boundary particle takes, for refusing a case the machine cannot hold: its
/// sixteen fields (212 B), their reorder scratch, its cell index entries and reaction,
/// with room for the samples the build makes on the way. An upper estimate, not a count.
const BOUNDARY_BYTES: u64 = 512;

/// Physical memory of the machine (bytes), from /proc/meminfo; 24 GiB if unknown.
pub fn machine_memory() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map(|kb| kb * 1024)
        .unwrap_or(24 << 30)
}

impl Case {
    /// A periodic axis needs at least three neighbour cells across its period, fluid inside
    /// the period, no wall across it (only walls that run along the axis may reach the
    /// seam) and no rigid bodies (rapier does not know the seam).
    fn validate_periodic(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let support = 2.0 * self.h();
        for (a, axis) in ["x", "y"].iter().enumerate() {
            let Some((lo, hi)) = self.periodic.axes()[a] else {
                continue;
            };
            let key = format!("periodic.{axis}");
            if !(lo.is_finite() && hi.is_finite() && hi > lo) {
                return Err(invalid(
                    text,
                    o,
                    &key,
                    format!("must be [lo, hi] with hi > lo, got [{lo}, {hi}]"),
                ));
            }
            if hi - lo < 3.0 * support {
                return Err(invalid(
                    text,
                    o,
                    &key,
                    format!(
                        "the period {} m is shorter than three kernel supports (3 × 2h = {} m)",
                        hi - lo,
                        3.0 * support
                    ),
                ));
            }
            let cells = (hi - lo) / self.discretization.dx;
            if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
                return Err(invalid(
                    text,
                    o,
                    &key,
                    format!(
                        "the period {} m is not a whole number of particle spacings (dx = {} m): the lattice would not close across the seam",
                        hi - lo,
                        self.discretization.dx
                    ),
                ));
            }
            if let Some(name) = self.bodies.keys().next() {
                return Err(invalid(
                    text,
                    o,
                    &format!("bodies.{name}"),
                    format!("rigid bodies are not supported with a periodic axis ({key})"),
                ));
            }
            let eps = 1e-9 * (hi - lo);
            for (i, b) in self.fluid.blocks.iter().enumerate() {
                if b.min[a] < lo - eps || b.max[a] > hi + eps {
                    return Err(invalid(
                        text,
                        o,
                        &format!("fluid.blocks.{i}"),
                        format!(
                            "the block spans {axis} = [{}, {}], outside the period [{lo}, {hi}] of {key}",
                            b.min[a], b.max[a]
                        ),
                    ));
                }
            }
            for w in super::build::wall_geometry(self) {
                let pts = &w.outline;
                let nseg = if w.closed { pts.len() } else { pts.len() - 1 };
                for s in 0..nseg {
                    let (p, q) = (pts[s], pts[(s + 1) % pts.len()]);
                    let along = (p[1 - a] - q[1 - a]).abs() <= eps;
                    let reaches = p[a].min(q[a]) <= lo + eps || p[a].max(q[a]) >= hi - eps;
                    if !along && reaches {
                        return Err(invalid(
                            text,
                            o,
                            &format!("walls.{}", w.name),
                            format!(
                                "the wall crosses the periodic boundary of {key}: on a periodic axis a wall must run along the axis or lie inside the period [{lo}, {hi}]"
                            ),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// The settling phase needs a positive duration and damping time; packing needs
    /// dummy-particle walls, whose lattice continues the fluid's (a line of repulsive
    /// particles is no volume: packing would pull the fluid into it).
    fn validate_settling(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let Some(s) = &self.settling else {
            return Ok(());
        };
        positive(text, o, "settling.duration", s.duration)?;
        if let Some(tau) = s.damping_time {
            positive(text, o, "settling.damping_time", tau)?;
        }
        if s.packing && self.boundary.model != crate::boundary::BoundaryModel::Adami {
            return Err(invalid(
                text,
                o,
                "settling.packing",
                "packing needs dummy-particle walls: set boundary.model = \"adami\"",
            ));
        }
        Ok(())
    }

    /// Wall conditions must be possible: no-slip and heated walls need dummy particles (a
    /// single line of repulsive particles does not fill the kernel support, so it cannot
    /// carry a viscous or heat flux), a wall velocity needs no-slip and must be tangential,
    /// a wall temperature needs the energy equation.
    fn validate_wall_conditions(&self, text: &str, o: &str) -> Result<(), CaseError> {
        use crate::boundary::BoundaryModel;
        let adami = self.boundary.model == BoundaryModel::Adami;
        let geometry = super::build::wall_geometry(self);
        for (w, g) in self.walls.values().zip(&geometry) {
            let c = w.conditions();
            let key = format!("walls.{}.conditions", g.name);
            if c.no_slip && !adami {
                return Err(invalid(
                    text,
                    o,
                    &format!("{key}.no_slip"),
                    "a no-slip wall needs dummy-particle walls: set boundary.model = \"adami\"",
                ));
            }
            let moving = c.velocity != [0.0, 0.0] || c.tangential_speed != 0.0;
            if c.velocity.iter().any(|v| !v.is_finite()) || !c.tangential_speed.is_finite() {
                return Err(invalid(text, o, &key, "the wall velocity must be finite"));
            }
            if moving && !c.no_slip {
                let which = if c.velocity != [0.0, 0.0] {
                    "velocity"
                } else {
                    "tangential_speed"
                };
                return Err(invalid(
                    text,
                    o,
                    &format!("{key}.{which}"),
                    "a wall velocity acts through the viscous stress only: set no_slip = true",
                ));
            }
            let vel = crate::math::Vec2::new(c.velocity[0], c.velocity[1]);
            if vel.norm() > 0.0 {
                let pts = &g.outline;
                let nseg = if g.closed { pts.len() } else { pts.len() - 1 };
                for s in 0..nseg {
                    let t = (pts[(s + 1) % pts.len()] - pts[s]).normalize();
                    if (vel.x * t.y - vel.y * t.x).abs() > 1e-9 * vel.norm() {
                        return Err(invalid(
                            text,
                            o,
                            &format!("{key}.velocity"),
                            "the velocity is not along the wall (it would pump fluid through it); for a tank use tangential_speed",
                        ));
                    }
                }
            }
            if let Some(t) = &c.temperature {
                t.compile(&["x", "y", "t"])
                    .map_err(|m| invalid(text, o, &format!("{key}.temperature"), m))?;
                if self.energy.is_none() {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.temperature"),
                        "a wall temperature needs the energy equation: add an [energy] table",
                    ));
                }
                if !adami {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.temperature"),
                        "a heated wall needs dummy-particle walls: set boundary.model = \"adami\"",
                    ));
                }
            }
        }
        Ok(())
    }

    /// Number of lattice points the fluid blocks will hold at spacing `dx` (before removal
    /// of particles too close to walls).
    pub fn lattice_count(&self) -> u64 {
        let dx = self.discretization.dx;
        self.fluid
            .blocks
            .iter()
            .map(|b| {
                let nx = ((b.max[0] - b.min[0]) / dx + 1e-9).floor().max(0.0) as u64;
                let ny = ((b.max[1] - b.min[1]) / dx + 1e-9).floor().max(0.0) as u64;
                nx * ny
            })
            .sum()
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
        let dist = |a: &[f64; 2], b: &[f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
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

    /// Checks every key that can be checked without building the particles.
    pub(crate) fn validate(&self, text: &str, origin: &str) -> Result<(), CaseError> {
        let o = origin;
        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return Err(invalid(
                text,
                o,
                "name",
                "must be non-empty letters, digits, '_' or '-' (it names the output folder)",
            ));
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return Err(invalid(text, o, "gravity", "must be finite"));
        }
        let d = &self.discretization;
        positive(text, o, "discretization.dx", d.dx)?;
        in_range(text, o, "discretization.h_factor", d.h_factor, 1.0, 2.5)?;
        self.validate_settling(text, o)?;
        let f = &self.fluid;
        positive(text, o, "fluid.density", f.density)?;
        if !(f.viscosity.is_finite() && f.viscosity >= 0.0) {
            return Err(invalid(
                text,
                o,
                "fluid.viscosity",
                format!("must be zero or positive, got {}", f.viscosity),
            ));
        }
        positive(text, o, "fluid.gamma", f.gamma)?;
        positive(text, o, "fluid.sound_speed_factor", f.sound_speed_factor)?;
        if let Some(c) = f.sound_speed {
            positive(text, o, "fluid.sound_speed", c)?;
        }
        if f.blocks.is_empty() {
            return Err(invalid(
                text,
                o,
                "fluid.blocks",
                "the case has no fluid: add at least one [[fluid.blocks]]",
            ));
        }
        for (i, b) in f.blocks.iter().enumerate() {
            let key = format!("fluid.blocks.{i}");
            if b.min.iter().chain(&b.max).any(|v| !v.is_finite()) {
                return Err(invalid(text, o, &key, "has a non-finite number"));
            }
            for c in &b.velocity {
                c.compile(&["x", "y"])
                    .map_err(|m| invalid(text, o, &format!("{key}.velocity"), m))?;
            }
            if let Some(t) = &b.temperature {
                t.compile(&["x", "y"])
                    .map_err(|m| invalid(text, o, &format!("{key}.temperature"), m))?;
                if self.energy.is_none() {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.temperature"),
                        "a fluid temperature needs the energy equation: add an [energy] table",
                    ));
                }
            }
            if b.max[0] - b.min[0] < d.dx || b.max[1] - b.min[1] < d.dx {
                return Err(invalid(
                    text,
                    o,
                    &format!("{key}.max"),
                    format!(
                        "block is smaller than one particle spacing (dx = {}) in x or y: max must exceed min by at least dx",
                        d.dx
                    ),
                ));
            }
        }
        if f.sound_speed.is_none() && self.g() * self.fluid_height() <= 0.0 {
            return Err(invalid(
                text,
                o,
                "fluid.sound_speed",
                "is required when there is no gravity (it cannot be derived from sqrt(2 g H))",
            ));
        }
        for (name, w) in &self.walls {
            let key = format!("walls.{name}");
            match w {
                WallSpec::Polyline { points, .. } => {
                    if points.len() < 2 {
                        return Err(invalid(
                            text,
                            o,
                            &format!("{key}.points"),
                            "a polyline needs at least two points",
                        ));
                    }
                    if points.iter().flatten().any(|v| !v.is_finite()) {
                        return Err(invalid(
                            text,
                            o,
                            &format!("{key}.points"),
                            "has a non-finite coordinate",
                        ));
                    }
                    if points.windows(2).any(|p| p[0] == p[1]) {
                        return Err(invalid(
                            text,
                            o,
                            &format!("{key}.points"),
                            "two consecutive points coincide",
                        ));
                    }
                }
                WallSpec::Box {
                    center,
                    half_extents,
                    angle,
                    ..
                } => {
                    positive(
                        text,
                        o,
                        &format!("{key}.half_extents"),
                        half_extents[0].min(half_extents[1]),
                    )?;
                    if center.iter().any(|v| !v.is_finite()) {
                        return Err(invalid(
                            text,
                            o,
                            &format!("{key}.center"),
                            "has a non-finite coordinate",
                        ));
                    }
                    if !angle.is_finite() {
                        return Err(invalid(text, o, &format!("{key}.angle"), "must be finite"));
                    }
                }
                WallSpec::Segment { a, b, .. } => {
                    for (end, p) in [("a", a), ("b", b)] {
                        if p.iter().any(|v| !v.is_finite()) {
                            return Err(invalid(
                                text,
                                o,
                                &format!("{key}.{end}"),
                                "has a non-finite coordinate",
                            ));
                        }
                    }
                    if a == b {
                        return Err(invalid(
                            text,
                            o,
                            &format!("{key}.b"),
                            "a segment needs two distinct end points",
                        ));
                    }
                }
            }
        }
        super::bodies::validate(&self.bodies, &self.joints, text, o)?;
        let t = &self.time;
        positive(text, o, "time.end", t.end)?;
        positive(text, o, "time.output_interval", t.output_interval)?;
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
        in_range(text, o, "time.cfl", t.cfl, 1e-6, 1.0)?;
        in_range(text, o, "time.force_factor", t.force_factor, 1e-6, 1.0)?;
        in_range(text, o, "time.viscous_factor", t.viscous_factor, 1e-6, 1.0)?;
        positive(text, o, "boundary.beta_factor", self.boundary.beta_factor)?;
        let s = &self.scheme;
        if let Some(av) = &s.artificial_viscosity {
            in_range(
                text,
                o,
                "scheme.artificial_viscosity.alpha",
                av.alpha,
                0.0,
                10.0,
            )?;
            in_range(
                text,
                o,
                "scheme.artificial_viscosity.beta",
                av.beta,
                0.0,
                10.0,
            )?;
        }
        if let Some(x) = &s.xsph {
            in_range(text, o, "scheme.xsph.epsilon", x.epsilon, 0.0, 1.0)?;
        }
        if let Some(r) = &s.density_reinit
            && r.every == 0
        {
            return Err(invalid(
                text,
                o,
                "scheme.density_reinit.every",
                "must be at least 1",
            ));
        }
        if let Some(k) = &s.kernel_gradient_correction
            && k.every == 0
        {
            return Err(invalid(
                text,
                o,
                "scheme.kernel_gradient_correction.every",
                "must be at least 1",
            ));
        }
        if let Some(sh) = &s.shifting {
            in_range(
                text,
                o,
                "scheme.shifting.coefficient",
                sh.coefficient,
                0.0,
                100.0,
            )?;
        }
        if let Some(dd) = &s.density_diffusion {
            in_range(
                text,
                o,
                "scheme.density_diffusion.delta",
                dd.delta,
                0.0,
                1.0,
            )?;
        }
        if let Some(dom) = &self.domain
            && !(dom.max[0] > dom.min[0] && dom.max[1] > dom.min[1])
        {
            return Err(invalid(
                text,
                o,
                "domain.max",
                "must exceed domain.min in x and y",
            ));
        }
        self.validate_periodic(text, o)?;
        for (name, p) in &self.probes {
            // The name becomes a file name under probes/.
            if name.is_empty()
                || !name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
            {
                return Err(invalid(
                    text,
                    o,
                    &format!("probes.{name}"),
                    "a probe name must be letters, digits, '_' or '-' (it names probes/<name>.csv)",
                ));
            }
            for (end, q) in [("from", p.from), ("to", p.to)] {
                if q.iter().any(|v| !v.is_finite()) {
                    return Err(invalid(
                        text,
                        o,
                        &format!("probes.{name}.{end}"),
                        "must be finite",
                    ));
                }
            }
            if p.points > 100_000 {
                return Err(invalid(
                    text,
                    o,
                    &format!("probes.{name}.points"),
                    format!("at most 100000 points per line, got {}", p.points),
                ));
            }
            if p.points < 2 {
                return Err(invalid(
                    text,
                    o,
                    &format!("probes.{name}.points"),
                    format!("a probe line needs at least 2 points, got {}", p.points),
                ));
            }
        }
        self.validate_wall_conditions(text, o)?;
        if let Some(p) = &self.fluid.initial_pressure {
            p.compile(&["x", "y"])
                .map_err(|m| invalid(text, o, "fluid.initial_pressure", m))?;
        }
        if let Some(e) = &self.energy {
            positive(text, o, "energy.heat_capacity", e.heat_capacity)?;
            if !(e.conductivity.is_finite() && e.conductivity >= 0.0) {
                return Err(invalid(
                    text,
                    o,
                    "energy.conductivity",
                    format!("must be zero or positive, got {}", e.conductivity),
                ));
            }
            e.initial_temperature
                .compile(&["x", "y"])
                .map_err(|m| invalid(text, o, "energy.initial_temperature", m))?;
        }
        if self.fluid.body_force.iter().any(|v| !v.is_finite()) {
            return Err(invalid(text, o, "fluid.body_force", "must be finite"));
        }
        // Refuse a spacing the machine cannot hold before allocating anything.
        let n = self.lattice_count();
        let per_particle = Fluid::bytes_per_particle(
            self.energy.is_some(),
            self.scheme.kernel_gradient_correction.is_some(),
            self.scheme.xsph.is_some(),
        );
        let need = n.saturating_mul(per_particle as u64);
        let (nb, longest) = self.boundary_estimate();
        let need_boundary = nb.saturating_mul(BOUNDARY_BYTES);
        let have = machine_memory();
        if need.saturating_add(need_boundary) <= have / 10 * 8 {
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
                     {:.1} GiB); this machine has {:.1} GiB",
                    d.dx,
                    gib(need_boundary),
                    gib(need),
                    gib(have)
                ),
            ),
            _ => invalid(
                text,
                o,
                "discretization.dx",
                format!(
                    "dx = {} gives {n} fluid particles, which need about {:.1} GiB (and the \
                     walls' and bodies' boundary particles up to {:.1} GiB more); this machine \
                     has {:.1} GiB",
                    d.dx,
                    gib(need),
                    gib(need_boundary),
                    gib(have)
                ),
            ),
        };
        Err(err)
    }
}
