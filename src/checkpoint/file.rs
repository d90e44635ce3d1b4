//! The checkpoint file: a fixed header, then the state in postcard's compact binary form.
//!
//! ```text
//! magic        12 bytes  "SPHFSI-CKPT\n"
//! format       u32 LE    FORMAT, bumped whenever the state's layout changes
//! version      u16 LE length + UTF-8: the sphfsi version that wrote it
//! payload len  u64 LE
//! payload crc  u32 LE    CRC-32 of the payload
//! payload      postcard
//! ```
//!
//! The reader checks all of it before decoding: a file of another format or another
//! version of the program is refused (the state of another version's scheme would not
//! continue the same run), and a truncated or altered file fails its length or CRC check
//! instead of being decoded into a wrong state.

use super::Checkpoint;
use std::path::{Path, PathBuf};

const MAGIC: &[u8; 12] = b"SPHFSI-CKPT\n";
/// The layout of [`Checkpoint`], bumped whenever it changes (a file of another layout is
/// refused, not misread). Its state includes the settling phase's flag, rapier's world in
/// insertion-ordered maps (its `enhanced-determinism`, docs/determinism.md) and the
/// bodies' and walls' load windows of the output interval under way.
pub const FORMAT: u32 = 8;
/// The program's version, which must match to resume.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Why a checkpoint cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// The file or folder cannot be read.
    #[error("cannot read {path}: {message}")]
    Read {
        /// The file or folder.
        path: PathBuf,
        /// The I/O error.
        message: String,
    },
    /// The output folder has no checkpoint.
    #[error(
        "{dir} holds no checkpoint (checkpoints/checkpoint_*.sphcp): a run writes one every `time.checkpoint_interval` and when it is interrupted"
    )]
    None {
        /// The output folder.
        dir: PathBuf,
    },
    /// Not a checkpoint, another format or another version.
    #[error("{path}: {message}")]
    Incompatible {
        /// The file.
        path: PathBuf,
        /// What it is instead.
        message: String,
    },
    /// Truncated or altered.
    #[error("{path} is damaged: {message}")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// What check failed.
        message: String,
    },
    /// The checkpoint does not belong to the case it is resumed with.
    #[error("{path}: {message}")]
    Mismatch {
        /// The file.
        path: PathBuf,
        /// What differs.
        message: String,
    },
}

/// The bytes of a checkpoint file holding `state`.
pub fn encode(state: &Checkpoint) -> Vec<u8> {
    let payload = postcard::to_stdvec(state).expect("the state serialises");
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT.to_le_bytes());
    out.extend_from_slice(&(VERSION.len() as u16).to_le_bytes());
    out.extend_from_slice(VERSION.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    out
}

/// Reads the checkpoint in `bytes` (from `path`, for messages).
pub fn decode(path: &Path, bytes: &[u8]) -> Result<Checkpoint<'static>, CheckpointError> {
    let incompatible = |message: String| CheckpointError::Incompatible {
        path: path.to_path_buf(),
        message,
    };
    let damaged = |message: &str| CheckpointError::Damaged {
        path: path.to_path_buf(),
        message: message.to_string(),
    };
    let mut r = Reader(bytes);
    if r.take(MAGIC.len()) != Some(&MAGIC[..]) {
        return Err(incompatible("is not an sphfsi checkpoint".into()));
    }
    let short = || damaged("it ends inside its header");
    let format = u32::from_le_bytes(r.array().ok_or_else(short)?);
    if format != FORMAT {
        return Err(incompatible(format!(
            "has checkpoint format {format}; this sphfsi ({VERSION}) reads format {FORMAT}"
        )));
    }
    let n = u16::from_le_bytes(r.array().ok_or_else(short)?) as usize;
    let version = r.take(n).ok_or_else(short)?;
    let version = String::from_utf8_lossy(version);
    if version != VERSION {
        return Err(incompatible(format!(
            "was written by sphfsi {version}; this is sphfsi {VERSION}, whose results would differ: resume it with sphfsi {version}"
        )));
    }
    let len = u64::from_le_bytes(r.array().ok_or_else(short)?);
    let crc = u32::from_le_bytes(r.array().ok_or_else(short)?);
    let payload = r.0;
    if payload.len() as u64 != len {
        return Err(damaged(&format!(
            "its state should have {len} bytes, the file holds {} (a write that did not finish?)",
            payload.len()
        )));
    }
    if crc32fast::hash(payload) != crc {
        return Err(damaged("its checksum does not match its contents"));
    }
    postcard::from_bytes(payload).map_err(|e| damaged(&format!("its state does not decode ({e})")))
}

/// A cursor over the header's bytes.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        if self.0.len() < n {
            return None;
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Some(head)
    }

    fn array<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.take(N).map(|b| b.try_into().expect("N bytes"))
    }
}
