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

/// Box sums over the (2r+1)^2 window clipped to the image. O(pixels)
/// regardless of r (running sums). `out` and `tmp` are reused buffers.
pub(crate) fn box_sum(src: &[u32], w: usize, h: usize, r: usize, tmp: &mut Vec<u32>, out: &mut Vec<u32>) {
    tmp.clear();
    tmp.resize(w * h, 0);
    out.clear();
    out.resize(w * h, 0);
    for y in 0..h {
        let s = &src[y * w..(y + 1) * w];
        let t = &mut tmp[y * w..(y + 1) * w];
        let mut acc: u32 = s[..(r + 1).min(w)].iter().sum();
        for x in 0..w {
            t[x] = acc;
            if x + r + 1 < w {
                acc += s[x + r + 1];
            }
            if x >= r {
                acc -= s[x - r];
            }
        }
    }
    let mut acc = vec![0u32; w];
    for y in 0..=r.min(h - 1) {
        for (a, &t) in acc.iter_mut().zip(&tmp[y * w..(y + 1) * w]) {
            *a += t;
        }
    }
    for y in 0..h {
        out[y * w..(y + 1) * w].copy_from_slice(&acc);
        if y + r + 1 < h {
            for (a, &t) in acc.iter_mut().zip(&tmp[(y + r + 1) * w..(y + r + 2) * w]) {
                *a += t;
            }
        }
        if y >= r {
            for (a, &t) in acc.iter_mut().zip(&tmp[(y - r) * w..(y - r + 1) * w]) {
                *a -= t;
            }
        }
    }
}

/// Chessboard band half-width around the mask boundary that the midpoint
/// refinement re-thresholds, and the depths used for the local object level.
pub(crate) const BAND_R: usize = 3;
/// A mask pixel is "core" when its (2*CORE_R+1)^2 window is all mask: it is
/// then at least CORE_R+1 px from the boundary, clear of the blur ramp.
pub(crate) const CORE_R: usize = 3;
/// Window half-width over which the local object level is averaged.
pub(crate) const LEVEL_R: usize = 7;

/// Local object grey level (x16, as `smooth16`) next to the mask boundary:
/// the mean smoothed grey of core mask pixels within LEVEL_R, falling back to
/// all mask pixels within LEVEL_R (thin parts), else 0. Also returns the band
/// (pixels within BAND_R, chessboard, of both classes).
pub(crate) struct Levels {
    /// Local object level x16, f32; 0 where unknown.
    pub object16: Vec<f32>,
    /// 1 where the pixel is within BAND_R of the boundary.
    pub band: Vec<u8>,
}

pub(crate) fn local_levels(g16: &[u16], mask: &Mask) -> Levels {
    let (w, h) = (mask.width, mask.height);
    let n = w * h;
    let m: Vec<u32> = mask.data.iter().map(|&v| (v != 0) as u32).collect();
    let (mut tmp, mut s) = (Vec::new(), Vec::new());
    // band: window of BAND_R has both classes.
    box_sum(&m, w, h, BAND_R, &mut tmp, &mut s);
    let mut band = vec![0u8; n];
    for y in 0..h {
        let wy = (y + BAND_R + 1).min(h) - y.saturating_sub(BAND_R);
        for x in 0..w {
            let wx = (x + BAND_R + 1).min(w) - x.saturating_sub(BAND_R);
            let c = s[y * w + x] as usize;
            band[y * w + x] = (c != 0 && c != wx * wy) as u8;
        }
    }
    // core: the CORE_R window is entirely mask.
    box_sum(&m, w, h, CORE_R, &mut tmp, &mut s);
    let mut core = vec![0u32; n];
    for y in 0..h {
        let wy = (y + CORE_R + 1).min(h) - y.saturating_sub(CORE_R);
        for x in 0..w {
            let wx = (x + CORE_R + 1).min(w) - x.saturating_sub(CORE_R);
            core[y * w + x] = (s[y * w + x] as usize == wx * wy && m[y * w + x] != 0) as u32;
        }
    }
    let mut count = Vec::new();
    box_sum(&core, w, h, LEVEL_R, &mut tmp, &mut count);
    let gc: Vec<u32> = core.iter().zip(g16).map(|(&c, &g)| c * g as u32).collect();
    let mut sum = Vec::new();
    box_sum(&gc, w, h, LEVEL_R, &mut tmp, &mut sum);
    let mut object16 = vec![0f32; n];
    let mut need_fallback = false;
    for i in 0..n {
        if band[i] != 0 {
            if count[i] > 0 {
                object16[i] = sum[i] as f32 / count[i] as f32;
            } else {
                need_fallback = true;
            }
        }
    }
    if need_fallback {
        let mut cm = Vec::new();
        box_sum(&m, w, h, LEVEL_R, &mut tmp, &mut cm);
        let gm: Vec<u32> = m.iter().zip(g16).map(|(&c, &g)| c * g as u32).collect();
        box_sum(&gm, w, h, LEVEL_R, &mut tmp, &mut sum);
        for i in 0..n {
            if band[i] != 0 && count[i] == 0 && cm[i] > 0 {
                object16[i] = sum[i] as f32 / cm[i] as f32;
            }
        }
    }
    Levels { object16, band }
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
    let bg16 = (background * 16.0) as f32;
    let mut out = mask.clone();
    for i in 0..out.data.len() {
        if lv.band[i] == 0 {
            continue;
        }
        let obj = lv.object16[i];
        if obj - bg16 < MIN_LOCAL_CONTRAST * 16.0 {
            continue;
        }
        let mid = 0.5 * (obj + bg16);
        out.data[i] = (g16[i] as f32 > mid) as u8;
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
