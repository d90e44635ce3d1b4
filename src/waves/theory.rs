//! Regular waves of given height, period and depth: linear dispersion, second-order Stokes
//! elevation, the wavemaker transfer functions (Biesel's, in Dean & Dalrymple 1991, §6)
//! and the limits of the theory (Miche's breaking height, the Ursell number).

use std::f64::consts::{PI, TAU};

/// A regular wave and its linear dispersion, resolved once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularWave {
    /// Height H, trough to crest (m).
    pub height: f64,
    /// Period T (s).
    pub period: f64,
    /// Still-water depth d (m).
    pub depth: f64,
    /// Gravity g (m/s²).
    pub g: f64,
    /// Wavenumber k (rad/m), from `ω² = g k tanh(k d)`.
    pub k: f64,
    /// Angular frequency ω = 2π / T (rad/s).
    pub omega: f64,
}

/// The wavenumber of angular frequency `omega` in depth `depth`: the root of
/// `ω² = g k tanh(k d)`, by Newton's method from Fenton & McKee's (1990) explicit guess
/// (within 1.5 % everywhere), to round-off in a few iterations.
pub fn wavenumber(omega: f64, depth: f64, g: f64) -> f64 {
    let k0 = omega * omega / g;
    let mut kd = k0 * depth / libm::pow(libm::tanh(libm::pow(k0 * depth, 0.75)), 2.0 / 3.0);
    for _ in 0..50 {
        // f(kd) = kd tanh(kd) − k0 d, f' = tanh(kd) + kd / cosh²(kd)
        let t = libm::tanh(kd);
        let c = libm::cosh(kd);
        let f = kd * t - k0 * depth;
        let step = f / (t + kd / (c * c));
        kd -= step;
        if step.abs() <= 1e-15 * kd {
            break;
        }
    }
    kd / depth
}

impl RegularWave {
    /// The wave of height `height`, period `period` in water `depth` deep.
    pub fn new(height: f64, period: f64, depth: f64, g: f64) -> Self {
        let omega = TAU / period;
        Self {
            height,
            period,
            depth,
            g,
            k: wavenumber(omega, depth, g),
            omega,
        }
    }

    /// Wavelength L = 2π / k (m).
    pub fn length(&self) -> f64 {
        TAU / self.k
    }

    /// k d, the relative depth (π: deep water; below π/10: shallow).
    pub fn kd(&self) -> f64 {
        self.k * self.depth
    }

    /// Phase speed ω / k (m/s).
    pub fn celerity(&self) -> f64 {
        self.omega / self.k
    }

    /// Group speed, at which a wave train (and its energy) travels (m/s).
    pub fn group_speed(&self) -> f64 {
        let kd2 = 2.0 * self.kd();
        0.5 * self.celerity() * (1.0 + kd2 / libm::sinh(kd2))
    }

    /// Miche's (1944) limiting height `0.142 L tanh(k d)` (m): a wave higher breaks.
    pub fn miche_limit(&self) -> f64 {
        0.142 * self.length() * libm::tanh(self.kd())
    }

    /// Ursell number `H L² / d³`.
    pub fn ursell(&self) -> f64 {
        self.height * self.length().powi(2) / self.depth.powi(3)
    }

    /// The Ursell number above which second-order Stokes theory does not hold: where its
    /// second harmonic reaches a quarter of the first. In shallow water the harmonics'
    /// ratio is `3/(4 (kd)³) · k H/2 = 3 Ur / (32 π²)`, a quarter at `Ur = 8π²/3` (≈ 26).
    pub const URSELL_LIMIT: f64 = 8.0 * PI * PI / 3.0;

    /// Amplitude of the second harmonic of second-order Stokes theory (m):
    /// `(π H² / 8L) cosh(kd) (2 + cosh 2kd) / sinh³(kd)`.
    pub fn stokes2_second_amplitude(&self) -> f64 {
        let kd = self.kd();
        let s = libm::sinh(kd);
        PI * self.height * self.height / (8.0 * self.length())
            * libm::cosh(kd)
            * (2.0 + libm::cosh(2.0 * kd))
            / (s * s * s)
    }

    /// Second-order Stokes elevation above the still level at phase `theta = k x − ω t`
    /// (m): `H/2 cos θ + a₂ cos 2θ`.
    pub fn stokes2_elevation(&self, theta: f64) -> f64 {
        0.5 * self.height * libm::cos(theta)
            + self.stokes2_second_amplitude() * libm::cos(2.0 * theta)
    }

    /// The linear transfer function of a piston, wave height over full stroke:
    /// `H/S = 2 (cosh 2kd − 1) / (sinh 2kd + 2kd)`.
    pub fn piston_ratio(&self) -> f64 {
        let kd2 = 2.0 * self.kd();
        2.0 * (libm::cosh(kd2) - 1.0) / (libm::sinh(kd2) + kd2)
    }

    /// The linear transfer function of a flap hinged at the bed, wave height over its
    /// full stroke at the still level:
    /// `H/S = 4 sinh(kd) (kd sinh kd − cosh kd + 1) / (kd (sinh 2kd + 2kd))`.
    pub fn flap_ratio(&self) -> f64 {
        let kd = self.kd();
        let s = libm::sinh(kd);
        4.0 * s * (kd * s - libm::cosh(kd) + 1.0) / (kd * (libm::sinh(2.0 * kd) + 2.0 * kd))
    }

    /// Amplitude of the second-harmonic stroke a piston adds to make the second-order
    /// Stokes wave without the free second harmonic (Madsen 1971):
    /// `(H² / 32 d) (3 cosh kd / sinh³ kd − 2 / m₁)`, `m₁` the linear `H/S`.
    pub fn madsen_second_stroke(&self) -> f64 {
        let kd = self.kd();
        let s = libm::sinh(kd);
        self.height * self.height / (32.0 * self.depth)
            * (3.0 * libm::cosh(kd) / (s * s * s) - 2.0 / self.piston_ratio())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.81;

    #[test]
    fn the_wavenumber_solves_the_dispersion_relation_in_every_depth() {
        for depth in [0.01, 0.1, 0.4, 1.0, 10.0, 1000.0] {
            for period in [0.3, 1.2, 2.0, 10.0] {
                let w = TAU / period;
                let k = wavenumber(w, depth, G);
                let residual = G * k * libm::tanh(k * depth) - w * w;
                assert!(residual.abs() < 1e-12 * w * w, "{depth} {period}");
            }
        }
        // Deep and shallow limits.
        let deep = RegularWave::new(0.01, 1.0, 100.0, G);
        assert!((deep.length() - G / TAU).abs() < 1e-9);
        let shallow = RegularWave::new(0.001, 100.0, 0.1, G);
        assert!((shallow.celerity() / (G * 0.1_f64).sqrt() - 1.0).abs() < 1e-3);
    }

    /// The transfer functions' limits: a piston in shallow water moves the whole column,
    /// `H/S → kd`; in deep water both tend to 2; a flap in shallow water gives `kd / 2`.
    #[test]
    fn the_transfer_functions_meet_their_limits() {
        let shallow = RegularWave::new(0.001, 200.0, 0.1, G);
        let kd = shallow.kd();
        assert!((shallow.piston_ratio() / kd - 1.0).abs() < 1e-3);
        assert!((shallow.flap_ratio() / (kd / 2.0) - 1.0).abs() < 1e-3);
        let deep = RegularWave::new(0.01, 0.5, 5.0, G);
        assert!((deep.piston_ratio() - 2.0).abs() < 1e-9);
        assert!((deep.flap_ratio() - 2.0 * (1.0 - 1.0 / deep.kd())).abs() < 1e-9);
    }

    /// Second-order Stokes theory for the reference code's piston flume (depth 0.66 m,
    /// H = 0.15 m, T = 2 s): its elevation at x = 6 m, after the one-period ramp, within
    /// 1 mm RMS of the reference table's (given to 0.01 mm; the phase is fitted, the file
    /// counting it from its own origin).
    #[test]
    fn the_stokes_profile_matches_the_reference_codes_theory_column() {
        let text = include_str!("../../assets/reference/waves_piston_regular_beach_stokes2.csv");
        let rows: Vec<(f64, f64)> = text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
            .map(|l| {
                let v: Vec<f64> = l.split(',').map(|s| s.trim().parse().unwrap()).collect();
                (v[0], v[1])
            })
            .filter(|&(t, _)| t >= 2.0)
            .collect();
        assert!(rows.len() > 30);
        let wave = RegularWave::new(0.15, 2.0, 0.66, G);
        let rms = |phase: f64| {
            let s: f64 = rows
                .iter()
                .map(|&(t, eta)| (wave.stokes2_elevation(phase - wave.omega * t) - eta).powi(2))
                .sum();
            (s / rows.len() as f64).sqrt()
        };
        let best = (0..3600)
            .map(|i| i as f64 * TAU / 3600.0)
            .map(rms)
            .fold(f64::INFINITY, f64::min);
        assert!(best < 1e-3, "RMS {best} m");
        // And the second harmonic matters there: linear theory misses by more.
        let crest = wave.stokes2_elevation(0.0);
        assert!(crest - 0.075 > 0.008, "crest {crest}");
    }
}
