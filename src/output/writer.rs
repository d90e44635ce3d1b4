//! Output off the hot path: the fluid frames, the largest files a run writes, are encoded
//! and written by a background thread while the simulation goes on.
//!
//! The main thread copies the fields into an f32 snapshot at the output time (a plain copy,
//! a few milliseconds at 100 k particles) and hands it over; the thread writes the `.vtu`
//! and only then lists it in the `.pvd`, so the collection never names a missing file.
//! The hand-over is a rendezvous: if the thread is still writing the previous frame, the
//! simulation waits for it, so at most two frames are ever held in memory. The first
//! write error stops the thread and is returned by the next [`FrameWriter::fluid_frame`]
//! or by [`FrameWriter::finish`]; frames already written stay written.
//!
//! A [`FrameHook`] (the pictures of `sphfsi run --render`) runs on the same thread after
//! each frame is listed, so it costs the step nothing but the core it shares.

use super::vtk::PvdSeries;
use super::vtu::FluidFrame;
use crate::error::RunError;
use crate::particles::Fluid;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{SyncSender, sync_channel};
use std::thread::JoinHandle;

/// A body's pose at a frame's time: its name, position (m) and angle (rad).
pub type BodyPose = (String, [f64; 3]);

/// Work on each fluid frame once it is written and listed, on the writer's thread.
pub trait FrameHook: Send {
    /// After the frame `path` of time `time` is written, the bodies then at `poses`.
    fn frame(&mut self, path: &Path, time: f64, poses: &[BodyPose]) -> Result<(), RunError>;
    /// After the last frame.
    fn finish(&mut self) -> Result<(), RunError>;
}

struct Job {
    frame: FluidFrame,
    path: PathBuf,
    name: String,
    time: f64,
    poses: Vec<BodyPose>,
}

/// What the writer thread owns while it runs.
struct Owned {
    pvd: PvdSeries,
    hook: Option<Box<dyn FrameHook>>,
}

/// Writes fluid frames and their `.pvd` collection on a background thread.
pub struct FrameWriter {
    tx: Option<SyncSender<Job>>,
    handle: Option<JoinHandle<(Owned, Result<(), RunError>)>>,
    /// The collection and the hook, while no thread holds them (after
    /// [`FrameWriter::finish`]).
    idle: Option<Owned>,
}

impl FrameWriter {
    /// Starts the writer thread; it owns the collection `pvd`.
    pub fn new(pvd: PvdSeries) -> Self {
        Self::with_hook(pvd, None)
    }

    /// [`FrameWriter::new`], with `hook` run after each frame.
    pub fn with_hook(pvd: PvdSeries, hook: Option<Box<dyn FrameHook>>) -> Self {
        let mut w = Self {
            tx: None,
            handle: None,
            idle: Some(Owned { pvd, hook }),
        };
        w.start();
        w
    }

    fn start(&mut self) {
        let Some(mut owned) = self.idle.take() else {
            return;
        };
        let (tx, rx) = sync_channel::<Job>(0);
        let handle = std::thread::Builder::new()
            .name("sphfsi-writer".into())
            .spawn(move || {
                for job in rx {
                    let mut written = job
                        .frame
                        .write(&job.path)
                        .and_then(|_| owned.pvd.push(job.time, job.name));
                    if let (Ok(()), Some(hook)) = (&written, owned.hook.as_mut()) {
                        written = hook.frame(&job.path, job.time, &job.poses);
                    }
                    if written.is_err() {
                        return (owned, written);
                    }
                }
                (owned, Ok(()))
            })
            .expect("the writer thread starts");
        self.tx = Some(tx);
        self.handle = Some(handle);
    }

    /// Queues the frame of `fluid` at `time`, written to `path` and listed in the `.pvd`
    /// as `name` (relative to it), the bodies then at `poses`. Returns the error that
    /// stopped the thread, if any.
    pub fn fluid_frame(
        &mut self,
        path: PathBuf,
        name: String,
        time: f64,
        fluid: &Fluid,
        poses: Vec<BodyPose>,
    ) -> Result<(), RunError> {
        let stopped = |path: &PathBuf| RunError::output(path, "the frame writer has stopped");
        let Some(tx) = &self.tx else {
            return Err(stopped(&path));
        };
        let job = Job {
            frame: FluidFrame::new(fluid),
            path,
            name,
            time,
            poses,
        };
        let Err(refused) = tx.send(job) else {
            return Ok(());
        };
        // The thread has stopped on a write error: that error says why.
        self.finish().and(Err(stopped(&refused.0.path)))
    }

    /// Waits until every queued frame is written and listed, and goes on: what a checkpoint
    /// needs (every frame it counts complete on disk); the frames listed.
    pub fn sync(&mut self) -> Result<Vec<(f64, String)>, RunError> {
        self.finish()?;
        let entries = self
            .idle
            .as_ref()
            .map(|o| o.pvd.entries().to_vec())
            .unwrap_or_default();
        self.start();
        Ok(entries)
    }

    /// Waits until every queued frame is written; the first write error, if any.
    pub fn finish(&mut self) -> Result<(), RunError> {
        self.tx = None;
        match self.handle.take() {
            Some(h) => {
                let (owned, result) = h.join().expect("the writer thread does not panic");
                // After an error the collection stays with nobody: later frames are refused.
                if result.is_ok() {
                    self.idle = Some(owned);
                }
                result
            }
            None => Ok(()),
        }
    }

    /// Waits for every frame, then ends the hook's work (the last frame written).
    pub fn close(&mut self) -> Result<(), RunError> {
        self.finish()?;
        match self.idle.as_mut().and_then(|o| o.hook.as_mut()) {
            Some(hook) => hook.finish(),
            None => Ok(()),
        }
    }
}

impl Drop for FrameWriter {
    fn drop(&mut self) {
        // Frames queued before an early return are still written.
        let _ = self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec2;

    #[test]
    fn a_write_error_is_returned_and_later_frames_are_refused() {
        let dir = std::env::temp_dir().join(format!("sphfsi-writer-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut f = Fluid::default();
        f.push(Vec2::new(0.1, 0.2), Vec2::zeros(), 1000.0, 1.0);
        let mut w = FrameWriter::new(PvdSeries::new(dir.join("fluid.pvd")));
        w.fluid_frame(dir.join("a.vtu"), "a.vtu".into(), 0.0, &f, vec![])
            .unwrap();
        // A folder that does not exist: the thread's write fails.
        let bad = dir.join("missing/b.vtu");
        let queued = w.fluid_frame(bad.clone(), "missing/b.vtu".into(), 1.0, &f, vec![]);
        let result = queued.and_then(|_| w.finish());
        let err = result.expect_err("the failed write is reported");
        assert!(err.to_string().contains("missing"), "{err}");
        assert!(
            w.fluid_frame(dir.join("c.vtu"), "c.vtu".into(), 2.0, &f, vec![])
                .is_err()
        );
        // The frame written before the error is listed; the failed one is not.
        let pvd = std::fs::read_to_string(dir.join("fluid.pvd")).unwrap();
        assert!(pvd.contains("a.vtu") && !pvd.contains("b.vtu"), "{pvd}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
