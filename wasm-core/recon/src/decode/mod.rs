//! Photo ingest: JPEG and PNG to a BT.601 grey image at the working
//! resolution, EXIF orientation applied, EXIF FocalLengthIn35mmFilm read.
//!
//! One photo at a time: the full-size decode lives only inside
//! `decode_grey`, so memory does not grow with photo size times count.
//! Pixel limits are checked from the headers before anything is decoded.
//! A JPEG whose plan reduces it by a multiple of 2, 4 or 8 is decoded at
//! that fraction in the DCT domain (`scaled`) and never held at full size.

mod plan;
mod scaled;

pub use plan::{focal_full_px, plan_decode};

use crate::error::{ReconError, Result};
use crate::grid::{Grey, Rgb};
use crate::messages;
use crate::msg;
use image::ImageDecoder;
use std::io::Cursor;
use zune_core::bytestream::ZCursor;
use zune_core::colorspace::ColorSpace;
use zune_core::options::DecoderOptions;
use zune_jpeg::JpegDecoder;

/// Largest photo accepted, in pixels (a 100 megapixel camera is far beyond
/// what a clinic needs; anything larger is almost certainly a mistake).
pub const MAX_PIXELS: usize = 100_000_000;

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, ts_rs::TS)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    Jpeg,
    Png,
}

/// What the headers say about a photo, after EXIF orientation.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize, ts_rs::TS)]
pub struct PhotoInfo {
    pub format: Format,
    /// Size after orientation, full resolution.
    pub width: usize,
    pub height: usize,
    /// EXIF orientation, 1-8 (1 when absent).
    pub orientation: u8,
    /// EXIF FocalLengthIn35mmFilm, mm, when present and non-zero.
    pub focal_35mm: Option<f64>,
    /// EXIF Make and Model, when present ("Samsung SM-A135F"): the photo
    /// check names a photo taken with another camera.
    #[serde(default)]
    pub camera: Option<String>,
}

impl PhotoInfo {
    fn swaps_axes(&self) -> bool {
        self.orientation >= 5
    }
}

fn sniff(bytes: &[u8], name: &str) -> Result<Format> {
    if bytes.is_empty() {
        return Err(ReconError::input(name, messages::FILE_EMPTY.plain()));
    }
    if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        return Ok(Format::Jpeg);
    }
    if bytes.starts_with(&[0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A]) {
        return Ok(Format::Png);
    }
    if bytes.len() >= 12 && &bytes[4..8] == b"ftyp" {
        let brand = &bytes[8..12];
        if [b"heic", b"heix", b"hevc", b"mif1", b"msf1", b"heim", b"heis"].iter().any(|b| brand == *b) {
            return Err(ReconError::input(name, messages::HEIC.plain()));
        }
    }
    Err(ReconError::input(name, messages::NOT_AN_IMAGE.plain()))
}

fn exif_fields(raw: Vec<u8>) -> (u8, Option<f64>, Option<String>) {
    let Ok(exif) = exif::Reader::new().read_raw(raw) else {
        return (1, None, None);
    };
    let orientation = exif
        .get_field(exif::Tag::Orientation, exif::In::PRIMARY)
        .and_then(|f| f.value.get_uint(0))
        .filter(|&o| (1..=8).contains(&o))
        .unwrap_or(1) as u8;
    let focal = exif
        .get_field(exif::Tag::FocalLengthIn35mmFilm, exif::In::PRIMARY)
        .and_then(|f| f.value.get_uint(0))
        .filter(|&f| f > 0)
        .map(|f| f as f64);
    let text = |tag| {
        exif.get_field(tag, exif::In::PRIMARY).and_then(|f| match &f.value {
            exif::Value::Ascii(v) => v.first().map(|b| String::from_utf8_lossy(b).trim().to_string()),
            _ => None,
        })
    };
    let camera = camera_name(text(exif::Tag::Make), text(exif::Tag::Model));
    (orientation, focal, camera)
}

/// "Make Model", without the make repeated when the model starts with it
/// ("Canon" + "Canon EOS 200D"), None when neither is given.
fn camera_name(make: Option<String>, model: Option<String>) -> Option<String> {
    let make = make.filter(|m| !m.is_empty());
    let model = model.filter(|m| !m.is_empty());
    match (make, model) {
        (Some(a), Some(b)) if b.to_lowercase().starts_with(&a.to_lowercase()) => Some(b),
        (Some(a), Some(b)) => Some(format!("{a} {b}")),
        (a, b) => a.or(b),
    }
}

fn check_pixels(name: &str, w: usize, h: usize) -> Result<()> {
    if w == 0 || h == 0 {
        return Err(ReconError::input(name, messages::IMAGE_SIZE_ZERO.plain()));
    }
    if w.saturating_mul(h) > MAX_PIXELS {
        return Err(ReconError::input(
            name,
            msg!(messages::TOO_MANY_PIXELS, width = w, height = h, limit = MAX_PIXELS / 1_000_000),
        ));
    }
    Ok(())
}

fn jpeg_options() -> DecoderOptions {
    DecoderOptions::default()
        .jpeg_set_out_colorspace(ColorSpace::Luma)
        .set_max_width(1 << 16)
        .set_max_height(1 << 16)
        // Strict: a truncated or corrupt file is an error, not a grey smear.
        .set_strict_mode(true)
}

fn jpeg_problem(e: impl std::fmt::Display) -> crate::messages::Message {
    let msg = e.to_string();
    let lower = msg.to_lowercase();
    if lower.contains("no more bytes")
        || lower.contains("eof")
        || lower.contains("end of")
        || lower.contains("exhausted")
    {
        messages::JPEG_TRUNCATED.plain()
    } else {
        msg!(messages::JPEG_DAMAGED, detail = msg)
    }
}

/// Read the headers (size, orientation, focal length) without decoding pixels.
pub fn probe(bytes: &[u8], name: &str) -> Result<PhotoInfo> {
    let format = sniff(bytes, name)?;
    let (w, h, orientation, focal_35mm, camera) = match format {
        Format::Jpeg => {
            let mut dec = JpegDecoder::new_with_options(ZCursor::new(bytes), jpeg_options());
            dec.decode_headers().map_err(|e| ReconError::input(name, jpeg_problem(e)))?;
            let (w, h) = dec.dimensions().ok_or_else(|| ReconError::input(name, messages::JPEG_NO_SIZE.plain()))?;
            let (o, f, c) = dec.exif().map(|e| exif_fields(e.clone())).unwrap_or((1, None, None));
            (w, h, o, f, c)
        }
        Format::Png => {
            let mut dec = image::codecs::png::PngDecoder::new(Cursor::new(bytes))
                .map_err(|e| ReconError::input(name, msg!(messages::PNG_DAMAGED, detail = e.to_string())))?;
            let (w, h) = dec.dimensions();
            let (o, f, c) = dec.exif_metadata().ok().flatten().map(exif_fields).unwrap_or((1, None, None));
            (w as usize, h as usize, o, f, c)
        }
    };
    check_pixels(name, w, h)?;
    let mut info = PhotoInfo { format, width: w, height: h, orientation, focal_35mm, camera };
    if info.swaps_axes() {
        std::mem::swap(&mut info.width, &mut info.height);
    }
    Ok(info)
}

/// Box-average channel `c` of an 8-bit buffer of `channels` interleaved
/// channels by an integer factor (as `box_reduce` one plane).
fn box_reduce_channel(src: &[u8], w: usize, h: usize, factor: usize, channels: usize, c: usize) -> Grey {
    if channels == 1 && factor <= 1 {
        return Grey { width: w, height: h, data: src.to_vec() };
    }
    let factor = factor.max(1);
    let ow = w.div_ceil(factor);
    let oh = h.div_ceil(factor);
    let mut out = Grey::new(ow, oh);
    let mut sums = vec![0u32; ow];
    for oy in 0..oh {
        sums.iter_mut().for_each(|s| *s = 0);
        let y0 = oy * factor;
        let y1 = (y0 + factor).min(h);
        for y in y0..y1 {
            let row = &src[y * w * channels..(y + 1) * w * channels];
            for (ox, chunk) in row.chunks(factor * channels).enumerate() {
                // One channel (every photo's grey plane) without the stride.
                sums[ox] += if channels == 1 {
                    chunk.iter().map(|&v| v as u32).sum::<u32>()
                } else {
                    chunk.iter().skip(c).step_by(channels).map(|&v| v as u32).sum::<u32>()
                };
            }
        }
        let rows = (y1 - y0) as u32;
        for ox in 0..ow {
            let cols = (((ox + 1) * factor).min(w) - ox * factor) as u32;
            let n = rows * cols;
            out.data[oy * ow + ox] = ((sums[ox] + n / 2) / n) as u8;
        }
    }
    out
}

/// Box-average an 8-bit single-channel buffer by an integer factor. Partial
/// blocks at the right and bottom edges average the pixels they have.
pub(crate) fn box_reduce(src: &[u8], w: usize, h: usize, factor: usize) -> Grey {
    box_reduce_channel(src, w, h, factor, 1, 0)
}

/// Apply an EXIF orientation (1-8) so the image is upright.
pub fn orient(img: Grey, orientation: u8) -> Grey {
    if orientation <= 1 || orientation > 8 {
        return img;
    }
    let (w, h) = (img.width, img.height);
    let swap = orientation >= 5;
    let (ow, oh) = if swap { (h, w) } else { (w, h) };
    let mut out = Grey::new(ow, oh);
    for y in 0..h {
        for x in 0..w {
            // Where the stored pixel (x, y) goes in the upright image.
            let (nx, ny) = match orientation {
                2 => (w - 1 - x, y),
                3 => (w - 1 - x, h - 1 - y),
                4 => (x, h - 1 - y),
                5 => (y, x),
                6 => (h - 1 - y, x),
                7 => (h - 1 - y, w - 1 - x),
                8 => (y, w - 1 - x),
                _ => (x, y),
            };
            out.data[ny * ow + nx] = img.data[y * w + x];
        }
    }
    out
}

/// BT.601 luma of 8-bit RGB.
#[inline]
pub fn bt601(r: u8, g: u8, b: u8) -> u8 {
    ((299 * r as u32 + 587 * g as u32 + 114 * b as u32 + 500) / 1000) as u8
}

/// A PNG decoded whole, its size checked before the pixels are allocated;
/// a damaged header and a truncated body each get their own sentence.
fn png_image(bytes: &[u8], name: &str) -> Result<(image::DynamicImage, usize, usize)> {
    let dec = image::codecs::png::PngDecoder::new(Cursor::new(bytes))
        .map_err(|e| ReconError::input(name, msg!(messages::PNG_DAMAGED, detail = e.to_string())))?;
    let (w, h) = dec.dimensions();
    let (w, h) = (w as usize, h as usize);
    check_pixels(name, w, h)?;
    let img = image::DynamicImage::from_decoder(dec)
        .map_err(|e| ReconError::input(name, msg!(messages::PNG_TRUNCATED, detail = e.to_string())))?;
    Ok((img, w, h))
}

fn png_grey(bytes: &[u8], name: &str) -> Result<(Vec<u8>, usize, usize)> {
    let (img, w, h) = png_image(bytes, name)?;
    let grey: Vec<u8> = match img {
        image::DynamicImage::ImageLuma8(g) => g.into_raw(),
        image::DynamicImage::ImageLumaA8(g) => g.pixels().map(|p| p.0[0]).collect(),
        other => {
            let rgb = other.to_rgb8();
            rgb.pixels().map(|p| bt601(p.0[0], p.0[1], p.0[2])).collect()
        }
    };
    Ok((grey, w, h))
}

/// Area-average resampling to an exact size (the thesis's 309 x 232), used
/// after the integer box reduction has done most of the work.
pub fn resize_area(src: &Grey, ow: usize, oh: usize) -> Grey {
    if ow == src.width && oh == src.height {
        return src.clone();
    }
    // Separable: weights of source pixels covering each output pixel.
    fn weights(n_in: usize, n_out: usize) -> Vec<Vec<(usize, f32)>> {
        let s = n_in as f64 / n_out as f64;
        (0..n_out)
            .map(|o| {
                let a = o as f64 * s;
                let b = ((o + 1) as f64 * s).min(n_in as f64);
                let mut w = Vec::new();
                let mut i = a.floor() as usize;
                while (i as f64) < b && i < n_in {
                    let lo = (i as f64).max(a);
                    let hi = ((i + 1) as f64).min(b);
                    if hi > lo {
                        w.push((i, ((hi - lo) / (b - a)) as f32));
                    }
                    i += 1;
                }
                w
            })
            .collect()
    }
    let wx = weights(src.width, ow);
    let wy = weights(src.height, oh);
    let mut tmp = vec![0f32; ow * src.height];
    for y in 0..src.height {
        let row = &src.data[y * src.width..(y + 1) * src.width];
        for (ox, ws) in wx.iter().enumerate() {
            tmp[y * ow + ox] = ws.iter().map(|&(i, w)| row[i] as f32 * w).sum();
        }
    }
    let mut out = Grey::new(ow, oh);
    for (oy, ws) in wy.iter().enumerate() {
        for ox in 0..ow {
            let v: f32 = ws.iter().map(|&(j, w)| tmp[j * ow + ox] * w).sum();
            out.data[oy * ow + ox] = v.round().clamp(0.0, 255.0) as u8;
        }
    }
    out
}

/// How photos are reduced to the working resolution.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize, ts_rs::TS)]
pub struct DecodePlan {
    /// Integer box-reduction factor applied while decoding.
    pub factor: usize,
    /// Optional exact working width (height follows the aspect ratio).
    pub exact_width: Option<usize>,
}

impl DecodePlan {
    /// Working size for a photo of the given (oriented) full size.
    pub fn working_size(&self, width: usize, height: usize) -> (usize, usize) {
        match self.exact_width {
            Some(w) => (w, ((height as f64 * w as f64 / width as f64).round() as usize).max(1)),
            None => (width.div_ceil(self.factor.max(1)), height.div_ceil(self.factor.max(1))),
        }
    }
    /// Full-resolution pixels per working pixel.
    pub fn scale(&self, width: usize, height: usize) -> f64 {
        width as f64 / self.working_size(width, height).0 as f64
    }
}

/// Decode following a plan: box reduction, then exact resize if asked.
pub fn decode_planned(bytes: &[u8], name: &str, plan: &DecodePlan) -> Result<(PhotoInfo, Grey)> {
    let (info, g) = decode_grey(bytes, name, plan.factor)?;
    match plan.exact_width {
        Some(_) => {
            let (w, h) = plan.working_size(info.width, info.height);
            Ok((info, resize_area(&g, w, h)))
        }
        None => Ok((info, g)),
    }
}

/// Decode a photo to grey, reduce it by `factor` (box average), orient it.
pub fn decode_grey(bytes: &[u8], name: &str, factor: usize) -> Result<(PhotoInfo, Grey)> {
    decode_grey_by(bytes, name, factor, Dct::Scaled)
}

/// Whether a JPEG may be decoded at a fraction of its size in the DCT
/// domain where the factor allows (`Scaled`, what the pipeline does), or
/// is decoded whole and box-reduced (`Whole`: the reference it is checked
/// against).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dct {
    Scaled,
    Whole,
}

/// A JPEG decoded at 1/k of its size (k the DCT scale for `factor`) and
/// the factor left for `box_reduce`, when that applies.
fn jpeg_scaled(bytes: &[u8], factor: usize, dct: Dct) -> Option<(scaled::Scaled, usize, usize, usize)> {
    let k = scaled::dct_scale(factor);
    if dct == Dct::Whole || k == 1 {
        return None;
    }
    scaled::decode_scaled(bytes, k).map(|(pixels, w, h)| (pixels, w, h, factor / k))
}

/// `decode_grey`, choosing how a JPEG is decoded.
pub fn decode_grey_by(bytes: &[u8], name: &str, factor: usize, dct: Dct) -> Result<(PhotoInfo, Grey)> {
    let info = probe(bytes, name)?;
    let factor = factor.max(1);
    if info.format == Format::Jpeg {
        if let Some((pixels, w, h, left)) = jpeg_scaled(bytes, factor, dct) {
            let grey = match pixels {
                scaled::Scaled::Grey(g) => g,
                scaled::Scaled::Rgb(rgb) => rgb.chunks_exact(3).map(|p| bt601(p[0], p[1], p[2])).collect(),
            };
            let reduced = box_reduce(&grey, w, h, left);
            return Ok((info.clone(), orient(reduced, info.orientation)));
        }
    }
    let (raw, w, h) = match info.format {
        Format::Jpeg => {
            let mut dec = JpegDecoder::new_with_options(ZCursor::new(bytes), jpeg_options());
            let pixels = dec.decode().map_err(|e| ReconError::input(name, jpeg_problem(e)))?;
            let (w, h) = dec.dimensions().ok_or_else(|| ReconError::input(name, messages::JPEG_NO_SIZE.plain()))?;
            if pixels.len() != w * h {
                return Err(ReconError::input(name, messages::JPEG_LAYOUT.plain()));
            }
            (pixels, w, h)
        }
        Format::Png => png_grey(bytes, name)?,
    };
    let reduced = box_reduce(&raw, w, h, factor);
    drop(raw);
    Ok((info.clone(), orient(reduced, info.orientation)))
}

fn jpeg_ycc_options() -> DecoderOptions {
    jpeg_options().jpeg_set_out_colorspace(ColorSpace::YCbCr)
}

/// A working image as JPEG stores it: luma (exactly what `decode_planned`
/// gives) and the two chroma planes, full range (JFIF).
#[derive(Clone, Debug, PartialEq)]
pub struct Ycc {
    pub y: Grey,
    pub cb: Grey,
    pub cr: Grey,
}

impl Ycc {
    /// Box-averaged by `factor` (partial blocks at the right and bottom
    /// average what they have).
    pub fn reduced(&self, factor: usize) -> Ycc {
        let r = |g: &Grey| box_reduce(&g.data, g.width, g.height, factor.max(1));
        Ycc { y: r(&self.y), cb: r(&self.cb), cr: r(&self.cr) }
    }
    /// JFIF YCbCr to RGB (full range), clamped.
    pub fn to_rgb(&self) -> Rgb {
        let n = self.y.data.len();
        let mut data = Vec::with_capacity(n * 3);
        for i in 0..n {
            let y = self.y.data[i] as f32;
            let cb = self.cb.data[i] as f32 - 128.0;
            let cr = self.cr.data[i] as f32 - 128.0;
            let c = |v: f32| v.round().clamp(0.0, 255.0) as u8;
            data.extend_from_slice(&[c(y + 1.402 * cr), c(y - 0.344_136 * cb - 0.714_136 * cr), c(y + 1.772 * cb)]);
        }
        Rgb { width: self.y.width, height: self.y.height, data }
    }
}

/// RGB (interleaved) to the three JFIF planes.
fn rgb_to_ycc_planes(rgb: &[u8]) -> [Vec<u8>; 3] {
    let n = rgb.len() / 3;
    let (mut y, mut cb, mut cr) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for p in rgb.chunks_exact(3) {
        let (r, g, b) = (p[0] as f32, p[1] as f32, p[2] as f32);
        y.push(bt601(p[0], p[1], p[2]));
        cb.push((128.0 - 0.168_736 * r - 0.331_264 * g + 0.5 * b).round().clamp(0.0, 255.0) as u8);
        cr.push((128.0 + 0.5 * r - 0.418_688 * g - 0.081_312 * b).round().clamp(0.0, 255.0) as u8);
    }
    [y, cb, cr]
}

/// Decode a photo in colour following a plan (box reduction, EXIF
/// orientation, exact resize if asked), as luma and chroma planes. Its luma
/// is exactly `decode_planned`'s grey image (JPEG's own Y plane): the grey
/// segmentation is unchanged, and the chroma costs a third more decoding.
pub fn decode_planned_ycc(bytes: &[u8], name: &str, plan: &DecodePlan) -> Result<(PhotoInfo, Ycc)> {
    decode_planned_ycc_by(bytes, name, plan, Dct::Scaled)
}

/// `decode_planned_ycc`, choosing how a JPEG is decoded.
pub fn decode_planned_ycc_by(bytes: &[u8], name: &str, plan: &DecodePlan, dct: Dct) -> Result<(PhotoInfo, Ycc)> {
    let info = probe(bytes, name)?;
    let factor = plan.factor.max(1);
    let scaled = match info.format {
        Format::Jpeg => jpeg_scaled(bytes, factor, dct),
        Format::Png => None,
    };
    // Each plane is reduced straight from the decoder's output: a whole
    // decode is never copied into full-size planes as well.
    let reduced: [Grey; 3] = match (scaled, info.format) {
        (Some((scaled::Scaled::Grey(luma), w, h, left)), _) => reduce_planes(&[luma], w, h, left),
        (Some((scaled::Scaled::Rgb(rgb), w, h, left)), _) => {
            let planes = rgb_to_ycc_planes(&rgb);
            drop(rgb);
            reduce_planes(&planes, w, h, left)
        }
        (None, Format::Jpeg) => {
            let mut dec = JpegDecoder::new_with_options(ZCursor::new(bytes), jpeg_ycc_options());
            dec.decode_headers().map_err(|e| ReconError::input(name, jpeg_problem(e)))?;
            // zune-jpeg refuses to map a grey JPEG to YCbCr: decode its luma.
            if dec.input_colorspace() == Some(ColorSpace::Luma) {
                dec.set_options(jpeg_options());
            }
            let pixels = dec.decode().map_err(|e| ReconError::input(name, jpeg_problem(e)))?;
            let (w, h) = dec.dimensions().ok_or_else(|| ReconError::input(name, messages::JPEG_NO_SIZE.plain()))?;
            if pixels.len() == w * h {
                reduce_planes(&[pixels], w, h, factor)
            } else if pixels.len() == w * h * 3 {
                [0, 1, 2].map(|c| box_reduce_channel(&pixels, w, h, factor, 3, c))
            } else {
                return Err(ReconError::input(name, messages::JPEG_LAYOUT.plain()));
            }
        }
        (None, Format::Png) => {
            let (rgb, w, h) = png_rgb(bytes, name)?;
            let planes = rgb_to_ycc_planes(&rgb);
            drop(rgb);
            reduce_planes(&planes, w, h, factor)
        }
    };
    let [y, cb, cr] = reduced.map(|g| {
        let g = orient(g, info.orientation);
        match plan.exact_width {
            Some(_) => {
                let (ow, oh) = plan.working_size(info.width, info.height);
                resize_area(&g, ow, oh)
            }
            None => g,
        }
    });
    Ok((info, Ycc { y, cb, cr }))
}

/// Luma and chroma planes (or luma alone: a grey JPEG, chroma neutral)
/// box-reduced by `factor`.
fn reduce_planes(planes: &[Vec<u8>], w: usize, h: usize, factor: usize) -> [Grey; 3] {
    let y = planes
        .first()
        .map(|p| box_reduce(p, w, h, factor))
        .unwrap_or_else(|| Grey::new(w.div_ceil(factor), h.div_ceil(factor)));
    let chroma = |c: usize| {
        planes
            .get(c)
            .map(|p| box_reduce(p, w, h, factor))
            .unwrap_or_else(|| Grey { data: vec![128; y.data.len()], ..y.clone() })
    };
    let (cb, cr) = (chroma(1), chroma(2));
    [y, cb, cr]
}

fn png_rgb(bytes: &[u8], name: &str) -> Result<(Vec<u8>, usize, usize)> {
    let (img, w, h) = png_image(bytes, name)?;
    Ok((img.to_rgb8().into_raw(), w, h))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jpeg(w: u32, h: u32) -> Vec<u8> {
        let img = image::GrayImage::from_fn(w, h, |x, y| image::Luma([((x * 7 + y * 3) % 256) as u8]));
        let mut out = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, 95).encode_image(&img).expect("encode");
        out
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn box_reduce_averages_blocks_and_partial_edges() {
        let src: Vec<u8> = (0..15).map(|v| v as u8 * 10).collect(); // 5 x 3
        let g = box_reduce(&src, 5, 3, 2);
        assert_eq!((g.width, g.height), (3, 2));
        // block (0,0): 0,10,50,60 -> 30
        assert_eq!(g.get(0, 0), 30);
        // right column partial: 40, 90 -> 65
        assert_eq!(g.get(2, 0), 65);
        // bottom row partial: 100,110 -> 105
        assert_eq!(g.get(0, 1), 105);
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn orientation_6_rotates_clockwise() {
        // Stored 2 x 1: [a b]; orientation 6 means rotate 90 cw to display:
        // upright is 1 x 2 with a on top.
        let g = Grey { width: 2, height: 1, data: vec![1, 2] };
        let o = orient(g, 6);
        assert_eq!((o.width, o.height), (1, 2));
        assert_eq!(o.data, vec![1, 2]);
        let g = Grey { width: 2, height: 1, data: vec![1, 2] };
        let o = orient(g, 8);
        assert_eq!(o.data, vec![2, 1]);
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn decodes_jpeg_to_luma_and_reduces() {
        let bytes = jpeg(64, 48);
        let (info, g) = decode_grey(&bytes, "a.jpg", 4).expect("decode");
        assert_eq!((info.width, info.height), (64, 48));
        assert_eq!((g.width, g.height), (16, 12));
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn grey_jpeg_decodes_in_colour_as_its_luma() {
        // zune-jpeg refused Luma to YCbCr ("Unimplemented colorspace mapping").
        let bytes = jpeg(64, 48);
        let plan = DecodePlan { factor: 2, exact_width: None };
        let (_, ycc) = decode_planned_ycc(&bytes, "grey.jpg", &plan).expect("decode");
        let (_, grey) = decode_planned(&bytes, "grey.jpg", &plan).expect("decode");
        assert_eq!(ycc.y, grey);
        assert!(ycc.cb.data.iter().chain(&ycc.cr.data).all(|&v| v == 128));
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn truncated_jpeg_is_a_plain_error() {
        let bytes = jpeg(256, 256);
        let cut = &bytes[..bytes.len() / 2];
        let err = decode_grey(cut, "cut.jpg", 1).expect_err("must fail");
        let msg = err.to_string();
        assert!(msg.starts_with("cut.jpg: "), "{msg}");
        assert!(msg.contains("truncated") || msg.contains("damaged"), "{msg}");
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn not_an_image_names_the_file() {
        let err = probe(b"hello, world", "notes.txt").expect_err("must fail");
        assert_eq!(err.to_string(), "notes.txt: is not a JPEG or PNG image");
        let err = probe(b"", "empty.jpg").expect_err("must fail");
        assert!(err.to_string().contains("empty"));
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn heic_gets_advice() {
        let mut b = vec![0, 0, 0, 24];
        b.extend_from_slice(b"ftypheic");
        b.extend_from_slice(&[0; 16]);
        let err = probe(&b, "IMG_0001.HEIC").expect_err("must fail");
        assert!(err.to_string().contains("export it as JPEG"));
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn png_rgb_uses_bt601() {
        let img = image::RgbImage::from_pixel(4, 4, image::Rgb([200, 100, 50]));
        let mut out = Vec::new();
        img.write_to(&mut Cursor::new(&mut out), image::ImageFormat::Png).expect("png");
        let (_, g) = decode_grey(&out, "a.png", 1).expect("decode");
        assert_eq!(g.get(0, 0), bt601(200, 100, 50));
        assert_eq!(bt601(200, 100, 50), 124);
    }
}
