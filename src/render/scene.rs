//! What every picture of a rendering shares (the view, the walls drawn once, the colour
//! scale, the bodies, the flow's grid), the drawing of one frame over it, and writing it.

use super::colormap::{Colormap, Scale};
use super::draw::{Layout, View};
use super::error::RenderError;
use super::frames::{FluidFile, FrameRef};
use super::options::{Field, Report};
use super::range::{auto_range, extremes};
use super::run_files::{self, Pose};
use super::{draw, encode, flow, scales};
use std::path::Path;

/// Where the colour range comes from.
pub(crate) enum RangeSource<'a> {
    /// Given (`--range`).
    Given((f64, f64)),
    /// The field's extremes over these frames.
    Frames(&'a [FrameRef]),
    /// The run's physical scales and its first frame, before the other frames exist.
    Physics(&'a scales::Scales),
}

/// Everything a frame's picture needs that is the same for all frames.
pub(crate) struct Scene {
    pub(crate) background: tiny_skia::Pixmap,
    layout: Layout,
    view: View,
    scale: Scale,
    radius: f32,
    dx: f64,
    bodies: Vec<(String, crate::case::BodyShape)>,
    /// When walls move: the run's folder, the number of walls and the dots' radius (px),
    /// to draw each frame's walls where they are.
    moving_walls: Option<(std::path::PathBuf, usize, f32)>,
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
pub(crate) struct FlowAsk {
    pub(crate) arrows: bool,
    pub(crate) streamlines: bool,
    pub(crate) speed: f64,
}

impl Scene {
    /// The scene of the run in `dir`, its view fitted to the frame `first` (frame 0) and
    /// the boundary.
    pub(crate) fn new(
        dir: &Path,
        first: &Path,
        field: Field,
        (w, h): (u32, u32),
        range: RangeSource<'_>,
        ask: FlowAsk,
    ) -> Result<Self, RenderError> {
        let info = run_files::case_info(dir)?;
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
        let boundary = run_files::boundary(dir, info.walls)?;
        // Moving walls are drawn in every frame where they are, from the boundary's frames.
        let moving_walls = run_files::boundary_path(dir, 1)
            .is_file()
            .then(|| (dir.to_path_buf(), info.walls));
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
        // A moving tank's view holds it at its last frame too.
        let last = match &moving_walls {
            Some((d, n)) => {
                run_files::boundary_frame(d, run_files::last_boundary_frame(d), *n)?.all
            }
            None => Vec::new(),
        };
        let view = View::fit(
            start.iter().chain(&boundary.all).chain(&last).copied(),
            info.dx,
            plot_w,
            h as f64,
        );
        // At least 1.4 px across: a smaller disc would be faded towards the background and
        // show the colour map's colours wrong.
        let radius = ((0.5 * info.dx * view.s) as f32).max(0.7);
        let wall_radius = (0.3 * info.dx * view.s).max(0.7) as f32;
        let walls = draw::Dots {
            points: if moving_walls.is_some() {
                &[]
            } else {
                &boundary.walls
            },
            radius: wall_radius,
        };
        let background = draw::background(w, h, layout, &view, walls, &scale, &caption)
            .expect("the size is checked");
        let flow = (ask.arrows || ask.streamlines)
            .then(|| {
                let kernel = info.kernel.ok_or_else(|| RenderError::bad(
                    &dir.join("case.toml"),
                    "arrows and streamlines need the case's kernel and smoothing length, and this case.toml does not load",
                ))?;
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
            moving_walls: moving_walls.map(|(d, n)| (d, n, wall_radius)),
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
    pub(crate) fn draw(
        &self,
        frame: &FrameRef,
        pose: impl Fn(&str) -> Option<Pose>,
    ) -> Result<tiny_skia::Pixmap, RenderError> {
        let mut pix = self.background.clone();
        self.draw_into(frame, pose, &mut pix)?;
        Ok(pix)
    }

    /// [`Scene::draw`] into `pix`, a picture of the scene's size.
    pub(crate) fn draw_into(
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
        if let Some((dir, walls, radius)) = &self.moving_walls {
            // Output k's fluid frame is `fluid_<k>`: its walls are `boundary_<k>`.
            let k = frame
                .stem()
                .rsplit('_')
                .next()
                .and_then(|n| n.parse::<usize>().ok())
                .unwrap_or(0);
            let here = run_files::boundary_frame(dir, k, *walls)?;
            let points = if here.walls.is_empty() {
                run_files::boundary(dir, *walls)?.walls
            } else {
                here.walls
            };
            draw::dots(pix, &self.view, &points, *radius);
        }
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
    pub(crate) fn report(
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
pub(crate) fn write_png(pix: &tiny_skia::Pixmap, path: &Path) -> Result<(), RenderError> {
    write_png_with(pix, path, &mut encode::Buffers::default())
}

/// [`write_png`] with the encoding's buffers `b`.
pub(crate) fn write_png_with(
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
