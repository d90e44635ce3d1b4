//! The sweep file (`cases/sweeps/*.toml`) and the inline `--vary KEY=V1,V2,...` form, both
//! resolved into a [`Sweep`]: the base case, the axes with their explicit values, the fixed
//! overrides and the metrics.

use super::SweepError;
use super::axis::Axis;
use super::inline::{parse_set, parse_vary};
use super::metrics::MetricSpec;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use toml::Value;

/// How the axes combine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Every combination (the last axis varies fastest).
    #[default]
    Grid,
    /// The i-th value of every axis together; the axes must have the same length.
    Zip,
}

/// A resolved sweep.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// Name (the default output folder is `out/sweeps/<name>/`).
    pub name: String,
    /// Where it came from, for messages.
    pub origin: String,
    /// The base case file, absolute.
    pub base: PathBuf,
    /// Grid or zip.
    pub mode: Mode,
    /// The varied keys.
    pub axes: Vec<Axis>,
    /// Overrides applied to every run (`[set]`, or `--set` inline).
    pub set: Vec<(String, Value)>,
    /// Numbers taken from each run into `summary.csv`.
    pub metrics: Vec<MetricSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    base: String,
    name: Option<String>,
    #[serde(default)]
    mode: Mode,
    vary: toml::Table,
    #[serde(default)]
    set: toml::Table,
    #[serde(default)]
    metric: Vec<MetricSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Range {
    from: f64,
    to: f64,
    count: i64,
    #[serde(default)]
    scale: Scale,
}

#[derive(Deserialize, Default, PartialEq)]
#[serde(rename_all = "lowercase")]
enum Scale {
    #[default]
    Linear,
    Log,
}

/// The sweep as written to `sweep.toml` in the output folder.
#[derive(Serialize)]
struct Resolved<'a> {
    name: &'a str,
    base: String,
    mode: Mode,
    set: BTreeMap<&'a str, &'a Value>,
    metric: &'a [MetricSpec],
}

impl Sweep {
    /// Reads a sweep file; `base` is relative to the file's folder.
    pub fn load(path: &Path) -> Result<Sweep, SweepError> {
        let text = std::fs::read_to_string(path).map_err(|source| SweepError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let origin = path.display().to_string();
        let parse = |e: toml::de::Error| SweepError::Parse {
            origin: origin.clone(),
            message: e.to_string().trim_end().to_string(),
        };
        let table: toml::Table = toml::from_str(&text).map_err(parse)?;
        if !table.contains_key("base") {
            return Err(SweepError::Invalid {
                origin: origin.clone(),
                key: "base".into(),
                message: "missing: this is not a sweep file; to sweep a case file, give \
                          --vary KEY=V1,V2,..."
                    .into(),
            });
        }
        let raw: RawSweep = toml::from_str(&text).map_err(parse)?;
        let invalid = |key: &str, message: String| SweepError::Invalid {
            origin: origin.clone(),
            key: key.to_string(),
            message,
        };
        let dir = path.parent().unwrap_or(Path::new("."));
        let base = resolve_base(&dir.join(&raw.base), &origin)?;
        let mut axes = Vec::new();
        for (key, value) in flatten(&raw.vary, "") {
            let values = axis_values(&value).map_err(|m| invalid(&format!("vary.{key}"), m))?;
            axes.push(Axis { key, values });
        }
        let set = flatten(&raw.set, "")
            .into_iter()
            .filter(|(_, v)| !v.is_table())
            .collect();
        let name = raw.name.unwrap_or_else(|| stem(path));
        let sweep = Sweep {
            name,
            origin,
            base,
            mode: raw.mode,
            axes,
            set,
            metrics: raw.metric,
        };
        sweep.check_shape()?;
        Ok(sweep)
    }

    /// An inline sweep of a case file: `--vary KEY=V1,V2,...` (repeatable), `--set` for
    /// every run, grid or `--zip`.
    pub fn inline(
        case: &Path,
        vary: &[String],
        set: &[String],
        mode: Mode,
    ) -> Result<Sweep, SweepError> {
        let origin = "--vary".to_string();
        let base = resolve_base(case, &origin)?;
        let mut axes = Vec::new();
        for v in vary {
            axes.push(parse_vary(v)?);
        }
        let fixed = parse_set(set)?;
        let keys: Vec<&str> = axes.iter().map(|a| last_segment(&a.key)).collect();
        let sweep = Sweep {
            name: format!("{}-{}", stem(case), keys.join("-")),
            origin,
            base,
            mode,
            axes,
            set: fixed,
            metrics: Vec::new(),
        };
        sweep.check_shape()?;
        Ok(sweep)
    }

    fn check_shape(&self) -> Result<(), SweepError> {
        let invalid = |key: &str, message: String| SweepError::Invalid {
            origin: self.origin.clone(),
            key: key.to_string(),
            message,
        };
        if self.axes.is_empty() {
            return Err(invalid("vary", "no key to vary".into()));
        }
        for a in &self.axes {
            if a.values.is_empty() {
                return Err(invalid(&a.key, "an empty list of values".into()));
            }
        }
        if self.mode == Mode::Zip {
            let n = self.axes[0].values.len();
            if let Some(a) = self.axes.iter().find(|a| a.values.len() != n) {
                return Err(invalid(
                    &a.key,
                    format!(
                        "mode = \"zip\" needs lists of one length: `{}` has {n} values, `{}` {}",
                        self.axes[0].key,
                        a.key,
                        a.values.len()
                    ),
                ));
            }
        }
        let mut names = std::collections::BTreeSet::new();
        for m in &self.metrics {
            if !names.insert(m.name.as_str()) {
                return Err(invalid(
                    &format!("metric.{}", m.name),
                    "two metrics of this name".into(),
                ));
            }
            m.check_shape()
                .map_err(|msg| invalid(&format!("metric.{}", m.name), msg))?;
        }
        Ok(())
    }

    /// The fixed overrides as `KEY=VALUE` strings for `--set`.
    pub fn set_overrides(&self) -> Vec<String> {
        self.set.iter().map(|(k, v)| format!("{k}={v}")).collect()
    }

    /// The sweep as TOML, recorded as `sweep.toml` in the output folder.
    pub fn resolved_toml(&self) -> String {
        let r = Resolved {
            name: &self.name,
            base: self.base.display().to_string(),
            mode: self.mode,
            set: self.set.iter().map(|(k, v)| (k.as_str(), v)).collect(),
            metric: &self.metrics,
        };
        // `vary` is written by hand to keep the axes' order: a map would sort them.
        let mut text = toml::to_string(&r).expect("a sweep serialises");
        text.push_str("\n[vary]\n");
        for a in &self.axes {
            let list = Value::Array(a.values.clone());
            text.push_str(&format!("{:?} = {list}\n", a.key));
        }
        text
    }

    /// Whether a `sweep.toml` already in the output folder describes the same runs (base,
    /// mode, fixed overrides and axes; the metrics may differ, they are read afterwards).
    pub fn same_runs_as(&self, recorded: &str) -> bool {
        let Ok(old) = recorded.parse::<toml::Table>() else {
            return false;
        };
        let Ok(new) = self.resolved_toml().parse::<toml::Table>() else {
            return false;
        };
        ["base", "mode", "set", "vary"]
            .iter()
            .all(|k| old.get(*k) == new.get(*k))
    }
}

fn resolve_base(path: &Path, origin: &str) -> Result<PathBuf, SweepError> {
    std::fs::canonicalize(path).map_err(|e| SweepError::Invalid {
        origin: origin.to_string(),
        key: "base".into(),
        message: format!("cannot open the base case {}: {e}", path.display()),
    })
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map_or("sweep".into(), |s| s.to_string_lossy().into_owned())
}

/// The last part of a dotted key, the short name used in folder names.
pub fn last_segment(key: &str) -> &str {
    key.rsplit('.').next().unwrap_or(key)
}

/// Dotted keys from nested tables: `[vary] bodies.box.density = [...]` is a nested table
/// in TOML; a table holding `from` is a range, not a level of keys.
fn flatten(table: &toml::Table, prefix: &str) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Table(t) if !t.contains_key("from") => out.extend(flatten(t, &key)),
            _ => out.push((key, v.clone())),
        }
    }
    out
}

fn axis_values(value: &Value) -> Result<Vec<Value>, String> {
    match value {
        Value::Array(list) if list.is_empty() => Err("an empty list of values".into()),
        Value::Array(list) => Ok(list.clone()),
        Value::Table(t) => {
            let r: Range = t
                .clone()
                .try_into()
                .map_err(|e: toml::de::Error| e.message().to_string())?;
            range_values(&r).map(|v| v.into_iter().map(Value::Float).collect())
        }
        _ => Err("expected a list of values or a range { from, to, count, scale }".into()),
    }
}

fn range_values(r: &Range) -> Result<Vec<f64>, String> {
    if r.count < 1 {
        return Err(format!("a range needs count ≥ 1, not {}", r.count));
    }
    if !(r.from.is_finite() && r.to.is_finite()) {
        return Err("a range needs finite ends".into());
    }
    let log = r.scale == Scale::Log;
    if log && r.from * r.to <= 0.0 {
        return Err(format!(
            "a log range cannot reach or cross zero ({} to {})",
            r.from, r.to
        ));
    }
    let n = r.count as usize;
    Ok((0..n)
        .map(|i| {
            let f = if n == 1 {
                0.0
            } else {
                i as f64 / (n - 1) as f64
            };
            let x = if log {
                r.from * libm::pow(r.to / r.from, f)
            } else {
                r.from + (r.to - r.from) * f
            };
            // 12 significant digits: 0.3, not 0.30000000000000004, in the case and folder.
            format!("{x:.11e}").parse().unwrap_or(x)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        let r = |from, to, count, scale| {
            range_values(&Range {
                from,
                to,
                count,
                scale,
            })
        };
        assert_eq!(
            r(0.1, 0.5, 5, Scale::Linear).unwrap(),
            [0.1, 0.2, 0.3, 0.4, 0.5]
        );
        assert_eq!(r(1.0, 100.0, 3, Scale::Log).unwrap(), [1.0, 10.0, 100.0]);
        assert_eq!(r(2.0, 9.0, 1, Scale::Linear).unwrap(), [2.0]);
        assert!(r(1.0, 2.0, 0, Scale::Linear).is_err());
        assert!(r(0.0, 2.0, 3, Scale::Log).is_err());
        assert!(r(-1.0, 2.0, 3, Scale::Log).is_err());
    }
}
