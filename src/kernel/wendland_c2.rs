use super::Kernel;
use crate::math::F8;
use std::f64::consts::PI;

/// Wendland C2 (Wendland 1995), support `2h`, 2D normalisation `α = 7 / (4 π h²)`:
/// `W = α (1 - q/2)⁴ (2q + 1)` for `q < 2`. Free of the pairing instability at large
/// neighbour counts.
#[derive(Debug, Clone, Copy)]
pub struct WendlandC2 {
    h: f64,
    inv_h: f64,
    alpha: f64,
    /// `1/(2h)`, `-5 α/h²` and `α` in `f32` lanes, for [`Kernel::grad_factor_lanes`] and
    /// [`Kernel::w_lanes`] (made once here, not at every candidate of the pair loop).
    lanes: [F8; 3],
}

impl Kernel for WendlandC2 {
    fn new(h: f64) -> Self {
        let (inv_h, alpha) = (1.0 / h, 7.0 / (4.0 * PI * h * h));
        Self {
            h,
            inv_h,
            alpha,
            lanes: [
                F8::splat((0.5 * inv_h) as f32),
                F8::splat((-5.0 * alpha * inv_h * inv_h) as f32),
                F8::splat(alpha as f32),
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
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            let t2 = t * t;
            self.alpha * t2 * t2 * (2.0 * q + 1.0)
        } else {
            0.0
        }
    }
    #[inline(always)]
    fn grad_factor(&self, r: f64, _inv_r: f64) -> f64 {
        // dW/dr carries a factor q = r/h, so (dW/dr)/r needs no 1/r.
        let t = (1.0 - 0.5 * r * self.inv_h).max(0.0);
        -5.0 * self.alpha * self.inv_h * self.inv_h * t * t * t
    }
    #[inline(always)]
    fn grad_factor_lanes(&self, r: F8, inv_r: F8) -> F8 {
        // As the f64 form, no 1/r; `inv_r` only zeroes the lanes out of reach.
        let [half_inv_h, c, _] = self.lanes;
        let t = (F8::ONE - half_inv_h * r).fast_max(F8::ZERO);
        c * t * t * t * (inv_r.simd_gt(F8::ZERO) & F8::ONE)
    }
    #[inline(always)]
    fn w_lanes(&self, r: F8) -> F8 {
        // With s = r/(2h): W = α (1 - s)₊⁴ (1 + 4 s).
        let [half_inv_h, _, alpha] = self.lanes;
        let s = half_inv_h * r;
        let t = (F8::ONE - s).fast_max(F8::ZERO);
        let t2 = t * t;
        alpha * t2 * t2 * F8::splat(4.0).mul_add(s, F8::ONE)
    }
    #[inline(always)]
    fn dw_dr(&self, r: f64) -> f64 {
        let q = r * self.inv_h;
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            -5.0 * self.alpha * self.inv_h * q * t * t * t
        } else {
            0.0
        }
    }
}
