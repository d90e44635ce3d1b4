//! Mass conservation in summation form (Eq. 27): `ρ_i = Σ_j m_j W_ij` (self included).
//! Only right where the kernel support is full (no free surface); offered for confined flows.

/// One neighbour's contribution `m_j W_ij`.
#[inline(always)]
pub fn summation_term(m_j: f64, w: f64) -> f64 {
    m_j * w
}
