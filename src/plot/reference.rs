//! The reference data drawn over a run's curves, chosen by the case's name in `case.toml`
//! and scaled to the case's own parameters (read from the same file), so a run at another
//! spacing or end time still gets its reference:
//!
//! - `dam_break`: Martin & Moyce's surge front (1952, n² = 2), `front_x` against `time` of
//!   `timeseries.csv`, the table's `Z = z/a`, `T = t sqrt(2g/a)` turned into metres and
//!   seconds with the column's width `a` and `|g|`;
//! - `cavity_re100`, `cavity_re1000`: Ghia, Ghia & Shin (1982), `u` on the vertical centre
//!   line and `v` on the horizontal one, for a probe along that line; `shear_cavity`: the
//!   Stokes solution (Re → 0) the same way;
//! - `couette`, `poiseuille`: the series of Morris, Fox & Zhu (1997), `u` at the probe's
//!   points at the probe's output time;
//! - any case with a wavemaker: each gauge's elevation in `gauges.csv` against
//!   second-order Stokes theory of the wave asked for, in the phase the paddle gives it,
//!   from the time the full wave has reached the gauge.
//!
//! A reference is rows under the run's own column names, so it is drawn against whichever
//! pair of its columns the plot has (`u` against `s`, or `y` against `u`).

use super::source::Source;
use crate::case::{Case, ProbeSpec};
use crate::validation::analytic;
use crate::validation::reference::{
    GHIA_U, GHIA_V, STOKES_U, STOKES_V, column, martin_moyce_front,
};

/// One reference curve.
#[derive(Debug, Clone)]
pub struct Reference {
    /// Legend text, naming the source.
    pub label: String,
    /// A table (markers) rather than a formula (a line).
    pub markers: bool,
    /// Column names, those of the run's file.
    pub columns: Vec<String>,
    /// Rows of values under `columns`.
    pub rows: Vec<Vec<f64>>,
}

impl Reference {
    /// The points `(x, y)` of columns `x` and `y`, if the reference has both.
    pub fn points(&self, x: &str, y: &str) -> Option<Vec<(f64, f64)>> {
        let i = self.columns.iter().position(|c| *c == x)?;
        let j = self.columns.iter().position(|c| *c == y)?;
        Some(self.rows.iter().map(|r| (r[i], r[j])).collect())
    }
}

/// The references of `case` for the rows of `source` (at output time `time`, a probe's).
/// `Err` says why a case that has a reference for these rows cannot use it (its
/// parameters are not the reference's); `Ok(vec![])` is a case or file without one.
pub fn references(
    case: &Case,
    source: &Source,
    time: Option<f64>,
) -> Result<Vec<Reference>, String> {
    let probe = match source {
        Source::Probe { name, .. } => case.probes.get(name),
        _ => None,
    };
    match (case.name.as_str(), source, probe) {
        ("dam_break", Source::Timeseries, _) => dam_break(case).map(|r| vec![r]),
        (_, Source::Gauges, _) => Ok(gauges(case)),
        ("cavity_re100", _, Some(p)) => cavity(case, p, Cavity::Ghia(100)).map(|r| vec![r]),
        ("cavity_re1000", _, Some(p)) => cavity(case, p, Cavity::Ghia(1000)).map(|r| vec![r]),
        ("shear_cavity", _, Some(p)) => cavity(case, p, Cavity::Stokes).map(|r| vec![r]),
        ("couette" | "poiseuille", _, Some(p)) => {
            channel(case, p, time.unwrap_or(f64::NAN)).map(|r| vec![r])
        }
        _ => Ok(Vec::new()),
    }
}

fn names(columns: &[&str]) -> Vec<String> {
    columns.iter().map(|c| c.to_string()).collect()
}

/// Second-order Stokes theory at each gauge, of the case's first wavemaker's wave, from
/// the time the full wave has reached the gauge to the case's end (none without a
/// wavemaker).
fn gauges(case: &Case) -> Vec<Reference> {
    let Some(w) = case.wavemakers().into_iter().next() else {
        return Vec::new();
    };
    let Some(face) = case
        .water_in_front(&w.body)
        .map(|c| c.x - case.discretization.dx)
    else {
        return Vec::new();
    };
    let p = &w.paddle;
    let end = case.time.end;
    let step = p.wave.period / 40.0;
    case.gauges
        .iter()
        .map(|(name, g)| {
            let distance = g.x - face;
            let from = p.settled_from(distance);
            let n = ((end - from) / step).floor().max(0.0) as usize;
            Reference {
                label: format!(
                    "2nd-order Stokes, H = {} m, T = {} s ({name})",
                    p.wave.height, p.wave.period
                ),
                markers: false,
                columns: vec!["time".into(), name.clone()],
                rows: (0..=n)
                    .map(|k| from + k as f64 * step)
                    .map(|t| vec![t, p.theory(distance, t)])
                    .collect(),
            }
        })
        .collect()
}

/// The case's single fluid block (a column, a cavity, a channel).
fn one_block(case: &Case) -> Result<([f64; 2], [f64; 2]), String> {
    match case.fluid.blocks.as_slice() {
        [b] => Ok((b.min, b.max)),
        b => Err(format!(
            "the reference is for one block of fluid; the case has {}",
            b.len()
        )),
    }
}

/// Relative agreement of a case's parameter with the reference's.
fn close(actual: f64, expected: f64) -> bool {
    (actual - expected).abs() <= 1e-6 * expected.abs()
}

fn dam_break(case: &Case) -> Result<Reference, String> {
    let (min, max) = one_block(case)?;
    let a = max[0] - min[0];
    let n2 = (max[1] - min[1]) / a;
    if !close(n2, 2.0) {
        return Err(format!(
            "Martin & Moyce's front is for a column twice as high as wide; this one's height / width is {n2}"
        ));
    }
    let g = case.gravity[0].hypot(case.gravity[1]);
    if g.is_nan() || g <= 0.0 {
        return Err("Martin & Moyce's front needs gravity; the case has none".into());
    }
    let scale = (2.0 * g / a).sqrt();
    Ok(Reference {
        label: "Martin & Moyce 1952 (n² = 2)".into(),
        markers: true,
        columns: names(&["time", "front_x"]),
        rows: martin_moyce_front()
            .into_iter()
            .map(|(t, z)| vec![t / scale, min[0] + z * a])
            .collect(),
    })
}

#[derive(Debug, Clone, Copy)]
enum Cavity {
    /// Ghia et al. at this Reynolds number.
    Ghia(u32),
    /// The Stokes solution, against the shear cavity's Re = 1.
    Stokes,
}

fn cavity(case: &Case, probe: &ProbeSpec, which: Cavity) -> Result<Reference, String> {
    let (min, max) = one_block(case)?;
    let l = max[0] - min[0];
    if !close(max[1] - min[1], l) {
        return Err("the cavity's references are for a square of fluid".into());
    }
    let lid = case
        .walls
        .get("lid")
        .map_or(f64::NAN, |w| w.conditions().velocity[0]);
    let re = lid * l * case.fluid.density / case.fluid.viscosity;
    let (re_ref, label, col) = match which {
        Cavity::Ghia(re) => (
            re as f64,
            format!("Ghia et al. 1982 (Re = {re})"),
            if re == 100 { 1 } else { 2 },
        ),
        Cavity::Stokes => (1.0, "Stokes flow (Re = 0)".to_string(), 1),
    };
    if !close(re, re_ref) {
        return Err(format!(
            "{label} is for Re = U L / ν = {re_ref}; this run's lid and viscosity give {re}"
        ));
    }
    let (from, to) = (probe.from, probe.to);
    let tol = 1e-6 * l;
    let (cx, cy) = (min[0] + 0.5 * l, min[1] + 0.5 * l);
    let on = |a: f64, b: f64, c: f64| (a - c).abs() <= tol && (b - c).abs() <= tol;
    // The tables: position along the line and velocity, both as fractions (of L, of U).
    let (value, table, vertical) = if on(from[0], to[0], cx) {
        let t = match which {
            Cavity::Ghia(_) => GHIA_U,
            Cavity::Stokes => STOKES_U,
        };
        ("u", t, true)
    } else if on(from[1], to[1], cy) {
        let t = match which {
            Cavity::Ghia(_) => GHIA_V,
            Cavity::Stokes => STOKES_V,
        };
        ("v", t, false)
    } else {
        return Err(format!(
            "{label} is for the centre lines x = {cx} m and y = {cy} m; the probe is on neither"
        ));
    };
    let point = |f: f64| {
        if vertical {
            [cx, min[1] + f * l]
        } else {
            [min[0] + f * l, cy]
        }
    };
    let line = [to[0] - from[0], to[1] - from[1]];
    let length = line[0].hypot(line[1]);
    let rows = column(table, col)
        .into_iter()
        .filter_map(|(f, vel)| {
            let p = point(f);
            let s = ((p[0] - from[0]) * line[0] + (p[1] - from[1]) * line[1]) / length;
            (-tol..=length + tol)
                .contains(&s)
                .then(|| vec![s, p[0], p[1], vel * lid])
        })
        .collect();
    Ok(Reference {
        label,
        markers: true,
        columns: names(&["s", "x", "y", value]),
        rows,
    })
}

fn channel(case: &Case, probe: &ProbeSpec, t: f64) -> Result<Reference, String> {
    let (min, max) = one_block(case)?;
    let (y0, l) = (min[1], max[1] - min[1]);
    let nu = case.fluid.viscosity / case.fluid.density;
    let exact: Box<dyn Fn(f64) -> f64> = if case.name == "couette" {
        let v = case
            .walls
            .get("top")
            .map_or(f64::NAN, |w| w.conditions().velocity[0]);
        Box::new(move |z: f64| analytic::couette(z, t, l, v, nu))
    } else {
        let f = case.fluid.body_force[0];
        Box::new(move |z: f64| analytic::poiseuille(z, t, l, f, nu))
    };
    let (from, to) = (probe.from, probe.to);
    let length = (to[0] - from[0]).hypot(to[1] - from[1]);
    let n = 200;
    let rows = (0..=n)
        .map(|k| k as f64 / n as f64)
        .map(|f| {
            [
                from[0] + f * (to[0] - from[0]),
                from[1] + f * (to[1] - from[1]),
                f,
            ]
        })
        .filter(|p| (0.0..=l).contains(&(p[1] - y0)))
        .map(|[x, y, f]| vec![f * length, x, y, exact(y - y0)])
        .collect();
    Ok(Reference {
        label: format!("Morris et al. 1997, exact at t = {t} s"),
        markers: false,
        columns: names(&["s", "x", "y", "u"]),
        rows,
    })
}
