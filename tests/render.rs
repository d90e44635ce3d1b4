//! `sphfsi render` on short runs: the pictures' size, colours where the field is known,
//! the body's outline where bodies.csv puts it, the GIF's frames, and exit code 2 on bad
//! input.

mod common;

use sphfsi::render::colormap::Colormap;
use sphfsi::render::frames::{FluidFile, Trajectories};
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
