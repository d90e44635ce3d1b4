//! Exact solutions the validation cases are measured against (the series of
//! `assets/reference/README.md`, evaluated here at any point so the comparison needs no
//! interpolation of a table).

use std::f64::consts::PI;

/// Terms of the Fourier series: enough for 1e-12 relative accuracy at the smallest time
/// the validation uses (the terms fall as `n⁻³` times a Gaussian in `n`).
const TERMS: usize = 2000;

/// Transient plane Couette flow, plate at `z = L` moving at `v` from `t = 0`, the other
/// fixed (Morris, Fox & Zhu 1997):
/// `u = v z/L + Σ_{n≥1} (2v/(nπ)) (-1)ⁿ sin(nπz/L) exp(-ν n²π² t/L²)`.
pub fn couette(z: f64, t: f64, l: f64, v: f64, nu: f64) -> f64 {
    let mut u = v * z / l;
    for n in 1..=TERMS {
        let nf = n as f64;
        let decay = (-nu * nf * nf * PI * PI * t / (l * l)).exp();
        if decay < 1e-300 {
            break;
        }
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        u += 2.0 * v / (nf * PI) * sign * (nf * PI * z / l).sin() * decay;
    }
    u
}

/// Transient plane Poiseuille flow between fixed plates at `z = 0, L` driven by a body
/// force `f` from `t = 0`:
/// `u = f z (L - z)/(2ν) - Σ_{n≥0} 4 f L²/(ν π³ (2n+1)³) sin((2n+1)πz/L) e^{-(2n+1)²π²νt/L²}`.
pub fn poiseuille(z: f64, t: f64, l: f64, f: f64, nu: f64) -> f64 {
    let mut u = f * z * (l - z) / (2.0 * nu);
    for n in 0..TERMS {
        let k = (2 * n + 1) as f64;
        let decay = (-k * k * PI * PI * nu * t / (l * l)).exp();
        if decay < 1e-300 {
            break;
        }
        u -= 4.0 * f * l * l / (nu * PI.powi(3) * k.powi(3)) * (k * PI * z / l).sin() * decay;
    }
    u
}

/// Conduction in the square `[0, L]²` with walls at `T_w`, starting uniformly at `T_0`:
/// `θ = (T - T_w)/(T_0 - T_w) = (16/π²) Σ_{m,n odd} sin(mπx/L) sin(nπy/L) e^{-π²(m²+n²)αt/L²}/(mn)`.
/// At `t = 0` the series converges slowly; the validation uses `Fo ≥ 0.01`.
pub fn conduction_square(x: f64, y: f64, t: f64, l: f64, alpha: f64) -> f64 {
    let fo = alpha * t / (l * l);
    let mut theta = 0.0;
    let modes = 401;
    for m in (1..=modes).step_by(2) {
        let mf = m as f64;
        let em = (-PI * PI * mf * mf * fo).exp();
        if em < 1e-300 {
            break;
        }
        let sx = (mf * PI * x / l).sin() / mf;
        for n in (1..=modes).step_by(2) {
            let nf = n as f64;
            let e = em * (-PI * PI * nf * nf * fo).exp();
            if e < 1e-300 {
                break;
            }
            theta += sx * (nf * PI * y / l).sin() / nf * e;
        }
    }
    16.0 / (PI * PI) * theta
}

/// Taylor–Green vortex in the periodic square of side `L`: the kinetic energy falls as
/// `e^{2bt}`, `b = -8π²ν/L²`. Returns `KE(t)/KE(0)`.
pub fn taylor_green_energy_ratio(t: f64, l: f64, nu: f64) -> f64 {
    let b = -8.0 * PI * PI * nu / (l * l);
    (2.0 * b * t).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series agree with the reference tables of `assets/reference/` (evaluated there
    /// independently) to their printed digits.
    #[test]
    fn series_match_the_reference_tables() {
        let (l, nu) = (1e-3, 1e-6);
        // Rows of morris1997_poiseuille_profiles_FORMULA.csv: z = 2.5e-5 and 3e-4.
        assert!((poiseuille(2.5e-5, 0.0225, l, 2e-4, nu) - 7.857409e-07).abs() < 1e-12);
        assert!((poiseuille(3e-4, 0.1125, l, 2e-4, nu) - 1.412317e-05).abs() < 1e-11);
        assert!((poiseuille(3e-4, 1e6, l, 2e-4, nu) - 2.1e-05).abs() < 1e-11);
        // morris1997_couette_profiles_FORMULA.csv: z = 2.25e-4 at t = 0.225.
        assert!((couette(2.25e-4, 0.225, l, 2.5e-5, nu) - 4.504218e-06).abs() < 1e-11);
        assert!((couette(1e-4, 0.045, l, 2.5e-5, nu) - 6.135158e-08).abs() < 1e-13);
        // conduction_square_center_FORMULA.csv: centre at Fo = 0.05 and 0.1.
        assert!((conduction_square(0.5, 0.5, 0.05, 1.0, 1.0) - 0.59646522).abs() < 1e-7);
        assert!((conduction_square(0.5, 0.5, 0.1, 1.0, 1.0) - 0.22513835).abs() < 1e-7);
    }
}
