//! The wavemakers of a case: the water in front of each paddle, their checks, and what
//! `sphfsi check` says of the wave each makes (stroke, wavelength, kd, the limits of the
//! theory).

use super::locate::invalid;
use super::motion::{MotionSpec, PaddleType};
use super::{BodyKind, Case};
use crate::error::CaseError;
use crate::math::{Vec2, to_parry};
use crate::waves::wavemaker::PaddleKind;
use crate::waves::{Paddle, RegularWave};
use parry2d_f64::math::Pose;

/// The water column just in front of a paddle (on its +x side), from the fluid blocks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaterColumn {
    /// Where it is measured: dx in front of the paddle's face (m).
    pub x: f64,
    /// Its bed (the lowest block bottom there) (m).
    pub bottom: f64,
    /// Its still level (the highest top of the blocks' water there) (m).
    pub top: f64,
}

/// What `sphfsi check` reports of a wavemaker.
#[derive(Debug, Clone)]
pub struct WavemakerReport {
    /// The body's name.
    pub body: String,
    /// Piston or flap.
    pub kind: PaddleKind,
    /// The resolved paddle motion and its wave.
    pub paddle: Paddle,
    /// Warnings: a wave beyond the breaking limit, or outside second-order theory.
    pub warnings: Vec<String>,
}

impl Case {
    /// The water in front of body `name`: the fluid blocks spanning the point dx beyond
    /// the body's largest x at its initial pose. None if no block does.
    pub fn water_in_front(&self, name: &str) -> Option<WaterColumn> {
        let x = self.in_front_of(name)?;
        let blocks = self
            .fluid
            .blocks
            .iter()
            .filter(|k| k.min[0] <= x && x <= k.max[0]);
        let dx = self.discretization.dx;
        let (bottom, top) = blocks.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), k| {
            (lo.min(k.min[1]), hi.max(k.water_top(dx)))
        });
        (bottom <= top).then_some(WaterColumn { x, bottom, top })
    }

    /// Every wavemaker's paddle and what its wave is beyond.
    pub fn wavemakers(&self) -> Vec<WavemakerReport> {
        self.bodies
            .iter()
            .filter_map(|(name, b)| {
                let (w, kind) = match b.motion.as_ref()? {
                    MotionSpec::Piston(w) => (w, PaddleKind::Piston),
                    MotionSpec::Flap(w) => (w, PaddleKind::Flap),
                    _ => return None,
                };
                let paddle = Paddle::new(w, kind, self.g());
                let wave = &paddle.wave;
                let mut warnings = Vec::new();
                if w.height > wave.miche_limit() {
                    warnings.push(format!(
                        "H = {} m is above the breaking limit {:.4} m (Miche: 0.142 L tanh kd): \
                         the wave breaks",
                        w.height,
                        wave.miche_limit()
                    ));
                }
                if wave.ursell() > RegularWave::URSELL_LIMIT {
                    warnings.push(format!(
                        "the Ursell number H L²/d³ = {:.1} is above {:.1}: the wave is outside \
                         second-order Stokes theory (a cnoidal wave; the paddle's theory \
                         holds less well)",
                        wave.ursell(),
                        RegularWave::URSELL_LIMIT
                    ));
                }
                Some(WavemakerReport {
                    body: name.clone(),
                    kind,
                    paddle,
                    warnings,
                })
            })
            .collect()
    }

    /// Refuses a wavemaker that cannot make its wave: non-positive height, period or depth,
    /// an order other than 1 or 2 (2 on a flap), a negative ramp, one on a body that is
    /// not kinematic, a flap without its hinge (or a piston with one), a hinge not below
    /// the still level, and a depth that disagrees with the water in front of the paddle
    /// by more than dx.
    pub(super) fn check_wavemakers(&self, text: &str, o: &str) -> Result<(), CaseError> {
        for (name, b) in &self.bodies {
            let Some(motion) = &b.motion else { continue };
            let key = format!("bodies.{name}.motion");
            let bad = |m: String| Err(invalid(text, o, &key, m));
            if let MotionSpec::File(f) = motion {
                if b.kind != BodyKind::Kinematic {
                    return bad(format!(
                        "a paddle's signal moves a kinematic body; this one is {:?} (give \
                         kind = \"kinematic\")",
                        b.kind
                    )
                    .to_lowercase());
                }
                match (f.paddle, f.hinge) {
                    (PaddleType::Flap, None) => {
                        return bad("a flap's signal needs its `hinge` = [x, y] (m)".into());
                    }
                    (PaddleType::Piston, Some(_)) => {
                        return bad(
                            "a piston has no hinge (for a flap give paddle = \"flap\")".into()
                        );
                    }
                    _ => {}
                }
                continue;
            }
            let Some(w) = motion.wavemaker() else {
                continue;
            };
            if b.kind != BodyKind::Kinematic {
                return bad(format!(
                    "a wavemaker moves a kinematic body; this one is {:?} (give kind = \
                     \"kinematic\")",
                    b.kind
                )
                .to_lowercase());
            }
            for (field, v) in [
                ("height", w.height),
                ("period", w.period),
                ("depth", w.depth),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return bad(format!("{field} must be a positive number, got {v}"));
                }
            }
            if !(w.ramp.is_finite() && w.ramp >= 0.0) {
                return bad(format!(
                    "ramp (periods) must be zero or positive, got {}",
                    w.ramp
                ));
            }
            let flap = matches!(motion, MotionSpec::Flap(_));
            match (w.order, flap) {
                (1, _) | (2, false) => {}
                (2, true) => {
                    return bad(
                        "order = 2 is for pistons (Madsen 1971); a flap takes order = 1".into(),
                    );
                }
                (n, _) => return bad(format!("order must be 1 or 2, got {n}")),
            }
            match (flap, w.hinge) {
                (true, None) => {
                    return bad("a flap needs its `hinge` = [x, y] (m), at the bed".into());
                }
                (false, Some(_)) => {
                    return bad("a piston has no hinge (for a flap give type = \"flap\")".into());
                }
                _ => {}
            }
            let Some(water) = self.water_in_front(name) else {
                return bad(format!(
                    "no fluid block in front of the paddle (at x = {:.4} m, dx beyond its \
                     face): a wavemaker pushes the water on its +x side",
                    self.in_front_of(name).unwrap_or(f64::NAN)
                ));
            };
            let column = water.top - water.bottom;
            let dx = self.discretization.dx;
            if (column - w.depth).abs() > dx {
                return bad(format!(
                    "depth = {} m, but the water in front of the paddle (x = {:.4} m) is {:.4} m \
                     deep (from {:.4} to {:.4} m), more than dx = {dx} apart",
                    w.depth, water.x, column, water.bottom, water.top
                ));
            }
            if let Some(h) = w.hinge
                && h[1] >= water.top
            {
                return bad(format!(
                    "the hinge at y = {} m is not below the still level {:.4} m",
                    h[1], water.top
                ));
            }
        }
        Ok(())
    }

    /// Where [`Case::water_in_front`] looks: dx beyond body `name`'s largest x.
    fn in_front_of(&self, name: &str) -> Option<f64> {
        let b = self.bodies.get(name)?;
        let shape = b.shape.parry().ok()?;
        let pose = Pose::new(to_parry(Vec2::new(b.position[0], b.position[1])), b.angle);
        Some(shape.compute_aabb(&pose).maxs.x + self.discretization.dx)
    }
}
