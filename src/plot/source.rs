//! The rows a plot draws: `timeseries.csv`, one body's rows of `bodies.csv`, or one output
//! time of a probe's file, read as numbers (an empty cell, a probe's point outside the
//! water, is NaN).

use super::PlotError;
use crate::case::Case;
use std::path::{Path, PathBuf};

/// Which file, and which of its rows.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// `timeseries.csv`, every row.
    Timeseries,
    /// `bodies.csv`, the rows of this body.
    Body(String),
    /// `walls.csv`, the rows of this wall.
    Wall(String),
    /// `gauges.csv`, every row: one column of elevation (m) per gauge.
    Gauges,
    /// `probes/<name>.csv`, the rows of the output time nearest `at`.
    Probe {
        /// The probe.
        name: String,
        /// The time asked for (s).
        at: f64,
    },
    /// `probes/<name>.csv`, the rows of the point nearest `s` along the line: a time
    /// series.
    ProbePoint {
        /// The probe.
        name: String,
        /// The distance asked for (m).
        s: f64,
    },
}

impl Source {
    /// The file's path relative to the run's folder.
    pub fn file(&self) -> String {
        match self {
            Source::Timeseries => "timeseries.csv".into(),
            Source::Body(_) => "bodies.csv".into(),
            Source::Wall(_) => "walls.csv".into(),
            Source::Gauges => crate::output::gauges::GAUGES_CSV.into(),
            Source::Probe { name, .. } | Source::ProbePoint { name, .. } => {
                format!("probes/{name}.csv")
            }
        }
    }

    /// The column plotted along x unless `--vs` says otherwise.
    pub fn default_vs(&self) -> &'static str {
        match self {
            Source::Probe { .. } => "s",
            _ => "time",
        }
    }
}

/// Rows of numbers under named columns.
#[derive(Debug, Clone)]
pub struct Table {
    /// The file read.
    pub path: PathBuf,
    /// Column names (without `bodies.csv`'s `body`, which is text).
    pub columns: Vec<String>,
    /// One entry per row and column.
    pub rows: Vec<Vec<f64>>,
    /// The output time of a probe's rows (s).
    pub time: Option<f64>,
}

impl Table {
    /// The values of `column`, which must be one of [`Table::columns`].
    pub fn column(&self, column: &str) -> Vec<f64> {
        let k = self.columns.iter().position(|c| c == column);
        self.rows
            .iter()
            .map(|r| k.and_then(|k| r.get(k)).copied().unwrap_or(f64::NAN))
            .collect()
    }
}

/// Reads the rows of `source` in the run's folder `dir`, whose case is `case`.
pub fn read(dir: &Path, case: &Case, source: &Source) -> Result<Table, PlotError> {
    let path = dir.join(source.file());
    match source {
        Source::Body(name) if !case.bodies.contains_key(name) => {
            return Err(PlotError::UnknownBody {
                name: name.clone(),
                known: case.bodies.keys().cloned().collect(),
            });
        }
        Source::Wall(name) if !case.walls.contains_key(name) => {
            return Err(PlotError::UnknownWall {
                name: name.clone(),
                known: case.walls.keys().cloned().collect(),
            });
        }
        Source::Probe { name, .. } | Source::ProbePoint { name, .. }
            if !case.probes.contains_key(name) =>
        {
            return Err(PlotError::UnknownProbe {
                name: name.clone(),
                known: case.probes.keys().cloned().collect(),
            });
        }
        _ => {}
    }
    let text = std::fs::read_to_string(&path).map_err(|e| PlotError::read(&path, e))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    if header.first() != Some(&"time") {
        return Err(PlotError::bad(
            &path,
            "its header does not start with `time`",
        ));
    }
    // The text column naming each row's body or wall.
    let body_col = header.iter().position(|h| *h == "body" || *h == "wall");
    let body = match source {
        Source::Body(name) | Source::Wall(name) => Some(name.as_str()),
        _ => None,
    };
    let mut table = Table {
        path: path.clone(),
        columns: header
            .iter()
            .filter(|h| **h != "body" && **h != "wall")
            .map(|h| h.to_string())
            .collect(),
        rows: Vec::new(),
        time: None,
    };
    for line in lines.filter(|l| !l.trim().is_empty()) {
        let cells: Vec<&str> = line.split(',').collect();
        if let Some(b) = body
            && body_col.and_then(|k| cells.get(k)) != Some(&b)
        {
            continue;
        }
        let row = (0..header.len())
            .filter(|&k| Some(k) != body_col)
            .map(|k| {
                cells
                    .get(k)
                    .and_then(|c| c.trim().parse().ok())
                    .unwrap_or(f64::NAN)
            })
            .collect();
        table.rows.push(row);
    }
    if table.rows.is_empty() {
        let what = match source {
            Source::Body(name) => format!("no row of body `{name}` yet"),
            Source::Wall(name) => format!("no row of wall `{name}` yet"),
            _ => "no row yet".into(),
        };
        return Err(PlotError::bad(&path, what));
    }
    if let Source::Probe { at, .. } = source {
        select_time(&mut table, *at)?;
    }
    if let Source::ProbePoint { s, .. } = source {
        select_point(&mut table, *s);
    }
    Ok(table)
}

/// Keeps the rows of the probe's point nearest the distance `s` along its line.
fn select_point(table: &mut Table, s: f64) {
    keep_nearest(table, "s", s, f64::NAN);
}

/// Keeps the rows whose `column` holds the finite value nearest `target` (`otherwise`
/// without any), and returns that value.
fn keep_nearest(table: &mut Table, column: &str, target: f64, otherwise: f64) -> f64 {
    let values = table.column(column);
    let nearest = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
        .unwrap_or(otherwise);
    let rows = std::mem::take(&mut table.rows);
    table.rows = rows
        .into_iter()
        .zip(values)
        .filter(|(_, v)| *v == nearest)
        .map(|(r, _)| r)
        .collect();
    nearest
}

/// Keeps the rows of the output time nearest `at`, which must lie within the file's times.
fn select_time(table: &mut Table, at: f64) -> Result<(), PlotError> {
    let times = table.column("time");
    let (first, last) = times
        .iter()
        .filter(|t| t.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &t| {
            (a.min(t), b.max(t))
        });
    // The times are written to 10 significant digits: `--at` of the printed value hits.
    let tol = 1e-9 * first.abs().max(last.abs()).max(1e-12);
    if !at.is_finite() || at < first - tol || at > last + tol {
        return Err(PlotError::AtOutside {
            at,
            path: table.path.clone(),
            first,
            last,
        });
    }
    table.time = Some(keep_nearest(table, "time", at, first));
    Ok(())
}
