//! Wave gauges: the free-surface elevation above each gauge's still level, measured from
//! the fluid (see [`crate::passes::surface`]) along the vertical, or along a moving tank's
//! own vertical for a gauge in its frame, written to `gauges.csv` as
//! `time, <gauge>, ...` (m; empty where the gauge is dry) every `output.gauge_interval`
//! (the output interval without it). A row is written at the first step at or after each
//! multiple of the interval, with the time of that step: the steps are not shortened to
//! land on it, and the time written is the time the surface was measured at.

use crate::error::RunError;
use crate::math::Vec2;
use crate::output::csv::CsvWriter;
use crate::simulation::Simulation;
use std::path::Path;

/// The gauges' file name in the output folder.
pub const GAUGES_CSV: &str = "gauges.csv";

/// The gauges of a run and their file.
#[derive(Debug)]
pub struct Gauges {
    /// x of each gauge (m).
    xs: Vec<f64>,
    /// The still level of each (m).
    levels: Vec<f64>,
    /// The wall whose frame each is in, if any.
    frames: Vec<Option<String>>,
    interval: f64,
    /// The multiple of the interval the next row is due at.
    next: f64,
    csv: CsvWriter,
}

impl Gauges {
    /// The gauges of `sim`'s case, if it has any, writing a new `dir/gauges.csv`.
    pub fn create(dir: &Path, sim: &Simulation) -> Result<Option<Self>, RunError> {
        if sim.case.gauges.is_empty() {
            return Ok(None);
        }
        let names: Vec<&str> = sim.case.gauges.keys().map(String::as_str).collect();
        let header = format!("time,{}", names.join(","));
        let csv = CsvWriter::create(&dir.join(GAUGES_CSV), &header)?;
        Ok(Some(Self::with(sim, csv, true)))
    }

    /// Reopens `dir/gauges.csv` to append after its first `len` bytes (a resumed run).
    pub fn append(dir: &Path, sim: &Simulation, len: u64) -> Result<Self, RunError> {
        let csv = CsvWriter::append(&dir.join(GAUGES_CSV), len)?;
        Ok(Self::with(sim, csv, false))
    }

    fn with(sim: &Simulation, csv: CsvWriter, fresh: bool) -> Self {
        let case = &sim.case;
        let interval = case
            .output
            .gauge_interval
            .unwrap_or(case.time.output_interval);
        let (xs, levels) = case
            .gauges
            .values()
            .map(|g| (g.x, case.gauge_level(g).unwrap_or(f64::NAN)))
            .unzip();
        let frames = case.gauges.values().map(|g| g.frame.clone()).collect();
        // A new run's first row is due at t = 0; a resumed one's at the first multiple
        // after the time it resumes from (a row due then was written before the checkpoint).
        let next = if fresh {
            0.0
        } else {
            (sim.time / interval).floor() + 1.0
        };
        Self {
            xs,
            levels,
            frames,
            interval,
            next,
            csv,
        }
    }

    /// Bytes written to the file.
    pub fn len(&self) -> u64 {
        self.csv.len()
    }

    /// Whether nothing is written.
    pub fn is_empty(&self) -> bool {
        self.csv.is_empty()
    }

    /// Writes a row if one is due at `sim`'s time.
    pub fn sample(&mut self, sim: &Simulation) -> Result<(), RunError> {
        if sim.time < self.next * self.interval {
            return Ok(());
        }
        let mut row = format!("{:.9e}", sim.time);
        for ((&x, &level), frame) in self.xs.iter().zip(&self.levels).zip(&self.frames) {
            row.push(',');
            // In a moving wall's frame the gauge's line is the frame's vertical through x.
            let surface = match frame.as_deref().and_then(|w| sim.wall_frame(w)) {
                Some(f) => {
                    let origin = f.to_world(Vec2::new(x, 0.0));
                    sim.surface_along(origin, f.rotate(Vec2::new(0.0, 1.0)))
                }
                None => sim.surface_height(x),
            };
            if let Some(y) = surface {
                row.push_str(&format!("{:.9e}", y - level));
            }
        }
        self.csv.row(&row)?;
        self.next = (sim.time / self.interval).floor() + 1.0;
        Ok(())
    }
}
