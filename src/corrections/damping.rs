//! Absorbing zones: the velocity relaxed towards zero, `dv/dt = −β(x) v`, with β growing
//! from nothing at the zone's start to its full rate at its end as ξ², ξ the fraction of
//! the way across (smooth at the start, so the zone's own edge reflects little). Applied
//! after each step's final kick, exactly (`v ← v e^{−β dt}`, stable at any rate); the
//! masses and positions are not touched, so mass is conserved, and outside its band a
//! particle's velocity is not touched at all.

use crate::case::DampingSpec;
use crate::math::Vec2;
use rayon::prelude::*;

/// One zone, resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampingZone {
    /// Where the damping starts (m).
    start: f64,
    /// 1 / (end − start) (1/m), signed: the zone may face either way.
    inv_length: f64,
    /// The band in y (m).
    y: (f64, f64),
    /// Full rate (1/s).
    rate: f64,
}

impl DampingZone {
    /// The zone of `spec`.
    pub fn new(spec: &DampingSpec) -> Self {
        let y = spec
            .y
            .map_or((f64::NEG_INFINITY, f64::INFINITY), |y| (y[0], y[1]));
        Self {
            start: spec.x[0],
            inv_length: 1.0 / (spec.x[1] - spec.x[0]),
            y,
            rate: spec.rate,
        }
    }

    /// β at `p` (1/s): zero outside the zone.
    #[inline]
    pub fn rate_at(&self, p: Vec2) -> f64 {
        let xi = (p.x - self.start) * self.inv_length;
        if (0.0..=1.0).contains(&xi) && self.y.0 <= p.y && p.y <= self.y.1 {
            self.rate * xi * xi
        } else {
            0.0
        }
    }
}

/// Relaxes the velocities `vel` of the particles at `pos` over `dt` in every zone.
pub fn damp(zones: &[DampingZone], pos: &[Vec2], vel: &mut [Vec2], dt: f64) {
    vel.par_iter_mut().zip(pos.par_iter()).for_each(|(v, &p)| {
        let beta: f64 = zones.iter().map(|z| z.rate_at(p)).sum();
        if beta > 0.0 {
            *v *= libm::exp(-beta * dt);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zone(x: [f64; 2]) -> DampingZone {
        DampingZone::new(&DampingSpec {
            x,
            y: Some([0.0, 1.0]),
            rate: 10.0,
        })
    }

    /// Inside, the velocity decays as `exp(−β t)` with β = rate ξ²; outside the band, in
    /// x or in y, it is untouched to the bit; a zone facing −x is the mirror image.
    #[test]
    fn the_zone_relaxes_inside_and_touches_nothing_outside() {
        let z = zone([2.0, 4.0]);
        let pos = [
            Vec2::new(3.0, 0.5),
            Vec2::new(1.9, 0.5),
            Vec2::new(4.1, 0.5),
            Vec2::new(3.0, 1.2),
        ];
        let v0 = Vec2::new(0.3, -0.7);
        let mut vel = [v0; 4];
        for _ in 0..100 {
            damp(&[z], &pos, &mut vel, 1e-3);
        }
        let expect = libm::exp(-10.0 * 0.25 * 0.1);
        assert!((vel[0] - v0 * expect).norm() < 1e-12);
        assert_eq!(&vel[1..], &[v0; 3]);
        let mirror = zone([4.0, 2.0]);
        assert_eq!(
            mirror.rate_at(Vec2::new(2.5, 0.5)),
            z.rate_at(Vec2::new(3.5, 0.5))
        );
        assert_eq!(z.rate_at(Vec2::new(2.0, 0.5)), 0.0);
        assert_eq!(z.rate_at(Vec2::new(4.0, 0.5)), 10.0);
    }
}
