//! Reading the rest of a run's output folder that a picture needs: the walls of
//! `boundary/boundary_000000.vtu`, the spacing and body shapes of `case.toml` (or
//! `summary.json`) and the bodies' poses of `bodies.csv`.

use super::error::RenderError;
use crate::case::BodyShape;
use std::path::Path;

/// The boundary particles of a run's start.
#[derive(Debug, Clone, Default)]
pub struct BoundaryPoints {
    /// The walls' particles.
    pub walls: Vec<[f32; 2]>,
    /// All of them, the bodies' too.
    pub all: Vec<[f32; 2]>,
}

/// The positions of the wall particles (not the bodies') and of all boundary particles,
/// from `dir/boundary/boundary_000000.vtu`; `walls` is the number of walls of the case,
/// whose owners come first. A folder without the file has no walls to draw.
pub fn boundary(dir: &Path, walls: usize) -> Result<BoundaryPoints, RenderError> {
    boundary_frame(dir, 0, walls)
}

/// The file of the boundary at output `k`: written at every output when walls move.
pub fn boundary_path(dir: &Path, k: usize) -> std::path::PathBuf {
    dir.join("boundary").join(format!("boundary_{k:06}.vtu"))
}

/// The number of the last boundary frame in `dir/boundary` (0 without any).
pub fn last_boundary_frame(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("boundary"))
        .into_iter()
        .flatten()
        .filter_map(|e| {
            let name = e.ok()?.file_name().into_string().ok()?;
            name.strip_prefix("boundary_")?
                .strip_suffix(".vtu")?
                .parse::<usize>()
                .ok()
        })
        .max()
        .unwrap_or(0)
}

/// [`boundary`] at output `k` (an empty set where the run wrote no such frame).
pub fn boundary_frame(dir: &Path, k: usize, walls: usize) -> Result<BoundaryPoints, RenderError> {
    use vtkio::model::{DataSet, IOBuffer};
    let path = boundary_path(dir, k);
    if !path.is_file() {
        return Ok(BoundaryPoints::default());
    }
    let vtk = vtkio::Vtk::import(&path).map_err(|e| RenderError::bad(&path, e.to_string()))?;
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        return Err(RenderError::bad(&path, "not an unstructured grid"));
    };
    let (mut wall, mut all) = (Vec::new(), Vec::new());
    for piece in pieces {
        let p = piece
            .into_loaded_piece_data(None)
            .map_err(|e| RenderError::bad(&path, e.to_string()))?;
        let xyz: Vec<f64> = p
            .points
            .cast_into()
            .ok_or_else(|| RenderError::bad(&path, "points are not numbers"))?;
        let owner: Option<Vec<i64>> = p.data.point.iter().find_map(|a| match a {
            vtkio::model::Attribute::DataArray(d) if d.name == "owner" => match &d.data {
                IOBuffer::I32(v) => Some(v.iter().map(|&o| o as i64).collect()),
                other => other.clone().cast_into::<i64>(),
            },
            _ => None,
        });
        for (k, q) in xyz.chunks_exact(3).enumerate() {
            let q = [q[0] as f32, q[1] as f32];
            all.push(q);
            if owner
                .as_ref()
                .is_none_or(|o| o.get(k).is_some_and(|&o| (o as usize) < walls))
            {
                wall.push(q);
            }
        }
    }
    Ok(BoundaryPoints { walls: wall, all })
}

/// What the renderer needs of the resolved case.
#[derive(Debug, Clone, Default)]
pub struct CaseInfo {
    /// Particle spacing (m).
    pub dx: f64,
    /// Smoothing length over spacing (`discretization.h_factor`).
    pub h_factor: f64,
    /// The kernel.
    pub kernel: Option<crate::kernel::KernelKind>,
    /// Walls in the case.
    pub walls: usize,
    /// The bodies, by name.
    pub bodies: Vec<(String, BodyShape)>,
}

/// Reads `dir/case.toml` (the spacing, the walls' count and the body shapes), with the
/// spacing from `dir/summary.json` when the case has none.
pub fn case_info(dir: &Path) -> Result<CaseInfo, RenderError> {
    let path = dir.join("case.toml");
    let mut info = CaseInfo::default();
    if let Ok(text) = std::fs::read_to_string(&path) {
        let table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| RenderError::bad(&path, e.message().to_string()))?;
        info.dx = table
            .get("discretization")
            .and_then(|d| d.get("dx"))
            .and_then(toml::Value::as_float)
            .unwrap_or(0.0);
        // The kernel and smoothing length with the case's defaults, for the velocity
        // grid; a case this version cannot load still renders, without them.
        if let Ok(loaded) = crate::case::Case::from_text(&text, &path.display().to_string(), &[]) {
            let d = &loaded.case.discretization;
            info.h_factor = d.h_factor;
            info.kernel = Some(d.kernel);
        }
        info.walls = table
            .get("walls")
            .and_then(toml::Value::as_table)
            .map_or(0, |w| w.len());
        if let Some(bodies) = table.get("bodies").and_then(toml::Value::as_table) {
            for (name, b) in bodies {
                let Some(shape) = b.get("shape") else {
                    continue;
                };
                let shape: BodyShape = shape.clone().try_into().map_err(|e: toml::de::Error| {
                    RenderError::bad(&path, format!("bodies.{name}.shape: {}", e.message()))
                })?;
                info.bodies.push((name.clone(), shape));
            }
        }
    }
    if !info.dx.is_finite() || info.dx <= 0.0 {
        let summary = dir.join("summary.json");
        info.dx = std::fs::read_to_string(&summary)
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .and_then(|v| v.get("dx").and_then(serde_json::Value::as_f64))
            .filter(|&dx| dx > 0.0)
            .ok_or(RenderError::NoSpacing {
                dir: dir.to_path_buf(),
            })?;
    }
    Ok(info)
}

/// A body's pose: position (m) and angle (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Angle (rad).
    pub angle: f64,
}

/// The poses of the bodies over time, from `bodies.csv`.
#[derive(Debug, Clone, Default)]
pub struct Trajectories {
    /// Per body: its name and its rows (time, pose), sorted by time.
    bodies: Vec<(String, Vec<(f64, Pose)>)>,
}

impl Trajectories {
    /// Reads `dir/bodies.csv`; a folder without one has no trajectory.
    pub fn read(dir: &Path) -> Result<Self, RenderError> {
        let path = dir.join("bodies.csv");
        let Ok(text) = std::fs::read_to_string(&path) else {
            return Ok(Self::default());
        };
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let col = |name: &str| {
            header
                .iter()
                .position(|h| *h == name)
                .ok_or_else(|| RenderError::bad(&path, format!("no column `{name}`")))
        };
        let (t, b, x, y, a) = (
            col("time")?,
            col("body")?,
            col("x")?,
            col("y")?,
            col("angle")?,
        );
        let mut out = Self::default();
        for line in lines {
            let f: Vec<&str> = line.split(',').collect();
            let num = |k: usize| f.get(k).and_then(|s| s.parse::<f64>().ok());
            // A running run may be writing its last row: an incomplete one is skipped.
            let (Some(time), Some(px), Some(py), Some(angle), Some(name)) =
                (num(t), num(x), num(y), num(a), f.get(b))
            else {
                continue;
            };
            let pose = Pose {
                x: px,
                y: py,
                angle,
            };
            match out.bodies.iter_mut().find(|(n, _)| n == name) {
                Some((_, rows)) => rows.push((time, pose)),
                None => out.bodies.push((name.to_string(), vec![(time, pose)])),
            }
        }
        for (_, rows) in &mut out.bodies {
            rows.sort_by(|p, q| p.0.total_cmp(&q.0));
        }
        Ok(out)
    }

    /// The pose of body `name` at `time`: linear between the rows around it, the first or
    /// last row outside them, none without rows.
    pub fn pose(&self, name: &str, time: f64) -> Option<Pose> {
        let rows = &self.bodies.iter().find(|(n, _)| n == name)?.1;
        let k = rows.partition_point(|r| r.0 < time);
        if k == 0 {
            return rows.first().map(|r| r.1);
        }
        if k == rows.len() {
            return rows.last().map(|r| r.1);
        }
        let ((t0, p), (t1, q)) = (rows[k - 1], rows[k]);
        let s = if t1 > t0 {
            (time - t0) / (t1 - t0)
        } else {
            1.0
        };
        let lerp = |a: f64, b: f64| a + (b - a) * s;
        Some(Pose {
            x: lerp(p.x, q.x),
            y: lerp(p.y, q.y),
            angle: lerp(p.angle, q.angle),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_are_interpolated_and_clamped() {
        let p = |x| Pose {
            x,
            y: 2.0 * x,
            angle: 0.0,
        };
        let tr = Trajectories {
            bodies: vec![("b".into(), vec![(0.0, p(0.0)), (1.0, p(1.0))])],
        };
        assert_eq!(tr.pose("b", 0.25), Some(p(0.25)));
        assert_eq!(tr.pose("b", -1.0), Some(p(0.0)));
        assert_eq!(tr.pose("b", 3.0), Some(p(1.0)));
        assert_eq!(tr.pose("c", 0.5), None);
    }
}
