//! Checks of what the fluid meets: the walls' shapes and conditions, the bodies and
//! joints, and the periodic axes (which no wall may cross and no body may use).

use super::bodies::{BodyKind, BodySpec, JointSpec};
use super::locate::{invalid, positive};
use super::motion::MotionSpec;
use super::{Case, WallSpec};
use crate::error::CaseError;
use std::collections::BTreeMap;

impl Case {
    /// Each wall's coordinates must be finite and its shape possible: a polyline of at
    /// least two points, no two consecutive ones the same; a box of positive size; a
    /// segment with two distinct ends.
    pub(super) fn validate_wall_shapes(&self, text: &str, o: &str) -> Result<(), CaseError> {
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
        Ok(())
    }

    /// Wall conditions must be possible: no-slip and heated walls need dummy particles (a
    /// single line of repulsive particles does not fill the kernel support, so it cannot
    /// carry a viscous or heat flux), a wall velocity needs no-slip and must be tangential,
    /// a wall temperature needs the energy equation.
    pub(super) fn validate_wall_conditions(&self, text: &str, o: &str) -> Result<(), CaseError> {
        use crate::boundary::BoundaryModel;
        let adami = self.boundary.model == BoundaryModel::Adami;
        let geometry = super::geometry::wall_geometry(self);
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

    /// A periodic axis needs at least three neighbour cells across its period, fluid inside
    /// the period, no wall across it (only walls that run along the axis may reach the
    /// seam) and no rigid bodies (rapier does not know the seam).
    pub(super) fn validate_periodic(&self, text: &str, o: &str) -> Result<(), CaseError> {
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
            for w in super::geometry::wall_geometry(self) {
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
}

/// Checks the bodies and joints of a case.
pub(super) fn validate_bodies(
    bodies: &BTreeMap<String, BodySpec>,
    joints: &BTreeMap<String, JointSpec>,
    text: &str,
    origin: &str,
) -> Result<(), CaseError> {
    for (name, b) in bodies {
        let key = format!("bodies.{name}");
        b.shape
            .check()
            .map_err(|m| invalid(text, origin, &format!("{key}.shape"), m))?;
        match (b.density, b.mass) {
            (Some(_), Some(_)) => {
                return Err(invalid(
                    text,
                    origin,
                    &format!("{key}.mass"),
                    "give density or mass, not both",
                ));
            }
            (Some(d), None) if !(d.is_finite() && d > 0.0) => {
                return Err(invalid(
                    text,
                    origin,
                    &format!("{key}.density"),
                    format!("must be a positive number, got {d}"),
                ));
            }
            (None, Some(m)) if !(m.is_finite() && m > 0.0) => {
                return Err(invalid(
                    text,
                    origin,
                    &format!("{key}.mass"),
                    format!("must be a positive number, got {m}"),
                ));
            }
            (None, None) if b.kind == BodyKind::Dynamic => {
                return Err(invalid(
                    text,
                    origin,
                    &key,
                    "a dynamic body needs `density` (kg/m³) or `mass` (kg/m)",
                ));
            }
            _ => {}
        }
        if b.kind == BodyKind::Kinematic && b.motion.is_none() {
            return Err(invalid(
                text,
                origin,
                &key,
                "a kinematic body needs a `motion`, e.g. motion = { type = \"oscillation\", amplitude = [0.1, 0.0], period = 1.0 }",
            ));
        }
        if let Some(MotionSpec::Oscillation { period, .. }) = &b.motion
            && !(period.is_finite() && *period > 0.0)
        {
            return Err(invalid(
                text,
                origin,
                &format!("{key}.motion"),
                "period must be positive",
            ));
        }
        match &b.motion {
            Some(MotionSpec::Oscillation {
                cycles: Some(n), ..
            }) if !(n.is_finite() && *n > 0.0) => {
                return Err(invalid(
                    text,
                    origin,
                    &format!("{key}.motion"),
                    format!("cycles must be positive, got {n}"),
                ));
            }
            Some(MotionSpec::UniformAcceleration { ramp, .. })
                if !(ramp.is_finite() && *ramp >= 0.0) =>
            {
                return Err(invalid(
                    text,
                    origin,
                    &format!("{key}.motion"),
                    format!("ramp must be zero or positive, got {ramp} s"),
                ));
            }
            _ => {}
        }
        if !(b.friction >= 0.0 && b.friction.is_finite()) {
            return Err(invalid(
                text,
                origin,
                &format!("{key}.friction"),
                format!("must be zero or positive, got {}", b.friction),
            ));
        }
        if !(0.0..=1.0).contains(&b.restitution) {
            return Err(invalid(
                text,
                origin,
                &format!("{key}.restitution"),
                format!("must be between 0 and 1, got {}", b.restitution),
            ));
        }
        finite_pose(b, &key, text, origin)?;
    }
    for (name, j) in joints {
        let (b1, b2) = match j {
            JointSpec::Revolute { body1, body2, .. }
            | JointSpec::Prismatic { body1, body2, .. } => (body1, body2),
        };
        for (k, b) in [("body1", Some(b1)), ("body2", b2.as_ref())] {
            if let Some(b) = b
                && !bodies.contains_key(b)
            {
                return Err(invalid(
                    text,
                    origin,
                    &format!("joints.{name}.{k}"),
                    format!("names an unknown body `{b}`"),
                ));
            }
        }
        finite_joint(j, &format!("joints.{name}"), text, origin)?;
        if let JointSpec::Prismatic { axis, .. } = j
            && axis[0] == 0.0
            && axis[1] == 0.0
        {
            return Err(invalid(
                text,
                origin,
                &format!("joints.{name}.axis"),
                "must not be zero",
            ));
        }
    }
    Ok(())
}

/// Refuses the first of `values` (named `key.<name>`) that is not finite: a body placed or
/// moving at infinity or NaN would run with NaN forces and poses, silently.
fn all_finite(
    values: &[(&str, &[f64])],
    key: &str,
    text: &str,
    origin: &str,
) -> Result<(), CaseError> {
    match values
        .iter()
        .find(|(_, v)| v.iter().any(|x| !x.is_finite()))
    {
        Some((name, _)) => Err(invalid(
            text,
            origin,
            &format!("{key}.{name}"),
            "must be finite",
        )),
        None => Ok(()),
    }
}

/// A body's pose, initial velocity and prescribed motion must be finite.
fn finite_pose(b: &BodySpec, key: &str, text: &str, origin: &str) -> Result<(), CaseError> {
    all_finite(
        &[
            ("position", &b.position),
            ("angle", &[b.angle]),
            ("velocity", &b.velocity),
            ("angular_velocity", &[b.angular_velocity]),
        ],
        key,
        text,
        origin,
    )?;
    let motion = b.motion.as_ref().map(|m| m.numbers()).unwrap_or_default();
    all_finite(&[("motion", &motion)], key, text, origin)
}

/// A joint's anchor, axis and limits must be finite.
fn finite_joint(j: &JointSpec, key: &str, text: &str, origin: &str) -> Result<(), CaseError> {
    let (anchor, axis, limits) = match j {
        JointSpec::Revolute { anchor, limits, .. } => (anchor, None, limits),
        JointSpec::Prismatic {
            anchor,
            axis,
            limits,
            ..
        } => (anchor, Some(axis), limits),
    };
    all_finite(
        &[
            ("anchor", anchor),
            ("axis", axis.map_or(&[][..], |a| &a[..])),
            ("limits", limits.as_ref().map_or(&[][..], |l| &l[..])),
        ],
        key,
        text,
        origin,
    )
}
