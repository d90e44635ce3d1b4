//! `summary.csv`: one row per run (folder, each varied value, status, wall time, steps,
//! particles, each metric), rewritten whole through a rename so it is never half written.

use super::expand::RunPlan;
use super::spec::Sweep;
use crate::output::write_atomic;
use std::path::Path;
use toml::Value;

/// How a run of the sweep stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// Not run yet (or its folder is from another case text).
    Pending,
    /// Completed to its end time.
    Done,
    /// Diverged; the message says when.
    Diverged(String),
    /// Stopped on a health warning (`time.stop_on_warning`); the message says which.
    Unhealthy(String),
    /// Interrupted (Ctrl-C, SIGTERM).
    Interrupted(String),
    /// Failed: bad input, unwritable output, a crash; the message says which.
    Failed(String),
}

impl Status {
    /// The word in the `status` column.
    pub fn word(&self) -> &'static str {
        match self {
            Status::Pending => "pending",
            Status::Done => "done",
            Status::Diverged(_) => "diverged",
            Status::Unhealthy(_) => "unhealthy",
            Status::Interrupted(_) => "interrupted",
            Status::Failed(_) => "failed",
        }
    }

    fn message(&self) -> &str {
        match self {
            Status::Diverged(m)
            | Status::Unhealthy(m)
            | Status::Interrupted(m)
            | Status::Failed(m) => m,
            _ => "",
        }
    }
}

/// One row of `summary.csv`.
#[derive(Debug, Clone)]
pub struct Row {
    /// How the run stands.
    pub status: Status,
    /// From the run's `summary.json`, when it has one.
    pub end_time: Option<f64>,
    /// Wall time (s).
    pub wall_time_s: Option<f64>,
    /// Steps taken.
    pub steps: Option<u64>,
    /// Fluid particles.
    pub particles: Option<u64>,
    /// Deepest penetration beyond a wall or body face (dx).
    pub max_wall_penetration: Option<f64>,
    /// Fluid particles that left the domain over an open side (splash).
    pub escaped_particles: Option<u64>,
    /// The health warnings: their count and quantities (`2: density_spread
    /// wall_penetration`), empty for none.
    pub warnings: Option<String>,
    /// Each metric, in the sweep's order (`None` where it could not be taken).
    pub metrics: Vec<Option<f64>>,
}

impl Row {
    /// A run not yet run.
    pub fn pending(n_metrics: usize) -> Row {
        Row {
            status: Status::Pending,
            end_time: None,
            wall_time_s: None,
            steps: None,
            particles: None,
            max_wall_penetration: None,
            escaped_particles: None,
            warnings: None,
            metrics: vec![None; n_metrics],
        }
    }
}

fn cell(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\"").replace('\n', " "))
    } else {
        s.to_string()
    }
}

fn opt<T: ToString>(v: &Option<T>) -> String {
    v.as_ref().map_or(String::new(), ToString::to_string)
}

/// The table's text.
pub fn table(sweep: &Sweep, runs: &[RunPlan], rows: &[Row]) -> String {
    let mut head = vec!["folder".to_string()];
    head.extend(sweep.axes.iter().map(|a| a.key.clone()));
    head.extend(
        [
            "status",
            "end_time",
            "wall_time_s",
            "steps",
            "particles",
            "max_wall_penetration",
            "escaped_particles",
            "warnings",
        ]
        .map(String::from),
    );
    head.extend(sweep.metrics.iter().map(|m| m.name.clone()));
    head.push("message".into());
    let mut out = head.iter().map(|h| quote(h)).collect::<Vec<_>>().join(",");
    out.push('\n');
    for (run, row) in runs.iter().zip(rows) {
        let mut cells = vec![run.folder.clone()];
        cells.extend(run.values.iter().map(cell));
        cells.push(row.status.word().into());
        cells.push(opt(&row.end_time));
        cells.push(opt(&row.wall_time_s));
        cells.push(opt(&row.steps));
        cells.push(opt(&row.particles));
        cells.push(opt(&row.max_wall_penetration));
        cells.push(opt(&row.escaped_particles));
        cells.push(row.warnings.clone().unwrap_or_default());
        cells.extend(row.metrics.iter().map(opt));
        cells.push(row.status.message().to_string());
        out.push_str(&cells.iter().map(|c| quote(c)).collect::<Vec<_>>().join(","));
        out.push('\n');
    }
    out
}

/// Writes the table to `path` through a temporary file and a rename.
pub fn write(path: &Path, sweep: &Sweep, runs: &[RunPlan], rows: &[Row]) -> Result<(), String> {
    write_atomic(path, table(sweep, runs, rows).as_bytes()).map_err(|e| e.to_string())
}
