//! The monitor's limits, resolved once from the case (`[health]`, `time.stop_on_warning`)
//! and its speeds.

use crate::case::Case;

/// Default pair distance (dx): below half the spacing two particles share one particle's
/// area, which no pressure field of a resolved flow produces.
pub const PAIR_DISTANCE: f64 = 0.5;
/// Default share of the fluid in close pairs: the pairing instability pairs up the
/// particles of a whole region, while an impact or a corner brings a few together for a
/// moment without harm to the flow.
pub const PAIR_SHARE: f64 = 0.01;
/// Default time-step floor (fraction of the first step): the acoustic limit
/// `cfl h / (c + |v|)` halves only when the flow reaches the sound speed.
pub const TIME_STEP_FRACTION: f64 = 0.2;
/// Default penetration limit (dx): a particle at rest stands dx/2 off a face; a centre
/// dx/2 beyond it has its whole dx square inside the solid.
pub const WALL_PENETRATION: f64 = 0.5;
/// The floor of the density band: the spread kernel sums carry on a disordered lattice
/// at any Mach number.
pub const DENSITY_SPREAD_FLOOR: f64 = 0.03;
/// The multiple of Ma² in the density band: a stagnation or impact pressure of up to
/// `2 ρ U²` gives `δρ/ρ0 ≈ 2 Ma²` (the linearised equation of state, `δp = c² δρ`).
pub const DENSITY_SPREAD_MACH2: f64 = 2.0;

/// The default density band, `max(3 %, Ma + 2 Ma²)`: a flow started impulsively (a lid
/// set moving, a gate removed at t = 0) launches acoustic waves of `δρ/ρ0 = δu/c ≈ Ma`
/// (linear acoustics, `δp = ρ0 c δu`), which the weakly compressible model carries until
/// viscosity damps them; where one passes a stagnation point the two add.
pub fn density_band(mach: f64) -> f64 {
    DENSITY_SPREAD_FLOOR.max(mach + DENSITY_SPREAD_MACH2 * mach * mach)
}

/// The limits of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HealthPlan {
    /// Reference density ρ0 (kg/m³).
    pub rho0: f64,
    /// Particle spacing (m).
    pub dx: f64,
    /// The flow's reference speed U (m/s): [`reference_speed`].
    pub reference_speed: f64,
    /// Mach number of the reference speed.
    pub mach: f64,
    /// Largest `|ρ/ρ0 − 1|`.
    pub density_spread: f64,
    /// The distance of a close pair (dx).
    pub pair_distance: f64,
    /// Largest share of the fluid in close pairs.
    pub pair_share: f64,
    /// Smallest time step (fraction of the first).
    pub time_step_fraction: f64,
    /// Deepest penetration beyond a face (dx).
    pub wall_penetration: f64,
    /// Particles that may escape over an open side before a warning (infinite: splash is
    /// not a failure).
    pub escaped_particles: f64,
    /// Stop at the first warning.
    pub stop_on_warning: bool,
}

impl HealthPlan {
    /// The limits for `case` with sound speed `c0` and the largest initial fluid speed
    /// `fluid_speed` (m/s).
    pub fn for_case(case: &Case, c0: f64, fluid_speed: f64) -> Self {
        let speed = reference_speed(case, fluid_speed);
        let mach = speed / c0;
        let h = &case.health;
        HealthPlan {
            rho0: case.fluid.density,
            dx: case.discretization.dx,
            reference_speed: speed,
            mach,
            density_spread: h.density_spread.unwrap_or_else(|| density_band(mach)),
            pair_distance: h.pair_distance.unwrap_or(PAIR_DISTANCE),
            pair_share: h.pair_share.unwrap_or(PAIR_SHARE),
            time_step_fraction: h.time_step_fraction.unwrap_or(TIME_STEP_FRACTION),
            wall_penetration: h.wall_penetration.unwrap_or(WALL_PENETRATION),
            escaped_particles: h.escaped_particles.map_or(f64::INFINITY, |n| n as f64),
            stop_on_warning: case.time.stop_on_warning,
        }
    }
}

/// The flow's speed scale, the one of the health monitor's Mach number, Sun's shifting and
/// the pictures' colour range: the largest of the free-fall speed from the fluid's height
/// `sqrt(2 g H)` (what `sound_speed_factor` scales), the walls' surface speeds (a lid),
/// the bodies' initial speeds and the fluid's own initial speed. Zero where nothing is
/// expected to flow (pure conduction without gravity): its users then take the bands and
/// ranges of a fluid at rest, not a speed made up for it.
pub fn reference_speed(case: &Case, fluid_speed: f64) -> f64 {
    let norm = |v: [f64; 2]| libm::hypot(v[0], v[1]);
    let walls = case.walls.values().map(|w| {
        let c = w.conditions();
        norm(c.velocity) + c.tangential_speed.abs()
    });
    let bodies = case.bodies.values().map(|b| norm(b.velocity));
    walls
        .chain(bodies)
        .fold((2.0 * case.g() * case.fluid_height()).sqrt(), f64::max)
        .max(fluid_speed)
}
