//! Coupling of the fluid with rigid bodies, behind a small interface so that fluid-only
//! cases never touch rapier.
//!
//! Each step the time loop asks the coupling to advance its bodies (`step`), to place the
//! bodies' boundary particles at their new poses and velocities (`update_boundaries`), and,
//! after the force pass, hands it the fluid's reaction on every boundary particle
//! (`transmit_forces`). [`NoBodies`] is the fluid-only version; [`rapier::RapierCoupling`]
//! the rapier one.

pub mod motion;
pub mod rapier;

use crate::math::Vec2;
use crate::particles::Boundary;
pub use motion::Kinematics;

/// Where a moving wall is now: its frame (the world at t = 0) carried by its motion.
#[derive(Debug, Clone, Copy)]
pub struct WallFrame {
    /// Index of the wall among the boundary's owners.
    pub owner: u32,
    /// The frame's origin, angle and their rates.
    pub state: Kinematics,
    /// Cosine and sine of the angle.
    cos_sin: (f64, f64),
}

impl WallFrame {
    /// The frame of wall `owner` in state `state`.
    pub fn new(owner: u32, state: Kinematics) -> Self {
        let (s, c) = libm::sincos(state.angle);
        Self {
            owner,
            state,
            cos_sin: (c, s),
        }
    }

    /// The frame's axes turned into the world: `R q`.
    pub fn rotate(&self, q: Vec2) -> Vec2 {
        let (c, s) = self.cos_sin;
        Vec2::new(c * q.x - s * q.y, s * q.x + c * q.y)
    }

    /// The world's vector `v` in the frame's axes: `Rᵀ v`.
    pub fn unrotate(&self, v: Vec2) -> Vec2 {
        let (c, s) = self.cos_sin;
        Vec2::new(c * v.x + s * v.y, -s * v.x + c * v.y)
    }

    /// Where the frame's point `q` is in the world.
    pub fn to_world(&self, q: Vec2) -> Vec2 {
        self.state.origin + self.rotate(q)
    }

    /// The world's point `p` in the frame.
    pub fn to_local(&self, p: Vec2) -> Vec2 {
        self.unrotate(p - self.state.origin)
    }

    /// The acceleration of the wall's material at the world's point `p` (m/s²).
    pub fn acceleration_at(&self, p: Vec2) -> Vec2 {
        let r = p - self.state.origin;
        let k = &self.state;
        k.acceleration + k.angular_acceleration * Vec2::new(-r.y, r.x)
            - k.angular_velocity * k.angular_velocity * r
    }

    /// The velocity of the wall's material at the world's point `p` (m/s).
    pub fn velocity_at(&self, p: Vec2) -> Vec2 {
        let r = p - self.state.origin;
        self.state.velocity + self.state.angular_velocity * Vec2::new(-r.y, r.x)
    }
}

/// The state of one body, for output.
#[derive(Debug, Clone)]
pub struct BodyState {
    /// Name in the case.
    pub name: String,
    /// Position of the body frame (m).
    pub position: Vec2,
    /// Angle (rad).
    pub angle: f64,
    /// Velocity (m/s).
    pub velocity: Vec2,
    /// Angular velocity (rad/s).
    pub angular_velocity: f64,
    /// Force of the fluid alone (N/m).
    pub fluid_force: Vec2,
    /// Torque of the fluid about the centre of mass (N·m/m).
    pub fluid_torque: f64,
    /// The load a driving program applies on top of the fluid's
    /// ([`Coupling::set_applied_load`]): force (N/m) and torque about the centre of mass
    /// (N·m/m).
    pub applied: (Vec2, f64),
    /// Mass per unit depth (kg/m), rapier's from the body's density and shape.
    pub mass: f64,
    /// Moment of inertia about the centre of mass (kg·m²/m).
    pub inertia: f64,
    /// Centre of mass (m).
    pub centre_of_mass: Vec2,
    /// Index of the body's boundary particles' owner.
    pub owner: u32,
}

/// What the time loop asks of the rigid bodies.
pub trait Coupling: Send {
    /// Moves body boundary particles to the bodies' current poses and velocities.
    /// Returns true when any boundary particle moved (the boundary grid is then rebuilt).
    fn update_boundaries(&mut self, boundary: &mut Boundary) -> bool;
    /// Whether the fluid's reaction on boundary particles is needed.
    fn needs_reactions(&self) -> bool;
    /// Receives the fluid's force on every boundary particle (zero on the walls' particles
    /// unless `Simulation::compute_reactions` is set: it reads only the bodies').
    fn transmit_forces(&mut self, reactions: &[Vec2], boundary: &Boundary);
    /// Advances the bodies by `dt` with the last fluid forces.
    fn step(&mut self, dt: f64);
    /// The bodies' states.
    fn bodies(&self) -> Vec<BodyState>;
    /// Each body's frame origin (m) and angle (rad), in case-file order, into `out` (one
    /// slot a body): what the health monitor places the solids at, without allocating.
    fn poses(&self, out: &mut [(Vec2, f64)]);
    /// Each body's fluid force and torque (about its centre of mass) of the last
    /// [`Coupling::transmit_forces`], in case-file order, into `out` (one slot a body).
    fn fluid_loads(&self, out: &mut [(Vec2, f64)]);
    /// Sets the load (force in N/m, torque about the centre of mass in N·m/m) that
    /// body `body` (case-file order) takes on top of the fluid's over every following step,
    /// until set again: a driving program's own spring, damper or power take-off. False
    /// when there is no such body or it is not dynamic (a load cannot move it).
    fn set_applied_load(&mut self, body: usize, load: (Vec2, f64)) -> bool;
    /// The moving walls' frames now, in case order, into `out` (cleared first).
    fn wall_frames(&self, out: &mut Vec<WallFrame>);
    /// Resets the coupling's clock (after settling), and puts the moving walls in their
    /// state at `t`, their velocity with them.
    fn set_time(&mut self, t: f64);
    /// The bodies' whole state, encoded for a checkpoint (empty without bodies).
    fn save(&self) -> Vec<u8>;
    /// Restores a state from [`Coupling::save`] of the same case.
    fn restore(&mut self, state: &[u8]) -> Result<(), String>;
}

/// No rigid bodies and no moving walls.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoBodies;

impl Coupling for NoBodies {
    fn update_boundaries(&mut self, _boundary: &mut Boundary) -> bool {
        false
    }
    fn needs_reactions(&self) -> bool {
        false
    }
    fn transmit_forces(&mut self, _reactions: &[Vec2], _boundary: &Boundary) {}
    fn step(&mut self, _dt: f64) {}
    fn bodies(&self) -> Vec<BodyState> {
        Vec::new()
    }
    fn poses(&self, _out: &mut [(Vec2, f64)]) {}
    fn fluid_loads(&self, _out: &mut [(Vec2, f64)]) {}
    fn set_applied_load(&mut self, _body: usize, _load: (Vec2, f64)) -> bool {
        false
    }
    fn wall_frames(&self, out: &mut Vec<WallFrame>) {
        out.clear();
    }
    fn set_time(&mut self, _t: f64) {}
    fn save(&self) -> Vec<u8> {
        Vec::new()
    }
    fn restore(&mut self, state: &[u8]) -> Result<(), String> {
        if state.is_empty() {
            Ok(())
        } else {
            Err("it holds bodies, the case has none".into())
        }
    }
}
