//! Density diffusion (δ-SPH), beyond the paper: without it the continuity density of a
//! violent free-surface flow carries high-frequency pressure noise (the paper's Fig. 8).
//!
//! `D_i = 2 δ h c0 Σ_j [(ρ_j - ρ_i) - Δρ^H_ji] (x_ji · ∇_i W_ij / r²) (m_j/ρ_j)`
//! - Molteni & Colagrossi (2009): `Δρ^H = 0`.
//! - Fourtakas et al. (2019): `Δρ^H_ji = ρ0 g·(x_j - x_i)/c0²`, the hydrostatic density
//!   difference between the two particles, so that a fluid at rest under gravity does not
//!   diffuse (here linearised in `g z / c0²`, which is below the Mach-number error of WCSPH).
//!   In a moving tank the water at rest in it stands under `g − a`, `a` the tank's
//!   acceleration, and the hydrostatic part is taken under that
//!   ([`DensityDiffusion::in_frame`]): under `g` alone the diffusion would act on the
//!   hydrostatic density the tank's acceleration sets up and move water across the tank
//!   (it steepened a tank's tilt under uniform acceleration by 5 %, docs/sloshing.md).

use crate::math::{F8, Real, Vec2, Xy};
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

/// A resolved density-diffusion term, in the arithmetic of a path.
#[derive(Debug, Clone, Copy)]
pub struct DensityDiffusion<T = f64> {
    /// `2 δ h c0` (m²/s).
    pub coefficient: T,
    /// `ρ0 g / c0²` (kg/m⁴): zero for Molteni–Colagrossi.
    pub hydrostatic: Xy<T>,
    /// `ρ0 / c0²` for Fourtakas, zero for Molteni–Colagrossi: what turns a body force
    /// into `hydrostatic`.
    pub compliance: T,
}

impl DensityDiffusion {
    /// Builds the term for `δ`, smoothing length `h`, sound speed `c0`.
    pub fn new(model: DiffusionModel, delta: f64, h: f64, c0: f64, rho0: f64, g: Vec2) -> Self {
        let compliance = match model {
            DiffusionModel::MolteniColagrossi => 0.0,
            DiffusionModel::Fourtakas => rho0 / (c0 * c0),
        };
        let hydrostatic = match model {
            DiffusionModel::MolteniColagrossi => Vec2::zeros(),
            DiffusionModel::Fourtakas => rho0 * g / (c0 * c0),
        };
        Self {
            coefficient: 2.0 * delta * h * c0,
            hydrostatic: hydrostatic.into(),
            compliance,
        }
    }

    /// The hydrostatic part taken in a frame accelerating at `a` (a moving tank, whose
    /// water at rest in it stands under `g − a`), for gravity `g`.
    pub fn in_frame(&mut self, g: Vec2, a: Vec2) {
        self.hydrostatic = (self.compliance * (g - a)).into();
    }

    /// No diffusion.
    pub fn off() -> Self {
        Self {
            coefficient: 0.0,
            hydrostatic: Xy::new(0.0, 0.0),
            compliance: 0.0,
        }
    }

    /// The term's constants in `f32` lanes (made once a pass).
    pub fn lanes(&self) -> DensityDiffusion<F8> {
        DensityDiffusion {
            coefficient: F8::c(self.coefficient),
            hydrostatic: Xy::new(F8::c(self.hydrostatic.x), F8::c(self.hydrostatic.y)),
            compliance: F8::c(self.compliance),
        }
    }
}

impl<T: Real> DensityDiffusion<T> {
    /// One neighbour's contribution, with `x_ij = x_i - x_j`, `x_ij·∇_iW_ij` (`x_dot_grad`,
    /// of the uncorrected gradient) and `1/r²` (`inv_r2`): a pass whose gradient is
    /// `F x_ij` may give their product, `F`, and 1. The densities enter only by their
    /// difference, so a path may give them less `ρ0` (the lanes do, so that the difference
    /// keeps its digits in `f32`).
    #[inline(always)]
    pub fn term(
        &self,
        rho_i: T,
        rho_j: T,
        volume_j: T,
        x_ij: Xy<T>,
        x_dot_grad: T,
        inv_r2: T,
    ) -> T {
        // Δρ^H_ji = ρ0 g·(x_j - x_i)/c0² = -hydrostatic·x_ij
        let drho = (rho_j - rho_i) + self.hydrostatic.dot(x_ij);
        // x_ji·∇_iW = -x_ij·∇_iW ≥ 0
        self.coefficient * drho * (-x_dot_grad) * inv_r2 * volume_j
    }
}
