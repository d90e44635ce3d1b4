//! Reading a case: the file's text, `--set` overrides, parsing and validation.

use super::{Case, apply_overrides};
use crate::error::CaseError;
use std::path::Path;

/// A case read from a file, with its resolved TOML text (overrides applied).
#[derive(Debug, Clone)]
pub struct LoadedCase {
    /// The case.
    pub case: Case,
    /// The resolved TOML text (written to `case.toml` in the output folder).
    pub text: String,
    /// The file's own text, in which error messages find the line of a key.
    pub source: String,
    /// Where it came from, for messages.
    pub origin: String,
}

impl Case {
    /// Reads a case file, applies `--set` overrides and validates it.
    pub fn load(path: &Path, overrides: &[String]) -> Result<LoadedCase, CaseError> {
        let bytes = std::fs::read(path).map_err(|source| CaseError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let text =
            String::from_utf8(bytes).map_err(|e| not_text(path, e.as_bytes(), e.utf8_error()))?;
        let origin = path.display().to_string();
        let dir = path.parent().unwrap_or(Path::new(""));
        Self::from_text_in(&text, &origin, overrides, dir)
    }

    /// Parses case text, applies overrides and validates it; a motion file's relative
    /// path is from the current folder.
    pub fn from_text(
        text: &str,
        origin: &str,
        overrides: &[String],
    ) -> Result<LoadedCase, CaseError> {
        Self::from_text_in(text, origin, overrides, Path::new(""))
    }

    /// [`Case::from_text`] for a case file in `dir`.
    fn from_text_in(
        text: &str,
        origin: &str,
        overrides: &[String],
        dir: &Path,
    ) -> Result<LoadedCase, CaseError> {
        let source = text.to_string();
        let (text, origin) = if overrides.is_empty() {
            (text.to_string(), origin.to_string())
        } else {
            (
                apply_overrides(text, overrides)?,
                format!("{origin} (with --set overrides)"),
            )
        };
        let text = super::preset::expand(&text);
        let mut case: Case = toml::from_str(&text).map_err(|e| {
            let at = e.span().map(|s| s.start);
            let key = at.and_then(|at| super::locate::key_at(&text, at));
            // The line the parser read it at when that text is the user's own; else the
            // key's (or its table's) line in the user's text: an override has no line.
            let parsed = at.map(|at| super::locate::line_at(&text, at));
            let line = if text == source {
                parsed
            } else {
                key.as_deref()
                    .and_then(|k| super::locate::line_of(&source, k))
                    .or(parsed)
            };
            CaseError::Parse {
                origin: origin.clone(),
                message: e.to_string().trim_end().to_string(),
                key,
                line,
            }
        })?;
        case.resolve_fills(&source, &origin)?;
        case.check_array_lengths(&text, &source, &origin)?;
        case.validate(&source, &origin)?;
        let text = case.load_signals(dir, &text, &source, &origin)?;
        Ok(LoadedCase {
            case,
            text,
            source,
            origin,
        })
    }
}

/// The error for `bytes` of `path` that are not UTF-8: where the first bad byte is.
fn not_text(path: &Path, bytes: &[u8], e: std::str::Utf8Error) -> CaseError {
    let at = e.valid_up_to();
    let before = &bytes[..at];
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    CaseError::NotText {
        path: path.to_path_buf(),
        line: before.iter().filter(|&&b| b == b'\n').count() + 1,
        column: at - line_start + 1,
        byte: bytes[at],
    }
}
