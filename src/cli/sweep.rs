//! `sphfsi sweep`: the command-line side of [`sphfsi::sweep`]: friendly messages, the
//! plan's table and the exit codes.

use sphfsi::Simulation;
use sphfsi::simulation::ESTIMATED_RATE;
use sphfsi::sweep::expand::parse_shard;
use sphfsi::sweep::inline::parse_set;
use sphfsi::sweep::runner::{self, Options, Prepared};
use sphfsi::sweep::summary::{Row, Status};
use sphfsi::sweep::{Mode, Sweep, SweepError};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::Ordering;

/// The arguments of `sphfsi sweep`.
#[derive(clap::Args)]
pub struct Args {
    /// The sweep file (TOML), or a case file with --vary.
    pub sweep: PathBuf,
    /// Vary a key of the case over values, e.g. --vary discretization.dx=0.04,0.02
    /// (repeatable; makes SWEEP a case file).
    #[arg(long = "vary", value_name = "KEY=V1,V2,...")]
    pub vary: Vec<String>,
    /// Pair the --vary lists value by value instead of taking every combination.
    #[arg(long)]
    pub zip: bool,
    /// Override a key in every run (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Runs at a time [default: cores / threads].
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Output folder [default: out/sweeps/<sweep name>/].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Threads of each run [default: cores / jobs, 1 if neither is given].
    #[arg(long)]
    pub threads: Option<usize>,
    /// No line per finished run.
    #[arg(long)]
    pub quiet: bool,
    /// Print the runs, their folders and expected costs; run nothing.
    #[arg(long)]
    pub plan: bool,
    /// Only the runs whose index % N == K (e.g. a Slurm array task).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Build summary.csv from the finished run folders; run nothing.
    #[arg(long)]
    pub collect: bool,
}

fn bad(e: &SweepError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(2)
}

pub fn cmd_sweep(a: Args) -> ExitCode {
    let sweep = if a.vary.is_empty() {
        if a.zip {
            eprintln!("error: --zip is for an inline sweep (a case file with --vary)");
            return ExitCode::from(2);
        }
        Sweep::load(&a.sweep).and_then(|mut s| {
            s.set.extend(parse_set(&a.set)?);
            Ok(s)
        })
    } else {
        let mode = if a.zip { Mode::Zip } else { Mode::Grid };
        Sweep::inline(&a.sweep, &a.vary, &a.set, mode)
    };
    let sweep = match sweep {
        Ok(s) => s,
        Err(e) => return bad(&e),
    };
    let shard = match a.shard.as_deref().map(parse_shard).transpose() {
        Ok(s) => s,
        Err(e) => return bad(&e),
    };
    if a.jobs == Some(0) || a.threads == Some(0) {
        eprintln!("error: --jobs and --threads must be positive numbers");
        return ExitCode::from(2);
    }
    let prepared = match runner::prepare(sweep) {
        Ok(p) => p,
        Err(e) => return bad(&e),
    };
    if a.plan {
        return plan(&prepared, shard);
    }
    let out = a
        .out
        .unwrap_or_else(|| Path::new("out/sweeps").join(&prepared.sweep.name));
    if let Err(e) = runner::claim_folder(&prepared, &out) {
        return bad(&e);
    }
    if a.collect {
        return match runner::collect(&prepared, &out) {
            Ok(rows) => {
                draw(&prepared, &rows, &out);
                report(&rows, &runner::summary_path(&out, None), a.quiet)
            }
            Err(e) => bad(&e),
        };
    }
    let (jobs, threads) = runner::parallelism(a.jobs, a.threads);
    // The runs, in the same process group (or the same Slurm job step), get the signal
    // themselves and stop with a checkpoint; the sweep stops starting new ones and the
    // next sweep resumes them. A second signal a second or more after the first exits at
    // once.
    let interrupt = super::signals::listen();
    let opts = Options {
        out: out.clone(),
        jobs,
        threads,
        quiet: a.quiet,
        shard,
        launcher: Vec::new(),
    };
    match runner::run_sweep(&prepared, &opts, &interrupt) {
        Ok(rows) if interrupt.load(Ordering::Relaxed) != 0 => {
            report(&rows, &runner::summary_path(&out, shard), a.quiet);
            ExitCode::from(128 + interrupt.load(Ordering::Relaxed).clamp(1, 127) as u8)
        }
        Ok(rows) => {
            if shard.is_none() {
                draw(&prepared, &rows, &out);
            }
            report(&rows, &runner::summary_path(&out, shard), a.quiet)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

/// The plots and the convergence table of a whole sweep; a failure to draw is a warning,
/// the runs and their table stand.
fn draw(p: &Prepared, rows: &[Row], out: &Path) {
    for plot in sphfsi::sweep::report::plots(p, rows) {
        if let Err(e) = sphfsi::output::plot::write_png(out, &plot) {
            eprintln!("warning: {e}");
        }
    }
    if let Some(table) = sphfsi::sweep::report::convergence(p, rows) {
        // The observed orders are what a convergence study is run for: printed, as well as
        // kept beside the summary.
        if table.lines().count() > 1 {
            println!("observed order of convergence (convergence.csv):");
            for line in table.lines() {
                println!("  {line}");
            }
        }
        if let Err(e) = sphfsi::output::write_atomic(&out.join("convergence.csv"), table.as_bytes())
        {
            eprintln!("warning: {e}");
        }
    }
}

fn report(rows: &[Row], table: &Path, quiet: bool) -> ExitCode {
    let count = |w: &str| rows.iter().filter(|r| r.status.word() == w).count();
    let done = count("done");
    if !quiet || done < rows.len() {
        let mut parts = vec![format!("{done} done")];
        for w in ["diverged", "failed", "interrupted", "pending"] {
            if count(w) > 0 {
                parts.push(format!("{} {w}", count(w)));
            }
        }
        println!(
            "{} runs: {}; table in {}",
            rows.len(),
            parts.join(", "),
            table.display()
        );
    }
    let interrupted = rows
        .iter()
        .any(|r| matches!(r.status, Status::Interrupted(_)));
    if interrupted {
        ExitCode::from(130)
    } else if done < rows.len() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}

fn plan(p: &Prepared, shard: Option<(usize, usize)>) -> ExitCode {
    let sel = runner::selected(p, shard);
    println!(
        "sweep {} ({} runs{}), base {}",
        p.sweep.name,
        sel.len(),
        shard.map_or(String::new(), |(k, n)| format!(
            " of {}, shard {k}/{n}",
            p.runs.len()
        )),
        p.sweep.base.display()
    );
    println!(
        "{:>5}  {:<40} {:>9} {:>9} {:>12} {:>9}",
        "index", "folder", "particles", "steps", "particle-steps", "seconds"
    );
    let (mut total, mut failed) = (0.0, false);
    for &i in &sel {
        let sim = match Simulation::new(&p.cases[i]) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: {}: {e}", p.runs[i].folder);
                failed = true;
                continue;
            }
        };
        let cost = sim.estimated_cost();
        total += cost;
        println!(
            "{:>5}  {:<40} {:>9} {:>9.0} {:>14.3e} {:>9.1}",
            p.runs[i].index,
            p.runs[i].folder,
            sim.fluid.len(),
            sim.estimated_steps(),
            cost,
            cost / ESTIMATED_RATE
        );
    }
    println!(
        "total  about {total:.3e} particle-steps, {:.0} s at {ESTIMATED_RATE:.0e} particle-steps/s on one run at a time",
        total / ESTIMATED_RATE
    );
    if failed {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    }
}
