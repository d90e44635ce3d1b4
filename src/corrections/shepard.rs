//! Shepard density re-initialisation: `ρ_i = Σ_j m_j W_ij / Σ_j (m_j/ρ_j) W_ij` (self included).

/// Running sums of the Shepard filter.
#[derive(Debug, Clone, Copy, Default)]
pub struct ShepardSums {
    /// `Σ m_j W_ij`.
    pub mass: f64,
    /// `Σ (m_j/ρ_j) W_ij`.
    pub volume: f64,
}

impl ShepardSums {
    /// Adds neighbour `j` (or the particle itself with `W(0)`).
    #[inline(always)]
    pub fn add(&mut self, m_j: f64, rho_j: f64, w: f64) {
        self.mass += m_j * w;
        self.volume += m_j / rho_j * w;
    }

    /// The filtered density.
    #[inline(always)]
    pub fn density(&self) -> f64 {
        self.mass / self.volume
    }
}
