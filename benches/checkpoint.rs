//! The cost of a checkpoint: bytes per particle, and the time to encode and write one and
//! to read and restore it, on the dam break at ~1 M fluid particles (and the main job, with
//! its rapier body, at the paper's resolution).
//!
//! `cargo bench --bench checkpoint` prints, per case: fluid and boundary particles, the
//! file's size and bytes per fluid particle, and the best and median of `REPEATS` writes
//! (snapshot, encode, write, sync and rename) and reads (read, check, decode, restore into a
//! simulation built from the case). The file goes to the system's temporary folder; the
//! write includes syncing the file and the folder to the disk that folder is on (a tmpfs
//! makes the sync free).
//! `BENCH_CHECKPOINT_DX=0.005` picks another spacing for the dam break.

use sphfsi::checkpoint::{Checkpoint, OutputState, file, store};
use sphfsi::{Case, Simulation};
use std::borrow::Cow;
use std::path::Path;
use std::time::Instant;

const REPEATS: usize = 5;

fn main() {
    let dx: f64 = std::env::var("BENCH_CHECKPOINT_DX")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0 / 707.0);
    measure("dam_break", &[format!("discretization.dx={dx}")]);
    measure("dam_break_floating_box", &[]);
}

fn measure(name: &str, overrides: &[String]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("cases/{name}.toml"));
    let loaded = Case::load(&path, overrides).expect("the case loads");
    let mut sim = Simulation::new(&loaded).expect("the case builds");
    sim.advance(f64::INFINITY).expect("a step");
    let out = std::env::temp_dir().join(format!("sphfsi-bench-checkpoint-{}", std::process::id()));
    let mut writes = Vec::new();
    let mut written = None;
    for _ in 0..REPEATS {
        let t = Instant::now();
        let state = Checkpoint {
            case_text: Cow::Borrowed(&loaded.text),
            sim: sim.snapshot(),
            output: OutputState::default(),
        };
        written = Some(store::write(&out, sim.step, &state).expect("written"));
        writes.push(t.elapsed().as_secs_f64());
    }
    let written = written.expect("one write");
    let bytes = std::fs::metadata(&written).expect("the file").len();
    let mut reads = Vec::new();
    // Restored into one simulation built from the case: each restore replaces all its state.
    let mut fresh = Simulation::new(&loaded).expect("the case builds");
    for _ in 0..REPEATS {
        let t = Instant::now();
        let raw = std::fs::read(&written).expect("read");
        let cp = file::decode(&written, &raw).expect("decodes");
        fresh.restore(cp.sim).expect("restores");
        reads.push(t.elapsed().as_secs_f64());
    }
    let _ = std::fs::remove_dir_all(&out);
    let n = sim.fluid.len();
    println!(
        "{name}: {n} fluid + {} boundary particles; checkpoint {:.1} MB, {:.0} B per fluid particle; write {} s, read and restore {} s (best / median of {REPEATS})",
        sim.boundary.len(),
        bytes as f64 / 1e6,
        bytes as f64 / n as f64,
        best_median(&mut writes),
        best_median(&mut reads)
    );
}

fn best_median(v: &mut [f64]) -> String {
    v.sort_by(f64::total_cmp);
    format!("{:.3} / {:.3}", v[0], v[v.len() / 2])
}
