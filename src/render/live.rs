//! `sphfsi run --render`: a picture of each fluid frame as the run writes it, drawn on the
//! frame writer's thread after the frame is on disk (never on the step's), into
//! `<out>/render/` under the names `sphfsi render` gives them.
//!
//! The colour range must be fixed before the frames after the first exist, so without
//! `--render-range` it comes from the run's physical scales ([`Scales`]): the weakly
//! compressible scheme chooses its sound speed as about ten times the fastest flow it
//! expects, so that speed, its dynamic pressure and its Mach number bound what the frames
//! can show. Values beyond the range take the end colours. A resumed run rebuilds the same
//! range from the same case and frame 0, so its pictures match those before the stop.

use super::encode;
use super::error::RenderError;
use super::frames::FrameRef;
use super::options::{Field, Options};
use super::run_files::Pose;
use super::scales::Scales;
use super::scene::{FlowAsk, RangeSource, Scene, write_png_with};
use crate::error::RunError;
use crate::output::command_error::CommandError;
use crate::output::writer::{BodyPose, FrameHook};
use crate::simulation::Simulation;
use std::path::{Path, PathBuf};

/// The pictures of a run being drawn as it goes.
pub struct Live {
    dir: PathBuf,
    out: PathBuf,
    field: Field,
    size: (u32, u32),
    range: Option<(f64, f64)>,
    arrows: bool,
    streamlines: bool,
    scales: Scales,
    /// Built from frame 0 when the first picture is drawn.
    scene: Option<Scene>,
    /// The picture and the encoder's buffers, reused frame after frame.
    pix: Option<tiny_skia::Pixmap>,
    buffers: encode::Buffers,
    /// Pictures of this process, as (time, file name).
    written: Vec<(f64, String)>,
}

impl Live {
    /// Pictures of `opts.field` at `opts.size` (and `opts.range`, if given) for the run in
    /// `dir`, into `dir/render/`. Refuses what cannot be drawn before the run starts.
    pub fn new(dir: &Path, opts: &Options, sim: &Simulation) -> Result<Self, RenderError> {
        opts.check()?;
        if !sim.case.output.vtk {
            return Err(RenderError::bad_option(
                "--render",
                opts.field.name(),
                "the case writes no fluid frames (output.vtk = false)",
            ));
        }
        if opts.field == Field::Temperature && sim.case.energy.is_none() {
            return Err(RenderError::bad_option(
                "--render",
                opts.field.name(),
                "the case has no [energy], so its frames hold no temperature",
            ));
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            out: dir.join("render"),
            field: opts.field,
            size: opts.size,
            range: opts.range,
            arrows: opts.arrows,
            streamlines: opts.streamlines,
            scales: Scales::of(sim),
            scene: None,
            pix: None,
            buffers: encode::Buffers::default(),
            written: Vec::new(),
        })
    }

    /// Draws the frame just written to `path` at `time`, with the bodies at `poses`.
    pub fn frame(&mut self, path: &Path, time: f64, poses: &[BodyPose]) -> Result<(), RenderError> {
        if self.scene.is_none() {
            std::fs::create_dir_all(&self.out).map_err(|e| RenderError::write(&self.out, e))?;
            let first = self.dir.join("fluid/fluid_000000.vtu");
            let range = match self.range {
                Some(r) => RangeSource::Given(r),
                None => RangeSource::Physics(&self.scales),
            };
            let ask = FlowAsk {
                arrows: self.arrows,
                streamlines: self.streamlines,
                speed: self.scales.speed,
            };
            self.scene = Some(Scene::new(
                &self.dir, &first, self.field, self.size, range, ask,
            )?);
        }
        let scene = self.scene.as_ref().expect("built above");
        let frame = FrameRef {
            time,
            path: path.to_path_buf(),
        };
        let pix = self.pix.get_or_insert_with(|| scene.background.clone());
        let pose = |name: &str| {
            let (_, [x, y, angle]) = poses.iter().find(|(n, _)| n == name)?;
            Some(Pose {
                x: *x,
                y: *y,
                angle: *angle,
            })
        };
        scene.draw_into(&frame, pose, pix)?;
        let name = format!("{}.png", frame.stem());
        write_png_with(pix, &self.out.join(&name), &mut self.buffers)?;
        self.written.push((time, name));
        Ok(())
    }

    /// Writes `render.json`: the pictures of an earlier part of the run (before a resume)
    /// that come before this one's, then this one's.
    pub fn finish(&mut self) -> Result<(), RenderError> {
        let Some(scene) = &self.scene else {
            return Ok(());
        };
        let first = self.written.first().map_or(f64::INFINITY, |w| w.0);
        let mut frames = earlier_pictures(&self.out.join("render.json"), first);
        frames.append(&mut self.written);
        scene.report(&self.out, frames, None)?;
        Ok(())
    }
}

/// A picture that cannot be drawn or written stops the run as an output error (exit
/// code 4), naming the file.
fn as_run_error(e: RenderError) -> RunError {
    match e {
        RenderError::Common(
            CommandError::Write { path, source } | CommandError::Read { path, source },
        ) => RunError::io(path, &source),
        RenderError::Common(CommandError::BadFile { path, msg }) => RunError::output(path, msg),
        other => RunError::output("render", other),
    }
}

impl FrameHook for Live {
    fn frame(&mut self, path: &Path, time: f64, poses: &[BodyPose]) -> Result<(), RunError> {
        Live::frame(self, path, time, poses).map_err(as_run_error)
    }

    fn finish(&mut self) -> Result<(), RunError> {
        Live::finish(self).map_err(as_run_error)
    }
}

/// The pictures `render.json` lists before time `before`, if it exists and reads.
fn earlier_pictures(json: &Path, before: f64) -> Vec<(f64, String)> {
    let Some(v) = std::fs::read_to_string(json)
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
    else {
        return Vec::new();
    };
    let listed = v.get("frames").and_then(|f| f.as_array());
    listed
        .into_iter()
        .flatten()
        .filter_map(|f| {
            let t = f.get(0)?.as_f64()?;
            let name = f.get(1)?.as_str()?;
            (t < before).then(|| (t, name.to_string()))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn earlier_pictures_are_kept_before_the_resumed_ones() {
        let dir = std::env::temp_dir().join(format!("sphfsi-live-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let json = dir.join("render.json");
        std::fs::write(
            &json,
            r#"{"frames": [[0.0, "a.png"], [0.5, "b.png"], [1.0, "c.png"]]}"#,
        )
        .unwrap();
        let kept = earlier_pictures(&json, 0.75);
        assert_eq!(kept, vec![(0.0, "a.png".into()), (0.5, "b.png".into())]);
        assert!(earlier_pictures(&dir.join("none.json"), 1.0).is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
