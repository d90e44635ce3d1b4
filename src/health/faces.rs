//! The walls' faces as segments with a fluid-side normal, and how deep a point stands
//! beyond them.
//!
//! A point is beyond the walls when the nearest point of the nearest face has the point
//! on its solid side: the face's own normal decides where the nearest point is inside a
//! segment; at a vertex shared by two segments (of one wall, or the meeting ends of two
//! walls, such as a lid on a tank), the sum of both normals does (the pseudo-normal). A
//! point whose nearest face point is an open end of a wall went round the wall, not
//! through it, and is not beyond. Walls with fluid on both sides (thin plates) have no
//! solid side; settling-only walls are gone when the run starts.
//!
//! Where the walls have an open end (a tank open at the top), the space behind them is
//! outside the tank, where water that went over the rim falls and runs down the wall's
//! outer side: a point deeper behind a face than the wall's particles reach (its outer
//! dummy layer, or the repulsive particles' 2h) stands there and is not beyond either.
//! Water running down a dummy wall's outer side rests half a spacing beyond that layer. A
//! particle that goes through the wall stands less deep than that while it crosses, and
//! is counted then.

use crate::boundary::sampling::Side;
use crate::case::{MovingWall, WallGeometry};
use crate::coupling::WallFrame;
use crate::math::Vec2;

/// The faces of the walls, struct-of-arrays: segment `k` runs from `a[k]` along `u[k]`
/// (unit) for `len[k]`, with the fluid on the side of `n[k]`.
#[derive(Debug, Clone, Default)]
pub struct WallFaces {
    a: Vec<Vec2>,
    u: Vec<Vec2>,
    n: Vec<Vec2>,
    len: Vec<f64>,
    /// Whether the start (`.0`) and the end (`.1`) meet another face.
    joined: Vec<(bool, bool)>,
    /// Squared distances closer than this are the same distance (a shared vertex).
    tie2: f64,
    /// Where the space behind the walls begins, when some wall has an open end (the space
    /// is reachable round it); `None` for walls that close on themselves.
    outside_beyond: Option<f64>,
}

impl WallFaces {
    /// The faces of `walls` (their solid sides), at spacing `dx`, with their particles
    /// reaching `thickness` behind the faces.
    pub fn of(walls: &[WallGeometry], dx: f64, thickness: f64) -> Self {
        Self::of_walls(walls.iter(), dx, thickness)
    }

    /// [`WallFaces::of`] the walls `walls` yields.
    fn of_walls<'a>(
        walls: impl Iterator<Item = &'a WallGeometry>,
        dx: f64,
        thickness: f64,
    ) -> Self {
        let mut faces = WallFaces {
            tie2: (1e-6 * dx).powi(2),
            ..Default::default()
        };
        let mut ends: Vec<Vec2> = Vec::new();
        for w in walls.filter(|w| !w.settling_only) {
            let sign = match w.side {
                Side::Left => 1.0,
                Side::Right => -1.0,
                Side::Both => continue,
            };
            let pts = &w.outline;
            let m = if w.closed { pts.len() } else { pts.len() - 1 };
            for i in 0..m {
                let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
                let d = b - a;
                let l = d.norm();
                if l == 0.0 {
                    continue;
                }
                let u = d / l;
                faces.a.push(a);
                faces.u.push(u);
                faces.n.push(sign * Vec2::new(-u.y, u.x));
                faces.len.push(l);
                faces
                    .joined
                    .push((w.closed || i > 0, w.closed || i + 1 < m));
            }
            if !w.closed {
                ends.push(pts[0]);
                ends.push(pts[pts.len() - 1]);
            }
        }
        // Open ends of different walls that meet (within a millionth of dx) are a vertex.
        let near = |p: Vec2, q: Vec2| (p - q).norm() < 1e-6 * dx;
        for k in 0..faces.a.len() {
            let (a, b) = (faces.a[k], faces.a[k] + faces.len[k] * faces.u[k]);
            let meets = |p: Vec2| ends.iter().filter(|&&e| near(e, p)).count() > 1;
            let (ja, jb) = faces.joined[k];
            faces.joined[k] = (ja || meets(a), jb || meets(b));
        }
        let open = faces.joined.iter().any(|&(ja, jb)| !(ja && jb));
        faces.outside_beyond = open.then_some(thickness);
        faces
    }

    /// Whether there are no faces.
    pub fn is_empty(&self) -> bool {
        self.a.is_empty()
    }

    /// How far `p` stands beyond the walls (m); 0 on the fluid side.
    #[inline]
    pub fn depth(&self, p: Vec2) -> f64 {
        // On the fluid side of every face's line, every vote below is positive: most
        // particles end here, in a loop without branches.
        let mut lowest = f64::INFINITY;
        for k in 0..self.a.len() {
            lowest = lowest.min((p - self.a[k]).dot(&self.n[k]));
        }
        if lowest >= 0.0 {
            return 0.0;
        }
        let mut best2 = f64::INFINITY;
        // The side of the nearest face point: negative beyond the faces.
        let mut side = 0.0;
        for k in 0..self.a.len() {
            let d = p - self.a[k];
            let t = d.dot(&self.u[k]);
            let s = d.dot(&self.n[k]);
            let tc = t.clamp(0.0, self.len[k]);
            let along = t - tc;
            let r2 = along * along + s * s;
            let (ja, jb) = self.joined[k];
            // At an open end the point is on neither side: it counts as the fluid's.
            let open = (tc == 0.0 && t < 0.0 && !ja) || (tc == self.len[k] && t > 0.0 && !jb);
            let vote = if open { f64::INFINITY } else { s };
            if r2 < best2 - self.tie2 {
                best2 = r2;
                side = vote;
            } else if r2 <= best2 + self.tie2 {
                side += vote;
            }
        }
        let depth = best2.sqrt();
        match self.outside_beyond {
            _ if side >= 0.0 => 0.0,
            Some(outside) if depth > outside => 0.0,
            _ => depth,
        }
    }
}

/// The faces of every wall: the fixed walls' in the world, and those of each group of
/// moving walls that move together (the same motion: a tank of several walls, whose
/// corners join) in the group's own frame, placed where the group is now.
#[derive(Debug, Clone, Default)]
pub struct WallFaceSet {
    fixed: WallFaces,
    /// A group's faces (in its frame at t = 0, the world then), the owner of one of its
    /// walls, and its frame now.
    moving: Vec<(WallFaces, u32, WallFrame)>,
}

impl WallFaceSet {
    /// The faces of `walls`, those of `moving` grouped by motion.
    pub fn of(walls: &[WallGeometry], moving: &[MovingWall], dx: f64, thickness: f64) -> Self {
        let moves = |w: &WallGeometry| moving.iter().any(|m| m.name == w.name);
        let fixed = WallFaces::of_walls(walls.iter().filter(|w| !moves(w)), dx, thickness);
        let mut groups: Vec<(String, Vec<&MovingWall>)> = Vec::new();
        for m in moving {
            let key = format!("{:?}", m.motion);
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, g)) => g.push(m),
                None => groups.push((key, vec![m])),
            }
        }
        let moving = groups
            .into_iter()
            .map(|(_, g)| {
                let members = walls.iter().filter(|w| g.iter().any(|m| m.name == w.name));
                let faces = WallFaces::of_walls(members, dx, thickness);
                let still = g[0].motion.kinematics(0.0, (Vec2::zeros(), 0.0));
                (faces, g[0].owner, WallFrame::new(g[0].owner, still))
            })
            .collect();
        Self { fixed, moving }
    }

    /// Whether there are no faces.
    pub fn is_empty(&self) -> bool {
        self.fixed.is_empty() && self.moving.iter().all(|(f, _, _)| f.is_empty())
    }

    /// Whether some walls move.
    pub fn moves(&self) -> bool {
        !self.moving.is_empty()
    }

    /// Places the moving groups at `frames` (every moving wall's, in any order).
    pub fn place(&mut self, frames: &[WallFrame]) {
        for (_, owner, frame) in &mut self.moving {
            if let Some(f) = frames.iter().find(|f| f.owner == *owner) {
                *frame = *f;
            }
        }
    }

    /// How far `p` stands beyond any wall (m); 0 on the fluid side of all.
    #[inline]
    pub fn depth(&self, p: Vec2) -> f64 {
        let mut d = self.fixed.depth(p);
        for (faces, _, frame) in &self.moving {
            d = d.max(faces.depth(frame.to_local(p)));
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;

    fn faces(walls: &str) -> WallFaces {
        let text = format!(
            "name = \"t\"\n[fluid]\nsound_speed = 1.0\n[[fluid.blocks]]\nmin = [0.1, 0.1]\nmax = [0.5, 0.5]\n[discretization]\ndx = 0.1\n[time]\nend = 1.0\noutput_interval = 1.0\n{walls}"
        );
        let case = Case::from_text(&text, "t.toml", &[]).unwrap().case;
        WallFaces::of(&crate::case::wall_geometry(&case), 0.1, 0.25)
    }

    const TANK_AND_LID: &str = "[walls.tank]\nshape = \"polyline\"\npoints = [[0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]\n[walls.lid]\nshape = \"segment\"\na = [0.0, 1.0]\nb = [1.0, 1.0]\nfluid_side = \"right\"\n";

    #[test]
    fn a_closed_cavity_is_beyond_everywhere_outside() {
        // Deeper than the walls reach too: nothing gets there but through them.
        let f = faces(TANK_AND_LID);
        let d = |x: f64, y: f64| f.depth(Vec2::new(x, y));
        assert_eq!(d(0.5, 0.5), 0.0);
        assert_eq!(d(0.01, 0.99), 0.0);
        assert!((d(-0.2, 0.5) - 0.2).abs() < 1e-12);
        assert!((d(0.5, -0.3) - 0.3).abs() < 1e-12);
        assert!((d(0.5, 1.25) - 0.25).abs() < 1e-12);
        // Past the corners: the vertex, shared by the tank's two faces or by tank and lid.
        assert!((d(-0.3, -0.4) - 0.5).abs() < 1e-12);
        assert!((d(1.3, 1.4) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn an_open_tank_leaves_the_space_above_its_rim_to_the_fluid() {
        let f = faces(
            "[walls.tank]\nshape = \"polyline\"\npoints = [[0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]\n",
        );
        assert_eq!(f.depth(Vec2::new(-0.1, 1.2)), 0.0);
        assert_eq!(f.depth(Vec2::new(0.5, 1.2)), 0.0);
        assert!((f.depth(Vec2::new(-0.1, 0.9)) - 0.1).abs() < 1e-12);
        // Beyond the wall's 0.25 reach: outside the tank, fallen there over the rim, or
        // running down the wall's outer side.
        assert_eq!(f.depth(Vec2::new(-0.5, 0.5)), 0.0);
        assert_eq!(f.depth(Vec2::new(1.3, 0.5)), 0.0);
        assert_eq!(f.depth(Vec2::new(0.5, -0.26)), 0.0);
        assert!((f.depth(Vec2::new(0.5, -0.24)) - 0.24).abs() < 1e-12);
    }

    #[test]
    fn a_solid_box_is_beyond_inside_and_plates_are_never() {
        let f = faces(
            "[walls.block]\nshape = \"box\"\ncenter = [2.0, 2.0]\nhalf_extents = [0.5, 0.25]\n[walls.plate]\nshape = \"segment\"\na = [5.0, 0.0]\nb = [5.0, 1.0]\n",
        );
        assert!((f.depth(Vec2::new(2.1, 2.0)) - 0.25).abs() < 1e-12);
        assert_eq!(f.depth(Vec2::new(2.0, 2.3)), 0.0);
        assert_eq!(f.depth(Vec2::new(4.99, 0.5)), 0.0);
        assert_eq!(f.depth(Vec2::new(5.01, 0.5)), 0.0);
    }
}
