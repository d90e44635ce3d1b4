//! What rendering can fail with.

use crate::output::command_error::CommandError;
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
    /// A bad option, an unreadable or malformed file, an output that cannot be written.
    #[error(transparent)]
    Common(#[from] CommandError),
}

impl RenderError {
    pub(crate) fn read(path: &Path, source: std::io::Error) -> Self {
        CommandError::read(path, source).into()
    }

    pub(crate) fn bad(path: &Path, msg: impl Into<String>) -> Self {
        CommandError::bad(path, msg).into()
    }

    pub(crate) fn write(path: &Path, source: std::io::Error) -> Self {
        CommandError::write(path, source).into()
    }

    pub(crate) fn bad_option(
        option: &'static str,
        value: impl Into<String>,
        why: &'static str,
    ) -> Self {
        CommandError::bad_option(option, value, why).into()
    }
}
