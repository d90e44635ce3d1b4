//! Checks that a parsed case is possible and consistent, naming the key and its line.

use super::locate::line_of;
use super::{Case, WallSpec};
use crate::error::CaseError;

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
        self.check_frames(text, o)?;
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
        self.check_memory(text, o)
    }
}
