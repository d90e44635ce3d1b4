//! From a [`Sweep`] to its runs: the combinations (grid or zip), each run's overrides and
//! its folder name, and the stable partition into shards.

use super::SweepError;
use super::spec::{Mode, Sweep, last_segment};
use toml::Value;

/// One run of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct RunPlan {
    /// Position in the sweep (0-based), fixed by the sweep alone.
    pub index: usize,
    /// Folder name inside the sweep's output folder: `003_dx=0.02_density=500`.
    pub folder: String,
    /// The value of each axis, in the axes' order.
    pub values: Vec<Value>,
    /// `KEY=VALUE` overrides: the sweep's fixed ones, then the axes'.
    pub overrides: Vec<String>,
}

/// Every run of the sweep, in index order (in a grid the last axis varies fastest).
pub fn expand(sweep: &Sweep) -> Vec<RunPlan> {
    let combos: Vec<Vec<usize>> = match sweep.mode {
        Mode::Zip => (0..sweep.axes[0].values.len())
            .map(|i| vec![i; sweep.axes.len()])
            .collect(),
        Mode::Grid => {
            let mut combos = vec![vec![]];
            for axis in &sweep.axes {
                combos = combos
                    .into_iter()
                    .flat_map(|c| {
                        (0..axis.values.len()).map(move |i| {
                            let mut c = c.clone();
                            c.push(i);
                            c
                        })
                    })
                    .collect();
            }
            combos
        }
    };
    let labels = axis_labels(sweep);
    let width = combos.len().saturating_sub(1).to_string().len().max(3);
    combos
        .into_iter()
        .enumerate()
        .map(|(index, combo)| {
            let values: Vec<Value> = combo
                .iter()
                .zip(&sweep.axes)
                .map(|(&i, a)| a.values[i].clone())
                .collect();
            let mut folder = format!("{index:0width$}");
            for (label, v) in labels.iter().zip(&values) {
                folder.push_str(&format!("_{label}={}", short_value(v)));
            }
            let mut overrides = sweep.set_overrides();
            overrides.extend(
                sweep
                    .axes
                    .iter()
                    .zip(&values)
                    .map(|(a, v)| format!("{}={v}", a.key)),
            );
            RunPlan {
                index,
                folder,
                values,
                overrides,
            }
        })
        .collect()
}

/// The short name of each axis in folder names: the key's last part, or the whole key
/// where two axes share a last part.
fn axis_labels(sweep: &Sweep) -> Vec<String> {
    let lasts: Vec<&str> = sweep.axes.iter().map(|a| last_segment(&a.key)).collect();
    sweep
        .axes
        .iter()
        .zip(&lasts)
        .map(|(a, last)| {
            if lasts.iter().filter(|l| *l == last).count() > 1 {
                a.key.clone()
            } else {
                last.to_string()
            }
        })
        .collect()
}

/// A value as it reads in a folder name: numbers to 4 significant digits, anything else
/// with the characters a shell or a file system dislikes replaced by `_`.
pub fn short_value(v: &Value) -> String {
    let text = match v {
        Value::Float(x) => short_number(*x),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    text.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-+.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn short_number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if (1e-3..1e5).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{x:.3e}");
        match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        }
    }
}

/// Parses `K/N` of `--shard`.
pub fn parse_shard(s: &str) -> Result<(usize, usize), SweepError> {
    let invalid = |message: String| SweepError::Invalid {
        origin: "--shard".into(),
        key: s.to_string(),
        message,
    };
    let (k, n) = s
        .split_once('/')
        .ok_or_else(|| invalid("expected K/N, e.g. --shard 0/4".into()))?;
    let k: usize = k
        .trim()
        .parse()
        .map_err(|_| invalid(format!("K = `{k}` is not a whole number ≥ 0")))?;
    let n: usize = n
        .trim()
        .parse()
        .map_err(|_| invalid(format!("N = `{n}` is not a whole number ≥ 1")))?;
    if n < 1 {
        return Err(invalid("N must be at least 1".into()));
    }
    if k >= n {
        return Err(invalid(format!("K must be in 0..{}", n - 1)));
    }
    Ok((k, n))
}

/// The runs of shard `k` of `n`: index % n == k, a partition fixed by the sweep alone.
pub fn shard(runs: Vec<RunPlan>, k: usize, n: usize) -> Vec<RunPlan> {
    runs.into_iter().filter(|r| r.index % n == k).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers_read_well() {
        assert_eq!(short_number(0.02), "0.02");
        assert_eq!(short_number(300.0), "300");
        assert_eq!(short_number(0.034482758620689655), "0.03448");
        assert_eq!(short_number(1.0e-6), "1e-6");
        assert_eq!(short_number(3.3333e-5), "3.333e-5");
        assert!(parse_shard("2/2").is_err());
        assert!(parse_shard("0/0").is_err());
        assert_eq!(parse_shard("1/3").unwrap(), (1, 3));
    }
}
