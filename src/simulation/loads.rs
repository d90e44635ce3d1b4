//! The fluid's loads on each body and wall over an output interval: the impulse-averaged
//! force and moment `∫F dt / Δt` and the peak, beside the sample at the output time.
//!
//! Why: a wall impact or a slam lasts a few steps, far less than an output interval, so a
//! sample every output misses it or catches it by chance; a user reading the load a body
//! felt needs its mean and its peak over the interval. Each step adds the loads that acted
//! during it: the ones of the evaluation at its start, which the coupling applied over the
//! step (left-point rule), so `Σ mean Δt` over the intervals is the impulse the bodies
//! received from the fluid, to round-off.

use crate::coupling::WallFrame;
use crate::math::Vec2;
use crate::particles::Boundary;
use serde::{Deserialize, Serialize};

/// One body's or wall's load over the interval so far.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadWindow {
    /// `∫F dt` (N·s/m).
    pub impulse: [f64; 2],
    /// `∫M dt` (N·m·s/m).
    pub angular_impulse: f64,
    /// The interval's time so far (s).
    pub duration: f64,
    /// Each force component's value of largest magnitude (N/m), signed.
    pub peak_force: [f64; 2],
    /// The moment's value of largest magnitude (N·m/m), signed.
    pub peak_moment: f64,
}

/// The largest in magnitude of `a` and `b`, with its sign (`a` on a tie).
fn larger(a: f64, b: f64) -> f64 {
    if b.abs() > a.abs() { b } else { a }
}

impl LoadWindow {
    /// Adds the load `(force, moment)` acting over a step `dt`.
    pub fn add(&mut self, force: Vec2, moment: f64, dt: f64) {
        self.impulse[0] += force.x * dt;
        self.impulse[1] += force.y * dt;
        self.angular_impulse += moment * dt;
        self.duration += dt;
        self.peak_force = [
            larger(self.peak_force[0], force.x),
            larger(self.peak_force[1], force.y),
        ];
        self.peak_moment = larger(self.peak_moment, moment);
    }

    /// The impulse-averaged force and moment and the peaks; an empty interval (the first
    /// output, at t = 0) gives the sample `(force, moment)` for both.
    pub fn mean_and_peak(&self, force: Vec2, moment: f64) -> ((Vec2, f64), (Vec2, f64)) {
        if self.duration <= 0.0 {
            return ((force, moment), (force, moment));
        }
        let inv = 1.0 / self.duration;
        let mean = Vec2::new(self.impulse[0] * inv, self.impulse[1] * inv);
        let peak = Vec2::new(self.peak_force[0], self.peak_force[1]);
        ((mean, self.angular_impulse * inv), (peak, self.peak_moment))
    }
}

/// The windows of every body and every wall (in case order) since the last output.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Loads {
    /// One window a body.
    pub bodies: Vec<LoadWindow>,
    /// One window a wall (the settling-only gates' included, never written).
    pub walls: Vec<LoadWindow>,
}

impl Loads {
    /// Empty windows for `bodies` bodies and `walls` walls.
    pub fn new(bodies: usize, walls: usize) -> Self {
        Loads {
            bodies: vec![LoadWindow::default(); bodies],
            walls: vec![LoadWindow::default(); walls],
        }
    }

    /// Starts a new interval.
    pub fn reset(&mut self) {
        self.bodies.fill(LoadWindow::default());
        self.walls.fill(LoadWindow::default());
    }
}

/// Each wall's reference point now, in case order (`local`: where it is in the wall's own
/// frame; a wall without a frame stays where it is).
pub fn place_references(local: &[Vec2], frames: &[WallFrame], out: &mut Vec<Vec2>) {
    out.clear();
    out.extend(local.iter().enumerate().map(|(k, &p)| {
        frames
            .iter()
            .find(|f| f.owner == k as u32)
            .map_or(p, |f| f.to_world(p))
    }));
}

/// The fluid's force on each wall (the sum of its particles' `reactions`) and its moment
/// about the wall's reference point `refs[k]`, into `out` (one slot a wall, zeroed first).
/// The walls are the boundary's first owners; the bodies' particles are skipped.
pub fn sum_wall_reactions(
    boundary: &Boundary,
    reactions: &[Vec2],
    refs: &[Vec2],
    out: &mut [(Vec2, f64)],
) {
    out.fill((Vec2::zeros(), 0.0));
    for (k, r) in reactions.iter().enumerate().take(boundary.len()) {
        let o = boundary.owner[k] as usize;
        let (Some(slot), Some(&c)) = (out.get_mut(o), refs.get(o)) else {
            continue;
        };
        let arm = boundary.pos[k] - c;
        slot.0 += r;
        slot.1 += arm.x * r.y - arm.y * r.x;
    }
}

/// What the simulation keeps to fill the windows every step without allocating.
#[derive(Debug, Clone, Default)]
pub struct LoadTracker {
    /// The windows since the last output (saved in a checkpoint).
    pub windows: Loads,
    /// Each wall's reference point in its own frame.
    pub local_refs: Vec<Vec2>,
    /// The same, where the walls are now.
    refs: Vec<Vec2>,
    /// The bodies' loads of the last evaluation.
    body: Vec<(Vec2, f64)>,
    /// The walls' loads of the last evaluation.
    wall: Vec<(Vec2, f64)>,
    /// Whether the walls' loads are averaged (`output.average_wall_loads`); if not, their
    /// windows stay empty and the rows repeat the sample.
    average_walls: bool,
}

impl LoadTracker {
    /// A tracker for `bodies` bodies and walls whose reference points are `local_refs`,
    /// the walls' loads averaged when `average_walls`.
    pub fn new(bodies: usize, local_refs: Vec<Vec2>, average_walls: bool) -> Self {
        LoadTracker {
            windows: Loads::new(bodies, local_refs.len()),
            body: vec![(Vec2::zeros(), 0.0); bodies],
            wall: vec![(Vec2::zeros(), 0.0); local_refs.len()],
            refs: Vec::with_capacity(local_refs.len()),
            local_refs,
            average_walls,
        }
    }

    /// Whether walls' loads are averaged (then their reactions are needed every step).
    pub fn averages_walls(&self) -> bool {
        self.average_walls && !self.local_refs.is_empty()
    }

    /// The bodies' slots, for the coupling to fill with their loads.
    pub fn body_slots(&mut self) -> &mut [(Vec2, f64)] {
        &mut self.body
    }

    /// Adds the loads of the last evaluation (the bodies' already in
    /// [`LoadTracker::body_slots`], the walls' from `reactions` where the walls were at that
    /// evaluation, `frames`) acting over a step `dt`.
    pub fn add_step(
        &mut self,
        boundary: &Boundary,
        reactions: &[Vec2],
        frames: &[WallFrame],
        dt: f64,
    ) {
        for (w, &(f, m)) in self.windows.bodies.iter_mut().zip(&self.body) {
            w.add(f, m, dt);
        }
        if self.averages_walls() {
            place_references(&self.local_refs, frames, &mut self.refs);
            sum_wall_reactions(boundary, reactions, &self.refs, &mut self.wall);
            for (w, &(f, m)) in self.windows.walls.iter_mut().zip(&self.wall) {
                w.add(f, m, dt);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mean_is_the_impulse_over_the_time_and_the_peak_keeps_its_sign() {
        let mut w = LoadWindow::default();
        w.add(Vec2::new(1.0, -2.0), 3.0, 0.1);
        w.add(Vec2::new(-4.0, 1.0), -1.0, 0.3);
        let ((mean, m), (peak, pm)) = w.mean_and_peak(Vec2::zeros(), 0.0);
        assert!((mean.x - (0.1 - 1.2) / 0.4).abs() < 1e-15);
        assert!((mean.y - (-0.2 + 0.3) / 0.4).abs() < 1e-15);
        assert!((m - (0.3 - 0.3) / 0.4).abs() < 1e-15);
        assert_eq!((peak.x, peak.y, pm), (-4.0, -2.0, 3.0));
    }

    #[test]
    fn an_empty_interval_gives_the_sample() {
        let w = LoadWindow::default();
        let s = Vec2::new(5.0, 6.0);
        assert_eq!(w.mean_and_peak(s, 7.0), ((s, 7.0), (s, 7.0)));
    }
}
