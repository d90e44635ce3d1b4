//! Rigid bodies moved by rapier, with the fluid's forces.
//!
//! Coupling order within one fluid step `n → n+1` (explicit, staggered):
//! 1. the fluid drifts to `x_{n+1}`;
//! 2. rapier advances the bodies by the same `dt` under gravity, contacts, joints and the
//!    fluid force `F_n` of the previous evaluation (held constant over the step);
//! 3. the body boundary particles are placed at the new poses with the rigid velocity
//!    `v + ω × r` (`update_boundaries`), and the fluid rates are evaluated;
//! 4. each body boundary particle gathers its reaction `-Σ_i m_i B_ik n_k` from its fluid
//!    neighbours; the reactions are summed per body in storage order (which depends on
//!    positions only, so the sum is the same for any thread count), with torques about the
//!    centre of mass (`transmit_forces`).
//!
//! The fluid force depends on positions only (the repulsive force), not on accelerations,
//! so the explicit scheme has no added-mass instability for the body-to-fluid density
//! ratios of floating and sinking bodies (≳ 0.3); its error is first order in `dt`, which is
//! the acoustic step and thus far below the bodies' time scales.

use super::motion::{Kinematics, Motion};
use super::{BodyState, Coupling, WallFrame};
use crate::case::{BodyGeometry, MovingWall, WallGeometry};
use crate::case::{BodyKind, Case, Dof, JointSpec};
use crate::math::{Vec2, from_parry, to_parry};
use crate::particles::{Boundary, OwnerKind};
use rapier2d_f64::prelude::*;

/// Translation, rotation (cos, sin), linear and angular velocity, centre of mass.
type PoseState = (Vec2, (f64, f64), Vec2, f64, Vec2);

struct Body {
    name: String,
    handle: RigidBodyHandle,
    owner: u32,
    kind: BodyKind,
    /// The law a kinematic body moves by ([`crate::case::BodySpec::prescribed_motion`]).
    motion: Option<Motion>,
    pose0: (Vec2, f64),
    force: Vec2,
    torque: f64,
    /// The driving program's load, on top of the fluid's ([`Coupling::set_applied_load`]).
    applied: (Vec2, f64),
}

/// A wall that moves: a kinematic body for rapier, whose state comes from its motion in
/// closed form (exact velocities and accelerations for the walls' conditions).
struct Wall {
    wall: MovingWall,
    handle: RigidBodyHandle,
}

/// The rapier world and the fluid-side bookkeeping of each body and moving wall.
pub struct RapierCoupling {
    world: PhysicsWorld,
    bodies: Vec<Body>,
    walls: Vec<Wall>,
    /// Owner index → index into `bodies`.
    body_of_owner: Vec<Option<usize>>,
    /// Whether each owner moves (a body or a moving wall).
    moves: Vec<bool>,
    /// Per owner: translation, rotation (cos, sin), linear and angular velocity, COM.
    poses: Vec<PoseState>,
    /// Per owner: linear and angular acceleration over the last step.
    accelerations: Vec<(Vec2, f64)>,
    /// `poses` before the current step.
    poses_before: Vec<PoseState>,
    time: f64,
}

fn v2(v: Vec2) -> Vector {
    to_parry(v)
}

impl RapierCoupling {
    /// Builds the rapier world: the fixed walls as fixed colliders, each moving wall as a
    /// kinematic body, each body with its collider, mass, locks and initial velocity, and
    /// the joints.
    pub fn new(
        case: &Case,
        walls: &[WallGeometry],
        geometry: &[BodyGeometry],
        boundary: &Boundary,
    ) -> Self {
        let mut world = PhysicsWorld {
            gravity: Vector::new(case.gravity[0], case.gravity[1]),
            ..Default::default()
        };
        let ground = world.bodies.insert(RigidBodyBuilder::fixed().build());
        let moving = case.moving_walls(walls);
        let mut moving_walls = Vec::new();
        for w in walls.iter().filter(|w| !w.settling_only) {
            let (shape, pose) = w.collider();
            let c = ColliderBuilder::new(shape)
                .position(pose)
                .friction(0.5)
                .build();
            let parent = match moving.iter().find(|m| m.name == w.name) {
                Some(m) => {
                    // The wall's frame is the world at t = 0: the body starts at the origin.
                    let handle = world.bodies.insert(
                        RigidBodyBuilder::kinematic_position_based()
                            .can_sleep(false)
                            .build(),
                    );
                    moving_walls.push(Wall {
                        wall: m.clone(),
                        handle,
                    });
                    handle
                }
                None => ground,
            };
            world
                .colliders
                .insert_with_parent(c, parent, &mut world.bodies);
        }
        let mut bodies = Vec::new();
        let mut body_of_owner = vec![None; boundary.owners.len()];
        for g in geometry {
            let spec = &case.bodies[&g.name];
            let mut rb = match spec.kind {
                BodyKind::Dynamic => RigidBodyBuilder::dynamic(),
                BodyKind::Kinematic => RigidBodyBuilder::kinematic_position_based(),
                BodyKind::Fixed => RigidBodyBuilder::fixed(),
            }
            .pose(g.pose)
            .linvel(Vector::new(spec.velocity[0], spec.velocity[1]))
            .angvel(spec.angular_velocity)
            .can_sleep(false);
            let mut locks = LockedAxes::empty();
            for d in &spec.locked {
                locks |= match d {
                    Dof::X => LockedAxes::TRANSLATION_LOCKED_X,
                    Dof::Y => LockedAxes::TRANSLATION_LOCKED_Y,
                    Dof::Rotation => LockedAxes::ROTATION_LOCKED,
                };
            }
            rb = rb.locked_axes(locks);
            let handle = world.bodies.insert(rb.build());
            let mut c = ColliderBuilder::new(g.shape.clone())
                .friction(spec.friction)
                .restitution(spec.restitution);
            c = match (spec.density, spec.mass) {
                (Some(d), _) => c.density(d),
                (None, Some(m)) => c.mass(m),
                (None, None) => c.density(1.0),
            };
            world
                .colliders
                .insert_with_parent(c.build(), handle, &mut world.bodies);
            let owner = boundary
                .owners
                .iter()
                .position(|o| o.kind == OwnerKind::Body && o.name == g.name)
                .expect("every body has boundary particles") as u32;
            body_of_owner[owner as usize] = Some(bodies.len());
            bodies.push(Body {
                name: g.name.clone(),
                handle,
                owner,
                kind: spec.kind,
                motion: spec.prescribed_motion().map(|m| {
                    let level = case.water_in_front(&g.name).map_or(0.0, |w| w.top);
                    Motion::new(m, case.g(), level)
                }),
                pose0: (from_parry(g.pose.translation), spec.angle),
                force: Vec2::zeros(),
                torque: 0.0,
                applied: (Vec2::zeros(), 0.0),
            });
        }
        let handle_of = |name: &Option<String>| {
            name.as_ref()
                .map(|n| {
                    bodies
                        .iter()
                        .find(|b| &b.name == n)
                        .expect("validated joint")
                        .handle
                })
                .unwrap_or(ground)
        };
        for j in case.joints.values() {
            let (body1, body2, anchor) = match j {
                JointSpec::Revolute {
                    body1,
                    body2,
                    anchor,
                    ..
                }
                | JointSpec::Prismatic {
                    body1,
                    body2,
                    anchor,
                    ..
                } => (
                    Some(body1.clone()),
                    body2.clone(),
                    Vec2::new(anchor[0], anchor[1]),
                ),
            };
            // body2 (or the world) is the reference: the joint angle is body1's rotation relative to it.
            let (h1, h2) = (handle_of(&body2), handle_of(&body1));
            let local = |h: RigidBodyHandle| {
                world.bodies[h]
                    .position()
                    .inverse_transform_point(v2(anchor))
            };
            let (a1, a2) = (local(h1), local(h2));
            let joint: GenericJoint = match j {
                JointSpec::Revolute { limits, .. } => {
                    let mut b = RevoluteJointBuilder::new()
                        .local_anchor1(a1)
                        .local_anchor2(a2);
                    if let Some(l) = limits {
                        b = b.limits(*l);
                    }
                    b.build().into()
                }
                JointSpec::Prismatic { axis, limits, .. } => {
                    let axis_world = Vector::new(axis[0], axis[1]).normalize();
                    let axis1 = world.bodies[h1]
                        .position()
                        .rotation
                        .inverse_transform_vector(axis_world);
                    let mut b = PrismaticJointBuilder::new(axis1)
                        .local_anchor1(a1)
                        .local_anchor2(a2);
                    if let Some(l) = limits {
                        b = b.limits(*l);
                    }
                    b.build().into()
                }
            };
            world.impulse_joints.insert(h1, h2, joint, true);
        }
        let mut moves: Vec<bool> = body_of_owner.iter().map(Option::is_some).collect();
        for w in &moving_walls {
            moves[w.wall.owner as usize] = true;
        }
        let mut c = Self {
            world,
            bodies,
            walls: moving_walls,
            body_of_owner,
            moves,
            poses: vec![
                (Vec2::zeros(), (1.0, 0.0), Vec2::zeros(), 0.0, Vec2::zeros());
                boundary.owners.len()
            ],
            accelerations: vec![(Vec2::zeros(), 0.0); boundary.owners.len()],
            poses_before: Vec::new(),
            time: 0.0,
        };
        c.refresh_poses();
        // Before a settling phase the walls stand still; it ends with `set_time(0)`.
        c.place_walls(0.0, case.settling.is_none());
        c
    }

    /// Puts every moving wall in its state at `t` (at rest there without `moving`).
    fn place_walls(&mut self, t: f64, moving: bool) {
        for w in &self.walls {
            let mut k = w.wall.motion.kinematics(t, (Vec2::zeros(), 0.0));
            if !moving {
                k = Kinematics {
                    velocity: Vec2::zeros(),
                    angular_velocity: 0.0,
                    acceleration: Vec2::zeros(),
                    angular_acceleration: 0.0,
                    ..k
                };
            }
            let o = w.wall.owner as usize;
            let (s, c) = libm::sincos(k.angle);
            // The rigid velocity is taken about the frame's origin.
            self.poses[o] = (k.origin, (c, s), k.velocity, k.angular_velocity, k.origin);
            self.accelerations[o] = (k.acceleration, k.angular_acceleration);
        }
    }

    fn refresh_poses(&mut self) {
        for b in &self.bodies {
            let rb = &self.world.bodies[b.handle];
            let p = rb.position();
            self.poses[b.owner as usize] = (
                from_parry(p.translation),
                (p.rotation.cos(), p.rotation.sin()),
                from_parry(rb.linvel()),
                rb.angvel(),
                from_parry(rb.center_of_mass()),
            );
        }
    }
}

impl Coupling for RapierCoupling {
    fn update_boundaries(&mut self, boundary: &mut Boundary) -> bool {
        use rayon::prelude::*;
        let poses = &self.poses;
        let moves = &self.moves;
        let accelerations = &self.accelerations;
        let Boundary {
            pos,
            normal,
            vel,
            acc,
            owner,
            local,
            local_normal,
            ..
        } = boundary;
        pos.par_iter_mut()
            .zip(normal.par_iter_mut())
            .zip(vel.par_iter_mut())
            .zip(acc.par_iter_mut())
            .enumerate()
            .for_each(|(k, (((p, n), v), a))| {
                let o = owner[k] as usize;
                if !moves[o] {
                    return;
                }
                let (t, (c, s), lin, ang, com) = poses[o];
                let rot = |q: Vec2| Vec2::new(c * q.x - s * q.y, s * q.x + c * q.y);
                *p = t + rot(local[k]);
                *n = rot(local_normal[k]);
                let r = *p - com;
                *v = lin + ang * Vec2::new(-r.y, r.x);
                let (lin_acc, ang_acc) = accelerations[o];
                *a = lin_acc + ang_acc * Vec2::new(-r.y, r.x) - ang * ang * r;
            });
        true
    }

    fn transmit_forces(&mut self, reactions: &[Vec2], boundary: &Boundary) {
        for b in &mut self.bodies {
            b.force = Vec2::zeros();
            b.torque = 0.0;
        }
        for (k, r) in reactions.iter().enumerate() {
            if let Some(bi) = self.body_of_owner[boundary.owner[k] as usize] {
                let b = &mut self.bodies[bi];
                let com = self.poses[b.owner as usize].4;
                let arm = boundary.pos[k] - com;
                b.force += r;
                b.torque += arm.x * r.y - arm.y * r.x;
            }
        }
    }

    fn step(&mut self, dt: f64) {
        self.world.integration_parameters.dt = dt;
        let t_next = self.time + dt;
        for b in &self.bodies {
            let rb = &mut self.world.bodies[b.handle];
            match b.kind {
                BodyKind::Dynamic => {
                    rb.reset_forces(true);
                    rb.reset_torques(true);
                    rb.add_force(v2(b.force + b.applied.0), true);
                    rb.add_torque(b.torque + b.applied.1, true);
                }
                BodyKind::Kinematic => {
                    if let Some(m) = &b.motion {
                        let (p, a) = m.pose(t_next, b.pose0);
                        rb.set_next_kinematic_position(Pose::new(v2(p), a));
                    }
                }
                BodyKind::Fixed => {}
            }
        }
        for w in &self.walls {
            let k = w.wall.motion.kinematics(t_next, (Vec2::zeros(), 0.0));
            self.world.bodies[w.handle]
                .set_next_kinematic_position(Pose::new(v2(k.origin), k.angle));
        }
        // The velocities before the step, in a buffer kept between steps (no allocation).
        self.poses_before.clone_from(&self.poses);
        // Moving walls alone need no rapier step: their poses are their motions'.
        if !self.bodies.is_empty() {
            self.world.step();
        }
        self.time = t_next;
        self.refresh_poses();
        self.place_walls(t_next, true);
        for b in &self.bodies {
            let (_, _, v0, w0, _) = self.poses_before[b.owner as usize];
            let (_, _, v1, w1, _) = self.poses[b.owner as usize];
            self.accelerations[b.owner as usize] = ((v1 - v0) / dt, (w1 - w0) / dt);
        }
    }

    fn needs_reactions(&self) -> bool {
        true
    }

    fn bodies(&self) -> Vec<BodyState> {
        self.bodies
            .iter()
            .map(|b| {
                let rb = &self.world.bodies[b.handle];
                BodyState {
                    name: b.name.clone(),
                    position: from_parry(rb.translation()),
                    angle: rb.rotation().angle(),
                    velocity: from_parry(rb.linvel()),
                    angular_velocity: rb.angvel(),
                    fluid_force: b.force,
                    fluid_torque: b.torque,
                    applied: b.applied,
                    mass: rb.mass(),
                    inertia: rb.mass_properties().local_mprops.principal_inertia(),
                    centre_of_mass: from_parry(rb.center_of_mass()),
                    owner: b.owner,
                }
            })
            .collect()
    }

    fn poses(&self, out: &mut [(Vec2, f64)]) {
        for (b, slot) in self.bodies.iter().zip(out) {
            let rb = &self.world.bodies[b.handle];
            *slot = (from_parry(rb.translation()), rb.rotation().angle());
        }
    }

    fn fluid_loads(&self, out: &mut [(Vec2, f64)]) {
        for (b, slot) in self.bodies.iter().zip(out) {
            *slot = (b.force, b.torque);
        }
    }

    fn set_applied_load(&mut self, body: usize, load: (Vec2, f64)) -> bool {
        match self.bodies.get_mut(body) {
            Some(b) if b.kind == BodyKind::Dynamic => {
                b.applied = load;
                true
            }
            _ => false,
        }
    }

    fn wall_frames(&self, out: &mut Vec<WallFrame>) {
        out.clear();
        for w in &self.walls {
            let o = w.wall.owner as usize;
            let (origin, (c, s), velocity, angular_velocity, _) = self.poses[o];
            let (acceleration, angular_acceleration) = self.accelerations[o];
            let state = Kinematics {
                origin,
                angle: libm::atan2(s, c),
                velocity,
                angular_velocity,
                acceleration,
                angular_acceleration,
            };
            out.push(WallFrame::new(w.wall.owner, state));
        }
    }

    fn set_time(&mut self, t: f64) {
        self.time = t;
        self.place_walls(t, true);
    }

    fn save(&self) -> Vec<u8> {
        let forces: Vec<(Vec2, f64)> = self.bodies.iter().map(|b| (b.force, b.torque)).collect();
        let applied: Vec<(Vec2, f64)> = self.bodies.iter().map(|b| b.applied).collect();
        let state = (
            &self.world,
            forces,
            &self.poses,
            &self.accelerations,
            &self.poses_before,
            self.time,
            applied,
        );
        postcard::to_stdvec(&state).expect("the rapier world serialises")
    }

    fn restore(&mut self, state: &[u8]) -> Result<(), String> {
        let (world, forces, poses, accelerations, poses_before, time, applied): Saved =
            postcard::from_bytes(state).map_err(|e| format!("its bodies do not decode ({e})"))?;
        if forces.len() != self.bodies.len() || poses.len() != self.poses.len() {
            return Err(format!(
                "it holds {} bodies, the case has {}",
                forces.len(),
                self.bodies.len()
            ));
        }
        // The solver's and the CCD's workspaces are not part of rapier's serialised world;
        // they are rebuilt by every step.
        self.world = world;
        for ((b, (f, t)), a) in self.bodies.iter_mut().zip(forces).zip(applied) {
            b.force = f;
            b.torque = t;
            b.applied = a;
        }
        self.poses = poses;
        self.accelerations = accelerations;
        self.poses_before = poses_before;
        self.time = time;
        Ok(())
    }
}

/// The bodies' state in a checkpoint, in the order [`RapierCoupling::save`] writes it.
type Saved = (
    PhysicsWorld,
    Vec<(Vec2, f64)>,
    Vec<PoseState>,
    Vec<(Vec2, f64)>,
    Vec<PoseState>,
    f64,
    Vec<(Vec2, f64)>,
);
