//! The command line: run with overrides, check, list, and a diverging run that stops with
//! exit code 3 keeping what it wrote.

mod common;

use common::cli::sphfsi;
use common::outputs::summary;
use std::process::Command;

fn tmp(name: &str) -> std::path::PathBuf {
    common::cli::tmp(&format!("cli-{name}"))
}

/// The hydrostatic tank run into `out` with the overrides `set`.
fn run_tank(out: &std::path::Path, set: &[&str]) -> std::process::Output {
    common::cli::run_case("cases/hydrostatic.toml", out, set)
}

#[test]
fn run_writes_every_output_and_applies_overrides() {
    let out = tmp("run");
    let o = common::cli::run_case(
        "cases/dam_break.toml",
        &out,
        &[
            "time.end=0.02",
            "time.output_interval=0.01",
            "settling.duration=0.01",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "case.toml",
        "fluid.pvd",
        "boundary.pvd",
        "timeseries.csv",
        "summary.json",
        "fluid/fluid_000002.vtu",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let case = std::fs::read_to_string(out.join("case.toml")).unwrap();
    assert!(
        case.contains("end = 0.02"),
        "the resolved case records the override"
    );
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        1 + 3,
        "header + rows at t = 0, 0.01, 0.02"
    );
    assert!(csv.starts_with("time,step,dt,particles,fluid_mass,kinetic_energy,"));
    let summary = summary(&out);
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["fluid_particles"], 1682);
    let pvd = std::fs::read_to_string(out.join("fluid.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet").count(), 3);
}

#[test]
fn a_diverging_run_exits_3_and_keeps_its_frames() {
    let out = tmp("diverge");
    // An acoustic Courant number of 1: beyond the leapfrog's stability, the tank blows up.
    let o = run_tank(&out, &["time.cfl=1", "time.output_interval=0.05"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("diverged at t = "), "{stderr}");
    assert!(!stderr.contains("panicked"));
    let summary = summary(&out);
    assert_eq!(summary["status"], "diverged");
    let frames = summary["frames"].as_u64().unwrap();
    assert!(frames >= 2, "frames before the divergence are kept");
    let pvd = std::fs::read_to_string(out.join("fluid.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet").count() as u64, frames);
    assert_eq!(
        std::fs::read_to_string(out.join("timeseries.csv"))
            .unwrap()
            .lines()
            .count() as u64,
        frames + 1
    );
}

/// Water leaving the domain is splash however much of it goes: with gravity upwards the
/// whole tank falls out of its open top, and the run ends as asked, every particle counted
/// as escaped and the mass budget closed. A particle that leaves faster than the sound
/// speed is a blow-up (exit 3), not splash.
#[test]
fn splash_of_any_amount_is_counted_and_a_supersonic_escape_is_a_blow_up() {
    let out = tmp("all-splash");
    let o = run_tank(&out, &["gravity=[0.0, 9.81]", "time.end=1.0"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let summary = summary(&out);
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["escaped_particles"], 2500, "{summary:?}");
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header: Vec<&str> = series.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (fm, em) = (col("fluid_mass"), col("escaped_mass"));
    let rows: Vec<Vec<f64>> = series
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let initial = rows[0][fm];
    for r in &rows {
        let budget = r[fm] + r[em];
        assert!(
            (budget - initial).abs() <= 1e-12 * initial,
            "t = {}: {budget} against {initial}",
            r[0]
        );
    }
    assert_eq!(rows.last().unwrap()[fm], 0.0, "every particle gone");
    let _ = std::fs::remove_dir_all(&out);

    let out = tmp("supersonic");
    let o = run_tank(&out, &["fluid.blocks.0.velocity=[0.0, 300.0]"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("left the domain") && stderr.contains("above the sound speed 44.294"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn check_and_list_describe_the_cases() {
    let o = sphfsi(&["check", "cases/dam_break.toml"]);
    assert!(o.status.success());
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        s.contains("1682 particles") && s.contains("h = ") && s.contains("steps"),
        "{s}"
    );
    let o = sphfsi(&["list"]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        s.contains("cases/dam_break.toml") && s.contains("cases/hydrostatic.toml"),
        "{s}"
    );
    let o = sphfsi(&["--help"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("130"));
}

#[test]
fn a_bad_override_is_refused_with_exit_2() {
    for set in [
        "time.end",
        "time.end=-1",
        "discretization.dx.deeper=1",
        "fluid.blocks.7.min=[0,0]",
    ] {
        let o = sphfsi(&["check", "cases/dam_break.toml", "--set", set]);
        assert_eq!(o.status.code(), Some(2), "{set}");
        assert!(
            String::from_utf8_lossy(&o.stderr).starts_with("error: "),
            "{set}"
        );
    }
}

/// Exit 2, no panic, and `expect` in the message.
fn assert_bad_input(args: &[&str], expect: &str) {
    let o = sphfsi(args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(
        stderr.contains(expect),
        "{args:?}: expected `{expect}` in: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
}

#[test]
fn bad_command_lines_exit_2_and_say_why() {
    let case = "cases/hydrostatic.toml";
    assert_bad_input(&["check", "cases"], "cannot read case file cases");
    assert_bad_input(&["run", "cases", "--quiet"], "cannot read case file cases");
    assert_bad_input(&["check", "cases/no_such_case.toml"], "No such file");
    assert_bad_input(&["run", "cases/no_such_case.toml"], "No such file");
    assert_bad_input(
        &["run", case, "--threads", "0"],
        "--threads must be a positive number",
    );
    assert_bad_input(
        &["validate", "couette", "--threads", "0"],
        "--threads must be a positive number",
    );
    assert_bad_input(&["validate", "couete"], "no validation case `couete`");
    assert_bad_input(&["check", case, "--set", "time.end"], "expected KEY=VALUE");
    assert_bad_input(
        &["check", case, "--set", "time.ends=1"],
        "unknown field `ends`",
    );
    assert_bad_input(
        &["check", case, "--set", "solver.x=1"],
        "unknown field `solver`",
    );
    assert_bad_input(
        &["check", case, "--set", "time.end=soon"],
        "invalid type: string \"soon\", expected f64",
    );
    assert_bad_input(
        &["check", case, "--set", "discretization.dx=[0.1, 0.2]"],
        "invalid type: sequence, expected f64",
    );
    assert_bad_input(
        &["run", case, "--quiet", "--set", "output.vtk=1"],
        "invalid type: integer `1`, expected a boolean",
    );
    assert_bad_input(&["check", case, "--set", "=1"], "the key is empty");
}

/// `SPHFSI_MAX_MEMORY` holds the cases to less memory than the machine's: the dam break
/// at a spacing of 500 k particles (~120 MB) passes the check under 8 GiB and is refused
/// under 64 MiB, naming the spacing and the budget; a budget that is no byte count is bad
/// input.
#[test]
fn a_memory_budget_refuses_what_would_not_fit_it() {
    let check = |budget: &str| {
        Command::new(env!("CARGO_BIN_EXE_sphfsi"))
            .args(["check", "cases/dam_break.toml"])
            .args(["--set", "discretization.dx=0.002"])
            .env("SPHFSI_MAX_MEMORY", budget)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap()
    };
    assert_eq!(check("8G").status.code(), Some(0));
    let o = check("64M");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("discretization.dx"), "{err}");
    assert!(err.contains("SPHFSI_MAX_MEMORY"), "{err}");
    let o = check("plenty");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("SPHFSI_MAX_MEMORY"), "{err}");
}
