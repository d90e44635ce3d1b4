//! The library's errors as Python exceptions: `CaseError` (bad input, with `.key` and
//! `.line`) and `RunError` (a run that stopped early, with `.status`, `.time`, `.step`).

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    sphfsi,
    CaseError,
    PyException,
    "A case that cannot run: an unknown key, a wrong type, an impossible value, a file that \
     cannot be read. `.key` is the dotted key (or None), `.line` its line in the case text \
     (or None), `.origin` the file."
);
create_exception!(
    sphfsi,
    RunError,
    PyException,
    "A run that stopped before its end time: `.status` is \"diverged\", \"unhealthy\", \
     \"failed\" (output not written), \"interrupted\" or \"refused\" (a checkpoint or an option \
     the run cannot take); `.time` and `.step` where it stopped (None when it never started); \
     `.out` its folder (None for a Simulation)."
);

/// The Python exception of a case error.
pub fn case_error(py: Python<'_>, e: &sphfsi::CaseError) -> PyErr {
    let err = CaseError::new_err(e.to_string());
    let v = err.value(py);
    let origin = match e {
        sphfsi::CaseError::Parse { origin, .. } | sphfsi::CaseError::Invalid { origin, .. } => {
            Some(origin.clone())
        }
        sphfsi::CaseError::Read { path, .. }
        | sphfsi::CaseError::NotText { path, .. }
        | sphfsi::CaseError::Folder { path, .. } => Some(path.display().to_string()),
        sphfsi::CaseError::Override { .. } => None,
    };
    let _ = v.setattr("key", e.key());
    let _ = v.setattr("line", e.line());
    let _ = v.setattr("origin", origin);
    err
}

/// The Python exception of a run error (`out`: the run's folder).
pub fn run_error(py: Python<'_>, e: &sphfsi::RunError, out: Option<&std::path::Path>) -> PyErr {
    use sphfsi::RunError as R;
    let (status, time, step) = match e {
        R::Diverged { time, step, .. } => ("diverged", Some(*time), Some(*step)),
        R::Unhealthy { time, step, .. } => ("unhealthy", Some(*time), Some(*step)),
        R::Interrupted { time, step, .. } => ("interrupted", Some(*time), Some(*step)),
        R::Stopped { time, step, .. } => ("stopped", Some(*time), Some(*step)),
        R::Output { .. } => ("failed", None, None),
    };
    raise(py, status, e.to_string(), time, step, out)
}

/// A `RunError` with these attributes.
pub fn raise(
    py: Python<'_>,
    status: &str,
    message: String,
    time: Option<f64>,
    step: Option<u64>,
    out: Option<&std::path::Path>,
) -> PyErr {
    let err = RunError::new_err(message);
    let v = err.value(py);
    let _ = v.setattr("status", status);
    let _ = v.setattr("time", time);
    let _ = v.setattr("step", step);
    let _ = v.setattr("out", out.map(|p| p.display().to_string()));
    err
}
