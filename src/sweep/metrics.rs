//! Numbers taken from a finished run's folder: a column of `timeseries.csv`, of
//! `bodies.csv` for one body, or of `probes/<name>.csv`, reduced to one value.

use crate::case::Case;
use crate::diagnostics::Diagnostics;
use crate::output::files::BODIES_HEADER;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Which file a metric reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Source {
    /// `timeseries.csv`.
    Timeseries,
    /// `bodies.csv`, the rows of one body.
    Bodies,
    /// `probes/<probe>.csv`: every point of the probe's line at every output time.
    Probe,
}

/// How the rows become one number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reduce {
    /// The last row (of the window, if one is given).
    Final,
    /// The largest value.
    Max,
    /// The smallest value.
    Min,
    /// The arithmetic mean of the rows.
    Mean,
    /// Interpolated linearly in time at `at`.
    At,
}

/// A `[[metric]]` of the sweep file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricSpec {
    /// Column name in `summary.csv`.
    pub name: String,
    /// The file.
    pub file: Source,
    /// The column of that file.
    pub column: String,
    /// The body, for `file = "bodies"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub body: Option<String>,
    /// The probe, for `file = "probe"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub probe: Option<String>,
    /// The reduction.
    pub reduce: Reduce,
    /// Only rows with t0 ≤ time ≤ t1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window: Option<[f64; 2]>,
    /// The time, for `reduce = "at"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at: Option<f64>,
}

const PROBE_COLUMNS: [&str; 9] = [
    "time",
    "s",
    "x",
    "y",
    "u",
    "v",
    "pressure",
    "density",
    "temperature",
];

impl MetricSpec {
    /// Checks the metric on its own: the keys its file and reduction need, a known column.
    pub fn check_shape(&self) -> Result<(), String> {
        let columns: Vec<&str> = match self.file {
            Source::Timeseries => Diagnostics::HEADER.split(',').collect(),
            Source::Bodies => BODIES_HEADER.split(',').collect(),
            Source::Probe => PROBE_COLUMNS.to_vec(),
        };
        if !columns.contains(&self.column.as_str()) {
            return Err(format!(
                "no column `{}` in that file; known: {}",
                self.column,
                columns.join(", ")
            ));
        }
        match (self.file, &self.body, &self.probe) {
            (Source::Bodies, None, _) => return Err("file = \"bodies\" needs `body`".into()),
            (Source::Probe, _, None) => return Err("file = \"probe\" needs `probe`".into()),
            (Source::Timeseries, Some(_), _) | (Source::Probe, Some(_), _) => {
                return Err("`body` is only for file = \"bodies\"".into());
            }
            (Source::Timeseries | Source::Bodies, _, Some(_)) => {
                return Err("`probe` is only for file = \"probe\"".into());
            }
            _ => {}
        }
        match (self.reduce, self.at) {
            (Reduce::At, None) => return Err("reduce = \"at\" needs `at = t`".into()),
            (Reduce::At, Some(_)) if self.file == Source::Probe => {
                return Err(
                    "reduce = \"at\" is not available for probes (many rows a time)".into(),
                );
            }
            (r, Some(_)) if r != Reduce::At => {
                return Err("`at` is only for reduce = \"at\"".into());
            }
            _ => {}
        }
        if let Some([t0, t1]) = self.window
            && (t0.is_nan() || t1.is_nan() || t0 > t1)
        {
            return Err(format!("window = [{t0}, {t1}] is empty"));
        }
        Ok(())
    }

    /// Checks that the base case has the body or probe the metric reads.
    pub fn check_case(&self, case: &Case) -> Result<(), String> {
        if let Some(b) = &self.body
            && !case.bodies.contains_key(b)
        {
            return Err(format!("the base case has no body `{b}`"));
        }
        if let Some(p) = &self.probe
            && !case.probes.contains_key(p)
        {
            return Err(format!("the base case has no probe `{p}`"));
        }
        Ok(())
    }

    /// The metric of the run in `dir`.
    pub fn evaluate(&self, dir: &Path) -> Result<f64, String> {
        let (file, filter) = match self.file {
            Source::Timeseries => ("timeseries.csv".to_string(), None),
            Source::Bodies => ("bodies.csv".to_string(), self.body.as_deref()),
            Source::Probe => (
                format!("probes/{}.csv", self.probe.as_deref().unwrap_or_default()),
                None,
            ),
        };
        let rows = read_column(&dir.join(&file), &self.column, filter)?;
        let rows: Vec<(f64, f64)> = match self.window {
            Some([t0, t1]) => rows
                .into_iter()
                .filter(|(t, _)| *t >= t0 && *t <= t1)
                .collect(),
            None => rows,
        };
        let values = rows.iter().map(|r| r.1);
        let none = || format!("no rows of {file} in the window");
        match self.reduce {
            Reduce::Final => rows.last().map(|r| r.1).ok_or_else(none),
            Reduce::Max => values.reduce(f64::max).ok_or_else(none),
            Reduce::Min => values.reduce(f64::min).ok_or_else(none),
            Reduce::Mean if rows.is_empty() => Err(none()),
            Reduce::Mean => Ok(values.sum::<f64>() / rows.len() as f64),
            Reduce::At => at_time(&rows, self.at.unwrap_or_default())
                .ok_or_else(|| format!("{file} does not reach t = {}", self.at.unwrap_or(0.0))),
        }
    }
}

/// `(time, value)` of `column` in the CSV file at `path`; with `body`, only that body's
/// rows of `bodies.csv`. Empty cells (a probe point outside the fluid) are skipped.
pub fn read_column(
    path: &Path,
    column: &str,
    body: Option<&str>,
) -> Result<Vec<(f64, f64)>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let find = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| format!("{} has no column `{name}`", path.display()))
    };
    let col = find(column)?;
    let body_col = body.map(|_| find("body")).transpose()?;
    let mut rows = Vec::new();
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        if let (Some(bc), Some(b)) = (body_col, body)
            && cells.get(bc) != Some(&b)
        {
            continue;
        }
        let t = cells.first().and_then(|c| c.parse::<f64>().ok());
        let v = cells.get(col).and_then(|c| c.parse::<f64>().ok());
        if let (Some(t), Some(v)) = (t, v) {
            rows.push((t, v));
        }
    }
    Ok(rows)
}

fn at_time(rows: &[(f64, f64)], t: f64) -> Option<f64> {
    let tol = 1e-9 * t.abs().max(1e-9);
    let i = rows.iter().position(|r| r.0 >= t - tol)?;
    let (t1, v1) = rows[i];
    if (t1 - t).abs() <= tol {
        return Some(v1);
    }
    let (t0, v0) = *rows.get(i.checked_sub(1)?)?;
    Some(v0 + (v1 - v0) * (t - t0) / (t1 - t0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_rows() {
        let rows = [(0.0, 1.0), (0.1, 3.0), (0.2, 5.0)];
        assert_eq!(at_time(&rows, 0.1), Some(3.0));
        assert!((at_time(&rows, 0.15).unwrap() - 4.0).abs() < 1e-12);
        assert_eq!(at_time(&rows, 0.3), None);
        assert_eq!(at_time(&rows, -0.1), None);
    }
}
