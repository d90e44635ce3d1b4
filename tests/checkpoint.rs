//! Checkpoints, `resume` and signals, tried as a user would, with the real binary: a run
//! stopped by SIGTERM, SIGINT or SIGKILL and resumed ends with the same bytes in every
//! file as a run never stopped (the main job with its rapier body; the shear cavity with
//! probes and energy); every frame a `.pvd` lists is whole after a kill; and a resume
//! that cannot be done says why, exits 2 and writes nothing.

mod common;

use common::outputs::files;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output};
use std::time::{Duration, Instant};

fn sphfsi() -> Command {
    Command::new(env!("CARGO_BIN_EXE_sphfsi"))
}

fn fresh_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphfsi-ckpt-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn case(name: &str) -> String {
    common::crate_path(&format!("cases/{name}.toml"))
        .display()
        .to_string()
}

fn run_args(case: &str, dir: &Path, sets: &[&str]) -> Vec<String> {
    let mut a = vec![
        "run".into(),
        case.to_string(),
        "--out".into(),
        dir.display().to_string(),
        "--quiet".into(),
    ];
    for s in sets {
        a.push("--set".into());
        a.push(s.to_string());
    }
    a
}

fn run(case: &str, dir: &Path, sets: &[&str]) -> Output {
    sphfsi().args(run_args(case, dir, sets)).output().unwrap()
}

fn spawn(case: &str, dir: &Path, sets: &[&str]) -> Child {
    sphfsi()
        .args(run_args(case, dir, sets))
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap()
}

fn resume(dir: &Path, sets: &[&str]) -> Output {
    let mut c = sphfsi();
    c.arg("resume").arg(dir).arg("--quiet");
    for s in sets {
        c.arg("--set").arg(s);
    }
    c.output().unwrap()
}

fn checkpoints(dir: &Path) -> Vec<PathBuf> {
    let Ok(e) = std::fs::read_dir(dir.join("checkpoints")) else {
        return Vec::new();
    };
    let mut v: Vec<PathBuf> = e
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "sphcp"))
        .collect();
    v.sort();
    v
}

/// Frames `fluid.pvd` lists.
fn listed(dir: &Path) -> Vec<String> {
    let Ok(pvd) = std::fs::read_to_string(dir.join("fluid.pvd")) else {
        return Vec::new();
    };
    pvd.lines()
        .filter_map(|l| l.split("file=\"").nth(1))
        .map(|f| f.trim_end_matches("\"/>").to_string())
        .collect()
}

/// Waits until `ready` holds of the run's folder (the run must still be going).
fn wait_until(child: &mut Child, what: &str, ready: impl Fn() -> bool) {
    let t = Instant::now();
    while !ready() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before {what}"
        );
        assert!(t.elapsed() < Duration::from_secs(300), "no {what} in 300 s");
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn signal(child: &Child, sig: &str) {
    let ok = Command::new("kill")
        .args([format!("-{sig}"), child.id().to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill -{sig}");
}

/// The two folders hold the same files with the same bytes, but for the checkpoints
/// (which carry wall-clock times), and the summaries agree but for the clock.
fn assert_same_results(a: &Path, b: &Path) {
    common::outputs::assert_same_outputs("resumed", a, b, |f| f.starts_with("checkpoints/"));
}

/// Every frame `fluid.pvd` lists reads back as a whole grid: its header, every array's
/// byte count and data within the file, and the closing tags after them.
fn assert_listed_frames_whole(dir: &Path) -> usize {
    let frames = listed(dir);
    for f in &frames {
        let path = dir.join(f);
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{f}: {e}"));
        common::vtu::check(&bytes).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
    frames.len()
}

fn code(o: &Output) -> Option<i32> {
    o.status.code()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A run interrupted by `sig` once it has written a checkpoint, then resumed, against the
/// same run never stopped (`reference`).
fn interrupted_and_resumed(name: &str, sets: &[&str], reference: &Path, sig: &str, code_: i32) {
    let dir = fresh_dir(&format!("{name}-{sig}"));
    let mut child = spawn(&case(name), &dir, sets);
    wait_until(&mut child, "a checkpoint", || !checkpoints(&dir).is_empty());
    signal(&child, sig);
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code_), "{err}");
    let s = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    assert!(s.contains("\"status\": \"interrupted\""), "{s}");
    assert!(err.contains("sphfsi resume"), "{err}");
    assert_listed_frames_whole(&dir);
    let r = resume(&dir, &[]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert_same_results(reference, &dir);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A run killed outright (no chance to write anything) after a checkpoint and a few frames
/// past it, then resumed from that checkpoint, against the run never stopped.
fn killed_and_resumed(name: &str, sets: &[&str], reference: &Path) {
    // Named after the reference, which is the test's own.
    let of = reference.file_name().unwrap().to_string_lossy();
    let dir = fresh_dir(&format!("{name}-kill-of-{of}"));
    let mut child = spawn(&case(name), &dir, sets);
    wait_until(&mut child, "a checkpoint", || !checkpoints(&dir).is_empty());
    let at = listed(&dir).len();
    wait_until(&mut child, "frames after the checkpoint", || {
        listed(&dir).len() >= at + 2
    });
    signal(&child, "KILL");
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), None, "killed");
    assert!(assert_listed_frames_whole(&dir) >= at + 2);
    let r = resume(&dir, &[]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert_same_results(reference, &dir);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_main_job_stopped_by_a_signal_or_killed_and_resumed_ends_with_the_same_bytes() {
    let sets = ["time.end=1.0", "time.checkpoint_interval=0.25"];
    let name = "dam_break_floating_box";
    let reference = fresh_dir("main-reference");
    let r = run(&case(name), &reference, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    // 0.25, 0.5, 0.75 and the end: the last two kept.
    assert_eq!(checkpoints(&reference).len(), 2);
    interrupted_and_resumed(name, &sets, &reference, "TERM", 143);
    killed_and_resumed(name, &sets, &reference);
    interrupted_and_resumed(name, &sets, &reference, "INT", 130);

    // A completed run with checkpoints goes on past its end.
    let r = resume(&reference, &["time.end=1.1"]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    let s = std::fs::read_to_string(reference.join("summary.json")).unwrap();
    assert!(s.contains("\"end_time\": 1.1"), "{s}");
    assert!(s.contains("\"frames\": 56"), "{s}");
    std::fs::remove_dir_all(&reference).unwrap();
}

#[test]
fn a_fixed_wall_case_with_probes_and_energy_resumes_to_the_same_bytes() {
    let sets = ["time.end=0.3", "time.checkpoint_interval=0.05"];
    let name = "shear_cavity";
    let reference = fresh_dir("cavity-reference");
    let r = run(&case(name), &reference, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert!(reference.join("probes/u_vertical_centreline.csv").exists());
    interrupted_and_resumed(name, &sets, &reference, "TERM", 143);
    killed_and_resumed(name, &sets, &reference);
    std::fs::remove_dir_all(&reference).unwrap();
}

/// The transport velocity's push is part of the state a checkpoint holds: without it the
/// first step after a resume would drift without it, and the bytes would differ.
#[test]
fn a_case_with_the_transport_velocity_resumes_to_the_same_bytes() {
    let sets = [
        "time.end=0.3",
        "time.checkpoint_interval=0.05",
        "scheme.transport_velocity.background_pressure=0.1",
    ];
    let name = "shear_cavity";
    let reference = fresh_dir("transport-reference");
    let r = run(&case(name), &reference, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    killed_and_resumed(name, &sets, &reference);
    std::fs::remove_dir_all(&reference).unwrap();
}

/// A wave flume resumes to the same bytes: its paddle moved by a measured signal (whose
/// file the run's `case.toml` names by its absolute path), its absorbing zone and its
/// gauges (`gauges.csv` cut to the checkpoint and continued).
#[test]
fn a_paddle_signal_a_damping_zone_and_gauges_resume_to_the_same_bytes() {
    let sets = [
        "time.end=2.0",
        "time.checkpoint_interval=0.5",
        "discretization.dx=0.04",
    ];
    let name = "wavemaker_file";
    let reference = fresh_dir("waves-reference");
    let r = run(&case(name), &reference, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    let gauges = std::fs::read_to_string(reference.join("gauges.csv")).unwrap();
    assert!(gauges.starts_with("time,WG1,WG2,WG3\n"), "{gauges}");
    assert!(gauges.lines().count() > 90, "a row every 0.02 s");
    interrupted_and_resumed(name, &sets, &reference, "TERM", 143);
    killed_and_resumed(name, &sets, &reference);
    std::fs::remove_dir_all(&reference).unwrap();
}

/// A moving tank resumes to the same bytes: its walls' frames at every output
/// (`boundary.pvd` listing one each, cut to the checkpoint), `walls.csv`, and its probe
/// and gauges in the tank's frame.
#[test]
fn a_moving_tank_with_probes_and_gauges_in_its_frame_resumes_to_the_same_bytes() {
    let sets = [
        "time.end=1.5",
        "time.checkpoint_interval=0.5",
        "discretization.dx=0.04",
    ];
    let name = "sloshing";
    let reference = fresh_dir("sloshing-reference");
    let r = run(&case(name), &reference, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    let walls = std::fs::read_to_string(reference.join("walls.csv")).unwrap();
    assert!(walls.starts_with("time,wall,x,y,angle,"), "{walls}");
    assert_eq!(walls.lines().count(), 1 + 31, "a row at every output");
    let pvd = std::fs::read_to_string(reference.join("boundary.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet").count(), 31, "{pvd}");
    interrupted_and_resumed(name, &sets, &reference, "TERM", 143);
    killed_and_resumed(name, &sets, &reference);
    std::fs::remove_dir_all(&reference).unwrap();
}

/// A copy of `from` (a finished run's folder) to `to`.
fn copy_dir(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    for (rel, bytes) in files(from) {
        let p = to.join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, bytes).unwrap();
    }
}

/// `resume` refuses with exit 2 and a message containing `expect`, and changes no file.
fn refused(dir: &Path, sets: &[&str], expect: &str) {
    let before = files(dir);
    let r = resume(dir, sets);
    let err = stderr(&r);
    assert_eq!(code(&r), Some(2), "{err}");
    assert!(err.contains(expect), "expected `{expect}` in: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        files(dir) == before,
        "{}: a refused resume wrote",
        dir.display()
    );
}

#[test]
fn a_resume_that_cannot_be_done_says_why_and_writes_nothing() {
    let name = "shear_cavity";
    let base = fresh_dir("bad-base");
    let sets = ["time.end=0.05", "time.checkpoint_interval=0.02"];
    let r = run(&case(name), &base, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    let cps = checkpoints(&base);
    assert_eq!(cps.len(), 2);

    refused(&fresh_dir("missing"), &[], "no such folder");
    let plain = fresh_dir("no-checkpoint");
    let r = run(&case(name), &plain, &["time.end=0.01"]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    refused(&plain, &[], "holds no checkpoint");
    refused(
        &base,
        &["discretization.dx=0.01"],
        "cannot change when a run is resumed",
    );
    refused(
        &base,
        &["fluid.blocks=[]"],
        "cannot change when a run is resumed",
    );

    // Another version's checkpoints: the version string in the header.
    let other = fresh_dir("other-version");
    copy_dir(&base, &other);
    for cp in checkpoints(&other) {
        let mut b = std::fs::read(&cp).unwrap();
        let at = 12 + 4 + 2;
        let v = env!("CARGO_PKG_VERSION").len();
        b.splice(at..at + v, "0.0.0-other".bytes().take(v));
        std::fs::write(&cp, b).unwrap();
    }
    refused(&other, &[], "was written by sphfsi 0.0.0;");

    // Every checkpoint damaged: one truncated, one with a byte changed.
    let damaged = fresh_dir("damaged");
    copy_dir(&base, &damaged);
    let cps = checkpoints(&damaged);
    let b = std::fs::read(&cps[0]).unwrap();
    std::fs::write(&cps[0], &b[..b.len() / 2]).unwrap();
    let mut b = std::fs::read(&cps[1]).unwrap();
    let k = b.len() - 100;
    b[k] ^= 0x55;
    std::fs::write(&cps[1], b).unwrap();
    refused(&damaged, &[], "is damaged");
    let garbage = fresh_dir("not-a-checkpoint");
    copy_dir(&base, &garbage);
    for cp in checkpoints(&garbage) {
        std::fs::write(cp, b"time,x\n0,1\n").unwrap();
    }
    refused(&garbage, &[], "is not an sphfsi checkpoint");

    // Only the newest damaged: resumed from the one before it, with a warning.
    let newest = fresh_dir("newest-damaged");
    copy_dir(&base, &newest);
    let cps = checkpoints(&newest);
    let b = std::fs::read(&cps[1]).unwrap();
    std::fs::write(&cps[1], &b[..b.len() - 1]).unwrap();
    let r = resume(&newest, &["time.end=0.06"]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert!(stderr(&r).contains("warning"), "{}", stderr(&r));
    for d in [base, plain, other, damaged, garbage, newest] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn an_output_folder_holding_something_else_needs_force_and_keeps_the_users_files() {
    let tiny = ["time.end=0.002", "time.output_interval=0.001"];
    let dir = fresh_dir("folder");
    let r = run(&case("shear_cavity"), &dir, &tiny);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    // The same case again: replaced.
    let r = run(&case("shear_cavity"), &dir, &tiny);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    // Another case: refused, nothing changed.
    let before = files(&dir);
    let r = run(&case("couette"), &dir, &tiny);
    assert_eq!(code(&r), Some(2));
    assert!(
        stderr(&r).contains("holds the results of case `shear_cavity`")
            && stderr(&r).contains("--force"),
        "{}",
        stderr(&r)
    );
    assert!(files(&dir) == before);
    // A folder of the user's.
    let mine = fresh_dir("users-folder");
    std::fs::create_dir_all(mine.join("fluid")).unwrap();
    std::fs::write(mine.join("notes.txt"), "mine").unwrap();
    std::fs::write(mine.join("fluid/fluid_000000.txt"), "mine too").unwrap();
    let r = run(&case("couette"), &mine, &tiny);
    assert_eq!(code(&r), Some(2));
    assert!(
        stderr(&r).contains("holds no sphfsi results"),
        "{}",
        stderr(&r)
    );
    let mut args = run_args(&case("couette"), &mine, &tiny);
    args.push("--force".into());
    let r = sphfsi().args(&args).output().unwrap();
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert_eq!(
        std::fs::read_to_string(mine.join("notes.txt")).unwrap(),
        "mine"
    );
    assert!(mine.join("fluid/fluid_000000.txt").exists());
    assert!(mine.join("fluid/fluid_000000.vtu").exists());
    // Run again with --force: the run's own frames are replaced, the user's files stay.
    let r = sphfsi().args(&args).output().unwrap();
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert!(mine.join("fluid/fluid_000000.txt").exists());
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&mine).unwrap();
}

/// A full disk: a small tmpfs where the machine lets the test mount one (as root);
/// otherwise the test says it is skipped.
#[test]
fn a_full_disk_exits_4_naming_the_file_and_leaves_no_partial_frame() {
    let mnt = fresh_dir("tmpfs");
    std::fs::create_dir_all(&mnt).unwrap();
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=1m", "tmpfs"])
        .arg(&mnt)
        .output()
        .is_ok_and(|o| o.status.success());
    if !mounted {
        eprintln!(
            "SKIPPED: cannot mount a tmpfs here (needs root): the full-disk test did not run"
        );
        let _ = std::fs::remove_dir(&mnt);
        return;
    }
    let dir = mnt.join("out");
    let r = run(
        &case("dam_break_floating_box"),
        &dir,
        &["time.end=1.0", "time.checkpoint_interval=0.1"],
    );
    let err = stderr(&r);
    let result = std::panic::catch_unwind(|| {
        assert_eq!(code(&r), Some(4), "{err}");
        assert!(err.contains(&mnt.display().to_string()), "{err}");
        assert!(err.contains("the disk is full"), "{err}");
        assert!(assert_listed_frames_whole(&dir) > 0);
        let leftovers: Vec<String> = files(&dir)
            .into_keys()
            .filter(|f| f.ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty(), "partial files left: {leftovers:?}");
        let s = std::fs::read_to_string(dir.join("summary.json"));
        if let Ok(s) = s {
            assert!(s.contains("\"status\": \"failed\""), "{s}");
        }
    });
    let _ = Command::new("umount").arg(&mnt).status();
    let _ = std::fs::remove_dir_all(&mnt);
    if let Err(e) = result {
        std::panic::resume_unwind(e);
    }
}

/// A signal during the settling phase writes a checkpoint of the settling state
/// (`checkpoint_settling_<step>`); the resumed run settles on from there, starts the run
/// proper and ends with the bytes of a run never stopped, and its own checkpoints then
/// replace the settling one.
#[test]
fn a_run_stopped_while_it_settles_resumes_to_the_same_bytes() {
    let name = "floating_box_still_water";
    // Settling (held box, packing) takes most of the run's steps, so that a signal sent
    // early in the run's wall time lands in it.
    let sets = [
        "settling.duration=0.5",
        "time.end=0.1",
        "time.checkpoint_interval=0.05",
    ];
    let reference = fresh_dir("settling-reference");
    let t = Instant::now();
    let r = run(&case(name), &reference, &sets);
    let wall = t.elapsed();
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));

    for (sig, code_) in [("TERM", 143), ("INT", 130)] {
        let dir = fresh_dir(&format!("settling-{sig}"));
        let mut child = spawn(&case(name), &dir, &sets);
        // The settling phase writes nothing to wait for: a fifth of the reference's wall
        // time is well inside it (a signal before its first step is fine too: the
        // checkpoint is then of its start).
        let t = Instant::now();
        while t.elapsed() < wall / 5 {
            assert!(child.try_wait().unwrap().is_none(), "the run ended early");
            std::thread::sleep(Duration::from_millis(10));
        }
        signal(&child, sig);
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(code_), "{err}");
        assert!(err.contains("sphfsi resume"), "{err}");
        let s = std::fs::read_to_string(dir.join("summary.json")).unwrap();
        assert!(s.contains("\"status\": \"interrupted\""), "{s}");
        let cps = checkpoints(&dir);
        let names: Vec<String> = cps
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert!(
            names.len() == 1 && names[0].starts_with("checkpoint_settling_"),
            "one checkpoint of the settling phase expected (did settling end before the signal?): {names:?}"
        );
        assert!(s.contains(&format!("checkpoints/{}", names[0])), "{s}");
        let r = resume(&dir, &[]);
        assert_eq!(code(&r), Some(0), "{}", stderr(&r));
        assert_same_results(&reference, &dir);
        // The run's checkpoints at 0.05 and at its end; the settling one, older than both,
        // was removed.
        let names: Vec<String> = checkpoints(&dir)
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(
            names,
            checkpoints(&reference)
                .iter()
                .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
    std::fs::remove_dir_all(&reference).unwrap();
}

/// Files in the checkpoints folder that are temporary (a checkpoint being written).
fn checkpoint_temporaries(dir: &Path) -> Vec<PathBuf> {
    let Ok(e) = std::fs::read_dir(dir.join("checkpoints")) else {
        return Vec::new();
    };
    e.map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "tmp"))
        .collect()
}

/// Two signals sent together are one request (a terminal's Ctrl-C reaches a sweep and its
/// runs together, Slurm signals every process of a job): the run stops as after one, with
/// its checkpoint and summary, and resumes to the same bytes.
#[test]
fn two_signals_together_stop_the_run_as_one() {
    let sets = ["time.end=0.3", "time.checkpoint_interval=0.05"];
    let name = "shear_cavity";
    let reference = fresh_dir("together-reference");
    let r = run(&case(name), &reference, &sets);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    let dir = fresh_dir("together");
    let mut child = spawn(&case(name), &dir, &sets);
    wait_until(&mut child, "a checkpoint", || !checkpoints(&dir).is_empty());
    signal(&child, "TERM");
    signal(&child, "INT");
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    // The code of the one taken first (both may be pending when the signal thread looks,
    // and it reports them in its own order): the other counted as the same request.
    assert!(
        matches!(out.status.code(), Some(130 | 143)),
        "{:?}: {err}",
        out.status.code()
    );
    let s = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    assert!(s.contains("\"status\": \"interrupted\""), "{s}");
    assert_listed_frames_whole(&dir);
    let r = resume(&dir, &[]);
    assert_eq!(code(&r), Some(0), "{}", stderr(&r));
    assert_same_results(&reference, &dir);
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&reference).unwrap();
}

/// A second signal a second or more after the first exits at once with 128 + its number,
/// even in the middle of the checkpoint the first asked for: no summary, the checkpoint
/// cut short never under a checkpoint's name, and every frame listed so far whole. (Its
/// temporary stays until the next run in the folder writes or clears the checkpoints:
/// `checkpoint::store`'s own test.)
///
/// The run is the dam break at ~1 M particles, whose checkpoint takes long enough to write
/// that the test can see its temporary file. The process is stopped (SIGSTOP) while that
/// file is there, so that the second signal comes more than a second after the first
/// however loaded the machine, and continued (SIGCONT) with the signal pending.
#[test]
fn a_second_signal_a_second_later_exits_at_once_keeping_what_is_written() {
    let dir = fresh_dir("second-signal");
    let sets = [
        "discretization.dx=0.0014144271570014145",
        "time.end=10.0",
        "time.output_interval=10.0",
    ];
    let mut child = spawn(&case("dam_break"), &dir, &sets);
    wait_until(&mut child, "the first frame", || listed(&dir).len() == 1);
    signal(&child, "TERM");
    wait_until(&mut child, "the checkpoint being written", || {
        !checkpoint_temporaries(&dir).is_empty()
    });
    signal(&child, "STOP");
    let frozen = Instant::now();
    let writing = !checkpoint_temporaries(&dir).is_empty();
    if !writing {
        signal(&child, "CONT");
        let _ = child.wait();
        panic!("the checkpoint was renamed before the run was stopped: the test did not run");
    }
    while frozen.elapsed() < Duration::from_millis(1500) {
        std::thread::sleep(Duration::from_millis(50));
    }
    signal(&child, "INT");
    signal(&child, "CONT");
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(
        !dir.join("summary.json").exists(),
        "a summary was written: the run was not cut short"
    );
    assert!(
        checkpoints(&dir).is_empty(),
        "the cut checkpoint is under a checkpoint's name: {:?}",
        checkpoints(&dir)
    );
    assert_eq!(assert_listed_frames_whole(&dir), 1);
    let ts = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    assert!(ts.ends_with('\n') && ts.lines().count() >= 2, "{ts}");
    std::fs::remove_dir_all(&dir).unwrap();
}
