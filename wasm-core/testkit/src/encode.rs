//! Photo files: JPEG and PNG carrying a minimal EXIF block (Orientation, and
//! FocalLengthIn35mmFilm in the Exif SubIFD), written by `image`'s own
//! encoders (`ImageEncoder::set_exif_metadata`: an APP1 segment after the
//! JFIF APP0 in a JPEG, an `eXIf` chunk in a PNG). `image` takes the EXIF as
//! raw TIFF bytes and builds no tags, so the block itself is made here.
//! Optionally store the pixels rotated (Orientation 6 or 8) the way phones
//! do, to exercise EXIF handling.

use super::Rgb;
use image::ImageEncoder;
use recon::error::{ReconError, Result};
use recon::grid::Grey;

/// CIPA DC-008 diagonal of the 36 x 24 mm frame.
pub const DIAGONAL_35MM: f64 = 43.266_615_305_567_87;

/// 35 mm equivalent focal length of `focal_px` on a width x height image.
pub fn focal_35mm_from_px(focal_px: f64, width: usize, height: usize) -> f64 {
    let diag = ((width * width + height * height) as f64).sqrt();
    focal_px / diag * DIAGONAL_35MM
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExifInfo {
    /// EXIF Orientation (1 upright, 6 stored rotated: display turns it 90°
    /// clockwise, 8: display turns it 90° counter-clockwise).
    pub orientation: u16,
    /// FocalLengthIn35mmFilm, whole millimetres (EXIF stores an integer).
    pub focal_35mm: Option<u16>,
}

/// The TIFF structure of an EXIF block (little endian): IFD0 with
/// Orientation and the Exif SubIFD pointer; SubIFD with ExifVersion and
/// FocalLengthIn35mmFilm.
pub fn tiff_block(info: &ExifInfo) -> Vec<u8> {
    let mut t: Vec<u8> = Vec::new();
    t.extend_from_slice(b"II");
    t.extend_from_slice(&42u16.to_le_bytes());
    t.extend_from_slice(&8u32.to_le_bytes());
    let entry = |t: &mut Vec<u8>, tag: u16, typ: u16, count: u32, value: [u8; 4]| {
        t.extend_from_slice(&tag.to_le_bytes());
        t.extend_from_slice(&typ.to_le_bytes());
        t.extend_from_slice(&count.to_le_bytes());
        t.extend_from_slice(&value);
    };
    let short = |v: u16| -> [u8; 4] {
        let b = v.to_le_bytes();
        [b[0], b[1], 0, 0]
    };
    // IFD0 at 8: 2 entries -> 2 + 24 + 4 = 30 bytes; SubIFD at 38.
    let sub_offset: u32 = 8 + 2 + 2 * 12 + 4;
    t.extend_from_slice(&2u16.to_le_bytes());
    entry(&mut t, 0x0112, 3, 1, short(info.orientation));
    entry(&mut t, 0x8769, 4, 1, sub_offset.to_le_bytes());
    t.extend_from_slice(&0u32.to_le_bytes());
    let n: u16 = if info.focal_35mm.is_some() { 2 } else { 1 };
    t.extend_from_slice(&n.to_le_bytes());
    entry(&mut t, 0x9000, 7, 4, *b"0230");
    if let Some(f) = info.focal_35mm {
        entry(&mut t, 0xA405, 3, 1, short(f));
    }
    t.extend_from_slice(&0u32.to_le_bytes());
    t
}

/// Pixels to encode: grey or RGB, upright.
#[derive(Clone, Copy, Debug)]
pub enum Photo<'a> {
    Grey(&'a Grey),
    Rgb(&'a Rgb),
}

impl Photo<'_> {
    fn parts(&self) -> (usize, usize, usize, &[u8]) {
        match self {
            Photo::Grey(g) => (g.width, g.height, 1, &g.data),
            Photo::Rgb(c) => (c.width, c.height, 3, &c.data),
        }
    }
}

/// Rotate the upright image so that a viewer applying `orientation` shows it
/// upright again (6: stored turned 90° counter-clockwise; 8: clockwise).
pub fn store_rotated(img: &Grey, orientation: u16) -> Result<Grey> {
    let (w, h, data) = rotate_pixels(Photo::Grey(img), orientation)?;
    Ok(Grey { width: w, height: h, data })
}

/// (stored width, stored height, pixels) for an orientation.
fn rotate_pixels(photo: Photo<'_>, orientation: u16) -> Result<(usize, usize, Vec<u8>)> {
    let (w, h, ch, src) = photo.parts();
    match orientation {
        1 => Ok((w, h, src.to_vec())),
        6 | 8 => {
            let mut out = vec![0u8; w * h * ch];
            for y in 0..h {
                for x in 0..w {
                    // Stored pixel (sx, sy) in an h-wide, w-high image.
                    let (sx, sy) = if orientation == 6 { (y, w - 1 - x) } else { (h - 1 - y, x) };
                    let (d, s) = ((sy * h + sx) * ch, (y * w + x) * ch);
                    out[d..d + ch].copy_from_slice(&src[s..s + ch]);
                }
            }
            Ok((h, w, out))
        }
        _ => Err(ReconError::parameter("orientation", "must be 1, 6 or 8")),
    }
}

/// JPEG of an upright grey image, stored as `info.orientation` says, with
/// its EXIF in an APP1 segment.
pub fn encode_jpeg(img: &Grey, quality: u8, info: &ExifInfo) -> Result<Vec<u8>> {
    encode_jpeg_photo(Photo::Grey(img), quality, info)
}

/// [`encode_jpeg`] for grey or RGB pixels.
pub fn encode_jpeg_photo(photo: Photo<'_>, quality: u8, info: &ExifInfo) -> Result<Vec<u8>> {
    if !(1..=100).contains(&quality) {
        return Err(ReconError::parameter("quality", "must be between 1 and 100"));
    }
    let (sw, sh, data) = rotate_pixels(photo, info.orientation)?;
    let mut jpg = Vec::new();
    let mut enc = image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpg, quality);
    enc.set_exif_metadata(tiff_block(info)).map_err(|e| ReconError::input("jpeg", format!("takes no EXIF ({e})")))?;
    enc.write_image(&data, sw as u32, sh as u32, colour_type(photo))
        .map_err(|e| ReconError::input("jpeg", format!("could not be encoded ({e})")))?;
    Ok(jpg)
}

/// PNG of an upright grey image, stored as `info.orientation` says, with an
/// `eXIf` chunk before the image data.
pub fn encode_png(img: &Grey, info: &ExifInfo) -> Result<Vec<u8>> {
    encode_png_photo(Photo::Grey(img), info)
}

/// [`encode_png`] for grey or RGB pixels.
pub fn encode_png_photo(photo: Photo<'_>, info: &ExifInfo) -> Result<Vec<u8>> {
    let (sw, sh, data) = rotate_pixels(photo, info.orientation)?;
    let mut png = Vec::new();
    let mut enc = image::codecs::png::PngEncoder::new(&mut png);
    enc.set_exif_metadata(tiff_block(info)).map_err(|e| ReconError::input("png", format!("takes no EXIF ({e})")))?;
    enc.write_image(&data, sw as u32, sh as u32, colour_type(photo))
        .map_err(|e| ReconError::input("png", format!("could not be encoded ({e})")))?;
    Ok(png)
}

fn colour_type(photo: Photo<'_>) -> image::ExtendedColorType {
    match photo {
        Photo::Grey(_) => image::ExtendedColorType::L8,
        Photo::Rgb(_) => image::ExtendedColorType::Rgb8,
    }
}
