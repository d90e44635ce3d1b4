use super::Kernel;
use crate::math::{F8, Real};
use std::f64::consts::PI;

/// Wendland C2 (Wendland 1995), support `2h`, 2D normalisation `α = 7 / (4 π h²)`:
/// `W = α (1 - q/2)⁴ (2q + 1)` for `q < 2`. Free of the pairing instability at large
/// neighbour counts.
#[derive(Debug, Clone, Copy)]
pub struct WendlandC2 {
    h: f64,
    c: Constants<f64>,
    /// The constants in `f32` lanes, made once here rather than broadcast in a pair loop.
    lanes: Constants<F8>,
}

/// The kernel's constants in the arithmetic of a path.
#[derive(Debug, Clone, Copy)]
struct Constants<T> {
    inv_h: T,
    alpha: T,
    /// `-5 α/h²`, the gradient's factor.
    grad: T,
}

impl Constants<f64> {
    fn of(h: f64) -> Self {
        let (inv_h, alpha) = (1.0 / h, 7.0 / (4.0 * PI * h * h));
        Self {
            inv_h,
            alpha,
            grad: -5.0 * alpha * inv_h * inv_h,
        }
    }
}

/// `W(r)`, the one statement of the kernel for both paths.
#[inline(always)]
fn w<T: Real>(c: &Constants<T>, r: T) -> T {
    let q = r * c.inv_h;
    let inside = || {
        let t = T::c(1.0) - T::c(0.5) * q;
        let t2 = t * t;
        c.alpha * t2 * t2 * T::c(2.0).mul_add(q, T::c(1.0))
    };
    q.if_below(T::c(2.0), inside, || T::c(0.0))
}

/// `(dW/dr)/r`, the one statement of the kernel's gradient: dW/dr carries a factor
/// q = r/h, so it needs no 1/r (a lane out of reach is zeroed by the pass).
#[inline(always)]
fn grad_factor<T: Real>(c: &Constants<T>, r: T) -> T {
    let t = (T::c(1.0) - T::c(0.5) * r * c.inv_h).max(T::c(0.0));
    c.grad * t * t * t
}

impl Kernel for WendlandC2 {
    fn new(h: f64) -> Self {
        let c = Constants::of(h);
        Self {
            h,
            c,
            lanes: Constants {
                inv_h: F8::c(c.inv_h),
                alpha: F8::c(c.alpha),
                grad: F8::c(c.grad),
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
    fn grad_factor(&self, r: f64, _inv_r: f64) -> f64 {
        grad_factor(&self.c, r)
    }
    #[inline(always)]
    fn grad_factor_lanes(&self, r: F8, _inv_r: F8) -> F8 {
        grad_factor(&self.lanes, r)
    }
    #[inline(always)]
    fn w_lanes(&self, r: F8) -> F8 {
        w(&self.lanes, r)
    }
    #[inline(always)]
    fn dw_dr(&self, r: f64) -> f64 {
        self.grad_factor(r, 1.0 / r) * r
    }
}
