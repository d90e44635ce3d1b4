//! The boundary particles of walls and bodies, and their owners. Their reorder is in
//! `reorder.rs`.

use super::reorder::BoundaryScratch;
use crate::math::Vec2;

/// Boundary particles of walls and bodies: either one line of repulsive particles spaced
/// `Δp = dx/2` (Monaghan & Kos 1999, the paper's model) or a few layers of dummy particles
/// spaced `dx` inside the solid (Adami et al. 2012).
///
/// A boundary particle knows its owner, its outward (fluid-side) unit normal and its velocity,
/// so the same force loop serves fixed walls and moving bodies.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Boundary {
    /// Position (m).
    pub pos: Vec<Vec2>,
    /// Unit normal pointing into the fluid.
    pub normal: Vec<Vec2>,
    /// Velocity of the wall material at the particle (m/s).
    pub vel: Vec<Vec2>,
    /// Index into [`Boundary::owners`].
    pub owner: Vec<u32>,
    /// Position in the owner's frame (a body's frame; the world for walls).
    pub local: Vec<Vec2>,
    /// Normal in the owner's frame.
    pub local_normal: Vec<Vec2>,
    /// Acceleration of the wall material (m/s²), for the Adami pressure extrapolation.
    pub acc: Vec<Vec2>,
    /// Extrapolated pressure (Pa), dummy-particle walls only.
    pub pressure: Vec<f64>,
    /// Density from the extrapolated pressure (kg/m³), dummy-particle walls only.
    pub rho: Vec<f64>,
    /// Mass (kg/m), dummy-particle walls only (`ρ0 dx²`).
    pub mass: Vec<f64>,
    /// The velocity a no-slip dummy particle shows the viscous terms, `2 v_w - ṽ_w`, with
    /// `ṽ_w` the fluid velocity interpolated at it (Adami et al. 2012 Eqs. 22–23).
    pub vel_ghost: Vec<Vec2>,
    /// 1 on a no-slip wall, 0 on a free-slip one: the weight of the particle in the
    /// viscous sums (data, so the pair loops do not branch on the wall condition).
    pub no_slip: Vec<f64>,
    /// Wall temperature, where the wall's temperature is prescribed: the wall's field at
    /// the particle's `surface` point.
    pub temp: Vec<f64>,
    /// The point of the wall surface nearest the particle (fixed walls; the particle's own
    /// position for bodies), where a wall temperature field is evaluated.
    pub surface: Vec<Vec2>,
    /// The temperature a heated dummy particle shows the conduction sum, `2 T_w - T̃_w`,
    /// with `T̃_w` the fluid temperature interpolated at it: the mirror of the fluid across
    /// the surface, so that the wall temperature holds at the surface itself.
    pub temp_ghost: Vec<f64>,
    /// 1 where the wall's temperature is prescribed, 0 on an adiabatic wall: the weight of
    /// the particle in the conduction sum.
    pub thermal: Vec<f64>,
    /// Walls and bodies, in case-file order.
    pub owners: Vec<Owner>,
    /// Spacing `Δp` between boundary particles (m).
    pub spacing: f64,
    /// Reused buffers of [`Boundary::permute`].
    #[serde(skip)]
    pub(super) scratch: BoundaryScratch,
}

impl Boundary {
    /// Appends one particle.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        owner: u32,
        pos: Vec2,
        normal: Vec2,
        local: Vec2,
        local_normal: Vec2,
        rho0: f64,
        mass: f64,
    ) {
        self.acc.push(Vec2::zeros());
        self.vel_ghost.push(Vec2::zeros());
        self.no_slip.push(0.0);
        self.temp.push(0.0);
        self.surface.push(pos);
        self.temp_ghost.push(0.0);
        self.thermal.push(0.0);
        self.pressure.push(0.0);
        self.rho.push(rho0);
        self.mass.push(mass);
        self.pos.push(pos);
        self.normal.push(normal);
        self.vel.push(Vec2::zeros());
        self.owner.push(owner);
        self.local.push(local);
        self.local_normal.push(local_normal);
    }

    /// Number of boundary particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no boundary particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Whether particle `k` is part of its wall's volume: a dummy particle, not a massless
    /// surface particle (a face's own, there for the reactions). A sum weighted by the
    /// neighbour's mass leaves the surface particles out by itself; one that weights a wall
    /// particle by the fluid particle's own mass or volume (summation density's `m_i W`,
    /// the transport velocity's `V_i² + V_j²`) must ask.
    #[inline(always)]
    pub fn has_volume(&self, k: usize) -> bool {
        self.mass[k] > 0.0
    }

    /// Keeps only the particles whose owner satisfies `keep`.
    pub fn retain_owners(&mut self, keep: impl Fn(u32) -> bool) {
        let perm: Vec<u32> = (0..self.len() as u32)
            .filter(|&k| keep(self.owner[k as usize]))
            .collect();
        self.permute(&perm);
    }
}

/// What a boundary particle belongs to.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum OwnerKind {
    /// A fixed wall of the case (`walls.<name>`).
    Wall,
    /// A rigid body (`bodies.<name>`), moved by the coupling.
    Body,
}

/// One wall or body that owns boundary particles.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Owner {
    /// The name of the wall or body in the case file.
    pub name: String,
    /// Wall or body.
    pub kind: OwnerKind,
    /// Removed when the settling phase ends (a gate).
    pub settling_only: bool,
}
