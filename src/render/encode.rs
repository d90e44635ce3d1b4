//! PNG encoding of a picture: 8-bit RGB (a picture is opaque, so its alpha channel carries
//! nothing) with the `png` crate's `Fast` compression, a DEFLATE tuned for PNG. tiny-skia's
//! own encoder writes RGBA at the default level, which costs several times as long for a
//! file about as small on these pictures, mostly flat background.

use tiny_skia::Pixmap;

/// The PNG file of `pix`.
pub fn png(pix: &Pixmap) -> Result<Vec<u8>, png::EncodingError> {
    let mut buffers = Buffers::default();
    png_into(pix, &mut buffers)?;
    Ok(buffers.file)
}

/// The buffers of one encoding, kept by a caller that encodes picture after picture: a
/// fresh buffer of a picture's size is new memory, whose page faults cost as much as the
/// encoding.
#[derive(Debug, Default)]
pub struct Buffers {
    rgb: Vec<u8>,
    /// The PNG file.
    pub file: Vec<u8>,
}

/// Encodes `pix` into `b.file`.
pub fn png_into(pix: &Pixmap, b: &mut Buffers) -> Result<(), png::EncodingError> {
    // Sized once, then filled by fixed-size copies the compiler unrolls (pushing pixel by
    // pixel checks the capacity each time and took a quarter of a picture's time).
    b.rgb.resize(3 * (pix.width() * pix.height()) as usize, 0);
    for (d, s) in b.rgb.chunks_exact_mut(3).zip(pix.data().chunks_exact(4)) {
        d.copy_from_slice(&s[..3]);
    }
    b.file.clear();
    let mut encoder = png::Encoder::new(&mut b.file, pix.width(), pix.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&b.rgb)?;
    writer.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pixels_come_back() {
        let mut pix = Pixmap::new(7, 5).unwrap();
        pix.fill(tiny_skia::Color::from_rgba8(10, 200, 30, 255));
        pix.data_mut()[4 * 12..4 * 12 + 4].copy_from_slice(&[255, 0, 128, 255]);
        let back = Pixmap::decode_png(&png(&pix).unwrap()).unwrap();
        assert_eq!(back.data(), pix.data());
    }
}
