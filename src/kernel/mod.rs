//! Smoothing kernels `W(r, h)` in 2D.
//!
//! Each kernel is a small `Copy` value that knows its smoothing length, so the pair loops are
//! generic over [`Kernel`] and monomorphised once per case: no dynamic dispatch per pair.
//! Each kernel states `W` and its gradient once, generic over [`crate::math::Real`], for the
//! `f64` and the `f32`-lane paths.

use crate::math::F8;

mod cubic_spline;
mod wendland_c2;

pub use cubic_spline::CubicSpline;
pub use wendland_c2::WendlandC2;

/// A radially symmetric 2D smoothing kernel with compact support.
pub trait Kernel: Copy + Send + Sync + 'static {
    /// Builds the kernel for smoothing length `h` (m).
    fn new(h: f64) -> Self;
    /// The smoothing length `h` (m).
    fn h(&self) -> f64;
    /// The support radius (m): `W = 0` for `r >= support`.
    fn support(&self) -> f64;
    /// `W(r)` (1/m²).
    fn w(&self, r: f64) -> f64;
    /// `dW/dr` (1/m³); non-positive.
    fn dw_dr(&self, r: f64) -> f64;
    /// `(dW/dr)/r` given `r` and `1/r` (1/m⁴): the factor of the gradient
    /// `∇_i W_ij = x_ij (dW/dr)/r` that every pair loop needs, without a division.
    #[inline(always)]
    fn grad_factor(&self, r: f64, inv_r: f64) -> f64 {
        self.dw_dr(r) * inv_r
    }
    /// [`Self::grad_factor`] in eight `f32` lanes (the same formula), for the
    /// mixed-precision passes, which zero the lanes out of reach themselves.
    fn grad_factor_lanes(&self, r: F8, inv_r: F8) -> F8;
    /// [`Self::w`] in eight `f32` lanes (the same formula), for the mixed-precision
    /// extrapolation of the dummy walls' state; zero for `r >= support`.
    fn w_lanes(&self, r: F8) -> F8;
}

/// Which kernel a case uses (chosen once, from the case file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelKind {
    /// Monaghan's cubic B-spline, support `2h` (the seed paper's kernel).
    CubicSpline,
    /// Wendland C2, support `2h`.
    WendlandC2,
}
