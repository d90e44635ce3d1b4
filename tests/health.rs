//! The health monitor end to end: a healthy run has no warnings and no particle beyond a
//! wall; a run whose time step is far too large warns, and with `time.stop_on_warning`
//! stops with exit code 3, the warning in `summary.json` and its frames kept.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn fresh_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphfsi-health-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run(case: &str, dir: &Path, sets: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphfsi"));
    cmd.arg("run")
        .arg(common::crate_path(&format!("cases/{case}.toml")))
        .arg("--out")
        .arg(dir)
        .arg("--quiet");
    for s in sets {
        cmd.args(["--set", s]);
    }
    cmd.output().unwrap()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// Plane Couette flow between two walls, started from rest: nothing leaves its band, and
/// no particle's centre ever stands beyond a wall face (the bound is the monitor's own
/// 0.5 dx, the depth at which a particle's whole dx square is inside the wall).
#[test]
fn a_healthy_run_has_no_warnings_and_no_particle_beyond_a_wall() {
    let dir = fresh_dir("couette");
    let out = run("couette", &dir, &["time.end=0.2"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&dir);
    assert_eq!(s["warnings"], serde_json::json!([]), "{s}");
    let depth = s["max_wall_penetration"].as_f64().unwrap();
    assert!(depth < 0.5, "max_wall_penetration {depth} dx");
    assert!(!String::from_utf8_lossy(&out.stderr).contains("warning"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The hydrostatic tank with the acoustic limit at CFL 1 (the default is 0.25): within a
/// few steps the density overshoots the band `max(3 %, Ma + 2 Ma²)` = 12 % (Ma = 0.1),
/// where the hydrostatic spread is `g H / c² = 0.5 %`. The run goes
/// on and says so on stderr; with `time.stop_on_warning` it stops with exit code 3 and the
/// warning in its summary, the frames written so far kept.
#[test]
fn too_large_a_time_step_warns_and_stops_the_run_when_asked() {
    let sets = ["time.end=0.02", "time.cfl=1.0"];
    let dir = fresh_dir("cfl-warns");
    let out = run("hydrostatic", &dir, &sets);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("warning: t = "), "{err}");
    let s = summary(&dir);
    let w = s["warnings"].as_array().unwrap();
    assert!(!w.is_empty(), "{s}");
    let first = &w[0];
    for k in [
        "time", "step", "quantity", "value", "limit", "message", "worst",
    ] {
        assert!(!first[k].is_null(), "{k}: {first}");
    }
    let quantity = first["quantity"].as_str().unwrap().to_string();
    assert_eq!(quantity, "density_spread", "{s}");
    assert!(first["value"].as_f64() > first["limit"].as_f64(), "{first}");
    assert!(err.contains(&quantity), "{err}");

    let dir2 = fresh_dir("cfl-stops");
    let mut sets2 = sets.to_vec();
    sets2.push("time.stop_on_warning=true");
    let out = run("hydrostatic", &dir2, &sets2);
    assert_eq!(out.status.code(), Some(3));
    let s2 = summary(&dir2);
    assert_eq!(s2["status"], "unhealthy");
    assert!(s2["message"].as_str().unwrap().contains(&quantity), "{s2}");
    // The same first warning; its worst value is the worst up to the stop.
    for k in ["time", "step", "quantity", "value", "limit", "message"] {
        assert_eq!(s2["warnings"][0][k], first[k], "{k}");
    }
    assert!(s2["end_time"].as_f64().unwrap() < s["end_time"].as_f64().unwrap());
    assert!(dir2.join("fluid.pvd").exists(), "frames are kept");
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&dir2);
}

/// The bodies' solids follow the coupling's poses: a fluid particle put at the centre of
/// the floating box (half extents 0.2 m, dx = 0.02 m) stands 10 dx inside it; one put
/// 0.04 m outside the tank's left wall, 2 dx beyond it, and warns.
#[test]
fn particles_inside_a_body_or_beyond_a_wall_count_their_depth() {
    let case = common::load("floating_box_still_water", &[]);
    let mut sim = sphfsi::Simulation::new(&case).expect("case builds");
    sim.fluid.pos[0] = sim.bodies()[0].position;
    sim.advance(f64::INFINITY).unwrap();
    let depth = sim.health.max_wall_penetration;
    assert!((depth - 10.0).abs() < 0.1, "{depth} dx inside the box");

    let mut sim = sphfsi::Simulation::new(&case).expect("case builds");
    sim.fluid.pos[0] = sphfsi::math::Vec2::new(-0.04, 0.5);
    sim.advance(f64::INFINITY).unwrap();
    let w = &sim.health.warnings;
    assert_eq!(
        w[0].quantity,
        sphfsi::health::Quantity::WallPenetration,
        "{w:?}"
    );
    assert!((w[0].value - 2.0).abs() < 0.1, "{w:?}");
}

/// Splash is not a leak: the main job's water that goes over its open tank's 4 m walls
/// is `escaped`, counted in `summary.json` and `timeseries.csv`, and warns of nothing;
/// at every output time the mass in the domain plus the escaped mass is the initial mass
/// to round-off (n ε of the sum, n the particles). The dam break, whose water stays in,
/// keeps its mass the same way. The main job, run to its end as shipped, has no warning
/// at all.
#[test]
fn splash_over_an_open_tank_is_escaped_and_the_mass_budget_closes() {
    for (case, end, escapes) in [
        ("dam_break_floating_box", "time.end=6.2", true),
        ("dam_break", "time.end=1.0", false),
    ] {
        let dir = fresh_dir(&format!("budget-{case}"));
        let out = run(case, &dir, &[end, "output.vtk=false"]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let s = summary(&dir);
        let warned: Vec<&str> = s["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w["quantity"].as_str().unwrap())
            .collect();
        assert!(!warned.contains(&"escaped_particles"), "{case}: {s}");
        if case == "dam_break_floating_box" {
            assert!(warned.is_empty(), "the main job warns: {s}");
            assert_eq!(s["max_wall_penetration"].as_f64(), Some(0.0), "{s}");
        }
        let escaped = s["escaped_particles"].as_u64().unwrap();
        assert_eq!(escaped > 0, escapes, "{case}: {escaped} escaped");
        let text = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
        let mut lines = text.lines();
        let head: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
        let (m, e, n) = (col("fluid_mass"), col("escaped_mass"), col("particles"));
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
            .collect();
        let initial = rows[0][m];
        for r in &rows {
            let tolerance = r[n] * f64::EPSILON * initial;
            assert!(
                (r[m] + r[e] - initial).abs() <= tolerance,
                "{case} at t = {}: {} + {} against {initial}",
                r[0],
                r[m],
                r[e]
            );
        }
        // The CSV holds 13 significant digits.
        let last = s["escaped_mass"].as_f64().unwrap();
        assert!(
            (rows.last().unwrap()[e] - last).abs() <= 1e-12 * initial,
            "{last}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// The `summary.json` of the main job run to its end with `sets` (no frames), the run
/// required to complete; its folder removed.
fn main_job_summary(name: &str, sets: &[&str]) -> serde_json::Value {
    let dir = fresh_dir(name);
    let mut all = vec!["output.vtk=false"];
    all.extend_from_slice(sets);
    let out = run("dam_break_floating_box", &dir, &all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    s
}

/// The pairing instability is the bulk's, and the monitor still sees it: the main job with
/// the cubic spline in place of its Wendland kernel pairs particles with a full support
/// under the surge, beyond 1 % of the fluid by t = 0.5 s (the droplets of a splash, with
/// cut supports, do not count).
#[test]
fn the_cubic_splines_pairing_in_the_bulk_warns() {
    let s = main_job_summary(
        "cubic-pairs",
        &["time.end=0.5", "discretization.kernel=\"cubic_spline\""],
    );
    let pairs = s["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["quantity"] == "close_pairs");
    assert!(pairs.is_some(), "no close_pairs warning: {s}");
}

/// Shifting beside repulsive walls: their particles are one row on the face, left out of
/// the concentration, so the shift loses its component into the wall. The main job on
/// repulsive walls with Sun's shifting through the surge's first impact: no fluid
/// particle's centre ever beyond a face (without the guard, 2.5 dx by t = 0.15 s).
#[test]
fn shifting_does_not_push_the_fluid_into_repulsive_walls() {
    let s = main_job_summary(
        "shift-repulsive",
        &[
            "time.end=0.4",
            "boundary.model=\"monaghan_kos\"",
            "scheme.shifting.model=\"sun\"",
        ],
    );
    let depth = s["max_wall_penetration"].as_f64().unwrap();
    assert!(depth == 0.0, "max_wall_penetration {depth} dx: {s}");
}
