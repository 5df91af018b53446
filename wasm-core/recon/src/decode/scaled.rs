//! JPEG decoded at 1/2, 1/4 or 1/8 of its size in the DCT domain
//! (jpeg-decoder's reduced inverse transforms, as libjpeg's scaled
//! decoding): the photo is never held at full size, and the transform,
//! upsampling and planes cost a quarter or less.
//!
//! A reduced transform of 1/k gives each k x k block about its average
//! (the block's low frequencies), so it stands for the first 1/k of the
//! plan's box reduction: it is used only where the plan's factor is a
//! multiple of k, and `box_reduce` does the rest.

use jpeg_decoder::{Decoder, PixelFormat};
use std::io::Cursor;

/// The DCT scale for a box factor: the largest of 8, 4 and 2 dividing it,
/// else 1 (decode whole).
pub(crate) fn dct_scale(factor: usize) -> usize {
    [8, 4, 2].into_iter().find(|&s| factor.is_multiple_of(s)).unwrap_or(1)
}

/// Whether the headers (before the first scan) hold an Adobe APP14
/// segment: its colour transform may say the components are RGB or CMYK,
/// which the whole decode handles.
fn has_adobe_segment(bytes: &[u8]) -> bool {
    let mut i = 2;
    while i + 4 <= bytes.len() && bytes[i] == 0xFF {
        let marker = bytes[i + 1];
        if marker == 0xDA {
            return false;
        }
        if marker == 0xEE {
            return true;
        }
        i += 2 + u16::from_be_bytes([bytes[i + 2], bytes[i + 3]]) as usize;
    }
    false
}

/// A JPEG decoded at 1/`scale` of its stored size (rounded up): its grey
/// pixels for a grey JPEG, else its RGB (interleaved), as a whole decode
/// gives them. None where the reduced decode does not apply (an Adobe
/// segment, CMYK, a scale it would not give, sizes beyond its 16-bit
/// limit) or where it fails: the caller decodes whole, and a damaged
/// photo gets the whole decoder's sentence, as it did before.
///
/// RGB, not the stored Y, Cb and Cr: jpeg-decoder 0.3's untransformed
/// output (`ColorTransform::None`) lays each row out plane after plane and
/// overruns the row where a subsampled plane's width rounds up (an odd
/// scaled width), so the components are taken back from RGB
/// (`rgb_to_ycc_planes`, a grey level or so of rounding).
pub(crate) fn decode_scaled(bytes: &[u8], scale: usize) -> Option<(Scaled, usize, usize)> {
    if has_adobe_segment(bytes) {
        return None;
    }
    let mut dec = Decoder::new(Cursor::new(bytes));
    dec.read_info().ok()?;
    let info = dec.info()?;
    let (w, h) = (info.width as usize, info.height as usize);
    let (sw, sh) = (w.div_ceil(scale), h.div_ceil(scale));
    let (rw, rh) = (u16::try_from(sw).ok()?, u16::try_from(sh).ok()?);
    let got = dec.scale(rw, rh).ok()?;
    if (got.0 as usize, got.1 as usize) != (sw, sh) {
        return None;
    }
    let pixels = dec.decode().ok()?;
    match dec.info()?.pixel_format {
        PixelFormat::L8 if pixels.len() == sw * sh => Some((Scaled::Grey(pixels), sw, sh)),
        PixelFormat::RGB24 if pixels.len() == sw * sh * 3 => Some((Scaled::Rgb(pixels), sw, sh)),
        _ => None,
    }
}

/// What a scaled decode gives: one byte a pixel, or three (RGB).
pub(crate) enum Scaled {
    Grey(Vec<u8>),
    Rgb(Vec<u8>),
}
