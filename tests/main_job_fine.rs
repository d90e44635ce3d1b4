//! The main job at dx/2 (1/58 m, about 9300 fluid particles) to its end time, 6.2 s: no
//! fluid particle inside the box in any frame, and the memory flat from t = 1 s on. A few
//! minutes of two cores, so ignored by default:
//!
//! ```text
//! cargo test --release --test main_job_fine -- --ignored --nocapture
//! ```
//!
//! It runs the binary as a user would and checks what the run wrote: the box's pose from
//! `bodies.csv`, the fluid's positions from each frame's `.vtu`, the peak resident memory
//! (VmHWM) of the process from `/proc`.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Half of the case's 1/29 m.
const DX: &str = "0.017241379310344827";
/// The box's half extent (cases/dam_break_floating_box.toml).
const HALF: f64 = 0.2;
/// The time from which the memory must stay flat: the surge has hit the box and the run
/// holds every structure it uses (neighbour lists, contact pairs, the frame writer's buffer).
const T_FLAT: f64 = 1.0;
/// The growth of the peak memory allowed from `T_FLAT` to the end. A leak of a frame's or a
/// step's worth of data at a time (a 9300-particle frame is about 0.5 MB) would grow with
/// the 260 frames and some 60 000 steps past 1 s far beyond it; what may move the peak by
/// a little is the splash spreading the fluid over more cells of the neighbour grid.
const GROWTH: f64 = 0.05;

/// VmHWM of process `pid`, in kB (none once it has exited).
fn peak_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// The `timestep`s and files of a `.pvd` collection.
fn pvd(path: &Path) -> Vec<(f64, String)> {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let attr = |line: &str, name: &str| -> Option<String> {
        let at = line.find(&format!("{name}=\""))? + name.len() + 2;
        Some(line[at..at + line[at..].find('"')?].to_string())
    };
    text.lines()
        .filter_map(|l| Some((attr(l, "timestep")?.parse().ok()?, attr(l, "file")?)))
        .collect()
}

/// The point positions of a fluid frame (`src/output/vtu.rs`: appended raw data with UInt64
/// block headers, the points as three Float32 a point).
fn points(path: &Path) -> Vec<(f64, f64)> {
    let bytes = std::fs::read(path).unwrap();
    let start = bytes.windows(2).position(|w| w == b"\n_").unwrap() + 2;
    let xml = String::from_utf8_lossy(&bytes[..start]);
    assert!(xml.contains("header_type=\"UInt64\"") && xml.contains("encoding=\"raw\""));
    let decl = &xml[xml.find("<Points>").unwrap()..];
    assert!(decl.contains("type=\"Float32\" NumberOfComponents=\"3\""));
    let o = decl.find("offset=\"").unwrap() + 8;
    let offset: usize = decl[o..o + decl[o..].find('"').unwrap()].parse().unwrap();
    let at = start + offset;
    let len = u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap()) as usize;
    bytes[at + 8..at + 8 + len]
        .chunks_exact(12)
        .map(|c| {
            let f = |k: usize| f32::from_le_bytes(c[k..k + 4].try_into().unwrap()) as f64;
            (f(0), f(4))
        })
        .collect()
}

/// The box's pose (x, y, angle) at each time of `bodies.csv`.
fn poses(path: &Path) -> Vec<(f64, [f64; 3])> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, x, y, a) = (col("time"), col("x"), col("y"), col("angle"));
    lines
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|s| s.parse().unwrap_or(f64::NAN))
                .collect();
            (v[t], [v[x], v[y], v[a]])
        })
        .collect()
}

/// Fluid points whose centre lies inside the box at `pose`: their count and the deepest
/// penetration (distance to the nearest face; negative, the distance of the nearest point
/// outside a face, when none is inside).
fn inside(pts: &[(f64, f64)], [x, y, angle]: [f64; 3]) -> (usize, f64) {
    let (s, c) = angle.sin_cos();
    let mut n = 0;
    let mut deepest = f64::NEG_INFINITY;
    for &(px, py) in pts {
        let (dx, dy) = (px - x, py - y);
        // In the box's frame.
        let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
        let depth = (HALF - u.abs()).min(HALF - v.abs());
        n += usize::from(depth > 0.0);
        deepest = deepest.max(depth);
    }
    (n, deepest)
}

#[test]
#[ignore = "a few minutes: cargo test --release --test main_job_fine -- --ignored --nocapture"]
fn main_job_at_half_dx_keeps_fluid_out_of_the_box_with_flat_memory() {
    let out: PathBuf =
        std::env::temp_dir().join(format!("sphfsi-main-fine-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let started = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .arg("run")
        .arg(common::crate_path("cases/dam_break_floating_box.toml"))
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--set", &format!("discretization.dx={DX}")])
        .args([
            "--set",
            "time.end=6.2",
            "--set",
            "time.output_interval=0.02",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id();
    let (mut at_flat, mut last) = (None, 0);
    let status = loop {
        if let Some(kb) = peak_kb(pid) {
            last = kb;
        }
        if at_flat.is_none()
            && pvd(&out.join("fluid.pvd"))
                .last()
                .is_some_and(|f| f.0 >= T_FLAT)
        {
            at_flat = Some(last);
        }
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let wall = started.elapsed().as_secs_f64();
    let mut err = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
    assert!(status.success(), "the run failed: {err}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    println!(
        "dx = {DX} m: {} fluid particles ({} lost from the domain), {} boundary, {} steps to t = {} s, {wall:.0} s wall ({} s in the run)",
        summary["fluid_particles"],
        summary["escaped_particles"],
        summary["boundary_particles"],
        summary["steps"],
        summary["end_time"],
        summary["wall_time_s"]
    );

    // Every frame against the box's pose at its time.
    let poses = poses(&out.join("bodies.csv"));
    let frames = pvd(&out.join("fluid.pvd"));
    let (mut bad, mut total, mut deepest): (Vec<String>, usize, f64) = (Vec::new(), 0, 0.0);
    // The largest depth of any fluid centre, inside or (negative) outside the box.
    let mut nearest = f64::NEG_INFINITY;
    for (k, (t, file)) in frames.iter().enumerate() {
        let pose = poses
            .iter()
            .find(|p| p.0 == *t)
            .unwrap_or_else(|| panic!("no row of bodies.csv at t = {t}"))
            .1;
        let pts = points(&out.join(file));
        let (n, depth) = inside(&pts, pose);
        nearest = nearest.max(depth);
        if k == 0 {
            // The check sees the fluid where it is: at t = 0 the box floats on the bed, whose
            // start lattice reaches within one spacing of its bottom face, and the frame
            // holds every particle.
            let dx: f64 = DX.parse().unwrap();
            let start = summary["fluid_particles"].as_u64().unwrap()
                + summary["escaped_particles"].as_u64().unwrap();
            assert_eq!(pts.len() as u64, start, "particles in the first frame");
            assert!(
                (-dx..=0.0).contains(&depth),
                "the fluid nearest the box at t = 0 is {:.3} dx outside it",
                -depth / dx
            );
        }
        if n > 0 {
            bad.push(format!("t = {t:.2} s: {n} (deepest {depth:.2e} m)"));
            total += n;
            deepest = deepest.max(depth);
        }
    }
    println!(
        "{} frames checked; fluid particles inside the box: {total} in {} frames, deepest {deepest:.2e} m; the closest centre {:.3} dx {} a face",
        frames.len(),
        bad.len(),
        nearest.abs() / DX.parse::<f64>().unwrap(),
        if nearest > 0.0 { "inside" } else { "outside" }
    );

    let at_flat = at_flat.expect("the run passed t = 1 s");
    let ratio = last as f64 / at_flat as f64;
    println!(
        "peak resident memory (VmHWM): {at_flat} kB at t = {T_FLAT} s, {last} kB at the end ({ratio:.3})"
    );
    assert_eq!(summary["status"], "completed");
    assert!(frames.len() >= 311, "{} frames", frames.len());
    assert!(bad.is_empty(), "fluid inside the box at {bad:?}");
    assert!(
        ratio <= 1.0 + GROWTH,
        "the peak memory grew by {:.1} % from t = {T_FLAT} s to the end",
        100.0 * (ratio - 1.0)
    );
    std::fs::remove_dir_all(&out).unwrap();
}
