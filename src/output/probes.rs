//! Line probes: fields sampled along a line at every output time by SPH interpolation
//! (Eq. 11) made first-order consistent (see [`Simulation::interpolate`]), and
//! written to `probes/<name>.csv` as `time, s, x, y, u, v, pressure, density[, temperature]`
//! (`s` is the distance along the line from its start). A probe in a moving wall's frame
//! (`frame = "<wall>"`) moves with it: its `x, y` are the frame's and its `u, v` the
//! velocity relative to the wall, in the frame's axes. A point with no fluid within the
//! kernel support (outside the water) gets empty fields.

use crate::case::ProbeSpec;
use crate::error::RunError;
use crate::math::Vec2;
use crate::output::csv::CsvWriter;
use crate::simulation::{Sample, Simulation};
use std::path::{Path, PathBuf};

/// One probe line and its CSV file.
#[derive(Debug)]
pub struct Probe {
    points: Vec<Vec2>,
    /// The wall whose frame the points are in, if any.
    frame: Option<String>,
    start: Vec2,
    csv: CsvWriter,
    temperature: bool,
}

impl ProbeSpec {
    /// The sample points, evenly spaced from `from` to `to` inclusive.
    pub fn points(&self) -> Vec<Vec2> {
        let (a, b) = (
            Vec2::new(self.from[0], self.from[1]),
            Vec2::new(self.to[0], self.to[1]),
        );
        let n = self.points.max(2);
        (0..n)
            .map(|k| a + (b - a) * (k as f64 / (n - 1) as f64))
            .collect()
    }
}

impl Probe {
    /// Creates `dir/<name>.csv` for the probe.
    pub fn create(
        dir: &Path,
        name: &str,
        spec: &ProbeSpec,
        temperature: bool,
    ) -> Result<Self, RunError> {
        let header = if temperature {
            "time,s,x,y,u,v,pressure,density,temperature"
        } else {
            "time,s,x,y,u,v,pressure,density"
        };
        let csv = CsvWriter::create(&Self::path(dir, name), header)?;
        Ok(Self::with(spec, csv, temperature))
    }

    /// Reopens the probe's file to append after its first `len` bytes (a resumed run).
    pub fn append(
        dir: &Path,
        name: &str,
        spec: &ProbeSpec,
        temperature: bool,
        len: u64,
    ) -> Result<Self, RunError> {
        let csv = CsvWriter::append(&Self::path(dir, name), len)?;
        Ok(Self::with(spec, csv, temperature))
    }

    /// The probe's file in `dir`.
    pub fn path(dir: &Path, name: &str) -> PathBuf {
        dir.join(format!("{name}.csv"))
    }

    fn with(spec: &ProbeSpec, csv: CsvWriter, temperature: bool) -> Self {
        Self {
            points: spec.points(),
            frame: spec.frame.clone(),
            start: Vec2::new(spec.from[0], spec.from[1]),
            csv,
            temperature,
        }
    }

    /// Bytes written to the probe's file.
    pub fn len(&self) -> u64 {
        self.csv.len()
    }

    /// Whether nothing is written.
    pub fn is_empty(&self) -> bool {
        self.csv.is_empty()
    }

    /// Samples the fields now and appends one row per point.
    pub fn write(&mut self, sim: &mut Simulation) -> Result<(), RunError> {
        let frame = self.frame.as_deref().and_then(|w| sim.wall_frame(w));
        let Some(f) = frame else {
            let samples = sim.interpolate(&self.points);
            for (p, s) in self.points.iter().zip(&samples) {
                let row = format_row(sim.time, (p - self.start).norm(), *p, s, self.temperature);
                self.csv.row(&row)?;
            }
            return Ok(());
        };
        // In a moving wall's frame: sampled where the points are now, written at their
        // place in the frame, the velocity relative to the wall in the frame's axes.
        let world: Vec<Vec2> = self.points.iter().map(|&q| f.to_world(q)).collect();
        let samples = sim.interpolate(&world);
        for ((q, p), s) in self.points.iter().zip(&world).zip(samples) {
            let s = s.map(|mut s| {
                s.velocity = f.unrotate(s.velocity - f.velocity_at(*p));
                s
            });
            let row = format_row(sim.time, (q - self.start).norm(), *q, &s, self.temperature);
            self.csv.row(&row)?;
        }
        Ok(())
    }
}

fn format_row(t: f64, s: f64, p: Vec2, v: &Option<Sample>, temperature: bool) -> String {
    let head = format!("{t:.9e},{s:.9e},{:.9e},{:.9e}", p.x, p.y);
    match v {
        None if temperature => format!("{head},,,,,"),
        None => format!("{head},,,,"),
        Some(v) => {
            let mut row = format!(
                "{head},{:.9e},{:.9e},{:.9e},{:.9e}",
                v.velocity.x, v.velocity.y, v.pressure, v.density
            );
            if temperature {
                row.push_str(&format!(",{:.9e}", v.temperature));
            }
            row
        }
    }
}
