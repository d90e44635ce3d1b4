//! Row-by-row CSV files, flushed after every row so nothing is lost if the run stops.

use crate::error::RunError;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A CSV file being written.
#[derive(Debug)]
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    /// Bytes written (and flushed): the length a checkpoint records.
    len: u64,
}

impl CsvWriter {
    /// Creates `path` and writes `header`.
    pub fn create(path: &Path, header: &str) -> Result<Self, RunError> {
        let file = File::create(path).map_err(|e| RunError::io(path, &e))?;
        let mut w = Self {
            path: path.to_path_buf(),
            out: BufWriter::new(file),
            len: 0,
        };
        w.row(header)?;
        Ok(w)
    }

    /// Reopens `path` to append after its first `len` bytes (a resumed run's: the rows
    /// written after its checkpoint are dropped, to be written again).
    pub fn append(path: &Path, len: u64) -> Result<Self, RunError> {
        let file = OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(|e| RunError::io(path, &e))?;
        let found = file.metadata().map_err(|e| RunError::io(path, &e))?.len();
        if found < len {
            return Err(RunError::output(
                path,
                format!("it has {found} bytes, fewer than the {len} its checkpoint counts"),
            ));
        }
        file.set_len(len).map_err(|e| RunError::io(path, &e))?;
        let mut out = BufWriter::new(file);
        use std::io::{Seek, SeekFrom};
        out.seek(SeekFrom::End(0))
            .map_err(|e| RunError::io(path, &e))?;
        Ok(Self {
            path: path.to_path_buf(),
            out,
            len,
        })
    }

    /// Appends one row and flushes it.
    pub fn row(&mut self, row: &str) -> Result<(), RunError> {
        writeln!(self.out, "{row}")
            .and_then(|_| self.out.flush())
            .map_err(|e| RunError::io(&self.path, &e))?;
        self.len += row.len() as u64 + 1;
        Ok(())
    }

    /// Bytes written.
    pub fn len(&self) -> u64 {
        self.len
    }

    /// Whether nothing is written.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}
