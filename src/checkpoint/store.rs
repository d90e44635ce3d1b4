//! The checkpoints of an output folder: `checkpoints/checkpoint_<step>.sphcp`, the last
//! two kept (the newest may be the one a kill interrupted; its rename had then not
//! happened, so the previous one is whole). One taken during the settling phase is
//! `checkpoint_settling_<step>.sphcp`: its steps count the settling phase's, which starts
//! its own count again at zero, and it is older than every checkpoint of the run proper.
//!
//! Each is synced to the disk, data and folder entry, before an older one is removed: a
//! power failure at any moment leaves at least one whole checkpoint once one was written.

use super::Checkpoint;
use super::file::{self, CheckpointError};
use crate::error::RunError;
use crate::output::{sync_dir, write_durable};
use std::path::{Path, PathBuf};

/// The folder of the checkpoints under the output folder `out`.
pub fn folder(out: &Path) -> PathBuf {
    out.join("checkpoints")
}

/// How many checkpoints are kept.
pub const KEPT: usize = 2;

/// Writes `state`, taken after step `step`, and removes all but the newest [`KEPT`].
pub fn write(out: &Path, step: u64, state: &Checkpoint) -> Result<PathBuf, RunError> {
    let dir = folder(out);
    if !dir.is_dir() {
        std::fs::create_dir_all(&dir).map_err(|e| RunError::io(&dir, &e))?;
        // The new folder's own entry in the output folder, or a power failure can take
        // the folder and every checkpoint in it.
        sync_dir(out).map_err(|e| RunError::io(out, &e))?;
    }
    let phase = if state.sim.settling { "settling_" } else { "" };
    let path = dir.join(format!("checkpoint_{phase}{step:012}.sphcp"));
    write_durable(&path, &file::encode(state))?;
    remove_stale_temporaries(&dir);
    let all = list(out).map_err(|e| RunError::io(&dir, &e))?;
    for old in all.iter().skip(KEPT) {
        std::fs::remove_file(old).map_err(|e| RunError::io(old, &e))?;
    }
    Ok(path)
}

/// The checkpoints in `out`, newest first.
pub fn list(out: &Path) -> std::io::Result<Vec<PathBuf>> {
    let dir = folder(out);
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| is_checkpoint(p))
        .collect();
    // The step is zero-padded: within a phase the names sort as the steps.
    files.sort_by_cached_key(|p| {
        let name = p
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned();
        (!name.starts_with(SETTLING), name)
    });
    files.reverse();
    Ok(files)
}

/// Removes the temporaries of checkpoints whose writing was cut short (a second signal, or
/// a kill, stops the process between the write and the rename): each takes a checkpoint's
/// size, and nothing ever reads them. Called once this process's own write has been
/// renamed into place, so every such file left is stale. Best effort: a temporary that
/// cannot be removed costs disk, not results.
fn remove_stale_temporaries(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for path in entries.filter_map(|e| e.ok().map(|e| e.path())) {
        let stale = path.file_name().and_then(|n| n.to_str()).is_some_and(|n| {
            n.starts_with(".checkpoint_") && n.contains(".sphcp.") && n.ends_with(".tmp")
        });
        if stale {
            let _ = std::fs::remove_file(&path);
        }
    }
}

/// How the name of a checkpoint taken during the settling phase begins.
const SETTLING: &str = "checkpoint_settling_";

fn is_checkpoint(p: &Path) -> bool {
    p.file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.starts_with("checkpoint_") && n.ends_with(".sphcp"))
}

/// Removes the checkpoints of an earlier run in `out` (a new run starts over).
pub fn clear(out: &Path) -> Result<(), RunError> {
    let dir = folder(out);
    for f in list(out).map_err(|e| RunError::io(&dir, &e))? {
        std::fs::remove_file(&f).map_err(|e| RunError::io(&f, &e))?;
    }
    remove_stale_temporaries(&dir);
    Ok(())
}

/// A checkpoint read back, and the newer ones passed over because they were damaged.
pub struct Found {
    /// The state.
    pub checkpoint: Checkpoint<'static>,
    /// Its file.
    pub path: PathBuf,
    /// Newer files that failed their checks, with why.
    pub skipped: Vec<CheckpointError>,
}

/// The newest checkpoint of `out` that reads back whole. A damaged one is passed over for
/// the one before it; one of another version or format is refused outright.
pub fn newest_valid(out: &Path) -> Result<Found, CheckpointError> {
    let read_error = |path: &Path, e: std::io::Error| CheckpointError::Read {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    if !out.is_dir() {
        return Err(CheckpointError::Read {
            path: out.to_path_buf(),
            message: "no such folder".into(),
        });
    }
    let files = list(out).map_err(|e| read_error(&folder(out), e))?;
    let mut skipped = Vec::new();
    for path in files {
        let bytes = std::fs::read(&path).map_err(|e| read_error(&path, e))?;
        match file::decode(&path, &bytes) {
            Ok(checkpoint) => {
                return Ok(Found {
                    checkpoint,
                    path,
                    skipped,
                });
            }
            Err(e @ CheckpointError::Damaged { .. }) => skipped.push(e),
            Err(e) => return Err(e),
        }
    }
    match skipped.into_iter().next() {
        Some(first) => Err(first),
        None => Err(CheckpointError::None {
            dir: out.to_path_buf(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A checkpoint's temporary left by a process stopped mid-write goes with the next
    /// run's first checkpoint or its start over ([`clear`]); the user's files stay.
    #[test]
    fn stale_checkpoint_temporaries_are_removed_and_nothing_else() {
        let out = std::env::temp_dir().join(format!("sphfsi-stale-{}", std::process::id()));
        let dir = folder(&out);
        std::fs::create_dir_all(&dir).unwrap();
        let stale = dir.join(".checkpoint_000000000040.sphcp.4242.0.tmp");
        let kept = [dir.join("notes.txt"), dir.join(".hidden.tmp")];
        for f in kept.iter().chain([&stale]) {
            std::fs::write(f, b"x").unwrap();
        }
        clear(&out).unwrap();
        assert!(!stale.exists());
        assert!(kept.iter().all(|f| f.exists()));
        std::fs::remove_dir_all(&out).unwrap();
    }
}
