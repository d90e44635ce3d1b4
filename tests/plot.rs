//! `sphfsi plot` on short runs: the PNG's size, the curves the JSON file lists beside it,
//! the reference overlaid where the case has one (Martin & Moyce, Ghia et al., the channel
//! flow's series) at the case's own scale, and exit code 2 on bad input.

mod common;

use common::cli::{fails_with_2, png, sphfsi};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn tmp(name: &str) -> PathBuf {
    common::cli::tmp(&format!("plot-{name}"))
}

fn run(cell: &'static OnceLock<PathBuf>, name: &str, case: &str, set: &[&str]) -> &'static Path {
    common::cli::run_once(cell, &format!("plot-{name}"), case, set)
}

/// The dam break at 10 × 20 particles, to t = 0.6 s (T = 2.7, most of Martin & Moyce's
/// table).
fn dam_break() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "dam-break",
        "cases/dam_break.toml",
        &[
            "discretization.dx=0.1",
            "settling.duration=0.2",
            "time.end=0.6",
            "time.output_interval=0.02",
            "output.vtk=false",
        ],
    )
}

/// The Re = 100 cavity at 10 × 10, to t = 1 s.
fn cavity() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "cavity",
        "cases/cavity_re100.toml",
        &[
            "discretization.dx=1e-4",
            "time.end=1.0",
            "time.output_interval=0.5",
            "output.vtk=false",
        ],
    )
}

/// The shear cavity (Re = 1) at 10 × 10, to t = 0.2 s.
fn shear_cavity() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "shear-cavity",
        "cases/shear_cavity.toml",
        &[
            "discretization.dx=1e-4",
            "time.end=0.2",
            "time.output_interval=0.1",
            "output.vtk=false",
        ],
    )
}

/// The Re = 100 cavity with twice the viscosity (Re = 50), briefly.
fn cavity_re50() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "cavity-re50",
        "cases/cavity_re100.toml",
        &[
            "discretization.dx=1e-4",
            "fluid.viscosity=2e-5",
            "time.end=0.5",
            "time.output_interval=0.5",
            "output.vtk=false",
        ],
    )
}

/// Couette flow at 20 across with a probe across the channel, to Morris's second time.
fn couette() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "couette",
        "cases/couette.toml",
        &[
            "discretization.dx=5e-5",
            "time.end=0.045",
            "output.vtk=false",
            "probes.across.from=[2e-4,0.0]",
            "probes.across.to=[2e-4,1e-3]",
            "probes.across.points=21",
        ],
    )
}

/// The floating box dam break, briefly.
fn floating_box() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "box",
        "cases/dam_break_floating_box.toml",
        &["discretization.dx=0.1", "time.end=0.1", "output.vtk=false"],
    )
}

/// Runs `sphfsi plot DIR args...`, which must succeed; the PNG's path and the JSON file.
fn plot_ok(dir: &Path, args: &[&str]) -> (PathBuf, Value) {
    let mut all = vec!["plot", dir.to_str().unwrap()];
    all.extend(args);
    let o = sphfsi(&all);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let png = PathBuf::from(stdout.trim().rsplit(" in ").next().unwrap());
    let text = std::fs::read_to_string(png.with_extension("json")).unwrap();
    (png, serde_json::from_str(&text).unwrap())
}

fn series<'a>(report: &'a Value, kind: &str) -> Vec<&'a Value> {
    report["series"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["kind"] == kind)
        .collect()
}

fn points(series: &Value) -> Vec<(f64, f64)> {
    series["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let x = p[0].as_f64().unwrap_or(f64::NAN);
            let y = p[1].as_f64().unwrap_or(f64::NAN);
            (x, y)
        })
        .collect()
}

/// Pixels of exactly `rgb`: the second curve's colour (the reference's, after one run
/// curve) is pure red, which neither the axes, the text nor the blue curve have.
fn count(pix: &tiny_skia::Pixmap, rgb: [u8; 3]) -> usize {
    pix.pixels()
        .iter()
        .filter(|p| [p.red(), p.green(), p.blue()] == rgb)
        .count()
}

const RED: [u8; 3] = [255, 0, 0];

#[test]
fn the_dam_break_front_is_drawn_over_martin_and_moyce_in_metres_and_seconds() {
    let dir = dam_break();
    let (path, r) = plot_ok(dir, &["front_x"]);
    assert_eq!(path, dir.join("plots/front_x.png"));
    let pix = png(&path);
    assert_eq!((pix.width(), pix.height()), (900, 600), "the default size");
    assert_eq!(r["x"]["label"], "time (s)");
    assert_eq!(r["y"]["label"], "front_x (m)");
    let run = series(&r, "run");
    assert_eq!(run.len(), 1);
    let rows = std::fs::read_to_string(dir.join("timeseries.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(
        points(run[0]).len(),
        rows - 1,
        "every row of timeseries.csv"
    );
    let reference = series(&r, "reference");
    assert_eq!(reference.len(), 1);
    assert_eq!(reference[0]["label"], "Martin & Moyce 1952 (n² = 2)");
    // The table's (T, Z) at the case's a = 1 m, g = 9.81 m/s².
    let table = sphfsi::validation::reference::martin_moyce_front();
    let drawn = points(reference[0]);
    assert_eq!(drawn.len(), table.len());
    for ((t, x), (tt, z)) in drawn.iter().zip(&table) {
        assert!((t - tt / (2.0f64 * 9.81).sqrt()).abs() < 1e-12, "{t} {tt}");
        assert!((x - z).abs() < 1e-12);
    }
    assert!(count(&pix, RED) > 100, "the reference's markers are drawn");

    let out = tmp("dam-break-bare").with_extension("png");
    let (path, r) = plot_ok(
        dir,
        &[
            "front_x",
            "--no-reference",
            "--size",
            "640x400",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(path, out);
    let pix = png(&path);
    assert_eq!((pix.width(), pix.height()), (640, 400));
    assert!(series(&r, "reference").is_empty());
    assert_eq!(count(&pix, RED), 0, "no reference without one");
}

#[test]
fn quantities_of_one_unit_share_the_axis() {
    let dir = dam_break();
    let (path, r) = plot_ok(
        dir,
        &["kinetic_energy", "potential_energy", "--size", "1800x1200"],
    );
    assert_eq!(path, dir.join("plots/kinetic_energy_potential_energy.png"));
    let pix = png(&path);
    assert_eq!((pix.width(), pix.height()), (1800, 1200));
    assert_eq!(r["y"]["label"], "kinetic_energy, potential_energy (J/m)");
    assert_eq!(series(&r, "run").len(), 2);
    assert!(
        series(&r, "reference").is_empty(),
        "Martin & Moyce has no energies"
    );
}

#[test]
fn the_cavity_centre_lines_are_drawn_over_ghia() {
    let dir = cavity();
    let (path, r) = plot_ok(dir, &["u", "--probe", "u_vertical_centreline", "--at", "1"]);
    assert_eq!(path, dir.join("plots/u_vertical_centreline_u_t1.png"));
    assert_eq!(r["time"], 1.0);
    assert_eq!(r["x"]["label"], "s (m)");
    assert_eq!(r["y"]["label"], "u (m/s)");
    assert_eq!(
        points(series(&r, "run")[0]).len(),
        129,
        "the probe's points"
    );
    let reference = series(&r, "reference");
    assert_eq!(reference.len(), 1);
    assert_eq!(reference[0]["label"], "Ghia et al. 1982 (Re = 100)");
    // Ghia's u/U against y/L, at L = 1 mm, U = 1 mm/s; s runs up from the floor.
    let ghia = sphfsi::validation::reference::column(sphfsi::validation::reference::GHIA_U, 1);
    let drawn = points(reference[0]);
    assert_eq!(drawn.len(), ghia.len());
    for ((s, u), (y, ur)) in drawn.iter().zip(&ghia) {
        assert!((s - y * 1e-3).abs() < 1e-12 && (u - ur * 1e-3).abs() < 1e-12);
    }
    assert!(count(&png(&path), RED) > 100);

    // The other orientation, at the output time nearest 0.9 s.
    let (_, r) = plot_ok(
        dir,
        &[
            "y",
            "--vs",
            "u",
            "--probe",
            "u_vertical_centreline",
            "--at",
            "0.9",
        ],
    );
    assert_eq!(r["time"], 1.0);
    let drawn = points(series(&r, "reference")[0]);
    assert!(
        (drawn[1].0 - 0.84123e-3).abs() < 1e-12,
        "u along x: {:?}",
        drawn[1]
    );
    assert!(
        (drawn[1].1 - 0.9766e-3).abs() < 1e-12,
        "y along y: {:?}",
        drawn[1]
    );

    let (_, r) = plot_ok(
        dir,
        &["v", "--probe", "v_horizontal_centreline", "--at", "0.5"],
    );
    assert_eq!(r["time"], 0.5);
    assert_eq!(points(series(&r, "reference")[0]).len(), 17);
    // Ghia's u is not on the horizontal line.
    let (_, r) = plot_ok(
        dir,
        &["u", "--probe", "v_horizontal_centreline", "--at", "0.5"],
    );
    assert!(series(&r, "reference").is_empty());
}

#[test]
fn the_shear_cavity_is_drawn_over_the_stokes_solution() {
    use sphfsi::validation::reference::{STOKES_U, column};
    let (_, r) = plot_ok(
        shear_cavity(),
        &["u", "--probe", "u_vertical_centreline", "--at", "0.2"],
    );
    let reference = series(&r, "reference");
    assert_eq!(reference.len(), 1);
    assert_eq!(reference[0]["label"], "Stokes flow (Re = 0)");
    assert_eq!(points(reference[0]).len(), column(STOKES_U, 1).len());
}

#[test]
fn a_cavity_at_another_reynolds_number_plots_without_ghia_and_says_why() {
    let dir = cavity_re50();
    let o = sphfsi(&[
        "plot",
        dir.to_str().unwrap(),
        "u",
        "--probe",
        "u_vertical_centreline",
        "--at",
        "0.5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(
            "note: no reference drawn: Ghia et al. 1982 (Re = 100) is for Re = U L / ν = 100"
        ),
        "{err}"
    );
    let json = dir.join("plots/u_vertical_centreline_u_t0.5.json");
    let r: Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    assert!(series(&r, "reference").is_empty());
    assert!(
        r["reference_note"].as_str().unwrap().contains("give 50"),
        "{}",
        r["reference_note"]
    );
}

#[test]
fn the_channel_flow_profile_is_drawn_over_its_series_at_the_probes_time() {
    let dir = couette();
    let (_, r) = plot_ok(dir, &["u", "--probe", "across", "--at", "0.045"]);
    let t = r["time"].as_f64().unwrap();
    assert!((t - 0.045).abs() < 1e-9, "{t}");
    let reference = series(&r, "reference");
    assert_eq!(reference.len(), 1);
    let exact = points(reference[0]);
    // The probe runs from the lower plate (s = 0, at rest) to the sliding one.
    let (l, v, nu) = (1e-3, 2.5e-5, 1e-6);
    assert!(exact[0].1.abs() < 1e-12);
    assert!((exact.last().unwrap().1 - v).abs() < 1e-12);
    for &(s, u) in &exact {
        assert!((u - sphfsi::validation::analytic::couette(s, t, l, v, nu)).abs() < 1e-15);
    }
    // The run's profile is near the exact one in the middle of the channel.
    let run = points(series(&r, "run")[0]);
    let mid = run[10];
    let want = sphfsi::validation::analytic::couette(mid.0, t, l, v, nu);
    assert!((mid.1 - want).abs() < 0.1 * v, "{mid:?} against {want}");
}

#[test]
fn a_body_column_is_labelled_with_its_units() {
    let dir = floating_box();
    let (path, r) = plot_ok(dir, &["fluid_fy", "--body", "box"]);
    assert_eq!(path, dir.join("plots/box_fluid_fy.png"));
    assert_eq!(r["y"]["label"], "fluid_fy (N/m)");
    let (path, r) = plot_ok(dir, &["y", "--vs", "x", "--body", "box"]);
    assert_eq!(path, dir.join("plots/box_y_vs_x.png"));
    assert_eq!(r["x"]["label"], "x (m)");
    png(&path);
}

/// Every column the writers' headers name has units, except `bodies.csv`'s `body` (a name).
#[test]
fn every_written_column_has_units() {
    use sphfsi::plot::units::units;
    let probe = "time,s,x,y,u,v,pressure,density,temperature";
    let bodies = sphfsi::output::files::BODIES_HEADER;
    for header in [sphfsi::diagnostics::Diagnostics::HEADER, bodies, probe] {
        for c in header.split(',').filter(|c| *c != "body") {
            assert!(units(c).is_some(), "{c} has no units");
        }
    }
    assert_eq!(units("speed"), None);
}

#[test]
fn bad_input_exits_with_2_a_message_and_writes_nothing() {
    let dam = dam_break();
    let cav = cavity();
    let (d, c) = (dam.to_str().unwrap(), cav.to_str().unwrap());
    let out = tmp("bad").with_extension("png");
    let o = out.to_str().unwrap();
    let empty = tmp("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let e = empty.to_str().unwrap();
    let probe = "u_vertical_centreline";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec![e, "front_x"], "not a run's output folder"),
        (vec![d, "front_y"], "known: time, step, dt"),
        (vec![d, "front_x", "--vs", "speed"], "no column `speed`"),
        (
            vec![d, "front_x", "max_speed"],
            "different units (front_x: m, max_speed: m/s)",
        ),
        (
            vec![d, "x", "--body", "box"],
            "no body `box`; it has no bodies",
        ),
        (vec![c, "u", "--probe", "u"], "needs --at"),
        (vec![c, "u", "--at", "1"], "give --probe"),
        (
            vec![c, "u", "--probe", "nope", "--at", "1"],
            "known: u_vertical_centreline, v_horizontal_centreline",
        ),
        (
            vec![c, "u", "--probe", probe, "--at", "1.5"],
            "output times from 0 s to 1 s",
        ),
        (
            vec![c, "u", "--probe", probe, "--at", "-0.1"],
            "output times from 0 s to 1 s",
        ),
        (
            vec![c, "body", "--probe", probe, "--at", "1"],
            "no column `body`",
        ),
        (vec![d, "front_x", "--size", "0x600"], "240 to 16384"),
        (vec![d, "front_x", "--size", "900x16385"], "160 to 16384"),
        (vec![d, "front_x", "--size", "big"], "WIDTHxHEIGHT"),
        (vec![d, "front_x", "--out", "plot.svg"], "ending in .png"),
    ];
    for (mut args, says) in cases {
        args.insert(0, "plot");
        if !args.contains(&"--out") {
            args.extend(["--out", o]);
        }
        fails_with_2(&args, says);
        assert!(!out.exists(), "{args:?} wrote {o}");
        assert!(
            !out.with_extension("json").exists(),
            "{args:?} wrote its JSON"
        );
    }
    // A target below a file cannot be created, even by root.
    let target = dam.join("case.toml/front.png");
    fails_with_2(
        &["plot", d, "front_x", "--out", target.to_str().unwrap()],
        "cannot write",
    );
    assert!(!empty.join("plots").exists());
    // A folder where the PNG would go is not replaced, and no temporary file is left.
    let folder = empty.join("taken.png");
    std::fs::create_dir_all(&folder).unwrap();
    fails_with_2(
        &["plot", d, "front_x", "--out", folder.to_str().unwrap()],
        "cannot write",
    );
    let left: Vec<_> = std::fs::read_dir(&empty).unwrap().collect();
    assert_eq!(left.len(), 1, "{left:?}");
}
