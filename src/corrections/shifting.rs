//! Particle shifting (Lind, Xu, Stansby & Rogers 2012; Skillen et al. 2013 for the
//! coefficient): after each step a particle moves down the gradient of the particle
//! concentration `C_i = Σ_j V_j W_ij`,
//!
//! `δr_i = -A h U dt ∇C_i`, `∇C_i = Σ_j V_j ∇_i W_ij`,
//!
//! with `U` the particle's own speed `|v_i|` (Lind's) or the flow's reference speed (δ⁺-SPH,
//! Sun et al. 2017, whose `CFL Ma (2h)²` is `4 h U dt` when `dt = CFL h / c0`), which keeps the distribution regular where the flow stretches it (the stagnation points
//! of the Taylor–Green vortex, the corners of a cavity) without changing the flow: the shift
//! is of order `h U dt`, below the truncation error of the step. Not part of the seed
//! paper; off unless `[scheme.shifting]` is given. Particles with `∇·r < 1.5` (the bulk
//! has 2 in 2D) are at a free surface and are not shifted, because there `∇C` points out of
//! the fluid and shifting would pull the surface apart. Each shift is capped at `0.2 h`.

use crate::equations::anti_clumping::{MONAGHAN_R, anti_clumping_factor};
use crate::math::{Real, Vec2, Xy};

/// The bulk-versus-surface threshold on `∇·r = -Σ_j V_j x_ij·∇_iW_ij`.
pub const SURFACE_DIVERGENCE: f64 = 1.5;

/// One neighbour's contribution `(V_j [1 + R (W_ij/W(Δx))⁴] ∇_iW_ij, -V_j x_ij·∇_iW_ij)` to
/// `∇C_i` and `∇·r`. The bracket (Monaghan 2000's anti-clumping term, as in δ⁺-SPH, Sun et
/// al. 2017, `R = 0.2`) pushes apart particles closer than the lattice spacing even where the
/// concentration is uniform: a lattice squeezed in one direction and stretched in the other
/// (a stagnation point) has no concentration gradient, only close pairs.
/// Generic over the precision: the `f64` pass and the `f32` lanes of the mixed one share it.
#[inline(always)]
pub fn concentration_terms<T: Real>(
    volume_j: T,
    x_ij: Xy<T>,
    grad_w: Xy<T>,
    w_ratio: T,
) -> (Xy<T>, T) {
    (
        grad_w.scale(volume_j * anti_clumping_factor(MONAGHAN_R, w_ratio)),
        -volume_j * x_ij.dot(grad_w),
    )
}

/// `-scale ∇C`, capped at length `cap`; zero for a free-surface particle. The flow's shift
/// and the packing differ only in `scale` and `cap`.
#[inline(always)]
fn down_gradient(scale: f64, cap: f64, grad_c: Vec2, div_r: f64) -> Vec2 {
    if div_r < SURFACE_DIVERGENCE {
        return Vec2::zeros();
    }
    let d = -scale * grad_c;
    let n = d.norm();
    if n > cap { d * (cap / n) } else { d }
}

/// The shift of one particle from its sums.
#[inline(always)]
pub fn shift(coefficient: f64, h: f64, speed: f64, dt: f64, grad_c: Vec2, div_r: f64) -> Vec2 {
    down_gradient(coefficient * h * speed * dt, 0.2 * h, grad_c, div_r)
}

/// `shift` without its component into a repulsive wall: `wall_normal` is the sum of the
/// normals (pointing into the fluid) of the wall particles within the support, weighted by
/// the kernel, zero away from walls. Repulsive particles are one row on the face, not a
/// continuation of the fluid's lattice, so they are left out of the concentration; near a
/// wall the fluid's concentration then falls towards the face, and the shift would push
/// particles into it. The tangential part, which regularises the rows along the wall, and
/// a part away from the wall are kept. Dummy walls need no guard: their particles count in
/// the concentration.
#[inline(always)]
pub fn off_the_wall(shift: Vec2, wall_normal: Vec2) -> Vec2 {
    let along = shift.dot(&wall_normal);
    let n2 = wall_normal.norm_squared();
    if along < 0.0 && n2 > 0.0 {
        shift - wall_normal * (along / n2)
    } else {
        shift
    }
}

/// The packing coefficient `β` of [`packing_shift`]: an explicit diffusion of the particle
/// positions with diffusivity `β h²` per iteration, stable for `β` well below 0.5.
pub const PACKING_COEFFICIENT: f64 = 0.1;

/// One packing iteration of the settling phase (Colagrossi et al. 2012's idea of packing the
/// start-up lattice against the bodies; here with the concentration gradient of the
/// shifting above): `δr_i = -β h² ∇C_i`, capped at `0.05 h`, free-surface particles kept.
///
/// Why it is needed: dummy-particle walls extrapolate the fluid's pressure, so a gap between
/// the fluid and a body's face has no restoring force and stays as it started. A face that
/// cuts the start lattice anywhere between two rows leaves the first fluid row anywhere from
/// 0 to dx from it instead of dx/2, and the body displaces that much more or less water: its
/// draft carries ±dx/2. The dummy lattice starts dx/2 inside every face, so the concentration
/// is uniform exactly when the first fluid row is dx/2 outside it; packing moves the fluid
/// there while the bodies are held, whatever dx and wherever the faces cut the start lattice.
/// On a curved face the dummy rings approximate the surface, and so does the packed row:
/// the disc of `tests/archimedes.rs` keeps a −1.96 % draft error at R = 3.8 h (−0.32 % at
/// 7.7 h).
#[inline(always)]
pub fn packing_shift(h: f64, grad_c: Vec2, div_r: f64) -> Vec2 {
    down_gradient(PACKING_COEFFICIENT * h * h, 0.05 * h, grad_c, div_r)
}
