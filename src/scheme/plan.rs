//! The plan of a run's scheme: every option of the case resolved once into an immutable
//! [`Scheme`] (constants, the equation of state, which terms are on), and the time step it
//! allows. [`super::dispatch`] maps it to the compiled passes.

use crate::boundary::{BoundaryModel, RepulsiveWall};
use crate::case::{Case, DensityForm, Integrator, LoadedCase, Precision, ViscosityModel};
use crate::corrections::ReinitMethod;
use crate::equations::artificial_viscosity::{ArtificialViscosity, Monaghan1992Viscosity};
use crate::equations::density_diffusion::DensityDiffusion;
use crate::equations::eos::Eos;
use crate::equations::heat_conduction::harmonic_conductivity;
use crate::error::CaseError;
use crate::kernel::KernelKind;
use crate::math::Vec2;
use crate::scheme::forms::Viscous;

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
    /// Artificial viscosity's coefficients (α = β = 0 when off).
    pub artificial_coefficients: Monaghan1992Viscosity,
    /// Artificial viscosity for this `h` and `c0`.
    pub artificial: ArtificialViscosity<f64>,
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
    pub wall: RepulsiveWall,
    /// Acoustic time-step constant.
    pub cfl: f64,
    /// The staggered density update (`time.integrator = "staggered"`): the continuity
    /// density is advanced from the half-step velocity before the forces are evaluated.
    pub staggered: bool,
    /// The largest step allowed (`time.max_dt`; infinite without it).
    pub max_dt: f64,
    /// Force time-step constant.
    pub force_factor: f64,
    /// Viscous time-step constant.
    pub viscous_factor: f64,
    /// The energy equation, when on.
    pub energy: Option<EnergyParams>,
    /// Particle shifting coefficient `A`, when on.
    pub shifting: Option<f64>,
    /// The speed `U` of every particle's shift when it is the flow's reference speed
    /// (Sun's shifting); `None`: each particle's own speed (Lind's).
    pub shifting_speed: Option<f64>,
    /// The transport-velocity formulation, when on
    /// ([`crate::equations::transport_velocity`]).
    pub transport: Option<TransportPlan>,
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
    /// Tensile instability control: the particle's own `σ_i/ρ_i²` in its pair terms takes
    /// `|p_i|` ([`crate::passes::density::own_stress`]).
    pub tensile_control: bool,
    /// The fluid pair terms run in `f32` lanes ([`crate::passes::mixed`]): `scheme.precision` is
    /// `auto` or `mixed` and [`Scheme::mixed_obstacle`] finds nothing against it.
    pub mixed: bool,
}

/// The transport velocity's background pressure `p_b` (Pa) and the anti-clumping
/// coefficient `R` on its push ([`crate::equations::transport_velocity`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransportPlan {
    /// `p_b` (Pa).
    pub background_pressure: f64,
    /// `R` of `1 + R (W/W(Δx))⁴` (0: the paper's push).
    pub anti_clumping: f64,
}

impl Scheme {
    /// The plan of a loaded case's run, refusing the options it cannot honour: mixed
    /// precision asked for where the mixed pass does not apply.
    pub fn for_run(loaded: &LoadedCase) -> Result<Self, CaseError> {
        let case = &loaded.case;
        let scheme = Self::from_case(case);
        if case.scheme.precision == Precision::Mixed
            && let Some(why) = scheme.mixed_obstacle(case)
        {
            return Err(crate::case::invalid(
                &loaded.source,
                &loaded.origin,
                "scheme.precision",
                format!("\"mixed\" is not available with {why}: use \"double\""),
            ));
        }
        Ok(scheme)
    }

    /// Resolves the scheme of `case` (`auto` precision falls back to `double` where the
    /// mixed pass does not apply).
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
            None => DensityDiffusion::off(),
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
            artificial_coefficients: artificial,
            artificial: artificial.resolve(h, c0),
            xsph_epsilon: s.xsph.as_ref().map_or(0.0, |x| x.epsilon),
            diffusion,
            reinit: s.density_reinit.as_ref().map(|r| (r.method, r.every)),
            kgc_every: s.kernel_gradient_correction.as_ref().map(|k| k.every),
            wall_model: case.boundary.model,
            wall: repulsive_wall(case, h, case.boundary.beta_factor * c0 * c0),
            lagged_stress: false,
            tensile_control: s.tensile_instability_control,
            mixed: false,
            cfl: case.time.cfl(),
            staggered: case.time.integrator == Integrator::Staggered,
            max_dt: case.time.max_dt.unwrap_or(f64::INFINITY),
            force_factor: case.time.force_factor,
            viscous_factor: case.time.viscous_factor,
            shifting: s.shifting.as_ref().map(|sh| sh.coefficient()),
            shifting_speed: None,
            transport: s.transport_velocity.as_ref().map(|t| TransportPlan {
                background_pressure: t.background_pressure.unwrap_or(rho0 * c0 * c0),
                anti_clumping: t.anti_clumping.unwrap_or(0.0),
            }),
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

    /// What keeps the mixed-precision pass ([`crate::passes::mixed`]) from computing this scheme,
    /// if anything: it is the one-pass scheme with continuity density, no XSPH, no
    /// kernel-gradient correction, no Morris term, on a bounded domain (either wall model).
    pub fn mixed_obstacle(&self, case: &Case) -> Option<&'static str> {
        if self.density != DensityForm::Continuity {
            Some("summation density (the mixed pass integrates the continuity equation)")
        } else if self.xsph_epsilon > 0.0 {
            Some("XSPH")
        } else if self.kgc_every.is_some() {
            Some("the kernel-gradient correction")
        } else if self.visc_form() == Viscous::Morris {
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

    /// The viscous form of the momentum equation, a [`Viscous`]: Morris with a
    /// viscosity, the stress tensor (τ is zero without a viscosity), or none.
    pub fn visc_form(&self) -> Viscous {
        match self.viscosity {
            ViscosityModel::Morris if self.mu > 0.0 => Viscous::Morris,
            ViscosityModel::StressTensor => Viscous::StressTensor,
            _ => Viscous::Inviscid,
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
    /// largest speed, acceleration and density.
    ///
    /// The acoustic limit takes the reference sound speed `c0` with the leapfrog, whose
    /// step (`cfl = 0.25`) leaves the margin for the faster sound of compressed fluid, and
    /// the largest sound speed of the fluid (at its largest density, never below `c0`) with
    /// the staggered integrator, whose larger step does not: in water compressed by 5 % at a
    /// wall impact the sound is 1.16 × `c0`.
    pub fn time_step(&self, max_speed: f64, max_acc: f64, max_rho: f64) -> f64 {
        let c = if self.staggered {
            self.eos.sound_speed(max_rho).max(self.c0)
        } else {
            self.c0
        };
        let acoustic = self.cfl * self.h / (c + max_speed);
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
        acoustic
            .min(force)
            .min(viscous)
            .min(thermal)
            .min(self.max_dt)
    }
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

/// The repulsive walls' force of `case`, for its kernel at smoothing length `h`.
fn repulsive_wall(case: &Case, h: f64, beta: f64) -> RepulsiveWall {
    use crate::kernel::{CubicSpline, Kernel, WendlandC2};
    let kind = case.boundary.repulsive_force.unwrap_or_default();
    let dx = case.discretization.dx;
    match case.discretization.kernel {
        KernelKind::CubicSpline => RepulsiveWall::new(kind, CubicSpline::new(h), dx, beta),
        KernelKind::WendlandC2 => RepulsiveWall::new(kind, WendlandC2::new(h), dx, beta),
    }
}
