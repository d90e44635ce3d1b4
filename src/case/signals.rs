//! The measured signals of a case (paddles' and tanks') (`motion = { type = "file", ... }`): each file read
//! and checked when the case is loaded, its path made absolute in the case as run, so that
//! the run's `case.toml` and its checkpoints (which `resume` reads from the output folder)
//! still find it.

use super::Case;
use super::locate::invalid;
use super::motion::MotionSpec;
use crate::error::CaseError;
use crate::waves::signal::Signal;
use std::path::Path;
use std::sync::Arc;
use toml_edit::DocumentMut;

impl Case {
    /// Reads every motion file (a relative path from `dir`, the case file's folder) into
    /// its spec, and returns `text` with those paths made absolute. `source` and `origin`
    /// name the key of a file that cannot be read or is not a signal.
    pub(super) fn load_signals(
        &mut self,
        dir: &Path,
        text: &str,
        source: &str,
        origin: &str,
    ) -> Result<String, CaseError> {
        // (table, name, absolute path) of every relative path made absolute.
        let mut rewritten: Vec<(&str, String, String)> = Vec::new();
        let bodies = self
            .bodies
            .iter_mut()
            .map(|(name, b)| ("bodies", name, b.motion.as_mut()));
        let walls = self
            .walls
            .iter_mut()
            .map(|(name, w)| ("walls", name, w.motion_mut()));
        for (table, name, motion) in bodies.chain(walls) {
            let Some(MotionSpec::File(f)) = motion else {
                continue;
            };
            let key = format!("{table}.{name}.motion");
            let given = Path::new(&f.path);
            let path = if given.is_absolute() {
                given.to_path_buf()
            } else {
                dir.join(given)
            };
            let bad = |m: String| invalid(source, origin, &key, m);
            let bytes = std::fs::read(&path).map_err(|e| {
                bad(format!(
                    "cannot read the motion file {}: {e}",
                    path.display()
                ))
            })?;
            let content = String::from_utf8(bytes).map_err(|_| {
                bad(format!(
                    "the motion file {} is not text: it is not a CSV file",
                    path.display()
                ))
            })?;
            let signal = Signal::parse(&content, f.column.as_deref())
                .map_err(|m| bad(format!("the motion file {}: {m}", path.display())))?;
            f.signal = Some(Arc::new(signal));
            if !given.is_absolute() {
                let absolute = std::fs::canonicalize(&path).unwrap_or(path);
                let shown = absolute.display().to_string();
                f.path = shown.clone();
                rewritten.push((table, name.clone(), shown));
            }
        }
        if rewritten.is_empty() {
            return Ok(text.to_string());
        }
        let mut doc: DocumentMut =
            text.parse()
                .map_err(|e: toml_edit::TomlError| CaseError::Parse {
                    origin: origin.to_string(),
                    message: e.to_string(),
                    key: None,
                    line: e
                        .span()
                        .map(|s| crate::case::locate::line_at(text, s.start)),
                })?;
        for (table, name, path) in rewritten {
            doc[table][&name]["motion"]["path"] = toml_edit::value(path);
        }
        Ok(doc.to_string())
    }
}
