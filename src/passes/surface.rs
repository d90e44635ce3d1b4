//! The free surface along a vertical line (the wave gauges): the highest point at which
//! the kernel-summed colour function `c(y) = Σ_j (m_j/ρ_j) W(|(x, y) − x_j|)` is ½. Deep
//! in the fluid c ≈ 1 and above it 0; a full half-space crosses ½ at its edge, which for
//! a lattice of spacing dx is dx/2 above its top row, where the fluid's own volume ends.
//!
//! Near a wall the colour of the water itself is less than 1 (the wall's side of the
//! kernel is empty): there the level is where it falls to half its value one support
//! below.
//!
//! Searched from the top down, so a gap in the fluid (a cavity under a breaking crest)
//! does not end the search early; a droplet above the surface is passed over, its few
//! particles summing to less than ½.

use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::particles::Fluid;

/// Steps of the downward search, in units of the kernel support: fine enough never to
/// step over a layer of fluid.
const SEARCH_STEP: f64 = 0.125;

/// The surface height at `x` (m), to 10⁻⁶ of the support; `None` where no fluid is within
/// the support of the line (a dry gauge).
pub fn surface_height<K: Kernel>(k: K, f: &Fluid, x: f64) -> Option<f64> {
    surface_along(k, f, Vec2::new(x, 0.0), Vec2::new(0.0, 1.0))
}

/// The surface's distance from `origin` along the line through it in the direction of
/// the unit vector `up` (a gauge on a tilted tank, in the tank's frame); `None` where no
/// fluid is within the support of the line. For a vertical line through `(x, 0)` it is
/// [`surface_height`] to the bit: the heights and distances are computed as they would be.
pub fn surface_along<K: Kernel>(k: K, f: &Fluid, origin: Vec2, up: Vec2) -> Option<f64> {
    let support = k.support();
    let across = Vec2::new(up.y, -up.x);
    // The particles within the support of the line: (their height along it, their
    // distance from it squared, their volume).
    let near: Vec<(f64, f64, f64)> = f
        .pos
        .iter()
        .zip(f.mass.iter().zip(&f.rho))
        .map(|(p, mr)| {
            let d = p - origin;
            (d.dot(&up), d.dot(&across), mr)
        })
        .filter(|(_, side, _)| side.abs() < support)
        .map(|(height, side, (m, rho))| (height, side * side, m / rho))
        .collect();
    let colour = |y: f64| -> f64 {
        near.iter()
            .map(|&(yj, dx2, vol)| {
                let r = (dx2 + (y - yj) * (y - yj)).sqrt();
                if r < support { vol * k.w(r) } else { 0.0 }
            })
            .sum()
    };
    let top = near.iter().map(|n| n.0).fold(f64::NEG_INFINITY, f64::max);
    let bottom = near.iter().map(|n| n.0).fold(f64::INFINITY, f64::min);
    if near.is_empty() {
        return None;
    }
    // From above the highest particle, down until the colour reaches half of `full`.
    let crossing = |full: f64| -> Option<f64> {
        let (mut above, mut below) = (top + support, top + support);
        while colour(below) < 0.5 * full {
            above = below;
            below -= SEARCH_STEP * support;
            if below < bottom - support {
                return None;
            }
        }
        while above - below > 1e-6 * support {
            let mid = 0.5 * (above + below);
            if colour(mid) < 0.5 * full {
                above = mid;
            } else {
                below = mid;
            }
        }
        Some(0.5 * (above + below))
    };
    let first = crossing(1.0)?;
    // Within a support of a wall the wall's side of the kernel holds no fluid, and the
    // colour of the water itself is less than 1 (three quarters at the wall): the
    // surface is where the colour falls to half of what it is one support below, in the
    // water. Elsewhere that is 1 and the first crossing stands. (Without that much water
    // under the surface, the bed's deficit would be taken for the wall's: no correction.)
    let below = first - support;
    if below - support < bottom {
        return Some(first);
    }
    let full = colour(below).min(1.0);
    if full < 1.0 {
        crossing(full)
    } else {
        Some(first)
    }
}
