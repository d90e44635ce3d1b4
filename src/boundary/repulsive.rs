//! Repulsive boundary particles: one line of particles on the wall, spaced `Δp = dx/2`,
//! whose force on a fluid particle is normal to the wall.
//!
//! A boundary particle `k` with unit normal `n_k` pushes fluid particle `i` with the
//! acceleration `B(ξ) χ(ψ) n_k`, where `ξ = (x_i - x_k)·n_k` is the normal distance, `ψ`
//! the tangential one and `χ(ψ) = 1 - ψ/Δp` for `0 ≤ ψ < Δp`, else 0 (Eq. 41). The hats
//! `χ` of a straight line of particles sum to 1 wherever the fluid particle is along it,
//! so a straight wall pushes with `B(ξ) n` exactly. Two forces `B` are offered:
//!
//! - **Monaghan & Kos (1999)**, the paper's (Eqs. 40–42, as corrected in docs/physics.md):
//!   `B = (β/ξ) f(ξ/h)`, `f = 2/3` (`q < 2/3`), `2q - 3q²/2` (`2/3 ≤ q < 1`),
//!   `(2 - q)²/2` (`1 ≤ q < 2`), 0 beyond, `β = 0.02 c²`. Its strength does not depend on
//!   the fluid's state, so the fluid rests where this fixed force meets its pressure:
//!   1.5–2.5 dx off the wall where the pressure is low, closer where it is high.
//! - **The missing support's pressure** (the default): the fluid's own pressure push,
//!   restored. Next to a wall a fluid particle's kernel support is cut, and its pressure
//!   term `-Σ_j m_j (p_i/ρ_i² + p_j/ρ_j²) ∇W_ij` then pushes it towards the wall by
//!   `(2 p_i/ρ_i) Σ_missing V_j ∇W_ij`, the sum over the fluid that would stand beyond the
//!   wall. The wall returns exactly that push, with the fluid's lattice continued beyond
//!   the wall face (rows `dx/2, 3dx/2, …` beyond the boundary particles, the mirror of the
//!   fluid's own rows) and averaged along the wall: `B = (2 p_i⁺/ρ_i) F(ξ)`,
//!   `F(ξ) = dx Σ_m G(ξ + (m + ½) dx)`, `G(η) = ∫ |∂W/∂y|(x, η) dx` (the normal kernel
//!   gradient of one row at distance `η`, per unit length). On a lattice at rest this
//!   matches the cut support's push row by row within 1 % (cubic spline, h = 1.3 dx:
//!   0.454 against 0.450 / dx on the first row, 0.054 against 0.055 on the second), so
//!   the fluid rests with its first row at `dx/2` from the boundary particles at every
//!   depth, and a body's fluid force is its pressure. `F` falls monotonically with `ξ`,
//!   so the rest position is stable. A fluid in tension (`p < 0`) is not pulled to the
//!   wall; a particle that reaches the wall with no pressure (a splash) meets the
//!   backstop: the Monaghan–Kos force with its `β`, less its value at `dx/2`, so zero
//!   outside `dx/2` and unbounded at the wall.
//!
//! Only the fluid side (`ξ > 0`) is pushed: a two-sided wall carries one particle per side.

use crate::kernel::Kernel;
use crate::math::Vec2;
use serde::{Deserialize, Serialize};

/// The repulsive force of a case (`boundary.repulsive_force`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RepulsiveForce {
    /// The missing kernel support's pressure, with a backstop inside `dx/2` (the default).
    #[default]
    Pressure,
    /// Monaghan & Kos (1999), the paper's: a fixed strength `β`.
    MonaghanKos,
}

/// Samples of the profile `F(ξ)` over `0 ≤ ξ < 2h` (linear interpolation between them).
const PROFILE_SAMPLES: usize = 128;

/// The resolved repulsive force.
#[derive(Debug, Clone, Copy)]
pub struct RepulsiveWall {
    /// Which force.
    pub kind: RepulsiveForce,
    /// `β` of the Monaghan–Kos force (m²/s²); 0 with the missing support's pressure.
    pub beta: f64,
    /// The backstop's `β` (m²/s²); 0 with the Monaghan–Kos force, which is its own.
    pub backstop: f64,
    /// Smoothing length `h` (m).
    pub h: f64,
    /// Boundary particle spacing `Δp` (m).
    pub spacing: f64,
    /// Where the fluid rests, `dx/2` from the boundary particles (m).
    pub rest: f64,
    /// `f(q)/ξ` at [`Self::rest`] (1/m), the backstop's zero.
    rest_gamma: f64,
    /// `F(ξ)` at `ξ = k · 2h/(PROFILE_SAMPLES - 1)` (1/m); all zero with the Monaghan–Kos
    /// force.
    profile: [f64; PROFILE_SAMPLES],
    /// The continued fluid's moments `A_nn(ξ)`, `A_tt(ξ)` at the same `ξ`: `A = Σ V_m
    /// ∇_iW_im ⊗ (x_m - x_i)` over it, `A_nn n⊗n + A_tt t⊗t` by its symmetry along the
    /// wall (the part of the kernel-gradient moment `Σ_j V_j ∇_iW_ij ⊗ x_ji = 1` the cut
    /// support lacks); zero with the Monaghan–Kos force.
    moments: [[f64; 2]; PROFILE_SAMPLES],
}

impl RepulsiveWall {
    /// The force `kind` for kernel `k`, particle spacing `dx`, boundary spacing `dx/2` and
    /// Monaghan–Kos strength `beta`.
    pub fn new<K: Kernel>(kind: RepulsiveForce, k: K, dx: f64, beta: f64) -> Self {
        let h = k.h();
        let rest = 0.5 * dx;
        let mut wall = Self {
            kind,
            beta,
            backstop: 0.0,
            h,
            spacing: 0.5 * dx,
            rest,
            rest_gamma: 0.0,
            profile: [0.0; PROFILE_SAMPLES],
            moments: [[0.0; 2]; PROFILE_SAMPLES],
        };
        wall.rest_gamma = wall.f(rest) / rest;
        if kind == RepulsiveForce::Pressure {
            wall.beta = 0.0;
            wall.backstop = beta;
            let step = k.support() / (PROFILE_SAMPLES - 1) as f64;
            for i in 0..PROFILE_SAMPLES {
                let (f, nn, tt) = mirror_rows(k, dx, i as f64 * step);
                wall.profile[i] = f;
                wall.moments[i] = [nn, tt];
            }
        }
        wall
    }

    /// `f(ξ/h)` of Eq. 42.
    #[inline(always)]
    fn f(&self, xi: f64) -> f64 {
        let q = xi / self.h;
        if q < 2.0 / 3.0 {
            2.0 / 3.0
        } else if q < 1.0 {
            2.0 * q - 1.5 * q * q
        } else if q < 2.0 {
            0.5 * (2.0 - q) * (2.0 - q)
        } else {
            0.0
        }
    }

    /// The sample below `ξ` and the fraction of the way to the next; `None` beyond the
    /// support.
    #[inline(always)]
    fn sample(&self, xi: f64) -> Option<(usize, f64)> {
        let s = xi / (2.0 * self.h) * (PROFILE_SAMPLES - 1) as f64;
        let i = s as usize;
        (i < PROFILE_SAMPLES - 1).then_some((i, s - i as f64))
    }

    /// `F(ξ)` by linear interpolation of the samples (1/m); zero beyond the support.
    #[inline(always)]
    pub fn profile(&self, xi: f64) -> f64 {
        match self.sample(xi) {
            Some((i, t)) => self.profile[i] + t * (self.profile[i + 1] - self.profile[i]),
            None => 0.0,
        }
    }

    /// `(A_nn, A_tt)` at `ξ` by linear interpolation; zero beyond the support.
    #[inline(always)]
    pub fn moments(&self, xi: f64) -> [f64; 2] {
        match self.sample(xi) {
            Some((i, t)) => {
                let (a, b) = (self.moments[i], self.moments[i + 1]);
                [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
            }
            None => [0.0; 2],
        }
    }

    /// Whether the fluid particles' wall strength is needed
    /// ([`crate::passes::wall_strength`]): with the missing support's pressure.
    pub fn restores_missing_support(&self) -> bool {
        self.kind == RepulsiveForce::Pressure
    }

    /// `χ(ψ) F(ξ) n_k`: boundary particle `k`'s share of the profile vector `N_i` of a
    /// fluid particle at `x_ik = x_i - x_k` (1/m).
    #[inline(always)]
    pub fn profile_vector(&self, x_ik: Vec2, n_k: Vec2) -> Vec2 {
        match self.reach(x_ik, n_k) {
            Some((xi, chi)) => (chi * self.profile(xi)) * n_k,
            None => Vec2::zeros(),
        }
    }

    /// `(ξ, χ(ψ))` of a fluid particle at `x_ik = x_i - x_k` from boundary particle `k`
    /// with normal `n_k`; `None` out of its reach (behind it, beyond `2h` or `Δp` along it).
    #[inline(always)]
    fn reach(&self, x_ik: Vec2, n_k: Vec2) -> Option<(f64, f64)> {
        let xi = x_ik.dot(&n_k);
        if xi <= 0.0 || xi >= 2.0 * self.h {
            return None;
        }
        let psi = (x_ik - xi * n_k).norm();
        (psi < self.spacing).then_some((xi, 1.0 - psi / self.spacing))
    }

    /// Acceleration of a fluid particle at `x_ik = x_i - x_k` with wall strength
    /// `strength` ([`crate::passes::wall_strength`]; m²/s²) from boundary particle `k`
    /// with normal `n_k`, in the wall's frame with body force `g_k = g - a_k` (m/s²).
    ///
    /// Besides the push, the continued fluid carries the hydrostatic pressure of the
    /// wall's frame, `p_m = p_i + ρ_i g_k·(x_m - x_i)`, whose share of the pressure term is
    /// `-A g_k`: the part of the pressure gradient the cut support misses, both normal to
    /// the wall (a floor's first row would otherwise lean on the backstop) and along it (a
    /// side wall's column would slide down it).
    #[inline(always)]
    pub fn acceleration(&self, x_ik: Vec2, n_k: Vec2, strength: f64, g_k: Vec2) -> Vec2 {
        let Some((xi, chi)) = self.reach(x_ik, n_k) else {
            return Vec2::zeros();
        };
        let f = self.f(xi);
        // The Monaghan–Kos force alone is `β/ξ f χ`: the other two terms are exactly 0
        // for it, so it is the same to the bit whatever they are.
        let backstop = self.backstop * (f / xi - self.rest_gamma).max(0.0);
        let missing = strength * self.profile(xi);
        let [a_nn, a_tt] = self.moments(xi);
        let t_k = Vec2::new(-n_k.y, n_k.x);
        let gradient = (a_nn * g_k.dot(&n_k)) * n_k + (a_tt * g_k.dot(&t_k)) * t_k;
        ((self.beta / xi * f + backstop + missing) * chi) * n_k - chi * gradient
    }
}

/// `(F, A_nn, A_tt)` of the missing support at `ξ` from the wall: the fluid rows at
/// `ξ + dx/2, ξ + 3dx/2, …` from the particle, each integrated along the wall (midpoint
/// rule over the support, a hundredth of `h` a step) and the rows `dx` apart. `F` (1/m) is
/// their normal kernel gradient `Σ V |∂W/∂y|`, `A_nn` and `A_tt` their moments
/// `Σ V |W'| η²/r` and `Σ V |W'| x²/r`.
fn mirror_rows<K: Kernel>(k: K, dx: f64, xi: f64) -> (f64, f64, f64) {
    let support = k.support();
    let steps = (200.0 * support / k.h()).ceil() as usize;
    let dxs = 2.0 * support / steps as f64;
    let (mut f, mut nn, mut tt) = (0.0, 0.0, 0.0);
    let mut eta = xi + 0.5 * dx;
    while eta < support {
        for s in 0..steps {
            let x = -support + (s as f64 + 0.5) * dxs;
            let r = (x * x + eta * eta).sqrt();
            if r < support {
                let g = -k.dw_dr(r) / r * dxs * dx;
                f += g * eta;
                nn += g * eta * eta;
                tt += g * x * x;
            }
        }
        eta += dx;
    }
    (f, nn, tt)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::CubicSpline;

    /// The truncated support's push on a particle of a square lattice's row `row` (0 =
    /// the first, `dx/2` from the wall), `Σ_j V_j ∂W/∂y` over the lattice.
    fn lattice_push(k: CubicSpline, dx: f64, row: usize) -> f64 {
        let y = (row as f64 + 0.5) * dx;
        let mut sum = 0.0;
        for j in 0..20 {
            for i in -20i32..=20 {
                let (xj, yj) = (f64::from(i) * dx, (j as f64 + 0.5) * dx);
                let (dxv, dyv) = (-xj, y - yj);
                let r = (dxv * dxv + dyv * dyv).sqrt();
                if r > 0.0 && r < k.support() {
                    sum += dx * dx * k.dw_dr(r) * dyv / r;
                }
            }
        }
        sum
    }

    #[test]
    fn the_mirror_rows_return_the_lattices_cut_support_push_row_by_row() {
        // The tolerance: the profile averages the rows along the wall, the lattice does
        // not, which matters most where the support is narrowest; 2 % of the first row's
        // push (h = dx: 1.7 %; h = 1.3 dx: 0.8 %).
        for h_factor in [1.0, 1.3, 1.5, 2.0] {
            let dx = 0.02;
            let k = CubicSpline::new(h_factor * dx);
            let wall = RepulsiveWall::new(RepulsiveForce::Pressure, k, dx, 1.0);
            let first = lattice_push(k, dx, 0);
            for row in 0..3 {
                let xi = (row as f64 + 0.5) * dx;
                let (lattice, profile) = (lattice_push(k, dx, row), wall.profile(xi));
                assert!(
                    (profile - lattice).abs() <= 0.02 * first,
                    "h = {h_factor} dx, row {row}: profile {profile}, lattice {lattice}"
                );
            }
        }
    }

    #[test]
    fn the_profile_falls_with_the_distance_so_the_rest_is_stable() {
        let dx = 0.02;
        let k = CubicSpline::new(1.3 * dx);
        let wall = RepulsiveWall::new(RepulsiveForce::Pressure, k, dx, 1.0);
        // From dx/4, well inside the rest distance dx/2, to the support's edge. (At the
        // wall itself F is flat, with a maximum 0.03 % above F(0) at 0.02 dx, where the
        // backstop holds the particle.)
        let mut last = f64::INFINITY;
        for i in 0..200 {
            let xi = 0.25 * dx + i as f64 / 200.0 * (2.0 * k.h() - 0.25 * dx);
            let f = wall.profile(xi);
            assert!(
                f <= last && f >= 0.0,
                "F rises at ξ = {xi}: {f} after {last}"
            );
            last = f;
        }
        assert_eq!(wall.profile(2.0 * k.h()), 0.0);
    }

    #[test]
    fn the_backstop_acts_inside_the_rest_distance_only() {
        let dx = 0.02;
        let k = CubicSpline::new(1.3 * dx);
        let wall = RepulsiveWall::new(RepulsiveForce::Pressure, k, dx, 40.0);
        let n = Vec2::new(0.0, 1.0);
        // No pressure: nothing outside dx/2, a push inside it.
        assert_eq!(
            wall.acceleration(Vec2::new(0.0, 0.5 * dx), n, 0.0, Vec2::zeros())
                .y,
            0.0
        );
        assert_eq!(
            wall.acceleration(Vec2::new(0.0, 0.8 * dx), n, 0.0, Vec2::zeros())
                .y,
            0.0
        );
        assert!(
            wall.acceleration(Vec2::new(0.0, 0.3 * dx), n, 0.0, Vec2::zeros())
                .y
                > 0.0
        );
        // The Monaghan–Kos force pushes at every distance up to 2h.
        let mk = RepulsiveWall::new(RepulsiveForce::MonaghanKos, k, dx, 40.0);
        assert!(
            mk.acceleration(Vec2::new(0.0, 0.8 * dx), n, 1e9, Vec2::new(3.0, -9.81))
                .y
                > 0.0
        );
        assert_eq!(
            mk.acceleration(Vec2::new(0.0, 0.8 * dx), n, 1e9, Vec2::new(3.0, -9.81)),
            mk.acceleration(Vec2::new(0.0, 0.8 * dx), n, 0.0, Vec2::zeros())
        );
    }
}
