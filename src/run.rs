//! The time loop of `sphfsi run` and `sphfsi resume`: advance, write output at output
//! times and checkpoints at checkpoint times, stop cleanly on divergence, a signal or
//! `time.max_steps`, and always leave a `summary.json`.
//!
//! Checkpoints are taken at the end of the first step at or past each checkpoint time,
//! without shortening any step: a run with checkpoints takes the same steps as one
//! without, and a resumed run the same as one never stopped.

use crate::case::{Case, LoadedCase};
use crate::checkpoint::store::{self, Found};
use crate::checkpoint::{Checkpoint, CheckpointError};
use crate::error::{CaseError, RunError};
use crate::health::Warning;
use crate::output::files::RunFiles;
use crate::output::folder;
use crate::output::progress::Progress;
use crate::output::summary::Summary;
use crate::output::write_atomic;
use crate::output::writer::FrameHook;
use crate::render::RenderError;
use crate::render::live::Live;
use crate::simulation::Simulation;
use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

pub use crate::output::files::BODIES_HEADER;

/// The keys a resumed run may change: they decide when the run stops or checkpoints,
/// nothing of the state a step reads.
pub const RESUMABLE_KEYS: [&str; 3] = ["time.end", "time.max_steps", "time.checkpoint_interval"];

/// How to run.
#[derive(Clone, Default)]
pub struct RunOptions {
    /// Output folder.
    pub out_dir: PathBuf,
    /// No progress bar.
    pub quiet: bool,
    /// Set to a signal's number (2 for Ctrl-C, 15 for SIGTERM) to stop after the current
    /// step with a checkpoint, keeping all output.
    pub interrupt: Option<Arc<AtomicUsize>>,
    /// Write into a folder holding another case's results, or other files.
    pub force: bool,
    /// Draw each fluid frame as a picture as it is written (`--render`): the field, size
    /// and range of these options.
    pub render: Option<crate::render::Options>,
    /// Told of each health warning when it is first given (the CLI prints it).
    pub on_warning: Option<WarningSink>,
    /// Called with the simulation at a new run's start (after its first frame) and after
    /// every `N`-th step (`step % N == 0`), before that step's checkpoint: where a driving
    /// program (the Python package) looks at the state and sets its own loads on the
    /// bodies ([`Simulation::set_applied_load`]). An `Err` ends the run as a signal does,
    /// with a checkpoint ([`RunError::Stopped`]).
    pub on_step: Option<(StepHook, u64)>,
}

/// What [`RunOptions::on_step`] calls.
pub type StepHook = Arc<dyn Fn(&mut Simulation) -> Result<(), String> + Send + Sync>;

/// Where the health monitor's warnings go as they happen.
pub type WarningSink = Arc<dyn Fn(&Warning) + Send + Sync>;

impl RunOptions {
    /// Calls the step hook when it is due after the current step.
    fn step_hook(&self, sim: &mut Simulation, fresh: bool) -> Result<(), RunError> {
        let Some((hook, every)) = &self.on_step else {
            return Ok(());
        };
        if !(fresh || sim.step.is_multiple_of((*every).max(1))) {
            return Ok(());
        }
        hook(sim).map_err(|message| RunError::Stopped {
            time: sim.time,
            step: sim.step,
            message,
        })
    }

    fn signal(&self) -> Option<i32> {
        let s = self.interrupt.as_ref()?.load(Ordering::Relaxed);
        (s != 0).then_some(s as i32)
    }

    /// The pictures' hook, refused before anything is written if the case cannot give
    /// them.
    fn hook(&self, sim: &Simulation) -> Result<Option<Box<dyn FrameHook>>, RenderError> {
        let Some(r) = &self.render else {
            return Ok(None);
        };
        let live = Live::new(&self.out_dir, r, sim)?;
        Ok(Some(Box::new(live)))
    }
}

/// Why `run` or `resume` failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input (exit code 2).
    #[error(transparent)]
    Case(#[from] CaseError),
    /// A checkpoint that cannot be resumed (exit code 2).
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// Pictures asked for that the case cannot give (exit code 2).
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The run stopped early or could not write (exit code: [`RunError::exit_code`]).
    #[error(transparent)]
    Run(#[from] RunError),
}

/// Runs a loaded case to its end time, writing into `opts.out_dir`.
pub fn run(loaded: &LoadedCase, opts: &RunOptions) -> Result<Summary, Error> {
    let started = Instant::now();
    folder::claim(&opts.out_dir, &loaded.case.name, opts.force)?;
    let mut sim = Simulation::new(loaded)?;
    let hook = opts.hook(&sim)?;
    let settled = sim.settle_unless(|| opts.signal());
    let files = RunFiles::create(&opts.out_dir, &sim, &loaded.text, hook)?;
    Loop::from_start(sim, files, &loaded.text, (0.0, started), None).start(settled, opts)
}

/// Refuses `--set` of a key a resumed run cannot change.
pub fn check_resume_overrides(overrides: &[String]) -> Result<(), CaseError> {
    for a in overrides {
        let key = a.split('=').next().unwrap_or("").trim();
        if !RESUMABLE_KEYS.contains(&key) {
            return Err(CaseError::Override {
                assignment: a.clone(),
                message: format!(
                    "`{key}` cannot change when a run is resumed (its particles, spacing and scheme are in the checkpoint); only {} can",
                    RESUMABLE_KEYS.join(", ")
                ),
            });
        }
    }
    Ok(())
}

/// Continues the run in `opts.out_dir` from its checkpoint `found` (see
/// [`store::newest_valid`]), with `overrides` of [`RESUMABLE_KEYS`], appending to its
/// output. Nothing is written before the checkpoint, the case and the overrides are
/// known to fit.
pub fn resume(found: Found, overrides: &[String], opts: &RunOptions) -> Result<Summary, Error> {
    let started = Instant::now();
    check_resume_overrides(overrides)?;
    let Found {
        checkpoint, path, ..
    } = found;
    let mismatch = |message: String| CheckpointError::Mismatch {
        path: path.clone(),
        message,
    };
    let origin = opts.out_dir.join("case.toml").display().to_string();
    let loaded = Case::from_text(&checkpoint.case_text, &origin, overrides)?;
    let mut sim = Simulation::new(&loaded)?;
    sim.restore(checkpoint.sim).map_err(mismatch)?;
    let hook = opts.hook(&sim)?;
    let output = checkpoint.output;
    if sim.is_settling() {
        // Nothing of the run proper was written: the rest of the settling phase, then the
        // run's output from its start, as a run never stopped writes it.
        let settled = sim.settle_unless(|| opts.signal());
        let files = RunFiles::create_keeping_checkpoints(&opts.out_dir, &sim, &loaded.text, hook)?;
        let timing = (output.wall_time_s, started);
        let state = Loop::from_start(sim, files, &loaded.text, timing, Some(path.clone()));
        return state.start(settled, opts);
    }
    let files = match RunFiles::reopen(&opts.out_dir, &sim, &loaded.text, &output, hook) {
        Ok(f) => f,
        Err(e) => {
            return Err(match e.into_error(&path) {
                Ok(write) => Error::Run(write),
                Err(mismatch) => Error::Checkpoint(mismatch),
            });
        }
    };
    let state = Loop {
        sim,
        files,
        case_text: &loaded.text,
        next_output: output.next_output,
        wall_before: output.wall_time_s,
        started,
        checkpoint: Some(path.clone()),
    };
    state.drive(Ok(()), opts)
}

/// A run between its start (or its checkpoint) and its end.
struct Loop<'a> {
    sim: Simulation,
    files: RunFiles,
    case_text: &'a str,
    next_output: usize,
    wall_before: f64,
    started: Instant,
    /// The last checkpoint written (or resumed from).
    checkpoint: Option<PathBuf>,
}

impl<'a> Loop<'a> {
    /// A run whose output starts at t = 0 (a new run, or one resumed while it settled):
    /// `wall_before` seconds spent before `started`, the checkpoint it was resumed from.
    fn from_start(
        sim: Simulation,
        files: RunFiles,
        case_text: &'a str,
        (wall_before, started): (f64, Instant),
        checkpoint: Option<PathBuf>,
    ) -> Self {
        Loop {
            sim,
            files,
            case_text,
            next_output: 1,
            wall_before,
            started,
            checkpoint,
        }
    }

    fn wall_time(&self) -> f64 {
        self.wall_before + self.started.elapsed().as_secs_f64()
    }

    fn write_checkpoint(&mut self) -> Result<(), RunError> {
        let output = self.files.state(self.next_output, self.wall_time())?;
        let state = Checkpoint {
            case_text: Cow::Borrowed(self.case_text),
            sim: self.sim.snapshot(),
            output,
        };
        let t = Instant::now();
        let out = self.files.dir().to_path_buf();
        self.checkpoint = Some(store::write(&out, self.sim.step, &state)?);
        self.sim.phases.output += t.elapsed().as_secs_f64();
        Ok(())
    }

    /// The run from its t = 0 on, after the settling phase ended with `settled` (a signal
    /// there leaves the simulation settling: the run then ends with a checkpoint of it).
    fn start(mut self, settled: Result<(), RunError>, opts: &RunOptions) -> Result<Summary, Error> {
        let first = settled
            .and_then(|_| self.files.frame(&mut self.sim))
            .and_then(|_| self.files.sample_gauges(&self.sim))
            .and_then(|_| opts.step_hook(&mut self.sim, true));
        self.drive(first, opts)
    }

    fn drive(mut self, first: Result<(), RunError>, opts: &RunOptions) -> Result<Summary, Error> {
        let time = &self.sim.case.time;
        let (end, interval) = (time.end, time.output_interval);
        let max_steps = time.max_steps.unwrap_or(u64::MAX);
        let every = time.checkpoint_interval;
        let tol = 1e-9 * interval;
        // The first checkpoint time after now.
        let after = |t: f64, c: f64| ((t / c + 1e-9).floor() + 1.0) * c;
        let mut next_checkpoint = every.map(|c| after(self.sim.time, c));
        let progress = Progress::new(end, opts.quiet);
        let steps_before = self.sim.step;
        // Warnings given before a checkpoint this run resumes from were told then.
        let mut told = self.sim.health.warnings.len();
        let mut outcome = first;
        while outcome.is_ok() && self.sim.time < end - tol && self.sim.step < max_steps {
            if let Some(signal) = opts.signal() {
                outcome = Err(RunError::Interrupted {
                    time: self.sim.time,
                    step: self.sim.step,
                    signal,
                });
                break;
            }
            let target = (self.next_output as f64 * interval).min(end);
            if let Err(e) = self.sim.advance(target - self.sim.time) {
                outcome = Err(e);
                break;
            }
            if self.sim.time >= target - tol {
                self.sim.time = self.sim.time.max(target);
                let t = Instant::now();
                outcome = self.files.frame(&mut self.sim);
                self.sim.phases.output += t.elapsed().as_secs_f64();
                self.next_output += 1;
                self.sim.watch_output();
            }
            if outcome.is_ok() {
                outcome = self.files.sample_gauges(&self.sim);
            }
            while let Some(w) = self.sim.health.warnings.get(told) {
                told += 1;
                if let Some(sink) = &opts.on_warning {
                    progress.suspend(|| sink(w));
                }
                if self.sim.health_plan().stop_on_warning && outcome.is_ok() {
                    outcome = Err(RunError::Unhealthy {
                        time: self.sim.time,
                        step: self.sim.step,
                        message: format!("{}: {}", w.quantity.name(), w.message),
                    });
                }
            }
            if outcome.is_ok() {
                outcome = opts.step_hook(&mut self.sim, false);
            }
            if let (Some(at), Some(c)) = (next_checkpoint, every)
                && outcome.is_ok()
                && self.sim.time >= at - tol
            {
                outcome = self.write_checkpoint();
                next_checkpoint = Some(after(self.sim.time, c));
            }
            if self.sim.step.is_multiple_of(64) {
                let rate =
                    (self.sim.step - steps_before) as f64 / self.started.elapsed().as_secs_f64();
                progress.update(self.sim.time, self.sim.step, rate);
            }
        }
        progress.finish();
        // A signal leaves a checkpoint to resume from (in the settling phase too: the
        // simulation is then still settling, and its checkpoint says so); so does a
        // completed run with checkpoints (to go on past its end with `--set time.end`).
        let wants_checkpoint = match &outcome {
            Err(RunError::Interrupted { .. } | RunError::Stopped { .. }) => true,
            Ok(()) => every.is_some(),
            Err(_) => false,
        };
        if wants_checkpoint && let Err(e) = self.write_checkpoint() {
            outcome = Err(e);
        }
        // Every frame is on disk before the summary says how the run ended.
        let written = self.files.finish();
        if outcome.is_ok() {
            outcome = written;
        }
        let summary = self.summary(&outcome);
        let json = serde_json::to_string_pretty(&summary).expect("summary serialises");
        // On a full disk the summary may fail too: the first error says what happened.
        let summary_written = write_atomic(&self.files.dir().join("summary.json"), json.as_bytes());
        outcome?;
        summary_written?;
        Ok(summary)
    }

    fn summary(&self, outcome: &Result<(), RunError>) -> Summary {
        let sim = &self.sim;
        let wall = self.wall_time();
        Summary {
            version: env!("CARGO_PKG_VERSION").to_string(),
            case: sim.case.name.clone(),
            status: match outcome {
                Ok(()) => "completed",
                Err(RunError::Diverged { .. }) => "diverged",
                Err(RunError::Unhealthy { .. }) => "unhealthy",
                Err(RunError::Interrupted { .. }) => "interrupted",
                Err(RunError::Stopped { .. }) => "stopped",
                Err(RunError::Output { .. }) => "failed",
            }
            .to_string(),
            message: outcome.as_ref().err().map(|e| e.to_string()),
            fluid_particles: sim.fluid.len(),
            boundary_particles: sim.boundary.len(),
            removed_particles: sim.removed,
            escaped_particles: sim.lost,
            escaped_mass: sim.escaped_mass,
            h: sim.scheme().h,
            dx: sim.scheme().dx,
            sound_speed: sim.scheme().c0,
            end_time: sim.time,
            steps: sim.step,
            frames: self.files.frames,
            wall_time_s: wall,
            particle_steps_per_second: sim.fluid.len() as f64 * sim.step as f64 / wall.max(1e-9),
            threads: rayon::current_num_threads(),
            max_wall_penetration: sim.health.max_wall_penetration,
            time_of_max_wall_penetration: sim.health.time_of_max_wall_penetration,
            warnings: sim.health.warnings.clone(),
            phases: sim.phases,
            checkpoint: self
                .checkpoint
                .as_deref()
                .map(relative_to(self.files.dir())),
        }
    }
}

/// `path` relative to `dir`, as text.
fn relative_to(dir: &Path) -> impl Fn(&Path) -> String + '_ {
    move |path| path.strip_prefix(dir).unwrap_or(path).display().to_string()
}
