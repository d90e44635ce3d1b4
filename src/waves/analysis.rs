//! Reading a gauge's record: wave heights and periods by zero up-crossing, the mean level
//! over whole waves, the deviation from a theory's profile, and the separation of incident
//! and reflected waves from two gauges (Goda & Suzuki 1976).

use super::theory::RegularWave;
use std::f64::consts::TAU;

/// A gauge's record over a window: times (s, rising) and elevations (m).
#[derive(Debug, Clone, Default)]
pub struct Record {
    /// Times (s).
    pub t: Vec<f64>,
    /// Elevation above the still level (m).
    pub eta: Vec<f64>,
}

/// What a record's waves measure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveStats {
    /// Whole waves between the first and last up-crossing.
    pub waves: usize,
    /// Mean height, trough to crest (m).
    pub height: f64,
    /// Mean period (s).
    pub period: f64,
    /// Mean level over the whole waves (m).
    pub mean: f64,
    /// Times of the first and last up-crossing (s).
    pub span: (f64, f64),
}

impl Record {
    /// The samples with `from ≤ t ≤ to`.
    pub fn window(&self, from: f64, to: f64) -> Record {
        let (t, eta) = self
            .t
            .iter()
            .zip(&self.eta)
            .filter(|(t, _)| (from..=to).contains(*t))
            .map(|(t, e)| (*t, *e))
            .unzip();
        Record { t, eta }
    }

    /// The time-weighted mean of `f(t, η)` over `[a, b]` (trapezoids over the samples in
    /// it, which need not be evenly spaced).
    fn mean_of(&self, a: f64, b: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
        let mut sum = 0.0;
        let mut span = 0.0;
        for k in 1..self.t.len() {
            let (t0, t1) = (self.t[k - 1], self.t[k]);
            if t0 >= a && t1 <= b {
                sum += 0.5 * (f(t0, self.eta[k - 1]) + f(t1, self.eta[k])) * (t1 - t0);
                span += t1 - t0;
            }
        }
        sum / span
    }

    /// Up-crossings of the level `level` (linearly interpolated times).
    fn up_crossings(&self, level: f64) -> Vec<f64> {
        (1..self.t.len())
            .filter(|&k| self.eta[k - 1] < level && self.eta[k] >= level)
            .map(|k| {
                let (e0, e1) = (self.eta[k - 1] - level, self.eta[k] - level);
                self.t[k - 1] + (self.t[k] - self.t[k - 1]) * (-e0) / (e1 - e0)
            })
            .collect()
    }

    /// Heights and periods of the waves by zero up-crossing about the record's mean, and
    /// the mean over those whole waves. None without two up-crossings.
    pub fn stats(&self) -> Option<WaveStats> {
        let (a0, b0) = (*self.t.first()?, *self.t.last()?);
        let rough = self.mean_of(a0, b0, |_, e| e);
        let z = self.up_crossings(rough);
        if z.len() < 2 {
            return None;
        }
        let heights: Vec<f64> = z
            .windows(2)
            .map(|w| {
                let (lo, hi) = self
                    .t
                    .iter()
                    .zip(&self.eta)
                    .filter(|(t, _)| (w[0]..w[1]).contains(*t))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, e)| {
                        (lo.min(*e), hi.max(*e))
                    });
                hi - lo
            })
            .collect();
        let (first, last) = (z[0], z[z.len() - 1]);
        let waves = z.len() - 1;
        Some(WaveStats {
            waves,
            height: heights.iter().sum::<f64>() / waves as f64,
            period: (last - first) / waves as f64,
            mean: self.mean_of(first, last, |_, e| e),
            span: (first, last),
        })
    }

    /// The RMS deviation (m) from second-order Stokes theory of `wave` at its best phase
    /// (the record's phase is not theory's: the wave's travel and the paddle's ramp set it),
    /// and that phase: theory is `η(θ − ωt)`.
    pub fn stokes_fit(&self, wave: &RegularWave) -> (f64, f64) {
        let rms = |phase: f64| {
            let s: f64 = self
                .t
                .iter()
                .zip(&self.eta)
                .map(|(&t, &e)| (wave.stokes2_elevation(phase - wave.omega * t) - e).powi(2))
                .sum();
            (s / self.t.len() as f64).sqrt()
        };
        // A fine scan of the phase, then a golden-section search about the best.
        let n = 720;
        let step = TAU / n as f64;
        let best = (0..n)
            .map(|i| i as f64 * step)
            .min_by(|a, b| rms(*a).total_cmp(&rms(*b)))
            .unwrap_or(0.0);
        let (mut a, mut b) = (best - step, best + step);
        let r = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..60 {
            let (c, d) = (b - r * (b - a), a + r * (b - a));
            if rms(c) < rms(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let phase = 0.5 * (a + b);
        (rms(phase), phase)
    }

    /// The complex amplitude `C` of the record's component at `omega`, `η ≈ Re(C e^{−iωt})`,
    /// over `[a, b]` (a whole number of periods).
    fn harmonic(&self, omega: f64, a: f64, b: f64) -> (f64, f64) {
        let re = 2.0 * self.mean_of(a, b, |t, e| e * libm::cos(omega * t));
        let im = 2.0 * self.mean_of(a, b, |t, e| e * libm::sin(omega * t));
        (re, im)
    }
}

/// Incident and reflected amplitudes (m) of the wave `wave` from two gauges `near` (at
/// x₁) and `far` (at x₁ + `spacing`) over `[a, b]`, by Goda & Suzuki's (1976) two-gauge
/// method: with `C_j` each gauge's complex amplitude at ω, the incident and reflected
/// waves `Z_I e^{ikx}` and `Z_R e^{−ikx}` solve `C₁ = Z_I + Z_R`,
/// `C₂ = Z_I e^{ikΔ} + Z_R e^{−ikΔ}`. The spacing must not be near a multiple of L/2
/// (Goda & Suzuki ask for 0.05 < Δ/L < 0.45).
pub fn incident_and_reflected(
    near: &Record,
    far: &Record,
    spacing: f64,
    wave: &RegularWave,
    (a, b): (f64, f64),
) -> (f64, f64) {
    let w = wave.omega;
    let (c1r, c1i) = near.harmonic(w, a, b);
    let (c2r, c2i) = far.harmonic(w, a, b);
    let (s, c) = libm::sincos(wave.k * spacing);
    // Z_I = (C₂ − C₁ e^{−ikΔ}) / (2i sin kΔ), Z_R = (C₁ e^{ikΔ} − C₂) / (2i sin kΔ):
    // only their moduli are needed, so the 2i drops out as 2.
    let zi = ((c2r - (c1r * c + c1i * s)), (c2i - (c1i * c - c1r * s)));
    let zr = ((c1r * c - c1i * s) - c2r, (c1i * c + c1r * s) - c2i);
    let norm = |z: (f64, f64)| libm::hypot(z.0, z.1) / (2.0 * s.abs());
    (norm(zi), norm(zr))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sampled(f: impl Fn(f64) -> f64, to: f64) -> Record {
        let t: Vec<f64> = (0..=(to / 0.013) as usize)
            .map(|k| k as f64 * 0.013)
            .collect();
        let eta = t.iter().map(|&t| f(t)).collect();
        Record { t, eta }
    }

    /// A Stokes wave's record gives back its height, period and zero mean, and matches
    /// theory to round-off whatever its phase.
    #[test]
    fn a_stokes_record_gives_back_its_wave() {
        let wave = RegularWave::new(0.1, 1.2, 0.4, 9.81);
        let r = sampled(|t| wave.stokes2_elevation(0.7 - wave.omega * t), 12.0);
        let s = r.stats().unwrap();
        assert_eq!(s.waves, 9);
        assert!((s.period - 1.2).abs() < 1e-3, "{}", s.period);
        assert!((s.height - 0.1).abs() < 2e-3, "{}", s.height);
        assert!(s.mean.abs() < 1e-4, "{}", s.mean);
        assert!(r.stokes_fit(&wave).0 < 1e-9);
    }

    /// Two gauges over a standing-and-running mix of known amplitudes: the separation gives
    /// them back.
    #[test]
    fn the_two_gauge_method_separates_known_waves() {
        let wave = RegularWave::new(0.1, 1.2, 0.4, 9.81);
        let (k, w) = (wave.k, wave.omega);
        let (ai, ar) = (0.05, 0.012);
        let eta = |x: f64| {
            move |t: f64| ai * libm::cos(k * x - w * t) + ar * libm::cos(k * x + w * t + 0.4)
        };
        let (x1, dx) = (4.0, 0.45);
        let (near, far) = (sampled(eta(x1), 12.0), sampled(eta(x1 + dx), 12.0));
        let (i, r) = incident_and_reflected(&near, &far, dx, &wave, (1.2, 10.8));
        // The window's ends fall between samples 0.013 s apart: an error of the order of
        // 0.013 / 9.6 of the amplitude.
        assert!((i - ai).abs() < 2e-3 * ai, "{i}");
        assert!((r - ar).abs() < 2e-3 * ai, "{r}");
    }
}
