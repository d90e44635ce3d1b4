//! Every shipped case runs healthy: through the binary, as a user runs it, to its end or,
//! for the long ones, to a stated time past the events where a scheme goes wrong (the
//! surge's impacts, the still tanks' first seconds), with no health warning and no fluid
//! particle's centre beyond a wall face. The main job runs to its end in `tests/health.rs`.
//! The cases that do warn are listed in docs/validation.md (the floating box's still tank's
//! and the Re = 1000 cavity's pairs, the shear cavity's leaks, the sinking disc's landing)
//! and are not run here; nor is the Re = 100 cavity (clean to 2 s, 72 s of the suite).

mod common;

use std::process::Command;

/// Runs `cases/<name>.toml` to `end` (s; `None`: its own end) without frames and returns
/// its `summary.json`.
fn summary(name: &str, end: Option<f64>) -> serde_json::Value {
    let dir = std::env::temp_dir().join(format!("sphfsi-cases-health-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphfsi"));
    cmd.arg("run")
        .arg(common::crate_path(&format!("cases/{name}.toml")))
        .arg("--out")
        .arg(&dir)
        .args(["--quiet", "--set", "output.vtk=false"]);
    if let Some(t) = end {
        cmd.args(["--set", &format!("time.end={t}")]);
    }
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    serde_json::from_str(&text).unwrap()
}

fn healthy(name: &str, end: Option<f64>) {
    let s = summary(name, end);
    assert_eq!(s["warnings"], serde_json::json!([]), "{name}: {s}");
    let depth = s["max_wall_penetration"].as_f64().unwrap();
    assert!(depth == 0.0, "{name}: a particle {depth} dx beyond a face");
}

macro_rules! healthy {
    ($($test:ident: $case:literal, $end:expr;)*) => {$(
        #[test]
        fn $test() {
            healthy($case, $end);
        }
    )*};
}

healthy! {
    // The surge's first impacts (0.3–1.5 s: where the cubic spline paired 1.3–1.6 %).
    dam_break: "dam_break", Some(2.0);
    dam_break_obstacle: "dam_break_obstacle", Some(2.0);
    flap_gate: "flap_gate", None;
    // Still water, with the shifting against the cubic spline's pairing (on the tank's
    // dummy walls without it, from 1.9 s).
    hydrostatic: "hydrostatic", None;
    // Channels, heat, vortices.
    couette: "couette", None;
    poiseuille: "poiseuille", None;
    free_slip_layer: "free_slip_layer", None;
    heat_fixed_walls: "heat_fixed_walls", None;
    heat_varying_walls: "heat_varying_walls", Some(0.2);
    taylor_green: "taylor_green", Some(0.3);
    vortex_spin_down: "vortex_spin_down", None;
    // The sloshing tank's first sway periods. The flumes (20 000 to 50 000 particles) are
    // not run here: the suite's time; their runs to 3 s and 5 s were clean
    // (docs/validation.md).
    sloshing: "sloshing", Some(2.0);
}
