//! The time loop of `sphfsi run`: advance, write output at output times, stop cleanly on
//! divergence, interruption or `time.max_steps`, and always leave a `summary.json`.

use crate::case::LoadedCase;
use crate::diagnostics::Diagnostics;
use crate::error::{CaseError, RunError};
use crate::output::csv::CsvWriter;
use crate::output::probes::Probe;
use crate::output::progress::Progress;
use crate::output::summary::Summary;
use crate::output::vtk::{PvdSeries, write_bodies, write_boundary};
use crate::output::writer::FrameWriter;
use crate::output::{create_dir, write_atomic};
use crate::simulation::Simulation;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Columns of `bodies.csv`.
pub const BODIES_HEADER: &str = "time,body,x,y,angle,vx,vy,omega,fluid_fx,fluid_fy,fluid_torque";

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Output folder.
    pub out_dir: PathBuf,
    /// No progress bar.
    pub quiet: bool,
    /// Set to true (e.g. by Ctrl-C) to stop after the current step, keeping all output.
    pub interrupt: Option<Arc<AtomicBool>>,
}

/// Why `run` failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input (exit code 2).
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The run stopped early (exit code 3 or 130) or could not write.
    #[error(transparent)]
    Run(#[from] RunError),
}

struct Writer {
    dir: PathBuf,
    fluid: FrameWriter,
    bodies_pvd: Option<PvdSeries>,
    bodies_csv: Option<CsvWriter>,
    timeseries: CsvWriter,
    probes: Vec<Probe>,
    vtk: bool,
    frames: usize,
}

impl Writer {
    fn new(dir: &Path, sim: &Simulation, resolved_case: &str) -> Result<Self, RunError> {
        create_dir(dir)?;
        write_atomic(&dir.join("case.toml"), resolved_case.as_bytes())?;
        let vtk = sim.case.output.vtk;
        for sub in ["fluid", "boundary"] {
            let d = dir.join(sub);
            if d.exists() {
                std::fs::remove_dir_all(&d).map_err(|e| RunError::output(&d, e))?;
            }
        }
        if vtk {
            create_dir(&dir.join("fluid"))?;
            create_dir(&dir.join("boundary"))?;
            write_boundary(&dir.join("boundary/boundary_000000.vtu"), &sim.boundary)?;
            PvdSeries::new(dir.join("boundary.pvd"))
                .push(0.0, "boundary/boundary_000000.vtu".into())?;
        }
        let has_bodies = !sim.case.bodies.is_empty();
        let d = dir.join("bodies");
        if d.exists() {
            std::fs::remove_dir_all(&d).map_err(|e| RunError::output(&d, e))?;
        }
        if has_bodies && vtk {
            create_dir(&dir.join("bodies"))?;
        }
        let mut probes = Vec::new();
        if !sim.case.probes.is_empty() {
            let d = create_dir(&dir.join("probes"))?;
            for (name, spec) in &sim.case.probes {
                probes.push(Probe::create(&d, name, spec, sim.case.energy.is_some())?);
            }
        }
        Ok(Self {
            probes,
            dir: dir.to_path_buf(),
            fluid: FrameWriter::new(PvdSeries::new(dir.join("fluid.pvd"))),
            bodies_pvd: (has_bodies && vtk).then(|| PvdSeries::new(dir.join("bodies.pvd"))),
            bodies_csv: if has_bodies {
                Some(CsvWriter::create(&dir.join("bodies.csv"), BODIES_HEADER)?)
            } else {
                None
            },
            timeseries: CsvWriter::create(&dir.join("timeseries.csv"), Diagnostics::HEADER)?,
            vtk,
            frames: 0,
        })
    }

    fn frame(&mut self, sim: &mut Simulation) -> Result<(), RunError> {
        sim.refresh_pressure();
        self.timeseries.row(&sim.diagnostics().csv_row())?;
        if self.vtk {
            let name = format!("fluid/fluid_{:06}.vtu", self.frames);
            let path = self.dir.join(&name);
            self.fluid.fluid_frame(path, name, sim.time, &sim.fluid)?;
        }
        if let Some(csv) = &mut self.bodies_csv {
            for b in sim.bodies() {
                csv.row(&format!(
                    "{:.9e},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}",
                    sim.time,
                    b.name,
                    b.position.x,
                    b.position.y,
                    b.angle,
                    b.velocity.x,
                    b.velocity.y,
                    b.angular_velocity,
                    b.fluid_force.x,
                    b.fluid_force.y,
                    b.fluid_torque
                ))?;
            }
        }
        if let Some(pvd) = &mut self.bodies_pvd {
            let name = format!("bodies/bodies_{:06}.vtu", self.frames);
            write_bodies(&self.dir.join(&name), sim)?;
            pvd.push(sim.time, name)?;
        }
        for p in &mut self.probes {
            p.write(sim)?;
        }
        self.frames += 1;
        Ok(())
    }
}

/// Runs a loaded case to its end time, writing into `opts.out_dir`.
pub fn run(loaded: &LoadedCase, opts: &RunOptions) -> Result<Summary, Error> {
    let started = Instant::now();
    let mut sim = Simulation::new(loaded)?;
    let settled = sim.settle_unless(|| {
        opts.interrupt
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
    });
    let mut writer = Writer::new(&opts.out_dir, &sim, &loaded.text)?;
    let end = sim.case.time.end;
    let interval = sim.case.time.output_interval;
    let max_steps = sim.case.time.max_steps.unwrap_or(u64::MAX);
    let progress = Progress::new(end, opts.quiet);

    let mut outcome: Result<(), RunError> = settled.and_then(|_| writer.frame(&mut sim));
    let mut next_output = 1usize;
    let tol = 1e-9 * interval;
    while outcome.is_ok() && sim.time < end - tol && sim.step < max_steps {
        if opts
            .interrupt
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
        {
            outcome = Err(RunError::Interrupted {
                time: sim.time,
                step: sim.step,
            });
            break;
        }
        let target = (next_output as f64 * interval).min(end);
        if let Err(e) = sim.advance(target - sim.time) {
            outcome = Err(e);
            break;
        }
        if sim.time >= target - tol {
            sim.time = sim.time.max(target);
            let t = Instant::now();
            outcome = writer.frame(&mut sim);
            sim.phases.output += t.elapsed().as_secs_f64();
            next_output += 1;
        }
        if sim.step % 64 == 0 {
            progress.update(
                sim.time,
                sim.step,
                sim.step as f64 / started.elapsed().as_secs_f64(),
            );
        }
    }
    progress.finish();
    // Every frame is on disk before the summary says how the run ended.
    let written = writer.fluid.finish();
    if outcome.is_ok() {
        outcome = written;
    }

    let wall = started.elapsed().as_secs_f64();
    let summary = Summary {
        version: env!("CARGO_PKG_VERSION").to_string(),
        case: sim.case.name.clone(),
        status: match &outcome {
            Ok(()) => "completed",
            Err(RunError::Diverged { .. }) => "diverged",
            Err(RunError::Interrupted { .. }) => "interrupted",
            Err(RunError::Output { .. }) => "failed",
        }
        .to_string(),
        message: outcome.as_ref().err().map(|e| e.to_string()),
        fluid_particles: sim.fluid.len(),
        boundary_particles: sim.boundary.len(),
        removed_particles: sim.removed,
        lost_particles: sim.lost,
        h: sim.scheme().h,
        dx: sim.scheme().dx,
        sound_speed: sim.scheme().c0,
        end_time: sim.time,
        steps: sim.step,
        frames: writer.frames,
        wall_time_s: wall,
        particle_steps_per_second: sim.fluid.len() as f64 * sim.step as f64 / wall.max(1e-9),
        threads: rayon::current_num_threads(),
        phases: sim.phases,
    };
    let json = serde_json::to_string_pretty(&summary).expect("summary serialises");
    write_atomic(&opts.out_dir.join("summary.json"), json.as_bytes())?;
    outcome?;
    Ok(summary)
}
