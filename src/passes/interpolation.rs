//! The fluid's fields at arbitrary points (the probes, the validation profiles): SPH
//! interpolation (Eq. 11) made first-order consistent by the moving-least-squares fit of
//! [`crate::corrections::mls`], so that a point near a wall, whose support holds fluid on one
//! side only, is not biased towards the interior as a Shepard average would be.

use crate::corrections::mls::MlsFit;
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::{CellGrid, CellIndex};
use crate::particles::Fluid;
use nalgebra::Vector3;
use rayon::prelude::*;

/// Fields interpolated at a point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sample {
    /// Velocity (m/s).
    pub velocity: Vec2,
    /// Pressure (Pa).
    pub pressure: f64,
    /// Density (kg/m³).
    pub density: f64,
    /// Temperature (0 without the energy equation).
    pub temperature: f64,
}

/// The fields at `points`; `None` where no fluid particle is within the kernel support.
/// Where the fit is singular (one or two neighbours) the Shepard average is used.
pub fn interpolate<K: Kernel>(
    k: K,
    grid: &CellGrid,
    index: &CellIndex,
    f: &Fluid,
    points: &[Vec2],
) -> Vec<Option<Sample>> {
    let s2 = k.support() * k.support();
    let energy = !f.temp.is_empty();
    points
        .par_iter()
        .map(|&p| {
            let mut fit = MlsFit::default();
            // The weighted sums of each field times the basis.
            let mut sums = [Vector3::<f64>::zeros(); 5];
            for (range, shift) in grid.neighbour_ranges(index, p) {
                let xp = p + shift;
                for j in range {
                    let x_pj = xp - f.pos[j];
                    let r2 = x_pj.norm_squared();
                    if r2 < s2 {
                        let w = f.mass[j] / f.rho[j] * k.w(r2.sqrt());
                        let basis = MlsFit::basis(x_pj);
                        fit.add(w, basis);
                        let t = if energy { f.temp[j] } else { 0.0 };
                        let values = [f.vel[j].x, f.vel[j].y, f.pressure[j], f.rho[j], t];
                        for (s, v) in sums.iter_mut().zip(values) {
                            *s += (w * v) * basis;
                        }
                    }
                }
            }
            if fit.weight() <= 0.0 {
                return None;
            }
            let beta = fit
                .intercept_weights(k.h())
                .unwrap_or_else(|| Vector3::new(1.0 / fit.weight(), 0.0, 0.0));
            let v = sums.map(|s| beta.dot(&s));
            Some(Sample {
                velocity: Vec2::new(v[0], v[1]),
                pressure: v[2],
                density: v[3],
                temperature: v[4],
            })
        })
        .collect()
}
