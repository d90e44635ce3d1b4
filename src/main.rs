//! The `sphfsi` command line: run, check, sweep and list cases, render a run's frames and
//! plot its columns.

mod signals;
mod sweep_cmd;

use clap::{Parser, Subcommand};
use sphfsi::case::{Case, Precision};
use sphfsi::run::{Error, RunOptions, run};
use sphfsi::{CaseError, RunError, Simulation};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const EXIT_CODES: &str = "Exit codes:
  0    the run completed (or the check passed)
  2    bad input: the case file does not parse, has an unknown key, or an impossible value;
       an output folder holding something else (see --force); a checkpoint that cannot be
       resumed (none, damaged, another version's)
  3    the simulation diverged (NaN, or a particle left the domain); frames written so far are kept
  4    the output could not be written (a full disk, a folder the run may not write to); the
       message names the file; every frame listed so far is complete
  130  interrupted by Ctrl-C (SIGINT), 143 by SIGTERM (a cluster's time limit): the step ends,
       a checkpoint and the summary are written (`sphfsi resume` continues); signals within a
       second of the first count as the same one; one more after that exits at once with
       128 + its number, keeping what is written";

#[derive(Parser)]
#[command(name = "sphfsi", version, about = "2D weakly compressible SPH with repulsive walls and rapier rigid bodies", after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// How a simulating command runs.
#[derive(clap::Args)]
struct HowToRun {
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Worker threads [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
}

/// Pictures drawn while the run goes (see `sphfsi render`).
#[derive(clap::Args)]
struct LiveRender {
    /// Draw each fluid frame as a PNG into OUT/render/ as it is written, coloured by FIELD
    /// (speed, vx, vy, pressure, density, temperature or id) [default field: speed].
    #[arg(long, value_name = "FIELD", num_args = 0..=1, default_missing_value = "speed")]
    render: Option<String>,
    /// The pictures' size in pixels.
    #[arg(
        long,
        value_name = "WxH",
        default_value = "1280x720",
        requires = "render"
    )]
    render_size: String,
    /// The pictures' colour range [default: from the case's flow speed, density and
    /// sound speed, and frame 0].
    #[arg(
        long,
        value_name = "LO,HI",
        allow_hyphen_values = true,
        requires = "render"
    )]
    render_range: Option<String>,
    /// Velocity arrows over the pictures' particles.
    #[arg(long, requires = "render")]
    render_arrows: bool,
    /// Streamlines over the pictures' particles.
    #[arg(long, requires = "render")]
    render_streamlines: bool,
}

impl LiveRender {
    /// The render options asked for, if any.
    fn options(&self) -> Result<Option<sphfsi::render::Options>, sphfsi::render::RenderError> {
        use sphfsi::render;
        let Some(field) = &self.render else {
            return Ok(None);
        };
        Ok(Some(render::Options {
            field: render::Field::parse(field)?,
            size: render::parse_size(&self.render_size)?,
            range: self
                .render_range
                .as_deref()
                .map(render::parse_range)
                .transpose()?,
            arrows: self.render_arrows,
            streamlines: self.render_streamlines,
            ..render::Options::default()
        }))
    }
}

#[derive(Subcommand)]
enum Command {
    /// Run a case and write its results (ParaView series, CSV, summary).
    #[command(after_help = EXIT_CODES)]
    Run {
        /// The case file (TOML).
        case: PathBuf,
        /// Output folder [default: out/<case name>/].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a key by its dotted path, e.g. --set time.end=0.5 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Write into an output folder that holds another case's results or other files
        /// (only sphfsi's own files there are replaced).
        #[arg(long)]
        force: bool,
        #[command(flatten)]
        how: HowToRun,
        #[command(flatten)]
        render: LiveRender,
    },
    /// Continue a run from the newest checkpoint in its output folder, appending to its
    /// frames, CSV files and summary: the result is the bits of a run never stopped.
    #[command(after_help = EXIT_CODES)]
    Resume {
        /// The run's output folder.
        dir: PathBuf,
        /// Change when the run stops or checkpoints: time.end, time.max_steps or
        /// time.checkpoint_interval (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        #[command(flatten)]
        how: HowToRun,
        #[command(flatten)]
        render: LiveRender,
    },
    /// Validate a case and print what it would run.
    #[command(after_help = EXIT_CODES)]
    Check {
        /// The case file (TOML).
        case: PathBuf,
        /// Override a key by its dotted path (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Run the validation cases and compare them with their references: prints the table
    /// (case, quantity, error measure, error, target, pass/fail), writes it as
    /// validation.csv and one PNG plot per comparison into the output folder.
    #[command(after_help = VALIDATE_EXIT_CODES)]
    Validate {
        /// Validation cases to run [default: all]: couette, poiseuille, taylor_green,
        /// heat_fixed_walls, heat_varying_walls, shear_cavity, cavity_re100, cavity_re1000,
        /// vortex_spin_down.
        names: Vec<String>,
        /// Reduced resolutions (minutes instead of the full table's hour).
        #[arg(long)]
        quick: bool,
        /// Folder of the case files.
        #[arg(long, default_value = "cases")]
        cases: PathBuf,
        /// Output folder.
        #[arg(long, default_value = "out/validation")]
        out: PathBuf,
        /// Worker threads [default: all cores].
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Run a case over a grid (or zip) of values of some of its keys, N runs at a time;
    /// writes one folder per run and summary.csv. A second sweep skips the finished runs.
    #[command(after_help = sweep_cmd::SWEEP_EXIT_CODES)]
    Sweep(sweep_cmd::Args),
    /// Draw a run's fluid frames as PNG pictures (and a GIF) without ParaView: particles
    /// coloured by a field, the walls, the bodies' outlines, a colour bar and the time.
    #[command(after_help = RENDER_EXIT_CODES)]
    Render {
        /// The run's output folder (finished, interrupted or running).
        dir: PathBuf,
        /// speed, vx, vy, pressure, density, temperature or id.
        #[arg(long, default_value = "speed")]
        field: String,
        /// Every K-th frame of fluid.pvd.
        #[arg(long, value_name = "K", default_value_t = 1)]
        every: usize,
        /// Picture size in pixels.
        #[arg(long, value_name = "WxH", default_value = "1280x720")]
        size: String,
        /// Colour range [default: the field's extremes over the frames rendered].
        #[arg(long, value_name = "LO,HI", allow_hyphen_values = true)]
        range: Option<String>,
        /// Also write the frames as one animation, <field>.gif.
        #[arg(long)]
        gif: bool,
        /// GIF frames per second.
        #[arg(long, value_name = "F", default_value_t = 25.0)]
        fps: f64,
        /// Output folder [default: DIR/render/].
        #[arg(long, value_name = "DIR2")]
        out: Option<PathBuf>,
        /// Velocity arrows over the particles, from the velocity interpolated on a grid.
        #[arg(long)]
        arrows: bool,
        /// Evenly spaced streamlines over the particles.
        #[arg(long)]
        streamlines: bool,
    },
    /// Draw columns of a run's CSV output as a PNG line plot with labelled axes and units,
    /// the case's reference data overlaid (the dam break's front against Martin & Moyce,
    /// the cavities' centre lines against Ghia et al., the channel flows' exact profiles).
    #[command(after_help = PLOT_EXIT_CODES)]
    Plot {
        /// The run's output folder (finished, interrupted or running).
        dir: PathBuf,
        /// Columns to draw, one curve each, sharing one unit (e.g. front_x, or u).
        #[arg(required = true, value_name = "COLUMN")]
        columns: Vec<String>,
        /// The column along x [default: s for a probe, time otherwise].
        #[arg(long, value_name = "COLUMN")]
        vs: Option<String>,
        /// Read bodies.csv's rows of this body.
        #[arg(long, value_name = "NAME")]
        body: Option<String>,
        /// Read probes/NAME.csv at one output time (with --at).
        #[arg(long, value_name = "NAME")]
        probe: Option<String>,
        /// The probe's output time nearest T (s).
        #[arg(long, value_name = "T", allow_hyphen_values = true)]
        at: Option<f64>,
        /// The PNG [default: DIR/plots/<name>.png]; a JSON file of the curves goes beside it.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// Picture size in pixels.
        #[arg(long, value_name = "WxH", default_value = "900x600")]
        size: String,
        /// Leave out the case's reference data.
        #[arg(long)]
        no_reference: bool,
    },
    /// List the cases in a folder.
    List {
        /// The folder.
        #[arg(default_value = "cases")]
        dir: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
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
        } => cmd_run(&case, out, &set, how.quiet, force, &render),
        Command::Resume {
            dir,
            set,
            how,
            render,
        } => cmd_resume(&dir, &set, how.quiet, &render),
        Command::Check { case, set } => cmd_check(&case, &set),
        Command::List { dir } => cmd_list(&dir),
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
        } => cmd_render(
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
            probe,
            at,
            out,
            size,
            no_reference,
        } => {
            let opts = sphfsi::plot::parse_size(&size).map(|size| sphfsi::plot::Options {
                columns,
                vs,
                body,
                probe,
                at,
                out,
                size,
                reference: !no_reference,
            });
            cmd_plot(&dir, opts)
        }
        Command::Sweep(args) => sweep_cmd::cmd_sweep(args),
        Command::Validate {
            names,
            quick,
            cases,
            out,
            threads: _,
        } => cmd_validate(&names, quick, &cases, &out),
    }
}

const VALIDATE_EXIT_CODES: &str = "Exit codes:
  0    every compared quantity met its target
  1    some quantity missed its target (see the table), or the output could not be written
  2    bad input: an unknown validation case, or a case file that does not load
  3    a validation run diverged";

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

fn cmd_validate(names: &[String], quick: bool, cases: &Path, out: &Path) -> ExitCode {
    use sphfsi::validation::{self, Level, NAMES};
    let names: Vec<String> = if names.is_empty() {
        NAMES.iter().map(|s| s.to_string()).collect()
    } else {
        names.to_vec()
    };
    if let Some(bad) = names.iter().find(|n| !NAMES.contains(&n.as_str())) {
        eprintln!(
            "error: no validation case `{bad}`; known: {}",
            NAMES.join(", ")
        );
        return ExitCode::from(2);
    }
    if let Err(e) = std::fs::create_dir_all(out) {
        eprintln!("error: cannot create {}: {e}", out.display());
        return ExitCode::from(1);
    }
    let level = if quick { Level::Quick } else { Level::Full };
    let mut rows = Vec::new();
    let mut code = ExitCode::SUCCESS;
    println!(
        "{:<36} {:<52} {:>9} {:>8}  result",
        "case", "quantity", "error %", "target %"
    );
    for name in &names {
        let report = match validation::validate(name, level, cases) {
            Ok(r) => r,
            Err(validation::Error::Case(e)) => return bad_input(&e),
            Err(e) => {
                eprintln!("error: {e}");
                code = ExitCode::from(3);
                continue;
            }
        };
        for r in &report.rows {
            let result = match r.pass() {
                Some(true) => "pass",
                Some(false) => "FAIL",
                None => "report",
            };
            let pct = 100.0 * r.error;
            let err = if pct != 0.0 && pct.abs() < 1e-3 {
                format!("{pct:.1e}")
            } else {
                format!("{pct:.3}")
            };
            println!(
                "{:<36} {:<52} {:>9} {:>8}  {result}",
                r.case,
                r.quantity,
                err,
                r.target
                    .map_or("-".to_string(), |t| format!("{:.2}", 100.0 * t))
            );
            if r.pass() == Some(false) && code == ExitCode::SUCCESS {
                code = ExitCode::from(1);
            }
        }
        println!(
            "{:<36} ({} particles, {:.1} s)",
            "", report.particles, report.wall_time
        );
        for p in &report.plots {
            if let Err(e) = sphfsi::output::plot::write_png(out, p) {
                eprintln!("error: {e}");
                code = ExitCode::from(1);
            }
        }
        rows.extend(report.rows);
        // Rewritten after every case, so an interrupted validation keeps its rows.
        let csv = validation::table_csv(&rows);
        if let Err(e) = std::fs::write(out.join("validation.csv"), csv) {
            eprintln!(
                "error: cannot write {}: {e}",
                out.join("validation.csv").display()
            );
            return ExitCode::from(1);
        }
    }
    println!("table and plots in {}", out.display());
    code
}

const RENDER_EXIT_CODES: &str = "Exit codes:
  0    the pictures are written
  2    bad input: no run's output folder (no fluid.pvd), a field the run did not write, a
       bad --size, --range, --every or --fps, or a target folder that cannot be written";

#[allow(clippy::too_many_arguments)]
fn cmd_render(
    dir: &Path,
    field: &str,
    every: usize,
    size: &str,
    range: Option<&str>,
    (gif, fps): (bool, f64),
    out: Option<PathBuf>,
    (arrows, streamlines): (bool, bool),
) -> ExitCode {
    use sphfsi::render;
    let opts = (|| {
        Ok::<_, render::RenderError>(render::Options {
            field: render::Field::parse(field)?,
            every,
            size: render::parse_size(size)?,
            range: range.map(render::parse_range).transpose()?,
            gif,
            fps,
            out,
            arrows,
            streamlines,
        })
    })();
    match opts.and_then(|o| render::render(dir, &o)) {
        Ok(r) => {
            println!(
                "{} pictures of {} in [{}, {}] {} in {}",
                r.frames.len(),
                r.field.name(),
                r.range[0],
                r.range[1],
                r.units,
                r.out.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

const PLOT_EXIT_CODES: &str = "Exit codes:
  0    the plot is written
  2    bad input: no run's output folder (no case.toml), an unknown column, body or probe,
       --probe without --at or an --at outside the probe's times, columns of different
       units, a bad --size, or a target that cannot be written";

fn cmd_plot(dir: &Path, opts: Result<sphfsi::plot::Options, sphfsi::plot::PlotError>) -> ExitCode {
    match opts.and_then(|o| sphfsi::plot::plot(dir, &o)) {
        Ok(p) => {
            let refs: Vec<&str> = p
                .series
                .iter()
                .filter(|s| s.kind == "reference")
                .map(|s| s.label.as_str())
                .collect();
            let with = if refs.is_empty() {
                String::new()
            } else {
                format!(" with {}", refs.join(", "))
            };
            println!(
                "{} against {}{with} in {}",
                p.y.columns.join(", "),
                p.x.columns.join(", "),
                p.png.display()
            );
            if let Some(note) = &p.reference_note {
                eprintln!("note: no reference drawn: {note}");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn bad_input(e: &CaseError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(2)
}

fn cmd_run(
    path: &Path,
    out: Option<PathBuf>,
    set: &[String],
    quiet: bool,
    force: bool,
    render: &LiveRender,
) -> ExitCode {
    let render = match render.options() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let loaded = match Case::load(path, set) {
        Ok(l) => l,
        Err(e) => return bad_input(&e),
    };
    let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&loaded.case.name));
    let opts = RunOptions {
        out_dir: out_dir.clone(),
        quiet,
        interrupt: Some(signals::listen()),
        force,
        render,
        on_warning: Some(print_warning()),
    };
    finish(run(&loaded, &opts), &out_dir, quiet)
}

fn cmd_resume(dir: &Path, set: &[String], quiet: bool, render: &LiveRender) -> ExitCode {
    if let Err(e) = sphfsi::run::check_resume_overrides(set) {
        return bad_input(&e);
    }
    let render = match render.options() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let found = match sphfsi::checkpoint::store::newest_valid(dir) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    for s in &found.skipped {
        eprintln!("warning: {s}; resuming from the checkpoint before it");
    }
    if !quiet {
        println!(
            "resuming {} from {} (t = {:.6} s, step {})",
            dir.display(),
            found.path.display(),
            found.checkpoint.sim.time,
            found.checkpoint.sim.step
        );
    }
    let opts = RunOptions {
        out_dir: dir.to_path_buf(),
        quiet,
        interrupt: Some(signals::listen()),
        force: false,
        render,
        on_warning: Some(print_warning()),
    };
    finish(sphfsi::run::resume(found, set, &opts), dir, quiet)
}

/// Prints a health warning as the run gives it.
fn print_warning() -> sphfsi::run::WarningSink {
    std::sync::Arc::new(|w: &sphfsi::health::Warning| {
        eprintln!(
            "warning: t = {:.6} s (step {}): {}: {}",
            w.time,
            w.step,
            w.quantity.name(),
            w.message
        );
    })
}

/// The message and exit code of a run's end.
fn finish(
    result: Result<sphfsi::output::summary::Summary, Error>,
    out_dir: &Path,
    quiet: bool,
) -> ExitCode {
    match result {
        Ok(s) => {
            if !quiet {
                println!(
                    "{}: {} fluid particles, {} steps to t = {:.4} s in {:.1} s ({:.2e} particle-steps/s); results in {}",
                    s.case,
                    s.fluid_particles,
                    s.steps,
                    s.end_time,
                    s.wall_time_s,
                    s.particle_steps_per_second,
                    out_dir.display()
                );
            }
            ExitCode::SUCCESS
        }
        Err(Error::Case(e)) => bad_input(&e),
        Err(Error::Checkpoint(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(Error::Render(e)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(Error::Run(e)) => {
            eprintln!("error: {e}");
            eprintln!("results written so far are in {}", out_dir.display());
            if matches!(e, RunError::Interrupted { .. }) {
                eprintln!("continue with: sphfsi resume {}", out_dir.display());
            }
            ExitCode::from(e.exit_code())
        }
    }
}

fn cmd_check(path: &Path, set: &[String]) -> ExitCode {
    let loaded = match Case::load(path, set) {
        Ok(l) => l,
        Err(e) => return bad_input(&e),
    };
    let sim = match Simulation::new(&loaded) {
        Ok(s) => s,
        Err(e) => return bad_input(&e),
    };
    let c = &loaded.case;
    let steps = sim.estimated_steps();
    let n = sim.fluid.len();
    let rate = sphfsi::simulation::ESTIMATED_RATE;
    // Whole numbers as they are (a small one to a tenth), and an absurd count (a
    // viscosity typed 1e300) in powers of ten.
    let count = |x: f64| {
        if x < 10.0 {
            format!("{x:.1}")
        } else if x < 1e9 {
            format!("{x:.0}")
        } else {
            format!("{x:.3e}")
        }
    };
    println!("case        {} ({})", c.name, loaded.origin);
    if !c.description.is_empty() {
        println!("            {}", c.description);
    }
    println!(
        "fluid       {n} particles ({} removed at walls), dx = {} m, h = {:.4e} m ({} × dx), kernel {:?}",
        sim.removed,
        c.discretization.dx,
        sim.scheme().h,
        c.discretization.h_factor,
        c.discretization.kernel
    );
    println!(
        "boundary    {} particles on {} walls, spacing {} m",
        sim.boundary.len(),
        c.walls.len(),
        sim.boundary.spacing
    );
    println!(
        "fluid       ρ0 = {} kg/m³, c = {:.4} m/s, μ = {} Pa·s, EOS {:?}",
        c.fluid.density,
        sim.scheme().c0,
        c.fluid.viscosity,
        c.fluid.eos
    );
    let s = sim.scheme();
    let reinit = s.reinit.map_or("off".to_string(), |(m, every)| {
        format!("{m:?} every {every} steps")
    });
    let kgc = s
        .kgc_every
        .map_or("off".to_string(), |every| format!("every {every} steps"));
    let preset = c
        .scheme
        .preset
        .map_or(String::new(), |p| format!("preset {p:?}, "));
    println!(
        "scheme      {preset}density {:?}, viscosity {:?}, artificial α = {}, XSPH ε = {}, re-initialisation {reinit}, kernel-gradient correction {kgc}, diffusion coefficient {:.3e}",
        s.density,
        s.viscosity,
        s.artificial_coefficients.alpha,
        s.xsph_epsilon,
        s.diffusion.coefficient
    );
    let precision = match (s.mixed, s.mixed_obstacle(c)) {
        (true, _) => "mixed (fluid pair terms in f32 lanes, state in f64)".to_string(),
        (false, Some(why)) if c.scheme.precision != Precision::Double => {
            format!("double (mixed is not available with {why})")
        }
        _ => "double".to_string(),
    };
    println!(
        "            one pass {}, lagged viscous stress {}, precision {precision}",
        s.fused(),
        s.lagged_stress
    );
    let shifting = match (s.shifting, s.shifting_speed) {
        (None, _) => "off".to_string(),
        (Some(a), None) => format!("A = {a}, each particle's speed (Lind)"),
        (Some(a), Some(u)) => format!("A = {a}, the reference speed U = {u:.4e} m/s (Sun)"),
    };
    let transport = match s.transport {
        None => "off".to_string(),
        Some(t) => format!(
            "background pressure {:.4e} Pa, anti-clumping R = {}",
            t.background_pressure, t.anti_clumping
        ),
    };
    println!(
        "            shifting {shifting}, tensile instability control {}, transport velocity {transport}",
        s.tensile_control
    );
    println!(
        "time        end {} s, output every {} s, first dt {:.3e} s, about {} steps",
        c.time.end,
        c.time.output_interval,
        sim.dt,
        count(steps)
    );
    println!(
        "cost        about {:.2e} particle-steps, {} s at {rate:.0e} particle-steps/s",
        steps * n as f64,
        count(steps * n as f64 / rate)
    );
    ExitCode::SUCCESS
}

fn cmd_list(dir: &Path) -> ExitCode {
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) => {
            eprintln!("error: cannot list {}: {e}", dir.display());
            return ExitCode::from(2);
        }
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    for f in files {
        let line = match Case::load(&f, &[]) {
            Ok(l) => writeln!(out, "{:<28} {}", f.display(), l.case.description),
            Err(e) => writeln!(out, "{:<28} (invalid: {e})", f.display()),
        };
        // A reader that stops early (`sphfsi list | head`) is not an error.
        if line.is_err() {
            break;
        }
    }
    ExitCode::SUCCESS
}
