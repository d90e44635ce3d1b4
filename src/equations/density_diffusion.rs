//! Density diffusion (δ-SPH), beyond the paper: without it the continuity density of a
//! violent free-surface flow carries high-frequency pressure noise (the paper's Fig. 8).
//!
//! `D_i = 2 δ h c0 Σ_j [(ρ_j - ρ_i) - Δρ^H_ji] (x_ji · ∇_i W_ij / r²) (m_j/ρ_j)`
//! - Molteni & Colagrossi (2009): `Δρ^H = 0`.
//! - Fourtakas et al. (2019): `Δρ^H_ji = ρ0 g·(x_j - x_i)/c0²`, the hydrostatic density
//!   difference between the two particles, so that a fluid at rest under gravity does not
//!   diffuse (here linearised in `g z / c0²`, which is below the Mach-number error of WCSPH).

use crate::math::{F8, V8, Vec2};
use serde::{Deserialize, Serialize};

/// Which density-diffusion term.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DiffusionModel {
    /// Molteni & Colagrossi 2009.
    MolteniColagrossi,
    /// Fourtakas et al. 2019 (hydrostatic part removed).
    Fourtakas,
}

/// A resolved density-diffusion term.
#[derive(Debug, Clone, Copy)]
pub struct DensityDiffusion {
    /// `2 δ h c0` (m²/s).
    pub coefficient: f64,
    /// `ρ0 g / c0²` (kg/m⁴·m... per metre of height): zero for Molteni–Colagrossi.
    pub hydrostatic: Vec2,
}

impl DensityDiffusion {
    /// Builds the term for `δ`, smoothing length `h`, sound speed `c0`.
    pub fn new(model: DiffusionModel, delta: f64, h: f64, c0: f64, rho0: f64, g: Vec2) -> Self {
        let hydrostatic = match model {
            DiffusionModel::MolteniColagrossi => Vec2::zeros(),
            DiffusionModel::Fourtakas => rho0 * g / (c0 * c0),
        };
        Self {
            coefficient: 2.0 * delta * h * c0,
            hydrostatic,
        }
    }

    /// One neighbour's contribution, with `x_ij = x_i - x_j`, `inv_r2 = 1/|x_ij|²` and the
    /// uncorrected `∇_i W_ij`.
    #[inline(always)]
    pub fn term(
        &self,
        rho_i: f64,
        rho_j: f64,
        volume_j: f64,
        x_ij: Vec2,
        inv_r2: f64,
        grad_w: Vec2,
    ) -> f64 {
        // Δρ^H_ji = ρ0 g·(x_j - x_i)/c0² = -hydrostatic·x_ij
        let drho = (rho_j - rho_i) + self.hydrostatic.dot(&x_ij);
        // x_ji·∇_iW = -x_ij·∇_iW ≥ 0
        self.coefficient * drho * (-x_ij.dot(&grad_w)) * inv_r2 * volume_j
    }

    /// The term's constants in `f32` lanes, for [`DiffusionLanes::term`] (made once a pass).
    pub fn lanes(&self) -> DiffusionLanes {
        DiffusionLanes {
            coefficient: F8::splat(self.coefficient as f32),
            hydrostatic: V8::splat(self.hydrostatic.x as f32, self.hydrostatic.y as f32),
        }
    }
}

/// [`DensityDiffusion`] in eight `f32` lanes ([`crate::lanes`]): its constants broadcast once
/// a pass (in the pair loop they were converted and broadcast at every candidate).
#[derive(Debug, Clone, Copy)]
pub struct DiffusionLanes {
    coefficient: F8,
    hydrostatic: V8,
}

impl DiffusionLanes {
    /// [`DensityDiffusion::term`] in eight lanes, with the densities as `ρ - ρ0` (their
    /// difference keeps its digits in `f32`), for the mixed pass's uncorrected gradient
    /// `∇W = F x_ij` (`grad_factor` = F), where `x_ij·∇W / r² = F`.
    #[inline(always)]
    pub fn term(&self, drho_i: F8, drho_j: F8, volume_j: F8, x_ij: V8, grad_factor: F8) -> F8 {
        let drho = (drho_j - drho_i) + self.hydrostatic.dot(x_ij);
        self.coefficient * drho * (-grad_factor) * volume_j
    }
}
