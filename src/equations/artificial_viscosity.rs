//! Monaghan (1992) artificial viscosity (Eq. 30): for `v_ij·x_ij < 0`,
//! `Π_ij = (-α c̄_ij μ_ij + β μ_ij²)/ρ̄_ij`, `μ_ij = h v_ij·x_ij / (r² + 0.01 h²)`, entering the
//! momentum sum as `-m_j Π_ij ∇_i W_ij` (docs/physics.md).

use crate::math::{F8, Real, Xy};

/// Coefficients of the artificial viscosity, as the case gives them.
#[derive(Debug, Clone, Copy)]
pub struct Monaghan1992Viscosity {
    /// Linear (bulk) coefficient α.
    pub alpha: f64,
    /// Quadratic (von Neumann–Richtmyer) coefficient β.
    pub beta: f64,
}

impl Monaghan1992Viscosity {
    /// The term for smoothing length `h` and the sound speed `c` (a weakly compressible
    /// pair's mean).
    pub fn resolve(&self, h: f64, c: f64) -> ArtificialViscosity<f64> {
        ArtificialViscosity {
            h,
            eta2: 0.01 * h * h,
            alpha_c: self.alpha * c,
            beta: self.beta,
        }
    }
}

/// The artificial viscosity's constants in the arithmetic of a path.
#[derive(Debug, Clone, Copy)]
pub struct ArtificialViscosity<T> {
    h: T,
    /// `0.01 h²`.
    eta2: T,
    /// `α c̄`.
    alpha_c: T,
    beta: T,
}

impl ArtificialViscosity<f64> {
    /// The constants in `f32` lanes, made once a pass.
    pub fn lanes(&self) -> ArtificialViscosity<F8> {
        ArtificialViscosity {
            h: F8::c(self.h),
            eta2: F8::c(self.eta2),
            alpha_c: F8::c(self.alpha_c),
            beta: F8::c(self.beta),
        }
    }
}

impl<T: Real> ArtificialViscosity<T> {
    /// One neighbour's contribution `-m_j Π_ij ∇_i W_ij` (zero for separating pairs), with
    /// `v_ij·x_ij` (`v_dot_x`), which the continuity term shares.
    #[inline(always)]
    pub fn term(&self, m_j: T, rho_mean: T, v_dot_x: T, r2: T, grad_w: Xy<T>) -> Xy<T> {
        // hv = h v_ij·x_ij for approaching pairs and 0 for separating ones (Π = 0), without
        // a branch: which way a neighbour moves is a coin toss for the branch predictor.
        let hv = self.h * v_dot_x.min(T::c(0.0));
        let d = r2 + self.eta2;
        // Π = (-α c̄ μ + β μ²)/ρ̄ with μ = hv/d, over a single division.
        let pi = hv * (self.beta * hv - self.alpha_c * d) / (d * d * rho_mean);
        grad_w.scale(-m_j * pi)
    }
}
