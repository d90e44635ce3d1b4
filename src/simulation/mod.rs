//! A running simulation: the state, the neighbour search, and one time step.

use crate::boundary::BoundaryModel;
use crate::case::InitialState;
use crate::case::WallGeometry;
use crate::case::{Case, DensityForm, Field, LoadedCase, ShiftingModel, ShiftingSpec};
use crate::corrections::damping::{DampingZone, damp};
use crate::coupling::rapier::RapierCoupling;
use crate::coupling::{Coupling, NoBodies};
use crate::diagnostics::{self, StepScan, check_state};
use crate::error::{CaseError, RunError};
use crate::health::faces::WallFaceSet;
use crate::health::solids::BodySolids;
use crate::health::{Health, HealthPlan};
use crate::integrator::{advance_density, final_kick, kick_drift_predict};
use crate::math::Vec2;
use crate::neighbors::iter::Neighbours;
use crate::neighbors::{CellGrid, CellIndex};
use crate::particles::{Boundary, Fluid, Lent, OwnerKind, PermuteScratch, Rates};
use crate::profile::{PhaseTimes, lap};
use crate::scheme::Scheme;
use crate::scheme::dispatch::{self, Evaluation, PassBuffers, Shift};
use std::time::Instant;

pub use crate::passes::interpolation::Sample;
pub use queries::{ESTIMATED_RATE, WallLoad};
mod checkpoint;
mod health;
pub mod loads;
mod queries;
mod settling;

/// The state of a run and everything needed to advance it.
pub struct Simulation {
    /// The resolved case.
    pub case: Case,
    /// The plan of the scheme, fixed for the run (read it with [`Simulation::scheme`]).
    scheme: Scheme,
    /// Fluid particles (sorted by cell).
    pub fluid: Fluid,
    /// Boundary particles (sorted by cell).
    pub boundary: Boundary,
    /// Fluid particles removed at start-up (inside or too close to a wall).
    pub removed: usize,
    /// Fluid particles removed during the run because they left the domain: escaped, over
    /// an open wall's rim or through an open side (a particle that crosses a wall or body
    /// face on its way is a leak, which the health monitor's penetration reports).
    pub lost: usize,
    /// Their mass (kg/m): the fluid's mass in the domain plus this is the initial mass.
    pub escaped_mass: f64,
    /// Simulated time (s).
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// The next time step (s).
    pub dt: f64,
    /// Domain corners (m): a particle outside stops the run.
    pub domain: (Vec2, Vec2),
    /// The fluid's force on each boundary particle (N/m), when computed: on every one with
    /// `compute_reactions` set; otherwise, with bodies present, on the bodies' particles
    /// only (zero on the fixed walls').
    pub reactions: Vec<Vec2>,
    /// Compute `reactions` every step, on every boundary particle (the walls' too), with or
    /// without bodies.
    pub compute_reactions: bool,
    /// Compute the walls' reactions at the next evaluation: it ends on an output time.
    /// (With `output.average_wall_loads`, the default, they are computed every step.)
    walls_due: bool,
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
    /// The boundary's velocities at the end of the step, kept while the staggered
    /// integrator's density pass reads them at the half step (empty otherwise).
    wall_vel_end: Vec<Vec2>,
    /// Whether each boundary owner moves by a prescribed law (a wall with a `motion`, a
    /// kinematic body), not by the fluid's forces or not at all; empty when none does.
    prescribed: Vec<bool>,
    buffers: PassBuffers,
    /// Wall time per phase since the start.
    pub phases: PhaseTimes,
    /// What the health monitor has seen since t = 0.
    pub health: Health,
    health_plan: HealthPlan,
    /// The walls' faces and the bodies' solids the penetration is measured against.
    faces: WallFaceSet,
    /// The moving walls' frames, filled by the coupling each step.
    frames: Vec<crate::coupling::WallFrame>,
    /// The tank the fluid is in, when every wall moves together: its owner and the point
    /// (in its frame) whose acceleration the density diffusion's hydrostatic part takes.
    tank: Option<(u32, Vec2)>,
    solids: BodySolids,
    /// The bodies' poses, filled by the coupling each step.
    poses: Vec<(Vec2, f64)>,
    /// The absorbing zones.
    damping: Vec<DampingZone>,
    /// The bodies' and walls' loads over the output interval.
    loads: loads::LoadTracker,
}

/// The tank the fluid is in: when every wall present in the run moves, all with one
/// motion, that motion's frame is the fluid's at rest (its first wall's owner and
/// reference point). Otherwise (fixed walls, a moving paddle or lid among them) the
/// fluid's frame is the world's.
fn tank_of(walls: &[WallGeometry], moving: &[crate::case::MovingWall]) -> Option<(u32, Vec2)> {
    let first = moving.first()?;
    let key = format!("{:?}", first.motion);
    let together = moving.iter().all(|m| format!("{:?}", m.motion) == key);
    let all = walls
        .iter()
        .filter(|w| !w.settling_only)
        .all(|w| moving.iter().any(|m| m.name == w.name));
    (together && all).then_some((first.owner, first.reference))
}

impl Simulation {
    /// Builds the initial state of a loaded case and evaluates the first rates.
    pub fn new(loaded: &LoadedCase) -> Result<Self, CaseError> {
        let case = loaded.case.clone();
        let mut scheme = Scheme::for_run(loaded)?;
        let InitialState {
            fluid,
            boundary,
            walls,
            bodies,
            removed,
            domain_min,
            domain_max,
        } = case.build(&loaded.source, &loaded.origin, &scheme.eos)?;
        let mut fluid = fluid;
        if scheme.kgc_every.is_some() {
            fluid.enable_gradient_correction();
        }
        if scheme.xsph_epsilon > 0.0 {
            fluid.enable_xsph();
        }
        if scheme.transport.is_some() {
            fluid.enable_transport_velocity();
        }
        let grid = CellGrid::new(domain_min, domain_max, 2.0 * scheme.h, case.periodic.axes());
        let fluid_speed = fluid.vel.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let health_plan = HealthPlan::for_case(&case, scheme.c0, fluid_speed);
        // Sun's shift takes the flow's reference speed, which needs the initial state
        // (a vortex's own velocity field): resolved here, once, into the plan.
        if let Some(ShiftingSpec {
            model: ShiftingModel::Sun,
            ..
        }) = case.scheme.shifting
        {
            scheme.shifting_speed = Some(health_plan.reference_speed);
        }
        // How far behind a face the wall's particles reach: its outer dummy layer, or the
        // repulsive particles' 2h.
        let dx = case.discretization.dx;
        let thickness = match case.boundary.model {
            BoundaryModel::Adami => (f64::from(case.dummy_layers()) - 0.5) * dx,
            BoundaryModel::MonaghanKos => 2.0 * scheme.h,
        };
        let moving = case.moving_walls(&walls);
        let tank = tank_of(&walls, &moving);
        let faces = WallFaceSet::of(&walls, &moving, dx, thickness);
        let solids = BodySolids::of(&bodies);
        let poses = vec![(Vec2::zeros(), 0.0); bodies.len()];
        let coupling: Box<dyn Coupling> = if bodies.is_empty() && moving.is_empty() {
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
        let damping = case.damping.values().map(DampingZone::new).collect();
        let local_refs = walls
            .iter()
            .enumerate()
            .map(|(k, w)| {
                moving
                    .iter()
                    .find(|m| m.owner == k as u32)
                    .map_or_else(|| w.centre(), |m| m.reference)
            })
            .collect();
        let average = case.output.average_wall_loads;
        let loads = loads::LoadTracker::new(bodies.len(), local_refs, average);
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
            lost: 0,
            escaped_mass: 0.0,
            reactions: Vec::new(),
            compute_reactions: false,
            walls_due: true,
            bodies_frozen: false,
            coupling,
            walls,
            wall_temperatures,
            grid,
            fluid_index: CellIndex::default(),
            boundary_index: CellIndex::default(),
            scratch: PermuteScratch::default(),
            wall_vel_end: Vec::new(),
            prescribed: Vec::new(),
            buffers: PassBuffers::default(),
            phases: PhaseTimes::default(),
            health: Health::default(),
            health_plan,
            faces,
            frames: Vec::new(),
            tank,
            solids,
            poses,
            damping,
            loads,
        };
        sim.prescribed = (sim.boundary.owners.iter())
            .map(|o| match o.kind {
                OwnerKind::Wall => sim
                    .case
                    .walls
                    .get(&o.name)
                    .is_some_and(|w| w.motion().is_some()),
                OwnerKind::Body => sim
                    .case
                    .bodies
                    .get(&o.name)
                    .is_some_and(|b| b.prescribed_motion().is_some()),
            })
            .collect();
        if !sim.prescribed.contains(&true) {
            sim.prescribed.clear();
        }
        sim.sort_boundary();
        sim.evaluate();
        if sim.scheme.lagged_stress {
            // The first step's forces then see the viscous stress of the initial velocity
            // field (Taylor–Green's), not zero.
            sim.evaluate();
        }
        sim.dt = sim.next_dt();
        sim.health = Health::starting(sim.dt);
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
            scalars: &mut self.buffers.volume,
            tensors: &mut self.buffers.sigma,
        };
        self.fluid.permute(perm, &mut self.scratch, lent, rates);
    }

    /// Evaluates all rates at the current positions, velocities and densities.
    fn evaluate(&mut self) {
        self.prepare_evaluation();
        self.evaluate_prepared();
    }

    /// What every evaluation starts with: the bodies' particles where the bodies are, both
    /// kinds of particle sorted by cell, the density diffusion in a moving tank's frame.
    fn prepare_evaluation(&mut self) {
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
        if let Some((owner, reference)) = self.tank {
            self.coupling.wall_frames(&mut self.frames);
            if let Some(f) = self.frames.iter().find(|f| f.owner == owner) {
                let a = f.acceleration_at(f.to_world(reference));
                let g = self.scheme.gravity;
                self.scheme.diffusion.in_frame(g, a);
            }
        }
    }

    /// The staggered integrator's density update (see [`crate::integrator`]):
    /// `ρ_{n+1} = ρ_n + dt Dρ(x_{n+1}, v½, ρ_n)`, on a prepared evaluation.
    fn advance_density(&mut self, dt: f64) {
        // The continuity sum reads `vel`: v½ there for the pass (it holds the prediction),
        // the velocity of the step's middle. A wall or body whose motion is prescribed
        // takes its own there too, `v − dt/2 a` from its law's velocity and acceleration
        // at the step's end: with the end's velocity a wall that accelerates compresses the
        // fluid ahead of it by `a dt/2` too much every step (a piston's seal leaks, a
        // tank's water tilts too far). A body the fluid moves keeps its velocity at the
        // end: its acceleration holds the contacts' impulses, and rapier moves it with that
        // velocity.
        std::mem::swap(&mut self.fluid.vel, &mut self.fluid.vel_half);
        // Only where something moves by a law: the copy and its restoring are 2 × the
        // boundary's velocities every step.
        let by_law = !self.prescribed.is_empty();
        if by_law {
            self.wall_vel_end.clone_from(&self.boundary.vel);
            let half = 0.5 * dt;
            let Boundary {
                vel, acc, owner, ..
            } = &mut self.boundary;
            for ((v, a), o) in vel.iter_mut().zip(acc.iter()).zip(owner.iter()) {
                if self.prescribed[*o as usize] {
                    *v -= half * a;
                }
            }
        }
        let ev = Evaluation {
            nb: Neighbours {
                grid: &self.grid,
                fluid: &self.fluid_index,
                boundary: &self.boundary_index,
            },
            fluid: &mut self.fluid,
            boundary: &mut self.boundary,
            buffers: &mut self.buffers,
            reactions: None,
            step: self.step,
            phases: &mut self.phases,
        };
        dispatch::density_rate(&self.scheme, ev);
        std::mem::swap(&mut self.fluid.vel, &mut self.fluid.vel_half);
        if by_law {
            std::mem::swap(&mut self.boundary.vel, &mut self.wall_vel_end);
        }
        let mut t = Instant::now();
        advance_density(&mut self.fluid, dt);
        lap(&mut t, &mut self.phases.integration);
    }

    /// [`Simulation::evaluate`] after [`Simulation::prepare_evaluation`].
    fn evaluate_prepared(&mut self) {
        // Averaged, the walls' loads are needed every step of an output interval; sampled,
        // at its last.
        let every = self.compute_reactions || self.walls_due || self.loads.averages_walls();
        let wanted = every || self.coupling.needs_reactions();
        if !wanted {
            // None are current: an output's walls' loads are not to be read later.
            self.reactions.clear();
        }
        // Between output times only the coupling reads them: the bodies'.
        let bodies_only = !every;
        let ev = Evaluation {
            nb: Neighbours {
                grid: &self.grid,
                fluid: &self.fluid_index,
                boundary: &self.boundary_index,
            },
            fluid: &mut self.fluid,
            boundary: &mut self.boundary,
            buffers: &mut self.buffers,
            reactions: wanted.then_some((&mut self.reactions, bodies_only)),
            step: self.step,
            phases: &mut self.phases,
        };
        dispatch::evaluate(&self.scheme, ev);
        if wanted {
            let mut t = Instant::now();
            self.coupling
                .transmit_forces(&self.reactions, &self.boundary);
            lap(&mut t, &mut self.phases.rigid_coupling);
        }
    }

    /// Re-initialises the density when this step is one of `[scheme.reinit]`'s; whether it
    /// did.
    fn reinitialise_density(&mut self) -> bool {
        let Some((_, every)) = self.scheme.reinit else {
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
        dispatch::reinitialise_density(&self.scheme, nb, &self.fluid, &mut self.buffers.reinit);
        std::mem::swap(&mut self.fluid.rho, &mut self.buffers.reinit);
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

    /// Every fluid particle's shift of kind `kind` at the current state, into
    /// `buffers.shift` (the particles do not move).
    pub(super) fn shifts(&mut self, kind: Shift) -> &[Vec2] {
        let nb = Neighbours {
            grid: &self.grid,
            fluid: &self.fluid_index,
            boundary: &self.boundary_index,
        };
        let (f, b, buffers) = (&self.fluid, &self.boundary, &mut self.buffers);
        dispatch::shift(&self.scheme, nb, f, b, kind, buffers);
        &self.buffers.shift
    }

    /// Moves every fluid particle by its shift of kind `kind` (and wraps it).
    fn move_by(&mut self, kind: Shift) {
        self.shifts(kind);
        let grid = &self.grid;
        for (p, d) in self.fluid.pos.iter_mut().zip(&self.buffers.shift) {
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
            .time_step(scan.max_speed2.sqrt(), scan.max_acc2.sqrt(), scan.max_rho)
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
        // A step that lands on the time asked for (an output's) ends with the walls' loads.
        self.walls_due = self.dt >= max_dt;
        // The staggered integrator advances the density before the evaluation instead.
        let staggered = self.scheme.staggered;
        let kick_density = self.scheme.density == DensityForm::Continuity && !staggered;
        let mut t = Instant::now();
        kick_drift_predict(&mut self.fluid, dt, kick_density);
        if self.grid.is_periodic() {
            let grid = &self.grid;
            self.fluid.pos.iter_mut().for_each(|p| grid.wrap(p));
        }
        lap(&mut t, &mut self.phases.integration);
        if !self.bodies_frozen {
            // The loads of the last evaluation are the ones the coupling applies over the
            // step: the output interval's windows take them now.
            self.coupling.fluid_loads(self.loads.body_slots());
            self.coupling.wall_frames(&mut self.frames);
            self.loads
                .add_step(&self.boundary, &self.reactions, &self.frames, dt);
            self.coupling.step(dt);
            lap(&mut t, &mut self.phases.rigid_coupling);
        }
        self.time += dt;
        self.step += 1;
        self.update_wall_temperatures();
        lap(&mut t, &mut self.phases.boundaries);
        self.prepare_evaluation();
        if staggered {
            self.advance_density(dt);
        }
        self.evaluate_prepared();
        let mut t = Instant::now();
        let (min, max) = self.domain;
        // The checks and the next time step come from the final kick's scan, or from a scan
        // of their own when a correction changed the state after it; the passes that
        // remove escaped particles and report a bad one run only when it finds one.
        let kicked = final_kick(&mut self.fluid, dt, kick_density, min, max);
        // After the scan: the damped speeds are lower, so its time step stays safe.
        if !self.damping.is_empty() {
            damp(&self.damping, &self.fluid.pos, &mut self.fluid.vel, dt);
        }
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
        self.dt = self.scheme.time_step(vmax, amax, scan.max_rho);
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
        // Settling is before the run: its gate and damping are not the run's health.
        if !self.bodies_frozen {
            self.watch_step();
            lap(&mut t, &mut self.phases.health);
        }
        Ok(())
    }

    /// Starts a new output interval of the bodies' and walls' load windows (after an
    /// output is written).
    pub fn reset_load_windows(&mut self) {
        self.loads.windows.reset();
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
    /// and counts them in `lost`, however many go: water over a rim or out of an open side
    /// is the flow's. One that leaves faster than the sound speed is a blow-up: a weakly
    /// compressible flow is modelled only well below it, and no splash reaches it.
    fn remove_escaped(&mut self) -> Result<(), RunError> {
        let (min, max) = self.domain;
        // Non-finite positions are left for `check_state`, which reports them as divergence.
        let escaped = |p: &Vec2| diagnostics::escaped(*p, min, max);
        if !self.fluid.pos.iter().any(escaped) {
            return Ok(());
        }
        // The fastest to leave, the first in storage order among equals: the same on any
        // thread count.
        let fastest = (0..self.fluid.len())
            .filter(|&i| escaped(&self.fluid.pos[i]))
            .fold(None, |best: Option<usize>, i| match best {
                Some(b) if self.fluid.vel[b].norm_squared() >= self.fluid.vel[i].norm_squared() => {
                    Some(b)
                }
                _ => Some(i),
            })
            .expect("one escaped");
        let (id, p, v) = (
            self.fluid.id[fastest],
            self.fluid.pos[fastest],
            self.fluid.vel[fastest],
        );
        let c0 = self.scheme.c0;
        if v.norm() >= c0 {
            return Err(RunError::Diverged {
                time: self.time,
                step: self.step,
                particle: id,
                reason: format!(
                    "left the domain [{:.3}, {:.3}] × [{:.3}, {:.3}] at {:.3} m/s, above the sound speed {c0:.3} m/s (a blow-up: no splash is that fast)",
                    min.x,
                    max.x,
                    min.y,
                    max.y,
                    v.norm(),
                ),
                x: p.x,
                y: p.y,
            });
        }
        let keep: Vec<u32> = (0..self.fluid.len() as u32)
            .filter(|&i| !escaped(&self.fluid.pos[i as usize]))
            .collect();
        self.lost += self.fluid.len() - keep.len();
        // In storage order, which depends on positions only: the same sum on any thread count.
        self.escaped_mass += (0..self.fluid.len())
            .filter(|&i| escaped(&self.fluid.pos[i]))
            .map(|i| self.fluid.mass[i])
            .sum::<f64>();
        let lent = Lent {
            u32s: self.fluid_index.scratch(),
            scalars: &mut self.buffers.volume,
            tensors: &mut self.buffers.sigma,
        };
        self.fluid
            .permute(&keep, &mut self.scratch, lent, Rates::Reorder);
        // The cell index must not name removed particles.
        self.sort_fluid(Rates::Reorder);
        Ok(())
    }
}
