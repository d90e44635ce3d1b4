//! The fluid's loads averaged over an output interval (`bodies.csv` and `walls.csv`'s
//! `mean_` and `peak_` columns): the impulse they carry is the one the steps applied, and
//! on a box held in still water their mean is the buoyancy.

mod common;

use common::{crate_path, settled};
use sphfsi::math::Vec2;
use std::process::Command;

/// The force of the fluid on the obstacle each step applied over that step, summed with
/// its `dt` (what the coupling hands rapier), equals the impulse of `bodies.csv`'s averaged
/// force over the run, `Σ mean Δt`, to round-off; the peak bounds the samples.
#[test]
fn the_averaged_force_carries_the_impulse_of_every_step() {
    let (end, interval) = (0.6, 0.05);
    let set = [
        format!("time.end={end}"),
        format!("time.output_interval={interval}"),
    ];
    let o: Vec<&str> = set.iter().map(String::as_str).collect();
    // Stepped here, the per-step forces: each step applies the force of the evaluation
    // before it.
    let mut sim = settled("dam_break_obstacle", &o);
    let mut impulse = Vec2::zeros();
    let mut k = 1;
    while sim.time < end - 1e-12 {
        let next = (k as f64 * interval).min(end);
        let dt = sim.dt.min(next - sim.time);
        impulse += sim.bodies()[0].fluid_force * dt;
        sim.advance(next - sim.time).unwrap();
        if sim.time >= next - 1e-12 {
            k += 1;
        }
    }
    // The same run from the CLI, its bodies.csv.
    let out = std::env::temp_dir().join("sphfsi_body_loads_impulse");
    let _ = std::fs::remove_dir_all(&out);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphfsi"));
    cmd.arg("run")
        .arg(crate_path("cases/dam_break_obstacle.toml"))
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--set", "output.vtk=false"]);
    for s in &set {
        cmd.args(["--set", s]);
    }
    assert!(cmd.status().unwrap().success());
    let text = std::fs::read_to_string(out.join("bodies.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let (t, fx, fy) = (col("time"), col("mean_fx"), col("mean_fy"));
    let mut from_csv = Vec2::zeros();
    for w in rows.windows(2) {
        let dt = w[1][t] - w[0][t];
        from_csv += Vec2::new(w[1][fx], w[1][fy]) * dt;
    }
    let scale = impulse.norm();
    assert!(
        scale > 1.0,
        "the surge reaches the obstacle: impulse {impulse:?}"
    );
    // Round-off: the CSV's 10 digits and the intervals' times.
    let err = (from_csv - impulse).norm() / scale;
    assert!(
        err < 1e-8,
        "Σ mean Δt = {from_csv:?} against Σ F dt = {impulse:?} (relative {err:.2e})"
    );
    // The peak is the largest in magnitude over the interval: never below the mean.
    let (px, py) = (col("peak_fx"), col("peak_fy"));
    for r in &rows[1..] {
        assert!(
            r[px].abs() >= r[fx].abs() * (1.0 - 1e-12),
            "peak_fx below mean_fx: {r:?}"
        );
        assert!(
            r[py].abs() >= r[fy].abs() * (1.0 - 1e-12),
            "peak_fy below mean_fy: {r:?}"
        );
    }
}

/// A 0.4 m box held at its Archimedes position in still water 1 m deep (submerged
/// 0.4 m × 0.2 m): the vertical force averaged over each output interval is the buoyancy
/// `ρ g A` within 0.5 %, the tolerance. The interval, 0.1 s, is the period of the
/// tank's slowest acoustic mode, `4 H / c0` (H = 1 m, c0 = 44.3 m/s: 0.090 s), rounded
/// up: the average removes the ringing of the weakly compressible water that the sample
/// carries. The settling is 1 s, five times the case's, so that the box's start-up slosh
/// is damped out first.
#[test]
fn the_averaged_force_on_a_held_box_is_its_buoyancy() {
    let interval = 0.1;
    let sim_case = [
        "bodies.box.kind=\"fixed\"",
        "bodies.box.position=[1.0, 1.0]",
        "settling.duration=1.0",
    ];
    let mut sim = settled("floating_box_still_water", &sim_case);
    let (mut sampled, mut averaged) = (Vec::new(), Vec::new());
    for k in 1..=20 {
        sim.advance_to(k as f64 * interval, |_| {}).unwrap();
        sampled.push(sim.bodies()[0].fluid_force.y);
        averaged.push(sim.body_load_windows(&sim.bodies())[0].0.0.y);
        sim.reset_load_windows();
    }
    let buoyancy = 1000.0 * 9.81 * 0.4 * 0.2;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let std = |v: &[f64]| {
        let m = mean(v);
        (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64).sqrt()
    };
    let m = mean(&averaged);
    let err = m / buoyancy - 1.0;
    assert!(
        err.abs() < 0.005,
        "averaged force {m:.2} N/m against the buoyancy {buoyancy:.2} ({:.3} %)",
        100.0 * err
    );
    let (s, a) = (std(&sampled), std(&averaged));
    eprintln!(
        "held box: averaged {m:.2} N/m ({:+.3} % of the buoyancy); std sampled {s:.2}, averaged {a:.2} (ratio {:.2})",
        100.0 * err,
        s / a
    );
    // The target: the average at least 5 × steadier than the sample over the two
    // seconds after settling (a slow seiche, which the average keeps as it should, grows
    // later in this tank).
    assert!(5.0 * a < s, "std averaged {a:.2} against sampled {s:.2}");
}
