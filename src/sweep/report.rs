//! What a finished sweep draws from its table: one PNG of each metric against each varied
//! number, and where `discretization.dx` is varied, the observed order of convergence.

use super::runner::Prepared;
use super::spec::last_segment;
use super::summary::{Row, Status};
use crate::output::plot::{Plot, Series};
use std::collections::BTreeMap;
use toml::Value;

fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Float(x) => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// The other axes' values of a run, as a legend label.
fn group_label(p: &Prepared, run: usize, except: usize) -> String {
    p.sweep
        .axes
        .iter()
        .enumerate()
        .filter(|(a, _)| *a != except)
        .map(|(a, axis)| format!("{}={}", last_segment(&axis.key), p.runs[run].values[a]))
        // A string value's quotes would break the CSV cell that holds the label.
        .map(|s| s.replace('"', "'"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// For metric `m` against axis `a`: the done runs' `(x, value)`, grouped by the other
/// axes' values, each sorted by x.
fn groups(p: &Prepared, rows: &[Row], m: usize, a: usize) -> BTreeMap<String, Vec<(f64, f64)>> {
    let mut out: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
    for (i, row) in rows.iter().enumerate() {
        let (Some(x), Some(Some(y))) = (number(&p.runs[i].values[a]), row.metrics.get(m)) else {
            continue;
        };
        if row.status == Status::Done {
            out.entry(group_label(p, i, a)).or_default().push((x, *y));
        }
    }
    for pts in out.values_mut() {
        pts.sort_by(|u, v| u.0.total_cmp(&v.0));
    }
    out
}

/// One plot per metric and numeric axis (`<metric>.png`, or `<metric>_vs_<key>.png` with
/// several numeric axes); `rows` are the rows of all runs, in index order.
pub fn plots(p: &Prepared, rows: &[Row]) -> Vec<Plot> {
    let numeric: Vec<usize> = (0..p.sweep.axes.len())
        .filter(|&a| p.sweep.axes[a].values.iter().all(|v| number(v).is_some()))
        .collect();
    let mut out = Vec::new();
    for (m, metric) in p.sweep.metrics.iter().enumerate() {
        for &a in &numeric {
            let key = &p.sweep.axes[a].key;
            let series: Vec<Series> = groups(p, rows, m, a)
                .into_iter()
                .map(|(label, points)| Series {
                    label: if label.is_empty() {
                        metric.name.clone()
                    } else {
                        label
                    },
                    points,
                    markers: false,
                })
                .collect();
            if series.iter().all(|s| s.points.is_empty()) {
                continue;
            }
            let stem = if numeric.len() == 1 {
                metric.name.clone()
            } else {
                format!("{}_vs_{}", metric.name, last_segment(key))
            };
            out.push(Plot {
                stem,
                title: format!("{}: {} against {key}", p.sweep.name, metric.name),
                x_label: key.clone(),
                y_label: metric.name.clone(),
                series,
            });
        }
    }
    out
}

/// `convergence.csv` where `discretization.dx` is varied: for each metric and each three
/// neighbouring resolutions dx1 > dx2 > dx3, the observed order
/// p = ln(|f1 − f2| / |f2 − f3|) / ln(dx1 / dx2) (exact for a constant ratio dx1/dx2 =
/// dx2/dx3), and `f3 − f2`, the difference between the two finer runs (the two finest in
/// the last row of a group: what a user compares with the accuracy wanted). `None`
/// without a dx axis.
pub fn convergence(p: &Prepared, rows: &[Row]) -> Option<String> {
    let a = p
        .sweep
        .axes
        .iter()
        .position(|x| x.key == "discretization.dx")?;
    let mut out = String::from("metric,group,dx1,dx2,dx3,f1,f2,f3,observed_order,f3_minus_f2\n");
    for (m, metric) in p.sweep.metrics.iter().enumerate() {
        for (group, mut pts) in groups(p, rows, m, a) {
            pts.reverse();
            for w in pts.windows(3) {
                let [(d1, f1), (d2, f2), (d3, f3)] = [w[0], w[1], w[2]];
                let order = ((f1 - f2).abs() / (f2 - f3).abs()).ln() / (d1 / d2).ln();
                let order = if order.is_finite() {
                    format!("{order:.3}")
                } else {
                    String::new()
                };
                out.push_str(&format!(
                    "{},\"{group}\",{d1},{d2},{d3},{f1},{f2},{f3},{order},{}\n",
                    metric.name,
                    f3 - f2
                ));
            }
        }
    }
    Some(out)
}
