//! A wavemaker's paddle motion from the wave it is to make: the stroke from the linear
//! transfer function, the second harmonic of second-order generation (Madsen 1971), a
//! raised-cosine ramp, resolved once from the case.

use super::theory::RegularWave;
use crate::case::WavemakerSpec;
use std::f64::consts::PI;

/// A piston's or flap's horizontal displacement at the still level in time, resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paddle {
    /// The wave made.
    pub wave: RegularWave,
    /// Full stroke S of the first harmonic (m): `H / (H/S)`.
    pub stroke: f64,
    /// Amplitude of the second-harmonic displacement (m); 0 in linear generation.
    pub second: f64,
    /// Phase (rad).
    pub phase: f64,
    /// Duration of the ramp (s).
    pub ramp_time: f64,
}

/// What a paddle is: a piston moves its whole face, a flap turns about a hinge at the bed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PaddleKind {
    /// Translation along x.
    Piston,
    /// Rotation about a hinge.
    Flap,
}

impl Paddle {
    /// The paddle of `spec` under gravity `g`.
    pub fn new(spec: &WavemakerSpec, kind: PaddleKind, g: f64) -> Self {
        let wave = RegularWave::new(spec.height, spec.period, spec.depth, g);
        let ratio = match kind {
            PaddleKind::Piston => wave.piston_ratio(),
            PaddleKind::Flap => wave.flap_ratio(),
        };
        let second = if spec.order == 2 && kind == PaddleKind::Piston {
            wave.madsen_second_stroke()
        } else {
            0.0
        };
        Self {
            wave,
            stroke: spec.height / ratio,
            second,
            phase: spec.phase,
            ramp_time: spec.ramp * spec.period,
        }
    }

    /// Second-order Stokes theory's elevation (m) at `distance` in front of the paddle's
    /// face at rest, at time `t`, as the paddle makes it: a face displaced as
    /// `S/2 sin(ωt + φ)` makes the progressive wave `η(kx − ωt − φ)` (its crest where
    /// the face moves forward fastest). Holds once the wave train's front, travelling at
    /// the group speed, and the ramp behind it have passed ([`Paddle::settled_from`]).
    pub fn theory(&self, distance: f64, t: f64) -> f64 {
        let w = &self.wave;
        w.stokes2_elevation(w.k * distance - w.omega * t - self.phase)
    }

    /// When the wave at `distance` in front of the paddle is the full wave: the front's
    /// travel at the group speed, and the ramp (s).
    pub fn settled_from(&self, distance: f64) -> f64 {
        distance / self.wave.group_speed() + self.ramp_time
    }

    /// The ramp's factor at `t`: `(1 − cos(π t / t_r)) / 2` up to `t_r`, then 1.
    fn ramp(&self, t: f64) -> f64 {
        if t >= self.ramp_time {
            1.0
        } else if t <= 0.0 {
            0.0
        } else {
            0.5 * (1.0 - libm::cos(PI * t / self.ramp_time))
        }
    }

    /// Displacement at the still level at time `t` (m), from the rest position:
    /// `r(t) [S/2 sin(ωt + φ) + a₂ sin(2ωt + 2φ)]`.
    pub fn displacement(&self, t: f64) -> f64 {
        let w = self.wave.omega;
        let theta = w * t + self.phase;
        self.ramp(t) * (0.5 * self.stroke * libm::sin(theta) + self.second * libm::sin(2.0 * theta))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(order: u8) -> WavemakerSpec {
        WavemakerSpec {
            height: 0.1,
            period: 1.2,
            depth: 0.4,
            order,
            ramp: 2.0,
            phase: 0.0,
            hinge: None,
        }
    }

    /// After the ramp the first harmonic's full stroke is `H / (H/S)`, and the ramp starts
    /// the paddle from rest.
    #[test]
    fn the_stroke_is_the_transfer_functions_and_the_ramp_starts_at_rest() {
        let p = Paddle::new(&spec(1), PaddleKind::Piston, 9.81);
        let ratio = p.wave.piston_ratio();
        let t = 2.4 + 0.3; // a quarter period after the ramp: the crest of sin
        assert!((p.displacement(t) - 0.05 / ratio).abs() < 1e-12);
        assert_eq!(p.displacement(0.0), 0.0);
        let dt = 1e-6;
        assert!((p.displacement(dt) / dt).abs() < 1e-4);
        // The flap needs the larger stroke: it moves less water below the surface.
        let f = Paddle::new(&spec(1), PaddleKind::Flap, 9.81);
        assert!(f.stroke > p.stroke);
    }

    /// Second-order generation adds a second harmonic of Madsen's amplitude, small beside
    /// the first, and only to a piston.
    #[test]
    fn second_order_generation_adds_the_second_harmonic_to_pistons_only() {
        let p = Paddle::new(&spec(2), PaddleKind::Piston, 9.81);
        assert_eq!(p.second, p.wave.madsen_second_stroke());
        assert!(p.second != 0.0 && p.second.abs() < 0.1 * p.stroke);
        let f = Paddle::new(&spec(2), PaddleKind::Flap, 9.81);
        assert_eq!(f.second, 0.0);
    }
}
