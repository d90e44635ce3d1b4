//! Runs a sweep: every run loads before any starts, the output folder is claimed with a
//! `sweep.toml`, and the runs go N at a time as child processes of this same binary
//! (`sphfsi run BASE --out DIR --set ...`), so a crash or an abort in one run is that run's
//! status, not the sweep's end. A run whose folder already holds a completed `summary.json`
//! and the same `case.toml` is not run again.

use super::SweepError;
use super::expand::{RunPlan, expand};
use super::spec::Sweep;
use super::summary::{self, Row, Status};
use crate::case::{Case, LoadedCase};
use std::collections::{BTreeMap, VecDeque};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, mpsc};

/// A sweep whose every run has loaded.
#[derive(Debug)]
pub struct Prepared {
    /// The sweep.
    pub sweep: Sweep,
    /// All its runs, in index order.
    pub runs: Vec<RunPlan>,
    /// Each run's loaded case (its `text` is what the run's `case.toml` will hold).
    pub cases: Vec<LoadedCase>,
}

/// Expands the sweep and loads the base case with every run's overrides; every failing
/// run is reported, grouped by the error, before anything runs.
pub fn prepare(sweep: Sweep) -> Result<Prepared, SweepError> {
    let runs = expand(&sweep);
    let mut cases = Vec::with_capacity(runs.len());
    // One error per distinct message, with the runs it hits: an unknown key fails them all.
    let mut failures: BTreeMap<String, Vec<&str>> = BTreeMap::new();
    for run in &runs {
        match Case::load(&sweep.base, &run.overrides) {
            Ok(c) => cases.push(c),
            Err(e) => failures.entry(e.to_string()).or_default().push(&run.folder),
        }
    }
    if !failures.is_empty() {
        let total = runs.len();
        return Err(SweepError::Runs {
            failures: failures
                .into_iter()
                .map(|(msg, folders)| {
                    let which = if folders.len() == total {
                        format!("all {total} runs")
                    } else {
                        folders.join(", ")
                    };
                    format!("  {which}:\n    {}", msg.replace('\n', "\n    "))
                })
                .collect(),
        });
    }
    for m in &sweep.metrics {
        m.check_case(&cases[0].case)
            .map_err(|message| SweepError::Invalid {
                origin: sweep.origin.clone(),
                key: format!("metric.{}", m.name),
                message,
            })?;
    }
    Ok(Prepared { sweep, runs, cases })
}

/// Creates the output folder and records the sweep in it as `sweep.toml`; refuses a
/// folder that holds a different sweep.
pub fn claim_folder(p: &Prepared, out: &Path) -> Result<(), SweepError> {
    let err = |path: &Path, message: String| SweepError::Output {
        path: path.to_path_buf(),
        message,
    };
    std::fs::create_dir_all(out).map_err(|e| err(out, format!("cannot create the folder: {e}")))?;
    let file = out.join("sweep.toml");
    if let Ok(old) = std::fs::read_to_string(&file)
        && !p.sweep.same_runs_as(&old)
    {
        return Err(err(
            &file,
            "the folder holds another sweep (a different base, mode, [set] or [vary]); \
             choose another --out or remove the folder"
                .into(),
        ));
    }
    crate::output::write_atomic(&file, p.sweep.resolved_toml().as_bytes())
        .map_err(|e| err(out, format!("cannot write into the folder: {e}")))
}

fn summary_json(dir: &Path) -> Option<serde_json::Value> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).ok()?).ok()
}

/// Whether the run in `dir` completed with exactly this case text.
pub fn is_done(dir: &Path, text: &str) -> bool {
    summary_json(dir).is_some_and(|s| s["status"] == "completed")
        && std::fs::read_to_string(dir.join("case.toml")).is_ok_and(|t| t == text)
}

/// The row of run `i` from what its folder holds: pending unless it has a `summary.json`
/// and the run's own `case.toml`; the metrics for a completed run.
pub fn folder_row(p: &Prepared, i: usize, out: &Path) -> Row {
    let dir = out.join(&p.runs[i].folder);
    let mut row = Row::pending(p.sweep.metrics.len());
    let same_case =
        std::fs::read_to_string(dir.join("case.toml")).is_ok_and(|t| t == p.cases[i].text);
    let Some(s) = summary_json(&dir).filter(|_| same_case) else {
        return row;
    };
    let message = s["message"].as_str().unwrap_or_default().to_string();
    row.status = match s["status"].as_str() {
        Some("completed") => Status::Done,
        Some("diverged") => Status::Diverged(message),
        Some("unhealthy") => Status::Unhealthy(message),
        Some("interrupted") => Status::Interrupted(message),
        _ => Status::Failed(message),
    };
    row.end_time = s["end_time"].as_f64();
    row.wall_time_s = s["wall_time_s"].as_f64();
    row.steps = s["steps"].as_u64();
    row.particles = s["fluid_particles"].as_u64();
    row.max_wall_penetration = s["max_wall_penetration"].as_f64();
    row.escaped_particles = s["escaped_particles"].as_u64();
    row.warnings = s["warnings"].as_array().map(|w| warning_cell(w));
    if row.status == Status::Done {
        row.metrics = p
            .sweep
            .metrics
            .iter()
            .map(|m| match m.evaluate(&dir) {
                Ok(v) => Some(v),
                Err(e) => {
                    eprintln!("warning: {}: metric `{}`: {e}", p.runs[i].folder, m.name);
                    None
                }
            })
            .collect();
    }
    row
}

/// The `warnings` cell: none is empty, else the count and the quantities.
fn warning_cell(warnings: &[serde_json::Value]) -> String {
    if warnings.is_empty() {
        return String::new();
    }
    let names: Vec<&str> = warnings
        .iter()
        .filter_map(|w| w["quantity"].as_str())
        .collect();
    format!("{}: {}", warnings.len(), names.join(" "))
}

/// How to run the sweep.
#[derive(Debug, Clone)]
pub struct Options {
    /// The sweep's output folder.
    pub out: PathBuf,
    /// Runs at a time.
    pub jobs: usize,
    /// Threads of each run.
    pub threads: usize,
    /// No line per finished run.
    pub quiet: bool,
    /// Only the runs with index % N == K.
    pub shard: Option<(usize, usize)>,
    /// The program (and its first arguments) that runs one run, given `run ...` or
    /// `resume ...` after them: empty for this same binary; the Python package gives its
    /// interpreter and `-m sphfsi`.
    pub launcher: Vec<std::ffi::OsString>,
}

/// `(jobs, threads)`: by default runs × threads ≤ cores, one thread a run.
pub fn parallelism(jobs: Option<usize>, threads: Option<usize>) -> (usize, usize) {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match (jobs, threads) {
        (Some(j), Some(t)) => (j, t),
        (Some(j), None) => (j, (cores / j.max(1)).max(1)),
        (None, Some(t)) => ((cores / t.max(1)).max(1), t),
        (None, None) => (cores, 1),
    }
}

/// The runs of the shard (all of them without one).
pub fn selected(p: &Prepared, shard: Option<(usize, usize)>) -> Vec<usize> {
    (0..p.runs.len())
        .filter(|i| shard.is_none_or(|(k, n)| i % n == k))
        .collect()
}

/// The table's file: `summary.csv`, or `summary_shard_K_of_N.csv` for a shard (shards
/// run at once on a cluster; `--collect` writes `summary.csv` after).
pub fn summary_path(out: &Path, shard: Option<(usize, usize)>) -> PathBuf {
    match shard {
        Some((k, n)) => out.join(format!("summary_shard_{k}_of_{n}.csv")),
        None => out.join("summary.csv"),
    }
}

/// Builds the table from the run folders without running anything.
pub fn collect(p: &Prepared, out: &Path) -> Result<Vec<Row>, SweepError> {
    let rows: Vec<Row> = (0..p.runs.len()).map(|i| folder_row(p, i, out)).collect();
    write_table(p, out, None, &(0..p.runs.len()).collect::<Vec<_>>(), &rows)?;
    Ok(rows)
}

fn write_table(
    p: &Prepared,
    out: &Path,
    shard: Option<(usize, usize)>,
    sel: &[usize],
    rows: &[Row],
) -> Result<(), SweepError> {
    let runs: Vec<RunPlan> = sel.iter().map(|&i| p.runs[i].clone()).collect();
    let path = summary_path(out, shard);
    summary::write(&path, &p.sweep, &runs, rows)
        .map_err(|message| SweepError::Output { path, message })
}

/// Runs the selected runs that are not done yet, `opts.jobs` at a time, and rewrites the
/// table after each; returns the rows of the selected runs. `interrupt`, once it holds a
/// signal's number, stops launching and is passed on to the runs going.
pub fn run_sweep(
    p: &Prepared,
    opts: &Options,
    interrupt: &Arc<AtomicUsize>,
) -> Result<Vec<Row>, SweepError> {
    let sel = selected(p, opts.shard);
    let mut rows: Vec<Row> = sel.iter().map(|&i| folder_row(p, i, &opts.out)).collect();
    let todo: VecDeque<usize> = (0..sel.len())
        .filter(|&j| rows[j].status != Status::Done)
        .collect();
    if !opts.quiet {
        println!(
            "{}: {} runs, {} already done, {} to run ({} at a time, {} threads each) into {}",
            p.sweep.name,
            sel.len(),
            sel.len() - todo.len(),
            todo.len(),
            opts.jobs,
            opts.threads,
            opts.out.display()
        );
    }
    write_table(p, &opts.out, opts.shard, &sel, &rows)?;
    let exe: Vec<std::ffi::OsString> = if opts.launcher.is_empty() {
        let me = std::env::current_exe().map_err(|e| SweepError::Output {
            path: "sphfsi".into(),
            message: format!("cannot find this program to start the runs: {e}"),
        })?;
        vec![me.into_os_string()]
    } else {
        opts.launcher.clone()
    };
    let total = todo.len();
    let queue = Mutex::new(todo);
    let (tx, rx) = mpsc::channel::<(usize, Status)>();
    let mut result = Ok(());
    std::thread::scope(|s| {
        for _ in 0..opts.jobs.max(1).min(total) {
            let tx = tx.clone();
            let (queue, exe, sel) = (&queue, &exe, &sel);
            s.spawn(move || {
                while interrupt.load(Ordering::Relaxed) == 0 {
                    let Some(j) = queue.lock().ok().and_then(|mut q| q.pop_front()) else {
                        break;
                    };
                    let status = run_child(exe, p, sel[j], opts, interrupt);
                    if tx.send((j, status)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        for (finished, (j, status)) in rx.into_iter().enumerate() {
            let mut row = folder_row(p, sel[j], &opts.out);
            if status != Status::Done {
                // A run stopped on a health warning exits 3, as a divergence does: its
                // summary says which.
                let unhealthy = matches!(row.status, Status::Unhealthy(_));
                if !(unhealthy && matches!(status, Status::Diverged(_))) {
                    row.status = status;
                }
                row.metrics = vec![None; p.sweep.metrics.len()];
            }
            if !opts.quiet {
                println!(
                    "[{}/{total}] {} {}{}",
                    finished + 1,
                    p.runs[sel[j]].folder,
                    row.status.word(),
                    row.wall_time_s
                        .map_or(String::new(), |w| format!(" ({w:.1} s)"))
                );
            }
            rows[j] = row;
            if result.is_ok() {
                result = write_table(p, &opts.out, opts.shard, &sel, &rows);
            }
        }
    });
    result.map(|_| rows)
}

/// A command of the launcher `exe` (its program, then its first arguments).
fn command(exe: &[std::ffi::OsString]) -> Command {
    let mut cmd = Command::new(&exe[0]);
    cmd.args(&exe[1..]);
    cmd
}

fn run_child(
    exe: &[std::ffi::OsString],
    p: &Prepared,
    i: usize,
    opts: &Options,
    interrupt: &AtomicUsize,
) -> Status {
    let dir = opts.out.join(&p.runs[i].folder);
    // A run a signal stopped (a cluster's time limit) goes on from its checkpoint; if that
    // cannot be resumed, it starts over.
    if resumable(p, i, &dir) {
        let mut cmd = command(exe);
        cmd.arg("resume")
            .arg(&dir)
            .arg("--threads")
            .arg(opts.threads.to_string())
            .arg("--quiet");
        let (status, code) = child_status(cmd, exe, interrupt);
        if code != Some(2) {
            return status;
        }
    }
    // A summary.json left from another case text must not pass for this run's.
    let _ = std::fs::remove_file(dir.join("summary.json"));
    let mut cmd = command(exe);
    cmd.arg("run")
        .arg(&p.sweep.base)
        .arg("--out")
        .arg(&dir)
        .arg("--threads")
        .arg(opts.threads.to_string())
        .arg("--quiet");
    for o in &p.runs[i].overrides {
        cmd.arg("--set").arg(o);
    }
    child_status(cmd, exe, interrupt).0
}

/// Whether run `i`'s folder holds this run's case, stopped by a signal, with a checkpoint.
fn resumable(p: &Prepared, i: usize, dir: &Path) -> bool {
    let same_case =
        std::fs::read_to_string(dir.join("case.toml")).is_ok_and(|t| t == p.cases[i].text);
    same_case
        && summary_json(dir).is_some_and(|s| s["status"].as_str() == Some("interrupted"))
        && crate::checkpoint::store::list(dir).is_ok_and(|l| !l.is_empty())
}

/// Runs `cmd` (a run of this program) and says how it ended, with its exit code. A signal
/// the sweep gets is passed on to the run (which, given it twice within a second, as from
/// a terminal's Ctrl-C to the whole group, takes it once).
fn child_status(
    mut cmd: Command,
    exe: &[std::ffi::OsString],
    interrupt: &AtomicUsize,
) -> (Status, Option<i32>) {
    let started = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn();
    let mut child = match started {
        Ok(c) => c,
        Err(e) => {
            let why = format!("cannot start {}: {e}", Path::new(&exe[0]).display());
            return (Status::Failed(why), None);
        }
    };
    // A run writes a line or two to stderr, far below a pipe's buffer: read it at the end.
    let mut passed_on = false;
    let exit = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Ok(s),
            Ok(None) => {}
            Err(e) => break Err(e),
        }
        let sig = interrupt.load(Ordering::Relaxed);
        if sig != 0 && !passed_on {
            passed_on = true;
            let _ = Command::new("kill")
                .arg(format!("-{sig}"))
                .arg(child.id().to_string())
                .status();
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let mut err = Vec::new();
    if let Some(mut pipe) = child.stderr.take() {
        use std::io::Read;
        let _ = pipe.read_to_end(&mut err);
    }
    let output = match exit {
        Ok(status) => std::process::Output {
            status,
            stdout: Vec::new(),
            stderr: err,
        },
        Err(e) => return (Status::Failed(format!("lost the run: {e}")), None),
    };
    let stderr = String::from_utf8_lossy(&output.stderr);
    let message = stderr
        .lines()
        .filter_map(|l| l.strip_prefix("error: "))
        .collect::<Vec<_>>()
        .join("; ");
    use std::os::unix::process::ExitStatusExt;
    let code = output.status.code();
    let status = match (code, output.status.signal()) {
        (Some(0), _) => Status::Done,
        (Some(3), _) => Status::Diverged(message),
        (Some(130 | 143), _) | (None, Some(2 | 15)) => Status::Interrupted(message),
        (None, Some(sig)) => Status::Failed(format!("killed by signal {sig}")),
        (Some(code), _) if message.is_empty() => {
            let last = stderr.lines().last().unwrap_or_default();
            Status::Failed(format!("exit code {code}: {last}"))
        }
        (Some(_), _) => Status::Failed(message),
        (None, None) => Status::Failed("ended without an exit code".into()),
    };
    (status, code)
}
