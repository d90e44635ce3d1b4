//! The wave flume's regions in the case file: absorbing zones (`[damping.<name>]`) and
//! free-surface gauges (`[gauges.<name>]`), and their checks.

use super::Case;
use super::locate::invalid;
use crate::error::CaseError;
use crate::math::Vec2;
use serde::{Deserialize, Serialize};

/// An absorbing zone: the fluid's velocity relaxed towards zero at a rate that grows from
/// nothing at `x[0]` to `rate` at `x[1]` (quadratically, so smoothly), over the band
/// between them and nowhere else.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingSpec {
    /// Where the damping starts (0) and where it is full (m); `x[1] < x[0]` for a zone
    /// at the flume's left end.
    pub x: [f64; 2],
    /// The band in y it is limited to (m); all heights without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<[f64; 2]>,
    /// The relaxation rate at full damping (1/s): each step multiplies the velocity by
    /// `exp(−rate · ξ² · dt)`, ξ the fraction of the way from `x[0]` to `x[1]`.
    #[serde(default = "default_rate")]
    pub rate: f64,
}

fn default_rate() -> f64 {
    10.0
}

/// A wave gauge: the free-surface elevation at `x`, written to `gauges.csv`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaugeSpec {
    /// Where it stands (m).
    pub x: f64,
    /// The still level the elevation is measured from (m); the surface the gauge
    /// measures at t = 0 without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level: Option<f64>,
    /// A wall whose frame the gauge is in (a gauge on a moving tank): `x` and `level` are
    /// then the tank's, at its place at t = 0, and the gauge's line turns with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<String>,
}

/// Whether `name` may name a file or a CSV column: letters, digits, '_' or '-'.
pub(super) fn is_plain_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

impl Case {
    /// Refuses a `frame` that names no wall of the case.
    pub(super) fn check_frame(
        &self,
        text: &str,
        o: &str,
        key: &str,
        frame: Option<&str>,
    ) -> Result<(), CaseError> {
        match frame {
            Some(w) if !self.walls.contains_key(w) => Err(invalid(
                text,
                o,
                &format!("{key}.frame"),
                format!(
                    "names no wall: `{w}` is not one of [walls.*] ({})",
                    self.walls.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            )),
            _ => Ok(()),
        }
    }

    /// The still level at `x`: the highest top of the water of the fluid blocks spanning
    /// it (their lattice's top edge, [`super::BlockSpec::water_top`]).
    pub fn still_level_at(&self, x: f64) -> Option<f64> {
        let dx = self.discretization.dx;
        self.fluid
            .blocks
            .iter()
            .filter(|b| b.min[0] <= x && x <= b.max[0])
            .map(|b| b.water_top(dx))
            .reduce(f64::max)
    }

    /// The level gauge `g` measures the elevation from: its own, or the still level at it.
    pub fn gauge_level(&self, g: &GaugeSpec) -> Option<f64> {
        g.level.or_else(|| self.still_level_at(g.x))
    }

    /// Refuses damping zones and gauges with names that cannot be columns, values that
    /// are not finite, a zone of zero length or a rate that is not positive, and a gauge
    /// interval that is not positive.
    pub(super) fn validate_regions(&self, text: &str, o: &str) -> Result<(), CaseError> {
        for (name, d) in &self.damping {
            let key = format!("damping.{name}");
            let bad = |k: &str, m: String| Err(invalid(text, o, &format!("{key}{k}"), m));
            if d.x
                .iter()
                .chain(d.y.iter().flatten())
                .any(|v| !v.is_finite())
            {
                return bad("", "x and y must be finite".into());
            }
            if d.x[0] == d.x[1] {
                return bad(
                    ".x",
                    format!(
                        "the zone has zero length (x = [{}, {}]): give where the damping starts \
                         and where it is full, a wavelength or more apart",
                        d.x[0], d.x[1]
                    ),
                );
            }
            if let Some(y) = d.y
                && y[0] >= y[1]
            {
                return bad(".y", format!("y = [{}, {}] must rise", y[0], y[1]));
            }
            if !(d.rate.is_finite() && d.rate > 0.0) {
                return bad(
                    ".rate",
                    format!("must be a positive number (1/s), got {}", d.rate),
                );
            }
        }
        for (name, g) in &self.gauges {
            let key = format!("gauges.{name}");
            if !is_plain_name(name) {
                return Err(invalid(
                    text,
                    o,
                    &key,
                    "a gauge name must be letters, digits, '_' or '-' (it names a column of \
                     gauges.csv)",
                ));
            }
            if !g.x.is_finite() || g.level.is_some_and(|l| !l.is_finite()) {
                return Err(invalid(text, o, &key, "x and level must be finite"));
            }
            self.check_frame(text, o, &key, g.frame.as_deref())?;
            if self.gauge_level(g).is_none() {
                return Err(invalid(
                    text,
                    o,
                    &key,
                    format!(
                        "no fluid block spans x = {}, so the gauge has no still level: give \
                         its `level` (m)",
                        g.x
                    ),
                ));
            }
        }
        if let Some(i) = self.output.gauge_interval
            && !(i.is_finite() && i > 0.0)
        {
            return Err(invalid(
                text,
                o,
                "output.gauge_interval",
                format!("must be a positive time (s), got {i}"),
            ));
        }
        Ok(())
    }

    /// Refuses a probe's end, a gauge or a damping zone outside the domain `[lo, hi]`.
    pub(super) fn check_regions_in_domain(
        &self,
        text: &str,
        o: &str,
        (lo, hi): (Vec2, Vec2),
    ) -> Result<(), CaseError> {
        let domain = format!("the domain [{}, {}] × [{}, {}]", lo.x, hi.x, lo.y, hi.y);
        let in_x = |x: f64| lo.x <= x && x <= hi.x;
        for (name, p) in &self.probes {
            for (end, q) in [("from", p.from), ("to", p.to)] {
                if !(in_x(q[0]) && lo.y <= q[1] && q[1] <= hi.y) {
                    return Err(invalid(
                        text,
                        o,
                        &format!("probes.{name}.{end}"),
                        format!("the point ({}, {}) lies outside {domain}", q[0], q[1]),
                    ));
                }
            }
        }
        for (name, g) in &self.gauges {
            if !in_x(g.x) {
                return Err(invalid(
                    text,
                    o,
                    &format!("gauges.{name}.x"),
                    format!("x = {} lies outside {domain}", g.x),
                ));
            }
        }
        for (name, d) in &self.damping {
            if !(in_x(d.x[0]) && in_x(d.x[1])) {
                return Err(invalid(
                    text,
                    o,
                    &format!("damping.{name}.x"),
                    format!("x = [{}, {}] reaches outside {domain}", d.x[0], d.x[1]),
                ));
            }
        }
        Ok(())
    }
}
