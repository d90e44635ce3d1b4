//! `sphfsi.run`, `sphfsi.resume` and `sphfsi.sweep`: the library's runs, writing the files
//! the CLI writes, with an optional callback after steps.
//!
//! The run goes on in a thread of its own; the calling thread waits with the GIL released
//! and looks at Python's signals every few tens of milliseconds. Ctrl-C (or any exception
//! a signal handler raises) asks the run to stop after its step, as the CLI's signal does:
//! it writes its checkpoint and summary, and the exception is raised once it has.

use crate::case::{PyCase, assignments, toml_literal};
use crate::errors::{case_error, raise, run_error};
use crate::simulation::{PySimulation, pool};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sphfsi::RunError;
use sphfsi::run::{Error, RunOptions, StepHook};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// A signal's number a Python handler noted before raising (`python -m sphfsi` notes
/// SIGTERM's 15); 0 means Ctrl-C's 2.
static NOTED: AtomicUsize = AtomicUsize::new(0);

/// Notes the signal a handler is about to raise an exception for (see `NOTED`).
#[pyfunction]
pub fn note_signal(signal: usize) {
    NOTED.store(signal, Ordering::Relaxed);
}

/// How often the waiting thread looks at Python's signals.
const POLL: Duration = Duration::from_millis(20);

/// Runs `work` in a thread of its own while this one waits without the GIL and looks at
/// Python's signals; the first exception their handlers raise sets `interrupt` to the
/// signal's number and is returned with the work's result.
fn supervised<T: Send>(
    py: Python<'_>,
    interrupt: &AtomicUsize,
    work: impl FnOnce() -> T + Send,
) -> (T, Option<PyErr>) {
    let mut pending: Option<PyErr> = None;
    let joined = py.detach(|| {
        std::thread::scope(|s| {
            let handle = s.spawn(work);
            while !handle.is_finished() {
                std::thread::sleep(POLL);
                if pending.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    let noted = NOTED.swap(0, Ordering::Relaxed);
                    interrupt.store(if noted == 0 { 2 } else { noted }, Ordering::Relaxed);
                    pending = Some(e);
                }
            }
            handle.join()
        })
    });
    match joined {
        Ok(v) => (v, pending),
        Err(panic) => std::panic::resume_unwind(panic),
    }
}

/// The step hook that calls `f(simulation)`: the run's simulation lent for the call.
fn hook(f: Py<PyAny>, raised: Arc<Mutex<Option<PyErr>>>) -> StepHook {
    Arc::new(move |sim: &mut sphfsi::Simulation| {
        Python::attach(|py| {
            let lent = Py::new(py, PySimulation::lent(sim)).map_err(|e| e.to_string())?;
            let called = f.call1(py, (lent.clone_ref(py),));
            lent.get().forget();
            called.map(|_| ()).map_err(|e| {
                let message = format!("the on_step callback raised {e}");
                *raised.lock().unwrap_or_else(|p| p.into_inner()) = Some(e);
                message
            })
        })
    })
}

/// What the caller asked of a run beyond its case.
struct Ask {
    threads: Option<usize>,
    progress: bool,
    on_step: Option<Py<PyAny>>,
    every: u64,
}

/// Runs `go` (a run or a resume) with the options `ask` gives and maps its end to the
/// folder's name or a Python exception.
fn drive(
    py: Python<'_>,
    out: &Path,
    ask: Ask,
    force: bool,
    go: impl FnOnce(&RunOptions) -> Result<sphfsi::output::summary::Summary, Error> + Send,
) -> PyResult<String> {
    if ask.every == 0 {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "every must be a positive number of steps",
        ));
    }
    let pool = pool(ask.threads)?;
    let interrupt = Arc::new(AtomicUsize::new(0));
    let raised = Arc::new(Mutex::new(None));
    let opts = RunOptions {
        out_dir: out.to_path_buf(),
        quiet: !ask.progress,
        interrupt: Some(interrupt.clone()),
        force,
        render: None,
        // As the CLI prints them.
        on_warning: Some(Arc::new(|w: &sphfsi::health::Warning| {
            eprintln!("warning: {}", w.line())
        })),
        on_step: ask.on_step.map(|f| (hook(f, raised.clone()), ask.every)),
    };
    let (result, pending) = supervised(py, &interrupt, || pool.install(|| go(&opts)));
    let refused = |e: String| raise(py, "refused", e, None, None, Some(out));
    match result {
        Ok(_) => match pending {
            Some(e) => Err(e),
            None => Ok(out.display().to_string()),
        },
        Err(Error::Case(e)) => Err(case_error(py, &e)),
        Err(Error::Checkpoint(e)) => Err(refused(e.to_string())),
        Err(Error::Render(e)) => Err(refused(e.to_string())),
        Err(Error::Run(e)) => Err(match (&e, pending) {
            (RunError::Interrupted { .. }, Some(p)) => p,
            (RunError::Stopped { .. }, _) => raised
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .take()
                .unwrap_or_else(|| run_error(py, &e, Some(out))),
            _ => run_error(py, &e, Some(out)),
        }),
    }
}

/// Runs `case` into `out` (default `out/<case name>`), as `sphfsi run` does; returns the
/// folder. See `sphfsi.run` for the arguments.
#[pyfunction]
#[pyo3(signature = (case, out=None, threads=None, progress=true, force=false, on_step=None, every=1))]
#[allow(clippy::too_many_arguments)]
pub fn run(
    py: Python<'_>,
    case: &PyCase,
    out: Option<PathBuf>,
    threads: Option<usize>,
    progress: bool,
    force: bool,
    on_step: Option<Py<PyAny>>,
    every: u64,
) -> PyResult<String> {
    let loaded = case.loaded.clone();
    let out = out.unwrap_or_else(|| PathBuf::from("out").join(&loaded.case.name));
    let ask = Ask {
        threads,
        progress,
        on_step,
        every,
    };
    drive(py, &out, ask, force, move |opts| sphfsi::run(&loaded, opts))
}

/// Continues the run in `dir` from its newest checkpoint, as `sphfsi resume` does.
#[pyfunction]
#[pyo3(signature = (dir, set=None, threads=None, progress=true, on_step=None, every=1))]
pub fn resume(
    py: Python<'_>,
    dir: PathBuf,
    set: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
    progress: bool,
    on_step: Option<Py<PyAny>>,
    every: u64,
) -> PyResult<String> {
    let overrides = assignments(set)?;
    sphfsi::run::check_resume_overrides(&overrides).map_err(|e| case_error(py, &e))?;
    let found = sphfsi::checkpoint::store::newest_valid(&dir)
        .map_err(|e| raise(py, "refused", e.to_string(), None, None, Some(&dir)))?;
    for s in &found.skipped {
        eprintln!("warning: {s}; resuming from the checkpoint before it");
    }
    let ask = Ask {
        threads,
        progress,
        on_step,
        every,
    };
    drive(py, &dir, ask, false, move |opts| {
        sphfsi::run::resume(found, &overrides, opts)
    })
}

/// A sweep error as a `CaseError` (nothing was run: the sweep's input is wrong).
fn sweep_error(py: Python<'_>, e: &sphfsi::sweep::SweepError) -> PyErr {
    let err = crate::errors::CaseError::new_err(e.to_string());
    let key = match e {
        sphfsi::sweep::SweepError::Invalid { key, .. } => Some(key.clone()),
        _ => None,
    };
    let _ = err.value(py).setattr("key", key);
    let _ = err.value(py).setattr("line", None::<usize>);
    let _ = err.value(py).setattr("origin", None::<String>);
    err
}

/// Runs a sweep (see `sphfsi.sweep`); returns the path of its `summary.csv`.
#[pyfunction]
#[pyo3(signature = (base, vary=None, set=None, zip=false, out=None, jobs=None, threads=None, progress=true))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    base: &Bound<'_, PyAny>,
    vary: Option<&Bound<'_, PyDict>>,
    set: Option<&Bound<'_, PyAny>>,
    zip: bool,
    out: Option<PathBuf>,
    jobs: Option<usize>,
    threads: Option<usize>,
    progress: bool,
) -> PyResult<String> {
    use sphfsi::sweep::runner::{self, Options};
    use sphfsi::sweep::{Mode, Sweep};
    if jobs == Some(0) || threads == Some(0) {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "jobs and threads must be positive numbers",
        ));
    }
    let fixed = assignments(set)?;
    // A Case object's text goes into the sweep's folder: the runs read it from there.
    let (path, folder) = match base.extract::<PyCase>() {
        Ok(case) => {
            let dir = out
                .clone()
                .unwrap_or_else(|| Path::new("out/sweeps").join(&case.loaded.case.name));
            std::fs::create_dir_all(&dir).map_err(|e| {
                raise(
                    py,
                    "failed",
                    format!("cannot create {}: {e}", dir.display()),
                    None,
                    None,
                    Some(&dir),
                )
            })?;
            let path = dir.join("base.toml");
            std::fs::write(&path, &case.loaded.text).map_err(|e| {
                raise(
                    py,
                    "failed",
                    format!("cannot write {}: {e}", path.display()),
                    None,
                    None,
                    Some(&dir),
                )
            })?;
            (path, Some(dir))
        }
        Err(_) => (base.extract::<PathBuf>()?, out.clone()),
    };
    let sweep = match vary {
        None => Sweep::load(&path).and_then(|mut s| {
            s.set.extend(sphfsi::sweep::inline::parse_set(&fixed)?);
            Ok(s)
        }),
        Some(vary) => {
            let mut axes = Vec::new();
            for (k, values) in vary.iter() {
                let key: String = k.extract()?;
                let list: Vec<String> = values
                    .try_iter()?
                    .map(|v| toml_literal(&v?))
                    .collect::<PyResult<_>>()?;
                axes.push(format!("{key}={}", list.join(",")));
            }
            let mode = if zip { Mode::Zip } else { Mode::Grid };
            Sweep::inline(&path, &axes, &fixed, mode)
        }
    }
    .map_err(|e| sweep_error(py, &e))?;
    let prepared = runner::prepare(sweep).map_err(|e| sweep_error(py, &e))?;
    let out = folder.unwrap_or_else(|| Path::new("out/sweeps").join(&prepared.sweep.name));
    runner::claim_folder(&prepared, &out).map_err(|e| sweep_error(py, &e))?;
    let (jobs, threads) = runner::parallelism(jobs, threads);
    let executable: PathBuf = py.import("sys")?.getattr("executable")?.extract()?;
    let opts = Options {
        out: out.clone(),
        jobs,
        threads,
        quiet: !progress,
        shard: None,
        launcher: vec![executable.into(), "-m".into(), "sphfsi".into()],
    };
    let interrupt = Arc::new(AtomicUsize::new(0));
    let (result, pending) = supervised(py, &interrupt, || {
        runner::run_sweep(&prepared, &opts, &interrupt)
    });
    result.map_err(|e| sweep_error(py, &e))?;
    if let Some(e) = pending {
        return Err(e);
    }
    Ok(runner::summary_path(&out, None).display().to_string())
}
