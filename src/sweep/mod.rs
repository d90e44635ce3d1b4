//! Batch sweeps: one base case run over a grid (or a zip) of overridden keys, each run a
//! child process of the same binary, the results gathered into `summary.csv`.
//!
//! [`spec`] reads the sweep file (or the inline `--vary` form), [`expand`] turns it into
//! the list of runs with their folders, [`runner`] runs them N at a time and resumes,
//! [`metrics`] reduces each run's CSV files to numbers, [`summary`] writes the table and
//! [`report`] draws the metrics against the varied values.
//! docs/sweeps.md describes the file and the command.

pub mod axis;
pub mod expand;
pub mod inline;
pub mod metrics;
pub mod report;
pub mod runner;
pub mod spec;
pub mod summary;

use std::path::PathBuf;

pub use axis::Axis;
pub use expand::{RunPlan, expand, shard};
pub use metrics::{MetricSpec, Reduce, Source};
pub use spec::{Mode, Sweep};

/// A problem with a sweep itself (exit code 2): nothing has been run.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The sweep file could not be read.
    #[error("cannot read sweep file {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The sweep file does not parse or does not match the sweep schema.
    #[error("{origin}: {message}")]
    Parse {
        /// The sweep file.
        origin: String,
        /// The parser's message.
        message: String,
    },
    /// A key of the sweep with an impossible value.
    #[error("{origin}: `{key}`: {message}")]
    Invalid {
        /// The sweep file (or "--vary").
        origin: String,
        /// The sweep's key (`vary.discretization.dx`, `metric.peak_force.column`).
        key: String,
        /// What is wrong.
        message: String,
    },
    /// Runs for which the base case with the run's overrides does not load.
    #[error("{} of the sweep's runs would be invalid:\n{}", failures.len(), failures.join("\n"))]
    Runs {
        /// One line per failing value or run: what was set, and the case error.
        failures: Vec<String>,
    },
    /// The output folder cannot be written, or holds another sweep.
    #[error("{path}: {message}")]
    Output {
        /// The folder or file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}
