//! The failures that the commands reading a run's output folder (`render`, `plot`) share:
//! a bad option value, a file that cannot be read or is not what a run writes, an output
//! that cannot be written. Each command's own error wraps these beside its own cases.

use std::path::{Path, PathBuf};

/// A failure common to the output-reading commands.
#[derive(Debug, thiserror::Error)]
pub enum CommandError {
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
    /// An output that cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file or folder.
        path: PathBuf,
        /// The error (an encoder's or plotter's as `Other`).
        source: std::io::Error,
    },
}

impl CommandError {
    /// A bad value of `option`.
    pub fn bad_option(option: &'static str, value: impl Into<String>, why: &'static str) -> Self {
        Self::BadOption {
            option,
            value: value.into(),
            why,
        }
    }

    /// `path` cannot be read.
    pub fn read(path: &Path, source: std::io::Error) -> Self {
        Self::Read {
            path: path.to_path_buf(),
            source,
        }
    }

    /// `path` is not what a run writes.
    pub fn bad(path: &Path, msg: impl Into<String>) -> Self {
        Self::BadFile {
            path: path.to_path_buf(),
            msg: msg.into(),
        }
    }

    /// `path` cannot be written.
    pub fn write(path: &Path, source: std::io::Error) -> Self {
        Self::Write {
            path: path.to_path_buf(),
            source,
        }
    }
}
