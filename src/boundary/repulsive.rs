//! Monaghan & Kos (1999) repulsive boundary force (Eqs. 40–42, as corrected in docs/physics.md).
//!
//! A boundary particle `k` with unit normal `n_k` pushes fluid particle `i` with the
//! acceleration `B(ψ, ξ) n_k`, `B = Γ(ξ) χ(ψ)`, where `ξ = (x_i - x_k)·n_k` is the normal
//! distance and `ψ` the tangential distance:
//! - `χ(ψ) = 1 - ψ/Δp` for `0 ≤ ψ < Δp`, else 0 (Eq. 41);
//! - `Γ(ξ) = (β/ξ) f(q)`, `q = ξ/h`, `f = 2/3` (`q < 2/3`), `2q - 3q²/2` (`2/3 ≤ q < 1`),
//!   `(2 - q)²/2` (`1 ≤ q < 2`), 0 beyond (Eq. 42), `β = 0.02 c²`.
//!
//! Only the fluid side (`ξ > 0`) is pushed: a two-sided wall carries one particle per side.

use crate::math::Vec2;

/// The resolved repulsive force.
#[derive(Debug, Clone, Copy)]
pub struct MonaghanKos1999 {
    /// `β` (m²/s²), `= 0.02 c²` by default.
    pub beta: f64,
    /// Smoothing length `h` (m).
    pub h: f64,
    /// Boundary particle spacing `Δp` (m).
    pub spacing: f64,
}

impl MonaghanKos1999 {
    /// Acceleration of a fluid particle at `x_ik = x_i - x_k` from boundary particle `k`
    /// with normal `n_k`.
    #[inline(always)]
    pub fn acceleration(&self, x_ik: Vec2, n_k: Vec2) -> Vec2 {
        let xi = x_ik.dot(&n_k);
        if xi <= 0.0 || xi >= 2.0 * self.h {
            return Vec2::zeros();
        }
        let psi = (x_ik - xi * n_k).norm();
        if psi >= self.spacing {
            return Vec2::zeros();
        }
        let chi = 1.0 - psi / self.spacing;
        let q = xi / self.h;
        let f = if q < 2.0 / 3.0 {
            2.0 / 3.0
        } else if q < 1.0 {
            2.0 * q - 1.5 * q * q
        } else {
            0.5 * (2.0 - q) * (2.0 - q)
        };
        (self.beta / xi * f * chi) * n_k
    }
}
