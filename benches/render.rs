//! The cost of `sphfsi render`: one picture of the dam break at ~100 k fluid particles, and
//! the 301 pictures and GIF of the main job (the floating box, 0 to 6 s, a frame every
//! 0.02 s).
//!
//! `cargo bench --bench render` runs both cases (the runs themselves first, not timed),
//! then renders each folder with the default options (speed, 1280 × 720; the GIF with
//! `--gif`), `REPEATS` times for the single frame, once for the GIF, and prints the wall
//! times: reading the frames (twice: once for the colour range), drawing, PNG encoding and
//! writing, and for the GIF its quantisation and encoding. `BENCH_RENDER_MAIN=DIR` renders
//! an existing run of the main job instead of running it.

use sphfsi::render::{Options, render};
use sphfsi::{Case, RunOptions, run};
use std::path::{Path, PathBuf};
use std::time::Instant;

const REPEATS: usize = 5;

fn run_case(name: &str, overrides: &[&str], out: &Path) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("cases/{name}.toml"));
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let loaded = Case::load(&path, &o).expect("the case loads");
    let opts = RunOptions {
        out_dir: out.to_path_buf(),
        quiet: true,
        interrupt: None,
        force: true,
        render: None,
        on_warning: None,
        on_step: None,
    };
    run(&loaded, &opts).expect("the run completes");
}

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("sphfsi-bench-render-{name}-{}", std::process::id()))
}

fn main() {
    let big = tmp("100k");
    run_case(
        "dam_break",
        &[
            "discretization.dx=0.004464285714285714",
            "settling.duration=1e-5",
            "time.end=1e-5",
            "time.output_interval=1e-5",
        ],
        &big,
    );
    let frames = sphfsi::render::frames::list_frames(&big).expect("frames");
    let first = sphfsi::render::frames::FluidFile::open(&frames[0].path).expect("frame");
    let n = first.len();
    let one = tmp("100k-one");
    // A folder with the first frame alone: the time of one picture.
    std::fs::create_dir_all(one.join("fluid")).unwrap();
    for f in ["case.toml", "summary.json"] {
        std::fs::copy(big.join(f), one.join(f)).unwrap();
    }
    std::fs::create_dir_all(one.join("boundary")).unwrap();
    std::fs::copy(
        big.join("boundary/boundary_000000.vtu"),
        one.join("boundary/boundary_000000.vtu"),
    )
    .unwrap();
    std::fs::copy(&frames[0].path, one.join("fluid/fluid_000000.vtu")).unwrap();
    std::fs::write(
        one.join("fluid.pvd"),
        "<VTKFile type=\"Collection\"><Collection>\n<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"fluid/fluid_000000.vtu\"/>\n</Collection></VTKFile>\n",
    )
    .unwrap();
    let mut times = Vec::new();
    for _ in 0..REPEATS {
        let t = Instant::now();
        render(&one, &Options::default()).expect("renders");
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    println!(
        "one frame, {n} fluid particles, 1280x720: best {:.3} s, median {:.3} s ({} threads)",
        times[0],
        times[REPEATS / 2],
        rayon::current_num_threads()
    );

    let main = std::env::var("BENCH_RENDER_MAIN").map_or_else(
        |_| {
            let d = tmp("main");
            run_case("dam_break_floating_box", &["time.end=6"], &d);
            d
        },
        PathBuf::from,
    );
    let count = sphfsi::render::frames::list_frames(&main)
        .expect("frames")
        .len();
    let t = Instant::now();
    let opts = Options {
        gif: true,
        ..Options::default()
    };
    render(&main, &opts).expect("renders");
    let total = t.elapsed().as_secs_f64();
    let gif = std::fs::metadata(main.join("render/speed.gif")).map_or(0, |m| m.len());
    println!(
        "main job, {count} frames, 1280x720, PNGs and GIF: {total:.2} s ({:.1} ms a frame), GIF {:.1} MB",
        1e3 * total / count as f64,
        gif as f64 / 1e6
    );
    let t = Instant::now();
    render(&main, &Options::default()).expect("renders");
    let png = t.elapsed().as_secs_f64();
    println!(
        "main job, {count} frames, PNGs alone: {png:.2} s ({:.1} ms a frame)",
        1e3 * png / count as f64
    );
}
