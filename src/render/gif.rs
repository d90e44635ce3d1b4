//! The animation: one GIF frame per rendered picture, each quantised to its own palette
//! (NeuQuant, from the `gif` crate) on the worker that drew it, written in order.

use super::error::RenderError;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use tiny_skia::Pixmap;

/// NeuQuant's sampling factor, 1 (best) to 30 (fastest). A frame has few colours (one
/// colour map's, grey, black, white and their blends), which the fastest sampling still
/// finds; at the crate's default of 10 the quantisation takes two thirds of a frame's time.
const SPEED: i32 = 30;

/// The indexed GIF frame of `pix`, shown for `delay` hundredths of a second.
pub fn frame(pix: &Pixmap, delay: u16) -> gif::Frame<'static> {
    // The picture is opaque, so its premultiplied bytes are the straight RGBA GIF needs.
    let mut rgba = pix.data().to_vec();
    let mut f =
        gif::Frame::from_rgba_speed(pix.width() as u16, pix.height() as u16, &mut rgba, SPEED);
    f.delay = delay;
    f
}

/// A GIF file being written.
pub struct GifWriter {
    path: PathBuf,
    encoder: gif::Encoder<BufWriter<File>>,
}

impl GifWriter {
    /// Creates `path` for a `w` × `h` animation that loops.
    pub fn create(path: &Path, w: u32, h: u32) -> Result<Self, RenderError> {
        let err = |e: std::io::Error| RenderError::write(path, e);
        let file = File::create(path).map_err(err)?;
        let mut encoder = gif::Encoder::new(BufWriter::new(file), w as u16, h as u16, &[])
            .map_err(|e| RenderError::write(path, std::io::Error::other(e)))?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(|e| RenderError::write(path, std::io::Error::other(e)))?;
        Ok(Self {
            path: path.to_path_buf(),
            encoder,
        })
    }

    /// Appends one frame.
    pub fn push(&mut self, f: &gif::Frame<'_>) -> Result<(), RenderError> {
        self.encoder
            .write_frame(f)
            .map_err(|e| RenderError::write(&self.path, std::io::Error::other(e)))
    }

    /// Writes the trailer and flushes.
    pub fn finish(self) -> Result<(), RenderError> {
        let path = self.path;
        let mut out = self
            .encoder
            .into_inner()
            .map_err(|e| RenderError::write(&path, std::io::Error::other(e)))?;
        std::io::Write::flush(&mut out).map_err(|e| RenderError::write(&path, e))
    }
}
