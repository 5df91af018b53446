//! The robust (`Auto`) segmentation: background statistics, hysteresis
//! growth from Otsu seeds, and the local-midpoint edge refinement. Also the
//! smoothing and box-sum helpers the sub-pixel distance map shares.

use super::components::largest_where;
use crate::grid::{Grey, Mask};

/// Robust statistics of the dark (background) class.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Background {
    /// Robust mean grey of the background (mean within 3 sigma of the median).
    pub level: f64,
    /// Noise sigma (1.4826 * MAD), at least 0.5 grey levels.
    pub noise: f64,
}

/// Robust statistics of the values `0..=split` of a histogram, `scale`
/// units per grey level (1 for raw grey, 16 for the smoothed image). `None`
/// if the class is empty.
///
/// The dark class also holds the shaded side of the object (brighter than
/// the background), so the statistics are sigma-clipped: start from the
/// median and MAD, then three times take the median within 3 sigma and the
/// noise from the *lower* half-width (1.4826 x the median deviation of the
/// values below the centre), which the brighter object cannot inflate. The
/// level is the mean within 3 sigma of the centre.
pub(crate) fn background_stats(hist: &[u64], split: usize, scale: f64) -> Option<Background> {
    let split = split.min(hist.len().saturating_sub(1));
    let class = &hist[..=split];
    if class.iter().all(|&c| c == 0) {
        return None;
    }
    // Median of the values in [a, b] (inclusive).
    let median = |a: usize, b: usize| -> usize {
        let total: u64 = class[a..=b].iter().sum();
        let mut acc = 0u64;
        for (i, &c) in class.iter().enumerate().take(b + 1).skip(a) {
            acc += c;
            if 2 * acc >= total && total > 0 {
                return i;
            }
        }
        a
    };
    let mut c = median(0, split);
    // Initial MAD (two-sided).
    let mut dev = vec![0u64; class.len()];
    for (v, &n) in class.iter().enumerate() {
        dev[v.abs_diff(c)] += n;
    }
    let total: u64 = class.iter().sum();
    let mut acc = 0u64;
    let mut mad = 0usize;
    for (d, &n) in dev.iter().enumerate() {
        acc += n;
        if 2 * acc >= total {
            mad = d;
            break;
        }
    }
    let floor = 0.5 * scale;
    let mut sigma = (1.4826 * mad as f64).max(floor);
    for _ in 0..3 {
        let half = (3.0 * sigma).ceil() as usize;
        let (a, b) = (c.saturating_sub(half), (c + half).min(split));
        c = median(a, b);
        // Lower half-width: median of c - v over a <= v <= c.
        let below: u64 = class[a..=c].iter().sum();
        let mut acc = 0u64;
        let mut d = 0usize;
        for v in (a..=c).rev() {
            acc += class[v];
            if 2 * acc >= below {
                d = c - v;
                break;
            }
        }
        sigma = (1.4826 * d as f64).max(floor);
    }
    let half = (3.0 * sigma).ceil() as usize;
    let (a, b) = (c.saturating_sub(half), (c + half).min(split));
    let (mut s, mut n) = (0f64, 0f64);
    for (v, &k) in class.iter().enumerate().take(b + 1).skip(a) {
        s += v as f64 * k as f64;
        n += k as f64;
    }
    let level = if n > 0.0 { s / n / scale } else { c as f64 / scale };
    Some(Background { level, noise: sigma / scale })
}

/// 3x3 binomial smoothing ([1 2 1] x [1 2 1]), edges replicated, result
/// scaled by 16 (exact integers, 0..=4080).
pub(crate) fn smooth16(grey: &Grey) -> Vec<u16> {
    let (w, h) = (grey.width, grey.height);
    let mut tmp = vec![0u16; w * h];
    for y in 0..h {
        let r = &grey.data[y * w..(y + 1) * w];
        let t = &mut tmp[y * w..(y + 1) * w];
        for x in 0..w {
            let l = r[x.saturating_sub(1)] as u16;
            let c = r[x] as u16;
            let rr = r[(x + 1).min(w - 1)] as u16;
            t[x] = l + 2 * c + rr;
        }
    }
    let mut out = vec![0u16; w * h];
    for y in 0..h {
        let up = &tmp[y.saturating_sub(1) * w..][..w];
        let mid = &tmp[y * w..][..w];
        let dn = &tmp[(y + 1).min(h - 1) * w..][..w];
        let o = &mut out[y * w..][..w];
        for x in 0..w {
            o[x] = up[x] + 2 * mid[x] + dn[x];
        }
    }
    out
}

/// Chessboard band half-width around the mask boundary that the midpoint
/// refinement re-thresholds, and the depths used for the local object level.
pub(crate) const BAND_R: usize = 3;
/// A mask pixel is "core" when its (2*CORE_R+1)^2 window is all mask: it is
/// then at least CORE_R+1 px from the boundary, clear of the blur ramp.
pub(crate) const CORE_R: usize = 3;
/// Window half-width over which the local object level is averaged.
pub(crate) const LEVEL_R: usize = 7;
/// Sampling step within the level window.
const LEVEL_STEP: usize = 2;

/// Chessboard erosion: 1 where the (2r+1)^2 window (clipped to the image)
/// holds only pixels equal to `value`. Separable running counts, O(pixels).
pub(crate) fn erode(data: &[u8], w: usize, h: usize, r: usize, value: bool) -> Vec<u8> {
    // Row pass by runs: in a run [a, b) of matching pixels, x is eroded iff
    // its clipped window [max(0, x-r), min(w-1, x+r)] lies inside the run.
    let mut rows = vec![0u8; w * h];
    for y in 0..h {
        let s = &data[y * w..(y + 1) * w];
        let t = &mut rows[y * w..(y + 1) * w];
        let mut x = 0;
        while x < w {
            if (s[x] != 0) != value {
                x += 1;
                continue;
            }
            let a = x;
            while x < w && (s[x] != 0) == value {
                x += 1;
            }
            let b = x;
            let lo = if a == 0 { 0 } else { a + r };
            let hi = if b == w { w } else { b.saturating_sub(r) };
            if lo < hi {
                t[lo..hi].fill(1);
            }
        }
    }
    let mut out = vec![0u8; w * h];
    let mut bad = vec![0u32; w];
    for y in 0..=r.min(h - 1) {
        for (b, &t) in bad.iter_mut().zip(&rows[y * w..(y + 1) * w]) {
            *b += 1 - t as u32;
        }
    }
    for y in 0..h {
        for (o, &b) in out[y * w..(y + 1) * w].iter_mut().zip(&bad) {
            *o = (b == 0) as u8;
        }
        if y + r + 1 < h {
            for (b, &t) in bad.iter_mut().zip(&rows[(y + r + 1) * w..(y + r + 2) * w]) {
                *b += 1 - t as u32;
            }
        }
        if y >= r {
            for (b, &t) in bad.iter_mut().zip(&rows[(y - r) * w..(y - r + 1) * w]) {
                *b -= 1 - t as u32;
            }
        }
    }
    out
}

/// The band around the mask boundary (pixels within BAND_R, chessboard, of
/// both classes) and the local object grey level (x16, as `smooth16`) at
/// each band pixel: the mean smoothed grey of core mask pixels (whose
/// CORE_R window is all mask, so clear of the blur ramp) within LEVEL_R,
/// falling back to all mask pixels within LEVEL_R (thin parts), else 0;
/// and the local background level likewise from pixels at least BAND_R + 1
/// px outside the mask (NaN where there are none: use the global level).
pub(crate) struct Levels {
    /// Band pixel indices, raster order.
    pub band: Vec<u32>,
    /// Local object level x16 per band pixel; 0 where unknown.
    pub object16: Vec<f32>,
    /// Local background level x16 per band pixel; NaN where unknown.
    pub background16: Vec<f32>,
}

impl Levels {
    /// The local background x16 at band entry `k`, else `global16`.
    pub fn background_or(&self, k: usize, global16: f32) -> f32 {
        let b = self.background16[k];
        if b.is_nan() {
            global16
        } else {
            b
        }
    }
}

pub(crate) fn local_levels(g16: &[u16], mask: &Mask) -> Levels {
    let (w, h) = (mask.width, mask.height);
    let core = erode(&mask.data, w, h, CORE_R, true);
    let (inner, outer) = if BAND_R == CORE_R {
        (None, erode(&mask.data, w, h, BAND_R, false))
    } else {
        (Some(erode(&mask.data, w, h, BAND_R, true)), erode(&mask.data, w, h, BAND_R, false))
    };
    let inner = inner.as_deref().unwrap_or(&core);
    let mut band = Vec::new();
    for i in 0..w * h {
        if inner[i] == 0 && outer[i] == 0 {
            band.push(i as u32);
        }
    }
    let mut object16 = Vec::with_capacity(band.len());
    let mut background16 = Vec::with_capacity(band.len());
    for &i in &band {
        let (x, y) = (i as usize % w, i as usize / w);
        let (x0, x1) = (x.saturating_sub(LEVEL_R), (x + LEVEL_R + 1).min(w));
        let (y0, y1) = (y.saturating_sub(LEVEL_R), (y + LEVEL_R + 1).min(h));
        // Every other row and column of the window: 64 samples average the
        // noise well enough at a quarter of the cost.
        let (mut n, mut s, mut nb, mut sb) = (0u32, 0u32, 0u32, 0u32);
        for yy in (y0..y1).step_by(LEVEL_STEP) {
            let row = yy * w;
            for xx in (x0..x1).step_by(LEVEL_STEP) {
                let g = g16[row + xx] as u32;
                let c = core[row + xx] as u32;
                n += c;
                s += c * g;
                let o = outer[row + xx] as u32;
                nb += o;
                sb += o * g;
            }
        }
        background16.push(if nb > 0 { sb as f32 / nb as f32 } else { f32::NAN });
        if n == 0 {
            // Thin part: no core nearby, use every mask pixel of the window.
            for yy in y0..y1 {
                let row = yy * w;
                for xx in x0..x1 {
                    let m = (mask.data[row + xx] != 0) as u32;
                    n += m;
                    s += m * g16[row + xx] as u32;
                }
            }
        }
        object16.push(if n > 0 { s as f32 / n as f32 } else { 0.0 });
    }
    Levels { band, object16, background16 }
}

/// Minimum contrast (grey levels) between the local object level and the
/// background for the midpoint to be trusted.
pub(crate) const MIN_LOCAL_CONTRAST: f32 = 4.0;

/// Re-thresholds the band around the boundary of `mask` at the local
/// midpoint between the background and the local object level (50 %
/// coverage), on the smoothed image. Pixels outside the band keep their
/// value. Returns the new raw mask (not yet cleaned).
pub(crate) fn refine_midpoint(g16: &[u16], mask: &Mask, background: f64) -> Mask {
    let lv = local_levels(g16, mask);
    let global16 = (background * 16.0) as f32;
    let mut out = mask.clone();
    for (k, (&i, &obj)) in lv.band.iter().zip(&lv.object16).enumerate() {
        let bg16 = lv.background_or(k, global16);
        if obj - bg16 < MIN_LOCAL_CONTRAST * 16.0 {
            continue;
        }
        let mid = 0.5 * (obj + bg16);
        out.data[i as usize] = (g16[i as usize] as f32 > mid) as u8;
    }
    out
}

/// Hysteresis: the largest 8-connected region of pixels with smoothed grey
/// above `low` (or raw grey above `high`) that contains a seed (raw grey
/// above `high`).
pub(crate) fn hysteresis(grey: &Grey, g16: &[u16], high: f64, low: f64) -> Mask {
    let (w, h) = (grey.width, grey.height);
    let low16 = low * 16.0;
    let hi = high;
    let g = &grey.data;
    let fg = |i: usize| g16[i] as f64 > low16 || g[i] as f64 > hi;
    let seeded = |r: &super::components::Run| {
        let row = r.y as usize * w;
        g[row + r.x0 as usize..row + r.x1 as usize].iter().any(|&v| v as f64 > hi)
    };
    largest_where(w, h, fg, Some(&seeded))
}

/// A rectangle `[x0, x1) x [y0, y1)` of an image.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Rect {
    pub x0: usize,
    pub y0: usize,
    pub x1: usize,
    pub y1: usize,
}

impl Rect {
    pub fn width(&self) -> usize {
        self.x1 - self.x0
    }
    pub fn height(&self) -> usize {
        self.y1 - self.y0
    }
}

/// Bounding box of the mask grown by `margin`, clipped to the image.
pub(crate) fn bbox(mask: &Mask, margin: usize) -> Option<Rect> {
    let (w, h) = (mask.width, mask.height);
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for y in 0..h {
        let row = &mask.data[y * w..(y + 1) * w];
        if let Some(a) = row.iter().position(|&v| v != 0) {
            let b = row.iter().rposition(|&v| v != 0).unwrap_or(a);
            x0 = x0.min(a);
            x1 = x1.max(b + 1);
            y0 = y0.min(y);
            y1 = y + 1;
        }
    }
    if x0 == usize::MAX {
        return None;
    }
    Some(Rect {
        x0: x0.saturating_sub(margin),
        y0: y0.saturating_sub(margin),
        x1: (x1 + margin).min(w),
        y1: (y1 + margin).min(h),
    })
}

pub(crate) fn crop<T: Copy>(data: &[T], w: usize, r: Rect) -> Vec<T> {
    let mut out = Vec::with_capacity(r.width() * r.height());
    for y in r.y0..r.y1 {
        out.extend_from_slice(&data[y * w + r.x0..y * w + r.x1]);
    }
    out
}

/// Margin around the mask's bounding box that the refinement and the local
/// levels can read or change.
pub(crate) const WORK_MARGIN: usize = BAND_R + CORE_R + LEVEL_R + 2;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erode_matches_brute_force() {
        let mut state = 12345u64;
        for case in 0..40 {
            let (w, h) = (1 + case % 13, 1 + (case * 7) % 11);
            let data: Vec<u8> = (0..w * h)
                .map(|_| {
                    state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    ((state >> 33) % 10 < 7) as u8
                })
                .collect();
            for r in 0..3 {
                for value in [true, false] {
                    let got = erode(&data, w, h, r, value);
                    for y in 0..h {
                        for x in 0..w {
                            let mut ok = true;
                            for yy in y.saturating_sub(r)..(y + r + 1).min(h) {
                                for xx in x.saturating_sub(r)..(x + r + 1).min(w) {
                                    ok &= (data[yy * w + xx] != 0) == value;
                                }
                            }
                            assert_eq!(got[y * w + x], ok as u8, "{w}x{h} r{r} ({x},{y})");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn background_stats_ignore_a_brighter_object() {
        // Background N(12, 3) plus a shaded object class at ~30.
        let mut hist = vec![0u64; 256];
        for (v, c) in hist.iter_mut().enumerate() {
            let z = (v as f64 - 12.0) / 3.0;
            *c += (100000.0 * (-0.5 * z * z).exp()) as u64;
            let z = (v as f64 - 30.0) / 4.0;
            *c += (30000.0 * (-0.5 * z * z).exp()) as u64;
        }
        let b = background_stats(&hist, 80, 1.0).unwrap();
        assert!((b.level - 12.0).abs() < 0.2, "{b:?}");
        assert!((b.noise - 3.0).abs() < 0.4, "{b:?}");
        assert!(background_stats(&[0u64; 10], 5, 1.0).is_none());
    }
}
