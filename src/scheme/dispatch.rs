//! The one place where the plan ([`Scheme`]) picks the compiled passes: the kernel type,
//! the viscous form and the wall model become type parameters and the flags constants, so
//! each pass runs with its options compiled in and none tested per pair. Only the
//! combinations the plan can produce are instantiated.

use crate::corrections::shifting;
use crate::kernel::{CubicSpline, Kernel, KernelKind, WendlandC2};
use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, RowMasks};
use crate::particles::{Boundary, Fluid};
use crate::passes;
use crate::passes::shifting::FluidSums;
use crate::profile::{PhaseTimes, lap};
use crate::scheme::Scheme;
use crate::scheme::forms::{
    Dummy, Inviscid, Morris, Repulsive, StressTensor, Viscous, ViscousForm, WallModel,
};
use crate::{boundary, case::DensityForm};
use std::time::Instant;

/// Calls `$body` with `$k` bound to the kernel type of `$kind`.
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

/// Calls `$body` with the constant `$c` equal to the run-time flag `$flag`.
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

/// Calls `$body` with `$k` bound to the kernel type and `$w` to the wall model of `$s`.
macro_rules! with_kernel_and_wall {
    ($s:expr, $k:ident, $w:ident, $body:expr) => {
        match $s.wall_model {
            crate::boundary::BoundaryModel::MonaghanKos => {
                type $w = Repulsive;
                with_kernel!($s.kernel, $k, $body)
            }
            crate::boundary::BoundaryModel::Adami => {
                type $w = Dummy;
                with_kernel!($s.kernel, $k, $body)
            }
        }
    };
}

/// Calls `$body` with `$v` bound to the viscous form `$form`.
macro_rules! with_viscous {
    ($form:expr, $v:ident, $body:expr) => {
        match $form {
            Viscous::Inviscid => {
                type $v = Inviscid;
                $body
            }
            Viscous::StressTensor => {
                type $v = StressTensor;
                $body
            }
            Viscous::Morris => {
                type $v = Morris;
                $body
            }
        }
    };
}

/// The buffers an evaluation fills besides the particles' own fields: rebuilt by every
/// evaluation; between evaluations `sigma` and `volume` are the reorder's scratch and hold
/// nothing meaningful.
#[derive(Debug, Default)]
pub struct PassBuffers {
    /// `σ_i/ρ_i²` of every particle.
    pub sigma: Vec<[f64; 3]>,
    /// With tensile instability control, the `σ_i/ρ_i²` each particle uses for itself
    /// ([`passes::density::own_stress`]); empty otherwise.
    pub sigma_own: Vec<[f64; 3]>,
    /// `m_i/ρ_i` of every particle.
    pub volume: Vec<f64>,
    /// The rate pass's neighbours as bit masks, replayed by the force pass (see
    /// [`RowMasks`]), recorded only when the force pass is a pass of its own (not
    /// [`Scheme::fused`]), else empty; and whether every particle's fitted.
    pub masks: Vec<RowMasks>,
    /// Whether `masks` hold every particle's hits.
    pub masks_valid: bool,
    /// With a lagged stress and dummy walls, the `τ` the forces of an evaluation used
    /// (the last evaluation's), kept for the energy pass and the wall reactions after the
    /// fused pass has overwritten `fluid.tau`; empty otherwise.
    pub tau_used: Vec<[f64; 3]>,
    /// The filtered densities of a re-initialisation.
    pub reinit: Vec<f64>,
    /// The shifts of a shifting or packing pass.
    pub shift: Vec<Vec2>,
    /// With shifting in a mixed plan, every particle's concentration sums over its fluid
    /// neighbours, taken by the mixed rate pass for the shift after the step; else empty.
    pub concentration: Vec<FluidSums>,
}

/// The `σ_i/ρ_i²` each particle uses for itself: its neighbours' `sigma` unless the plan
/// has tensile instability control.
fn own_stress<'a>(s: &Scheme, sigma: &'a [[f64; 3]], own: &'a [[f64; 3]]) -> &'a [[f64; 3]] {
    if s.tensile_control { own } else { sigma }
}

/// What one evaluation of the rates reads and writes.
pub struct Evaluation<'a> {
    /// The neighbour search of the current positions.
    pub nb: Neighbours<'a>,
    /// The fluid (sorted by cell).
    pub fluid: &'a mut Fluid,
    /// The boundary (sorted by cell).
    pub boundary: &'a mut Boundary,
    /// The evaluation's buffers.
    pub buffers: &'a mut PassBuffers,
    /// The fluid's force on the boundary particles, when wanted, and whether on the
    /// bodies' particles only (the walls' then get zero).
    pub reactions: Option<(&'a mut Vec<Vec2>, bool)>,
    /// The step (the kernel-gradient correction is refreshed every N).
    pub step: u64,
    /// Where the time goes.
    pub phases: &'a mut PhaseTimes,
}

/// Evaluates every rate of the fluid (and the dummy walls' state and the reactions) at
/// the current state, with the passes the plan `s` selects.
pub fn evaluate(s: &Scheme, ev: Evaluation<'_>) {
    with_kernel_and_wall!(s, K, W, evaluate_with::<K, W>(s, ev))
}

/// [`evaluate`] for kernel `K` and wall model `W`.
fn evaluate_with<K: Kernel, W: WallModel>(s: &Scheme, ev: Evaluation<'_>) {
    let k = K::new(s.h);
    let Evaluation {
        nb,
        fluid,
        boundary,
        buffers: bf,
        reactions,
        step,
        phases,
    } = ev;
    let mut t = Instant::now();
    if let Some(every) = s.kgc_every
        && step.is_multiple_of(every)
    {
        passes::corrections::refresh_gradient_correction(k, nb, fluid);
        lap(&mut t, &mut phases.corrections);
    }
    if s.density == DensityForm::Summation {
        passes::density::summation_density::<K, W>(k, nb, fluid, boundary);
    }
    let (strain, fused) = (s.strain(), s.fused());
    // Pressure first: the dummy particles' pressure, density and no-slip velocity are
    // extrapolated from the current fluid state before any pass reads them. With σ/ρ² from
    // the pressure and the τ of the last evaluation (zero without the stress tensor), in
    // the same loop, before the fused pass that reads it (a two-pass scheme refreshes it
    // after its strain pass).
    passes::density::update_pressure_volume_and_stress(
        &s.eos,
        fluid,
        &mut bf.volume,
        &mut bf.sigma,
    );
    if s.tensile_control {
        passes::density::own_stress(fluid, &bf.sigma, &mut bf.sigma_own);
    }
    lap(&mut t, &mut phases.density_strain);
    // The passes read a missing strength as zero (dummy walls, the Monaghan–Kos force).
    if !W::DUMMY && s.wall.restores_missing_support() {
        passes::wall_strength::wall_strength(k, s, nb, fluid, boundary);
        lap(&mut t, &mut phases.boundaries);
    }
    if W::DUMMY {
        if s.mixed {
            boundary::extrapolation::extrapolate_wall_state_mixed(k, s, nb, fluid, boundary);
        } else {
            boundary::extrapolation::extrapolate_wall_state(k, s, nb, fluid, boundary);
        }
        lap(&mut t, &mut phases.boundaries);
    }
    let (xsph, kgc) = (s.xsph_epsilon > 0.0, !fluid.grad_corr.is_empty());
    let visc_form = s.visc_form();
    // The τ the forces use, for the passes after them that read it (the energy pass and
    // the reactions, on dummy walls), when the fused pass is about to overwrite it.
    if s.lagged_stress && W::DUMMY && (reactions.is_some() || s.energy.is_some()) {
        bf.tau_used.clone_from(&fluid.tau);
    } else {
        bf.tau_used.clear();
    }
    let own = own_stress(s, &bf.sigma, &bf.sigma_own);
    let (vol, sg, b, m) = (&bf.volume, &bf.sigma, &*boundary, &mut bf.masks);
    // The rate pass for viscous form `$v`, `$strain` and `$fused`, with the XSPH and
    // kernel-gradient correction flags made constants: only the combinations that occur.
    macro_rules! rate_pass {
        ($v:ty, $strain:literal, $fused:literal) => {
            with_flag!(xsph, XSPH, {
                with_flag!(kgc, KGC, {
                    passes::rates::rate_pass::<K, $v, W, KGC, $strain, XSPH, $fused>(
                        k, s, nb, fluid, vol, sg, own, b, m,
                    )
                })
            })
        };
    }
    let masks_valid = if s.mixed {
        // The mixed pass is always fused (Scheme::mixed_obstacle): no masks.
        let sums = &mut bf.concentration;
        // The staggered integrator's density pass has computed dρ/dt already.
        with_flag!(!s.staggered, DENSITY, {
            with_flag!(s.shifting.is_some(), SHIFT, {
                match (strain, visc_form) {
                    (true, _) => passes::mixed::rate_pass_mixed::<
                        K,
                        StressTensor,
                        W,
                        true,
                        SHIFT,
                        DENSITY,
                        true,
                    >(k, s, nb, fluid, vol, sg, own, b, sums),
                    (false, Viscous::StressTensor) => {
                        passes::mixed::rate_pass_mixed::<
                            K,
                            StressTensor,
                            W,
                            false,
                            SHIFT,
                            DENSITY,
                            true,
                        >(k, s, nb, fluid, vol, sg, own, b, sums)
                    }
                    _ => {
                        passes::mixed::rate_pass_mixed::<K, Inviscid, W, false, SHIFT, DENSITY, true>(
                            k, s, nb, fluid, vol, sg, own, b, sums,
                        )
                    }
                }
            });
        });
        false
    } else {
        match (strain, fused, visc_form) {
            (true, false, _) => rate_pass!(StressTensor, true, false),
            (true, true, _) => rate_pass!(StressTensor, true, true),
            (false, _, Viscous::Morris) => rate_pass!(Morris, false, true),
            (false, _, Viscous::StressTensor) => rate_pass!(StressTensor, false, true),
            (false, _, Viscous::Inviscid) => rate_pass!(Inviscid, false, true),
        }
    };
    bf.masks_valid = !fused && masks_valid;
    if !fused {
        passes::density::update_stress(fluid, &mut bf.sigma);
        if s.tensile_control {
            passes::density::own_stress(fluid, &bf.sigma, &mut bf.sigma_own);
        }
    }
    lap(&mut t, &mut phases.density_strain);
    with_viscous!(visc_form, V, {
        forces::<K, V, W>(s, k, nb, fluid, boundary, bf, reactions, phases)
    });
    if let Some(tp) = s.transport {
        let mut t = Instant::now();
        let (f, b, v) = (&mut *fluid, &*boundary, &bf.volume);
        if tp.anti_clumping > 0.0 {
            passes::transport::transport_pass::<K, W, true>(k, tp, s.dx, nb, f, v, b);
        } else {
            passes::transport::transport_pass::<K, W, false>(k, tp, s.dx, nb, f, v, b);
        }
        lap(&mut t, &mut phases.corrections);
    }
}

/// The staggered integrator's density rate ([`crate::integrator`]): `fluid.drho` at the
/// current positions, velocities and densities. A mixed plan computes it alone (the mixed
/// pass without `FORCES`); any other plan by a whole evaluation, whose other rates the
/// step's evaluation then overwrites.
pub fn density_rate(s: &Scheme, ev: Evaluation<'_>) {
    with_kernel_and_wall!(s, K, W, density_rate_with::<K, W>(s, ev))
}

/// [`density_rate`] for kernel `K` and wall model `W`.
fn density_rate_with<K: Kernel, W: WallModel>(s: &Scheme, ev: Evaluation<'_>) {
    if !s.mixed {
        return evaluate_with::<K, W>(s, ev);
    }
    let k = K::new(s.h);
    let Evaluation {
        nb,
        fluid,
        boundary,
        buffers: bf,
        phases,
        ..
    } = ev;
    let mut t = Instant::now();
    passes::density::update_pressure_volume_and_stress(
        &s.eos,
        fluid,
        &mut bf.volume,
        &mut bf.sigma,
    );
    // The dummy walls' density is the last evaluation's, extrapolated from this `ρ_n`: the
    // time level of the fluid's own, so the update needs no extrapolation of its own. A
    // moving wall's particles are where it is now, with its velocity now.
    let (vol, sg, b) = (&bf.volume, &bf.sigma, &*boundary);
    passes::mixed::rate_pass_mixed::<K, Inviscid, W, false, false, true, false>(
        k,
        s,
        nb,
        fluid,
        vol,
        sg,
        sg,
        b,
        &mut bf.concentration,
    );
    lap(&mut t, &mut phases.density_strain);
}

/// The force pass (unless [`Scheme::fused`] into the rate pass), the energy pass and the
/// reactions on the boundary particles, for viscous form `V` (the reactions use the very
/// pair terms of the force pass).
#[allow(clippy::too_many_arguments)]
fn forces<K: Kernel, V: ViscousForm, W: WallModel>(
    s: &Scheme,
    k: K,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    boundary: &Boundary,
    bf: &PassBuffers,
    reactions: Option<(&mut Vec<Vec2>, bool)>,
    phases: &mut PhaseTimes,
) {
    let (sg, own) = (&bf.sigma, own_stress(s, &bf.sigma, &bf.sigma_own));
    // The rate pass's hits, when they all fitted their masks.
    let masks = bf.masks_valid.then_some(&bf.masks[..]);
    let kgc = !fluid.grad_corr.is_empty();
    let mut t = Instant::now();
    if !s.fused() {
        with_flag!(kgc, KGC, {
            passes::forces::force_pass::<K, V, W, KGC>(k, s, nb, fluid, sg, own, boundary, masks)
        });
        lap(&mut t, &mut phases.forces);
    }
    // The viscous stress the forces used, when it is not the fluid's own.
    let lagged_tau = (!bf.tau_used.is_empty()).then_some(&bf.tau_used[..]);
    if let Some(e) = &s.energy {
        with_flag!(kgc, KGC, {
            passes::energy::energy_pass::<K, V, W, KGC>(k, e, nb, fluid, sg, lagged_tau, boundary)
        });
        lap(&mut t, &mut phases.energy);
    }
    if let Some((out, bodies_only)) = reactions {
        with_flag!(kgc, KGC, {
            boundary::reactions::boundary_reactions::<K, V, W, KGC>(
                k,
                s,
                nb,
                fluid,
                own,
                lagged_tau,
                boundary,
                bodies_only,
                out,
            )
        });
        lap(&mut t, &mut phases.boundaries);
    }
}

/// Shepard or MLS density re-initialisation of the plan's method into `out`.
pub fn reinitialise_density(s: &Scheme, nb: Neighbours<'_>, fluid: &Fluid, out: &mut Vec<f64>) {
    let Some((method, _)) = s.reinit else {
        return;
    };
    with_kernel!(s.kernel, K, {
        passes::corrections::reinitialise_density(K::new(s.h), nb, fluid, method, out)
    });
}

/// What moves the particles in [`shift`].
#[derive(Debug, Clone, Copy)]
pub enum Shift {
    /// The flow's particle shifting over a step `dt`.
    Flow {
        /// The shifting coefficient `A`.
        coefficient: f64,
        /// The step.
        dt: f64,
    },
    /// One packing iteration of the settling phase.
    Packing,
}

/// The shift of every fluid particle of kind `kind` into `buffers.shift`, after an
/// evaluation (a mixed plan's flow shift takes that evaluation's `buffers.concentration`).
pub fn shift(
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &Boundary,
    kind: Shift,
    buffers: &mut PassBuffers,
) {
    let out = &mut buffers.shift;
    let (h, vel) = (s.h, &fluid.vel);
    // U = own · |v_i| + fixed: the particle's speed (Lind) or the reference speed (Sun).
    let (own, fixed) = s.shifting_speed.map_or((1.0, 0.0), |u| (0.0, u));
    with_kernel_and_wall!(s, K, W, {
        let k = K::new(h);
        match kind {
            Shift::Flow { coefficient, dt } => {
                let flow = |i: usize, g, d| {
                    let u = own * vel[i].norm() + fixed;
                    shifting::shift(coefficient, h, u, dt, g, d)
                };
                // The flow's shift runs after the final kick, on the evaluation's cell
                // order, in the rates' precision.
                if s.mixed {
                    let sums = &buffers.concentration;
                    passes::shifting::shifting_from_sums::<K, W>(
                        k, s, nb, fluid, boundary, sums, out, flow,
                    )
                } else {
                    passes::shifting::shifting_pass::<K, W>(k, s, nb, fluid, boundary, out, flow)
                }
            }
            Shift::Packing => passes::shifting::shifting_pass::<K, W>(
                k,
                s,
                nb,
                fluid,
                boundary,
                out,
                |_, g, d| shifting::packing_shift(h, g, d),
            ),
        }
    });
}

/// Calls `f` with the plan's kernel (for the passes outside a step: interpolation).
pub fn with_kernel<R>(s: &Scheme, f: impl KernelFn<R>) -> R {
    with_kernel!(s.kernel, K, f.call(K::new(s.h)))
}

/// A function generic over the kernel, for [`with_kernel`].
pub trait KernelFn<R> {
    /// Calls the function with kernel `k`.
    fn call<K: Kernel>(self, k: K) -> R;
}
