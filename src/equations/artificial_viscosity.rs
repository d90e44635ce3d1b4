//! Monaghan (1992) artificial viscosity: for `v_ij·x_ij < 0`,
//! `Π_ij = (-α c̄_ij μ_ij + β μ_ij²)/ρ̄_ij`, `μ_ij = h v_ij·x_ij / (r² + 0.01 h²)`, entering the
//! momentum sum as `-m_j Π_ij ∇_i W_ij` (physics.md, Section 2.7).

use crate::math::{F8, V8, Vec2};

/// Coefficients of the artificial viscosity.
#[derive(Debug, Clone, Copy)]
pub struct Monaghan1992Viscosity {
    /// Linear (bulk) coefficient α.
    pub alpha: f64,
    /// Quadratic (von Neumann–Richtmyer) coefficient β.
    pub beta: f64,
}

impl Monaghan1992Viscosity {
    /// One neighbour's contribution `-m_j Π_ij ∇_i W_ij` (zero for separating pairs).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn term(
        &self,
        h: f64,
        m_j: f64,
        c_mean: f64,
        rho_mean: f64,
        v_ij: Vec2,
        x_ij: Vec2,
        r2: f64,
        grad_w: Vec2,
    ) -> Vec2 {
        // hv = h v_ij·x_ij for approaching pairs and 0 for separating ones (Π = 0), without
        // a branch: which way a neighbour moves is a coin toss for the branch predictor.
        let hv = h * v_ij.dot(&x_ij).min(0.0);
        let d = r2 + 0.01 * h * h;
        // Π = (-α c̄ μ + β μ²)/ρ̄ with μ = hv/d, over a single division.
        let pi = hv * (self.beta * hv - self.alpha * c_mean * d) / (d * d * rho_mean);
        -m_j * pi * grad_w
    }

    /// The term's constants in `f32` lanes for the smoothing length `h` and the sound
    /// speed `c` (a weakly compressible pair's mean), for [`ArtificialViscosityLanes::term`].
    pub fn lanes(&self, h: f64, c: f64) -> ArtificialViscosityLanes {
        ArtificialViscosityLanes {
            h: F8::splat(h as f32),
            eta2: F8::splat((0.01 * h * h) as f32),
            alpha_c: F8::splat((self.alpha * c) as f32),
            beta: F8::splat(self.beta as f32),
        }
    }
}

/// [`Monaghan1992Viscosity`] in eight `f32` lanes ([`crate::lanes`]), its constants
/// broadcast once a pass.
#[derive(Debug, Clone, Copy)]
pub struct ArtificialViscosityLanes {
    h: F8,
    /// `0.01 h²`.
    eta2: F8,
    /// `α c̄`.
    alpha_c: F8,
    beta: F8,
}

impl ArtificialViscosityLanes {
    /// [`Monaghan1992Viscosity::term`] in eight lanes, with `v_ij·x_ij` (`v_dot_x`) shared
    /// with the continuity term.
    #[inline(always)]
    pub fn term(&self, m_j: F8, rho_mean: F8, v_dot_x: F8, r2: F8, grad_w: V8) -> V8 {
        let hv = self.h * v_dot_x.fast_min(F8::ZERO);
        let d = self.eta2 + r2;
        let num = hv * (self.beta * hv - self.alpha_c * d);
        let pi = num / (d * d * rho_mean);
        grad_w.scale(-m_j * pi)
    }
}
