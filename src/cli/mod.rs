//! The `sphfsi` command line: run, resume, check, sweep, validate and list cases, render a
//! run's frames and plot its columns; one file a command, the grammar in `args.rs`.

mod args;
mod check;
mod exit_codes;
mod list;
mod plot;
mod render;
mod report;
mod run;
mod signals;
mod sweep;
mod validate;

use args::{Cli, Command};
use clap::Parser;
use sphfsi::case::{MAX_MEMORY_VAR, parse_bytes, set_memory_budget};
use std::process::ExitCode;

/// Parses the command line, runs its command and returns the exit code it documents.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    // A job held to less memory than the node's says so here; the case checks then refuse
    // what would not fit it (the cgroup's limit they read themselves).
    if let Some(text) = std::env::var_os(MAX_MEMORY_VAR) {
        match parse_bytes(&text.to_string_lossy()) {
            Ok(bytes) => set_memory_budget(bytes),
            Err(e) => {
                eprintln!("error: {MAX_MEMORY_VAR}: {e}");
                return ExitCode::from(2);
            }
        }
    }
    let threads = match &cli.command {
        Command::Run { how, .. } | Command::Resume { how, .. } => how.threads,
        Command::Validate { threads, .. } => *threads,
        _ => return dispatch(cli),
    };
    if !set_threads(threads) {
        eprintln!("error: --threads must be a positive number");
        return ExitCode::from(2);
    }
    // A simulating command runs on a worker of the pool: every parallel loop of a step is
    // then started from inside the pool. From the main thread, outside it, each of the ~20
    // parallel loops of a step would be injected and the main thread put to sleep and woken
    // up again; at 1.7 k particles that costs more than the loops themselves.
    rayon::scope(|_| dispatch(cli))
}

fn dispatch(cli: Cli) -> ExitCode {
    match cli.command {
        Command::Run {
            case,
            out,
            set,
            force,
            how,
            render,
        } => run::cmd_run(&case, out, &set, how.quiet, force, &render),
        Command::Resume {
            dir,
            set,
            how,
            render,
        } => run::cmd_resume(&dir, &set, how.quiet, &render),
        Command::Check { case, set } => check::cmd_check(&case, &set),
        Command::List { dir } => list::cmd_list(&dir),
        Command::Render {
            dir,
            field,
            every,
            size,
            range,
            gif,
            fps,
            out,
            arrows,
            streamlines,
        } => render::cmd_render(
            &dir,
            &field,
            every,
            &size,
            range.as_deref(),
            (gif, fps),
            out,
            (arrows, streamlines),
        ),
        Command::Plot {
            dir,
            columns,
            vs,
            body,
            wall,
            probe,
            at,
            point,
            gauges,
            out,
            size,
            no_reference,
        } => {
            let opts = sphfsi::plot::parse_size(&size).map(|size| sphfsi::plot::Options {
                columns,
                vs,
                body,
                wall,
                probe,
                at,
                point,
                gauges,
                out,
                size,
                reference: !no_reference,
            });
            plot::cmd_plot(&dir, opts)
        }
        Command::Sweep(args) => sweep::cmd_sweep(args),
        Command::Validate {
            names,
            quick,
            cases,
            out,
            threads: _,
        } => validate::cmd_validate(&names, quick, &cases, &out),
    }
}

fn set_threads(threads: Option<usize>) -> bool {
    match threads {
        None => true,
        Some(n) => {
            n > 0
                && rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .build_global()
                    .is_ok()
        }
    }
}
