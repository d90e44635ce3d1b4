//! Equations of state `P(ρ)`: Morris (Eq. 37) and Tait (Eq. 38).

use serde::{Deserialize, Serialize};

/// Which equation of state a case uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EosKind {
    /// Morris et al. 1997, low Reynolds number: `P = c² ρ` (Eq. 37).
    Morris,
    /// Tait / Cole, free-surface flows: `P = B ((ρ/ρ0)^γ - 1)`, `B = c² ρ0 / γ` (Eq. 38).
    Tait,
}

/// A resolved equation of state.
#[derive(Debug, Clone, Copy)]
pub enum Eos {
    /// `P = c² ρ` (Eq. 37).
    Morris1997 {
        /// Sound speed (m/s).
        c: f64,
    },
    /// `P = B ((ρ/ρ0)^γ - 1)` (Eq. 38).
    Tait {
        /// Reference density (kg/m³).
        rho0: f64,
        /// Reference sound speed (m/s).
        c0: f64,
        /// Polytropic exponent γ (7 for water).
        gamma: f64,
        /// `B = c0² ρ0 / γ` (Pa).
        b: f64,
        /// γ when it is a whole number up to 16 (7 for water): `(ρ/ρ0)^γ` by multiplications,
        /// a twentieth of `powf`'s cost. Decided once, here, not at every pressure.
        whole_gamma: Option<i32>,
    },
}

/// Tait (Eq. 38) with γ = 7: `B ((ρ/ρ0)^7 - 1)`, the power inline (powi with a run-time
/// exponent is a library call with a loop): the same products in the same order as its
/// square-and-multiply, so the same bits.
#[inline(always)]
pub fn tait7(rho: f64, rho0: f64, b: f64) -> f64 {
    let x = rho / rho0;
    let x2 = x * x;
    b * (x * x2 * (x2 * x2) - 1.0)
}

impl Eos {
    /// Builds the equation of state of `kind`.
    pub fn new(kind: EosKind, rho0: f64, c0: f64, gamma: f64) -> Self {
        match kind {
            EosKind::Morris => Eos::Morris1997 { c: c0 },
            EosKind::Tait => Eos::Tait {
                rho0,
                c0,
                gamma,
                b: c0 * c0 * rho0 / gamma,
                whole_gamma: (gamma == gamma.round() && gamma.abs() <= 16.0)
                    .then_some(gamma as i32),
            },
        }
    }

    /// Pressure (Pa) at density `rho`.
    #[inline]
    pub fn pressure(&self, rho: f64) -> f64 {
        match *self {
            Eos::Morris1997 { c } => c * c * rho,
            Eos::Tait {
                rho0,
                b,
                whole_gamma: Some(7),
                ..
            } => tait7(rho, rho0, b),
            Eos::Tait {
                rho0,
                gamma,
                b,
                whole_gamma,
                ..
            } => {
                let x = rho / rho0;
                let xg = match whole_gamma {
                    Some(n) => x.powi(n),
                    None => libm::pow(x, gamma),
                };
                b * (xg - 1.0)
            }
        }
    }

    /// `(ρ0, B)` when this is Tait with γ = 7 (water, the default): the form a loop over
    /// every particle calls as [`tait7`], matched once before it rather than at each
    /// particle, so that the loop vectorises.
    pub fn tait7_constants(&self) -> Option<(f64, f64)> {
        match *self {
            Eos::Tait {
                rho0,
                b,
                whole_gamma: Some(7),
                ..
            } => Some((rho0, b)),
            _ => None,
        }
    }

    /// Density (kg/m³) at pressure `p`, the inverse of [`Eos::pressure`].
    #[inline]
    pub fn density(&self, p: f64) -> f64 {
        match *self {
            Eos::Morris1997 { c } => p / (c * c),
            // Zero, as `powf` would give it, without `powf`: the dummy particles with no
            // fluid near them (most of a tank's) and those by the free surface have p = 0,
            // and `powf` is the dearest operation of their extrapolation.
            Eos::Tait { rho0, .. } if p == 0.0 => rho0,
            Eos::Tait { rho0, gamma, b, .. } => {
                rho0 * libm::pow((1.0 + p / b).max(1e-6), 1.0 / gamma)
            }
        }
    }

    /// The sound speed `sqrt(dP/dρ)` at density `rho` (m/s): Morris `c`; Tait
    /// `c0 (ρ/ρ0)^((γ−1)/2)`, 1.4 × `c0` in water compressed by 10 %.
    pub fn sound_speed(&self, rho: f64) -> f64 {
        match *self {
            Eos::Morris1997 { c } => c,
            Eos::Tait {
                rho0, c0, gamma, ..
            } => c0 * libm::pow(rho / rho0, 0.5 * (gamma - 1.0)),
        }
    }

    /// Reference sound speed (m/s).
    pub fn c0(&self) -> f64 {
        match *self {
            Eos::Morris1997 { c } => c,
            Eos::Tait { c0, .. } => c0,
        }
    }

    /// Density whose pressure is the hydrostatic `ρ0 g depth` above the EOS's own zero
    /// (Eq. 43 as corrected in docs/physics.md): Tait `ρ0 (1 + ρ0 g d / B)^{1/γ}`, Morris
    /// `ρ0 + ρ0 g d / c²`.
    pub fn hydrostatic_density(&self, rho0: f64, g: f64, depth: f64) -> f64 {
        match *self {
            Eos::Morris1997 { c } => rho0 + rho0 * g * depth / (c * c),
            Eos::Tait { rho0, gamma, b, .. } => {
                rho0 * libm::pow(1.0 + rho0 * g * depth / b, 1.0 / gamma)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tait (Eq. 38): zero at ρ0, `B ((ρ/ρ0)^γ - 1)` with `B = c0² ρ0/γ`, and
    /// `density` its inverse.
    #[test]
    fn tait_matches_its_formula_and_inverts() {
        let (rho0, c0) = (1000.0, 62.6);
        for gamma in [7.0, 1.0, 7.5] {
            let eos = Eos::new(EosKind::Tait, rho0, c0, gamma);
            assert_eq!(eos.pressure(rho0), 0.0);
            let b = c0 * c0 * rho0 / gamma;
            for rho in [980.0, 999.9, 1000.3, 1013.7, 1050.0] {
                let p = eos.pressure(rho);
                let exact = b * ((rho / rho0).powf(gamma) - 1.0);
                assert!(
                    (p - exact).abs() <= 1e-12 * b,
                    "γ = {gamma}, ρ = {rho}: {p} against {exact}"
                );
                assert_eq!(eos.density(0.0), rho0);
                let back = eos.density(p);
                assert!(
                    (back - rho).abs() < 1e-9 * rho,
                    "γ = {gamma}: ρ({p}) = {back}, not {rho}"
                );
            }
        }
    }

    /// γ = 7's inline product has the bits of `powi` with a run-time exponent (the pass
    /// before; a constant one LLVM expands in an order of its own), over 2001 densities.
    #[test]
    fn tait_inline_power_has_the_bits_of_powi() {
        let (rho0, c0) = (1000.0, 62.6);
        let eos = Eos::new(EosKind::Tait, rho0, c0, 7.0);
        let (b, n) = (c0 * c0 * rho0 / 7.0, std::hint::black_box(7));
        for k in 0..=2000 {
            let rho = 900.0 + 0.1 * k as f64;
            let powi = b * ((rho / rho0).powi(n) - 1.0);
            assert_eq!(eos.pressure(rho), powi, "ρ = {rho}");
        }
    }

    /// Morris (Eq. 37): `p = c² ρ`.
    #[test]
    fn morris_is_linear() {
        let eos = Eos::new(EosKind::Morris, 1000.0, 0.1, 7.0);
        assert!((eos.pressure(1000.0) - 10.0).abs() < 1e-12);
        assert!((eos.density(eos.pressure(1003.0)) - 1003.0).abs() < 1e-9);
    }
}
