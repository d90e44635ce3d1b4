//! Monaghan's (2000) anti-clumping factor `1 + R (W_ij / W(Δx))⁴` on a pair's repulsion.
//!
//! A repulsion along `∇W` alone weakens as two particles close in below the distance of the
//! kernel gradient's peak, and it sees no concentration gradient in a lattice squeezed in
//! one direction and stretched in the other (a stagnation point): there the particles pair
//! up. The factor, 1 at the lattice spacing and above and growing as `W⁴` inside it, pushes
//! such pairs apart. `R = 0.2` is Monaghan's value, the one of δ⁺-SPH (Sun et al. 2017).

use crate::math::Real;

/// Monaghan's coefficient `R`.
pub const MONAGHAN_R: f64 = 0.2;

/// `1 + r (W_ij/W(Δx))⁴` for `w_ratio = W_ij/W(Δx)`.
#[inline(always)]
pub fn anti_clumping_factor<T: Real>(r: f64, w_ratio: T) -> T {
    let q2 = w_ratio * w_ratio;
    T::c(1.0) + T::c(r) * q2 * q2
}
