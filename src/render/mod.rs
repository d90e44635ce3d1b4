//! `sphfsi render`: PNG pictures (and a GIF) of a run's fluid frames, without ParaView.
//!
//! Reads only what a run's folder holds ([`frames`], [`run_files`]): the frames `fluid.pvd` lists, so a
//! running or interrupted run renders as far as it got. Each particle is a disc of the
//! run's spacing coloured by one field on a range fixed over the whole rendering
//! ([`colormap`]), over the walls, with the bodies' outlines at their poses of
//! `bodies.csv`, a colour bar and the time ([`draw`]). Frames are drawn in parallel, a few
//! at a time, and written in order. docs/render.md has the options and the method.

pub mod colormap;
pub mod draw;
pub mod encode;
pub mod error;
pub mod flow;
pub mod frames;
pub mod gif;
pub mod live;
pub mod options;
pub mod range;
pub mod run_files;
pub mod scales;
pub mod scene;
pub mod text;

pub use error::RenderError;
pub use options::{Field, MAX_SIDE, MIN_SIDE, Options, Report, parse_range, parse_size};
pub use range::RANGE_TAIL;

use frames::FrameRef;
use range::extremes;
use rayon::prelude::*;
use run_files::Trajectories;
use scene::{FlowAsk, RangeSource, Scene, write_png};
use std::path::Path;

/// Frame `k` of `fluid.pvd` of the run in `dir` as the PNG bytes `render` would write for
/// it (its field, size, arrows and streamlines from `opts`); the colour range is
/// `opts.range`, or else this frame's own extremes.
pub fn frame_png(dir: &Path, opts: &Options, k: usize) -> Result<Vec<u8>, RenderError> {
    opts.check()?;
    let all = frames::list_frames(dir)?;
    let Some(frame) = all.get(k) else {
        return Err(RenderError::bad(
            &dir.join("fluid.pvd"),
            format!("no frame {k}: the run has {} frames", all.len()),
        ));
    };
    let one = std::slice::from_ref(frame);
    let range = match opts.range {
        Some(r) => RangeSource::Given(r),
        None => RangeSource::Frames(one),
    };
    let ask = FlowAsk {
        arrows: opts.arrows,
        streamlines: opts.streamlines,
        speed: if opts.arrows {
            extremes(one, Field::Speed)?.1
        } else {
            0.0
        },
    };
    let scene = Scene::new(dir, &all[0].path, opts.field, opts.size, range, ask)?;
    let trajectories = Trajectories::read(dir)?;
    let pix = scene.draw(frame, |name| trajectories.pose(name, frame.time))?;
    encode::png(&pix).map_err(|e| RenderError::write(&frame.path, std::io::Error::other(e)))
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
