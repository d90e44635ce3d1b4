//! `sphfsi render` on short runs: the pictures' size, colours where the field is known,
//! the body's outline where bodies.csv puts it, the GIF's frames, and exit code 2 on bad
//! input.

mod common;

use sphfsi::render::colormap::Colormap;
use sphfsi::render::frames::FluidFile;
use sphfsi::render::run_files::Trajectories;
use sphfsi::render::{Field, frames};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use common::cli::{fails_with_2, png, sphfsi};

fn tmp(name: &str) -> PathBuf {
    common::cli::tmp(&format!("render-{name}"))
}

/// Runs `case` once per test binary into its own folder.
fn run(cell: &'static OnceLock<PathBuf>, name: &str, case: &str, set: &[&str]) -> &'static Path {
    common::cli::run_once(cell, &format!("render-{name}"), case, set)
}

fn hydrostatic() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "hydrostatic",
        "cases/hydrostatic.toml",
        &[
            "time.end=0.02",
            "time.output_interval=0.01",
            "settling.duration=0.01",
        ],
    )
}

fn heat() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "heat",
        "cases/heat_fixed_walls.toml",
        &["time.end=0.072"],
    )
}

fn floating_box() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    run(
        &D,
        "box",
        "cases/dam_break_floating_box.toml",
        &["time.end=0.1"],
    )
}

fn render_ok(dir: &Path, args: &[&str]) -> serde_json::Value {
    let mut all = vec!["render", dir.to_str().unwrap()];
    all.extend(args);
    let o = sphfsi(&all);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = args
        .iter()
        .position(|a| *a == "--out")
        .map_or(dir.join("render"), |k| PathBuf::from(args[k + 1]));
    let text = std::fs::read_to_string(out.join("render.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The pixel of world point `p` under the view of `report`.
fn pixel(report: &serde_json::Value, p: [f32; 2]) -> (u32, u32) {
    let v = &report["view"];
    let (a, b, s) = (
        v["a"].as_f64().unwrap(),
        v["b"].as_f64().unwrap(),
        v["s"].as_f64().unwrap(),
    );
    ((a + s * p[0] as f64) as u32, (b - s * p[1] as f64) as u32)
}

fn rgb(pix: &tiny_skia::Pixmap, (x, y): (u32, u32)) -> [u8; 3] {
    let c = pix.pixel(x, y).unwrap();
    [c.red(), c.green(), c.blue()]
}

fn close(a: [u8; 3], b: [u8; 3], tol: i32) -> bool {
    a.iter()
        .zip(&b)
        .all(|(&x, &y)| (x as i32 - y as i32).abs() <= tol)
}

/// The last frame's positions and `field`.
fn last_frame(dir: &Path, field: Field) -> (f64, Vec<[f32; 2]>, Vec<f32>) {
    let f = frames::list_frames(dir).unwrap().pop().unwrap();
    let mut file = FluidFile::open(&f.path).unwrap();
    let (mut p, mut v) = (Vec::new(), Vec::new());
    file.positions(&mut p).unwrap();
    file.field(field, &mut v).unwrap();
    (f.time, p, v)
}

#[test]
fn hydrostatic_pressure_is_high_at_the_bottom_and_low_at_the_top() {
    let dir = hydrostatic();
    let report = render_ok(dir, &["--field", "pressure", "--size", "800x600"]);
    let range = report["range"].as_array().unwrap();
    let (lo, hi) = (range[0].as_f64().unwrap(), range[1].as_f64().unwrap());
    let n = frames::list_frames(dir).unwrap().len();
    assert_eq!(report["frames"].as_array().unwrap().len(), n);
    let pix = png(&dir.join("render/fluid_000002.png"));
    assert_eq!((pix.width(), pix.height()), (800, 600));
    let (_, p, v) = last_frame(dir, Field::Pressure);
    // The particles nearest the bottom and the top of the column's middle.
    let middle: Vec<usize> = (0..p.len())
        .filter(|&i| (p[i][0] - 0.5).abs() < 0.03)
        .collect();
    let by_y = |i: &&usize| p[**i][1];
    let bottom = *middle
        .iter()
        .min_by(|a, b| by_y(a).total_cmp(&by_y(b)))
        .unwrap();
    let top = *middle
        .iter()
        .max_by(|a, b| by_y(a).total_cmp(&by_y(b)))
        .unwrap();
    let viridis = Colormap::viridis();
    let t = |i: usize| ((v[i] as f64 - lo) / (hi - lo)) as f32;
    assert!(t(bottom) > 0.6, "bottom at {} of the scale", t(bottom));
    assert!(t(top) < 0.2, "top at {} of the scale", t(top));
    for (i, what) in [(bottom, "bottom"), (top, "top")] {
        let c = rgb(&pix, pixel(&report, p[i]));
        assert!(
            close(c, viridis.at(t(i)), 6),
            "{what}: pixel {c:?}, colour map {:?}",
            viridis.at(t(i))
        );
    }
}

#[test]
fn next_to_the_hot_wall_the_particles_are_in_the_hot_colour() {
    let dir = heat();
    let out = tmp("heat-out");
    let report = render_ok(
        dir,
        &[
            "--field",
            "temperature",
            "--range",
            "20,60",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let pix = png(&out.join("fluid_000002.png"));
    assert_eq!((pix.width(), pix.height()), (1280, 720), "the default size");
    let (_, p, v) = last_frame(dir, Field::Temperature);
    // The particle nearest the left wall at mid-height, and the centre's.
    let wall = (0..p.len())
        .filter(|&i| (p[i][1] - 0.5e-3).abs() < 3e-5)
        .min_by(|&a, &b| p[a][0].total_cmp(&p[b][0]))
        .unwrap();
    let centre = (0..p.len())
        .min_by(|&a, &b| {
            let d = |i: usize| (p[i][0] - 0.5e-3).hypot(p[i][1] - 0.5e-3);
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    let viridis = Colormap::viridis();
    let hot = rgb(&pix, pixel(&report, p[wall]));
    assert!(v[wall] > 55.0, "{}", v[wall]);
    // At 7/8 of the scale and above: viridis's yellow end.
    let expected = viridis.at((v[wall] - 20.0) / 40.0);
    assert!(close(hot, expected, 6), "{hot:?}, colour map {expected:?}");
    assert!(
        close(hot, viridis.at(1.0), 60),
        "{hot:?} is not the hot end"
    );
    let cold = rgb(&pix, pixel(&report, p[centre]));
    assert!(close(cold, viridis.at((v[centre] - 20.0) / 40.0), 6));
    assert!(!close(cold, hot, 60), "centre {cold:?} and wall {hot:?}");
}

#[test]
fn the_box_outline_is_drawn_where_bodies_csv_puts_it_and_the_gif_has_every_frame() {
    let dir = floating_box();
    let out = tmp("box-out");
    let o = out.to_str().unwrap();
    let report = render_ok(dir, &["--gif", "--size", "1000x800", "--out", o]);
    let listed = frames::list_frames(dir).unwrap();
    assert_eq!(report["frames"].as_array().unwrap().len(), listed.len());
    let last = listed.last().unwrap();
    let pose = Trajectories::read(dir)
        .unwrap()
        .pose("box", last.time)
        .unwrap();
    let pix = png(&out.join(format!("{}.png", last.stem())));
    assert_eq!((pix.width(), pix.height()), (1000, 800));
    let (s, c) = pose.angle.sin_cos();
    // Points along the four edges of the 0.4 m box, each checked for an outline pixel
    // within one pixel of it (the stroke is 2 px wide).
    let mut checked = 0;
    for k in 0..4 {
        for j in 1..8 {
            let u = -0.2 + 0.4 * j as f64 / 8.0;
            let q = match k {
                0 => (u, -0.2),
                1 => (0.2, u),
                2 => (u, 0.2),
                _ => (-0.2, u),
            };
            let w = [
                (pose.x + c * q.0 - s * q.1) as f32,
                (pose.y + s * q.0 + c * q.1) as f32,
            ];
            let (x, y) = pixel(&report, w);
            let dark = (x - 1..=x + 1)
                .flat_map(|i| (y - 1..=y + 1).map(move |j| (i, j)))
                .any(|p| close(rgb(&pix, p), [0, 0, 0], 40));
            assert!(dark, "no outline at edge {k}, point {j} ({x}, {y})");
            checked += 1;
        }
    }
    assert_eq!(checked, 28);
    // The GIF: one frame per picture.
    let file = std::fs::File::open(out.join("speed.gif")).unwrap();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::Indexed);
    let mut dec = opts.read_info(file).unwrap();
    assert_eq!((dec.width(), dec.height()), (1000, 800));
    let mut n = 0;
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert_eq!(f.delay, 4, "25 frames per second");
        n += 1;
    }
    assert_eq!(n, listed.len());
    // --every 2 keeps frames 0, 2, 4.
    let out2 = tmp("box-every");
    let r = render_ok(
        dir,
        &[
            "--every",
            "2",
            "--field",
            "vx",
            "--out",
            out2.to_str().unwrap(),
        ],
    );
    let names: Vec<&str> = r["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f[1].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["fluid_000000.png", "fluid_000002.png", "fluid_000004.png"]
    );
    assert_eq!(r["colormap"], "RdBu (reversed)");
    let range = r["range"].as_array().unwrap();
    assert_eq!(range[0].as_f64().unwrap(), -range[1].as_f64().unwrap());
}

#[test]
fn bad_input_exits_with_2_and_a_message() {
    let dir = hydrostatic();
    let d = dir.to_str().unwrap();
    let empty = tmp("empty");
    std::fs::create_dir_all(&empty).unwrap();
    fails_with_2(&["render", empty.to_str().unwrap()], "no fluid.pvd");
    fails_with_2(&["render", d, "--field", "temperature"], "[energy]");
    fails_with_2(&["render", d, "--field", "vorticity"], "no field");
    fails_with_2(&["render", d, "--size", "0x720"], "64 to 16384");
    fails_with_2(&["render", d, "--size", "16385x720"], "64 to 16384");
    fails_with_2(&["render", d, "--range", "2,1"], "LO must be less than HI");
    fails_with_2(&["render", d, "--range", "1,1"], "LO must be less than HI");
    fails_with_2(&["render", d, "--every", "0"], "--every");
    // A target below a file cannot be created, even by root.
    let file = tmp("a-file");
    std::fs::write(&file, "x").unwrap();
    let target = file.join("render");
    fails_with_2(
        &["render", d, "--out", target.to_str().unwrap()],
        "cannot write",
    );
}

/// Runs `case` with `args` (and `--render ...`) into a fresh folder `name`.
fn run_rendering(name: &str, case: &str, args: &[&str]) -> PathBuf {
    let out = tmp(name);
    let mut all = vec!["run", case, "--out", out.to_str().unwrap(), "--quiet"];
    all.extend(args);
    let o = sphfsi(&all);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The (time, picture) pairs a `render.json` lists.
fn pictures(report: &serde_json::Value) -> Vec<(f64, String)> {
    report["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| (f[0].as_f64().unwrap(), f[1].as_str().unwrap().to_string()))
        .collect()
}

/// The largest difference of any channel of any pixel of two pictures of one size.
fn max_difference(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap) -> u8 {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    a.data()
        .iter()
        .zip(b.data())
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

#[test]
fn run_with_render_draws_every_frame_as_render_does_on_the_physical_range() {
    let dir = run_rendering(
        "live-heat",
        "cases/heat_fixed_walls.toml",
        &["--set", "time.end=0.072", "--render", "temperature"],
    );
    let listed = frames::list_frames(&dir).unwrap();
    let report = read_json(&dir.join("render/render.json"));
    let drawn = pictures(&report);
    assert_eq!(drawn.len(), listed.len(), "one picture per frame");
    for (f, (t, name)) in listed.iter().zip(&drawn) {
        assert_eq!(*t, f.time);
        assert_eq!(*name, format!("{}.png", f.stem()));
    }
    // The range is fixed before the run from the fluid's 20 °C and the wall's 60 °C.
    assert_eq!(report["range"], serde_json::json!([20.0, 60.0]));
    // `sphfsi render` of the finished run on that range draws the same pictures.
    let after = tmp("live-heat-after");
    render_ok(
        &dir,
        &[
            "--field",
            "temperature",
            "--range",
            "20,60",
            "--out",
            after.to_str().unwrap(),
        ],
    );
    for (_, name) in &drawn {
        let (live, later) = (png(&dir.join("render").join(name)), png(&after.join(name)));
        assert_eq!(max_difference(&live, &later), 0, "{name}");
    }
}

#[test]
fn a_resumed_run_draws_the_pictures_of_a_run_never_stopped() {
    let box_case = "cases/dam_break_floating_box.toml";
    let whole = run_rendering(
        "live-whole",
        box_case,
        &[
            "--set",
            "time.end=0.14",
            "--render",
            "--render-size",
            "320x180",
        ],
    );
    let part = run_rendering(
        "live-part",
        box_case,
        &[
            "--set",
            "time.end=0.1",
            "--set",
            "time.checkpoint_interval=0.05",
            "--render",
            "--render-size",
            "320x180",
        ],
    );
    let o = sphfsi(&[
        "resume",
        part.to_str().unwrap(),
        "--set",
        "time.end=0.14",
        "--quiet",
        "--render",
        "--render-size",
        "320x180",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (
        read_json(&whole.join("render/render.json")),
        read_json(&part.join("render/render.json")),
    );
    assert_eq!(pictures(&a), pictures(&b));
    assert_eq!(pictures(&a).len(), 8, "0 to 0.14 s every 0.02 s");
    assert_eq!(a["range"], b["range"]);
    // The resumed run is the bits of the one never stopped, so are its pictures.
    for (_, name) in pictures(&a) {
        let (x, y) = (
            png(&whole.join("render").join(&name)),
            png(&part.join("render").join(&name)),
        );
        assert_eq!(max_difference(&x, &y), 0, "{name}");
    }
    // The box is drawn: the picture has black outline pixels.
    let last = png(&whole.join("render/fluid_000007.png"));
    let black = last
        .data()
        .chunks(4)
        .filter(|p| p[..3] == [0, 0, 0])
        .count();
    assert!(black > 20, "{black} black pixels");
}

#[test]
fn run_with_render_refuses_what_it_cannot_draw_before_writing_anything() {
    let out = tmp("live-bad");
    let o = out.to_str().unwrap();
    let case = "cases/hydrostatic.toml";
    fails_with_2(
        &["run", case, "--out", o, "--render", "temperature"],
        "[energy]",
    );
    fails_with_2(
        &["run", case, "--out", o, "--render", "vorticity"],
        "no field",
    );
    fails_with_2(
        &[
            "run",
            case,
            "--out",
            o,
            "--render",
            "--render-size",
            "0x720",
        ],
        "64 to 16384",
    );
    fails_with_2(
        &["run", case, "--out", o, "--render", "--render-range", "2,1"],
        "LO must be less than HI",
    );
    fails_with_2(
        &[
            "run",
            case,
            "--out",
            o,
            "--render",
            "--set",
            "output.vtk=false",
        ],
        "output.vtk = false",
    );
    // Render options without --render are a usage error.
    fails_with_2(
        &["run", case, "--out", o, "--render-size", "320x180"],
        "--render",
    );
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn arrows_and_streamlines_follow_the_exact_taylor_green_field() {
    use sphfsi::kernel::KernelKind;
    use sphfsi::math::Vec2;
    use sphfsi::render::flow::{Particles, VelocityGrid};
    use std::f64::consts::PI;
    let dir = run_rendering(
        "tg",
        "cases/taylor_green.toml",
        &[
            "--set",
            "time.end=0.001",
            "--set",
            "time.output_interval=0.001",
        ],
    );
    // Frame 0: u = -cos 2πx sin 2πy, v = sin 2πx cos 2πy, stream function
    // ψ = cos 2πx cos 2πy / 2π.
    let exact = |p: Vec2| {
        let (x, y) = (2.0 * PI * p.x, 2.0 * PI * p.y);
        Vec2::new(-x.cos() * y.sin(), x.sin() * y.cos())
    };
    let psi = |p: Vec2| (2.0 * PI * p.x).cos() * (2.0 * PI * p.y).cos() / (2.0 * PI);
    let frame = &frames::list_frames(&dir).unwrap()[0];
    let mut f = FluidFile::open(&frame.path).unwrap();
    let (mut pos, mut vel, mut mass, mut rho) = (vec![], vec![], vec![], vec![]);
    f.positions(&mut pos).unwrap();
    f.velocities(&mut vel).unwrap();
    f.component("mass", 0, &mut mass).unwrap();
    f.component("density", 0, &mut rho).unwrap();
    let p = Particles {
        pos: &pos,
        vel: &vel,
        mass: &mass,
        rho: &rho,
    };
    let dx = 0.01;
    let (lo, hi) = (Vec2::new(0.05, 0.05), Vec2::new(0.95, 0.95));
    let grid = VelocityGrid::new(&p, (KernelKind::CubicSpline, 1.3 * dx, dx), lo, hi, dx);
    // The linear MLS fit smooths a sine over the support by about (k h)² = 0.7 % (k = 2π,
    // h = 1.3 dx); 2 % of U leaves room for the f32 frame.
    for (x, v) in grid.nodes() {
        let v = v.expect("every node is in the water");
        assert!(
            (v - exact(x)).norm() < 0.02,
            "{x:?}: {v:?} vs {:?}",
            exact(x)
        );
    }
    // Streamlines are lines of constant ψ. The smoothing above scales the velocity without
    // turning it (the field is an eigenfunction of the Laplacian); the bilinear field
    // between nodes turns it by about (k dx)² / 8 = 0.5 %, which over a vortex's loop
    // (length about 1) moves ψ by 0.005, 3 % of ψ's largest value 1/2π: 5 % is the bound.
    let lines = grid.streamlines(0.05);
    assert!(lines.len() >= 8, "{} streamlines", lines.len());
    for l in &lines {
        let (a, b) = l
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &q| {
                (a.min(psi(q)), b.max(psi(q)))
            });
        assert!(b - a < 0.05 / (2.0 * PI), "ψ from {a} to {b} along a line");
    }
    // The command draws them: the flow's dark grey appears over the particles.
    let out = tmp("tg-out");
    render_ok(
        &dir,
        &["--arrows", "--streamlines", "--out", out.to_str().unwrap()],
    );
    let pix = png(&out.join("fluid_000000.png"));
    let flow = pix
        .data()
        .chunks(4)
        .filter(|q| q[..3] == [30, 30, 30])
        .count();
    assert!(flow > 1000, "{flow} pixels of arrows and streamlines");
}
