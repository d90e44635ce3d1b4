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
    /// Constant velocity and rate of turn (about `pivot`, or the frame's origin).
    Constant {
        /// m/s.
        velocity: Vec2,
        /// rad/s.
        angular_velocity: f64,
        /// m.
        pivot: Option<Vec2>,
    },
    /// From rest, constant acceleration reached through a raised cosine over `ramp`.
    UniformAcceleration {
        /// m/s².
        acceleration: Vec2,
        /// s.
        ramp: f64,
    },
    /// `x = x0 + A sin ωt`, `θ = θ0 + A_θ sin ωt` (about `pivot`, or the frame's origin).
    Oscillation {
        /// m.
        amplitude: Vec2,
        /// rad.
        angle_amplitude: f64,
        /// rad/s.
        omega: f64,
        /// m.
        pivot: Option<Vec2>,
        /// When it stops and holds its pose (s).
        stop: f64,
    },
    /// A piston: the pose moves along x by the paddle's displacement.
    Piston(Paddle),
    /// A translation along `axis` (x: a piston or a sway; y: a heave) by a measured
    /// displacement.
    Signal {
        /// The displacement (m).
        signal: Arc<Signal>,
        /// Unit direction.
        axis: Vec2,
    },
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

/// A rigid frame's state at one time: the image of the frame's origin and its angle,
/// and their first and second time derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Where the frame's origin is (m).
    pub origin: Vec2,
    /// The frame's angle (rad).
    pub angle: f64,
    /// The velocity of the frame's origin (m/s).
    pub velocity: Vec2,
    /// Rate of turn (rad/s).
    pub angular_velocity: f64,
    /// The acceleration of the frame's origin (m/s²).
    pub acceleration: Vec2,
    /// Angular acceleration (rad/s²).
    pub angular_acceleration: f64,
}

/// A motion's parts at one time: the turn about a pivot (none: about the frame's origin)
/// and the translation, each with its first and second derivatives.
struct Parts {
    pivot: Option<Vec2>,
    turn: [f64; 3],
    shift: [Vec2; 3],
}

impl Parts {
    fn translation(shift: [Vec2; 3]) -> Self {
        Parts {
            pivot: None,
            turn: [0.0; 3],
            shift,
        }
    }
}

/// `f` and its first two derivatives at `t` by central differences over `delta`: for the
/// wavemakers' closed forms, whose derivatives are not written out (their truncation
/// error, ~δ²/6 of the third derivative, is ~10⁻⁸ of the motion's at δ = 10⁻⁴ T).
fn differentiate(f: impl Fn(f64) -> f64, t: f64, delta: f64) -> [f64; 3] {
    let (a, b, c) = (f(t - delta), f(t), f(t + delta));
    [
        b,
        (c - a) / (2.0 * delta),
        (c - 2.0 * b + a) / (delta * delta),
    ]
}

impl Motion {
    /// `spec` resolved under gravity `g`; `still_level` is the water's level in front of a
    /// flap (its lever arm is the height of the still level above the hinge).
    pub fn new(spec: &MotionSpec, g: f64, still_level: f64) -> Self {
        let point = |p: &Option<[f64; 2]>| p.map(|q| Vec2::new(q[0], q[1]));
        match spec {
            MotionSpec::Constant {
                velocity,
                angular_velocity,
                pivot,
            } => Motion::Constant {
                velocity: Vec2::new(velocity[0], velocity[1]),
                angular_velocity: *angular_velocity,
                pivot: point(pivot),
            },
            MotionSpec::UniformAcceleration { acceleration, ramp } => Motion::UniformAcceleration {
                acceleration: Vec2::new(acceleration[0], acceleration[1]),
                ramp: *ramp,
            },
            MotionSpec::Oscillation {
                amplitude,
                angle_amplitude,
                period,
                pivot,
                cycles,
            } => Motion::Oscillation {
                amplitude: Vec2::new(amplitude[0], amplitude[1]),
                angle_amplitude: *angle_amplitude,
                omega: 2.0 * std::f64::consts::PI / period,
                pivot: point(pivot),
                stop: cycles.map_or(f64::INFINITY, |n| n * period),
            },
            MotionSpec::Piston(w) => Motion::Piston(Paddle::new(w, PaddleKind::Piston, g)),
            // The signal is read when the case is loaded; a spec built otherwise holds still.
            MotionSpec::File(f) => match (&f.signal, f.paddle) {
                (Some(s), PaddleType::Piston | PaddleType::Heave) => Motion::Signal {
                    signal: s.clone(),
                    axis: if f.paddle == PaddleType::Heave {
                        Vec2::new(0.0, 1.0)
                    } else {
                        Vec2::new(1.0, 0.0)
                    },
                },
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
                    pivot: None,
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

    /// The motion with `pivot` as the point its rotation turns about where the spec named
    /// none (a wall's: the centre of its bounding box).
    pub fn pivoting_about(mut self, default: Vec2) -> Self {
        match &mut self {
            Motion::Constant { pivot, .. } | Motion::Oscillation { pivot, .. } => {
                pivot.get_or_insert(default);
            }
            _ => {}
        }
        self
    }

    /// The point the rotation turns about, if any.
    pub fn pivot(&self) -> Option<Vec2> {
        match *self {
            Motion::Constant { pivot, .. } | Motion::Oscillation { pivot, .. } => pivot,
            Motion::FlapSignal { hinge, .. } | Motion::Flap { hinge, .. } => Some(hinge),
            _ => None,
        }
    }

    /// The turn and the translation at `t` (from rest before t = 0).
    fn parts(&self, t: f64) -> Parts {
        let zero = Vec2::zeros();
        match *self {
            Motion::Constant {
                velocity,
                angular_velocity,
                pivot,
            } => Parts {
                pivot,
                turn: [angular_velocity * t, angular_velocity, 0.0],
                shift: [velocity * t, velocity, zero],
            },
            Motion::UniformAcceleration { acceleration, ramp } => {
                Parts::translation(accelerating(acceleration, ramp, t))
            }
            Motion::Oscillation {
                amplitude,
                angle_amplitude,
                omega,
                pivot,
                stop,
            } => {
                // Held where it stopped, at rest.
                let (t, rate) = if t > stop { (stop, 0.0) } else { (t, 1.0) };
                let (s, c) = libm::sincos(omega * t);
                let c = c * rate;
                let w2 = omega * omega * rate;
                Parts {
                    pivot,
                    turn: [
                        angle_amplitude * s,
                        angle_amplitude * omega * c,
                        -angle_amplitude * w2 * s,
                    ],
                    shift: [
                        amplitude * s,
                        amplitude * (omega * c),
                        amplitude * (-w2 * s),
                    ],
                }
            }
            Motion::Piston(paddle) => {
                let delta = 1e-4 * paddle.wave.period;
                let [x, v, a] = differentiate(|t| paddle.displacement(t), t, delta);
                let along = |s: f64| Vec2::new(s, 0.0);
                Parts::translation([along(x), along(v), along(a)])
            }
            Motion::Signal { ref signal, axis } => {
                let [x, v, a] = signal.derivatives(t);
                Parts::translation([axis * x, axis * v, axis * a])
            }
            Motion::FlapSignal { ref signal, hinge } => {
                // A top moved towards +x turns the body clockwise.
                let [a, w, dw] = signal.derivatives(t);
                Parts {
                    pivot: Some(hinge),
                    turn: [-a, -w, -dw],
                    shift: [zero; 3],
                }
            }
            Motion::Flap {
                paddle,
                hinge,
                lever,
            } => {
                // A face moved towards +x at the still level turns the body clockwise.
                let delta = 1e-4 * paddle.wave.period;
                let turn = |t: f64| -libm::atan2(paddle.displacement(t), lever);
                Parts {
                    pivot: Some(hinge),
                    turn: differentiate(turn, t, delta),
                    shift: [zero; 3],
                }
            }
        }
    }

    /// The pose (translation, angle) at time `t` of a body whose pose at t = 0 is `pose0`.
    pub fn pose(&self, t: f64, pose0: (Vec2, f64)) -> (Vec2, f64) {
        let k = self.kinematics(t, pose0);
        (k.origin, k.angle)
    }

    /// The state at `t` of a frame whose pose at t = 0 is `pose0`: its origin turned
    /// about the pivot, then translated.
    pub fn kinematics(&self, t: f64, pose0: (Vec2, f64)) -> Kinematics {
        let (p0, a0) = pose0;
        let Parts { pivot, turn, shift } = self.parts(t);
        // The arm from the pivot to the origin, turned: r = R(θ)(p0 − c).
        let (c, arm) = match pivot {
            Some(c) => {
                let (s, cos) = libm::sincos(turn[0]);
                let r = p0 - c;
                (c, Vec2::new(cos * r.x - s * r.y, s * r.x + cos * r.y))
            }
            None => (p0, Vec2::zeros()),
        };
        let across = Vec2::new(-arm.y, arm.x);
        Kinematics {
            origin: c + arm + shift[0],
            angle: a0 + turn[0],
            velocity: across * turn[1] + shift[1],
            angular_velocity: turn[1],
            acceleration: across * turn[2] - arm * (turn[1] * turn[1]) + shift[2],
            angular_acceleration: turn[2],
        }
    }
}

/// The displacement, velocity and acceleration at `t` of a start from rest at constant
/// acceleration `a`, reached through `a (1 − cos(π t/T))/2` over the ramp `T`.
fn accelerating(a: Vec2, ramp: f64, t: f64) -> [Vec2; 3] {
    if t <= 0.0 {
        return [Vec2::zeros(); 3];
    }
    if t < ramp {
        let k = std::f64::consts::PI / ramp;
        let (s, c) = libm::sincos(k * t);
        return [
            a * (0.5 * (0.5 * t * t - (1.0 - c) / (k * k))),
            a * (0.5 * (t - s / k)),
            a * (0.5 * (1.0 - c)),
        ];
    }
    // Past the ramp: the state at its end, then constant acceleration.
    let k = std::f64::consts::PI / ramp.max(f64::MIN_POSITIVE);
    let (x_end, v_end) = if ramp > 0.0 {
        (0.5 * (0.5 * ramp * ramp - 2.0 / (k * k)), 0.5 * ramp)
    } else {
        (0.0, 0.0)
    };
    let tau = t - ramp;
    [
        a * (x_end + v_end * tau + 0.5 * tau * tau),
        a * (v_end + tau),
        a,
    ]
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
