//! Row-by-row CSV files, flushed after every row so nothing is lost if the run stops.

use crate::error::RunError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A CSV file being written.
#[derive(Debug)]
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
}

impl CsvWriter {
    /// Creates `path` and writes `header`.
    pub fn create(path: &Path, header: &str) -> Result<Self, RunError> {
        let file = File::create(path).map_err(|e| RunError::output(path, e))?;
        let mut w = Self {
            path: path.to_path_buf(),
            out: BufWriter::new(file),
        };
        w.row(header)?;
        Ok(w)
    }

    /// Appends one row and flushes it.
    pub fn row(&mut self, row: &str) -> Result<(), RunError> {
        writeln!(self.out, "{row}")
            .and_then(|_| self.out.flush())
            .map_err(|e| RunError::output(&self.path, e))
    }
}
