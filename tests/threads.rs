//! Results do not depend on the thread count: every pass is a gather in which a particle
//! (or a chunk of eight, in mixed precision) writes only its own entries and sums its
//! neighbours in index order, so 1 and 2 threads give the same bits. In process for the
//! fluid's fields, and through the binary for every file that a run of every case writes.

mod common;

use sphfsi::{Case, Simulation};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Positions, velocities and densities after `steps` steps of `name` on `threads` threads.
fn run(name: &str, overrides: &[&str], threads: usize, steps: usize) -> Vec<u64> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = Simulation::new(&common::load(name, overrides)).unwrap();
        for _ in 0..steps {
            sim.advance(f64::INFINITY).unwrap();
        }
        let f = &sim.fluid;
        (0..f.len())
            .flat_map(|i| [f.pos[i].x, f.pos[i].y, f.vel[i].x, f.vel[i].y, f.rho[i]])
            .map(f64::to_bits)
            .collect()
    })
}

fn same_bits(name: &str, overrides: &[&str]) {
    same_bits_after(name, overrides, 100);
}

fn same_bits_after(name: &str, overrides: &[&str], steps: usize) {
    let (one, two) = (
        run(name, overrides, 1, steps),
        run(name, overrides, 2, steps),
    );
    assert!(!one.is_empty());
    assert!(one == two, "{name} {overrides:?}: 1 and 2 threads differ");
}

/// 20 000 particles: above the size from which the cell sort runs in two parts on two
/// threads (`neighbors::CellIndex::sort`) and the element-wise loops split.
#[test]
fn dam_break_at_20_k_particles_is_the_same_on_one_and_two_threads() {
    same_bits_after("dam_break", &["discretization.dx=0.01"], 30);
}

#[test]
fn dam_break_is_the_same_on_one_and_two_threads_in_mixed_and_double_precision() {
    same_bits("dam_break", &["scheme.precision=\"mixed\""]);
    same_bits("dam_break", &["scheme.precision=\"double\""]);
}

#[test]
fn floating_box_with_dummy_walls_is_the_same_on_one_and_two_threads() {
    let dx = "discretization.dx=0.04";
    same_bits(
        "dam_break_floating_box",
        &[dx, "scheme.precision=\"mixed\""],
    );
    same_bits(
        "dam_break_floating_box",
        &[dx, "scheme.precision=\"double\""],
    );
    // The staggered integrator's density pass (in lanes).
    same_bits(
        "dam_break_floating_box",
        &[dx, "time.integrator=\"staggered\""],
    );
}

/// Runs the binary on `case` with `threads` threads and `sets` into a fresh folder named
/// by `tag` (the tests run at the same time, some on the same case).
fn run_cli(case: &Path, sets: &[String], threads: usize, tag: &str) -> PathBuf {
    let name = case.file_stem().unwrap().to_string_lossy();
    let out = std::env::temp_dir().join(format!(
        "sphfsi-threads-{tag}-{name}-{threads}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&out);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphfsi"));
    cmd.arg("run").arg(case).arg("--out").arg(&out).args([
        "--quiet",
        "--threads",
        &threads.to_string(),
    ]);
    for s in sets {
        cmd.args(["--set", s]);
    }
    let o = cmd.output().unwrap();
    assert!(
        o.status.success(),
        "{name} on {threads} threads: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    out
}

/// The same files in `a` and `b`, byte for byte, and the same summary but for the clock;
/// returns the number of frames.
fn same_files(label: &str, a: &Path, b: &Path) -> u64 {
    let s = common::outputs::assert_same_outputs(label, a, b, |_| false);
    assert_eq!(s["status"], "completed", "{label}");
    s["frames"].as_u64().unwrap()
}

/// Runs `case` on 1 and 2 threads with `sets` and compares what they wrote.
fn same_output(case: &Path, sets: &[String], min_frames: u64, tag: &str) {
    let label = format!("{} {sets:?}", case.file_name().unwrap().display());
    let (one, two) = (run_cli(case, sets, 1, tag), run_cli(case, sets, 2, tag));
    let frames = same_files(&label, &one, &two);
    assert!(frames >= min_frames, "{label}: {frames} frames");
    println!(
        "{label}: {} files, {frames} frames, the same on 1 and 2 threads",
        common::outputs::files(&one).len()
    );
    std::fs::remove_dir_all(one).unwrap();
    std::fs::remove_dir_all(two).unwrap();
}

/// Steps between two frames of the short runs of every case.
const STEPS_PER_FRAME: f64 = 30.0;

/// Every case of `cases/` (not its subfolders, which hold sweep specs), at its own
/// resolution, to three output intervals of 30 first time steps each: four frames, about
/// 90 steps: every phase of a run (settling, steps, outputs), each many times over. A
/// settling phase is cut to one interval: its steps are the run's passes (and the packing,
/// where the case has it), and its full length (up to 3400 steps) would take most of the
/// time budget.
#[test]
fn every_case_writes_the_same_files_on_one_and_two_threads() {
    let mut cases: Vec<PathBuf> = std::fs::read_dir(common::crate_path("cases"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "toml"))
        .collect();
    cases.sort();
    assert!(!cases.is_empty());
    for case in &cases {
        let loaded = Case::load(case, &[]).expect("case loads");
        let dt = Simulation::new(&loaded).expect("case builds").dt;
        // Three significant digits: a short number in the case's resolved TOML.
        let interval: f64 = format!("{:.3e}", STEPS_PER_FRAME * dt).parse().unwrap();
        let mut sets = vec![
            format!("time.end={:.4e}", 3.0 * interval),
            format!("time.output_interval={interval}"),
        ];
        if let Some(s) = &loaded.case.settling {
            sets.push(format!("settling.duration={}", s.duration.min(interval)));
        }
        same_output(case, &sets, 3, "short");
    }
}

/// The main job to 2 s at its own resolution and output interval (0.02 s): the surge has hit
/// the box and carried it, with contacts and splashes.
#[test]
fn main_job_to_2_s_writes_the_same_files_on_one_and_two_threads() {
    same_output(
        &common::crate_path("cases/dam_break_floating_box.toml"),
        &["time.end=2.0".to_string()],
        100,
        "main",
    );
}
