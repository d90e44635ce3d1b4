//! The output folder: which folders a run may write into, and removing only the files a
//! run writes (so that nothing of the user's, in or out of the folder, is ever deleted).

use crate::error::{CaseError, RunError};
use std::path::Path;

/// Whether a run of case `case` may write into `dir`: a new or empty folder, or one
/// holding the results of the same case (run again, they are replaced). A folder holding
/// another case's results, or other files, needs `force`.
pub fn claim(dir: &Path, case: &str, force: bool) -> Result<(), CaseError> {
    let refuse = |message: String| {
        Err(CaseError::Folder {
            path: dir.to_path_buf(),
            message,
        })
    };
    if !dir.exists() {
        return Ok(());
    }
    if !dir.is_dir() {
        return refuse("is a file, not a folder".into());
    }
    let mut entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) => return refuse(format!("cannot be read: {e}")),
    };
    if entries.next().is_none() || force {
        return Ok(());
    }
    let case_file = dir.join("case.toml");
    let Ok(text) = std::fs::read_to_string(&case_file) else {
        return refuse(
            "is not empty and holds no sphfsi results (no case.toml): give a new or empty folder with --out, or --force to write into it (only sphfsi's own files there are replaced)"
                .into(),
        );
    };
    let name = text
        .parse::<toml::Table>()
        .ok()
        .and_then(|t| t.get("name").and_then(|n| n.as_str()).map(str::to_string));
    match name {
        Some(n) if n == case => Ok(()),
        Some(n) => refuse(format!(
            "holds the results of case `{n}`, not `{case}`: give another folder with --out, or --force to replace them"
        )),
        None => refuse(
            "holds a case.toml without a case name: give another folder with --out, or --force to write into it"
                .into(),
        ),
    }
}

/// Removes the files a run writes into `sub` of `dir` (`<prefix>NNNNNN.vtu` and their
/// temporary names), keeping anything else; the folder too when that empties it.
pub fn remove_frames(dir: &Path, sub: &str, prefix: &str) -> Result<(), RunError> {
    remove_frames_from(dir, sub, prefix, 0)
}

/// [`remove_frames`] for the frames numbered `first` and up (a resumed run's frames after
/// its checkpoint, which it writes again).
pub fn remove_frames_from(
    dir: &Path,
    sub: &str,
    prefix: &str,
    first: usize,
) -> Result<(), RunError> {
    let d = dir.join(sub);
    let Ok(entries) = std::fs::read_dir(&d) else {
        return Ok(());
    };
    for e in entries.filter_map(Result::ok) {
        let path = e.path();
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        if frame_number(name, prefix).is_some_and(|k| k >= first) {
            std::fs::remove_file(&path).map_err(|e| RunError::io(&path, &e))?;
        }
    }
    // Only an emptied folder goes; a folder with the user's files in it stays.
    let _ = std::fs::remove_dir(&d);
    Ok(())
}

/// The number of a frame file `<prefix>NNNNNN.vtu` or of its picture `.png` (or their
/// temporary names, `.tmp` added).
fn frame_number(name: &str, prefix: &str) -> Option<usize> {
    let rest = name.strip_prefix(prefix)?;
    let rest = rest.strip_suffix(".tmp").unwrap_or(rest);
    let digits = rest
        .strip_suffix(".vtu")
        .or_else(|| rest.strip_suffix(".png"))?;
    if digits.len() < 6 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_frame_files_are_recognised() {
        assert_eq!(frame_number("fluid_000012.vtu", "fluid_"), Some(12));
        assert_eq!(frame_number("fluid_000012.vtu.tmp", "fluid_"), Some(12));
        assert_eq!(frame_number("fluid_000012.png", "fluid_"), Some(12));
        assert_eq!(frame_number("fluid_000012.png.tmp", "fluid_"), Some(12));
        assert_eq!(frame_number("fluid_000012.gif", "fluid_"), None);
        assert_eq!(frame_number("fluid_12.vtu", "fluid_"), None);
        assert_eq!(frame_number("fluid_000012.vtk", "fluid_"), None);
        assert_eq!(frame_number("notes.txt", "fluid_"), None);
        assert_eq!(frame_number("fluid_00001a.vtu", "fluid_"), None);
    }
}
