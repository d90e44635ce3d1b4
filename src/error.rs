//! Typed errors of the library. The CLI turns them into friendly messages and exit codes.

use std::path::PathBuf;
use thiserror::Error;

/// A problem with a case file or its overrides: always the user's input, exit code 2.
#[derive(Debug, Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("cannot read case file {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not UTF-8 text (a binary file, or another encoding).
    #[error(
        "{path}, line {line}: the file is not UTF-8 text (a case file must be): byte 0x{byte:02x} at column {column} is not UTF-8"
    )]
    NotText {
        /// The file.
        path: PathBuf,
        /// 1-based line of the first byte that is not UTF-8.
        line: usize,
        /// 1-based column (in bytes) of that byte.
        column: usize,
        /// The byte.
        byte: u8,
    },
    /// The TOML does not parse or does not match the case schema (unknown key, wrong type).
    #[error("{origin}: {message}")]
    Parse {
        /// File name (and "with --set overrides" where they apply).
        origin: String,
        /// The parser's message, which names the line and the key.
        message: String,
        /// The dotted key the parser stopped at, where it is a key's (or its value's).
        key: Option<String>,
        /// Its 1-based line, where known.
        line: Option<usize>,
    },
    /// A `--set KEY=VALUE` that cannot be applied.
    #[error("--set {assignment}: {message}")]
    Override {
        /// The assignment as given.
        assignment: String,
        /// What is wrong.
        message: String,
    },
    /// An output folder the run will not write into (it holds something else).
    #[error("output folder {path}: {message}")]
    Folder {
        /// The folder.
        path: PathBuf,
        /// What it holds and what to do.
        message: String,
    },
    /// A value that parses but is impossible or inconsistent.
    #[error("{origin}{}: `{key}`: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Invalid {
        /// File name.
        origin: String,
        /// Dotted key path (`discretization.dx`).
        key: String,
        /// Line of the key in the resolved case, where known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
}

impl CaseError {
    /// The dotted key the error is about, where it names one (`discretization.dx`).
    pub fn key(&self) -> Option<&str> {
        match self {
            CaseError::Parse { key, .. } => key.as_deref(),
            CaseError::Invalid { key, .. } => Some(key),
            CaseError::Override { assignment, .. } => {
                Some(assignment.split('=').next().unwrap_or("").trim())
            }
            _ => None,
        }
    }

    /// The 1-based line of the case text the error is at, where known.
    pub fn line(&self) -> Option<usize> {
        match self {
            CaseError::Parse { line, .. } | CaseError::Invalid { line, .. } => *line,
            CaseError::NotText { line, .. } => Some(*line),
            _ => None,
        }
    }
}

/// Why a run stopped before its end time.
#[derive(Debug, Error)]
pub enum RunError {
    /// A particle reached NaN or left the domain faster than sound (exit code 3).
    #[error(
        "simulation diverged at t = {time:.6} s (step {step}): fluid particle {particle} {reason} at ({x:.4}, {y:.4}) m"
    )]
    Diverged {
        /// Simulated time (s).
        time: f64,
        /// Step number.
        step: u64,
        /// Original id of the particle.
        particle: u32,
        /// What happened ("has a NaN velocity", "left the domain").
        reason: String,
        /// Last position, x (m).
        x: f64,
        /// Last position, y (m).
        y: f64,
    },
    /// The health monitor warned and the case asks to stop then (`time.stop_on_warning`;
    /// exit code 3, as a divergence).
    #[error("stopped at t = {time:.6} s (step {step}) on a health warning: {message}")]
    Unhealthy {
        /// Simulated time (s).
        time: f64,
        /// Step number.
        step: u64,
        /// The warning.
        message: String,
    },
    /// A signal stopped the run (exit code 128 + the signal: 130 for SIGINT, Ctrl-C; 143
    /// for SIGTERM, a cluster's time limit).
    #[error("interrupted by {} at t = {time:.6} s (step {step})", signal_name(*signal))]
    Interrupted {
        /// Simulated time (s).
        time: f64,
        /// Step number.
        step: u64,
        /// The signal's number.
        signal: i32,
    },
    /// The program driving the run (a Python callback) asked it to stop: it ends as an
    /// interrupted one does, with a checkpoint (exit code 1).
    #[error("stopped at t = {time:.6} s (step {step}) by the step hook: {message}")]
    Stopped {
        /// Simulated time (s).
        time: f64,
        /// Step number.
        step: u64,
        /// Why.
        message: String,
    },
    /// Writing output failed.
    #[error("cannot write {path}: {message}")]
    Output {
        /// The file or folder.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// SIGINT, SIGTERM or the signal's number.
pub fn signal_name(signal: i32) -> String {
    match signal {
        2 => "SIGINT".into(),
        15 => "SIGTERM".into(),
        n => format!("signal {n}"),
    }
}

impl RunError {
    /// Wraps an error for `path`, saying so when it is a full disk.
    pub fn output(path: impl Into<PathBuf>, e: impl std::fmt::Display) -> Self {
        RunError::Output {
            path: path.into(),
            message: e.to_string(),
        }
    }

    /// Wraps an I/O error for `path`, saying so when it is a full disk or a folder the run
    /// may not write to.
    pub fn io(path: impl Into<PathBuf>, e: &std::io::Error) -> Self {
        use std::io::ErrorKind;
        let hint = match e.kind() {
            ErrorKind::StorageFull | ErrorKind::QuotaExceeded => {
                " (the disk is full: free space, or give another folder with --out)"
            }
            ErrorKind::PermissionDenied | ErrorKind::ReadOnlyFilesystem => {
                " (the run may not write there: give another folder with --out)"
            }
            _ => "",
        };
        Self::output(path, format!("{e}{hint}"))
    }

    /// The process's exit code for this error: 3 diverged, 4 output not written, 128 +
    /// the signal when interrupted, 1 stopped by the step hook.
    pub fn exit_code(&self) -> u8 {
        match self {
            RunError::Diverged { .. } | RunError::Unhealthy { .. } => 3,
            RunError::Output { .. } => 4,
            RunError::Stopped { .. } => 1,
            RunError::Interrupted { signal, .. } => (128 + signal.clamp(&1, &127)) as u8,
        }
    }
}
