//! The command line's grammar (clap): the commands, their arguments and help.

use super::exit_codes;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser)]
#[command(name = "sphfsi", version, about = "2D weakly compressible SPH with repulsive walls and rapier rigid bodies", after_help = exit_codes::RUN)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// How a simulating command runs.
#[derive(clap::Args)]
pub struct HowToRun {
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads [default: all cores].
    #[arg(long)]
    pub threads: Option<usize>,
}

/// Pictures drawn while the run goes (see `sphfsi render`).
#[derive(clap::Args)]
pub struct LiveRender {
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
    pub fn options(&self) -> Result<Option<sphfsi::render::Options>, sphfsi::render::RenderError> {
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
pub enum Command {
    /// Run a case and write its results (ParaView series, CSV, summary).
    #[command(after_help = exit_codes::RUN)]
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
    #[command(after_help = exit_codes::RUN)]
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
    #[command(after_help = exit_codes::RUN)]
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
    #[command(after_help = exit_codes::VALIDATE)]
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
    #[command(after_help = exit_codes::SWEEP)]
    Sweep(super::sweep::Args),
    /// Draw a run's fluid frames as PNG pictures (and a GIF) without ParaView: particles
    /// coloured by a field, the walls, the bodies' outlines, a colour bar and the time.
    #[command(after_help = exit_codes::RENDER)]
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
    #[command(after_help = exit_codes::PLOT)]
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
        /// Read walls.csv's rows of this wall (the fluid's force and moment on it).
        #[arg(long, value_name = "NAME")]
        wall: Option<String>,
        /// Read probes/NAME.csv at one output time (with --at) or one point (with --point).
        #[arg(long, value_name = "NAME")]
        probe: Option<String>,
        /// The probe's output time nearest T (s).
        #[arg(long, value_name = "T", allow_hyphen_values = true)]
        at: Option<f64>,
        /// The probe's point nearest the distance S along its line (m): a time series.
        #[arg(long, value_name = "S", allow_hyphen_values = true)]
        point: Option<f64>,
        /// Read gauges.csv: the columns are gauge names (the elevation, m), drawn with the
        /// case's wave theory where it has a wavemaker.
        #[arg(long)]
        gauges: bool,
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
