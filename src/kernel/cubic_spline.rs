use super::Kernel;
use crate::math::{F8, Real};
use std::f64::consts::PI;

/// Monaghan's cubic B-spline (Monaghan & Lattanzio 1985; the paper's Eq. 5), support `2h`,
/// 2D normalisation `σ = 10 / (7 π h²)`:
/// `W = σ (1 - 3/2 q² + 3/4 q³)` for `q < 1`, `σ (2 - q)³ / 4` for `1 ≤ q < 2`.
#[derive(Debug, Clone, Copy)]
pub struct CubicSpline {
    h: f64,
    c: Constants<f64>,
    /// The constants in `f32` lanes, made once here rather than broadcast in a pair loop.
    lanes: Constants<F8>,
}

/// The kernel's constants in the arithmetic of a path.
#[derive(Debug, Clone, Copy)]
struct Constants<T> {
    inv_h: T,
    sigma: T,
    sigma_over_h: T,
}

impl Constants<f64> {
    fn of(h: f64) -> Self {
        let (inv_h, sigma) = (1.0 / h, 10.0 / (7.0 * PI * h * h));
        Self {
            inv_h,
            sigma,
            sigma_over_h: sigma * inv_h,
        }
    }
}

/// `W(r)`, the one statement of the kernel for both paths.
#[inline(always)]
fn w<T: Real>(c: &Constants<T>, r: T) -> T {
    let q = r * c.inv_h;
    let (one, two) = (T::c(1.0), T::c(2.0));
    let inner = || c.sigma * (one - T::c(1.5) * q * q + T::c(0.75) * q * q * q);
    let outer = || {
        let t = two - q;
        c.sigma * T::c(0.25) * t * t * t
    };
    q.if_below(one, inner, || q.if_below(two, outer, || T::c(0.0)))
}

/// `(dW/dr)/r` given `r` and `1/r`, the one statement of the kernel's gradient. W = σ/4
/// [(2-q)₊³ - 4 (1-q)₊³], so dW/dq = σ [3 (1-q)₊² - 0.75 (2-q)₊²]: one expression for both
/// pieces, without a branch on q < 1 (which goes either way at random from one neighbour
/// to the next, and is mispredicted a quarter of the time).
#[inline(always)]
fn grad_factor<T: Real>(c: &Constants<T>, r: T, inv_r: T) -> T {
    let q = r * c.inv_h;
    let t1 = (T::c(1.0) - q).max(T::c(0.0));
    let t2 = (T::c(2.0) - q).max(T::c(0.0));
    c.sigma_over_h * (T::c(3.0) * t1 * t1 - T::c(0.75) * t2 * t2) * inv_r
}

impl Kernel for CubicSpline {
    fn new(h: f64) -> Self {
        let c = Constants::of(h);
        Self {
            h,
            c,
            lanes: Constants {
                inv_h: F8::c(c.inv_h),
                sigma: F8::c(c.sigma),
                sigma_over_h: F8::c(c.sigma_over_h),
            },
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
        w(&self.c, r)
    }
    #[inline(always)]
    fn grad_factor(&self, r: f64, inv_r: f64) -> f64 {
        grad_factor(&self.c, r, inv_r)
    }
    #[inline(always)]
    fn grad_factor_lanes(&self, r: F8, inv_r: F8) -> F8 {
        grad_factor(&self.lanes, r, inv_r)
    }
    #[inline(always)]
    fn w_lanes(&self, r: F8) -> F8 {
        w(&self.lanes, r)
    }
    #[inline(always)]
    fn dw_dr(&self, r: f64) -> f64 {
        // The gradient factor times r, with 1/r = 1.
        self.grad_factor(r, 1.0)
    }
}
