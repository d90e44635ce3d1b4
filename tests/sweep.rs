//! `sphfsi sweep`: a small sweep checked row by row against its runs' own files; a sweep
//! killed and resumed gives the uninterrupted table without rerunning finished runs;
//! shards partition the runs and `--collect` joins them; bad sweeps exit 2 before any run;
//! the example sweeps expand.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use common::cli::sphfsi;

fn tmp(name: &str) -> PathBuf {
    let d = common::cli::tmp(&format!("sweep-{name}"));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A sweep file of the hydrostatic tank, short and coarse: `vary` is the `[vary]` body.
fn sweep_file(dir: &Path, end: f64, vary: &str) -> PathBuf {
    let base = common::crate_path("cases/hydrostatic.toml");
    let text = format!(
        r#"base = "{}"
[set]
"time.end" = {end}
"time.output_interval" = 0.01
"settling.duration" = 0.01
"output.vtk" = false

[vary]
{vary}

[[metric]]
name = "ke_final"
file = "timeseries"
column = "kinetic_energy"
reduce = "final"

[[metric]]
name = "p_peak"
file = "timeseries"
column = "p_max"
reduce = "max"

[[metric]]
name = "mass_at"
file = "timeseries"
column = "fluid_mass"
reduce = "at"
at = 0.015
"#,
        base.display()
    );
    let path = dir.join("sweep.toml.in");
    std::fs::write(&path, text).unwrap();
    path
}

const FOUR_RUNS: &str = r#""discretization.dx" = [0.1, 0.05]
"fluid.viscosity" = { from = 1e-3, to = 1e-1, count = 2, scale = "log" }"#;

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "exit {:?}\n{}\n{}",
        o.status.code(),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// summary.csv as header name → cell, one map per row.
fn table(out: &Path) -> Vec<BTreeMap<String, String>> {
    let text = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            head.iter()
                .cloned()
                .zip(l.split(',').map(String::from))
                .collect()
        })
        .collect()
}

fn without_wall_time(out: &Path) -> Vec<BTreeMap<String, String>> {
    let mut t = table(out);
    for row in &mut t {
        row.remove("wall_time_s");
    }
    t
}

fn column(csv: &str, name: &str) -> Vec<(f64, f64)> {
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let c = head.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| {
            let cells: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (cells[0], cells[c])
        })
        .collect()
}

#[test]
fn a_small_sweep_matches_its_runs_row_by_row() {
    let dir = tmp("small");
    let file = sweep_file(&dir, 0.03, FOUR_RUNS);
    let out = dir.join("out");
    let o = sphfsi(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
        "--threads",
        "1",
        "--quiet",
    ]);
    ok(&o);
    let rows = table(&out);
    assert_eq!(rows.len(), 4);
    let dxs: Vec<&str> = rows
        .iter()
        .map(|r| r["discretization.dx"].as_str())
        .collect();
    assert_eq!(
        dxs,
        ["0.1", "0.1", "0.05", "0.05"],
        "the last axis varies fastest"
    );
    for row in &rows {
        let run = out.join(&row["folder"]);
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(row["status"], "done");
        assert_eq!(summary["status"], "completed");
        assert_eq!(row["steps"], summary["steps"].to_string());
        assert_eq!(row["particles"], summary["fluid_particles"].to_string());
        let wall: f64 = row["wall_time_s"].parse().unwrap();
        assert_eq!(wall, summary["wall_time_s"].as_f64().unwrap());
        let depth: f64 = row["max_wall_penetration"].parse().unwrap();
        assert_eq!(depth, summary["max_wall_penetration"].as_f64().unwrap());
        // The count and the quantities of the run's warnings, empty for none.
        let warned = summary["warnings"].as_array().unwrap();
        let cell = &row["warnings"];
        assert_eq!(cell.is_empty(), warned.is_empty(), "{cell:?}");
        for w in warned {
            assert!(cell.contains(w["quantity"].as_str().unwrap()), "{cell:?}");
        }
        if !warned.is_empty() {
            assert!(cell.starts_with(&format!("{}: ", warned.len())), "{cell:?}");
        }
        let case = std::fs::read_to_string(run.join("case.toml")).unwrap();
        assert!(
            case.contains(&format!("dx = {}", row["discretization.dx"])),
            "{case}"
        );
        let ts = std::fs::read_to_string(run.join("timeseries.csv")).unwrap();
        let ke = column(&ts, "kinetic_energy");
        let p = column(&ts, "p_max");
        let m = column(&ts, "fluid_mass");
        let f = |k: &str| row[k].parse::<f64>().unwrap();
        assert_eq!(f("ke_final"), ke.last().unwrap().1);
        assert_eq!(f("p_peak"), p.iter().map(|r| r.1).fold(f64::MIN, f64::max));
        let (a, b) = (m[1], m[2]);
        let expect = a.1 + (b.1 - a.1) * (0.015 - a.0) / (b.0 - a.0);
        assert!(
            (f("mass_at") - expect).abs() <= 1e-12 * expect.abs(),
            "{row:?}"
        );
    }
    assert!(out.join("sweep.toml").exists());
    for m in ["ke_final", "p_peak", "mass_at"] {
        for key in ["dx", "viscosity"] {
            let png = out.join(format!("{m}_vs_{key}.png"));
            assert!(std::fs::metadata(&png).unwrap().len() > 1000, "{png:?}");
        }
    }
}

fn mtime(p: &Path) -> std::time::SystemTime {
    std::fs::metadata(p).unwrap().modified().unwrap()
}

#[test]
fn a_killed_sweep_resumes_to_the_uninterrupted_table() {
    use std::os::unix::process::CommandExt;
    let dir = tmp("kill");
    // Runs of 0.1 to 0.5 s, one at a time, so the kill lands between the first and the last.
    let file = sweep_file(
        &dir,
        0.3,
        r#""discretization.dx" = [0.04, 0.035, 0.03, 0.025]"#,
    );
    let args = |out: &Path| {
        vec![
            "sweep".to_string(),
            file.display().to_string(),
            "--out".into(),
            out.display().to_string(),
            "--jobs".into(),
            "1".into(),
            "--threads".into(),
            "1".into(),
            "--quiet".into(),
        ]
    };
    let whole = dir.join("whole");
    let o = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args(&whole))
        .output()
        .unwrap();
    ok(&o);

    let out = dir.join("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args(&out))
        .process_group(0)
        .spawn()
        .unwrap();
    let done_runs = || -> Vec<PathBuf> {
        let Ok(entries) = std::fs::read_dir(&out) else {
            return vec![];
        };
        entries
            .filter_map(|e| e.ok().map(|e| e.path().join("summary.json")))
            .filter(|p| std::fs::read_to_string(p).is_ok_and(|t| t.contains("\"completed\"")))
            .collect()
    };
    let started = Instant::now();
    while done_runs().is_empty() {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "no run finished"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended too soon"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    // Still running (not reaped), so its group id cannot have been reused.
    assert!(
        child.try_wait().unwrap().is_none(),
        "the sweep ended too soon"
    );
    let pgid = child.id();
    assert!(pgid > 1);
    // `-s KILL -- -PGID`: procps's kill reads `kill -9 -PGID` as a signal option and kills
    // every process (pid -1); after `--` the negative number is the group.
    let k = Command::new("kill")
        .args(["-s", "KILL", "--", &format!("-{pgid}")])
        .status()
        .unwrap();
    assert!(k.success());
    let _ = child.wait();
    let finished = done_runs();
    assert!(!finished.is_empty() && finished.len() < 4, "{finished:?}");
    let before: Vec<_> = finished.iter().map(|p| mtime(p)).collect();

    let o = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args(&out))
        .output()
        .unwrap();
    ok(&o);
    let after: Vec<_> = finished.iter().map(|p| mtime(p)).collect();
    assert_eq!(before, after, "finished runs are not run again");
    assert_eq!(without_wall_time(&out), without_wall_time(&whole));
    // Four resolutions: two triples of neighbours for each of the three metrics.
    let conv = std::fs::read_to_string(whole.join("convergence.csv")).unwrap();
    assert_eq!(conv.lines().count(), 1 + 3 * 2, "{conv}");
    assert!(
        conv.starts_with("metric,group,dx1,dx2,dx3,f1,f2,f3,observed_order,f3_minus_f2\nke_final,")
    );
}

fn plan_folders(file: &Path, shard: Option<&str>) -> Vec<String> {
    let mut args = vec!["sweep", file.to_str().unwrap(), "--plan"];
    if let Some(s) = shard {
        args.extend(["--shard", s]);
    }
    let o = sphfsi(&args);
    ok(&o);
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            let index = w.next()?;
            index.parse::<usize>().ok()?;
            w.next().map(String::from)
        })
        .collect()
}

#[test]
fn shards_partition_the_runs_and_collect_joins_them() {
    let dir = tmp("shards");
    let file = sweep_file(&dir, 0.03, FOUR_RUNS);
    let all = plan_folders(&file, None);
    assert_eq!(all.len(), 4);
    for n in 1..=5 {
        let mut union: Vec<String> = (0..n)
            .flat_map(|k| plan_folders(&file, Some(&format!("{k}/{n}"))))
            .collect();
        union.sort();
        let mut expect = all.clone();
        expect.sort();
        assert_eq!(union, expect, "{n} shards");
    }
    let whole = dir.join("whole");
    let sharded = dir.join("sharded");
    let run = |out: &Path, extra: &[&str]| {
        let mut args = vec![
            "sweep",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--threads",
            "1",
            "--quiet",
        ];
        args.extend(extra);
        sphfsi(&args)
    };
    ok(&run(&whole, &[]));
    ok(&run(&sharded, &["--shard", "0/2"]));
    // One shard alone leaves the others pending: --collect says so with exit 1.
    assert_eq!(run(&sharded, &["--collect"]).status.code(), Some(1));
    ok(&run(&sharded, &["--shard", "1/2"]));
    assert!(sharded.join("summary_shard_1_of_2.csv").exists());
    ok(&run(&sharded, &["--collect"]));
    assert_eq!(without_wall_time(&sharded), without_wall_time(&whole));
}

fn refused(args: &[&str], expect: &[&str]) {
    let o = sphfsi(args);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    for e in expect {
        assert!(stderr.contains(e), "{args:?}: expected `{e}` in: {stderr}");
    }
}

#[test]
fn bad_sweeps_exit_2_before_any_run() {
    let dir = tmp("bad");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    let case = "cases/hydrostatic.toml";
    let sweep = |name: &str, vary: &str| {
        let d = dir.join(name);
        std::fs::create_dir_all(&d).unwrap();
        sweep_file(&d, 0.03, vary).display().to_string()
    };
    refused(
        &[
            "sweep",
            case,
            "--out",
            o,
            "--vary",
            "fluid.viscosty=1e-3,1e-2",
        ],
        &["viscosty"],
    );
    refused(
        &[
            "sweep",
            case,
            "--out",
            o,
            "--vary",
            "discretization.dx=abc,0.1",
        ],
        &["dx", "abc"],
    );
    refused(
        &[
            "sweep",
            case,
            "--out",
            o,
            "--vary",
            "discretization.dx=0.1,-0.05,-1",
        ],
        &["2 of", "001_dx=-0.05", "002_dx=-1", "discretization.dx"],
    );
    refused(
        &["sweep", case, "--out", o, "--vary", "discretization.dx="],
        &["dx", "empty"],
    );
    refused(
        &[
            "sweep",
            &sweep("empty", r#""fluid.viscosity" = []"#),
            "--out",
            o,
        ],
        &["vary.fluid.viscosity", "empty"],
    );
    refused(
        &[
            "sweep",
            &sweep(
                "count",
                r#""fluid.viscosity" = { from = 1e-3, to = 1e-1, count = 0 }"#,
            ),
            "--out",
            o,
        ],
        &["vary.fluid.viscosity", "count"],
    );
    refused(
        &[
            "sweep",
            &sweep(
                "log",
                r#""fluid.viscosity" = { from = 0.0, to = 1e-1, count = 3, scale = "log" }"#,
            ),
            "--out",
            o,
        ],
        &["vary.fluid.viscosity", "zero"],
    );
    for s in ["2/2", "0/0", "x/2", "1"] {
        refused(
            &[
                "sweep",
                case,
                "--out",
                o,
                "--vary",
                "discretization.dx=0.1",
                "--shard",
                s,
            ],
            &["--shard", s],
        );
    }
    assert!(!out.exists(), "no run (nor the folder) was started");

    let file = dir.join("a_file");
    std::fs::write(&file, "").unwrap();
    let under_file = file.join("out");
    refused(
        &[
            "sweep",
            case,
            "--vary",
            "discretization.dx=0.1",
            "--out",
            under_file.to_str().unwrap(),
        ],
        &[under_file.to_str().unwrap()],
    );

    let shared = dir.join("shared");
    let s = shared.to_str().unwrap();
    let o1 = sphfsi(&[
        "sweep",
        case,
        "--vary",
        "discretization.dx=0.1",
        "--out",
        s,
        "--collect",
    ]);
    assert_eq!(o1.status.code(), Some(1), "the run is pending");
    refused(
        &[
            "sweep",
            case,
            "--vary",
            "discretization.dx=0.05",
            "--out",
            s,
            "--collect",
        ],
        &["sweep.toml", "another sweep"],
    );
    refused(
        &["sweep", case, "--out", s],
        &["not a sweep file", "--vary"],
    );
}

#[test]
fn every_example_sweep_expands() {
    let dir = common::crate_path("cases/sweeps");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{files:?}");
    for f in files {
        let o = sphfsi(&["sweep", f.to_str().unwrap(), "--plan"]);
        ok(&o);
        assert!(String::from_utf8_lossy(&o.stdout).contains("total"));
    }
}

/// SIGTERM to the sweep alone (as `scancel` or a time limit may deliver it): the sweep
/// passes it on to the run going, which stops with a checkpoint; the sweep exits 143, and
/// the next sweep resumes that run and ends with the uninterrupted table.
#[test]
fn a_sweep_stopped_by_sigterm_resumes_its_runs_to_the_uninterrupted_table() {
    let dir = tmp("term");
    let file = sweep_file(&dir, 0.3, r#""discretization.dx" = [0.04, 0.03]"#);
    let text = std::fs::read_to_string(&file).unwrap().replace(
        "\"output.vtk\" = false",
        "\"output.vtk\" = false\n\"time.checkpoint_interval\" = 0.02",
    );
    std::fs::write(&file, text).unwrap();
    let args = |out: &Path| {
        let mut a: Vec<String> = vec!["sweep".into(), file.display().to_string(), "--out".into()];
        a.push(out.display().to_string());
        a.extend(["--jobs", "1", "--threads", "1", "--quiet"].map(String::from));
        a
    };
    let whole = dir.join("whole");
    let o = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args(&whole))
        .output()
        .unwrap();
    ok(&o);

    let out = dir.join("stopped");
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args(&out))
        .spawn()
        .unwrap();
    let has_checkpoint = || {
        std::fs::read_dir(&out).is_ok_and(|runs| {
            runs.filter_map(|e| e.ok())
                .any(|r| r.path().join("checkpoints").is_dir())
        })
    };
    let started = Instant::now();
    while !has_checkpoint() {
        assert!(started.elapsed() < Duration::from_secs(60), "no checkpoint");
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended too soon"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    let k = Command::new("kill")
        .args(["-s", "TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(k.success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(143));
    let summaries: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| std::fs::read_to_string(e.ok()?.path().join("summary.json")).ok())
        .collect();
    assert!(
        summaries.iter().any(|s| s.contains("\"interrupted\"")),
        "{summaries:?}"
    );
    let o = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args(&out))
        .output()
        .unwrap();
    ok(&o);
    assert_eq!(without_wall_time(&out), without_wall_time(&whole));
}
