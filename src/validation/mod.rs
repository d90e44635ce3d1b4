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
mod cavity;
mod channel;
mod heat;
mod reference;
mod spin_down;
mod taylor_green;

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
    /// Whether the error meets the target (`None` without a target).
    pub fn pass(&self) -> Option<bool> {
        self.target.map(|t| self.error <= t)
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
        _ => return Err(Error::Unknown(name.to_string())),
    }?;
    report.wall_time = started.elapsed().as_secs_f64();
    Ok(report)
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
        Ok(Case::load(&self.path, overrides)?)
    }

    /// Builds the simulation of the case at this level: `quick` are the quick level's
    /// overrides, `extra` apply at both levels.
    fn simulation(&self, quick: &[&str], extra: &[&str]) -> Result<Simulation, Error> {
        let mut o: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
        if self.level == Level::Quick {
            o.extend(quick.iter().map(|s| s.to_string()));
        }
        Ok(Simulation::new(&self.load(&o)?)?)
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

    /// The row label: the case name, with the resolution.
    fn label(&self, sim: &Simulation, variant: &str) -> String {
        let n = (sim.fluid.len() as f64).sqrt().round();
        format!("{}{variant} ({n}²)", self.name)
    }
}

/// Writes the table as CSV.
pub fn table_csv(rows: &[Row]) -> String {
    let mut s = String::from("case,quantity,measure,error_percent,target_percent,pass\n");
    for r in rows {
        s.push_str(&format!(
            "{},{},{},{:.4},{},{}\n",
            r.case,
            r.quantity,
            r.measure,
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

/// Max over fluid particles of `|u_i - u(y_i, t)|`, the x-velocity against an exact
/// profile across a channel whose lower wall is at `y0`.
pub fn channel_profile_error(sim: &Simulation, y0: f64, exact: impl Fn(f64, f64) -> f64) -> f64 {
    sim.fluid
        .pos
        .iter()
        .zip(&sim.fluid.vel)
        .map(|(p, v)| (v.x - exact(p.y - y0, sim.time)).abs())
        .fold(0.0, f64::max)
}
