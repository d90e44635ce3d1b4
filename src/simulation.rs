//! A running simulation: the state, the neighbour search, and one time step.

use crate::boundary::BoundaryModel;
use crate::case::InitialState;
use crate::case::WallGeometry;
use crate::case::{Case, DensityForm, Field, LoadedCase, Precision};
use crate::corrections::shifting;
use crate::coupling::rapier::RapierCoupling;
use crate::coupling::{BodyState, Coupling, NoBodies};
use crate::diagnostics::{self, Diagnostics, StepScan, check_state};
use crate::error::{CaseError, RunError};
use crate::integrator::{final_kick, kick_drift_predict};
use crate::kernel::{CubicSpline, Kernel, KernelKind, WendlandC2};
use crate::lanes;
use crate::math::Vec2;
use crate::neighbors::{CellGrid, CellIndex};
use crate::particles::{Boundary, Fluid, Lent, PermuteScratch, Rates};
use crate::profile::{PhaseTimes, lap};
use crate::scheme::{self, Neighbours, Scheme, visc, wall};
use std::time::Instant;

/// Fields interpolated at a point (see [`Simulation::interpolate`]).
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

/// The state of a run and everything needed to advance it.
pub struct Simulation {
    /// The resolved case.
    pub case: Case,
    /// The scheme.
    pub scheme: Scheme,
    /// Fluid particles (sorted by cell).
    pub fluid: Fluid,
    /// Boundary particles (sorted by cell).
    pub boundary: Boundary,
    /// Fluid particles removed at start-up (inside or too close to a wall).
    pub removed: usize,
    /// Fluid particles removed during the run because they left the domain.
    pub lost: usize,
    /// Simulated time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// The next time step (s).
    pub dt: f64,
    /// Domain corners (m): a particle outside stops the run.
    pub domain: (Vec2, Vec2),
    /// x of the leftmost wall (m).
    pub left_wall_x: f64,
    /// The fluid's force on each boundary particle (N/m), when computed: on every one with
    /// `compute_reactions` set; otherwise, with bodies present, on the bodies' particles
    /// only (zero on the fixed walls').
    pub reactions: Vec<Vec2>,
    /// Compute `reactions` every step, on every boundary particle (the walls' too), with or
    /// without bodies.
    pub compute_reactions: bool,
    /// Bodies held in place (during settling).
    bodies_frozen: bool,
    coupling: Box<dyn Coupling>,
    walls: Vec<WallGeometry>,
    /// Walls whose temperature changes in time: owner index and the field.
    wall_temperatures: Vec<(u32, Field)>,
    grid: CellGrid,
    fluid_index: CellIndex,
    boundary_index: CellIndex,
    scratch: PermuteScratch,
    /// `σ_i/ρ_i²` and `m_i/ρ_i`, rebuilt by every evaluation; between evaluations they are
    /// the reorder's scratch and hold nothing meaningful.
    sigma: Vec<[f64; 3]>,
    volume: Vec<f64>,
    /// The rate pass's neighbours as bit masks, replayed by the force pass (see
    /// [`scheme::RowMasks`]), and whether every particle's fitted; recorded only when the
    /// force pass is a pass of its own (not [`Scheme::fused`]), else empty.
    masks: Vec<scheme::RowMasks>,
    masks_valid: bool,
    /// With a lagged stress and dummy walls, the `τ` the forces of an evaluation used
    /// (the last evaluation's), kept for the energy pass and the wall reactions after the
    /// fused pass has overwritten `fluid.tau`; empty otherwise.
    tau_used: Vec<[f64; 3]>,
    reinit_buffer: Vec<f64>,
    shift_buffer: Vec<Vec2>,
    /// Wall time per phase since the start.
    pub phases: PhaseTimes,
}

/// Calls `$body` with `K` bound to the case's kernel type.
macro_rules! with_kernel {
    ($kind:expr, $k:ident, $body:expr) => {
        match $kind {
            KernelKind::CubicSpline => {
                type $k = CubicSpline;
                $body
            }
            KernelKind::WendlandC2 => {
                type $k = WendlandC2;
                $body
            }
        }
    };
}

/// Calls `$body` with the constant `$c` equal to the run-time flag `$flag`: an option that
/// changes a pair loop is compiled in or out of it, not tested in every pair.
macro_rules! with_flag {
    ($flag:expr, $c:ident, $body:expr) => {
        if $flag {
            const $c: bool = true;
            $body
        } else {
            const $c: bool = false;
            $body
        }
    };
}

/// Calls `$body` with `K` bound to the kernel type and `W` to the wall-model constant of
/// `$scheme`: the one place where the case's kernel and wall model pick the compiled loops.
macro_rules! with_kernel_and_wall {
    ($scheme:expr, $k:ident, $w:ident, $body:expr) => {
        match $scheme.wall_model {
            BoundaryModel::MonaghanKos => {
                const $w: u8 = wall::MONAGHAN_KOS;
                with_kernel!($scheme.kernel, $k, $body)
            }
            BoundaryModel::Adami => {
                const $w: u8 = wall::ADAMI;
                with_kernel!($scheme.kernel, $k, $body)
            }
        }
    };
}

/// What moves the particles in [`Simulation::move_by`].
#[derive(Debug, Clone, Copy)]
enum Shift {
    /// The flow's particle shifting over a step `dt`.
    Flow { coefficient: f64, dt: f64 },
    /// One packing iteration of the settling phase.
    Packing,
}

impl Simulation {
    /// Builds the initial state of a loaded case and evaluates the first rates.
    pub fn new(loaded: &LoadedCase) -> Result<Self, CaseError> {
        let case = loaded.case.clone();
        let scheme = Scheme::from_case(&case);
        if case.scheme.precision == Precision::Mixed
            && let Some(why) = scheme.mixed_obstacle(&case)
        {
            return Err(crate::case::invalid(
                &loaded.source,
                &loaded.origin,
                "scheme.precision",
                format!("\"mixed\" is not available with {why}: use \"double\""),
            ));
        }
        let InitialState {
            fluid,
            boundary,
            walls,
            bodies,
            removed,
            domain_min,
            domain_max,
            left_wall_x,
        } = case.build(&loaded.source, &loaded.origin, &scheme.eos)?;
        let mut fluid = fluid;
        if scheme.kgc_every.is_some() {
            fluid.enable_gradient_correction();
        }
        if scheme.xsph_epsilon > 0.0 {
            fluid.enable_xsph();
        }
        // A domain far larger than the fluid would have the sort allocate terabytes (and
        // abort): refused here, where the default domain is known. The cell index may take
        // up to 40 % of the machine's memory (a 100 m flume at dx = 2 mm: 2.3 GB).
        let cells = CellGrid::cells_needed(domain_min, domain_max, 2.0 * scheme.h);
        let bytes = cells * CellGrid::BYTES_PER_CELL;
        let have = crate::case::machine_memory() as f64;
        if cells.is_nan() || cells > CellGrid::MAX_CELLS || bytes > 0.4 * have {
            let given = if case.domain.is_some() {
                "`domain.min`/`domain.max`"
            } else {
                "the default: the box of the walls and the fluid, padded on every side by a \
                 quarter of its longest side"
            };
            let gib = |b: f64| b / (1u64 << 30) as f64;
            return Err(crate::case::invalid(
                &loaded.source,
                &loaded.origin,
                "domain",
                format!(
                    "the domain [{:.4}, {:.4}] × [{:.4}, {:.4}] m ({given}) needs {cells:.3e} \
                     neighbour cells of 2h = {:.4e} m, {:.1} GiB of cell index; this machine \
                     has {:.1} GiB (and a grid at most {:.3e} cells): give a `[domain]` that \
                     just holds the flow, or a larger dx",
                    domain_min.x,
                    domain_max.x,
                    domain_min.y,
                    domain_max.y,
                    2.0 * scheme.h,
                    gib(bytes),
                    gib(have),
                    CellGrid::MAX_CELLS
                ),
            ));
        }
        let grid = CellGrid::new(domain_min, domain_max, 2.0 * scheme.h, case.periodic.axes());
        let coupling: Box<dyn Coupling> = if bodies.is_empty() {
            Box::new(NoBodies)
        } else {
            Box::new(RapierCoupling::new(&case, &walls, &bodies, &boundary))
        };
        let wall_temperatures = case
            .walls
            .values()
            .enumerate()
            .filter_map(|(owner, w)| {
                let t = w.conditions().temperature.as_ref()?;
                t.depends_on_time().then(|| {
                    (
                        owner as u32,
                        t.compile(&["x", "y", "t"]).expect("validated"),
                    )
                })
            })
            .collect();
        let mut sim = Simulation {
            case,
            scheme,
            fluid,
            boundary,
            removed,
            time: 0.0,
            step: 0,
            dt: 0.0,
            domain: (domain_min, domain_max),
            left_wall_x,
            lost: 0,
            reactions: Vec::new(),
            compute_reactions: false,
            bodies_frozen: false,
            coupling,
            walls,
            wall_temperatures,
            grid,
            fluid_index: CellIndex::default(),
            boundary_index: CellIndex::default(),
            scratch: PermuteScratch::default(),
            sigma: Vec::new(),
            volume: Vec::new(),
            masks: Vec::new(),
            masks_valid: false,
            tau_used: Vec::new(),
            reinit_buffer: Vec::new(),
            shift_buffer: Vec::new(),
            phases: PhaseTimes::default(),
        };
        sim.sort_boundary();
        sim.evaluate();
        if sim.scheme.lagged_stress {
            // The first step's forces then see the viscous stress of the initial velocity
            // field (Taylor–Green's), not zero.
            sim.evaluate();
        }
        sim.dt = sim.next_dt();
        Ok(sim)
    }

    fn sort_boundary(&mut self) {
        // Most steps of a body move none of its particles to another cell.
        if self.boundary_index.sort(&self.grid, &self.boundary.pos) {
            self.boundary.permute(self.boundary_index.perm());
        }
    }

    /// Reorders the fluid by cell and rebuilds the cell index (`rates`: see [`Rates`]);
    /// nothing to reorder when no particle changed its place.
    fn sort_fluid(&mut self, rates: Rates) {
        if !self.fluid_index.sort(&self.grid, &self.fluid.pos) {
            return;
        }
        let (perm, u32s) = self.fluid_index.perm_and_scratch();
        let lent = Lent {
            u32s,
            scalars: &mut self.volume,
            tensors: &mut self.sigma,
        };
        self.fluid.permute(perm, &mut self.scratch, lent, rates);
    }

    /// Evaluates all rates at the current positions, velocities and densities.
    fn evaluate(&mut self) {
        let mut t = Instant::now();
        let moved = self.coupling.update_boundaries(&mut self.boundary);
        lap(&mut t, &mut self.phases.rigid_coupling);
        if moved {
            self.sort_boundary();
        }
        // Every rate is recomputed below before it is read, but a lagged τ, which is read
        // first.
        self.sort_fluid(if self.scheme.lagged_stress {
            Rates::StaleButStress
        } else {
            Rates::Stale
        });
        lap(&mut t, &mut self.phases.neighbour_search);
        with_kernel_and_wall!(self.scheme, K, W, self.evaluate_with::<K, W>())
    }

    /// One evaluation of every rate, for kernel `K` and wall model `WALL`: the options
    /// that change the pair loops are matched here, once, and the loops are compiled for
    /// each combination.
    fn evaluate_with<K: Kernel, const WALL: u8>(&mut self) {
        let k = K::new(self.scheme.h);
        let nb = Neighbours {
            grid: &self.grid,
            fluid: &self.fluid_index,
            boundary: &self.boundary_index,
        };
        let s = &self.scheme;
        let mut t = Instant::now();
        if let Some(every) = s.kgc_every
            && self.step.is_multiple_of(every)
        {
            scheme::refresh_gradient_correction(k, nb, &mut self.fluid);
            lap(&mut t, &mut self.phases.corrections);
        }
        if s.density == DensityForm::Summation {
            scheme::summation_density(k, nb, &mut self.fluid);
        }
        let (strain, fused) = (s.strain(), s.fused());
        // Pressure first: the dummy particles' pressure, density and no-slip velocity are
        // extrapolated from the current fluid state before any pass reads them.
        // With σ/ρ² from the pressure and the τ of the last evaluation (zero without the
        // stress tensor), in the same loop, before the fused pass that reads it (a two-pass
        // scheme refreshes it after its strain pass).
        scheme::update_pressure_volume_and_stress(
            &s.eos,
            &mut self.fluid,
            &mut self.volume,
            &mut self.sigma,
        );
        lap(&mut t, &mut self.phases.density_strain);
        if WALL == wall::ADAMI {
            if s.mixed {
                lanes::extrapolate_wall_state_mixed(k, s, nb, &self.fluid, &mut self.boundary);
            } else {
                scheme::extrapolate_wall_state(k, s, nb, &self.fluid, &mut self.boundary);
            }
            lap(&mut t, &mut self.phases.boundaries);
        }
        let (xsph, kgc) = (s.xsph_epsilon > 0.0, !self.fluid.grad_corr.is_empty());
        let visc_form = s.visc_form();
        // The τ the forces use, for the passes after them that read it (the energy pass and
        // the reactions, on dummy walls), when the fused pass is about to overwrite it.
        let reactions = self.compute_reactions || self.coupling.needs_reactions();
        if s.lagged_stress && WALL == wall::ADAMI && (reactions || s.energy.is_some()) {
            self.tau_used.clone_from(&self.fluid.tau);
        } else {
            self.tau_used.clear();
        }
        let (f, vol, sg, b, m) = (
            &mut self.fluid,
            &self.volume,
            &self.sigma,
            &self.boundary,
            &mut self.masks,
        );
        // The rate pass for `$strain` and `$forces`, with the XSPH and kernel-gradient
        // correction flags made constants: only the combinations that can occur.
        macro_rules! rate_pass {
            ($strain:literal, $forces:expr) => {
                with_flag!(xsph, XSPH, {
                    with_flag!(kgc, KGC, {
                        scheme::rate_pass::<K, $strain, XSPH, KGC, WALL, { $forces }>(
                            k, s, nb, f, vol, sg, b, m,
                        )
                    })
                })
            };
        }
        let masks_valid = match (strain, fused, visc_form) {
            // The mixed pass is always fused (Scheme::mixed_obstacle): no masks.
            _ if s.mixed => {
                match (strain, visc_form) {
                    (true, _) => lanes::rate_pass_mixed::<K, true, { visc::STRESS }, WALL>(
                        k, s, nb, f, vol, sg, b,
                    ),
                    (false, visc::STRESS) => {
                        lanes::rate_pass_mixed::<K, false, { visc::STRESS }, WALL>(
                            k, s, nb, f, vol, sg, b,
                        )
                    }
                    _ => lanes::rate_pass_mixed::<K, false, { visc::NONE }, WALL>(
                        k, s, nb, f, vol, sg, b,
                    ),
                }
                false
            }
            (true, false, _) => rate_pass!(true, visc::APART),
            (true, true, _) => rate_pass!(true, visc::STRESS),
            (false, _, visc::MORRIS) => rate_pass!(false, visc::MORRIS),
            (false, _, visc::STRESS) => rate_pass!(false, visc::STRESS),
            (false, _, _) => rate_pass!(false, visc::NONE),
        };
        self.masks_valid = !fused && masks_valid;
        if !fused {
            scheme::update_stress(&self.fluid, &mut self.sigma);
        }
        lap(&mut t, &mut self.phases.density_strain);
        match visc_form {
            visc::MORRIS => self.forces::<K, { visc::MORRIS }, WALL>(k, fused),
            visc::STRESS => self.forces::<K, { visc::STRESS }, WALL>(k, fused),
            _ => self.forces::<K, { visc::NONE }, WALL>(k, fused),
        }
    }

    /// The force pass (unless `fused` into the rate pass), the energy pass and the
    /// reactions on the boundary particles, for viscosity form `VISC` (the reactions use
    /// the very pair terms of the force pass).
    fn forces<K: Kernel, const VISC: u8, const WALL: u8>(&mut self, k: K, fused: bool) {
        let nb = Neighbours {
            grid: &self.grid,
            fluid: &self.fluid_index,
            boundary: &self.boundary_index,
        };
        let s = &self.scheme;
        let (f, b, sg) = (&mut self.fluid, &self.boundary, &self.sigma);
        // The rate pass's hits, when they all fitted their masks.
        let masks = self.masks_valid.then_some(&self.masks[..]);
        let kgc = !f.grad_corr.is_empty();
        let mut t = Instant::now();
        if !fused {
            with_flag!(kgc, KGC, {
                scheme::force_pass::<K, VISC, KGC, WALL>(k, s, nb, f, sg, b, masks)
            });
            lap(&mut t, &mut self.phases.forces);
        }
        // The viscous stress the forces used, when it is not the fluid's own.
        let lagged_tau = (!self.tau_used.is_empty()).then_some(&self.tau_used[..]);
        if let Some(e) = &s.energy {
            with_flag!(kgc, KGC, {
                scheme::energy_pass::<K, VISC, WALL, KGC>(k, e, nb, f, sg, lagged_tau, b)
            });
            lap(&mut t, &mut self.phases.energy);
        }
        if self.compute_reactions || self.coupling.needs_reactions() {
            let (f, out) = (&self.fluid, &mut self.reactions);
            // Without `compute_reactions`, only the coupling reads them: the bodies'.
            let bodies_only = !self.compute_reactions;
            with_flag!(kgc, KGC, {
                scheme::boundary_reactions::<K, VISC, WALL, KGC>(
                    k,
                    s,
                    nb,
                    f,
                    sg,
                    lagged_tau,
                    b,
                    bodies_only,
                    out,
                )
            });
            lap(&mut t, &mut self.phases.boundaries);
            self.coupling
                .transmit_forces(&self.reactions, &self.boundary);
            lap(&mut t, &mut self.phases.rigid_coupling);
        }
    }

    /// Re-initialises the density when this step is one of `[scheme.reinit]`'s; whether it
    /// did.
    fn reinitialise_density(&mut self) -> bool {
        let Some((method, every)) = self.scheme.reinit else {
            return false;
        };
        if !self.step.is_multiple_of(every) {
            return false;
        }
        let nb = Neighbours {
            grid: &self.grid,
            fluid: &self.fluid_index,
            boundary: &self.boundary_index,
        };
        with_kernel!(self.scheme.kernel, K, {
            scheme::reinitialise_density(
                K::new(self.scheme.h),
                nb,
                &self.fluid,
                method,
                &mut self.reinit_buffer,
            )
        });
        std::mem::swap(&mut self.fluid.rho, &mut self.reinit_buffer);
        true
    }

    /// Particle shifting, when on: moves every particle by its shift (and wraps it); whether
    /// it did.
    fn shift_particles(&mut self, dt: f64) -> bool {
        let Some(a) = self.scheme.shifting else {
            return false;
        };
        self.move_by(Shift::Flow { coefficient: a, dt });
        true
    }

    /// Moves every fluid particle by its shift of kind `kind` (and wraps it).
    fn move_by(&mut self, kind: Shift) {
        let nb = Neighbours {
            grid: &self.grid,
            fluid: &self.fluid_index,
            boundary: &self.boundary_index,
        };
        let (f, b, out) = (&self.fluid, &self.boundary, &mut self.shift_buffer);
        let (s, h, vel) = (&self.scheme, self.scheme.h, &self.fluid.vel);
        with_kernel_and_wall!(s, K, W, {
            let k = K::new(h);
            match kind {
                Shift::Flow { coefficient, dt } => {
                    scheme::shifting_pass::<K, W>(k, s, nb, f, b, out, |i, g, d| {
                        shifting::shift(coefficient, h, vel[i].norm(), dt, g, d)
                    })
                }
                Shift::Packing => scheme::shifting_pass::<K, W>(k, s, nb, f, b, out, |_, g, d| {
                    shifting::packing_shift(h, g, d)
                }),
            }
        });
        let grid = &self.grid;
        for (p, d) in self.fluid.pos.iter_mut().zip(&self.shift_buffer) {
            *p += d;
            grid.wrap(p);
        }
        // Keep the cell index true to the positions for whoever searches before the next
        // evaluation (probes).
        self.sort_fluid(Rates::Reorder);
    }

    /// The time step the current rates allow.
    fn next_dt(&self) -> f64 {
        let scan = StepScan::of(&self.fluid, self.domain.0, self.domain.1);
        self.scheme
            .time_step(scan.max_speed2.sqrt(), scan.max_acc2.sqrt())
    }

    /// Sets the temperature of walls whose temperature depends on time to its value now.
    fn update_wall_temperatures(&mut self) {
        let b = &mut self.boundary;
        for (owner, field) in &self.wall_temperatures {
            for k in 0..b.len() {
                if b.owner[k] == *owner {
                    b.temp[k] = field.eval(b.surface[k].x, b.surface[k].y, self.time);
                }
            }
        }
    }

    /// Advances by one step of at most `max_dt` (to land on output times exactly).
    pub fn advance(&mut self, max_dt: f64) -> Result<(), RunError> {
        let dt = self.dt.min(max_dt);
        let kick_density = self.scheme.density == DensityForm::Continuity;
        let mut t = Instant::now();
        kick_drift_predict(&mut self.fluid, dt, kick_density);
        if self.grid.is_periodic() {
            let grid = &self.grid;
            self.fluid.pos.iter_mut().for_each(|p| grid.wrap(p));
        }
        lap(&mut t, &mut self.phases.integration);
        if !self.bodies_frozen {
            self.coupling.step(dt);
            lap(&mut t, &mut self.phases.rigid_coupling);
        }
        self.time += dt;
        self.step += 1;
        self.update_wall_temperatures();
        lap(&mut t, &mut self.phases.boundaries);
        self.evaluate();
        let mut t = Instant::now();
        let (min, max) = self.domain;
        // The checks and the next time step come from the final kick's scan, or from a scan
        // of their own when a correction changed the state after it; the passes that
        // remove escaped particles and report a bad one run only when it finds one.
        let kicked = final_kick(&mut self.fluid, dt, kick_density, min, max);
        lap(&mut t, &mut self.phases.integration);
        let reinitialised = self.reinitialise_density();
        let shifted = self.shift_particles(dt);
        lap(&mut t, &mut self.phases.corrections);
        let mut scan = if reinitialised || shifted {
            StepScan::of(&self.fluid, min, max)
        } else {
            kicked
        };
        if scan.escaped {
            self.remove_escaped()?;
            scan = StepScan::of(&self.fluid, self.domain.0, self.domain.1);
        }
        if scan.bad {
            check_state(
                &self.fluid,
                self.domain.0,
                self.domain.1,
                self.time,
                self.step,
            )?;
        }
        let (vmax, amax) = (scan.max_speed2.sqrt(), scan.max_acc2.sqrt());
        self.dt = self.scheme.time_step(vmax, amax);
        lap(&mut t, &mut self.phases.integration);
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(RunError::Diverged {
                time: self.time,
                step: self.step,
                particle: 0,
                reason: format!("made the time step {}", self.dt),
                x: f64::NAN,
                y: f64::NAN,
            });
        }
        Ok(())
    }

    /// The damped settling phase of `[settling]` (nothing without it): advances with the
    /// velocities damped, then removes the settling-only walls and restarts the clock and
    /// the step count at zero with the fluid at rest.
    pub fn settle(&mut self) -> Result<(), RunError> {
        self.settle_unless(|| false)
    }

    /// [`Simulation::settle`], stopping with [`RunError::Interrupted`] as soon as
    /// `interrupted()` is true (Ctrl-C during a long settling phase).
    pub fn settle_unless(&mut self, interrupted: impl Fn() -> bool) -> Result<(), RunError> {
        let Some(spec) = self.case.settling.clone() else {
            return Ok(());
        };
        let tau = spec.damping_time.unwrap_or(spec.duration / 20.0);
        self.bodies_frozen = true;
        while self.time < spec.duration {
            if interrupted() {
                // Settling time counts below zero: the run had not started.
                return Err(RunError::Interrupted {
                    time: self.time - spec.duration,
                    step: self.step,
                });
            }
            let dt = self.dt.min(spec.duration - self.time);
            self.advance(dt)?;
            if spec.packing {
                let mut t = Instant::now();
                self.move_by(Shift::Packing);
                lap(&mut t, &mut self.phases.corrections);
            }
            let damp = (-dt / tau).exp();
            for v in &mut self.fluid.vel {
                *v *= damp;
            }
        }
        let owners = self.boundary.owners.clone();
        self.boundary
            .retain_owners(|o| !owners[o as usize].settling_only);
        self.sort_boundary();
        for v in &mut self.fluid.vel {
            *v = Vec2::zeros();
        }
        // A lagged viscous stress belongs to the damped settling flow, not to the fluid at
        // rest that starts the run.
        self.fluid.tau.iter_mut().for_each(|t| *t = [0.0; 3]);
        self.time = 0.0;
        self.step = 0;
        self.bodies_frozen = false;
        self.coupling.set_time(0.0);
        self.evaluate();
        self.dt = self.next_dt();
        Ok(())
    }

    /// Advances until `t_end` (landing on it exactly), calling `each_step` after every step.
    pub fn advance_to(
        &mut self,
        t_end: f64,
        mut each_step: impl FnMut(&Simulation),
    ) -> Result<(), RunError> {
        while self.time < t_end {
            self.advance(t_end - self.time)?;
            each_step(self);
        }
        Ok(())
    }

    /// Removes fluid particles that left the domain (a splash over the rim of an open tank)
    /// and counts them in `lost`; losing more than 1 % of the initial fluid is a blow-up.
    fn remove_escaped(&mut self) -> Result<(), RunError> {
        let (min, max) = self.domain;
        // Non-finite positions are left for `check_state`, which reports them as divergence.
        let escaped = |p: &Vec2| diagnostics::escaped(*p, min, max);
        let Some(first) = self.fluid.pos.iter().position(escaped) else {
            return Ok(());
        };
        let keep: Vec<u32> = (0..self.fluid.len() as u32)
            .filter(|&i| !escaped(&self.fluid.pos[i as usize]))
            .collect();
        let initial = self.fluid.len() + self.lost;
        self.lost += self.fluid.len() - keep.len();
        let (id, p, v) = (
            self.fluid.id[first],
            self.fluid.pos[first],
            self.fluid.vel[first],
        );
        if self.lost as f64 > 0.01 * initial as f64 {
            return Err(RunError::Diverged {
                time: self.time,
                step: self.step,
                particle: id,
                reason: format!(
                    "left the domain [{:.3}, {:.3}] × [{:.3}, {:.3}] with speed {:.3} m/s; {} particles ({:.1} % of the fluid) have left it",
                    min.x,
                    max.x,
                    min.y,
                    max.y,
                    v.norm(),
                    self.lost,
                    100.0 * self.lost as f64 / initial as f64
                ),
                x: p.x,
                y: p.y,
            });
        }
        let lent = Lent {
            u32s: self.fluid_index.scratch(),
            scalars: &mut self.volume,
            tensors: &mut self.sigma,
        };
        self.fluid
            .permute(&keep, &mut self.scratch, lent, Rates::Reorder);
        // The cell index must not name removed particles.
        self.sort_fluid(Rates::Reorder);
        Ok(())
    }

    /// The fluid's fields at `points` by SPH interpolation (Eq. 11), made first-order
    /// consistent by a moving-least-squares fit `f(x_j) ≈ a + b·(x_j - x)` with the kernel
    /// weights `V_j W` (`a` is the value), so a point near a wall, whose support holds fluid
    /// on one side only, is not biased towards the interior as a Shepard average would be.
    /// Where the fit is singular (one or two neighbours) the Shepard average is used.
    /// `None` where no fluid particle is within the kernel support.
    pub fn interpolate(&self, points: &[Vec2]) -> Vec<Option<Sample>> {
        with_kernel!(
            self.scheme.kernel,
            K,
            self.interpolate_with(K::new(self.scheme.h), points)
        )
    }

    fn interpolate_with<K: Kernel>(&self, k: K, points: &[Vec2]) -> Vec<Option<Sample>> {
        use rayon::prelude::*;
        let s2 = k.support() * k.support();
        let f = &self.fluid;
        let (grid, index) = (&self.grid, &self.fluid_index);
        let energy = !f.temp.is_empty();
        points
            .par_iter()
            .map(|&p| {
                use nalgebra::{Matrix3, Vector3};
                // Moment matrix and the weighted sums of each field times [1, dx, dy].
                let mut m = Matrix3::<f64>::zeros();
                let mut sums = [Vector3::<f64>::zeros(); 5];
                for (range, shift) in grid.neighbour_ranges(index, p) {
                    let xp = p + shift;
                    for j in range {
                        let d = f.pos[j] - xp;
                        let r2 = d.norm_squared();
                        if r2 < s2 {
                            let w = f.mass[j] / f.rho[j] * k.w(r2.sqrt());
                            let basis = Vector3::new(1.0, d.x, d.y);
                            m += w * basis * basis.transpose();
                            let t = if energy { f.temp[j] } else { 0.0 };
                            let values = [f.vel[j].x, f.vel[j].y, f.pressure[j], f.rho[j], t];
                            for (s, v) in sums.iter_mut().zip(values) {
                                *s += (w * v) * basis;
                            }
                        }
                    }
                }
                if m[(0, 0)] <= 0.0 {
                    return None;
                }
                // The value is the first component of M⁻¹ sums: the first row of M⁻¹
                // (from M⁻¹ᵀ e₀, M symmetric) dotted with each field's sums.
                let row = m
                    .try_inverse()
                    .filter(|inv| {
                        inv.iter().all(|x| x.is_finite())
                            && m.determinant().abs() > 1e-12 * m[(0, 0)].powi(3) * k.h().powi(4)
                    })
                    .map(|inv| inv.row(0).transpose())
                    .unwrap_or_else(|| Vector3::new(1.0 / m[(0, 0)], 0.0, 0.0));
                let v = sums.map(|s| row.dot(&s));
                Some(Sample {
                    velocity: Vec2::new(v[0], v[1]),
                    pressure: v[2],
                    density: v[3],
                    temperature: v[4],
                })
            })
            .collect()
    }

    /// Pressure from the current (full-step) density, for output.
    pub fn refresh_pressure(&mut self) {
        scheme::update_pressure(&self.scheme.eos, &mut self.fluid);
    }

    /// Evaluates every rate again at the current state (positions, velocities, densities,
    /// and the lagged `τ` where the scheme lags it), replacing the last step's rates; the
    /// time does not advance. For comparing schemes on one state. Like a step's evaluation,
    /// it re-sorts the fluid by cell (particle indices may change; `Fluid::id` does not),
    /// replaces the lagged `τ` with the new one, and recomputes the forces on the bodies.
    pub fn refresh_rates(&mut self) {
        self.evaluate();
    }

    /// The bodies' states (empty without bodies).
    pub fn bodies(&self) -> Vec<BodyState> {
        self.coupling.bodies()
    }

    /// The walls' geometry.
    pub fn walls(&self) -> &[WallGeometry] {
        &self.walls
    }

    /// Fluid particles inside a body or a solid wall, and the first of them.
    pub fn fluid_inside_solids(&self) -> (usize, Option<Vec2>) {
        use crate::math::to_parry;
        use parry2d_f64::math::Pose;
        let shapes: Vec<(parry2d_f64::shape::SharedShape, Pose)> = self
            .bodies()
            .iter()
            .map(|b| {
                let shape = self.case.bodies[&b.name]
                    .shape
                    .parry()
                    .expect("validated shape");
                (shape, Pose::new(to_parry(b.position), b.angle))
            })
            .chain(
                self.walls
                    .iter()
                    .filter(|w| w.solid)
                    .map(|w| (w.shape.clone(), w.pose)),
            )
            .collect();
        let inside: Vec<Vec2> = self
            .fluid
            .pos
            .iter()
            .copied()
            .filter(|&p| {
                shapes
                    .iter()
                    .any(|(s, pose)| s.contains_point(pose, to_parry(p)))
            })
            .collect();
        (inside.len(), inside.first().copied())
    }

    /// The diagnostics of the current state.
    pub fn diagnostics(&self) -> Diagnostics {
        let mut d = Diagnostics::measure(
            &self.fluid,
            self.scheme.gravity,
            self.scheme.dx,
            self.left_wall_x,
        );
        d.time = self.time;
        d.step = self.step;
        d.dt = self.dt;
        d
    }
}
