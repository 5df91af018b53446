//! From the scene to the photo file's pixels, as a phone does it: lens
//! vignetting over the whole photo, the photo's auto exposure and white
//! balance gains, seeded Gaussian sensor noise, 8 bit. Grey photos of a
//! colour scene are its BT.601 grey.
//!
//! A plain scene (model over the flat grey background) with a model colour
//! is tinted as it always was, `background + (grey - background) * tint`,
//! so sets made before issue 8 come out bit for bit the same.

use super::render::{render_scene, thread_count, Linear};
use super::vignette::Vignette;
use super::{gauss_table, RenderSettings, Rgb, Rng, Solid};
use recon::grid::Grey;

/// A finished photo, grey or RGB.
#[derive(Clone, Debug, PartialEq)]
pub enum Image {
    Grey(Grey),
    Rgb(Rgb),
}

impl Image {
    /// For [`crate::encode`].
    pub fn as_photo(&self) -> super::encode::Photo<'_> {
        match self {
            Image::Grey(g) => super::encode::Photo::Grey(g),
            Image::Rgb(c) => super::encode::Photo::Rgb(c),
        }
    }
}

/// Render one grey photo (8 bit). The noise of row j depends only on
/// (seed, view, j), so the photo is the same whatever the thread count.
pub fn render_view(solid: &Solid, s: &RenderSettings, view: usize) -> Grey {
    let data = finish(&render_scene(solid, s, view), s, view, 1);
    Grey { width: s.camera.width, height: s.camera.height, data }
}

/// Render one colour photo with the model coloured `tint` (0..1 per
/// channel, relative to the albedo), with independent seeded noise per
/// channel. Over the plain grey background its BT.601 grey is the grey
/// photo scaled by the luma of the tint above the background, plus noise.
pub fn render_view_rgb(solid: &Solid, s: &RenderSettings, view: usize, tint: [f64; 3]) -> Rgb {
    let s = RenderSettings { model_colour: tint, ..s.clone() };
    let data = finish(&render_scene(solid, &s, view), &s, view, 3);
    Rgb { width: s.camera.width, height: s.camera.height, data }
}

/// Render one photo, RGB when anything in it has colour (see
/// [`RenderSettings::photo_has_colour`]), grey otherwise.
pub fn render_photo(solid: &Solid, s: &RenderSettings, view: usize) -> Image {
    let (width, height) = (s.camera.width, s.camera.height);
    let ch = if s.photo_has_colour() { 3 } else { 1 };
    let data = finish(&render_scene(solid, s, view), s, view, ch);
    if ch == 3 {
        Image::Rgb(Rgb { width, height, data })
    } else {
        Image::Grey(Grey { width, height, data })
    }
}

/// Tint, vignetting, gains, noise and quantisation, in parallel over row
/// bands; `ch` output channels (1 grey, 3 RGB).
fn finish(img: &Linear, s: &RenderSettings, view: usize, ch: usize) -> Vec<u8> {
    let (w, h) = (s.camera.width, s.camera.height);
    let mut data = vec![0u8; w * h * ch];
    let table = gauss_table();
    let sigma = s.noise_sigma as f32;
    let bg = s.background as f32;
    let planes = &img.planes;
    let colour_scene = planes.len() == 3;
    // The plain scene's tint above the background level (as before issue 8).
    let tint = (s.is_plain_scene() && !colour_scene).then(|| s.model_colour.map(|c| c as f32));
    let gains = s.photo_gains(view);
    let chan = gains.channels().map(|g| g as f32);
    let grey_gain = gains.grey() as f32;
    let unit_gains = gains.is_one();
    let vignette = Vignette::new(s.vignette, w, h, s.camera.principal);
    let rows_per = h.div_ceil(thread_count(s.threads)).max(1);
    std::thread::scope(|sc| {
        for (ci, chunk) in data.chunks_mut(rows_per * w * ch).enumerate() {
            sc.spawn(move || {
                for (k, row) in chunk.chunks_mut(w * ch).enumerate() {
                    let j = ci * rows_per + k;
                    let at = |c: usize, i: usize| planes[c][j * w + i];
                    let mut rng = Rng::new(
                        s.seed
                            ^ (view as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15)
                            ^ (j as u64 + 1).wrapping_mul(0xC2B2_AE3D_27D4_EB4F),
                    );
                    let mut bits = 0u64;
                    for (q, px) in row.iter_mut().enumerate() {
                        let (i, c) = (q / ch, q % ch);
                        let mut v = match (ch, colour_scene) {
                            (1, false) if unit_gains => at(0, i),
                            (1, false) => at(0, i) * grey_gain,
                            (1, true) => {
                                0.299 * at(0, i) * chan[0] + 0.587 * at(1, i) * chan[1] + 0.114 * at(2, i) * chan[2]
                            }
                            (_, false) => {
                                let x = match tint {
                                    Some(t) => bg + (at(0, i) - bg) * t[c],
                                    None => at(0, i),
                                };
                                if unit_gains {
                                    x
                                } else {
                                    x * chan[c]
                                }
                            }
                            (_, true) => at(c, i) * chan[c],
                        };
                        if let Some(vig) = &vignette {
                            v *= vig.factor(i as f64 + 0.5, j as f64 + 0.5) as f32;
                        }
                        let n = if sigma > 0.0 {
                            if q % 4 == 0 {
                                bits = rng.next_u64();
                            }
                            let n = table[(bits & 0xFFFF) as usize];
                            bits >>= 16;
                            sigma * n
                        } else {
                            0.0
                        };
                        *px = (v + n).round().clamp(0.0, 255.0) as u8;
                    }
                }
            });
        }
    });
    data
}
