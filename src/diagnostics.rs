//! Integral diagnostics of a state (one `timeseries.csv` row) and divergence detection.
//!
//! Sums run sequentially in particle order (which depends on positions only), so the
//! numbers do not depend on the thread count.

use crate::error::RunError;
use crate::math::Vec2;
use crate::particles::Fluid;
use rayon::prelude::*;

/// One row of `timeseries.csv`.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Diagnostics {
    /// Simulated time (s).
    pub time: f64,
    /// Step number.
    pub step: u64,
    /// Current time step (s).
    pub dt: f64,
    /// Fluid particles.
    pub particles: usize,
    /// `Σ m` (kg per metre of depth).
    pub fluid_mass: f64,
    /// `Σ ½ m |v|²` (J/m).
    pub kinetic_energy: f64,
    /// `-Σ m g·x` (J/m), relative to the origin.
    pub potential_energy: f64,
    /// Largest particle speed (m/s).
    pub max_speed: f64,
    /// The fluid's right edge: largest particle x plus dx/2 (a particle stands for a dx-wide
    /// square), m.
    pub front_x: f64,
    /// Top of the water at the back (left) wall: the highest particle within 2 dx of the
    /// fluid's left edge, plus dx/2 (m). Measured from the water's own edge, not the wall's
    /// face, so that a gap between them (a repulsive wall's stand-off) does not hide it.
    pub column_height: f64,
    /// Smallest density (kg/m³).
    pub rho_min: f64,
    /// Largest density (kg/m³).
    pub rho_max: f64,
    /// Largest pressure (Pa).
    pub p_max: f64,
    /// `Σ m v`, x component (kg/s per metre of depth).
    pub momentum_x: f64,
    /// `Σ m v`, y component (kg/s per metre of depth).
    pub momentum_y: f64,
    /// The mass of the particles that left the domain (kg/m): with `fluid_mass`, the
    /// initial mass.
    pub escaped_mass: f64,
}

impl Diagnostics {
    /// CSV header, in field order.
    pub const HEADER: &'static str = "time,step,dt,particles,fluid_mass,kinetic_energy,potential_energy,max_speed,front_x,column_height,rho_min,rho_max,p_max,momentum_x,momentum_y,escaped_mass";

    /// Measures `fluid`.
    pub fn measure(fluid: &Fluid, gravity: Vec2, dx: f64) -> Self {
        let mut d = Diagnostics {
            particles: fluid.len(),
            front_x: f64::NEG_INFINITY,
            column_height: f64::NEG_INFINITY,
            rho_min: f64::INFINITY,
            rho_max: f64::NEG_INFINITY,
            p_max: f64::NEG_INFINITY,
            ..Default::default()
        };
        for i in 0..fluid.len() {
            let (m, x, v) = (fluid.mass[i], fluid.pos[i], fluid.vel[i]);
            d.fluid_mass += m;
            d.kinetic_energy += 0.5 * m * v.norm_squared();
            d.momentum_x += m * v.x;
            d.momentum_y += m * v.y;
            d.potential_energy -= m * gravity.dot(&x);
            d.max_speed = d.max_speed.max(v.norm());
            d.front_x = d.front_x.max(x.x + 0.5 * dx);
            d.rho_min = d.rho_min.min(fluid.rho[i]);
            d.rho_max = d.rho_max.max(fluid.rho[i]);
            d.p_max = d.p_max.max(fluid.pressure[i]);
        }
        let back = fluid.pos.iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
        d.column_height = fluid
            .pos
            .iter()
            .filter(|p| p.x < back + 2.0 * dx)
            .map(|p| p.y + 0.5 * dx)
            .fold(0.0, f64::max);
        d
    }

    /// The CSV row, in [`Diagnostics::HEADER`] order.
    pub fn csv_row(&self) -> String {
        format!(
            "{:.9e},{},{:.6e},{},{:.12e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.12e}",
            self.time,
            self.step,
            self.dt,
            self.particles,
            self.fluid_mass,
            self.kinetic_energy,
            self.potential_energy,
            self.max_speed,
            self.front_x,
            self.column_height,
            self.rho_min,
            self.rho_max,
            self.p_max,
            self.momentum_x,
            self.momentum_y,
            self.escaped_mass
        )
    }
}

/// What the end of a step needs to know of the whole fluid, from one parallel pass: the
/// largest speed and acceleration (the next time step) and whether any particle left the
/// domain or went bad (only then are the slower passes that find and report it run).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepScan {
    /// Largest `|v|²`.
    pub max_speed2: f64,
    /// Largest `|a|²`.
    pub max_acc2: f64,
    /// Largest density (kg/m³).
    pub max_rho: f64,
    /// A particle with a finite position outside `[min, max]`.
    pub escaped: bool,
    /// A particle with a non-finite state or a density ≤ 0.
    pub bad: bool,
}

impl StepScan {
    /// Scans `fluid` against the domain `[min, max]`. The reduction (max, or) is exact in
    /// any order, so the result does not depend on the thread count.
    ///
    /// It runs every step, so it is written for speed: per block of particles, a plain loop
    /// over the tests [`state_is_bad`] and [`escaped`], which have no short-circuits (one
    /// `is_finite` test and branch a field cost 74 instructions a particle).
    pub fn of(fluid: &Fluid, min: Vec2, max: Vec2) -> Self {
        let (pos, vel, acc, rho) = (&fluid.pos, &fluid.vel, &fluid.acc, &fluid.rho);
        let n = pos.len();
        let block = crate::particles::cheap_part(n);
        (0..n.div_ceil(block))
            .into_par_iter()
            .map(|b| {
                let r = b * block..((b + 1) * block).min(n);
                let mut s = Self::default();
                for i in r.clone() {
                    s.add(pos[i], vel[i], acc[i], rho[i], min, max);
                }
                let temp = fluid.temp.get(r).unwrap_or_default();
                s.bad |= temp.iter().any(|t| !t.is_finite());
                s
            })
            .reduce(StepScan::default, StepScan::merge)
    }

    /// Adds one particle's position, velocity, acceleration and density (its temperature is
    /// the caller's to test).
    #[inline(always)]
    pub fn add(&mut self, x: Vec2, v: Vec2, a: Vec2, rho: f64, min: Vec2, max: Vec2) {
        self.max_speed2 = self.max_speed2.max(v.norm_squared());
        self.max_acc2 = self.max_acc2.max(a.norm_squared());
        self.max_rho = self.max_rho.max(rho);
        self.bad |= state_is_bad(x, v, rho);
        self.escaped |= escaped(x, min, max);
    }

    /// The scan of two sets of particles from theirs.
    pub fn merge(a: Self, b: Self) -> Self {
        StepScan {
            max_speed2: a.max_speed2.max(b.max_speed2),
            max_acc2: a.max_acc2.max(b.max_acc2),
            max_rho: a.max_rho.max(b.max_rho),
            escaped: a.escaped | b.escaped,
            bad: a.bad | b.bad,
        }
    }
}

/// `q - q`: 0 for a finite `q`, NaN for ±∞ and NaN, so a sum of them is 0 exactly when
/// every term is finite (one add a field, no branch).
#[inline(always)]
#[allow(clippy::eq_op)]
fn zero_if_finite(q: f64) -> f64 {
    q - q
}

/// A finite position outside the domain `[min, max]`: a particle that left it (a non-finite
/// one is [`is_bad`]). Without short-circuits, for the step's scan.
#[inline(always)]
pub fn escaped(x: Vec2, min: Vec2, max: Vec2) -> bool {
    let finite = zero_if_finite(x.x) + zero_if_finite(x.y) == 0.0;
    finite & ((x.x < min.x) | (x.y < min.y) | (x.x > max.x) | (x.y > max.y))
}

/// A non-finite position, velocity or density, or a density ≤ 0, without short-circuits.
#[inline(always)]
fn state_is_bad(x: Vec2, v: Vec2, rho: f64) -> bool {
    let sum = zero_if_finite(x.x)
        + zero_if_finite(x.y)
        + zero_if_finite(v.x)
        + zero_if_finite(v.y)
        + zero_if_finite(rho);
    (sum != 0.0) | (rho <= 0.0)
}

/// Particle `i` has a non-finite position, velocity, density or temperature, or a
/// density ≤ 0: the test of the step's scan, for one particle.
#[inline]
fn is_bad(fluid: &Fluid, i: usize) -> bool {
    state_is_bad(fluid.pos[i], fluid.vel[i], fluid.rho[i])
        || fluid.temp.get(i).is_some_and(|t| !t.is_finite())
}

/// The first particle (in storage order) whose state is not finite or that left the domain.
pub fn check_state(
    fluid: &Fluid,
    min: Vec2,
    max: Vec2,
    time: f64,
    step: u64,
) -> Result<(), RunError> {
    let bad = (0..fluid.len())
        .into_par_iter()
        .position_first(|i| is_bad(fluid, i) || escaped(fluid.pos[i], min, max));
    match bad {
        None => Ok(()),
        Some(i) => {
            let (x, v, r) = (fluid.pos[i], fluid.vel[i], fluid.rho[i]);
            let reason = if !(x.x.is_finite() && x.y.is_finite()) {
                "has a non-finite position".to_string()
            } else if !(v.x.is_finite() && v.y.is_finite()) {
                "has a non-finite velocity".to_string()
            } else if !r.is_finite() || r <= 0.0 {
                format!("has density {r}")
            } else if let Some(t) = fluid.temp.get(i).filter(|t| !t.is_finite()) {
                format!("has temperature {t} (a wall temperature expression may be undefined now)")
            } else {
                format!(
                    "left the domain [{:.3}, {:.3}] × [{:.3}, {:.3}] with speed {:.3} m/s",
                    min.x,
                    max.x,
                    min.y,
                    max.y,
                    v.norm()
                )
            };
            Err(RunError::Diverged {
                time,
                step,
                particle: fluid.id[i],
                reason,
                x: x.x,
                y: x.y,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 10 000 particles (three blocks of the scan) at rest inside the unit square, but
    /// for the one the test changes, at index 9000 (in the last block).
    fn scan_with(change: impl Fn(&mut Fluid, usize)) -> StepScan {
        let mut f = Fluid::default();
        for i in 0..10_000 {
            let x = Vec2::new((i % 100) as f64 / 100.0, (i / 100) as f64 / 100.0);
            f.push(x, Vec2::new(0.1, 0.0), 1000.0, 1.0);
        }
        change(&mut f, 9000);
        StepScan::of(&f, Vec2::new(0.0, 0.0), Vec2::new(1.0, 1.0))
    }

    /// A column 1 m wide and 2 m tall standing 3 dx off the back wall (x = 0), with a
    /// surge 0.3 m deep running from it: the column's height is read at the water's edge,
    /// whatever the gap.
    #[test]
    fn column_height_is_read_at_the_waters_edge() {
        let dx = 0.02;
        let mut f = Fluid::default();
        let cells = |w: f64| (w / dx).round() as usize;
        for i in 0..cells(1.0) {
            for j in 0..cells(2.0) {
                let p = Vec2::new(3.0 * dx + (i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
                f.push(p, Vec2::zeros(), 1000.0, dx * dx * 1000.0);
            }
        }
        for i in 0..cells(2.0) {
            for j in 0..cells(0.3) {
                let p = Vec2::new(
                    1.0 + 3.0 * dx + (i as f64 + 0.5) * dx,
                    (j as f64 + 0.5) * dx,
                );
                f.push(p, Vec2::zeros(), 1000.0, dx * dx * 1000.0);
            }
        }
        let d = Diagnostics::measure(&f, Vec2::new(0.0, -9.81), dx);
        assert!((d.column_height - 2.0).abs() < 1e-9, "{}", d.column_height);
        assert!((d.front_x - (3.0 + 3.0 * dx)).abs() < 1e-9, "{}", d.front_x);
    }

    #[test]
    fn scan_finds_the_largest_speed_and_acceleration() {
        let s = scan_with(|f, i| {
            f.vel[i] = Vec2::new(3.0, 4.0);
            f.acc[i] = Vec2::new(0.0, -2.0);
        });
        assert_eq!((s.max_speed2, s.max_acc2), (25.0, 4.0));
        assert!(!s.escaped && !s.bad);
    }

    #[test]
    fn scan_tells_escaped_from_bad() {
        let s = scan_with(|f, i| f.pos[i].x = 1.5);
        assert!(s.escaped && !s.bad, "finite and outside: {s:?}");
        let s = scan_with(|f, i| f.pos[i].y = f64::INFINITY);
        assert!(!s.escaped && s.bad, "an infinite position: {s:?}");
        let s = scan_with(|f, i| f.pos[i].x = f64::NAN);
        assert!(!s.escaped && s.bad, "a NaN position: {s:?}");
        let s = scan_with(|f, i| f.vel[i].y = f64::NEG_INFINITY);
        assert!(s.bad, "an infinite velocity: {s:?}");
        let s = scan_with(|f, i| f.rho[i] = f64::NAN);
        assert!(s.bad, "a NaN density: {s:?}");
        let s = scan_with(|f, i| f.rho[i] = 0.0);
        assert!(s.bad, "a zero density: {s:?}");
        let s = scan_with(|f, i| {
            f.set_temperature(vec![300.0; f.len()]);
            f.temp[i] = f64::NAN;
        });
        assert!(s.bad, "a NaN temperature: {s:?}");
    }
}
