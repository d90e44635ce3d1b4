//! Moving-least-squares density re-initialisation (Dilts 1999):
//! `ρ_i = Σ_j m_j (β0 + β1 x_ij + β2 y_ij) W_ij`, `β = A_i⁻¹ (1, 0, 0)ᵀ`,
//! `A_i = Σ_j (m_j/ρ_j) W_ij [1, x_ij, y_ij]ᵀ [1, x_ij, y_ij]` (self included);
//! Shepard where `A_i` is singular (e.g. at a free surface).

use super::shepard::ShepardSums;
use crate::math::Vec2;
use nalgebra::{Matrix3, Vector3};

/// Running sums of the MLS filter.
#[derive(Debug, Clone, Copy)]
pub struct MlsSums {
    a: Matrix3<f64>,
    /// `Σ m_j W_ij [1, x_ij, y_ij]`.
    b: Vector3<f64>,
    shepard: ShepardSums,
}

impl Default for MlsSums {
    fn default() -> Self {
        Self {
            a: Matrix3::zeros(),
            b: Vector3::zeros(),
            shepard: ShepardSums::default(),
        }
    }
}

impl MlsSums {
    /// Adds neighbour `j` at `x_ij = x_i - x_j` (zero for the particle itself).
    #[inline(always)]
    pub fn add(&mut self, m_j: f64, rho_j: f64, x_ij: Vec2, w: f64) {
        let p = Vector3::new(1.0, x_ij.x, x_ij.y);
        self.a += (m_j / rho_j * w) * p * p.transpose();
        self.b += (m_j * w) * p;
        self.shepard.add(m_j, rho_j, w);
    }

    /// The filtered density; `h` scales the conditioning test.
    pub fn density(&self, h: f64) -> f64 {
        // Scale the moment rows so that the determinant is dimensionless.
        let s = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0 / h, 1.0 / h));
        let a = s * self.a * s;
        let a0 = a[(0, 0)];
        if a0 > 0.0
            && a.determinant() > 1e-6 * a0 * a0 * a0
            && let Some(inv) = a.try_inverse()
        {
            let beta = s * inv.column(0);
            return beta.dot(&self.b);
        }
        self.shepard.density()
    }
}
