//! First-order moving least squares (Dilts 1999): a field's value at a point from its
//! neighbours by the linear fit `f(x_j) ≈ a + b·(x - x_j)` weighted by `V_j W_j`, whose
//! value is `a = βᵀ Σ_j V_j W_j f_j [1, x_ij, y_ij]` with `β = A⁻¹ (1, 0, 0)ᵀ`,
//! `A = Σ_j V_j W_j [1, x_ij, y_ij]ᵀ [1, x_ij, y_ij]`. One fit ([`MlsFit`]) serves the
//! density re-initialisation (`f = ρ`, so `V_j W_j ρ_j = m_j W_j`) and the probes'
//! interpolation (Eq. 11 made first-order consistent); where `A` is singular (a free
//! surface, one or two neighbours) both fall back to the Shepard average.

use super::shepard::ShepardSums;
use crate::math::Vec2;
use nalgebra::{Matrix3, Vector3};

/// The conditioning test of [`MlsFit::intercept_weights`]: `det(S A S) > 10⁻⁶ (S A S)₀₀³`,
/// with the moment rows scaled by `S = diag(1, 1/h, 1/h)` so that the determinant is
/// dimensionless. On a square lattice with `h = 1.3 Δx` a full support gives a ratio of
/// 0.099, a half support (a point on a wall) 0.046 and a quarter (a corner) 0.022; 10⁻⁶ is
/// reached only by a few neighbours nearly on a line.
const CONDITIONING: f64 = 1e-6;

/// The moment matrix of the fit at one point.
#[derive(Debug, Clone, Copy)]
pub struct MlsFit {
    a: Matrix3<f64>,
}

impl Default for MlsFit {
    fn default() -> Self {
        Self {
            a: Matrix3::zeros(),
        }
    }
}

impl MlsFit {
    /// The basis `[1, x, y]` of a neighbour at `x = x_i - x_j` from the point.
    #[inline(always)]
    pub fn basis(x: Vec2) -> Vector3<f64> {
        Vector3::new(1.0, x.x, x.y)
    }

    /// Adds a neighbour of weight `V_j W_j` and basis `p` ([`Self::basis`]).
    #[inline(always)]
    pub fn add(&mut self, weight: f64, p: Vector3<f64>) {
        self.a += weight * p * p.transpose();
    }

    /// `Σ_j V_j W_j`.
    pub fn weight(&self) -> f64 {
        self.a[(0, 0)]
    }

    /// `β = A⁻¹ (1, 0, 0)ᵀ`, whose dot product with a field's sums
    /// `Σ_j V_j W_j f_j [1, x_ij, y_ij]` is the fitted value; `None` where `A` is
    /// ill-conditioned. `h` scales the conditioning test.
    pub fn intercept_weights(&self, h: f64) -> Option<Vector3<f64>> {
        let s = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0 / h, 1.0 / h));
        let a = s * self.a * s;
        let a0 = a[(0, 0)];
        if a0 > 0.0
            && a.determinant() > CONDITIONING * a0 * a0 * a0
            && let Some(inv) = a.try_inverse()
        {
            return Some(s * inv.column(0));
        }
        None
    }
}

/// Running sums of the MLS density re-initialisation at one particle (self included).
#[derive(Debug, Clone, Copy)]
pub struct MlsSums {
    fit: MlsFit,
    /// `Σ m_j W_ij [1, x_ij, y_ij]`.
    b: Vector3<f64>,
    shepard: ShepardSums,
}

impl Default for MlsSums {
    fn default() -> Self {
        Self {
            fit: MlsFit::default(),
            b: Vector3::zeros(),
            shepard: ShepardSums::default(),
        }
    }
}

impl MlsSums {
    /// Adds neighbour `j` at `x_ij = x_i - x_j` (zero for the particle itself).
    #[inline(always)]
    pub fn add(&mut self, m_j: f64, rho_j: f64, x_ij: Vec2, w: f64) {
        let p = MlsFit::basis(x_ij);
        self.fit.add(m_j / rho_j * w, p);
        self.b += (m_j * w) * p;
        self.shepard.add(m_j, rho_j, w);
    }

    /// The filtered density; `h` scales the conditioning test.
    pub fn density(&self, h: f64) -> f64 {
        match self.fit.intercept_weights(h) {
            Some(beta) => beta.dot(&self.b),
            None => self.shepard.density(),
        }
    }
}
