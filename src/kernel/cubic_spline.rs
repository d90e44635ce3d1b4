use super::Kernel;
use crate::math::F8;
use std::f64::consts::PI;

/// Monaghan's cubic B-spline (Monaghan & Lattanzio 1985), support `2h`,
/// 2D normalisation `σ = 10 / (7 π h²)`:
/// `W = σ (1 - 3/2 q² + 3/4 q³)` for `q < 1`, `σ (2 - q)³ / 4` for `1 ≤ q < 2`.
#[derive(Debug, Clone, Copy)]
pub struct CubicSpline {
    h: f64,
    inv_h: f64,
    sigma: f64,
    /// `1/h`, `σ/h` and `σ` in `f32` lanes, for [`Kernel::grad_factor_lanes`] and
    /// [`Kernel::w_lanes`] (made once here: in the pair loop they were converted and
    /// broadcast at every candidate).
    lanes: [F8; 3],
}

impl Kernel for CubicSpline {
    fn new(h: f64) -> Self {
        let (inv_h, sigma) = (1.0 / h, 10.0 / (7.0 * PI * h * h));
        Self {
            h,
            inv_h,
            sigma,
            lanes: [
                F8::splat(inv_h as f32),
                F8::splat((sigma * inv_h) as f32),
                F8::splat(sigma as f32),
            ],
        }
    }
    #[inline(always)]
    fn h(&self) -> f64 {
        self.h
    }
    #[inline(always)]
    fn support(&self) -> f64 {
        2.0 * self.h
    }
    #[inline(always)]
    fn w(&self, r: f64) -> f64 {
        let q = r * self.inv_h;
        if q < 1.0 {
            self.sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            self.sigma * 0.25 * t * t * t
        } else {
            0.0
        }
    }
    #[inline(always)]
    fn grad_factor(&self, r: f64, inv_r: f64) -> f64 {
        // W = σ/4 [(2-q)₊³ - 4 (1-q)₊³], so dW/dq = σ [3 (1-q)₊² - 0.75 (2-q)₊²]: one
        // expression for both pieces, without a branch on q < 1 (which goes either way at
        // random from one neighbour to the next and is mispredicted a quarter of the time).
        let q = r * self.inv_h;
        let t1 = (1.0 - q).max(0.0);
        let t2 = (2.0 - q).max(0.0);
        self.sigma * self.inv_h * (3.0 * t1 * t1 - 0.75 * t2 * t2) * inv_r
    }
    #[inline(always)]
    fn grad_factor_lanes(&self, r: F8, inv_r: F8) -> F8 {
        let [inv_h, sigma_over_h, _] = self.lanes;
        let q = r * inv_h;
        let t1 = (F8::ONE - q).fast_max(F8::ZERO);
        let t2 = (F8::splat(2.0) - q).fast_max(F8::ZERO);
        let poly = F8::splat(3.0) * t1 * t1 - F8::splat(0.75) * t2 * t2;
        sigma_over_h * poly * inv_r
    }
    #[inline(always)]
    fn w_lanes(&self, r: F8) -> F8 {
        // W = σ [(2-q)₊³/4 - (1-q)₊³]: both pieces in one expression, as for the gradient.
        let [inv_h, _, sigma] = self.lanes;
        let q = r * inv_h;
        let t1 = (F8::ONE - q).fast_max(F8::ZERO);
        let t2 = (F8::splat(2.0) - q).fast_max(F8::ZERO);
        sigma * (F8::splat(0.25) * t2 * t2 * t2 - t1 * t1 * t1)
    }
    #[inline(always)]
    fn dw_dr(&self, r: f64) -> f64 {
        let q = r * self.inv_h;
        if q < 1.0 {
            self.sigma * self.inv_h * (-3.0 * q + 2.25 * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            -self.sigma * self.inv_h * 0.75 * t * t
        } else {
            0.0
        }
    }
}
