//! Validation: the fixed-wall cases compared with exact solutions and published tables
//! (`sphfsi validate`, and the tests at reduced resolution).
//!
//! Each validator runs its case through the library (no output files), measures errors
//! against the reference and returns rows of the validation table and the curves of its
//! plot. The quick level coarsens the spacing (the tests and CI); the full level runs the
//! case as written (the README's table). A quick row's target is the full target scaled
//! by the spacing ratio, first-order convergence being the least an SPH scheme with
//! `h ∝ dx` delivers; the measure itself is the same.

pub mod analytic;
pub mod cavity;
mod channel;
mod heat;
pub mod reference;
pub mod sloshing;
mod spin_down;
mod taylor_green;
mod waves;

use crate::case::{Case, LoadedCase};
use crate::error::{CaseError, RunError};
use crate::output::plot::Plot;
use crate::simulation::Simulation;
use std::path::{Path, PathBuf};

/// How far to refine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Reduced resolution (tests, CI).
    Quick,
    /// The case files as written (the README's table).
    Full,
}

/// One row of the validation table.
#[derive(Debug, Clone)]
pub struct Row {
    /// Case (and variant).
    pub case: String,
    /// What is compared.
    pub quantity: String,
    /// The error measure.
    pub measure: String,
    /// The measured error (a fraction: 0.01 is 1 %).
    pub error: f64,
    /// The target (a fraction), `None` for a reported quantity.
    pub target: Option<f64>,
}

impl Row {
    /// Whether the error meets the target (`None` without a target); a NaN error fails.
    pub fn pass(&self) -> Option<bool> {
        self.target.map(|t| self.error <= t)
    }
}

/// A wall's condition value, NaN if the wall is missing (then `expect_param` refuses it).
fn wall_value(
    sim: &Simulation,
    wall: &str,
    f: impl Fn(&crate::case::WallConditions) -> f64,
) -> f64 {
    sim.case
        .walls
        .get(wall)
        .map_or(f64::NAN, |w| f(w.conditions()))
}

/// A wall's temperature field evaluated at `(x, y, t)`, NaN if absent.
fn wall_temperature(sim: &Simulation, wall: &str, x: f64, y: f64) -> f64 {
    sim.case
        .walls
        .get(wall)
        .and_then(|w| w.conditions().temperature.as_ref())
        .and_then(|f| f.compile(&["x", "y", "t"]).ok())
        .map_or(f64::NAN, |f| f.eval(x, y, 0.0))
}

/// The kinematic viscosity of the case (m²/s).
fn nu(sim: &Simulation) -> f64 {
    sim.scheme().mu / sim.scheme().rho0
}

/// The first fluid block's upper corner.
fn block_max(sim: &Simulation, axis: usize) -> f64 {
    sim.case
        .fluid
        .blocks
        .first()
        .map_or(f64::NAN, |b| b.max[axis])
}

/// The case file must still describe the flow the reference is for: a validator's exact
/// solution has the case's parameters built in, so an edited case is refused, not compared.
fn expect_param(ctx: &Context, key: &str, actual: f64, expected: f64) -> Result<(), Error> {
    if (actual - expected).abs() <= 1e-9 * expected.abs().max(1e-300) {
        Ok(())
    } else {
        Err(Error::Mismatch {
            case: ctx.name.clone(),
            key: key.to_string(),
            actual,
            expected,
        })
    }
}

/// What one validation case produced.
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// Table rows.
    pub rows: Vec<Row>,
    /// Plots (simulation against reference).
    pub plots: Vec<Plot>,
    /// Fluid particles and wall time of the runs.
    pub particles: usize,
    /// Wall time of the case's runs (s).
    pub wall_time: f64,
}

/// Why a validation could not be carried out.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The case file is missing or wrong.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The run failed.
    #[error("{case}: {source}")]
    Run {
        /// Case.
        case: String,
        /// Why.
        source: RunError,
    },
    /// The case file no longer matches its reference.
    #[error(
        "{case}: `{key}` is {actual}, but the reference is for {expected}; restore the case file"
    )]
    Mismatch {
        /// Case.
        case: String,
        /// Key.
        key: String,
        /// In the case file.
        actual: f64,
        /// What the reference needs.
        expected: f64,
    },
    /// Unknown validation case.
    #[error("no validation case `{0}`; known: {known}", known = NAMES.join(", "))]
    Unknown(String),
}

/// The validation cases, in the order of the table.
pub const NAMES: &[&str] = &[
    "couette",
    "poiseuille",
    "taylor_green",
    "heat_fixed_walls",
    "heat_varying_walls",
    "shear_cavity",
    "cavity_re100",
    "cavity_re1000",
    "vortex_spin_down",
    "wave_flume",
    "wavemaker_file",
    "sloshing",
];

/// Runs the validation of case `name` (its file in `cases_dir`).
pub fn validate(name: &str, level: Level, cases_dir: &Path) -> Result<Report, Error> {
    let ctx = Context {
        level,
        path: cases_dir.join(format!("{name}.toml")),
        name: name.to_string(),
    };
    let started = std::time::Instant::now();
    let mut report = match name {
        "couette" => channel::couette(&ctx),
        "poiseuille" => channel::poiseuille(&ctx),
        "taylor_green" => taylor_green::validate(&ctx),
        "heat_fixed_walls" => heat::fixed_walls(&ctx),
        "heat_varying_walls" => heat::varying_walls(&ctx),
        "shear_cavity" => cavity::shear_cavity(&ctx),
        "cavity_re100" => cavity::ghia(&ctx, 100),
        "cavity_re1000" => cavity::ghia(&ctx, 1000),
        "vortex_spin_down" => spin_down::validate(&ctx),
        "wave_flume" => waves::flume(&ctx),
        "wavemaker_file" => waves::measured_signal(&ctx),
        "sloshing" => sloshing::validate(&ctx),
        _ => return Err(Error::Unknown(name.to_string())),
    }?;
    report.wall_time = started.elapsed().as_secs_f64();
    Ok(report)
}

/// The case without the walls' load averaging: no validator reads the walls' averaged
/// loads, and averaging them computes every wall particle's reaction every step (a sixth
/// of a walled case's time) without changing the flow.
fn unaveraged(mut loaded: LoadedCase) -> LoadedCase {
    loaded.case.output.average_wall_loads = false;
    loaded
}

/// What a validator needs: the level and where its case file is.
pub(crate) struct Context {
    level: Level,
    path: PathBuf,
    name: String,
}

impl Context {
    /// Loads the case with `overrides` (the quick level's spacing among them).
    fn load(&self, overrides: &[String]) -> Result<LoadedCase, Error> {
        Ok(unaveraged(Case::load(&self.path, overrides)?))
    }

    /// Builds the simulation of the case at this level: `quick` are the quick level's
    /// overrides, `extra` apply at both levels.
    fn simulation(&self, quick: &[&str], extra: &[&str]) -> Result<Simulation, Error> {
        Ok(Simulation::new(&self.load(&self.overrides(quick, extra))?)?)
    }

    /// The overrides of a run at this level: `extra`, and `quick` at the quick level.
    fn overrides(&self, quick: &[&str], extra: &[&str]) -> Vec<String> {
        let mut o: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
        if self.level == Level::Quick {
            o.extend(quick.iter().map(|s| s.to_string()));
        }
        o
    }

    /// The simulation of the case's text as `edit` rewrites it, at this level (a variant
    /// that takes a table out, which `--set` cannot).
    fn simulation_of(
        &self,
        quick: &[&str],
        edit: impl Fn(&str) -> String,
    ) -> Result<Simulation, Error> {
        let source = self.load(&[])?.source;
        let o = self.overrides(quick, &[]);
        let origin = format!("{} (variant)", self.path.display());
        Ok(Simulation::new(&unaveraged(Case::from_text(
            &edit(&source),
            &origin,
            &o,
        )?))?)
    }

    /// Maps a run error to this case.
    fn run_error(&self, e: RunError) -> Error {
        Error::Run {
            case: self.name.clone(),
            source: e,
        }
    }

    /// A full-level target scaled to this level's spacing (`dx` of the run against the
    /// case file's `dx_full`).
    fn target(&self, full: f64, dx: f64, dx_full: f64) -> f64 {
        full * (dx / dx_full).max(1.0)
    }

    /// The walls' row of a run: the deepest any fluid particle's centre stood beyond a
    /// wall face at any step, in dx (a fraction, printed as %). The target is none at all:
    /// a wall the fluid gets through is not a wall.
    fn walls_row(&self, sim: &Simulation, label: &str) -> Row {
        Row {
            case: label.to_string(),
            quantity: format!(
                "deepest fluid particle beyond a wall face (at t = {:.3} s)",
                sim.health.time_of_max_wall_penetration
            ),
            measure: "depth / dx, every step of the run".into(),
            error: sim.health.max_wall_penetration,
            target: Some(0.0),
        }
    }

    /// [`Context::walls_row`] of a run that is over, from its deepest penetration (dx).
    fn walls_row_of(&self, label: &str, depth: f64) -> Row {
        Row {
            case: label.to_string(),
            quantity: "deepest fluid particle beyond a wall face".into(),
            measure: "depth / dx, every step of the run".into(),
            error: depth,
            target: Some(0.0),
        }
    }

    /// The row label: the case name, with the resolution.
    fn label(&self, sim: &Simulation, variant: &str) -> String {
        let n = (sim.fluid.len() as f64).sqrt().round();
        format!("{}{variant} ({n}²)", self.name)
    }
}

/// The larger of two errors, NaN if either is (a station without fluid must not count as
/// zero error).
pub fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// Writes the table as CSV.
pub fn table_csv(rows: &[Row]) -> String {
    let mut s = String::from("case,quantity,measure,error_percent,target_percent,pass\n");
    for r in rows {
        s.push_str(&format!(
            "{},{},{},{:.4e},{},{}\n",
            csv_field(&r.case),
            csv_field(&r.quantity),
            csv_field(&r.measure),
            100.0 * r.error,
            r.target
                .map_or(String::new(), |t| format!("{:.2}", 100.0 * t)),
            match r.pass() {
                Some(true) => "pass",
                Some(false) => "FAIL",
                None => "report",
            }
        ));
    }
    s
}

/// A CSV field: quoted (quotes doubled) where it holds a comma, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// Max over fluid particles of `|u_i - u(y_i, t)|`, the x-velocity against an exact
/// profile across a channel whose lower wall is at `y0`.
pub fn channel_profile_error(sim: &Simulation, y0: f64, exact: impl Fn(f64, f64) -> f64) -> f64 {
    sim.fluid
        .pos
        .iter()
        .zip(&sim.fluid.vel)
        .map(|(p, v)| (v.x - exact(p.y - y0, sim.time)).abs())
        .fold(0.0, nan_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quantity with commas stays one field of `validation.csv`.
    #[test]
    fn the_table_quotes_fields_with_commas() {
        let row = Row {
            case: "wave_flume".into(),
            quantity: "wave height, gauge g1 (x = 1 m, 4.5–16.1 s)".into(),
            measure: "say \"H\"".into(),
            error: 0.01,
            target: Some(0.05),
        };
        let csv = table_csv(&[row]);
        let line = csv.lines().nth(1).unwrap();
        assert_eq!(
            line,
            "wave_flume,\"wave height, gauge g1 (x = 1 m, 4.5–16.1 s)\",\"say \"\"H\"\"\",1.0000e0,5.00,pass"
        );
    }
}
