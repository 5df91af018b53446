//! Segmentation: grey photo -> silhouette mask -> signed distance map.
//!
//! * [`otsu_threshold`]: scikit-image's `threshold_otsu`, exactly.
//! * [`segment`] with [`ThresholdMode`]:
//!   - `Otsu`: skimage's Otsu (grey > t), then the cleaning below.
//!   - `Fixed(t)`: grey > t, then the cleaning.
//!   - `Auto` (default): robust to one-sided lighting on a black background.
//!     Seeds are pixels above Otsu; the region grows (8-connected) into
//!     pixels of the 3x3-smoothed image above a low threshold set from the
//!     background's own statistics (median/MAD of the dark class of the
//!     smoothed image: low = background + max(5 sigma, 3 grey levels)).
//!     The largest seeded region, holes filled, is then refined: in a band
//!     of 3 px around its boundary each pixel is re-thresholded at the local
//!     midpoint between the background level and the local object level
//!     (mean of the object's interior within 7 px), i.e. at 50 % coverage,
//!     so the edge sits where it is on the dark and on the lit side alike,
//!     and JPEG ringing or glow grown into by the low threshold is dropped.
//!     Done twice (the second pass measures the object level from the
//!     refined mask), then cleaned again.
//! * Cleaning: the largest 8-connected component, holes filled
//!   (4-connected background).
//! * [`signed_distance`] (binary) and [`signed_distance_subpixel`] (edge at
//!   50 % coverage from the grey levels).
//!
//! "No object" is an error naming the photo: nothing brighter than the
//! background (Otsu's bright class is < 0.1 % of the pixels, or its mean is
//! within max(20, 6 sigma) grey levels of the background), or a kept region
//! under 0.1 % of the image.

pub mod background;
mod components;
mod hysteresis;
mod otsu;
mod sdf;

pub use components::{fill_holes, largest_component};
pub use otsu::{histogram, otsu_float, otsu_threshold, otsu_threshold_counts};
pub use sdf::{signed_distance, signed_distance_subpixel};

use crate::grid::{Grey, Mask};
use crate::{messages, msg, ReconError, Result};
use hysteresis::{background_stats, bbox, crop, hysteresis, refine_midpoint, smooth16, Background, WORK_MARGIN};

/// How the silhouette threshold is chosen (`--threshold otsu|auto|0-255`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ThresholdMode {
    /// scikit-image's Otsu threshold, then cleaning (the thesis method).
    Otsu,
    /// Hysteresis from Otsu seeds down to a background-noise threshold, edge
    /// refined at the local 50 % level: robust to side lighting.
    #[default]
    Auto,
    /// grey > t, then cleaning.
    Fixed(u8),
}

impl ThresholdMode {
    /// Parses `otsu`, `auto` or a grey level `0`..`255` (the `--threshold`
    /// flag).
    pub fn parse(s: &str) -> Result<Self> {
        let t = s.trim();
        match t.to_ascii_lowercase().as_str() {
            "otsu" => Ok(ThresholdMode::Otsu),
            "auto" => Ok(ThresholdMode::Auto),
            _ => t.parse::<u8>().map(ThresholdMode::Fixed).map_err(|_| {
                ReconError::parameter(
                    "threshold",
                    format!("expected otsu, auto or a grey level from 0 to 255, got \"{s}\""),
                )
            }),
        }
    }
}

/// A cleaned silhouette and the figures it was made from (grey levels).
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// The kept object: one 8-connected component, no holes.
    pub mask: Mask,
    /// The main (high) threshold: foreground seeds are grey > threshold.
    pub threshold: f64,
    /// `Auto` only: the low (growth) threshold on the 3x3-smoothed image.
    pub low_threshold: Option<f64>,
    /// Robust background grey level (dark class).
    pub background: f64,
    /// Background noise sigma, grey levels (raw pixels).
    pub noise: f64,
    /// The kept component touches the image border.
    pub touches_edge: bool,
    /// Pixels in the mask.
    pub area_px: usize,
    /// Auto mode: the whole region hysteresis grew, dim Lambert rim
    /// included, before the mask was cut at the local midpoint. The
    /// sub-pixel distance map starts from it: under frontal light the rim
    /// is the object's true edge, and the midpoint cut lies inside it.
    pub rim: Option<Mask>,
}

/// Otsu's bright class must hold at least this fraction of the pixels, and
/// so must the kept object.
const MIN_OBJECT_FRACTION: f64 = 0.001;
/// Minimum contrast (grey levels) between Otsu's bright-class mean and the
/// background, and its multiple of the noise sigma.
const MIN_CONTRAST: f64 = 20.0;
const MIN_CONTRAST_SIGMA: f64 = 6.0;
/// Low threshold: background + max(LOW_K * smoothed noise, LOW_MARGIN).
const LOW_K: f64 = 5.0;
const LOW_MARGIN: f64 = 3.0;

/// Thresholds `grey`, keeps the largest 8-connected component and fills its
/// holes. `name` (the photo's file name) goes into errors.
pub fn segment(grey: &Grey, mode: ThresholdMode, name: &str) -> Result<Segmentation> {
    let (w, h) = (grey.width, grey.height);
    let n = w * h;
    if n == 0 || grey.data.len() != n {
        return Err(ReconError::input(
            name,
            format!("the image is empty or malformed ({} x {}, {} values)", w, h, grey.data.len()),
        ));
    }
    let hist = histogram(&grey.data);
    let otsu = otsu_threshold_counts(&hist);
    let split = match mode {
        ThresholdMode::Fixed(t) => t as usize,
        _ => otsu as usize,
    };
    let mut bg = background_stats(&hist, split, 1.0).unwrap_or(Background { level: 0.0, noise: 0.5 });
    // The noise from neighbour differences is not inflated by an uneven
    // background; the histogram's spread is the fallback.
    if let Some(n) = difference_noise_of(grey, |i| grey.data[i] as u16, 1.0, split as f64) {
        bg.noise = n;
    }

    let mut rim = None;
    let (mask, threshold, low_threshold) = match mode {
        ThresholdMode::Fixed(t) => {
            let raw = threshold_mask(grey, t as f64);
            (clean(&raw), t as f64, None)
        }
        ThresholdMode::Otsu | ThresholdMode::Auto => {
            check_histogram(&hist, otsu, &bg, n, name)?;
            if mode == ThresholdMode::Otsu {
                (clean(&threshold_mask(grey, otsu)), otsu, None)
            } else {
                let g16 = smooth16(grey);
                let mut h16 = vec![0u64; 16 * 255 + 1];
                for &g in &g16 {
                    h16[g as usize] += 1;
                }
                let bg16 = background_stats(&h16, split * 16 + 15, 16.0).unwrap_or(bg);
                let noise16 = difference_noise(grey, &g16, otsu).unwrap_or(bg16.noise);
                let low = (bg16.level + (LOW_K * noise16).max(LOW_MARGIN)).min(otsu);
                let grown = fill_holes(&hysteresis(grey, &g16, otsu, low));
                let refined = refine(&g16, &grown, bg.level);
                rim = Some(grown);
                (refined, otsu, Some(low))
            }
        }
    };
    let area_px = mask.count();
    if (area_px as f64) < MIN_OBJECT_FRACTION * n as f64 || area_px == 0 {
        let why = match mode {
            ThresholdMode::Fixed(t) => {
                msg!(messages::NO_OBJECT_ABOVE_THRESHOLD, pixels = area_px, threshold = t as usize)
            }
            _ => msg!(messages::NO_OBJECT_REGION_SMALL, pixels = area_px, total = n),
        };
        return Err(ReconError::input(name, why));
    }
    Ok(Segmentation {
        rim,
        touches_edge: components::touches_border(&mask),
        mask,
        threshold,
        low_threshold,
        background: bg.level,
        noise: bg.noise,
        area_px,
    })
}

/// Lag between the pixels whose differences measure the noise: beyond the
/// 3x3 smoothing's reach, so the differences of white noise are
/// uncorrelated, and short enough that a background gradient adds little.
const NOISE_LAG: usize = 4;

/// Noise sigma of the smoothed image (grey levels) from the median absolute
/// horizontal difference at NOISE_LAG between dark-class pixels: unlike
/// the spread of the background histogram, it is not inflated by an uneven
/// background (vignetting, a cloth lit unevenly). `None` if there are no
/// such pairs.
fn difference_noise(grey: &Grey, g16: &[u16], split: f64) -> Option<f64> {
    difference_noise_of(grey, |i| g16[i], 16.0, split)
}

/// As `difference_noise` for any per-pixel value `v(i)` in `scale` units
/// per grey level (values up to 4080).
fn difference_noise_of(grey: &Grey, v: impl Fn(usize) -> u16, scale: f64, split: f64) -> Option<f64> {
    let (w, h) = (grey.width, grey.height);
    if w <= NOISE_LAG {
        return None;
    }
    let mut hist = vec![0u64; 16 * 255 + 1];
    let mut total = 0u64;
    // Every other row: plenty of pairs, half the cost.
    for y in (0..h).step_by(2) {
        let row = y * w;
        let gr = &grey.data[row..row + w];
        for x in 0..w - NOISE_LAG {
            if (gr[x] as f64) <= split && (gr[x + NOISE_LAG] as f64) <= split {
                let d = v(row + x).abs_diff(v(row + x + NOISE_LAG)).min(16 * 255);
                hist[d as usize] += 1;
                total += 1;
            }
        }
    }
    if total == 0 {
        return None;
    }
    let mut acc = 0u64;
    let mut med = 0usize;
    for (d, &c) in hist.iter().enumerate() {
        acc += c;
        if 2 * acc >= total {
            med = d;
            break;
        }
    }
    // MAD of a difference of two independent values = sqrt(2) x theirs.
    Some((1.4826 * med as f64 / std::f64::consts::SQRT_2 / scale).max(0.5 / scale))
}

fn threshold_mask(grey: &Grey, t: f64) -> Mask {
    let mut m = Mask::new(grey.width, grey.height);
    for (o, &g) in m.data.iter_mut().zip(&grey.data) {
        *o = (g as f64 > t) as u8;
    }
    m
}

/// The midpoint refinement (twice) and cleaning, done in the mask's
/// bounding box plus a margin: nothing outside it can change (the grown mask
/// is one component, the band is within BAND_R of it), and hole filling in
/// the crop agrees with the whole image because the crop's border is either
/// background connected to the outside or the image border.
fn refine(g16: &[u16], grown: &Mask, background: f64) -> Mask {
    let (w, h) = (grown.width, grown.height);
    let Some(r) = bbox(grown, WORK_MARGIN) else { return grown.clone() };
    let sub_g = crop(g16, w, r);
    let mut m = Mask { width: r.width(), height: r.height(), data: crop(&grown.data, w, r) };
    for _ in 0..2 {
        m = clean(&refine_midpoint(&sub_g, &m, background));
    }
    let mut out = Mask::new(w, h);
    for y in 0..r.height() {
        out.data[(r.y0 + y) * w + r.x0..(r.y0 + y) * w + r.x1]
            .copy_from_slice(&m.data[y * r.width()..(y + 1) * r.width()]);
    }
    out
}

/// Largest component, holes filled.
fn clean(mask: &Mask) -> Mask {
    fill_holes(&largest_component(mask))
}

/// Errors out when the histogram shows no object brighter than the
/// background.
fn check_histogram(hist: &[u64; 256], otsu: f64, bg: &Background, n: usize, name: &str) -> Result<()> {
    let t = otsu as usize;
    let (mut cnt, mut sum) = (0u64, 0f64);
    for (v, &c) in hist.iter().enumerate().skip(t + 1) {
        cnt += c;
        sum += v as f64 * c as f64;
    }
    if (cnt as f64) < MIN_OBJECT_FRACTION * n as f64 {
        return Err(ReconError::input(
            name,
            msg!(messages::NO_OBJECT_OTSU_FEW, pixels = cnt as usize, total = n, threshold = t),
        ));
    }
    let fg_mean = sum / cnt as f64;
    let need = MIN_CONTRAST.max(MIN_CONTRAST_SIGMA * bg.noise);
    if fg_mean - bg.level < need {
        return Err(ReconError::input(
            name,
            msg!(
                messages::NO_OBJECT_LOW_CONTRAST,
                mean = fg_mean,
                above = fg_mean - bg.level,
                background = bg.level,
                need = need
            ),
        ));
    }
    Ok(())
}
