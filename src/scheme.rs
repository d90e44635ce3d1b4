//! The SPH scheme: options resolved once from the case, and the neighbour passes that sum
//! the equations.
//!
//! Every pass is a gather: particle `i` reads its neighbours and writes only its own
//! entries, so each is a plain rayon `par_iter` with no locks and a result independent of
//! the thread count. The pair loops are generic over the kernel and over the few options
//! that change what a pair computes (`STRAIN`, `XSPH`, `VISC`, `KGC`, `WALL`, and `FORCES`:
//! whether the rate pass computes the forces too), so each combination is compiled once
//! and no option is tested per pair.

use crate::boundary::{Adami2012Sums, BoundaryModel, MonaghanKos1999};
use crate::case::{Case, DensityForm, Precision, ViscosityModel};
use crate::corrections::ReinitMethod;
use crate::corrections::kernel_gradient::{correction_matrix, moment_term};
use crate::corrections::mls::MlsSums;
use crate::corrections::shepard::ShepardSums;
use crate::corrections::shifting::concentration_terms;
use crate::corrections::xsph::xsph_term;
use crate::equations::artificial_viscosity::Monaghan1992Viscosity;
use crate::equations::continuity::continuity_term;
use crate::equations::density_diffusion::DensityDiffusion;
use crate::equations::energy::work_term;
use crate::equations::eos::{Eos, tait7};
use crate::equations::heat_conduction::{conduction_term, harmonic_conductivity};
use crate::equations::momentum::{stress_over_rho2, stress_term};
use crate::equations::morris_viscosity::morris_term;
use crate::equations::strain_rate::{add_velocity_gradient_term, viscous_stress};
use crate::equations::summation::summation_term;
use crate::kernel::{Kernel, KernelKind};
use crate::math::{Mat2, Vec2};
use crate::neighbors::{CellGrid, CellIndex};
use crate::particles::{Boundary, Fluid, OwnerKind, cheap_part, correction};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// `VISC` values of [`force_pass`].
pub mod visc {
    /// Pressure (and artificial viscosity) only.
    pub const NONE: u8 = 0;
    /// Full stress tensor: τ from the first pass enters σ.
    pub const STRESS: u8 = 1;
    /// Morris et al. 1997 laminar term.
    pub const MORRIS: u8 = 2;
    /// `FORCES` of [`rate_pass`](super::rate_pass) when the forces are not fused into it:
    /// the rates alone, and [`force_pass`](super::force_pass) after it.
    pub const APART: u8 = u8::MAX;
}

/// The viscous stress is lagged by one step (see [`Scheme::lagged_stress`]) only where the
/// time step is at least this many times smaller than the viscous limit: the lag then
/// shifts the viscous force by less than a tenth of the fastest viscous mode's time step
/// (the stable step of a once-delayed explicit diffusion is about half the undelayed one,
/// so this also keeps it far from that bound).
pub const LAG_SAFE_RATIO: f64 = 10.0;

/// The default `time.viscous_factor` (the case file's), the one [`LAG_SAFE_RATIO`] is
/// measured against.
const DEFAULT_VISCOUS_FACTOR: f64 = 0.125;

/// The scheme of a case, with every option resolved.
#[derive(Debug, Clone)]
pub struct Scheme {
    /// Kernel.
    pub kernel: KernelKind,
    /// Smoothing length (m).
    pub h: f64,
    /// Particle spacing (m).
    pub dx: f64,
    /// Reference density (kg/m³).
    pub rho0: f64,
    /// Reference sound speed (m/s).
    pub c0: f64,
    /// Dynamic viscosity (Pa·s).
    pub mu: f64,
    /// Equation of state.
    pub eos: Eos,
    /// Body force per unit mass (m/s²).
    pub gravity: Vec2,
    /// Continuity or summation.
    pub density: DensityForm,
    /// Physical viscosity.
    pub viscosity: ViscosityModel,
    /// Artificial viscosity (α = β = 0 when off).
    pub artificial: Monaghan1992Viscosity,
    /// XSPH ε (0 when off).
    pub xsph_epsilon: f64,
    /// Density diffusion (coefficient 0 when off).
    pub diffusion: DensityDiffusion,
    /// Density re-initialisation and its interval.
    pub reinit: Option<(ReinitMethod, u64)>,
    /// Kernel-gradient correction interval.
    pub kgc_every: Option<u64>,
    /// The wall model.
    pub wall_model: BoundaryModel,
    /// Repulsive walls.
    pub wall: MonaghanKos1999,
    /// Acoustic time-step constant.
    pub cfl: f64,
    /// Force time-step constant.
    pub force_factor: f64,
    /// Viscous time-step constant.
    pub viscous_factor: f64,
    /// The energy equation, when on.
    pub energy: Option<EnergyParams>,
    /// Particle shifting coefficient `A`, when on.
    pub shifting: Option<f64>,
    /// The full stress tensor's viscous part `τ` enters the momentum equation from the
    /// previous evaluation, so that one neighbour pass computes the rates and the forces
    /// (as DualSPHysics does with its SPS stress). Chosen once, by [`Scheme::from_case`]:
    /// on where the time step is at least [`LAG_SAFE_RATIO`] times below the viscous limit
    /// (the dam break at 20 k particles: 5 × 10⁵ times; at the paper's 1682, 1.4 × 10⁶),
    /// so the lag is an error of order `dt ν/h²` on the viscous force; otherwise (or with
    /// `scheme.exact_viscous_stress`) two passes, exact. Either wall model: dummy walls'
    /// no-slip shear uses the same lagged `τ_i`. The lagged term is first order in `dt`
    /// (the rest of the scheme second).
    pub lagged_stress: bool,
    /// The fluid pair terms run in `f32` lanes ([`crate::lanes`]): `scheme.precision` is
    /// `auto` or `mixed` and [`Scheme::mixed_obstacle`] finds nothing against it.
    pub mixed: bool,
}

/// The energy equation's constants (Eqs. 31–33).
#[derive(Debug, Clone, Copy)]
pub struct EnergyParams {
    /// Specific heat `C_v` (J/(kg·K)).
    pub cv: f64,
    /// `K_i K_j/(K_i + K_j)` for the uniform conductivity (W/(m·K)).
    pub k_pair: f64,
    /// `η² = 0.01 h²` (m²).
    pub eta2: f64,
    /// 1 with the mechanical work, 0 for conduction alone.
    pub work: f64,
    /// Thermal diffusivity `K/(ρ0 C_v)` (m²/s), for the time step.
    pub diffusivity: f64,
}

impl Scheme {
    /// Resolves the scheme of `case`.
    pub fn from_case(case: &Case) -> Self {
        let h = case.h();
        let c0 = case.sound_speed();
        let rho0 = case.fluid.density;
        // The fluid feels gravity and the case's body force alike.
        let gravity = Vec2::new(
            case.gravity[0] + case.fluid.body_force[0],
            case.gravity[1] + case.fluid.body_force[1],
        );
        let eos = Eos::new(case.fluid.eos, rho0, c0, case.fluid.gamma);
        let s = &case.scheme;
        let artificial = s
            .artificial_viscosity
            .as_ref()
            .map(|a| Monaghan1992Viscosity {
                alpha: a.alpha,
                beta: a.beta,
            })
            .unwrap_or(Monaghan1992Viscosity {
                alpha: 0.0,
                beta: 0.0,
            });
        let diffusion = match &s.density_diffusion {
            Some(d) => DensityDiffusion::new(d.model, d.delta, h, c0, rho0, gravity),
            None => DensityDiffusion {
                coefficient: 0.0,
                hydrostatic: Vec2::zeros(),
            },
        };
        let mut scheme = Self {
            kernel: case.discretization.kernel,
            h,
            dx: case.discretization.dx,
            rho0,
            c0,
            mu: case.fluid.viscosity,
            eos,
            gravity,
            density: s.density,
            viscosity: s.viscosity,
            artificial,
            xsph_epsilon: s.xsph.as_ref().map_or(0.0, |x| x.epsilon),
            diffusion,
            reinit: s.density_reinit.as_ref().map(|r| (r.method, r.every)),
            kgc_every: s.kernel_gradient_correction.as_ref().map(|k| k.every),
            wall_model: case.boundary.model,
            wall: MonaghanKos1999 {
                beta: case.boundary.beta_factor * c0 * c0,
                h,
                spacing: 0.5 * case.discretization.dx,
            },
            lagged_stress: false,
            mixed: false,
            cfl: case.time.cfl,
            force_factor: case.time.force_factor,
            viscous_factor: case.time.viscous_factor,
            shifting: s.shifting.as_ref().map(|sh| sh.coefficient),
            energy: case.energy.as_ref().map(|e| EnergyParams {
                cv: e.heat_capacity,
                k_pair: harmonic_conductivity(e.conductivity, e.conductivity),
                eta2: 0.01 * h * h,
                work: if e.mechanical_work { 1.0 } else { 0.0 },
                diffusivity: e.conductivity / (rho0 * e.heat_capacity),
            }),
        };
        scheme.lagged_stress = !s.exact_viscous_stress && scheme.stress_lag_is_safe();
        scheme.mixed = s.precision != Precision::Double && scheme.mixed_obstacle(case).is_none();
        scheme
    }

    /// What keeps the mixed-precision pass ([`crate::lanes`]) from computing this scheme,
    /// if anything: it is the one-pass scheme with continuity density, no XSPH, no
    /// kernel-gradient correction, no Morris term, on a bounded domain (either wall model).
    pub fn mixed_obstacle(&self, case: &Case) -> Option<&'static str> {
        if self.density != DensityForm::Continuity {
            Some("summation density (the mixed pass integrates the continuity equation)")
        } else if self.xsph_epsilon > 0.0 {
            Some("XSPH")
        } else if self.kgc_every.is_some() {
            Some("the kernel-gradient correction")
        } else if self.visc_form() == visc::MORRIS {
            Some("Morris viscosity")
        } else if !self.fused() {
            Some(
                "two viscous passes (scheme.exact_viscous_stress, or a time step within 10x \
                 of the viscous limit, where the viscous stress is not lagged)",
            )
        } else if case.periodic.axes().iter().any(Option::is_some) {
            Some("a periodic domain")
        } else {
            None
        }
    }

    /// Whether the viscous stress can be lagged by one step (see [`Self::lagged_stress`]):
    /// the stress tensor with a viscosity and an acoustic step at rest at least
    /// [`LAG_SAFE_RATIO`] times below the viscous one.
    fn stress_lag_is_safe(&self) -> bool {
        let acoustic = self.cfl * self.h / self.c0;
        // Against the default viscous constant at most: a case that raises
        // `time.viscous_factor` towards the explicit bound does not move the lag with it.
        let viscous = self.viscous_limit(self.viscous_factor.min(DEFAULT_VISCOUS_FACTOR));
        self.strain() && acoustic * LAG_SAFE_RATIO <= viscous
    }

    /// The velocity gradient and `τ` are computed: the stress tensor with a viscosity.
    pub fn strain(&self) -> bool {
        self.viscosity == ViscosityModel::StressTensor && self.mu > 0.0
    }

    /// The viscous form of the momentum equation, a [`visc`] constant: Morris with a
    /// viscosity, the stress tensor (τ is zero without a viscosity), or none.
    pub fn visc_form(&self) -> u8 {
        match self.viscosity {
            ViscosityModel::Morris if self.mu > 0.0 => visc::MORRIS,
            ViscosityModel::StressTensor => visc::STRESS,
            _ => visc::NONE,
        }
    }

    /// One pass computes the rates and the forces: nothing of the forces waits for a rate
    /// of the same evaluation (no `τ`, or a lagged one).
    pub fn fused(&self) -> bool {
        !self.strain() || self.lagged_stress
    }

    /// The viscous limit of the time step with the constant `factor`, `factor · h² ρ0/μ`
    /// (∞ without viscosity).
    fn viscous_limit(&self, factor: f64) -> f64 {
        if self.mu > 0.0 {
            factor * self.h * self.h * self.rho0 / self.mu
        } else {
            f64::INFINITY
        }
    }

    /// The time step allowed by the acoustic, force and viscous limits for the given
    /// largest speed and acceleration.
    pub fn time_step(&self, max_speed: f64, max_acc: f64) -> f64 {
        let acoustic = self.cfl * self.h / (self.c0 + max_speed);
        let force = if max_acc > 0.0 {
            self.force_factor * (self.h / max_acc).sqrt()
        } else {
            f64::INFINITY
        };
        let viscous = self.viscous_limit(self.viscous_factor);
        // Conduction is a diffusion like viscosity: the same constant on the diffusivity.
        let thermal = match self.energy {
            Some(e) if e.diffusivity > 0.0 => self.viscous_factor * self.h * self.h / e.diffusivity,
            _ => f64::INFINITY,
        };
        acoustic.min(force).min(viscous).min(thermal)
    }
}

/// The neighbour search state a pass reads.
#[derive(Clone, Copy)]
pub struct Neighbours<'a> {
    /// The grid.
    pub grid: &'a CellGrid,
    /// Fluid particles by cell (the fluid arrays are in this order).
    pub fluid: &'a CellIndex,
    /// Boundary particles by cell (the boundary arrays are in this order).
    pub boundary: &'a CellIndex,
}

/// Calls `f(j, x_ij, r2, r, 1/r)` for every fluid neighbour `j ≠ i` of `x_i` within the support.
/// `r2 > 0` skips the particle itself and any neighbour at exactly the same point, whose
/// pair terms have no direction (∇W = 0 there for both kernels).
#[inline(always)]
fn for_each_fluid_neighbour(
    nb: Neighbours<'_>,
    pos: &[Vec2],
    i: usize,
    support2: f64,
    f: impl FnMut(usize, Vec2, f64, f64, f64),
) {
    for_each_within(
        nb.grid.neighbour_ranges(nb.fluid, pos[i]),
        pos,
        pos[i],
        support2,
        f,
    );
}

/// Candidates are screened in chunks of this many into a stack buffer.
const CHUNK: usize = 64;

/// Calls `f(j, x_pj, r2, r, 1/r)` for every `j` of the ranges with `0 < r2 < support2`, in index
/// order. The distance test runs first over a chunk of candidates without a branch
/// (compacting the hits into a stack buffer), and `f` then runs over the hits alone: about
/// two candidates in three of a 3 × 3 cell block are out of reach, and a per-candidate
/// branch on that is mispredicted often enough to cost more than the pair term itself.
/// The same screening as [`for_each_block`], kept apart on purpose: built on a [`Block`],
/// this costs 5 % more instructions a step (zeroing and filling the block's x and y
/// arrays, measured with cachegrind on the dam break), and it runs the hot rate pass.
#[inline(always)]
fn for_each_within(
    ranges: crate::neighbors::NeighbourRanges,
    pos: &[Vec2],
    p: Vec2,
    support2: f64,
    f: impl FnMut(usize, Vec2, f64, f64, f64),
) {
    let mut unused = [0; 3];
    let _ = for_each_within_recording(false, ranges, pos, p, support2, &mut unused, f);
}

/// The hits of a particle's neighbour ranges as bit masks, one `u32` per range (bit `q`:
/// candidate `range.start + q` is within the support), recorded by the rate pass and
/// replayed by the force pass of the same evaluation, which then does not screen the
/// candidates again (the screening was a fifth of the step, measured with perf). 12 bytes a
/// particle; only when the force pass is a pass of its own (see [`Scheme::fused`]).
pub type RowMasks = [u32; 3];

/// [`for_each_within`], recording the hits in `masks` when `record` (a constant where it
/// is called: the recording is compiled out of the loop without it); false when they do
/// not fit (more than three ranges, on a periodic grid, or more than 32 candidates in one).
#[inline(always)]
fn for_each_within_recording(
    record: bool,
    ranges: crate::neighbors::NeighbourRanges,
    pos: &[Vec2],
    p: Vec2,
    support2: f64,
    masks: &mut RowMasks,
    mut f: impl FnMut(usize, Vec2, f64, f64, f64),
) -> bool {
    let mut hits = [0u32; CHUNK];
    let mut hit_r2 = [0.0f64; CHUNK];
    let mut fits = true;
    if record {
        *masks = [0; 3];
    }
    for (k, (range, shift)) in ranges.into_iter().enumerate() {
        let xp = p + shift;
        if record && (k >= 3 || range.len() > 32) {
            fits = false;
        }
        let mut mask = 0u32;
        let mut start = range.start;
        while start < range.end {
            let end = (start + CHUNK).min(range.end);
            // Hits are compacted without a branch (`&`, not `&&`).
            let mut n = 0;
            for (j, q) in (start..end).zip(&pos[start..end]) {
                let (dx, dy) = (xp.x - q.x, xp.y - q.y);
                let r2 = dx * dx + dy * dy;
                hits[n] = j as u32;
                hit_r2[n] = r2;
                let hit = (r2 < support2) & (r2 > 0.0);
                n += usize::from(hit);
                if record {
                    mask |= u32::from(hit) << ((j - range.start) & 31);
                }
            }
            for (&j, &r2) in hits[..n].iter().zip(&hit_r2[..n]) {
                let j = j as usize;
                // One square root and one division per pair: r = r² / r.
                let inv_r = 1.0 / r2.sqrt();
                f(j, xp - pos[j], r2, r2 * inv_r, inv_r);
            }
            start = end;
        }
        if record && k < 3 {
            masks[k] = mask;
        }
    }
    fits
}

/// The neighbours of one particle within the support, a block of up to [`CHUNK`] at a time,
/// as arrays over the neighbours: index, `x_ij` and `r²`. A pass gathers the fields it
/// needs into arrays of its own and computes its pair terms over the block in plain
/// element-wise loops, which the compiler vectorises, then sums them in neighbour order
/// (so the result does not depend on the vector width).
pub struct Block {
    /// Neighbours in the block.
    pub n: usize,
    /// Their indices.
    pub j: [u32; CHUNK],
    /// `x_ij` components.
    pub x: [f64; CHUNK],
    /// `y_ij` components.
    pub y: [f64; CHUNK],
    /// `r²`.
    pub r2: [f64; CHUNK],
}

impl Default for Block {
    fn default() -> Self {
        Self {
            n: 0,
            j: [0; CHUNK],
            x: [0.0; CHUNK],
            y: [0.0; CHUNK],
            r2: [0.0; CHUNK],
        }
    }
}

/// Calls `f(block)` for the neighbours `j` of the ranges with `0 < r² < support2`, in
/// index order, in blocks of at most [`CHUNK`] (the hits are compacted without a branch).
#[inline(always)]
fn for_each_block(
    ranges: crate::neighbors::NeighbourRanges,
    pos: &[Vec2],
    p: Vec2,
    support2: f64,
    b: &mut Block,
    mut f: impl FnMut(&Block),
) {
    b.n = 0;
    for (range, shift) in ranges {
        let xp = p + shift;
        let mut start = range.start;
        while start < range.end {
            if b.n == CHUNK {
                f(b);
                b.n = 0;
            }
            // At most as many hits as candidates: never more than the room left.
            let end = (start + (CHUNK - b.n)).min(range.end);
            for (j, q) in (start..end).zip(&pos[start..end]) {
                let (dx, dy) = (xp.x - q.x, xp.y - q.y);
                let r2 = dx * dx + dy * dy;
                let n = b.n.min(CHUNK - 1);
                b.j[n] = j as u32;
                b.x[n] = dx;
                b.y[n] = dy;
                b.r2[n] = r2;
                b.n += usize::from((r2 < support2) & (r2 > 0.0));
            }
            start = end;
        }
    }
    if b.n > 0 {
        f(b);
    }
}

/// [`for_each_block`] for the hits recorded in `masks` (valid ones): the same neighbours,
/// `x_ij` and `r²` in the same order, without screening the candidates.
#[inline(always)]
fn for_each_block_masked(
    ranges: crate::neighbors::NeighbourRanges,
    masks: [u32; 3],
    pos: &[Vec2],
    p: Vec2,
    b: &mut Block,
    mut f: impl FnMut(&Block),
) {
    b.n = 0;
    for ((range, shift), mut m) in ranges.into_iter().zip(masks) {
        let xp = p + shift;
        while m != 0 {
            let j = range.start + m.trailing_zeros() as usize;
            m &= m - 1;
            let q = pos[j];
            let (dx, dy) = (xp.x - q.x, xp.y - q.y);
            let n = b.n.min(CHUNK - 1);
            (b.j[n], b.x[n], b.y[n], b.r2[n]) = (j as u32, dx, dy, dx * dx + dy * dy);
            b.n = n + 1;
            if b.n == CHUNK {
                f(b);
                b.n = 0;
            }
        }
    }
    if b.n > 0 {
        f(b);
    }
}

/// Per-thread scratch of a block pass: the block and arrays over its neighbours for the
/// gathered fields and the pair terms (each pass names the ones it uses).
pub struct PairScratch {
    block: Block,
    a: [[f64; CHUNK]; 9],
}

impl PairScratch {
    /// A new scratch, on the stack of the rayon job that uses it (`for_each_init` makes
    /// one per job, not per particle): no heap allocation in a step.
    fn new() -> Self {
        Self {
            block: Block::default(),
            a: [[0.0; CHUNK]; 9],
        }
    }
}

/// Calls `f(w, x_pw, r2, r, 1/r)` for every boundary particle `w` within the support of `p`
/// (`x_pw` from the image of `p` nearest `w`, across a periodic seam), as
/// [`for_each_fluid_neighbour`] does for the fluid.
#[inline(always)]
fn for_each_wall_neighbour(
    nb: Neighbours<'_>,
    wall_pos: &[Vec2],
    p: Vec2,
    support2: f64,
    f: impl FnMut(usize, Vec2, f64, f64, f64),
) {
    for_each_within(
        nb.grid.neighbour_ranges(nb.boundary, p),
        wall_pos,
        p,
        support2,
        f,
    );
}

/// Summation density (Eq. 27), self included.
pub fn summation_density<K: Kernel>(k: K, nb: Neighbours<'_>, fluid: &mut Fluid) {
    let s2 = k.support() * k.support();
    let (pos, mass) = (&fluid.pos, &fluid.mass);
    fluid.rho.par_iter_mut().enumerate().for_each(|(i, rho)| {
        let mut sum = summation_term(mass[i], k.w(0.0));
        for_each_fluid_neighbour(nb, pos, i, s2, |j, _, _, r, _| {
            sum += summation_term(mass[j], k.w(r))
        });
        *rho = sum;
    });
}

/// Refreshes the Randles–Libersky matrices `L_i` (uncorrected gradients).
pub fn refresh_gradient_correction<K: Kernel>(k: K, nb: Neighbours<'_>, fluid: &mut Fluid) {
    let s2 = k.support() * k.support();
    let (pos, mass, rho) = (&fluid.pos, &fluid.mass, &fluid.rho);
    fluid
        .grad_corr
        .par_iter_mut()
        .enumerate()
        .for_each(|(i, l)| {
            let mut m = Mat2::zeros();
            for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, inv_r| {
                let grad = x_ij * k.grad_factor(r, inv_r);
                m += moment_term(mass[j] / rho[j], -x_ij, grad);
            });
            *l = correction_matrix(&m);
        });
}

/// Shepard or MLS density re-initialisation; `out` receives the filtered densities.
pub fn reinitialise_density<K: Kernel>(
    k: K,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    method: ReinitMethod,
    out: &mut Vec<f64>,
) {
    let s2 = k.support() * k.support();
    let (pos, mass, rho) = (&fluid.pos, &fluid.mass, &fluid.rho);
    let w0 = k.w(0.0);
    out.resize(fluid.len(), 0.0);
    match method {
        ReinitMethod::Shepard => out.par_iter_mut().enumerate().for_each(|(i, o)| {
            let mut s = ShepardSums::default();
            s.add(mass[i], rho[i], w0);
            for_each_fluid_neighbour(nb, pos, i, s2, |j, _, _, r, _| {
                s.add(mass[j], rho[j], k.w(r))
            });
            *o = s.density();
        }),
        ReinitMethod::Mls => out.par_iter_mut().enumerate().for_each(|(i, o)| {
            let mut s = MlsSums::default();
            s.add(mass[i], rho[i], Vec2::zeros(), w0);
            for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, _| {
                s.add(mass[j], rho[j], x_ij, k.w(r))
            });
            *o = s.density(k.h());
        }),
    }
}

/// First pass: density rate (Eq. 26 plus density diffusion), velocity gradient and viscous
/// stress (Eq. 36, when `STRAIN`), XSPH correction (Eq. 39, when `XSPH`); `KGC` applies the
/// kernel-gradient correction `L_i` (off: the gradient is used as it is, not multiplied by
/// an identity matrix in every pair).
/// `volume` holds `m_j/ρ_j` of every particle (see [`update_pressure_volume_and_stress`]).
///
/// With `FORCES` a viscosity form (`visc::NONE`, `STRESS` or `MORRIS`) the same pass also
/// computes the acceleration, as [`force_pass`] would, from `sigma` (`σ_j/ρ_j²` of every
/// particle, ready before the pass: see [`Scheme::fused`]); one screening and one walk of
/// the neighbours instead of two. With `visc::APART` it records the neighbours in `masks`
/// for the force pass, and returns whether they all fitted (else the force pass screens
/// again).
#[allow(clippy::too_many_arguments)]
pub fn rate_pass<
    K: Kernel,
    const STRAIN: bool,
    const XSPH: bool,
    const KGC: bool,
    const WALL: u8,
    const FORCES: u8,
>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    volume: &[f64],
    sigma: &[[f64; 3]],
    boundary: &Boundary,
    masks: &mut Vec<RowMasks>,
) -> bool {
    let s2 = k.support() * k.support();
    let fused = FORCES != visc::APART;
    let continuity = s.density == DensityForm::Continuity;
    // Set when a particle's hits do not fit its masks (rare; none on a bounded grid at
    // normal compression): the force pass then screens again.
    let overflow = AtomicBool::new(false);
    if !fused {
        masks.resize(fluid.len(), [0; 3]);
    }
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        grad_corr,
        drho,
        xsph,
        tau,
        acc,
        ..
    } = fluid;
    // Every per-particle slice of the pair loop has the length of `pos`: the bounds check
    // of `pos[j]` then covers the others (the compiler drops theirs).
    let n = pos.len();
    let (pos, vel, rho, mass) = (&pos[..], &vel[..n], &rho[..n], &mass[..n]);
    let (volume, grad_corr) = (&volume[..n], &*grad_corr);
    let sigma = if fused { &sigma[..n] } else { &[] };
    // The rates of particle i: dρ/dt, the XSPH correction, τ and (fused) the acceleration.
    // `tau_i` is its τ from the last evaluation, read before it is overwritten.
    let rates = |i: usize, tau_i: [f64; 3], mask: &mut RowMasks| {
        let (xi, vi, rhoi, li) = (pos[i], vel[i], rho[i], correction(grad_corr, i));
        let corrected = |g: Vec2| if KGC { li * g } else { g };
        let mut div = 0.0;
        let mut diff = 0.0;
        let mut g = [0.0; 4];
        let mut xs = Vec2::zeros();
        let mut a = s.gravity;
        let si = if fused { sigma[i] } else { [0.0; 3] };
        // A closure per pair, not the block form of the force pass: the block form
        // made this pass slower (more instructions, measured with cachegrind), as
        // its gathers outweigh what the compiler vectorises here.
        let ranges = nb.grid.neighbour_ranges(nb.fluid, xi);
        let fits = for_each_within_recording(
            !fused,
            ranges,
            pos,
            xi,
            s2,
            mask,
            |j, x_ij, r2, r, inv_r| {
                let grad0 = x_ij * k.grad_factor(r, inv_r);
                let grad = corrected(grad0);
                let volj = volume[j];
                let v_ij = vi - vel[j];
                div += continuity_term(volj, v_ij, grad);
                diff += s
                    .diffusion
                    .term(rhoi, rho[j], volj, x_ij, inv_r * inv_r, grad0);
                if STRAIN {
                    add_velocity_gradient_term(&mut g, volj, -v_ij, grad);
                }
                if XSPH {
                    xs += xsph_term(mass[j], rhoi, rho[j], -v_ij, k.w(r));
                }
                if fused {
                    let (mj, rhoj) = (mass[j], rho[j]);
                    a += pair_acceleration::<FORCES>(
                        s,
                        k.h(),
                        mj,
                        si,
                        sigma[j],
                        rhoi,
                        rhoj,
                        v_ij,
                        x_ij,
                        r2,
                        grad,
                    );
                }
            },
        );
        if WALL == wall::ADAMI {
            add_dummy_rates::<K, STRAIN, KGC>(k, nb, boundary, xi, vi, li, &mut div, &mut g);
        }
        if fused {
            let fi = FluidPoint {
                x: xi,
                v: vi,
                rho: rhoi,
                l: li,
                sigma: si,
                // Without the stress tensor τ is zero (and not reordered).
                tau: if STRAIN { tau_i } else { [0.0; 3] },
            };
            a = add_wall_acceleration::<K, FORCES, WALL, KGC>(k, s, nb, boundary, &fi, a);
        }
        let drho_i = if continuity { rhoi * div + diff } else { 0.0 };
        let tau_new = if STRAIN {
            viscous_stress(s.mu, &g)
        } else {
            [0.0; 3]
        };
        if !fits {
            overflow.store(true, Ordering::Relaxed);
        }
        (drho_i, s.xsph_epsilon * xs, tau_new, a)
    };
    // Each branch zips the fields it writes: the XSPH corrections only when XSPH is on,
    // the acceleration when fused, the masks when not.
    match (XSPH, fused) {
        (true, true) => drho
            .par_iter_mut()
            .zip(xsph.par_iter_mut())
            .zip(tau.par_iter_mut().zip(acc.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((d, x), (t, a)))| (*d, *x, *t, *a) = rates(i, *t, &mut [0; 3])),
        (false, true) => drho
            .par_iter_mut()
            .zip(tau.par_iter_mut().zip(acc.par_iter_mut()))
            .enumerate()
            .for_each(|(i, (d, (t, a)))| (*d, _, *t, *a) = rates(i, *t, &mut [0; 3])),
        (true, false) => drho
            .par_iter_mut()
            .zip(xsph.par_iter_mut())
            .zip(tau.par_iter_mut().zip(masks.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((d, x), (t, m)))| (*d, *x, *t, _) = rates(i, *t, m)),
        (false, false) => drho
            .par_iter_mut()
            .zip(tau.par_iter_mut().zip(masks.par_iter_mut()))
            .enumerate()
            .for_each(|(i, (d, (t, m)))| (*d, _, *t, _) = rates(i, *t, m)),
    }
    !overflow.into_inner()
}

/// The dummy particles' share of the rates of a fluid particle at `xi` with velocity `vi`
/// and kernel-gradient correction `li`: added to the continuity sum `div` (with the wall's
/// velocity) and, when `STRAIN`, to the velocity gradient `g` (with the no-slip ghost
/// velocity). The one wall loop of the rate pass and of the mixed pass ([`crate::lanes`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn add_dummy_rates<K: Kernel, const STRAIN: bool, const KGC: bool>(
    k: K,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    xi: Vec2,
    vi: Vec2,
    li: Mat2,
    div: &mut f64,
    g: &mut [f64; 4],
) {
    let s2 = k.support() * k.support();
    for_each_wall_neighbour(nb, &boundary.pos, xi, s2, |w, x_iw, _, r, inv_r| {
        let grad0 = x_iw * k.grad_factor(r, inv_r);
        let grad = if KGC { li * grad0 } else { grad0 };
        add_dummy_pair_rates::<STRAIN>(boundary, w, vi, grad, div, g);
    });
}

/// Dummy particle `w`'s term of the continuity sum `div` (with the wall's velocity) and,
/// when `STRAIN`, of the velocity gradient `g` (with the no-slip ghost velocity), for a
/// fluid particle with velocity `vi` and kernel gradient `grad`.
#[inline(always)]
fn add_dummy_pair_rates<const STRAIN: bool>(
    boundary: &Boundary,
    w: usize,
    vi: Vec2,
    grad: Vec2,
    div: &mut f64,
    g: &mut [f64; 4],
) {
    let vol = boundary.mass[w] / boundary.rho[w];
    *div += continuity_term(vol, vi - boundary.vel[w], grad);
    if STRAIN {
        // A no-slip wall shears the fluid near it (free-slip: weight 0).
        let v_wi = boundary.vel_ghost[w] - vi;
        add_velocity_gradient_term(g, vol * boundary.no_slip[w], v_wi, grad);
    }
}

/// [`add_dummy_rates`] and the dummy walls' [`add_wall_acceleration`] in one loop over
/// the dummy particles near fluid particle `fi`: one distance and one kernel gradient a
/// pair, where the two walk them apart. Returns `a` plus the walls' acceleration. Without
/// kernel-gradient correction: the wall terms of the mixed pass ([`crate::lanes`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn add_dummy_terms<K: Kernel, const STRAIN: bool, const VISC: u8>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    fi: &FluidPoint,
    div: &mut f64,
    g: &mut [f64; 4],
    mut a: Vec2,
) -> Vec2 {
    let s2 = k.support() * k.support();
    for_each_wall_neighbour(nb, &boundary.pos, fi.x, s2, |w, x_iw, r2, r, inv_r| {
        let grad = x_iw * k.grad_factor(r, inv_r);
        add_dummy_pair_rates::<STRAIN>(boundary, w, fi.v, grad, div, g);
        a += dummy_pair_terms::<K, VISC>(k, s, boundary, w, fi, x_iw, r2, r, grad);
    });
    a
}

/// The acceleration of fluid particle `i` due to fluid neighbour `j` (Eq. 29 with the
/// stress tensor `σ/ρ²` of both, artificial viscosity, and the Morris term when
/// `VISC == MORRIS`): the one pair term of [`force_pass`] and of the fused [`rate_pass`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn pair_acceleration<const VISC: u8>(
    s: &Scheme,
    h: f64,
    m_j: f64,
    s_i: [f64; 3],
    s_j: [f64; 3],
    rho_i: f64,
    rho_j: f64,
    v_ij: Vec2,
    x_ij: Vec2,
    r2: f64,
    grad: Vec2,
) -> Vec2 {
    let mut t = stress_term(m_j, s_i, s_j, grad);
    t += s
        .artificial
        .term(h, m_j, s.c0, 0.5 * (rho_i + rho_j), v_ij, x_ij, r2, grad);
    if VISC == visc::MORRIS {
        t += morris_term(s.mu, h, m_j, rho_i, rho_j, v_ij, x_ij, r2, grad);
    }
    t
}

/// `a` plus the acceleration of fluid particle `fi` due to every boundary particle near
/// it: dummy particles (`WALL == ADAMI`) or repulsive ones (added to `a` one by one, so the
/// sum is the same wherever it is called from).
#[inline(always)]
pub(crate) fn add_wall_acceleration<K: Kernel, const VISC: u8, const WALL: u8, const KGC: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    fi: &FluidPoint,
    mut a: Vec2,
) -> Vec2 {
    if WALL != wall::ADAMI {
        return add_repulsive_acceleration(s, nb, boundary, fi.x, a);
    }
    for (range, shift) in nb.grid.neighbour_ranges(nb.boundary, fi.x) {
        let fi = FluidPoint {
            x: fi.x + shift,
            ..*fi
        };
        for kb in range {
            a += dummy_pair_acceleration::<K, VISC, KGC>(k, s, boundary, kb, &fi);
        }
    }
    a
}

/// `a` plus the acceleration of a fluid particle at `x` due to every repulsive boundary
/// particle near it (Eqs. 40–42), added one by one: the repulsive-wall sum of
/// [`add_wall_acceleration`] (so of the scalar and the mixed-precision passes alike).
#[inline(always)]
fn add_repulsive_acceleration(
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    x: Vec2,
    mut a: Vec2,
) -> Vec2 {
    for (range, shift) in nb.grid.neighbour_ranges(nb.boundary, x) {
        let x = x + shift;
        for kb in range {
            a += s
                .wall
                .acceleration(x - boundary.pos[kb], boundary.normal[kb]);
        }
    }
    a
}

/// Second pass (when not fused into [`rate_pass`]): acceleration from the stress tensor
/// (Eq. 29), artificial viscosity, Morris viscosity (when `VISC == MORRIS`), repulsive
/// walls (Eqs. 40–42) and gravity. `sigma` holds `σ_i/ρ_i²` of every particle (see
/// [`stress_over_rho2`]); `KGC` as in [`rate_pass`].
pub fn force_pass<K: Kernel, const VISC: u8, const KGC: bool, const WALL: u8>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    sigma: &[[f64; 3]],
    boundary: &Boundary,
    masks: Option<&[RowMasks]>,
) {
    let s2 = k.support() * k.support();
    let h = k.h();
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        grad_corr,
        acc,
        tau,
        ..
    } = fluid;
    let (pos, vel, rho, mass, grad_corr, tau) = (&*pos, &*vel, &*rho, &*mass, &*grad_corr, &*tau);
    acc.par_iter_mut()
        .enumerate()
        .for_each_init(PairScratch::new, |sc, (i, acc_i)| {
            let (xi, vi, rhoi, li, si) =
                (pos[i], vel[i], rho[i], correction(grad_corr, i), sigma[i]);
            let mut a = s.gravity;
            let PairScratch { block, a: arrays } = sc;
            let [vx, vy, rho_j, m, s0, s1, s2_j, ax, ay, ..] = arrays;
            let ranges = nb.grid.neighbour_ranges(nb.fluid, xi);
            let pairs = |b: &Block| {
                let n = b.n;
                assert!(n <= CHUNK);
                for q in 0..n {
                    let j = b.j[q] as usize;
                    (vx[q], vy[q], rho_j[q], m[q]) = (vel[j].x, vel[j].y, rho[j], mass[j]);
                    [s0[q], s1[q], s2_j[q]] = sigma[j];
                }
                // Element-wise over the block: no branch, no gather, vectorised.
                for q in 0..n {
                    let x_ij = Vec2::new(b.x[q], b.y[q]);
                    let r2 = b.r2[q];
                    let inv_r = 1.0 / r2.sqrt();
                    let r = r2 * inv_r;
                    let grad0 = x_ij * k.grad_factor(r, inv_r);
                    let grad = if KGC { li * grad0 } else { grad0 };
                    let v_ij = vi - Vec2::new(vx[q], vy[q]);
                    let s_j = [s0[q], s1[q], s2_j[q]];
                    let t = pair_acceleration::<VISC>(
                        s, h, m[q], si, s_j, rhoi, rho_j[q], v_ij, x_ij, r2, grad,
                    );
                    (ax[q], ay[q]) = (t.x, t.y);
                }
                for q in 0..n {
                    a.x += ax[q];
                    a.y += ay[q];
                }
            };
            match masks {
                Some(m) => for_each_block_masked(ranges, m[i], pos, xi, block, pairs),
                None => for_each_block(ranges, pos, xi, s2, block, pairs),
            }
            let fi = FluidPoint {
                x: xi,
                v: vi,
                rho: rhoi,
                l: li,
                sigma: si,
                tau: tau[i],
            };
            *acc_i = add_wall_acceleration::<K, VISC, WALL, KGC>(k, s, nb, boundary, &fi, a);
        });
}

/// Third pass (with `[energy]`): the temperature rate `dT_i/dt = (dE_i/dt)/C_v` from the
/// mechanical work (Eq. 31) and Cleary–Monaghan conduction (Eq. 33). Dummy particles of a
/// wall with a prescribed temperature conduct heat at that temperature (adiabatic walls:
/// weight 0); they do work at the wall's velocity. `sigma` is the stress the forces used,
/// and `lagged_tau` the viscous stress of the dummy walls' no-slip shear when the forces
/// did not use the fluid's own `tau` (the last evaluation's, when it is lagged).
#[allow(clippy::too_many_arguments)]
pub fn energy_pass<K: Kernel, const VISC: u8, const WALL: u8, const KGC: bool>(
    k: K,
    e: &EnergyParams,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    sigma: &[[f64; 3]],
    lagged_tau: Option<&[[f64; 3]]>,
    boundary: &Boundary,
) {
    let s2 = k.support() * k.support();
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        grad_corr,
        temp,
        dtemp,
        tau,
        ..
    } = fluid;
    let (pos, vel, rho, mass, grad_corr, temp) = (&*pos, &*vel, &*rho, &*mass, &*grad_corr, &*temp);
    let tau = lagged_tau.unwrap_or(tau);
    dtemp.par_iter_mut().enumerate().for_each(|(i, dt_i)| {
        let (vi, rhoi, li, si, ti) = (vel[i], rho[i], correction(grad_corr, i), sigma[i], temp[i]);
        let corrected = |g: Vec2| if KGC { li * g } else { g };
        let (mut work, mut q) = (0.0, 0.0);
        for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, r2, r, inv_r| {
            let grad0 = x_ij * k.grad_factor(r, inv_r);
            work += work_term(mass[j], si, sigma[j], vel[j] - vi, corrected(grad0));
            q += conduction_term(
                mass[j], rhoi, rho[j], e.k_pair, ti, temp[j], x_ij, r2, grad0, e.eta2,
            );
        });
        if WALL == wall::ADAMI {
            for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, x_iw, r2, r, inv_r| {
                let grad0 = x_iw * k.grad_factor(r, inv_r);
                let (m_w, rho_w) = (boundary.mass[w], boundary.rho[w]);
                let s_w = dummy_stress::<VISC>(boundary, w, tau[i]);
                work += work_term(m_w, si, s_w, boundary.vel[w] - vi, corrected(grad0));
                let m_t = m_w * boundary.thermal[w];
                let t_w = boundary.temp_ghost[w];
                q += conduction_term(m_t, rhoi, rho_w, e.k_pair, ti, t_w, x_iw, r2, grad0, e.eta2);
            });
        }
        *dt_i = (e.work * work + q) / e.cv;
    });
}

/// Particle shifting (see [`crate::corrections::shifting`]): the shift of every particle,
/// `shift(i, ∇C_i, ∇·r_i)`, into `out`. Dummy particles count in the concentration, so a wall
/// does not draw the fluid towards it. The flow's shifting and the settling phase's packing
/// differ only in `shift`.
pub fn shifting_pass<K: Kernel, const WALL: u8>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &Boundary,
    out: &mut Vec<Vec2>,
    shift: impl Fn(usize, Vec2, f64) -> Vec2 + Sync,
) {
    let s2 = k.support() * k.support();
    let (pos, rho, mass) = (&fluid.pos, &fluid.rho, &fluid.mass);
    let inv_w_dx = 1.0 / k.w(s.dx);
    out.resize(fluid.len(), Vec2::zeros());
    out.par_iter_mut().enumerate().for_each(|(i, d)| {
        let (mut grad_c, mut div_r) = (Vec2::zeros(), 0.0);
        for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, inv_r| {
            let (g, dv) = concentration_terms(
                mass[j] / rho[j],
                x_ij,
                x_ij * k.grad_factor(r, inv_r),
                k.w(r) * inv_w_dx,
            );
            grad_c += g;
            div_r += dv;
        });
        if WALL == wall::ADAMI {
            for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, x_iw, _, r, inv_r| {
                let vol = boundary.mass[w] / boundary.rho[w];
                let grad = x_iw * k.grad_factor(r, inv_r);
                let (g, dv) = concentration_terms(vol, x_iw, grad, k.w(r) * inv_w_dx);
                grad_c += g;
                div_r += dv;
            });
        }
        *d = shift(i, grad_c, div_r);
    });
}

/// The pressure of every particle, from the equation of state.
pub fn update_pressure(eos: &Eos, fluid: &mut Fluid) {
    let rho = &fluid.rho;
    fluid
        .pressure
        .par_iter_mut()
        .zip(rho.par_iter())
        .with_min_len(cheap_part(rho.len()))
        .for_each(|(p, &r)| *p = eos.pressure(r));
}

/// The pressure of every particle from the equation of state, its volume `m_i/ρ_i` (once
/// per evaluation rather than once per pair) and its `σ_i/ρ_i²` from the new pressure and
/// the τ of the last evaluation (Eq. 35), in one parallel loop: what the fused passes read.
/// A scheme whose forces come after the strain pass refreshes σ with the new τ
/// ([`update_stress`]) before them.
pub fn update_pressure_volume_and_stress(
    eos: &Eos,
    fluid: &mut Fluid,
    volume: &mut Vec<f64>,
    sigma: &mut Vec<[f64; 3]>,
) {
    // The default equation of state matched here, once, so that the loop has no branch
    // and vectorises (1682 particles, one thread: 13.1–13.5 → 7.5 µs a step).
    match eos.tait7_constants() {
        Some((rho0, b)) => pressure_volume_and_stress(fluid, volume, sigma, |r| tait7(r, rho0, b)),
        None => pressure_volume_and_stress(fluid, volume, sigma, |r| eos.pressure(r)),
    }
}

/// [`update_pressure_volume_and_stress`] with the pressure `p_of(ρ)`: plain loops over
/// zipped slices, a part each.
fn pressure_volume_and_stress(
    fluid: &mut Fluid,
    volume: &mut Vec<f64>,
    sigma: &mut Vec<[f64; 3]>,
    p_of: impl Fn(f64) -> f64 + Sync,
) {
    let n = fluid.len();
    volume.resize(n, 0.0);
    sigma.resize(n, [0.0; 3]);
    let (m, rho, tau) = (&fluid.mass[..n], &fluid.rho[..n], &fluid.tau[..n]);
    let part = cheap_part(n);
    fluid.pressure[..n]
        .par_chunks_mut(part)
        .zip(volume.par_chunks_mut(part).zip(sigma.par_chunks_mut(part)))
        .zip(
            rho.par_chunks(part)
                .zip(m.par_chunks(part))
                .zip(tau.par_chunks(part)),
        )
        .for_each(|((p, (v, sg)), ((rho, m), tau))| {
            let outs = p.iter_mut().zip(v.iter_mut().zip(sg.iter_mut()));
            for ((p, (v, sg)), ((&r, &m), &t)) in outs.zip(rho.iter().zip(m).zip(tau)) {
                *p = p_of(r);
                *v = m / r;
                *sg = stress_over_rho2(*p, t, r);
            }
        });
}

/// `σ_i/ρ_i²` of every particle, from its pressure and viscous stress (Eq. 35).
pub fn update_stress(fluid: &Fluid, sigma: &mut Vec<[f64; 3]>) {
    sigma.resize(fluid.len(), [0.0; 3]);
    let (p, rho, tau) = (&fluid.pressure, &fluid.rho, &fluid.tau);
    sigma
        .par_iter_mut()
        .enumerate()
        .with_min_len(cheap_part(rho.len()))
        .for_each(|(i, sg)| *sg = stress_over_rho2(p[i], tau[i], rho[i]));
}

/// The fluid's force on every boundary particle, `R_k = -Σ_i m_i B_ik n_k` (Newton's third
/// law for Eqs. 40–42), gathered from the fluid neighbours of each boundary particle.
/// For dummy-particle walls the same pair term as in the force pass is used, so the
/// reaction is exact whichever wall model is chosen. `sigma` and `lagged_tau` as in
/// [`energy_pass`]. With `bodies_only`, the particles of the walls (`OwnerKind::Wall`)
/// get zero: the coupling reads only the bodies' reactions (every body's, fixed, driven
/// or free), and the walls' particles are most of the boundary (the main job's tank).
#[allow(clippy::too_many_arguments)]
pub fn boundary_reactions<K: Kernel, const VISC: u8, const WALL: u8, const KGC: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    sigma: &[[f64; 3]],
    lagged_tau: Option<&[[f64; 3]]>,
    boundary: &Boundary,
    bodies_only: bool,
    out: &mut Vec<Vec2>,
) {
    let tau = lagged_tau.unwrap_or(&fluid.tau);
    let s2 = k.support() * k.support();
    out.resize(boundary.len(), Vec2::zeros());
    // Jobs of at most 64 particles: in cell order a body's particles are a few short
    // stretches between the walls' (which cost nothing here), and rayon's halves alone
    // left them to one thread. Main job to 1 s on two threads, three pairs: this loop
    // 0.275–0.288 → 0.236–0.267 s (16: 0.292–0.294 s, the jobs' own cost).
    out.par_iter_mut()
        .enumerate()
        .with_max_len(64)
        .for_each(|(kb, r)| {
            if bodies_only && boundary.owners[boundary.owner[kb] as usize].kind != OwnerKind::Body {
                *r = Vec2::zeros();
                return;
            }
            let (xk, nk) = (boundary.pos[kb], boundary.normal[kb]);
            let mut sum = Vec2::zeros();
            for (range, shift) in nb.grid.neighbour_ranges(nb.fluid, xk) {
                for i in range {
                    // Both pair functions apply their own cut-offs, exactly as in the force
                    // pass (on dummy walls tested here first), so every pair seen there is
                    // seen here. `xi` is the image of the
                    // fluid particle nearest `k` (the force pass sees the same pair).
                    let xi = fluid.pos[i] - shift;
                    let x_ik = xi - xk;
                    // On dummy walls, the kernel's cut-off first, before the fluid particle's
                    // fields are read (the pair term is zero beyond it): most candidates are
                    // out of reach. (A repulsive particle reaches up to sqrt(4h² + dx²).)
                    if WALL == wall::ADAMI && x_ik.norm_squared() >= s2 {
                        continue;
                    }
                    let a = if WALL == wall::ADAMI {
                        let fi = FluidPoint {
                            x: xi,
                            v: fluid.vel[i],
                            rho: fluid.rho[i],
                            l: correction(&fluid.grad_corr, i),
                            sigma: sigma[i],
                            tau: tau[i],
                        };
                        dummy_pair_acceleration::<K, VISC, KGC>(k, s, boundary, kb, &fi)
                    } else {
                        s.wall.acceleration(x_ik, nk)
                    };
                    sum -= fluid.mass[i] * a;
                }
            }
            *r = sum;
        });
}

/// `σ_w/ρ_w²` of dummy particle `w` seen by a fluid particle with viscous stress `tau_i`:
/// the extrapolated pressure and, on a no-slip wall with the stress tensor, the fluid's own
/// viscous stress (the shear stress is continuous at the wall). One place, so the momentum
/// and the energy equation see the same wall stress.
#[inline(always)]
fn dummy_stress<const VISC: u8>(b: &Boundary, w: usize, tau_i: [f64; 3]) -> [f64; 3] {
    let inv2 = 1.0 / (b.rho[w] * b.rho[w]);
    let sw = -b.pressure[w] * inv2;
    if VISC == visc::STRESS {
        let f = b.no_slip[w] * inv2;
        [sw + f * tau_i[0], sw + f * tau_i[1], f * tau_i[2]]
    } else {
        [sw, sw, 0.0]
    }
}

/// What a wall pair term reads of the fluid particle.
#[derive(Clone, Copy)]
pub(crate) struct FluidPoint {
    /// Position (its image nearest the wall particle, across a periodic seam).
    pub(crate) x: Vec2,
    pub(crate) v: Vec2,
    pub(crate) rho: f64,
    /// Kernel-gradient correction.
    pub(crate) l: Mat2,
    /// `σ/ρ²`.
    pub(crate) sigma: [f64; 3],
    /// Viscous stress.
    pub(crate) tau: [f64; 3],
}

/// Acceleration of fluid particle `i` due to dummy particle `w`: the momentum pair term
/// (Eq. 29 with `σ_w = -p_w 1`, plus on a no-slip wall the fluid's own viscous stress
/// (`VISC == STRESS`) or the Morris term with the wall's no-slip velocity
/// (`VISC == MORRIS`)), artificial viscosity and the backstop.
#[inline(always)]
fn dummy_pair_acceleration<K: Kernel, const VISC: u8, const KGC: bool>(
    k: K,
    s: &Scheme,
    b: &Boundary,
    w: usize,
    fi: &FluidPoint,
) -> Vec2 {
    let x_iw = fi.x - b.pos[w];
    let r2 = x_iw.norm_squared();
    let support = k.support();
    if r2 >= support * support || r2 == 0.0 {
        return Vec2::zeros();
    }
    let r = r2.sqrt();
    let inv_r = 1.0 / r;
    let grad0 = x_iw * k.grad_factor(r, inv_r);
    let grad = if KGC { fi.l * grad0 } else { grad0 };
    dummy_pair_terms::<K, VISC>(k, s, b, w, fi, x_iw, r2, r, grad)
}

/// [`dummy_pair_acceleration`] for a pair in reach, `x_iw` apart (across a periodic seam:
/// `fi.x` is not read), at distance `r` with kernel gradient `grad` (corrected, with
/// kernel-gradient correction).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn dummy_pair_terms<K: Kernel, const VISC: u8>(
    k: K,
    s: &Scheme,
    b: &Boundary,
    w: usize,
    fi: &FluidPoint,
    x_iw: Vec2,
    r2: f64,
    r: f64,
    grad: Vec2,
) -> Vec2 {
    let (vi, rhoi, si) = (fi.v, fi.rho, fi.sigma);
    let (rho_w, m_w) = (b.rho[w], b.mass[w]);
    let v_iw = vi - b.vel[w];
    let rho_mean = 0.5 * (rhoi + rho_w);
    let s_w = dummy_stress::<VISC>(b, w, fi.tau);
    let mut a = stress_term(m_w, si, s_w, grad)
        + s.artificial
            .term(k.h(), m_w, s.c0, rho_mean, v_iw, x_iw, r2, grad);
    if VISC == visc::MORRIS {
        let v_ghost = vi - b.vel_ghost[w];
        a += morris_term(
            s.mu,
            k.h(),
            m_w * b.no_slip[w],
            rhoi,
            rho_w,
            v_ghost,
            x_iw,
            r2,
            grad,
        );
    }
    // Backstop (Monaghan 1994's Lennard-Jones form): a fluid particle closer than dx/2 to a
    // dummy particle, or to one of the massless particles on the surface itself, is
    // crossing the wall surface, which extrapolated pressure alone does not prevent where a
    // gap closes (a body landing on a floor) or the dummy lattice is coarse (corners). Zero
    // in normal contact, where the fluid stands dx/2 off the surface.
    // The surface particles (massless) act from dx/4, the dummy layers from dx/2.
    let r0 = if m_w > 0.0 { 0.5 } else { 0.25 } * s.dx;
    if r < r0 {
        let q = r0 / r;
        a += (0.01 * s.c0 * s.c0 * (q.powi(4) - q * q) / r2) * x_iw;
    }
    a
}

/// Adami et al. (2012) Eq. 27: the pressure (and, through the EOS, the density) of every
/// dummy particle, extrapolated from its fluid neighbours, and its no-slip velocity
/// (Eqs. 22–23).
pub fn extrapolate_wall_state<K: Kernel>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &mut Boundary,
) {
    let s2 = k.support() * k.support();
    let Boundary {
        pos,
        vel,
        acc,
        pressure,
        rho,
        vel_ghost,
        temp,
        temp_ghost,
        ..
    } = boundary;
    let (pos, vel, acc, temp) = (&*pos, &*vel, &*acc, &*temp);
    let energy = !fluid.temp.is_empty();
    pressure
        .par_iter_mut()
        .zip(rho.par_iter_mut())
        .zip(vel_ghost.par_iter_mut())
        .zip(temp_ghost.par_iter_mut())
        .enumerate()
        .for_each(|(w, (((p, r), vg), tg))| {
            let mut sums = Adami2012Sums::default();
            for (range, shift) in nb.grid.neighbour_ranges(nb.fluid, pos[w]) {
                let xw = pos[w] + shift;
                for f in range {
                    let x_wf = xw - fluid.pos[f];
                    let d2 = x_wf.norm_squared();
                    if d2 < s2 {
                        let wk = k.w(d2.sqrt());
                        sums.add(fluid.pressure[f], fluid.rho[f], fluid.vel[f], x_wf, wk);
                        if energy {
                            sums.add_temperature(fluid.temp[f], wk);
                        }
                    }
                }
            }
            (*p, *r, *vg, *tg) = sums.wall_state(s.gravity, &s.eos, acc[w], vel[w], temp[w]);
        });
}

/// `WALL` values of the passes.
pub mod wall {
    /// Monaghan & Kos 1999 repulsive particles.
    pub const MONAGHAN_KOS: u8 = 0;
    /// Adami et al. 2012 dummy particles.
    pub const ADAMI: u8 = 1;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equations::eos::EosKind;

    /// The pressure, volume and stress loop against the pressure and stress loops and
    /// `m/ρ`: the same bits, over more than one part of a cheap loop, for Tait with γ = 7
    /// (the loop's own inline form) and the forms it leaves to [`Eos::pressure`].
    #[test]
    fn pressure_volume_and_stress_match_their_own_loops() {
        for eos in [
            Eos::new(EosKind::Tait, 1000.0, 62.6, 7.0),
            Eos::new(EosKind::Tait, 1000.0, 62.6, 7.5),
            Eos::new(EosKind::Morris, 1000.0, 62.6, 7.0),
        ] {
            pressure_volume_and_stress_match(eos);
        }
    }

    fn pressure_volume_and_stress_match(eos: Eos) {
        let mut f = Fluid::default();
        for i in 0..10_000 {
            let s = i as f64;
            let rho = 1000.0 + 10.0 * (0.07 * s).sin();
            f.push(Vec2::new(s, 0.0), Vec2::zeros(), rho, 0.5 + 1e-4 * s);
            f.tau[i] = [(0.1 * s).sin(), (0.2 * s).cos(), 1e-3 * s];
        }
        let mut g = f.clone();
        let mut sig_a = Vec::new();
        update_pressure(&eos, &mut f);
        update_stress(&f, &mut sig_a);
        let vol_a: Vec<f64> = f.mass.iter().zip(&f.rho).map(|(m, r)| m / r).collect();
        let (mut vol_b, mut sig_b) = (Vec::new(), Vec::new());
        update_pressure_volume_and_stress(&eos, &mut g, &mut vol_b, &mut sig_b);
        assert_eq!(f.pressure, g.pressure);
        assert_eq!(vol_a, vol_b);
        assert_eq!(sig_a, sig_b);
        if let Eos::Tait { .. } = eos {
            assert!(f.pressure.iter().any(|&p| p > 0.0) && f.pressure.iter().any(|&p| p < 0.0));
        }
        assert_eq!(
            sig_a[0],
            stress_over_rho2(f.pressure[0], f.tau[0], f.rho[0])
        );
    }
}
