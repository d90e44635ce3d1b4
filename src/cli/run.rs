//! `sphfsi run` and `sphfsi resume`: a case's run, or its continuation from a checkpoint,
//! and the message and exit code of its end.

use super::args::LiveRender;
use super::report::bad_input;
use super::signals;
use sphfsi::RunError;
use sphfsi::case::Case;
use sphfsi::run::{Error, RunOptions, run};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

pub fn cmd_run(
    path: &Path,
    out: Option<PathBuf>,
    set: &[String],
    quiet: bool,
    force: bool,
    render: &LiveRender,
) -> ExitCode {
    let render = match render.options() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let loaded = match Case::load(path, set) {
        Ok(l) => l,
        Err(e) => return bad_input(&e),
    };
    let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&loaded.case.name));
    let opts = RunOptions {
        out_dir: out_dir.clone(),
        quiet,
        interrupt: Some(signals::listen()),
        force,
        render,
        on_warning: Some(print_warning()),
        on_step: None,
    };
    finish(run(&loaded, &opts), &out_dir, quiet)
}

pub fn cmd_resume(dir: &Path, set: &[String], quiet: bool, render: &LiveRender) -> ExitCode {
    if let Err(e) = sphfsi::run::check_resume_overrides(set) {
        return bad_input(&e);
    }
    let render = match render.options() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let found = match sphfsi::checkpoint::store::newest_valid(dir) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    for s in &found.skipped {
        eprintln!("warning: {s}; resuming from the checkpoint before it");
    }
    if !quiet {
        println!(
            "resuming {} from {} (t = {:.6} s, step {})",
            dir.display(),
            found.path.display(),
            found.checkpoint.sim.time,
            found.checkpoint.sim.step
        );
    }
    let opts = RunOptions {
        out_dir: dir.to_path_buf(),
        quiet,
        interrupt: Some(signals::listen()),
        force: false,
        render,
        on_warning: Some(print_warning()),
        on_step: None,
    };
    finish(sphfsi::run::resume(found, set, &opts), dir, quiet)
}

/// Prints a health warning as the run gives it.
fn print_warning() -> sphfsi::run::WarningSink {
    std::sync::Arc::new(|w: &sphfsi::health::Warning| eprintln!("warning: {}", w.line()))
}

/// The message and exit code of a run's end.
fn finish(
    result: Result<sphfsi::output::summary::Summary, Error>,
    out_dir: &Path,
    quiet: bool,
) -> ExitCode {
    match result {
        Ok(s) => {
            if !quiet {
                println!(
                    "{}: {} fluid particles, {} steps to t = {:.4} s in {:.1} s ({:.2e} particle-steps/s); results in {}",
                    s.case,
                    s.fluid_particles,
                    s.steps,
                    s.end_time,
                    s.wall_time_s,
                    s.particle_steps_per_second,
                    out_dir.display()
                );
            }
            ExitCode::SUCCESS
        }
        Err(Error::Case(e)) => bad_input(&e),
        Err(Error::Checkpoint(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(Error::Render(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(Error::Run(e)) => {
            eprintln!("error: {e}");
            eprintln!("results written so far are in {}", out_dir.display());
            if matches!(e, RunError::Interrupted { .. }) {
                eprintln!("continue with: sphfsi resume {}", out_dir.display());
            }
            ExitCode::from(e.exit_code())
        }
    }
}
