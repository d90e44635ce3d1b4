//! Everything a run writes under its output folder:
//! `case.toml`, `fluid.pvd` + `fluid/*.vtu`, `boundary.pvd` + `boundary/*.vtu`,
//! `timeseries.csv`, `bodies.csv`, `probes/<name>.csv`, `summary.json`,
//! `checkpoints/checkpoint_<step>.sphcp`.
//!
//! Each file is complete after every output time (rows flushed; frames, collections and
//! checkpoints written to a temporary name and renamed), so a run that diverges, is
//! interrupted or killed keeps everything written so far, and every frame a `.pvd` lists
//! is whole.

pub mod command_error;
pub mod csv;
pub mod files;
pub mod folder;
pub mod gauges;
pub mod plot;
pub mod probes;
pub mod progress;
pub mod summary;
pub mod vtk;
pub mod vtu;
pub mod writer;

use crate::error::RunError;
use std::path::{Path, PathBuf};

/// Parses a picture size `WIDTHxHEIGHT` (`x`, `X` or `×`) in whole pixels, for the
/// pictures' and plots' `--size`; each caller checks its own bounds.
pub fn parse_pixels(s: &str) -> Result<(u32, u32), &'static str> {
    let (w, h) = s
        .split_once(['x', 'X', '×'])
        .ok_or("expected WIDTHxHEIGHT, e.g. 1280x720")?;
    match (w.trim().parse(), h.trim().parse()) {
        (Ok(w), Ok(h)) => Ok((w, h)),
        _ => Err("expected WIDTHxHEIGHT in whole pixels, e.g. 1280x720"),
    }
}

/// Writes `contents` to `path` through a temporary file and a rename, so a reader never
/// sees half a file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), RunError> {
    write_renamed(path, contents, false)
}

/// [`write_atomic`], durable on return: the file's data reach the disk before the rename,
/// and the rename itself (the folder's entry) before this returns. A power failure then
/// leaves either the old file or the whole new one under `path`, never an empty or partial
/// one, and whatever the caller removes afterwards (an older checkpoint) goes only once
/// this one is on the disk.
pub fn write_durable(path: &Path, contents: &[u8]) -> Result<(), RunError> {
    write_renamed(path, contents, true)?;
    let dir = parent(path);
    sync_dir(dir).map_err(|e| RunError::io(dir, &e))
}

/// The folder holding `path` (`.` for a bare name).
fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Makes the entries of `dir` (files created, renamed or removed in it) durable.
pub fn sync_dir(dir: &Path) -> std::io::Result<()> {
    // On Linux a folder opened read-only can be synced; that is what commits its entries.
    std::fs::File::open(dir)?.sync_all()
}

fn write_renamed(path: &Path, contents: &[u8], sync: bool) -> Result<(), RunError> {
    // A temporary name of this writer's own: processes writing the same file at once (the
    // shards of a sweep starting together on a cluster) must not rename each other's.
    static WRITES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = WRITES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let name = path
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.{n}.tmp", std::process::id()));
    let written = if sync {
        write_synced(&tmp, contents)
    } else {
        std::fs::write(&tmp, contents)
    };
    if let Err(e) = written {
        // A full disk leaves a part of the file: it is no output.
        let _ = std::fs::remove_file(&tmp);
        return Err(RunError::io(path, &e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        // A target that cannot be replaced (a folder of that name) keeps no stray temporary.
        let _ = std::fs::remove_file(&tmp);
        RunError::io(path, &e)
    })
}

/// Writes `contents` to a new file at `path` and waits until its data are on the disk.
fn write_synced(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let mut f = std::fs::File::create(path)?;
    f.write_all(contents)?;
    // The data must be on the disk before the rename is: otherwise a power failure can
    // leave the new name pointing at an empty or partial file.
    f.sync_all()
}

/// Creates `dir` (and parents).
pub fn create_dir(dir: &Path) -> Result<PathBuf, RunError> {
    std::fs::create_dir_all(dir).map_err(|e| RunError::io(dir, &e))?;
    Ok(dir.to_path_buf())
}
