//! `sphfsi render`: PNG pictures (and a GIF) of a run's fluid frames, without ParaView.
//!
//! Reads only what a run's folder holds ([`frames`]): the frames `fluid.pvd` lists, so a
//! running or interrupted run renders as far as it got. Each particle is a disc of the
//! run's spacing coloured by one field on a range fixed over the whole rendering
//! ([`colormap`]), over the walls, with the bodies' outlines at their poses of
//! `bodies.csv`, a colour bar and the time ([`draw`]). Frames are drawn in parallel, a few
//! at a time, and written in order. docs/render.md has the options and the method.

pub mod colormap;
pub mod draw;
pub mod encode;
pub mod flow;
pub mod frames;
pub mod gif;
pub mod live;
pub mod text;

use colormap::{Colormap, Scale};
use draw::{Layout, View};
use frames::{FluidFile, FrameRef, Pose, Trajectories};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Why a folder cannot be rendered.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No `fluid.pvd`.
    #[error("{} is not a run's output folder: it has no fluid.pvd", dir.display())]
    NotARun {
        /// The folder.
        dir: PathBuf,
    },
    /// `fluid.pvd` lists no frame.
    #[error("{} lists no frame yet", path.display())]
    NoFrames {
        /// The `.pvd` file.
        path: PathBuf,
    },
    /// Neither `case.toml` nor `summary.json` gives the spacing.
    #[error("{}: neither case.toml nor summary.json gives the particle spacing dx", dir.display())]
    NoSpacing {
        /// The folder.
        dir: PathBuf,
    },
    /// A field name that is none of [`Field::ALL`].
    #[error("no field `{0}`; known: speed, vx, vy, pressure, density, temperature, id")]
    UnknownField(String),
    /// The run did not write the field.
    #[error("the run did not write `{field}` ({}{}); it wrote: {}", path.display(),
        if field == "temperature" { ", a case without [energy]" } else { "" }, written.join(", "))]
    MissingField {
        /// The field asked for.
        field: String,
        /// The frame without it.
        path: PathBuf,
        /// The arrays the frame has.
        written: Vec<String>,
    },
    /// A bad option value.
    #[error("{option} {value}: {why}")]
    BadOption {
        /// The option (`--size`).
        option: &'static str,
        /// Its value.
        value: String,
        /// What is wrong.
        why: &'static str,
    },
    /// A file that cannot be read.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A file that is not what a run writes.
    #[error("{}: {msg}", path.display())]
    BadFile {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        msg: String,
    },
    /// A picture that cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file or folder.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

impl RenderError {
    fn read(path: &Path, source: std::io::Error) -> Self {
        Self::Read {
            path: path.to_path_buf(),
            source,
        }
    }

    fn bad(path: &Path, msg: impl Into<String>) -> Self {
        Self::BadFile {
            path: path.to_path_buf(),
            msg: msg.into(),
        }
    }

    fn write(path: &Path, source: std::io::Error) -> Self {
        Self::Write {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// The field that colours the particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Field {
    /// |v| (m/s).
    Speed,
    /// Horizontal velocity (m/s).
    Vx,
    /// Vertical velocity (m/s).
    Vy,
    /// Pressure (Pa).
    Pressure,
    /// Density (kg/m³).
    Density,
    /// Temperature (the case's unit: °C in the shipped cases).
    Temperature,
    /// The particle's id (follows the material).
    Id,
}

impl Field {
    /// Every field.
    pub const ALL: [Field; 7] = [
        Field::Speed,
        Field::Vx,
        Field::Vy,
        Field::Pressure,
        Field::Density,
        Field::Temperature,
        Field::Id,
    ];

    /// The name on the command line.
    pub fn name(self) -> String {
        format!("{self:?}").to_lowercase()
    }

    /// Parses a name of [`Field::ALL`].
    pub fn parse(s: &str) -> Result<Self, RenderError> {
        Self::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| RenderError::UnknownField(s.to_string()))
    }

    /// The frame's array and component that hold it.
    pub fn array(self) -> (&'static str, usize) {
        match self {
            Field::Speed => ("speed", 0),
            Field::Vx => ("velocity", 0),
            Field::Vy => ("velocity", 1),
            Field::Pressure => ("pressure", 0),
            Field::Density => ("density", 0),
            Field::Temperature => ("temperature", 0),
            Field::Id => ("id", 0),
        }
    }

    /// The units, for the colour bar.
    pub fn units(self) -> &'static str {
        match self {
            Field::Speed | Field::Vx | Field::Vy => "m/s",
            Field::Pressure => "Pa",
            Field::Density => "kg/m³",
            Field::Temperature => "°C",
            Field::Id => "",
        }
    }

    /// Whether the sign matters (a diverging map, a range symmetric about zero).
    pub fn signed(self) -> bool {
        matches!(self, Field::Vx | Field::Vy)
    }

    /// The colour bar's caption, "pressure (Pa)".
    pub fn caption(self) -> String {
        match self.units() {
            "" => self.name(),
            u => format!("{} ({u})", self.name()),
        }
    }
}

/// What to render.
#[derive(Debug, Clone)]
pub struct Options {
    /// The field.
    pub field: Field,
    /// Every k-th frame of `fluid.pvd` (from the first).
    pub every: usize,
    /// Picture width and height (px).
    pub size: (u32, u32),
    /// The colour range; by default the field's extremes over the frames rendered.
    pub range: Option<(f64, f64)>,
    /// Also write the frames as one GIF.
    pub gif: bool,
    /// GIF frames per second.
    pub fps: f64,
    /// Output folder; by default `<dir>/render`.
    pub out: Option<PathBuf>,
    /// Velocity arrows over the particles.
    pub arrows: bool,
    /// Streamlines over the particles.
    pub streamlines: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            field: Field::Speed,
            every: 1,
            size: (1280, 720),
            range: None,
            gif: false,
            fps: 25.0,
            out: None,
            arrows: false,
            streamlines: false,
        }
    }
}

/// The largest side of a picture (px).
pub const MAX_SIDE: u32 = 16384;
/// The smallest side: room for the colour bar and the time.
pub const MIN_SIDE: u32 = 64;

/// Parses `--size WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32), RenderError> {
    let bad = |why| RenderError::BadOption {
        option: "--size",
        value: s.to_string(),
        why,
    };
    let (w, h) = crate::output::parse_pixels(s).map_err(bad)?;
    if !(MIN_SIDE..=MAX_SIDE).contains(&w) || !(MIN_SIDE..=MAX_SIDE).contains(&h) {
        return Err(bad("each side must be 64 to 16384 pixels"));
    }
    Ok((w, h))
}

/// Parses `--range LO,HI`.
pub fn parse_range(s: &str) -> Result<(f64, f64), RenderError> {
    let bad = |why| RenderError::BadOption {
        option: "--range",
        value: s.to_string(),
        why,
    };
    let (lo, hi) = s.split_once(',').ok_or(bad("expected LO,HI, e.g. 0,2.5"))?;
    let (lo, hi): (f64, f64) = match (lo.trim().parse(), hi.trim().parse()) {
        (Ok(lo), Ok(hi)) => (lo, hi),
        _ => return Err(bad("expected two numbers LO,HI")),
    };
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(bad("both ends must be finite"));
    }
    if lo >= hi {
        return Err(bad("LO must be less than HI"));
    }
    Ok((lo, hi))
}

impl Options {
    fn check(&self) -> Result<(), RenderError> {
        let bad = |option, value: String, why| RenderError::BadOption { option, value, why };
        let (w, h) = self.size;
        if !(MIN_SIDE..=MAX_SIDE).contains(&w) || !(MIN_SIDE..=MAX_SIDE).contains(&h) {
            return Err(bad(
                "--size",
                format!("{w}x{h}"),
                "each side must be 64 to 16384 pixels",
            ));
        }
        if let Some((lo, hi)) = self.range
            && !(lo < hi && lo.is_finite() && hi.is_finite())
        {
            return Err(bad(
                "--range",
                format!("{lo},{hi}"),
                "LO must be less than HI",
            ));
        }
        if self.every == 0 {
            return Err(bad("--every", "0".into(), "must be 1 or more"));
        }
        if !(self.fps > 0.0 && self.fps <= 100.0) {
            return Err(bad(
                "--fps",
                self.fps.to_string(),
                "must be above 0 and at most 100 (a GIF counts hundredths of a second)",
            ));
        }
        Ok(())
    }
}

/// What a rendering wrote, also saved as `render.json` beside the pictures (with the view,
/// a picture's pixel of a world point: `px = a + s x`, `py = b - s y`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Report {
    /// The field.
    pub field: Field,
    /// Its units.
    pub units: &'static str,
    /// The colour map.
    pub colormap: &'static str,
    /// The colour range.
    pub range: [f64; 2],
    /// World to pixels.
    pub view: View,
    /// The pictures, as (time, file name).
    pub frames: Vec<(f64, String)>,
    /// The GIF's file name.
    pub gif: Option<String>,
    /// The output folder.
    #[serde(skip)]
    pub out: PathBuf,
}

/// The share of a frame's particles left out at each end of the automatic range: a few
/// splash droplets, much faster than the flow (or a few particles squeezed at an impact),
/// would otherwise set the top of the scale and leave the rest of the picture in its
/// bottom colours.
pub const RANGE_TAIL: f64 = 0.005;

/// The field's range over `frames`, read in parallel (NaN left out): the lowest and the
/// highest over the frames of each frame's [`RANGE_TAIL`] and `1 − RANGE_TAIL` quantiles
/// (its extremes for `id`, a label, or a frame of under 200 particles).
fn extremes(frames: &[FrameRef], field: Field) -> Result<(f64, f64), RenderError> {
    frames
        .par_iter()
        .map(|f| {
            let mut v = Vec::new();
            FluidFile::open(&f.path)?.field(field, &mut v)?;
            v.retain(|x| x.is_finite());
            let tail = if field == Field::Id { 0.0 } else { RANGE_TAIL };
            Ok(quantiles(&mut v, tail))
        })
        .try_reduce(
            || (f64::INFINITY, f64::NEG_INFINITY),
            |a, b| Ok((a.0.min(b.0), a.1.max(b.1))),
        )
}

/// The `tail` and `1 − tail` quantiles of `v` (reordering it); its extremes under 200
/// values, where a quantile would cut whole particles of a small frame.
fn quantiles(v: &mut [f32], tail: f64) -> (f64, f64) {
    let n = v.len();
    if n == 0 {
        return (f64::INFINITY, f64::NEG_INFINITY);
    }
    let cut = if n < 200 {
        0
    } else {
        (tail * n as f64) as usize
    };
    let (lo, hi) = (cut, n - 1 - cut);
    let lo_v = *v.select_nth_unstable_by(lo, f32::total_cmp).1;
    let hi_v = *v.select_nth_unstable_by(hi, f32::total_cmp).1;
    (lo_v as f64, hi_v as f64)
}

/// The automatic range: the extremes, symmetric about zero for a signed field, widened
/// when they are one value.
fn auto_range(field: Field, (lo, hi): (f64, f64)) -> (f64, f64) {
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return (0.0, 1.0);
    }
    let (lo, hi) = if field.signed() {
        let m = lo.abs().max(hi.abs());
        (-m, m)
    } else {
        (lo, hi)
    };
    if lo < hi {
        return (lo, hi);
    }
    if lo == 0.0 {
        return if field.signed() {
            (-1.0, 1.0)
        } else {
            (0.0, 1.0)
        };
    }
    let d = 0.01 * lo.abs();
    (lo - d, hi + d)
}

/// Where the colour range comes from.
enum RangeSource<'a> {
    /// Given (`--range`).
    Given((f64, f64)),
    /// The field's extremes over these frames.
    Frames(&'a [FrameRef]),
    /// The run's physical scales and its first frame, before the other frames exist.
    Physics(&'a live::Scales),
}

/// Everything a frame's picture needs that is the same for all frames.
struct Scene {
    background: tiny_skia::Pixmap,
    layout: Layout,
    view: View,
    scale: Scale,
    radius: f32,
    dx: f64,
    bodies: Vec<(String, crate::case::BodyShape)>,
    field: Field,
    flow: Option<Flow>,
}

/// How the flow is drawn over the particles: velocity arrows and streamlines from the
/// velocity on a grid ([`flow::VelocityGrid`]) over the box of frame 0's particles.
struct Flow {
    kernel: crate::kernel::KernelKind,
    h: f64,
    lo: crate::math::Vec2,
    hi: crate::math::Vec2,
    /// Arrows' spacing (m), if drawn.
    arrows: Option<f64>,
    /// Streamlines' separation (m), if drawn.
    streamlines: Option<f64>,
    /// The speed of an arrow as long as the spacing (m/s).
    speed: f64,
}

/// Arrows' spacing and streamlines' separation in pixels: far enough apart to read each.
const ARROW_SPACING_PX: f64 = 28.0;
const STREAMLINE_SEPARATION_PX: f64 = 22.0;
/// The speed drawn as an arrow one spacing long, as a fraction of the flow's top speed: a
/// flow's bulk moves at a fraction of its fastest (a cavity's lid, a surge's tip), which
/// arrows scaled to the top would draw as dots.
const ARROW_SPEED_FRACTION: f64 = 0.5;
/// The longest arrow, in spacings: a splash much faster than the flow's scale would cross
/// its neighbours.
const LONGEST_ARROW: f64 = 1.5;

/// What to draw of the flow, and the speed that scales its arrows.
#[derive(Debug, Clone, Copy, Default)]
struct FlowAsk {
    arrows: bool,
    streamlines: bool,
    speed: f64,
}

impl Scene {
    /// The scene of the run in `dir`, its view fitted to the frame `first` (frame 0) and
    /// the boundary.
    fn new(
        dir: &Path,
        first: &Path,
        field: Field,
        (w, h): (u32, u32),
        range: RangeSource<'_>,
        ask: FlowAsk,
    ) -> Result<Self, RenderError> {
        let info = frames::case_info(dir)?;
        let mut file = FluidFile::open(first)?;
        let (name, _) = field.array();
        if !file.has(name) {
            return Err(RenderError::MissingField {
                field: field.name(),
                path: first.to_path_buf(),
                written: file.names().map(str::to_string).collect(),
            });
        }
        let mut start = Vec::new();
        file.positions(&mut start)?;
        let boundary = frames::boundary(dir, info.walls)?;
        let (lo, hi) = match range {
            RangeSource::Given(r) => r,
            RangeSource::Frames(frames) => auto_range(field, extremes(frames, field)?),
            RangeSource::Physics(scales) => {
                let mut v = Vec::new();
                file.field(field, &mut v)?;
                scales.range(field, &v)
            }
        };
        let map = if field.signed() {
            Colormap::blue_red()
        } else {
            Colormap::viridis()
        };
        let scale = Scale { map, lo, hi };
        let caption = field.caption();
        let layout = Layout::new(h, &caption, &draw::tick_labels(lo, hi));
        let plot_w = (w as f64 - layout.strip as f64).max(w as f64 / 2.0);
        let view = View::fit(
            start.iter().chain(&boundary.all).copied(),
            info.dx,
            plot_w,
            h as f64,
        );
        // At least 1.4 px across: a smaller disc would be faded towards the background and
        // show the colour map's colours wrong.
        let radius = ((0.5 * info.dx * view.s) as f32).max(0.7);
        let wall_radius = (0.3 * info.dx * view.s).max(0.7) as f32;
        let walls = draw::Dots {
            points: &boundary.walls,
            radius: wall_radius,
        };
        let background = draw::background(w, h, layout, &view, walls, &scale, &caption)
            .expect("the size is checked");
        let flow = (ask.arrows || ask.streamlines)
            .then(|| {
                let kernel = info.kernel.ok_or(RenderError::BadFile {
                    path: dir.join("case.toml"),
                    msg: "arrows and streamlines need the case's kernel and smoothing length, and this case.toml does not load".into(),
                })?;
                let (lo, hi) = start.iter().fold(
                    (
                        crate::math::Vec2::repeat(f64::INFINITY),
                        crate::math::Vec2::repeat(f64::NEG_INFINITY),
                    ),
                    |(lo, hi), p| {
                        let p = crate::math::Vec2::new(p[0] as f64, p[1] as f64);
                        (lo.inf(&p), hi.sup(&p))
                    },
                );
                Ok::<_, RenderError>(Flow {
                    kernel,
                    h: info.h_factor * info.dx,
                    lo,
                    hi,
                    arrows: ask.arrows.then(|| ARROW_SPACING_PX / view.s),
                    streamlines: ask.streamlines.then(|| STREAMLINE_SEPARATION_PX / view.s),
                    speed: ask.speed,
                })
            })
            .transpose()?;
        Ok(Self {
            background,
            layout,
            view,
            scale,
            radius,
            dx: info.dx,
            bodies: info.bodies,
            field,
            flow,
        })
    }

    /// Draws the arrows and streamlines of the frame `file` over `pix`.
    fn draw_flow(
        &self,
        flow: &Flow,
        file: &mut FluidFile,
        pos: &[[f32; 2]],
        pix: &mut tiny_skia::Pixmap,
    ) -> Result<(), RenderError> {
        let (mut vel, mut mass, mut rho) = (Vec::new(), Vec::new(), Vec::new());
        file.velocities(&mut vel)?;
        file.component("mass", 0, &mut mass)?;
        file.component("density", 0, &mut rho)?;
        let particles = flow::Particles {
            pos,
            vel: &vel,
            mass: &mass,
            rho: &rho,
        };
        let kernel = (flow.kernel, flow.h, self.dx);
        let width = (0.1 * self.layout.font).max(1.4);
        if let Some(sep) = flow.streamlines {
            // Nodes at most a spacing apart, and at least a few pixels.
            let step = self.dx.max(5.0 / self.view.s).min(0.5 * sep);
            let grid = flow::VelocityGrid::new(&particles, kernel, flow.lo, flow.hi, step);
            let lines = grid.streamlines(sep);
            draw::polylines(pix, &self.view, lines.iter().map(Vec::as_slice), width);
        }
        if let Some(spacing) = flow.arrows {
            let grid = flow::VelocityGrid::new(&particles, kernel, flow.lo, flow.hi, spacing);
            let speed = ARROW_SPEED_FRACTION
                * if flow.speed > 0.0 {
                    flow.speed
                } else {
                    grid.max_speed()
                };
            let arrows: Vec<_> = grid
                .nodes()
                .filter_map(|(x, v)| {
                    let v = v?;
                    let len = (v.norm() / speed).min(LONGEST_ARROW);
                    (speed > 0.0 && len > 0.05).then(|| (x, v.normalize() * (0.9 * len * spacing)))
                })
                .collect();
            draw::arrows(pix, &self.view, &arrows, width);
        }
        Ok(())
    }

    /// The picture of `frame`, with each body at `pose(name)`.
    fn draw(
        &self,
        frame: &FrameRef,
        pose: impl Fn(&str) -> Option<Pose>,
    ) -> Result<tiny_skia::Pixmap, RenderError> {
        let mut pix = self.background.clone();
        self.draw_into(frame, pose, &mut pix)?;
        Ok(pix)
    }

    /// [`Scene::draw`] into `pix`, a picture of the scene's size.
    fn draw_into(
        &self,
        frame: &FrameRef,
        pose: impl Fn(&str) -> Option<Pose>,
        pix: &mut tiny_skia::Pixmap,
    ) -> Result<(), RenderError> {
        let mut file = FluidFile::open(&frame.path)?;
        let (mut pos, mut val) = (
            Vec::with_capacity(file.len()),
            Vec::with_capacity(file.len()),
        );
        file.positions(&mut pos)?;
        file.field(self.field, &mut val)?;
        pix.data_mut().copy_from_slice(self.background.data());
        for (&p, &v) in pos.iter().zip(&val) {
            let (x, y) = self.view.px(p);
            draw::disc(pix, x, y, self.radius, self.scale.colour(v));
        }
        if let Some(flow) = &self.flow {
            self.draw_flow(flow, &mut file, &pos, pix)?;
        }
        let width = (0.15 * self.layout.font).max(2.0);
        for (name, shape) in &self.bodies {
            if let Some(p) = pose(name) {
                draw::body(pix, &self.view, shape, p, self.dx, width);
            }
        }
        draw::time(pix, self.layout, frame.time);
        Ok(())
    }

    /// What was rendered into `out`, saved there as `render.json`.
    fn report(
        &self,
        out: &Path,
        frames: Vec<(f64, String)>,
        gif: Option<String>,
    ) -> Result<Report, RenderError> {
        let report = Report {
            field: self.field,
            units: self.field.units(),
            colormap: self.scale.map.name,
            range: [self.scale.lo, self.scale.hi],
            view: self.view,
            frames,
            gif,
            out: out.to_path_buf(),
        };
        let json = out.join("render.json");
        let text = serde_json::to_string_pretty(&report).expect("the report serialises");
        std::fs::write(&json, text).map_err(|e| RenderError::write(&json, e))?;
        Ok(report)
    }
}

/// Writes `pix` as the PNG `path`, under a temporary name first so that a picture is
/// either whole or absent.
fn write_png(pix: &tiny_skia::Pixmap, path: &Path) -> Result<(), RenderError> {
    write_png_with(pix, path, &mut encode::Buffers::default())
}

/// [`write_png`] with the encoding's buffers `b`.
fn write_png_with(
    pix: &tiny_skia::Pixmap,
    path: &Path,
    b: &mut encode::Buffers,
) -> Result<(), RenderError> {
    encode::png_into(pix, b).map_err(|e| RenderError::write(path, std::io::Error::other(e)))?;
    let tmp = path.with_extension("png.tmp");
    std::fs::write(&tmp, &b.file)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            RenderError::write(path, e)
        })
}

/// Renders the run in `dir` as `opts` asks.
pub fn render(dir: &Path, opts: &Options) -> Result<Report, RenderError> {
    opts.check()?;
    let all = frames::list_frames(dir)?;
    let chosen: Vec<FrameRef> = all.iter().step_by(opts.every).cloned().collect();
    let range = match opts.range {
        Some(r) => RangeSource::Given(r),
        None => RangeSource::Frames(&chosen),
    };
    let ask = FlowAsk {
        arrows: opts.arrows,
        streamlines: opts.streamlines,
        // The arrows' scale: the fastest particle of the frames rendered.
        speed: if opts.arrows {
            extremes(&chosen, Field::Speed)?.1
        } else {
            0.0
        },
    };
    let scene = Scene::new(dir, &all[0].path, opts.field, opts.size, range, ask)?;
    let trajectories = Trajectories::read(dir)?;
    let out = opts.out.clone().unwrap_or_else(|| dir.join("render"));
    std::fs::create_dir_all(&out).map_err(|e| RenderError::write(&out, e))?;
    let (w, h) = opts.size;
    let gif_name = format!("{}.gif", opts.field.name());
    let mut gif = if opts.gif {
        Some(gif::GifWriter::create(&out.join(&gif_name), w, h)?)
    } else {
        None
    };
    let delay = (100.0 / opts.fps).round().max(1.0) as u16;
    // A few frames per worker at a time: in parallel, and written in order without holding
    // every picture.
    let batch = 2 * rayon::current_num_threads();
    let mut written = Vec::with_capacity(chosen.len());
    for group in chosen.chunks(batch) {
        let gif_frames = group
            .par_iter()
            .map(|f| {
                let pix = scene.draw(f, |name| trajectories.pose(name, f.time))?;
                write_png(&pix, &out.join(format!("{}.png", f.stem())))?;
                Ok(gif.is_some().then(|| gif::frame(&pix, delay)))
            })
            .collect::<Result<Vec<_>, RenderError>>()?;
        for (f, g) in group.iter().zip(gif_frames) {
            written.push((f.time, format!("{}.png", f.stem())));
            if let (Some(writer), Some(g)) = (gif.as_mut(), g) {
                writer.push(&g)?;
            }
        }
    }
    if let Some(g) = gif {
        g.finish()?;
    }
    scene.report(&out, written, opts.gif.then_some(gif_name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_are_parsed_and_checked() {
        assert_eq!(parse_size("1280x720").unwrap(), (1280, 720));
        assert!(parse_size("0x720").is_err());
        assert!(parse_size("20000x720").is_err());
        assert!(parse_size("big").is_err());
        assert_eq!(parse_range("-1,2.5").unwrap(), (-1.0, 2.5));
        assert!(parse_range("2,1").is_err());
        assert!(parse_range("1,1").is_err());
        assert_eq!(Field::parse("vx").unwrap(), Field::Vx);
        assert!(Field::parse("vorticity").is_err());
        let o = Options {
            every: 0,
            ..Options::default()
        };
        assert!(o.check().is_err());
    }

    #[test]
    fn quantiles_leave_out_a_few_particles_at_each_end() {
        let mut v: Vec<f32> = (0..1000).map(|k| k as f32).collect();
        v[999] = 1e6; // a splash droplet
        assert_eq!(quantiles(&mut v, 0.005), (5.0, 994.0));
        let mut small = vec![3.0, -1.0, 7.0];
        assert_eq!(quantiles(&mut small, 0.005), (-1.0, 7.0));
        assert_eq!(
            quantiles(&mut [], 0.005),
            (f64::INFINITY, f64::NEG_INFINITY)
        );
    }

    #[test]
    fn automatic_ranges() {
        assert_eq!(auto_range(Field::Vx, (-1.0, 3.0)), (-3.0, 3.0));
        assert_eq!(auto_range(Field::Pressure, (2.0, 3.0)), (2.0, 3.0));
        assert_eq!(auto_range(Field::Vx, (0.0, 0.0)), (-1.0, 1.0));
        assert_eq!(auto_range(Field::Speed, (0.0, 0.0)), (0.0, 1.0));
        assert_eq!(auto_range(Field::Temperature, (20.0, 20.0)), (19.8, 20.2));
        assert_eq!(
            auto_range(Field::Speed, (f64::INFINITY, f64::NEG_INFINITY)),
            (0.0, 1.0)
        );
    }
}
