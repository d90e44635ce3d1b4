//! The files of one run under its output folder, created for a new run or reopened where
//! a checkpoint left them for a resumed one, and written at every output time.

use super::csv::CsvWriter;
use super::folder::{remove_frames, remove_frames_from};
use super::gauges::{GAUGES_CSV, Gauges};
use super::probes::Probe;
use super::vtk::{PvdSeries, write_bodies, write_boundary};
use super::writer::{FrameHook, FrameWriter};
use super::{create_dir, write_atomic};
use crate::checkpoint::{CheckpointError, OutputState};
use crate::diagnostics::Diagnostics;
use crate::error::RunError;
use crate::simulation::Simulation;
use std::path::{Path, PathBuf};

/// Columns of `bodies.csv`: the body's pose and rates, and the fluid's force and torque
/// (about the centre of mass) three ways: sampled at the output time, impulse-averaged over
/// the output interval (`mean_`: `∫F dt / Δt`), and the value of largest magnitude over it
/// (`peak_`).
pub const BODIES_HEADER: &str = "time,body,x,y,angle,vx,vy,omega,fluid_fx,fluid_fy,fluid_torque,\
mean_fx,mean_fy,mean_torque,peak_fx,peak_fy,peak_torque";

/// Columns of `walls.csv`: where each wall's reference point is (its pivot, or the centre
/// of its bounding box), its angle and rates, and the fluid's force and moment about it,
/// sampled, impulse-averaged and peak as in [`BODIES_HEADER`].
pub const WALLS_HEADER: &str = "time,wall,x,y,angle,vx,vy,omega,fluid_fx,fluid_fy,fluid_moment,\
mean_fx,mean_fy,mean_moment,peak_fx,peak_fy,peak_moment";

const TIMESERIES: &str = "timeseries.csv";
const BODIES_CSV: &str = "bodies.csv";
const WALLS_CSV: &str = "walls.csv";

/// The output of a run being written.
pub struct RunFiles {
    dir: PathBuf,
    fluid: FrameWriter,
    bodies_pvd: Option<PvdSeries>,
    bodies_csv: Option<CsvWriter>,
    walls_csv: Option<CsvWriter>,
    /// The boundary's series, with a frame at every output time when walls move.
    boundary_pvd: Option<PvdSeries>,
    timeseries: CsvWriter,
    /// Probe name and its file.
    probes: Vec<(String, Probe)>,
    gauges: Option<Gauges>,
    vtk: bool,
    /// Output times written.
    pub frames: usize,
}

impl RunFiles {
    /// Starts the output of a new run in `dir`: the resolved case, the boundary, empty
    /// series and CSV files with their headers. The files of an earlier run there are
    /// replaced (its frames, their pictures, checkpoints and summary removed); no other
    /// file is touched. `hook` runs after each fluid frame is written.
    pub fn create(
        dir: &Path,
        sim: &Simulation,
        resolved_case: &str,
        hook: Option<Box<dyn FrameHook>>,
    ) -> Result<Self, RunError> {
        Self::start(dir, sim, resolved_case, hook, true)
    }

    /// [`RunFiles::create`] for a run resumed from a checkpoint of its settling phase: that
    /// checkpoint stays until the run has written its own (the store keeps the newest),
    /// so a kill before them still leaves one to resume from.
    pub fn create_keeping_checkpoints(
        dir: &Path,
        sim: &Simulation,
        resolved_case: &str,
        hook: Option<Box<dyn FrameHook>>,
    ) -> Result<Self, RunError> {
        Self::start(dir, sim, resolved_case, hook, false)
    }

    fn start(
        dir: &Path,
        sim: &Simulation,
        resolved_case: &str,
        hook: Option<Box<dyn FrameHook>>,
        clear_checkpoints: bool,
    ) -> Result<Self, RunError> {
        create_dir(dir)?;
        for (sub, prefix) in [
            ("fluid", "fluid_"),
            ("boundary", "boundary_"),
            ("bodies", "bodies_"),
            ("render", "fluid_"),
        ] {
            remove_frames(dir, sub, prefix)?;
        }
        let pictures = dir.join("render/render.json");
        if pictures.exists() {
            std::fs::remove_file(&pictures).map_err(|e| RunError::io(&pictures, &e))?;
        }
        if clear_checkpoints {
            crate::checkpoint::store::clear(dir)?;
        }
        let summary = dir.join("summary.json");
        // A summary left by an earlier run would speak for this one until it ends.
        if summary.exists() {
            std::fs::remove_file(&summary).map_err(|e| RunError::io(&summary, &e))?;
        }
        write_atomic(&dir.join("case.toml"), resolved_case.as_bytes())?;
        let vtk = sim.case.output.vtk;
        let has_bodies = !sim.case.bodies.is_empty();
        let walls_move = sim.case.has_moving_walls();
        let mut boundary_pvd = None;
        if vtk {
            create_dir(&dir.join("fluid"))?;
            create_dir(&dir.join("boundary"))?;
            write_boundary(&dir.join("boundary/boundary_000000.vtu"), &sim.boundary)?;
            let mut pvd = PvdSeries::new(dir.join("boundary.pvd"));
            pvd.push(0.0, "boundary/boundary_000000.vtu".into())?;
            // Moving walls are drawn again at every output time, from the first.
            boundary_pvd = walls_move.then_some(pvd);
            if has_bodies {
                create_dir(&dir.join("bodies"))?;
            }
        }
        let mut probes = Vec::new();
        if !sim.case.probes.is_empty() {
            let d = create_dir(&dir.join("probes"))?;
            for (name, spec) in &sim.case.probes {
                let probe = Probe::create(&d, name, spec, sim.case.energy.is_some())?;
                probes.push((name.clone(), probe));
            }
        }
        Ok(Self {
            probes,
            gauges: Gauges::create(dir, sim)?,
            dir: dir.to_path_buf(),
            fluid: FrameWriter::with_hook(PvdSeries::new(dir.join("fluid.pvd")), hook),
            bodies_pvd: (has_bodies && vtk).then(|| PvdSeries::new(dir.join("bodies.pvd"))),
            bodies_csv: if has_bodies {
                Some(CsvWriter::create(&dir.join(BODIES_CSV), BODIES_HEADER)?)
            } else {
                None
            },
            walls_csv: if sim.wall_loads().is_empty() {
                None
            } else {
                Some(CsvWriter::create(&dir.join(WALLS_CSV), WALLS_HEADER)?)
            },
            boundary_pvd,
            timeseries: CsvWriter::create(&dir.join(TIMESERIES), Diagnostics::HEADER)?,
            vtk,
            frames: 0,
        })
    }

    /// Reopens the output of a run in `dir` as its checkpoint `state` left it: the series
    /// list the frames it counts (later ones are removed, to be written again) and the CSV
    /// files are cut to its lengths.
    pub fn reopen(
        dir: &Path,
        sim: &Simulation,
        resolved_case: &str,
        state: &OutputState,
        hook: Option<Box<dyn FrameHook>>,
    ) -> Result<Self, Reopen> {
        let length = |rel: &str| {
            state
                .csv_lengths
                .iter()
                .find(|(f, _)| f == rel)
                .map(|(_, n)| *n)
                .ok_or_else(|| Reopen::Missing(rel.to_string()))
        };
        let vtk = sim.case.output.vtk;
        let has_bodies = !sim.case.bodies.is_empty();
        // Every length is looked up before anything is written.
        let ts_len = length(TIMESERIES)?;
        let bodies_len = has_bodies.then(|| length(BODIES_CSV)).transpose()?;
        let probe_lens = sim
            .case
            .probes
            .keys()
            .map(|name| length(&format!("probes/{name}.csv")))
            .collect::<Result<Vec<_>, _>>()?;
        let gauges_len = (!sim.case.gauges.is_empty())
            .then(|| length(GAUGES_CSV))
            .transpose()?;
        let walls_len = (!sim.wall_loads().is_empty())
            .then(|| length(WALLS_CSV))
            .transpose()?;
        let walls_move = sim.case.has_moving_walls();

        write_atomic(&dir.join("case.toml"), resolved_case.as_bytes())?;
        let fluid_pvd = PvdSeries::with_entries(dir.join("fluid.pvd"), state.fluid_frames.clone());
        let bodies_pvd = (has_bodies && vtk)
            .then(|| PvdSeries::with_entries(dir.join("bodies.pvd"), state.body_frames.clone()));
        let boundary_pvd = (walls_move && vtk).then(|| {
            PvdSeries::with_entries(dir.join("boundary.pvd"), state.boundary_frames.clone())
        });
        if vtk {
            fluid_pvd.rewrite()?;
            remove_frames_from(dir, "fluid", "fluid_", state.frames)?;
            create_dir(&dir.join("fluid"))?;
            if let Some(p) = &boundary_pvd {
                p.rewrite()?;
                // Frame k of the boundary is the output k's; the first is the start's.
                remove_frames_from(dir, "boundary", "boundary_", state.frames.max(1))?;
            }
            if let Some(p) = &bodies_pvd {
                p.rewrite()?;
                remove_frames_from(dir, "bodies", "bodies_", state.frames)?;
                create_dir(&dir.join("bodies"))?;
            }
            // Pictures drawn again from the checkpoint on; without a hook those of the
            // same run stay.
            if hook.is_some() {
                remove_frames_from(dir, "render", "fluid_", state.frames)?;
            }
        }
        let mut probes = Vec::new();
        let pdir = dir.join("probes");
        for ((name, spec), len) in sim.case.probes.iter().zip(probe_lens) {
            let probe = Probe::append(&pdir, name, spec, sim.case.energy.is_some(), len)?;
            probes.push((name.clone(), probe));
        }
        Ok(Self {
            probes,
            gauges: gauges_len
                .map(|n| Gauges::append(dir, sim, n))
                .transpose()?,
            dir: dir.to_path_buf(),
            fluid: FrameWriter::with_hook(fluid_pvd, hook),
            bodies_pvd,
            bodies_csv: bodies_len
                .map(|n| CsvWriter::append(&dir.join(BODIES_CSV), n))
                .transpose()?,
            walls_csv: walls_len
                .map(|n| CsvWriter::append(&dir.join(WALLS_CSV), n))
                .transpose()?,
            boundary_pvd,
            timeseries: CsvWriter::append(&dir.join(TIMESERIES), ts_len)?,
            vtk,
            frames: state.frames,
        })
    }

    /// Writes the output of the current time: a row of every CSV file and the frames.
    pub fn frame(&mut self, sim: &mut Simulation) -> Result<(), RunError> {
        sim.refresh_pressure();
        self.timeseries.row(&sim.diagnostics().csv_row())?;
        // The start's boundary frame is written with the case; the later ones here, before
        // the fluid's, whose picture (`run --render`) draws the walls of its time.
        if let Some(pvd) = &mut self.boundary_pvd
            && self.frames > 0
        {
            let name = format!("boundary/boundary_{:06}.vtu", self.frames);
            write_boundary(&self.dir.join(&name), &sim.boundary)?;
            pvd.push(sim.time, name)?;
        }
        if self.vtk {
            let name = format!("fluid/fluid_{:06}.vtu", self.frames);
            let path = self.dir.join(&name);
            let poses = sim
                .bodies()
                .into_iter()
                .map(|b| (b.name, [b.position.x, b.position.y, b.angle]))
                .collect();
            self.fluid
                .fluid_frame(path, name, sim.time, &sim.fluid, poses)?;
        }
        if let Some(csv) = &mut self.bodies_csv {
            let bodies = sim.bodies();
            for (b, (mean, peak)) in bodies.iter().zip(sim.body_load_windows(&bodies)) {
                let pose = (b.position, b.angle, b.velocity, b.angular_velocity);
                let sample = (b.fluid_force, b.fluid_torque);
                csv.row(&rigid_row(sim.time, &b.name, pose, [sample, mean, peak]))?;
            }
        }
        if let Some(csv) = &mut self.walls_csv {
            for w in sim.wall_loads() {
                let pose = (w.reference, w.angle, w.velocity, w.angular_velocity);
                let loads = [(w.force, w.moment), w.mean, w.peak];
                csv.row(&rigid_row(sim.time, &w.name, pose, loads))?;
            }
        }
        // The next interval's loads start after this output.
        sim.reset_load_windows();
        if let Some(pvd) = &mut self.bodies_pvd {
            let name = format!("bodies/bodies_{:06}.vtu", self.frames);
            write_bodies(&self.dir.join(&name), sim)?;
            pvd.push(sim.time, name)?;
        }
        for (_, p) in &mut self.probes {
            p.write(sim)?;
        }
        self.frames += 1;
        Ok(())
    }

    /// A row of `gauges.csv`, if one is due now.
    pub fn sample_gauges(&mut self, sim: &Simulation) -> Result<(), RunError> {
        match &mut self.gauges {
            Some(g) => g.sample(sim),
            None => Ok(()),
        }
    }

    /// What is written, once every queued frame is on disk: for a checkpoint.
    pub fn state(&mut self, next_output: usize, wall_time_s: f64) -> Result<OutputState, RunError> {
        let fluid_frames = if self.vtk {
            self.fluid.sync()?
        } else {
            Vec::new()
        };
        let mut csv_lengths = vec![(TIMESERIES.to_string(), self.timeseries.len())];
        if let Some(b) = &self.bodies_csv {
            csv_lengths.push((BODIES_CSV.to_string(), b.len()));
        }
        if let Some(w) = &self.walls_csv {
            csv_lengths.push((WALLS_CSV.to_string(), w.len()));
        }
        for (name, p) in &self.probes {
            csv_lengths.push((format!("probes/{name}.csv"), p.len()));
        }
        if let Some(g) = &self.gauges {
            csv_lengths.push((GAUGES_CSV.to_string(), g.len()));
        }
        Ok(OutputState {
            frames: self.frames,
            next_output,
            fluid_frames,
            body_frames: self
                .bodies_pvd
                .as_ref()
                .map(|p| p.entries().to_vec())
                .unwrap_or_default(),
            boundary_frames: self
                .boundary_pvd
                .as_ref()
                .map(|p| p.entries().to_vec())
                .unwrap_or_default(),
            csv_lengths,
            wall_time_s,
        })
    }

    /// The output folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Waits until every frame is written and its hook done; the first write error, if
    /// any.
    pub fn finish(&mut self) -> Result<(), RunError> {
        self.fluid.close()
    }
}

/// Why a run's output cannot be reopened.
#[derive(Debug)]
pub enum Reopen {
    /// The checkpoint does not count a file the case writes.
    Missing(String),
    /// A file cannot be written.
    Write(RunError),
}

impl From<RunError> for Reopen {
    fn from(e: RunError) -> Self {
        Reopen::Write(e)
    }
}

impl Reopen {
    /// As the error of a resume from the checkpoint `path`.
    pub fn into_error(self, path: &Path) -> Result<RunError, CheckpointError> {
        match self {
            Reopen::Missing(file) => Err(CheckpointError::Mismatch {
                path: path.to_path_buf(),
                message: format!("it has no length for {file}, which the case writes"),
            }),
            Reopen::Write(e) => Ok(e),
        }
    }
}

/// A row of `bodies.csv` or `walls.csv`: time, name, the point's position, the angle,
/// the point's velocity, the rate of turn, and the fluid's force and moment sampled,
/// averaged and peak.
fn rigid_row(
    time: f64,
    name: &str,
    (p, angle, v, omega): (crate::math::Vec2, f64, crate::math::Vec2, f64),
    loads: [(crate::math::Vec2, f64); 3],
) -> String {
    use std::fmt::Write;
    let mut row = format!(
        "{time:.9e},{name},{:.9e},{:.9e},{angle:.9e},{:.9e},{:.9e},{omega:.9e}",
        p.x, p.y, v.x, v.y
    );
    for (f, m) in loads {
        // Writing into a String cannot fail.
        let _ = write!(row, ",{:.9e},{:.9e},{m:.9e}", f.x, f.y);
    }
    row
}
