//! `sphfsi plot`: columns of a run's CSV output drawn as one PNG line plot, with labelled
//! axes and units, and the case's reference data overlaid where it has one.
//!
//! Reads only the run's folder: `case.toml` (the case's name and parameters, for the
//! reference) and one of `timeseries.csv`, `bodies.csv` (one body's rows) or
//! `probes/<name>.csv` (the rows of one output time) ([`source`]). Each column is a curve
//! against the `--vs` column, on one y axis of one unit ([`units`]); the references are in
//! [`reference`]; the drawing is [`crate::output::plot`]'s. Beside the PNG a JSON file lists
//! the curves and their points. docs/plot.md has the options and the method.

pub mod reference;
pub mod source;
pub mod units;

use crate::case::Case;
use crate::output::command_error::CommandError;
use crate::output::plot::{Plot, Series, axis_label, png_bytes};
use serde::Serialize;
use source::{Source, Table};
use std::path::{Path, PathBuf};

/// Each side of the picture, in pixels: below these the axes' labels do not fit.
pub const MIN_SIZE: (u32, u32) = (240, 160);
/// Each side of the picture at most, in pixels.
pub const MAX_SIDE: u32 = 16384;

/// Why a run's columns cannot be plotted.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// No `case.toml`.
    #[error("{} is not a run's output folder: it has no case.toml", dir.display())]
    NotARun {
        /// The folder.
        dir: PathBuf,
    },
    /// A column the file does not have.
    #[error("no column `{column}` in {file}; known: {}", known.join(", "))]
    UnknownColumn {
        /// The column asked for.
        column: String,
        /// The file (relative to the run's folder).
        file: String,
        /// Its columns.
        known: Vec<String>,
    },
    /// A body the case does not have.
    #[error("the case has no body `{name}`; {}", known_list("bodies", known))]
    UnknownBody {
        /// The body asked for.
        name: String,
        /// The case's bodies.
        known: Vec<String>,
    },
    /// A probe the case does not have.
    #[error("the case has no probe `{name}`; {}", known_list("probes", known))]
    UnknownProbe {
        /// The probe asked for.
        name: String,
        /// The case's probes.
        known: Vec<String>,
    },
    /// `--probe` without `--at`.
    #[error(
        "--probe {0} needs --at T (the output time whose profile to plot) or --point S (the \
         point whose time series to plot)"
    )]
    ProbeWithoutAt(String),
    /// `--at` and `--point` together.
    #[error("--at draws a probe's profile at one time, --point one point's time series; give one")]
    AtAndPoint,
    /// A wall the case does not have.
    #[error("the case has no wall `{name}`; {}", known_list("walls", known))]
    UnknownWall {
        /// The wall asked for.
        name: String,
        /// The case's walls.
        known: Vec<String>,
    },
    /// `--at` without `--probe`.
    #[error("--at and --point pick a probe's rows; give --probe NAME with them")]
    AtWithoutProbe,
    /// Two of `--body`, `--wall`, `--probe` and `--gauges` together.
    #[error("--body, --wall, --probe and --gauges read different files; give one of them")]
    BodyAndProbe,
    /// `--at` outside the probe file's times.
    #[error("--at {at}: {} has output times from {first} s to {last} s", path.display())]
    AtOutside {
        /// The time asked for.
        at: f64,
        /// The probe's file.
        path: PathBuf,
        /// Its first output time.
        first: f64,
        /// Its last output time.
        last: f64,
    },
    /// Columns of different units asked for on one axis.
    #[error("the columns have different units ({}); one y axis has one unit: plot them separately",
        columns.iter().map(|(c, u)| format!("{c}: {}", if u.is_empty() { "none" } else { u })).collect::<Vec<_>>().join(", "))]
    MixedUnits {
        /// Each column and its units.
        columns: Vec<(String, String)>,
    },
    /// A bad option, an unreadable or malformed file, a plot that cannot be written.
    #[error(transparent)]
    Common(#[from] CommandError),
}

fn known_list(what: &str, known: &[String]) -> String {
    if known.is_empty() {
        format!("it has no {what}")
    } else {
        format!("known: {}", known.join(", "))
    }
}

impl PlotError {
    fn read(path: &Path, source: std::io::Error) -> Self {
        CommandError::read(path, source).into()
    }

    fn bad(path: &Path, msg: impl Into<String>) -> Self {
        CommandError::bad(path, msg).into()
    }

    fn write(path: &Path, msg: impl std::fmt::Display) -> Self {
        CommandError::write(path, std::io::Error::other(msg.to_string())).into()
    }

    fn bad_option(option: &'static str, value: impl Into<String>, why: &'static str) -> Self {
        CommandError::bad_option(option, value, why).into()
    }

    /// An output error of the writer the runs use, which names its file itself.
    fn output(e: crate::RunError) -> Self {
        match e {
            crate::RunError::Output { path, message } => Self::write(&path, message),
            e => Self::write(&PathBuf::new(), e),
        }
    }
}

/// What to plot.
#[derive(Debug, Clone)]
pub struct Options {
    /// The columns drawn, one curve each.
    pub columns: Vec<String>,
    /// The column along x [default: `s` for a probe, `time` otherwise].
    pub vs: Option<String>,
    /// `bodies.csv`'s rows of this body.
    pub body: Option<String>,
    /// `walls.csv`'s rows of this wall.
    pub wall: Option<String>,
    /// This probe's file.
    pub probe: Option<String>,
    /// The probe's output time nearest this (s).
    pub at: Option<f64>,
    /// The probe's point nearest this distance along its line (m).
    pub point: Option<f64>,
    /// `gauges.csv`: the columns are gauge names.
    pub gauges: bool,
    /// The PNG [default: `DIR/plots/<name>.png`].
    pub out: Option<PathBuf>,
    /// Picture size in pixels.
    pub size: (u32, u32),
    /// Overlay the case's reference data, if it has any.
    pub reference: bool,
}

/// What was plotted.
#[derive(Debug, Clone, Serialize)]
pub struct Plotted {
    /// The PNG.
    pub png: PathBuf,
    /// The JSON file beside it.
    pub json: PathBuf,
    /// The case's name.
    pub case: String,
    /// The file read, relative to the run's folder.
    pub file: String,
    /// The probe's output time plotted (s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// The picture's size in pixels.
    pub size: (u32, u32),
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// The curves, the run's first.
    pub series: Vec<SeriesInfo>,
    /// Why the case's reference is not drawn, when it has one that does not fit the run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_note: Option<String>,
}

/// One axis: its columns, units and label.
#[derive(Debug, Clone, Serialize)]
pub struct Axis {
    /// The columns on it.
    pub columns: Vec<String>,
    /// Their units (`""`: none).
    pub units: String,
    /// The label drawn.
    pub label: String,
}

/// One curve of the plot.
#[derive(Debug, Clone, Serialize)]
pub struct SeriesInfo {
    /// Legend text.
    pub label: String,
    /// `run` (the run's column) or `reference`.
    pub kind: &'static str,
    /// The column drawn (along y).
    pub column: String,
    /// Points `[x, y]` (`null` where a probe's point is outside the water).
    pub points: Vec<(f64, f64)>,
}

/// Parses `--size WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32), PlotError> {
    let bad = |why| PlotError::bad_option("--size", s, why);
    let (w, h) = crate::output::parse_pixels(s).map_err(bad)?;
    if !(MIN_SIZE.0..=MAX_SIDE).contains(&w) || !(MIN_SIZE.1..=MAX_SIDE).contains(&h) {
        return Err(bad(
            "the width must be 240 to 16384 pixels and the height 160 to 16384",
        ));
    }
    Ok((w, h))
}

/// Plots the columns of the run in `dir` as `opts` says: the PNG and its JSON file are
/// written only once every input is checked and the picture is drawn.
pub fn plot(dir: &Path, opts: &Options) -> Result<Plotted, PlotError> {
    let case = read_case(dir)?;
    let source = source_of(opts)?;
    check_size(opts.size)?;
    check_out(opts.out.as_deref())?;
    if opts.columns.is_empty() {
        return Err(PlotError::bad_option(
            "COLUMN",
            "",
            "give at least one column to plot",
        ));
    }
    let table = source::read(dir, &case, &source)?;
    let vs = opts.vs.clone().unwrap_or(source.default_vs().to_string());
    for c in opts.columns.iter().chain(std::iter::once(&vs)) {
        if !table.columns.contains(c) {
            return Err(PlotError::UnknownColumn {
                column: c.clone(),
                file: source.file(),
                known: table.columns.clone(),
            });
        }
    }
    let y_units = match source {
        // Every column of gauges.csv but the time is an elevation.
        Source::Gauges => "m",
        _ => one_unit(&opts.columns)?,
    };
    let x_units = units::units(&vs).unwrap_or_default();
    let (mut series, mut info) = run_series(&table, &vs, &opts.columns);
    let mut note = None;
    if opts.reference {
        match reference::references(&case, &source, table.time) {
            Ok(refs) => {
                let (s, i) = reference_series(&refs, &vs, &opts.columns);
                series.extend(s);
                info.extend(i);
            }
            Err(why) => note = Some(why),
        }
    }
    let stem = stem(&source, &vs, &opts.columns, table.time);
    let png = opts
        .out
        .clone()
        .unwrap_or_else(|| dir.join("plots").join(format!("{stem}.png")));
    let x = Axis {
        columns: vec![vs.clone()],
        units: x_units.into(),
        label: axis_label(&vs, x_units),
    };
    let y = Axis {
        columns: opts.columns.clone(),
        units: y_units.into(),
        label: axis_label(&opts.columns.join(", "), y_units),
    };
    let plot = Plot {
        stem,
        title: title(&case, &source, &vs, &opts.columns, table.time),
        x_label: x.label.clone(),
        y_label: y.label.clone(),
        series,
    };
    let bytes = png_bytes(&plot, opts.size).map_err(|e| PlotError::write(&png, e))?;
    let plotted = Plotted {
        json: png.with_extension("json"),
        png,
        case: case.name.clone(),
        file: source.file(),
        time: table.time,
        size: opts.size,
        x,
        y,
        series: info,
        reference_note: note,
    };
    write(&plotted, &bytes)?;
    Ok(plotted)
}

/// The rows the options select.
fn source_of(opts: &Options) -> Result<Source, PlotError> {
    if opts.gauges {
        return match (&opts.body, &opts.probe, opts.at) {
            (None, None, None) => Ok(Source::Gauges),
            (_, _, Some(_)) if opts.probe.is_none() => Err(PlotError::AtWithoutProbe),
            _ => Err(PlotError::BodyAndProbe),
        };
    }
    if let Some(w) = &opts.wall {
        return match (&opts.body, &opts.probe, opts.at.or(opts.point)) {
            (None, None, None) => Ok(Source::Wall(w.clone())),
            _ => Err(PlotError::BodyAndProbe),
        };
    }
    match (&opts.body, &opts.probe, opts.at, opts.point) {
        (Some(_), Some(_), _, _) => Err(PlotError::BodyAndProbe),
        (_, Some(_), Some(_), Some(_)) => Err(PlotError::AtAndPoint),
        (_, Some(p), None, None) => Err(PlotError::ProbeWithoutAt(p.clone())),
        (_, None, Some(_), _) | (_, None, _, Some(_)) => Err(PlotError::AtWithoutProbe),
        (Some(b), None, None, None) => Ok(Source::Body(b.clone())),
        (None, Some(p), Some(at), None) => Ok(Source::Probe {
            name: p.clone(),
            at,
        }),
        (None, Some(p), None, Some(s)) => Ok(Source::ProbePoint { name: p.clone(), s }),
        (None, None, None, None) => Ok(Source::Timeseries),
    }
}

/// `--out` names a PNG: the JSON file goes beside it under the same stem.
fn check_out(out: Option<&Path>) -> Result<(), PlotError> {
    match out {
        Some(p) if p.extension().is_none_or(|e| !e.eq_ignore_ascii_case("png")) => {
            Err(PlotError::bad_option(
                "--out",
                p.display().to_string(),
                "the plot is a PNG: give a file name ending in .png",
            ))
        }
        _ => Ok(()),
    }
}

/// The curves of `refs` for the plotted `columns` against `vs`, those a reference has.
fn reference_series(
    refs: &[reference::Reference],
    vs: &str,
    columns: &[String],
) -> (Vec<Series>, Vec<SeriesInfo>) {
    let mut out = (Vec::new(), Vec::new());
    for r in refs {
        for c in columns {
            if let Some(points) = r.points(vs, c) {
                out.1.push(SeriesInfo {
                    label: r.label.clone(),
                    kind: "reference",
                    column: c.clone(),
                    points: points.clone(),
                });
                out.0.push(Series {
                    label: r.label.clone(),
                    points,
                    markers: r.markers,
                });
            }
        }
    }
    out
}

/// The run's resolved case.
fn read_case(dir: &Path) -> Result<Case, PlotError> {
    let path = dir.join("case.toml");
    if !path.is_file() {
        return Err(PlotError::NotARun {
            dir: dir.to_path_buf(),
        });
    }
    let text = std::fs::read_to_string(&path).map_err(|e| PlotError::read(&path, e))?;
    toml::from_str(&text).map_err(|e: toml::de::Error| PlotError::bad(&path, e.message()))
}

fn check_size((w, h): (u32, u32)) -> Result<(), PlotError> {
    parse_size(&format!("{w}x{h}")).map(|_| ())
}

/// The units shared by `columns`, or the error naming each one's.
fn one_unit(columns: &[String]) -> Result<&'static str, PlotError> {
    let units: Vec<&'static str> = columns
        .iter()
        .map(|c| units::units(c).unwrap_or_default())
        .collect();
    if units.iter().all(|u| *u == units[0]) {
        Ok(units[0])
    } else {
        Err(PlotError::MixedUnits {
            columns: columns
                .iter()
                .zip(&units)
                .map(|(c, u)| (c.clone(), u.to_string()))
                .collect(),
        })
    }
}

/// The run's curves: each column against `vs`.
fn run_series(table: &Table, vs: &str, columns: &[String]) -> (Vec<Series>, Vec<SeriesInfo>) {
    let x = table.column(vs);
    columns
        .iter()
        .map(|c| {
            let points: Vec<(f64, f64)> = x.iter().copied().zip(table.column(c)).collect();
            let series = Series {
                label: c.clone(),
                points: points.clone(),
                markers: false,
            };
            let info = SeriesInfo {
                label: c.clone(),
                kind: "run",
                column: c.clone(),
                points,
            };
            (series, info)
        })
        .unzip()
}

/// The default file name: the body or probe, the columns, the x column when it is not the
/// default, the probe's time: `front_x`, `box_y_vs_x`, `u_vertical_centreline_u_t30`.
fn stem(source: &Source, vs: &str, columns: &[String], time: Option<f64>) -> String {
    let mut parts = Vec::new();
    match source {
        Source::Timeseries => {}
        Source::Gauges => parts.push("gauges".into()),
        Source::Body(b) | Source::Wall(b) => parts.push(b.clone()),
        Source::Probe { name, .. } => parts.push(name.clone()),
        Source::ProbePoint { name, s } => parts.push(format!("{name}_s{s}")),
    }
    parts.extend(columns.iter().cloned());
    if vs != source.default_vs() {
        parts.push(format!("vs_{vs}"));
    }
    if let Some(t) = time {
        parts.push(format!("t{t}"));
    }
    // A quoted TOML key may hold any character; a file name keeps to a portable few.
    parts
        .join("_")
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "_-.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn title(case: &Case, source: &Source, vs: &str, columns: &[String], time: Option<f64>) -> String {
    let what = format!("{} against {vs}", columns.join(", "));
    match source {
        Source::Timeseries => format!("{}: {what}", case.name),
        Source::Gauges => format!("{}: surface elevation at gauges {what}", case.name),
        Source::Body(b) => format!("{}, body {b}: {what}", case.name),
        Source::Wall(w) => format!("{}, wall {w}: {what}", case.name),
        Source::ProbePoint { name, s } => {
            format!("{}, probe {name} at s = {s} m: {what}", case.name)
        }
        Source::Probe { name, .. } => format!(
            "{}, probe {name} at t = {} s: {what}",
            case.name,
            time.unwrap_or(f64::NAN)
        ),
    }
}

/// Writes the PNG, then the JSON file; a JSON file that cannot be written takes the PNG
/// with it, so a failed plot leaves nothing.
fn write(plotted: &Plotted, png: &[u8]) -> Result<(), PlotError> {
    if let Some(parent) = plotted.png.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| PlotError::write(parent, e))?;
    }
    let json =
        serde_json::to_string_pretty(plotted).map_err(|e| PlotError::write(&plotted.json, e))?;
    crate::output::write_atomic(&plotted.png, png).map_err(PlotError::output)?;
    if let Err(e) = crate::output::write_atomic(&plotted.json, json.as_bytes()) {
        let _ = std::fs::remove_file(&plotted.png);
        return Err(PlotError::output(e));
    }
    Ok(())
}
