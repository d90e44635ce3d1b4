//! What rendering can fail with.

use std::path::{Path, PathBuf};

/// Why a folder cannot be rendered.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No `fluid.pvd`.
    #[error("{} is not a run's output folder: it has no fluid.pvd", dir.display())]
    NotARun {
        /// The folder.
        dir: PathBuf,
    },
    /// `fluid.pvd` lists no frame.
    #[error("{} lists no frame yet", path.display())]
    NoFrames {
        /// The `.pvd` file.
        path: PathBuf,
    },
    /// Neither `case.toml` nor `summary.json` gives the spacing.
    #[error("{}: neither case.toml nor summary.json gives the particle spacing dx", dir.display())]
    NoSpacing {
        /// The folder.
        dir: PathBuf,
    },
    /// A field name that is none of [`Field::ALL`].
    #[error("no field `{0}`; known: speed, vx, vy, pressure, density, temperature, id")]
    UnknownField(String),
    /// The run did not write the field.
    #[error("the run did not write `{field}` ({}{}); it wrote: {}", path.display(),
        if field == "temperature" { ", a case without [energy]" } else { "" }, written.join(", "))]
    MissingField {
        /// The field asked for.
        field: String,
        /// The frame without it.
        path: PathBuf,
        /// The arrays the frame has.
        written: Vec<String>,
    },
    /// A bad option value.
    #[error("{option} {value}: {why}")]
    BadOption {
        /// The option (`--size`).
        option: &'static str,
        /// Its value.
        value: String,
        /// What is wrong.
        why: &'static str,
    },
    /// A file that cannot be read.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A file that is not what a run writes.
    #[error("{}: {msg}", path.display())]
    BadFile {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        msg: String,
    },
    /// A picture that cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file or folder.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

impl RenderError {
    pub(crate) fn read(path: &Path, source: std::io::Error) -> Self {
        Self::Read {
            path: path.to_path_buf(),
            source,
        }
    }

    pub(crate) fn bad(path: &Path, msg: impl Into<String>) -> Self {
        Self::BadFile {
            path: path.to_path_buf(),
            msg: msg.into(),
        }
    }

    pub(crate) fn write(path: &Path, source: std::io::Error) -> Self {
        Self::Write {
            path: path.to_path_buf(),
            source,
        }
    }
}
