//! The fluid particles: one `Vec` per field, indexed by particle, and the switches of the
//! optional fields. Their reorder is in `reorder.rs`.

use crate::math::{Mat2, Vec2};

/// Fluid particles and their per-step rates.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Fluid {
    /// Original particle number (stable across reorders).
    pub id: Vec<u32>,
    /// Position (m).
    pub pos: Vec<Vec2>,
    /// Velocity at the current evaluation (m/s): full-step value between steps.
    pub vel: Vec<Vec2>,
    /// Velocity after the first half kick (scratch of the integrator).
    pub vel_half: Vec<Vec2>,
    /// Density (kg/m³): full-step value between steps.
    pub rho: Vec<f64>,
    /// Density after the first half kick (scratch of the integrator).
    pub rho_half: Vec<f64>,
    /// Mass per unit depth (kg/m); constant.
    pub mass: Vec<f64>,
    /// Pressure from the equation of state (Pa).
    pub pressure: Vec<f64>,
    /// Acceleration `dv/dt` (m/s²).
    pub acc: Vec<Vec2>,
    /// Density rate `dρ/dt` (kg/m³/s).
    pub drho: Vec<f64>,
    /// XSPH velocity correction `ṽ - v` (m/s), Eq. 39; empty when XSPH is off.
    pub xsph: Vec<Vec2>,
    /// The background-pressure acceleration `ã` of the transport-velocity formulation
    /// (m/s²), from the last evaluation; empty when it is off.
    pub transport_acc: Vec<Vec2>,
    /// `δv = ṽ - v = (dt/2) ã` of the current step's drift (m/s), which the momentum
    /// equation's `A` term reads; empty when the formulation is off.
    pub transport_vel: Vec<Vec2>,
    /// The repulsive walls' strength of each particle (m²/s²), written by every
    /// evaluation before it is read ([`crate::passes::wall_strength`]); zero with the
    /// Monaghan–Kos force. Scratch: neither reordered nor kept in a checkpoint.
    #[serde(skip)]
    pub wall_strength: Vec<f64>,
    /// Viscous (deviatoric) stress `τ = μ ε̇` as (xx, yy, xy) (Pa), Eq. 36.
    pub tau: Vec<[f64; 3]>,
    /// Randles–Libersky kernel-gradient correction matrix `L_i`; empty when the correction
    /// is off (read through [`correction`](super::correction), which gives the identity
    /// then), which saves 64 bytes a particle with its reorder scratch.
    pub grad_corr: Vec<Mat2>,
    /// Temperature (°C or K, as the case gives it); empty without the energy equation.
    pub temp: Vec<f64>,
    /// Temperature after the first half kick (scratch of the integrator); empty without
    /// the energy equation.
    pub temp_half: Vec<f64>,
    /// Temperature rate `dT/dt = (dE/dt)/C_v` (Eqs. 31, 33); empty without the energy
    /// equation.
    pub dtemp: Vec<f64>,
}

impl Fluid {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Appends one particle at rest with the given density and mass.
    pub fn push(&mut self, pos: Vec2, vel: Vec2, rho: f64, mass: f64) {
        self.id.push(self.pos.len() as u32);
        self.pos.push(pos);
        self.vel.push(vel);
        self.vel_half.push(vel);
        self.rho.push(rho);
        self.rho_half.push(rho);
        self.mass.push(mass);
        self.pressure.push(0.0);
        self.acc.push(Vec2::zeros());
        self.drho.push(0.0);
        self.tau.push([0.0; 3]);
    }

    /// Switches the XSPH correction on (zero until the first rate pass).
    pub fn enable_xsph(&mut self) {
        self.xsph = vec![Vec2::zeros(); self.len()];
    }

    /// Switches the transport-velocity formulation on (no push until the first evaluation).
    pub fn enable_transport_velocity(&mut self) {
        self.transport_acc = vec![Vec2::zeros(); self.len()];
        self.transport_vel = vec![Vec2::zeros(); self.len()];
    }

    /// Switches the kernel-gradient correction on (`L_i = 1` until the first refresh).
    pub fn enable_gradient_correction(&mut self) {
        self.grad_corr = vec![Mat2::identity(); self.len()];
    }

    /// Switches the energy equation on, with the initial temperature of every particle.
    pub fn set_temperature(&mut self, temp: Vec<f64>) {
        assert_eq!(temp.len(), self.len());
        self.temp_half = temp.clone();
        self.dtemp = vec![0.0; temp.len()];
        self.temp = temp;
    }

    /// Approximate bytes of memory held per fluid particle (fields above plus grid and
    /// scratch), used to refuse runs that cannot fit in memory: the fields always stored,
    /// the stress and volume scratch, the cell and permutation indices and the reorder
    /// scratch, plus the fields of the options that are on (energy: three f64; the
    /// kernel-gradient correction: its matrix and reorder scratch; XSPH: a vector; the
    /// transport velocity: two).
    pub fn bytes_per_particle(
        energy: bool,
        gradient_correction: bool,
        xsph: bool,
        transport: bool,
    ) -> usize {
        // Fields, stress and volume buffers, the cell and permutation indices, the reorder's
        // own vector scratch (u32s, scalars and tensors are lent), and at most one of the
        // neighbour masks (12 B, two-pass schemes) and the lagged stress kept for dummy
        // walls (24 B).
        let always = (4 + 4 * 16 + 6 * 8 + 24) + (24 + 8) + (4 + 4) + 16 + 24;
        always
            + usize::from(energy) * 24
            + usize::from(gradient_correction) * 64
            + usize::from(xsph) * 16
            + usize::from(transport) * 32
    }
}
