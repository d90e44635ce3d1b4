//! The options that change what a pair term computes, as types: each pass is generic over
//! them, so that every combination the plan can select is compiled once and no option is
//! tested per pair. Their parameters come in one order everywhere: the kernel `K`, the
//! viscous form `V`, the wall model `W`, then the flags (`KGC`, then the pass's own).

use crate::boundary::BoundaryModel;

/// The viscous form of the momentum equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Viscous {
    /// Pressure (and artificial viscosity) only.
    Inviscid,
    /// The full stress tensor: `τ` from the rate pass enters `σ` (Eqs. 29, 35–36).
    StressTensor,
    /// Morris, Fox & Zhu (1997) laminar term.
    Morris,
}

/// A viscous form as a type parameter of the passes.
pub trait ViscousForm: Copy + Send + Sync + 'static {
    /// Which form.
    const FORM: Viscous;
    /// The stress tensor's `τ` enters the momentum equation.
    const STRESS: bool = matches!(Self::FORM, Viscous::StressTensor);
    /// The Morris term is added.
    const MORRIS: bool = matches!(Self::FORM, Viscous::Morris);
}

/// [`Viscous::Inviscid`].
#[derive(Debug, Clone, Copy)]
pub struct Inviscid;
/// [`Viscous::StressTensor`].
#[derive(Debug, Clone, Copy)]
pub struct StressTensor;
/// [`Viscous::Morris`].
#[derive(Debug, Clone, Copy)]
pub struct Morris;

impl ViscousForm for Inviscid {
    const FORM: Viscous = Viscous::Inviscid;
}
impl ViscousForm for StressTensor {
    const FORM: Viscous = Viscous::StressTensor;
}
impl ViscousForm for Morris {
    const FORM: Viscous = Viscous::Morris;
}

/// A wall model as a type parameter of the passes.
pub trait WallModel: Copy + Send + Sync + 'static {
    /// Which model.
    const MODEL: BoundaryModel;
    /// Dummy particles, which carry a state and enter the fluid's sums.
    const DUMMY: bool = matches!(Self::MODEL, BoundaryModel::Adami);
}

/// [`BoundaryModel::MonaghanKos`]: repulsive boundary particles.
#[derive(Debug, Clone, Copy)]
pub struct Repulsive;
/// [`BoundaryModel::Adami`]: dummy particles.
#[derive(Debug, Clone, Copy)]
pub struct Dummy;

impl WallModel for Repulsive {
    const MODEL: BoundaryModel = BoundaryModel::MonaghanKos;
}
impl WallModel for Dummy {
    const MODEL: BoundaryModel = BoundaryModel::Adami;
}
