//! `sphfsi validate`: the validation cases against their references, as a table.

use super::report::bad_input;
use std::path::Path;
use std::process::ExitCode;

pub fn cmd_validate(names: &[String], quick: bool, cases: &Path, out: &Path) -> ExitCode {
    use sphfsi::validation::{self, Level, NAMES};
    let names: Vec<String> = if names.is_empty() {
        NAMES.iter().map(|s| s.to_string()).collect()
    } else {
        names.to_vec()
    };
    if let Some(bad) = names.iter().find(|n| !NAMES.contains(&n.as_str())) {
        eprintln!(
            "error: no validation case `{bad}`; known: {}",
            NAMES.join(", ")
        );
        return ExitCode::from(2);
    }
    if let Err(e) = std::fs::create_dir_all(out) {
        eprintln!("error: cannot create {}: {e}", out.display());
        return ExitCode::from(1);
    }
    let level = if quick { Level::Quick } else { Level::Full };
    let mut rows = Vec::new();
    let mut code = ExitCode::SUCCESS;
    println!(
        "{:<36} {:<52} {:>9} {:>8}  result",
        "case", "quantity", "error %", "target %"
    );
    for name in &names {
        let report = match validation::validate(name, level, cases) {
            Ok(r) => r,
            Err(validation::Error::Case(e)) => return bad_input(&e),
            Err(e) => {
                eprintln!("error: {e}");
                code = ExitCode::from(3);
                continue;
            }
        };
        for r in &report.rows {
            let result = match r.pass() {
                Some(true) => "pass",
                Some(false) => "FAIL",
                None => "report",
            };
            let pct = 100.0 * r.error;
            let err = if pct != 0.0 && pct.abs() < 1e-3 {
                format!("{pct:.1e}")
            } else {
                format!("{pct:.3}")
            };
            println!(
                "{:<36} {:<52} {:>9} {:>8}  {result}",
                r.case,
                r.quantity,
                err,
                r.target
                    .map_or("-".to_string(), |t| format!("{:.2}", 100.0 * t))
            );
            if r.pass() == Some(false) && code == ExitCode::SUCCESS {
                code = ExitCode::from(1);
            }
        }
        println!(
            "{:<36} ({} particles, {:.1} s)",
            "", report.particles, report.wall_time
        );
        for p in &report.plots {
            if let Err(e) = sphfsi::output::plot::write_png(out, p) {
                eprintln!("error: {e}");
                code = ExitCode::from(1);
            }
        }
        rows.extend(report.rows);
        // Rewritten after every case, so an interrupted validation keeps its rows.
        let csv = validation::table_csv(&rows);
        if let Err(e) = std::fs::write(out.join("validation.csv"), csv) {
            eprintln!(
                "error: cannot write {}: {e}",
                out.join("validation.csv").display()
            );
            return ExitCode::from(1);
        }
    }
    println!("table and plots in {}", out.display());
    code
}
