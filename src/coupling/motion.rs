//! A kinematic body's prescribed motion, resolved once from its [`MotionSpec`]: its pose
//! at any time, from which rapier takes its velocity.

use crate::case::{MotionSpec, PaddleType};
use crate::math::Vec2;
use crate::waves::Paddle;
use crate::waves::signal::Signal;
use crate::waves::wavemaker::PaddleKind;
use std::sync::Arc;

/// A prescribed motion, with everything it needs computed.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    /// Constant velocity and rate of turn.
    Constant {
        /// m/s.
        velocity: Vec2,
        /// rad/s.
        angular_velocity: f64,
    },
    /// `x = x0 + A sin ωt`, `θ = θ0 + A_θ sin ωt`.
    Oscillation {
        /// m.
        amplitude: Vec2,
        /// rad.
        angle_amplitude: f64,
        /// rad/s.
        omega: f64,
    },
    /// A piston: the pose moves along x by the paddle's displacement.
    Piston(Paddle),
    /// A piston driven by a measured displacement.
    PistonSignal(Arc<Signal>),
    /// A flap driven by a measured angle (positive: its top towards +x) about `hinge`.
    FlapSignal {
        /// The angle (rad).
        signal: Arc<Signal>,
        /// The point it turns about (m).
        hinge: Vec2,
    },
    /// A flap: the pose turns about `hinge` so that the paddle's face moves by the
    /// displacement at `lever` above the hinge (the still level).
    Flap {
        /// The displacement at the still level.
        paddle: Paddle,
        /// The point it turns about (m).
        hinge: Vec2,
        /// Height of the still level above the hinge (m).
        lever: f64,
    },
}

impl Motion {
    /// `spec` resolved under gravity `g`; `still_level` is the water's level in front of a
    /// flap (its lever arm is the height of the still level above the hinge).
    pub fn new(spec: &MotionSpec, g: f64, still_level: f64) -> Self {
        match spec {
            MotionSpec::Constant {
                velocity,
                angular_velocity,
            } => Motion::Constant {
                velocity: Vec2::new(velocity[0], velocity[1]),
                angular_velocity: *angular_velocity,
            },
            MotionSpec::Oscillation {
                amplitude,
                angle_amplitude,
                period,
            } => Motion::Oscillation {
                amplitude: Vec2::new(amplitude[0], amplitude[1]),
                angle_amplitude: *angle_amplitude,
                omega: 2.0 * std::f64::consts::PI / period,
            },
            MotionSpec::Piston(w) => Motion::Piston(Paddle::new(w, PaddleKind::Piston, g)),
            // The signal is read when the case is loaded; a spec built otherwise holds still.
            MotionSpec::File(f) => match (&f.signal, f.paddle) {
                (Some(s), PaddleType::Piston) => Motion::PistonSignal(s.clone()),
                (Some(s), PaddleType::Flap) => {
                    let h = f.hinge.unwrap_or_default();
                    Motion::FlapSignal {
                        signal: s.clone(),
                        hinge: Vec2::new(h[0], h[1]),
                    }
                }
                (None, _) => Motion::Constant {
                    velocity: Vec2::zeros(),
                    angular_velocity: 0.0,
                },
            },
            MotionSpec::Flap(w) => {
                let hinge = w.hinge.unwrap_or_default();
                Motion::Flap {
                    paddle: Paddle::new(w, PaddleKind::Flap, g),
                    hinge: Vec2::new(hinge[0], hinge[1]),
                    lever: still_level - hinge[1],
                }
            }
        }
    }

    /// The pose (translation, angle) at time `t` of a body whose pose at t = 0 is `pose0`.
    pub fn pose(&self, t: f64, pose0: (Vec2, f64)) -> (Vec2, f64) {
        let (p0, a0) = pose0;
        // The rotation of `p0` about `hinge` by `turn`.
        let about = |hinge: Vec2, turn: f64| {
            let (s, c) = libm::sincos(turn);
            let r = p0 - hinge;
            hinge + Vec2::new(c * r.x - s * r.y, s * r.x + c * r.y)
        };
        match *self {
            Motion::Constant {
                velocity,
                angular_velocity,
            } => (p0 + velocity * t, a0 + angular_velocity * t),
            Motion::Oscillation {
                amplitude,
                angle_amplitude,
                omega,
            } => {
                let s = libm::sin(omega * t);
                (p0 + amplitude * s, a0 + angle_amplitude * s)
            }
            Motion::Piston(paddle) => (p0 + Vec2::new(paddle.displacement(t), 0.0), a0),
            Motion::PistonSignal(ref s) => (p0 + Vec2::new(s.value(t), 0.0), a0),
            Motion::FlapSignal { ref signal, hinge } => {
                // A top moved towards +x turns the body clockwise.
                let turn = -signal.value(t);
                (about(hinge, turn), a0 + turn)
            }
            Motion::Flap {
                paddle,
                hinge,
                lever,
            } => {
                // A face moved towards +x at the still level turns the body clockwise.
                let turn = -libm::atan2(paddle.displacement(t), lever);
                (about(hinge, turn), a0 + turn)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::WavemakerSpec;

    /// A flap's point at the still level above the hinge moves horizontally by the
    /// paddle's displacement (to first order), and the hinge itself does not move.
    #[test]
    fn a_flap_turns_about_its_hinge() {
        let spec = MotionSpec::Flap(WavemakerSpec {
            height: 0.05,
            period: 2.0,
            depth: 0.5,
            order: 1,
            ramp: 0.0,
            phase: 0.0,
            hinge: Some([0.0, 0.0]),
        });
        let m = Motion::new(&spec, 9.81, 0.5);
        let Motion::Flap { paddle, .. } = m else {
            unreachable!()
        };
        let t = 0.5; // a quarter period: the full half stroke
        // The body's frame origin placed at the hinge stays there.
        let (p, a) = m.pose(t, (Vec2::zeros(), 0.0));
        assert!(p.norm() < 1e-15);
        // A point at the still level, carried by the body's rotation.
        let (s, c) = libm::sincos(a);
        let top = Vec2::new(-s * 0.5, c * 0.5);
        let x = paddle.displacement(t);
        assert!((top.x - x).abs() < 1e-2 * x, "{} {x}", top.x);
    }
}
