//! The health monitor's pass over the fluid after every step: the deepest particle beyond a
//! wall or body face and the density extremes. Max and min are exact in any order, so the
//! result does not depend on the thread count.

use super::faces::WallFaceSet;
use super::solids::BodySolids;
use crate::math::Vec2;
use rayon::prelude::*;

/// What one pass found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HealthScan {
    /// Deepest a particle's centre stands beyond a wall or body face (m).
    pub depth: f64,
    /// Smallest density (kg/m³).
    pub rho_min: f64,
    /// Largest density (kg/m³).
    pub rho_max: f64,
}

impl Default for HealthScan {
    fn default() -> Self {
        HealthScan {
            depth: 0.0,
            rho_min: f64::INFINITY,
            rho_max: f64::NEG_INFINITY,
        }
    }
}

impl HealthScan {
    /// Scans the positions and densities against the faces and solids.
    pub fn of(pos: &[Vec2], rho: &[f64], faces: &WallFaceSet, solids: &BodySolids) -> Self {
        let n = pos.len();
        let block = crate::particles::cheap_part(n);
        let (walls, bodies) = (!faces.is_empty(), !solids.is_empty());
        (0..n.div_ceil(block))
            .into_par_iter()
            .map(|b| {
                let r = b * block..((b + 1) * block).min(n);
                let mut s = Self::default();
                for &q in &rho[r.clone()] {
                    s.rho_min = s.rho_min.min(q);
                    s.rho_max = s.rho_max.max(q);
                }
                if walls {
                    for &p in &pos[r.clone()] {
                        s.depth = s.depth.max(faces.depth(p));
                    }
                }
                if bodies {
                    for &p in &pos[r] {
                        s.depth = s.depth.max(solids.depth(p));
                    }
                }
                s
            })
            .reduce(HealthScan::default, |a, b| HealthScan {
                depth: a.depth.max(b.depth),
                rho_min: a.rho_min.min(b.rho_min),
                rho_max: a.rho_max.max(b.rho_max),
            })
    }
}
