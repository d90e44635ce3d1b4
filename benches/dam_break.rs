//! Throughput, scaling and memory of the solver on the seed paper's dam break (1 m × 2 m
//! column in a 4 m wide tank, the default scheme of `cases/dam_break.toml`) at ~1.7 k, 20 k,
//! 100 k and 1 M fluid particles, on 1 and on 2 threads.
//!
//! `cargo bench` runs every size and thread count, each in a child process of its own so
//! that the peak memory (VmHWM) belongs to that size alone, and prints per size: particles,
//! steps, wall time, fluid particle-steps per second, nanoseconds per particle-step, peak
//! memory per fluid particle (the solver alone, before the first frame, and with the
//! output), and the share of the wall time of each phase of the step. A
//! fluid frame is written every `OUTPUT_EVERY` steps through the run's background writer,
//! so output is part of the cost, as in a real run.
//!
//! `BENCH_SIZES=0,1` picks sizes by index, `BENCH_THREADS=2` the thread counts and
//! `BENCH_STEPS=n` overrides the step count and `BENCH_OUTPUT_EVERY=n` the output interval
//! (0: no output), for profiling; `BENCH_SET="key=value;..."` adds case overrides.

use sphfsi::output::vtk::PvdSeries;
use sphfsi::output::writer::FrameWriter;
use sphfsi::{Case, Simulation};
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// (dx, steps): 29 × 58 = 1682, 100 × 200 = 20 000, 224 × 448 = 100 352 and
/// 707 × 1414 = 999 698 particles in the column.
const SIZES: [(f64, u64); 4] = [
    (1.0 / 29.0, 2000),
    (1.0 / 100.0, 300),
    (1.0 / 224.0, 60),
    (1.0 / 707.0, 8),
];
const OUTPUT_EVERY: u64 = 50;
const WARM_UP: u64 = 3;

fn list(var: &str, default: &[usize]) -> Vec<usize> {
    std::env::var(var)
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| default.to_vec())
}

/// `var` parsed, or `default` when it is unset or not a number.
fn env_or(var: &str, default: u64) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// Peak resident memory of this process (bytes), from /proc.
fn peak_rss() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// One size on the current rayon pool; prints one line `RESULT <fields...>`.
fn child(size: usize) {
    let (dx, steps) = SIZES[size];
    let steps = env_or("BENCH_STEPS", steps);
    let output_every = env_or("BENCH_OUTPUT_EVERY", OUTPUT_EVERY);
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/dam_break.toml");
    let mut sets = vec![format!("discretization.dx={dx}")];
    // `BENCH_SET="key=value;key=value"`: more overrides, e.g. scheme.precision="mixed".
    if let Ok(more) = std::env::var("BENCH_SET") {
        sets.extend(
            more.split(';')
                .filter(|s| !s.is_empty())
                .map(str::to_string),
        );
    }
    let loaded = Case::load(&case, &sets).expect("case loads");
    let mut sim = Simulation::new(&loaded).expect("case builds");
    let out = std::env::temp_dir().join(format!("sphfsi-bench-{}", std::process::id()));
    std::fs::create_dir_all(out.join("fluid")).expect("bench output folder");
    let mut writer = FrameWriter::new(PvdSeries::new(out.join("fluid.pvd")));
    // A few steps to warm caches and let the flow start.
    for _ in 0..WARM_UP {
        sim.advance(f64::INFINITY).expect("no divergence");
    }
    let before = sim.phases;
    // The solver's own peak (state, build and warm-up), before any frame is written.
    let state_rss = peak_rss().unwrap_or(f64::NAN);
    let t0 = Instant::now();
    for s in 0..steps {
        sim.advance(f64::INFINITY).expect("no divergence");
        if output_every > 0 && s % output_every == 0 {
            let t = Instant::now();
            let name = format!("fluid/fluid_{s:06}.vtu");
            writer
                .fluid_frame(out.join(&name), name, sim.time, &sim.fluid, Vec::new())
                .expect("frame written");
            sim.phases.output += t.elapsed().as_secs_f64();
        }
    }
    // The last frame is on disk before the clock stops.
    let t = Instant::now();
    writer.finish().expect("frames written");
    sim.phases.output += t.elapsed().as_secs_f64();
    let wall = t0.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&out);
    let n = sim.fluid.len();
    print!(
        "RESULT {n} {steps} {wall} {state_rss} {}",
        peak_rss().unwrap_or(f64::NAN)
    );
    for ((_, a), (_, b)) in sim.phases.entries().iter().zip(before.entries()) {
        print!(" {}", 100.0 * (a - b) / wall);
    }
    println!();
}

fn main() {
    if std::env::var("SPHFSI_BENCH_CHILD").is_ok() {
        // On a worker of the pool, as the sphfsi binary runs (see its main).
        rayon::scope(|_| child(env_or("SPHFSI_BENCH_CHILD", 0) as usize));
        return;
    }
    let exe = std::env::current_exe().expect("own path");
    let sizes = list("BENCH_SIZES", &[0, 1, 2, 3]);
    let threads = list("BENCH_THREADS", &[1, 2]);
    let phases: Vec<&str> = sphfsi::profile::PhaseTimes::default()
        .entries()
        .iter()
        .map(|(name, _)| *name)
        .collect();
    println!(
        "dam break (cases/dam_break.toml, default scheme); a frame every {OUTPUT_EVERY} steps"
    );
    println!();
    print!(
        "| threads | fluid particles | steps | wall (s) | particle-steps/s | ns/particle-step | peak B/particle: solver | with output |"
    );
    for p in &phases {
        print!(" {p} % |");
    }
    println!();
    println!("|{}", "---|".repeat(8 + phases.len()));
    for &t in &threads {
        for &s in &sizes {
            let output = Command::new(&exe)
                .env("SPHFSI_BENCH_CHILD", s.to_string())
                .env("RAYON_NUM_THREADS", t.to_string())
                .output()
                .expect("child runs");
            let stdout = String::from_utf8_lossy(&output.stdout);
            let Some(line) = stdout.lines().find(|l| l.starts_with("RESULT ")) else {
                eprintln!(
                    "size {s} on {t} threads failed:\n{}",
                    String::from_utf8_lossy(&output.stderr)
                );
                continue;
            };
            let v: Vec<f64> = line[7..]
                .split_whitespace()
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect();
            let (n, steps, wall, state, rss) = (v[0], v[1], v[2], v[3], v[4]);
            let rate = n * steps / wall;
            print!(
                "| {t} | {n:.0} | {steps:.0} | {wall:.2} | {:.2} M | {:.0} | {:.0} | {:.0} |",
                rate / 1e6,
                1e9 / rate,
                state / n,
                rss / n
            );
            for share in &v[5..] {
                print!(" {share:.1} |");
            }
            println!();
        }
    }
}
