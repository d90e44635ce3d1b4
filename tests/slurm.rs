//! A sweep on a real scheduler: a one-node Slurm cluster started on this machine (Debian's
//! `slurm-wlm` and `munge`, which `.ci/run` installs where it can), the sweep submitted as a
//! job array of shards, collected, and its `summary.csv` compared with a local run of the
//! same sweep. The daemons this test starts are stopped by their pids when it ends. Where
//! Slurm is not installed the test says so and checks nothing.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_sphfsi");

fn found(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Stops the daemons this test started, by their pids, however the test ends.
struct Daemons {
    pid_files: Vec<PathBuf>,
}

impl Drop for Daemons {
    fn drop(&mut self) {
        for f in &self.pid_files {
            if let Ok(pid) = std::fs::read_to_string(f) {
                let _ = Command::new("kill").arg(pid.trim()).status();
            }
        }
    }
}

fn wait_for(what: &str, timeout: Duration, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(
            start.elapsed() < timeout,
            "{what}: not ready after {timeout:?}"
        );
        std::thread::sleep(Duration::from_millis(300));
    }
}

fn output(cmd: &mut Command) -> String {
    let out = cmd.output().expect("runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// `summary.csv` without the wall-time column, row by row.
fn rows(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("summary.csv")).expect("summary.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let wall = header.iter().position(|h| *h == "wall_time_s");
    std::iter::once(header.join(","))
        .chain(lines.map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(k, _)| Some(*k) != wall)
                .map(|(_, f)| f)
                .collect::<Vec<_>>()
                .join(",")
        }))
        .collect()
}

const SWEEP: &str = r#"
name = "slurm_check"
base = "CASE"
mode = "grid"

[set]
"time.end" = 0.03
"time.output_interval" = 0.01
"settling.duration" = 0.01
"output.vtk" = false

[vary]
"discretization.dx" = [0.1, 0.08]
"fluid.density" = [1000.0, 1020.0]

[[metric]]
name = "final_kinetic_energy"
file = "timeseries"
column = "kinetic_energy"
reduce = "final"
"#;

#[test]
fn a_sweep_runs_as_a_slurm_job_array_and_collects_to_the_local_summary() {
    let needed = ["sbatch", "squeue", "sinfo", "slurmctld", "slurmd", "munged"];
    let missing: Vec<&str> = needed.iter().copied().filter(|p| !found(p)).collect();
    if !missing.is_empty() {
        println!(
            "SKIPPED: Slurm is not installed here ({} not found); `.ci/run` installs \
             slurm-wlm and munge where apt can",
            missing.join(", ")
        );
        return;
    }
    let dir = std::env::temp_dir().join(format!("sphfsi-slurm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for sub in ["state", "spool", "munge"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
    }
    let mut daemons = Daemons {
        pid_files: Vec::new(),
    };

    // munge: a key of our own and a daemon on a socket of our own.
    let (key, socket) = (dir.join("munge/munge.key"), dir.join("munge/socket"));
    let (munge_pid, munge_log) = (dir.join("munge/munged.pid"), dir.join("munge/munged.log"));
    let script = format!(
        "head -c 1024 /dev/urandom > {k} && chown -R munge:munge {d} && chmod 700 {d} && \
         chmod 400 {k} && \
         munged --force --key-file={k} --socket={s} --pid-file={p} --log-file={l} --seed-file={d}/seed",
        d = dir.join("munge").display(),
        k = key.display(),
        s = socket.display(),
        p = munge_pid.display(),
        l = munge_log.display()
    );
    let ok = Command::new("sh").args(["-c", &script]).status().unwrap();
    assert!(
        ok.success(),
        "munged did not start: {}",
        std::fs::read_to_string(&munge_log).unwrap_or_default()
    );
    daemons.pid_files.push(munge_pid.clone());
    wait_for("munged", Duration::from_secs(10), || munge_pid.exists());

    let host = output(Command::new("hostname").arg("-s"))
        .trim()
        .to_string();
    let d = dir.display();
    let conf = format!(
        "ClusterName=sphfsi\nSlurmctldHost={host}\nSlurmUser=root\nSlurmdUser=root\n\
         StateSaveLocation={d}/state\nSlurmdSpoolDir={d}/spool\n\
         SlurmctldPidFile={d}/slurmctld.pid\nSlurmdPidFile={d}/slurmd.pid\n\
         SlurmctldLogFile={d}/ctld.log\nSlurmdLogFile={d}/d.log\n\
         SlurmctldPort=36817\nSlurmdPort=36818\n\
         ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n\
         SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nAuthType=auth/munge\n\
         AuthInfo=socket={s}\nCredType=cred/munge\n\
         SchedulerType=sched/backfill\nReturnToService=2\nMpiDefault=none\n\
         NodeName={host} CPUs=2 State=UNKNOWN\n\
         PartitionName=debug Nodes={host} Default=YES MaxTime=INFINITE State=UP\n",
        s = socket.display()
    );
    let conf_path = dir.join("slurm.conf");
    std::fs::write(&conf_path, conf).unwrap();
    let slurm = |program: &str| {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &conf_path);
        c
    };
    for (daemon, pid) in [("slurmctld", "slurmctld.pid"), ("slurmd", "slurmd.pid")] {
        let st = slurm(daemon).status().unwrap();
        assert!(st.success(), "{daemon} did not start");
        daemons.pid_files.push(dir.join(pid));
    }
    wait_for("the node", Duration::from_secs(60), || {
        output(slurm("sinfo").args(["-h", "-o", "%t"])).contains("idle")
    });

    // The sweep, submitted as an array of four shards, then collected.
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/hydrostatic.toml");
    let sweep = dir.join("slurm_check.toml");
    let text = SWEEP.replace("CASE", &case.display().to_string());
    std::fs::write(&sweep, &text).unwrap();
    let (on_slurm, local) = (dir.join("on_slurm"), dir.join("local"));
    let wrap = format!(
        "{BIN} sweep {} --out {} --jobs 1 --threads 1 --quiet --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT",
        sweep.display(),
        on_slurm.display()
    );
    // `--wait`: sbatch returns when every task of the array has ended (polling squeue can
    // see an empty queue before the array is registered).
    let submitted = slurm("sbatch")
        .args([
            "--array=0-3",
            "--wait",
            "-o",
            &format!("{d}/job-%a.out"),
            "--wrap",
            &wrap,
        ])
        .output()
        .unwrap();
    let logs: String = (0..4)
        .map(|a| std::fs::read_to_string(dir.join(format!("job-{a}.out"))).unwrap_or_default())
        .collect();
    assert!(
        submitted.status.success(),
        "sbatch: {}\n{logs}",
        String::from_utf8_lossy(&submitted.stderr)
    );
    let collected = Command::new(BIN)
        .args(["sweep", &sweep.display().to_string(), "--collect", "--out"])
        .arg(&on_slurm)
        .status()
        .unwrap();
    assert_eq!(
        collected.code(),
        Some(0),
        "collect; the tasks' output:\n{logs}"
    );
    let ran = Command::new(BIN)
        .args(["sweep", &sweep.display().to_string(), "--quiet", "--out"])
        .arg(&local)
        .status()
        .unwrap();
    assert_eq!(ran.code(), Some(0), "the local sweep");
    assert_eq!(
        rows(&on_slurm),
        rows(&local),
        "the scheduler's sweep and the local one"
    );
    drop(daemons);
    let _ = std::fs::remove_dir_all(&dir);
}
