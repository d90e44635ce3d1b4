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

use super::vtk::PvdSeries;
use super::vtu::FluidFrame;
use crate::error::RunError;
use crate::particles::Fluid;
use std::path::PathBuf;
use std::sync::mpsc::{SyncSender, sync_channel};
use std::thread::JoinHandle;

struct Job {
    frame: FluidFrame,
    path: PathBuf,
    name: String,
    time: f64,
}

/// Writes fluid frames and their `.pvd` collection on a background thread.
pub struct FrameWriter {
    tx: Option<SyncSender<Job>>,
    handle: Option<JoinHandle<(PvdSeries, Result<(), RunError>)>>,
    /// The collection, while no thread holds it (after [`FrameWriter::finish`]).
    idle: Option<PvdSeries>,
}

impl FrameWriter {
    /// Starts the writer thread; it owns the collection `pvd`.
    pub fn new(pvd: PvdSeries) -> Self {
        let mut w = Self {
            tx: None,
            handle: None,
            idle: Some(pvd),
        };
        w.start();
        w
    }

    fn start(&mut self) {
        let Some(mut pvd) = self.idle.take() else {
            return;
        };
        let (tx, rx) = sync_channel::<Job>(0);
        let handle = std::thread::Builder::new()
            .name("sphfsi-writer".into())
            .spawn(move || {
                for job in rx {
                    let written = job
                        .frame
                        .write(&job.path)
                        .and_then(|_| pvd.push(job.time, job.name));
                    if written.is_err() {
                        return (pvd, written);
                    }
                }
                (pvd, Ok(()))
            })
            .expect("the writer thread starts");
        self.tx = Some(tx);
        self.handle = Some(handle);
    }

    /// Queues the frame of `fluid` at `time`, written to `path` and listed in the `.pvd`
    /// as `name` (relative to it). Returns the error that stopped the thread, if any.
    pub fn fluid_frame(
        &mut self,
        path: PathBuf,
        name: String,
        time: f64,
        fluid: &Fluid,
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
            .map(|p| p.entries().to_vec())
            .unwrap_or_default();
        self.start();
        Ok(entries)
    }

    /// Waits until every queued frame is written; the first write error, if any.
    pub fn finish(&mut self) -> Result<(), RunError> {
        self.tx = None;
        match self.handle.take() {
            Some(h) => {
                let (pvd, result) = h.join().expect("the writer thread does not panic");
                // After an error the collection stays with nobody: later frames are refused.
                if result.is_ok() {
                    self.idle = Some(pvd);
                }
                result
            }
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
        w.fluid_frame(dir.join("a.vtu"), "a.vtu".into(), 0.0, &f)
            .unwrap();
        // A folder that does not exist: the thread's write fails.
        let bad = dir.join("missing/b.vtu");
        let queued = w.fluid_frame(bad.clone(), "missing/b.vtu".into(), 1.0, &f);
        let result = queued.and_then(|_| w.finish());
        let err = result.expect_err("the failed write is reported");
        assert!(err.to_string().contains("missing"), "{err}");
        assert!(
            w.fluid_frame(dir.join("c.vtu"), "c.vtu".into(), 2.0, &f)
                .is_err()
        );
        // The frame written before the error is listed; the failed one is not.
        let pvd = std::fs::read_to_string(dir.join("fluid.pvd")).unwrap();
        assert!(pvd.contains("a.vtu") && !pvd.contains("b.vtu"), "{pvd}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
