//! Walls that move (`walls.<name>.motion`, a moving tank): their motions resolved, the
//! space they sweep, and what a moving wall cannot be.
//!
//! A wall's frame is the world at t = 0: its boundary particles' positions then are their
//! positions in the frame, and the motion carries the frame (its origin turned about the
//! pivot, then translated), so a point `q` of the wall is at `origin + R(angle) q`.

use super::Case;
use super::geometry::WallGeometry;
use super::locate::invalid;
use super::motion::{MotionSpec, PaddleType};
use crate::coupling::motion::Motion;
use crate::error::CaseError;
use crate::math::Vec2;

/// Samples of a motion over the run when the space it sweeps is measured: fine enough
/// that an oscillation of the run's length over 60 periods is sampled 32 times a period
/// (its extremes then within 0.5 % of the amplitude, well inside the domain's padding).
const SWEEP_SAMPLES: usize = 2000;

/// A wall that moves, resolved.
#[derive(Debug, Clone)]
pub struct MovingWall {
    /// Its index among the boundary's owners (the walls come first, in case order).
    pub owner: u32,
    /// Its name in the case.
    pub name: String,
    /// The motion of its frame, turning about its pivot.
    pub motion: Motion,
    /// The point its moment is taken about, in its frame: the pivot, or the centre of
    /// its bounding box.
    pub reference: Vec2,
}

impl WallGeometry {
    /// The centre of the wall's bounding box (m).
    pub fn centre(&self) -> Vec2 {
        let (mut lo, mut hi) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
        for p in &self.outline {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        0.5 * (lo + hi)
    }
}

/// `q` turned by `angle` (rad, counter-clockwise).
fn turned(q: Vec2, angle: f64) -> Vec2 {
    let (s, c) = libm::sincos(angle);
    Vec2::new(c * q.x - s * q.y, s * q.x + c * q.y)
}

impl Case {
    /// The walls that move (settling-only walls never do), in case order.
    pub fn moving_walls(&self, walls: &[WallGeometry]) -> Vec<MovingWall> {
        self.walls
            .values()
            .zip(walls)
            .enumerate()
            .filter_map(|(k, (spec, w))| {
                let m = spec.motion()?;
                let centre = w.centre();
                let motion = Motion::new(m, self.g(), 0.0).pivoting_about(centre);
                Some(MovingWall {
                    owner: k as u32,
                    name: w.name.clone(),
                    reference: motion.pivot().unwrap_or(centre),
                    motion,
                })
            })
            .collect()
    }

    /// Whether any wall moves.
    pub fn has_moving_walls(&self) -> bool {
        self.walls.values().any(|w| w.motion().is_some())
    }

    /// The box the moving walls' outlines sweep from t = 0 to `time.end`; `None` when no
    /// wall moves.
    pub(super) fn swept_by_walls(&self, walls: &[WallGeometry]) -> Option<(Vec2, Vec2)> {
        let moving = self.moving_walls(walls);
        if moving.is_empty() {
            return None;
        }
        let (mut lo, mut hi) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
        for (a, b) in moving.iter().filter_map(|m| self.swept_by_wall(walls, m)) {
            lo = lo.inf(&a);
            hi = hi.sup(&b);
        }
        Some((lo, hi))
    }

    /// The box moving wall `m`'s outline sweeps from t = 0 to `time.end`.
    pub fn swept_by_wall(&self, walls: &[WallGeometry], m: &MovingWall) -> Option<(Vec2, Vec2)> {
        let wall = walls.get(m.owner as usize)?;
        let (mut lo, mut hi) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
        for (_, p) in self.sweep(wall, &m.motion) {
            lo = lo.inf(&p);
            hi = hi.sup(&p);
        }
        Some((lo, hi))
    }

    /// Every point of the outline of `wall` at every sampled time, with its time.
    fn sweep<'a>(
        &self,
        wall: &'a WallGeometry,
        motion: &'a Motion,
    ) -> impl Iterator<Item = (f64, Vec2)> + 'a {
        let end = self.time.end;
        (0..=SWEEP_SAMPLES).flat_map(move |i| {
            let t = end * i as f64 / SWEEP_SAMPLES as f64;
            let k = motion.kinematics(t, (Vec2::zeros(), 0.0));
            wall.outline
                .iter()
                .map(move |&q| (t, k.origin + turned(q, k.angle)))
        })
    }

    /// Refuses a wall motion that cannot run: a wavemaker's (a body's), one on a
    /// settling-only gate, a pivot or number that is not finite, a period that is not
    /// positive, a negative ramp, a flap signal without its pivot, a surface velocity on
    /// top of the motion, a wall at a periodic side, and a wall that leaves a given domain.
    pub(super) fn validate_wall_motions(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let walls = super::geometry::wall_geometry(self);
        let support = 2.0 * self.h();
        for (spec, w) in self.walls.values().zip(&walls) {
            let Some(m) = spec.motion() else { continue };
            let key = format!("walls.{}.motion", w.name);
            let bad = |k: &str, msg: String| Err(invalid(text, o, k, msg));
            if let Some(p) = m.pivot()
                && p.iter().any(|v| !v.is_finite())
            {
                let which = if matches!(m, MotionSpec::File(_)) {
                    "hinge"
                } else {
                    "pivot"
                };
                return bad(&format!("{key}.{which}"), "must be finite".into());
            }
            if m.numbers().iter().any(|v| !v.is_finite()) {
                return bad(&key, "every number of the motion must be finite".into());
            }
            match m {
                MotionSpec::Piston(_) | MotionSpec::Flap(_) => {
                    return bad(
                        &key,
                        "a wavemaker is a kinematic body (bodies.<name> with kind = \
                         \"kinematic\"); a wall moves by type = \"constant\", \
                         \"uniform_acceleration\", \"oscillation\" or \"file\""
                            .into(),
                    );
                }
                MotionSpec::Oscillation { period, .. } if *period <= 0.0 => {
                    return bad(&key, format!("period must be positive, got {period}"));
                }
                MotionSpec::Oscillation {
                    cycles: Some(n), ..
                } if *n <= 0.0 => {
                    return bad(&key, format!("cycles must be positive, got {n}"));
                }
                MotionSpec::UniformAcceleration { ramp, .. } if *ramp < 0.0 => {
                    return bad(&key, format!("ramp must be zero or positive, got {ramp} s"));
                }
                MotionSpec::File(f) => match (f.paddle, f.hinge) {
                    (PaddleType::Flap, None) => {
                        return bad(
                            &key,
                            "an angle signal turns the wall about its `pivot` = [x, y] (m)".into(),
                        );
                    }
                    (PaddleType::Piston | PaddleType::Heave, Some(_)) => {
                        return bad(
                            &key,
                            "a displacement signal has no pivot (for an angle give paddle = \
                             \"flap\")"
                                .into(),
                        );
                    }
                    _ => {}
                },
                _ => {}
            }
            if spec.settling_only() {
                return bad(
                    &key,
                    "a settling-only wall (a gate) is removed at t = 0, when the motion would \
                     start: remove settling_only or the motion"
                        .into(),
                );
            }
            let c = spec.conditions();
            if c.velocity != [0.0, 0.0] || c.tangential_speed != 0.0 {
                return bad(
                    &format!("walls.{}.conditions", w.name),
                    "a moving wall's velocity is its motion's: remove conditions.velocity \
                     and conditions.tangential_speed"
                        .into(),
                );
            }
            if let Some(t) = &c.temperature
                && t.depends_on_space()
            {
                return bad(
                    &format!("walls.{}.conditions.temperature", w.name),
                    "a moving wall's temperature may depend on t only, not on x or y".into(),
                );
            }
            let motion = Motion::new(m, self.g(), 0.0).pivoting_about(w.centre());
            for (a, axis) in ["x", "y"].iter().enumerate() {
                let Some((lo, hi)) = self.periodic.axes()[a] else {
                    continue;
                };
                if let Some((t, p)) = self
                    .sweep(w, &motion)
                    .find(|(_, p)| p[a] < lo + support || p[a] > hi - support)
                {
                    return bad(
                        &key,
                        format!(
                            "the wall reaches {axis} = {:.4} m at t = {t:.4} s, within a kernel \
                             support (2h = {support} m) of the periodic side of periodic.{axis} \
                             = [{lo}, {hi}]: its particles would be seen across the seam; a \
                             moving wall must stay clear of a periodic axis's sides",
                            p[a]
                        ),
                    );
                }
            }
            if let Some(d) = &self.domain
                && let Some((t, p)) = self.sweep(w, &motion).find(|(_, p)| {
                    (0..2).any(|a| {
                        self.periodic.axes()[a].is_none() && (p[a] < d.min[a] || p[a] > d.max[a])
                    })
                })
            {
                return bad(
                    &key,
                    format!(
                        "the wall reaches ({:.4}, {:.4}) m at t = {t:.4} s, outside the domain \
                         [{}, {}] × [{}, {}]: widen the domain (or leave it out, to cover the \
                         motion) or shorten the motion",
                        p.x, p.y, d.min[0], d.max[0], d.min[1], d.max[1]
                    ),
                );
            }
        }
        Ok(())
    }
}
