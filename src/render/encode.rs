//! PNG encoding of a picture: 8-bit RGB (a picture is opaque, so its alpha channel carries
//! nothing) with the `png` crate's `Fast` compression, a DEFLATE tuned for PNG. tiny-skia's
//! own encoder writes RGBA at the default level, which costs several times as long for a
//! file about as small on these pictures, mostly flat background.

use tiny_skia::Pixmap;

/// The PNG file of `pix`.
pub fn png(pix: &Pixmap) -> Result<Vec<u8>, png::EncodingError> {
    let mut rgb = Vec::with_capacity(3 * pix.data().len() / 4);
    for px in pix.data().chunks_exact(4) {
        rgb.extend_from_slice(&px[..3]);
    }
    let mut out = Vec::with_capacity(rgb.len() / 8);
    let mut encoder = png::Encoder::new(&mut out, pix.width(), pix.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(&rgb)?;
    writer.finish()?;
    Ok(out)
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
