//! Checks that a parsed case is possible and consistent, naming the key and its line.

use super::locate::line_of;
use super::{Case, WallSpec};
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
            if b.min
                .iter()
                .chain(&b.max)
                .chain(&b.velocity)
                .any(|v| !v.is_finite())
            {
                return Err(invalid(text, o, &key, "has a non-finite number"));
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
                WallSpec::Box { half_extents, .. } => {
                    positive(
                        text,
                        o,
                        &format!("{key}.half_extents"),
                        half_extents[0].min(half_extents[1]),
                    )?;
                }
                WallSpec::Segment { a, b, .. } => {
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
        // Refuse a spacing the machine cannot hold before allocating anything.
        let n = self.lattice_count();
        let need = n.saturating_mul(Fluid::BYTES_PER_PARTICLE as u64);
        let have = machine_memory();
        if need > have / 10 * 8 {
            return Err(invalid(
                text,
                o,
                "discretization.dx",
                format!(
                    "dx = {} gives {n} fluid particles, which need about {:.1} GiB; this machine has {:.1} GiB",
                    d.dx,
                    need as f64 / (1u64 << 30) as f64,
                    have as f64 / (1u64 << 30) as f64
                ),
            ));
        }
        Ok(())
    }
}
