//! Segmentation against any plain background, learned from the photos.
//!
//! A clinic photographs in front of whatever wall it has, with the turntable
//! disc in view and a phone whose exposure follows the light. Two facts make
//! the background learnable from the set itself:
//!
//! - **The background does not turn; the model does.** At a pixel the model
//!   covers in some views, the views where it does not all show the same
//!   colour (the wall, the disc's top, their texture, the vignetting, even a
//!   shadow that is always there), while the model's own colour there
//!   changes from view to view (its shading follows its surface as it
//!   turns). So the background at each pixel is the *densest* cluster of its
//!   colours over the views, not the median: it is found even where the
//!   model covers most of the views.
//! - **What never changes next to the model is the model's if it differs
//!   from what lies beyond it.** A few parts of the model look the same in
//!   every view (the top of a rounded end, a round base), so they form a
//!   dense cluster too. The dynamic region (pixels without one dense
//!   cluster) is grown outwards over static pixels whose colour differs from
//!   the background further out along the same direction, a few pixels at a
//!   time; then the background inside the model is filled in from around it
//!   (push-pull), keeping the colours seen in the views where a pixel was
//!   uncovered.
//!
//! Exposure and white balance are normalised first: per view and channel, a
//! gain from the frame's border (the top, left and right bands), which is
//! background in every photo. All of this runs on thumbnails (at most
//! THUMB_WIDTH px wide); each photo is then segmented at working resolution
//! on its difference from the upsampled background: |photo / gain -
//! background|, a colour distance that is linear in the pixel's coverage of
//! the model, so the sub-pixel edge of the grey segmentation applies to it
//! unchanged. A dark, plain background (black cloth, nothing else in view)
//! is reported as such, and the grey segmentation is used as before.

use crate::axis::median;
use crate::decode::Ycc;
use crate::error::{ReconError, Result};
use crate::grid::{Grey, Rgb};
use crate::messages;
use serde::{Deserialize, Serialize};
use ts_rs::TS;

/// Thumbnails are at most this wide (px).
pub const THUMB_WIDTH: usize = 320;
/// Share of the frame (of its smaller side) that the border bands take.
const BORDER: f64 = 0.06;
/// A pixel is static when one colour cluster holds this share of the views.
const STATIC_SUPPORT: f64 = 0.75;
/// Static pixels next to the model are tested this many times (pixels of
/// thumbnail: about 4 px, 8-16 mm at the model).
const GROW_STEPS: usize = 5;
/// The outward reference is read this far beyond the pixel (thumbnail px).
const REF_FROM: usize = 3;
const REF_TO: usize = 6;
/// Smallest colour difference that makes a static pixel the model's.
const MIN_MODEL_CONTRAST: f32 = 15.0;
/// Neighbouring background colours further apart than this (colour
/// distance) make a static edge, where `difference` searches around.
const STATIC_EDGE: f32 = 12.0;
/// A background darker than this (luma) everywhere outside the model, with
/// nothing bright in it, is the black cloth the grey segmentation expects.
const DARK_LUMA: f32 = 45.0;
/// A background colour is saturated enough for its shadow to be told from a
/// neutral or differently coloured model when (max - min) / max reaches this.
const SHADOW_MIN_SATURATION: f32 = 0.2;
/// A shadow darkens the background to between these shares of its colour.
const SHADOW_DEPTH: (f32, f32) = (0.1, 0.97);
/// A pixel within this distance of the darkened background colour (colour
/// distance units, and as a share of the pixel's own brightness, whichever is
/// larger) is that colour in shadow.
const SHADOW_TOL: (f32, f32) = (8.0, 0.08);

/// What was learned about the background, without its pixels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, TS)]
pub struct BackgroundMeta {
    /// Thumbnail size and working pixels per thumbnail pixel.
    pub width: usize,
    pub height: usize,
    pub factor: usize,
    /// Per view: the per-channel gain of its exposure and white balance
    /// relative to the set (a photo is divided by it).
    pub gains: Vec<[f32; 3]>,
    /// Dark and plain: the grey segmentation is used.
    pub dark: bool,
    /// Background noise, colour distance units (thumbnail).
    pub noise: f32,
    /// Typical contrast of the model against the background, and of the
    /// background's own texture (both colour distance units): a busy
    /// background has texture comparable to the model's contrast.
    pub model_contrast: f32,
    pub texture: f32,
    /// The first thumbnail row of the turntable's zone (the model's lowest
    /// third and below), when a coloured turntable is in view: there, a
    /// pixel that is the turntable's colour darkened is the model's shadow
    /// on it, not the model (see `shadow_distance`).
    #[serde(default)]
    pub shadow_from_row: Option<usize>,
    /// The turntable's colour (just in front of the model's base,
    /// normalised), when it is saturated enough to tell its shadow from a
    /// neutral or skin-coloured model in shade.
    #[serde(default)]
    pub turntable_rgb: Option<[f32; 3]>,
    /// The user's corrections, from the app's inspector: what they marked
    /// as background (in every photo: the background does not turn) or as
    /// the model (in one photo).
    #[serde(default)]
    pub marks: Vec<SegmentMark>,
}

/// A disc the user marked on a photo: background or the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, TS)]
pub struct SegmentMark {
    /// Centre and radius, working pixels.
    pub x: f64,
    pub y: f64,
    pub radius_px: f64,
    /// The model (in photo `view` only), or else the background (in every photo).
    pub model: bool,
    pub view: usize,
}

impl SegmentMark {
    fn applies_to(&self, view: usize) -> bool {
        !self.model || self.view == view
    }
}

/// The marks that apply to `view`, painted on its difference image: the
/// background's to 0 (nothing differs), the model's to 255.
fn apply_marks(out: &mut Grey, marks: &[SegmentMark], view: usize) {
    for m in marks.iter().filter(|m| m.applies_to(view)) {
        if !(m.x.is_finite() && m.y.is_finite() && m.radius_px.is_finite() && m.radius_px > 0.0) {
            continue;
        }
        let r2 = m.radius_px * m.radius_px;
        let y0 = (m.y - m.radius_px).floor().max(0.0) as usize;
        let y1 = ((m.y + m.radius_px).ceil().max(0.0) as usize).min(out.height);
        let x0 = (m.x - m.radius_px).floor().max(0.0) as usize;
        let x1 = ((m.x + m.radius_px).ceil().max(0.0) as usize).min(out.width);
        for y in y0..y1 {
            for x in x0..x1 {
                let (dx, dy) = (x as f64 + 0.5 - m.x, y as f64 + 0.5 - m.y);
                if dx * dx + dy * dy <= r2 {
                    out.data[y * out.width + x] = if m.model { 255 } else { 0 };
                }
            }
        }
    }
}

/// The learned background: its colour at every thumbnail pixel (RGB,
/// interleaved, after normalisation) and where the model stands in most
/// views (for display): 1 where some photos showed the background there,
/// 2 where none did and its colour is filled in from around.
#[derive(Clone, Debug, PartialEq)]
pub struct BackgroundModel {
    pub meta: BackgroundMeta,
    pub rgb: Vec<f32>,
    pub model: Vec<u8>,
}

/// Working pixels per thumbnail pixel for a working image `width` wide.
pub fn thumb_factor(width: usize) -> usize {
    width.div_ceil(THUMB_WIDTH).max(1)
}

/// The thumbnail of a working image (box average by `thumb_factor`).
pub fn thumbnail(ycc: &Ycc) -> Rgb {
    ycc.reduced(thumb_factor(ycc.y.width)).to_rgb()
}

/// Whether a colour is saturated enough for its shadow to be told by its
/// chromaticity from a neutral or differently coloured model.
pub(crate) fn saturated(b: &[f32; 3]) -> bool {
    let max = b[0].max(b[1]).max(b[2]);
    let min = b[0].min(b[1]).min(b[2]);
    max > 1.0 && (max - min) / max >= SHADOW_MIN_SATURATION
}

/// Distance from `p` to the background colour `b` in shadow, when `p` is
/// that: `b` darkened (the same chromaticity, a share of its brightness
/// within SHADOW_DEPTH) to within SHADOW_TOL; None otherwise, and for a
/// background too grey for its shadow to be told from a grey model's shading.
/// A plaster or skin-coloured model in shade over a wooden or coloured disc
/// keeps its own chromaticity, tens of units away from the darkened disc.
#[inline]
pub(crate) fn shadow_distance(p: &[f32], b: &[f32; 3]) -> Option<f32> {
    if !saturated(b) {
        return None;
    }
    let bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    let a = (p[0] * b[0] + p[1] * b[1] + p[2] * b[2]) / bb;
    if !(SHADOW_DEPTH.0..=SHADOW_DEPTH.1).contains(&a) {
        return None;
    }
    let d = dist(p, &[a * b[0], a * b[1], a * b[2]]);
    let norm = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    (d <= SHADOW_TOL.0.max(SHADOW_TOL.1 * norm)).then_some(d)
}

/// Distance from `p` to a mix of the turntable's colour `t` in shadow and
/// `o`, when `p` is that (see `shadow_distance`): a pixel on the turntable's
/// far rim, where the shadow ends at the rim and the wall begins.
fn shadow_across(p: &[f32], t: &[f32; 3], o: &[f32]) -> Option<f32> {
    const SHADOW_MIX_MIN_LEVEL: f32 = 40.0;
    let mut best: Option<f32> = None;
    // p = s (alpha t) + (1 - s) o, over the share s of the turntable.
    for si in 1..=8 {
        let s = si as f32 / 8.0;
        let q = [(p[0] - (1.0 - s) * o[0]) / s, (p[1] - (1.0 - s) * o[1]) / s, (p[2] - (1.0 - s) * o[2]) / s];
        // A shadow share this dark has no chromaticity left to tell: the
        // shaded side of a skin-coloured model over a beige wall splits into
        // wall and "a deep shadow" within the tolerance.
        if dist(&q, &[0.0; 3]) < SHADOW_MIX_MIN_LEVEL {
            continue;
        }
        if let Some(d) = shadow_distance(&q, t) {
            let d = d * s;
            best = Some(best.map_or(d, |b: f32| b.min(d)));
        }
    }
    best
}

/// Distance from `p` to the segment between colours `a` and `b`.
#[inline]
fn to_segment(p: &[f32], a: &[f32; 3], b: &[f32; 3]) -> f32 {
    let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1] + (p[2] - a[2]) * d[2]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = [a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]];
    dist(p, &q)
}

/// The colours of `cands` that are no mix of two others (within
/// STATIC_EDGE / 2 of the segment between two candidates more than
/// STATIC_EDGE apart, and away from both).
fn pure_colours(cands: &[[f32; 3]]) -> Vec<[f32; 3]> {
    let mixed = |i: usize, c: &[f32; 3]| {
        cands.iter().enumerate().any(|(j, a)| {
            cands[j + 1..].iter().enumerate().any(|(k, b)| {
                let k = j + 1 + k;
                i != j
                    && i != k
                    && dist(a, b) > STATIC_EDGE
                    && dist(c, a) > 0.25 * STATIC_EDGE
                    && dist(c, b) > 0.25 * STATIC_EDGE
                    && to_segment(c, a, b) < 0.5 * STATIC_EDGE
            })
        })
    };
    cands.iter().enumerate().filter(|&(i, c)| !mixed(i, c)).map(|(_, c)| *c).collect()
}

#[inline]
/// Euclidean distance between two RGB colours.
pub(crate) fn dist(a: &[f32], b: &[f32]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn median_f32(v: &mut [f32]) -> f32 {
    if v.is_empty() {
        return 0.0;
    }
    let mut d: Vec<f64> = v.iter().map(|&x| x as f64).collect();
    median(&mut d) as f32
}

/// The border bands (top, left, right) of a w x h image.
fn border(w: usize, h: usize) -> Vec<usize> {
    let m = ((BORDER * w.min(h) as f64).round() as usize).max(1);
    let mut out = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if y < m || x < m || x + m >= w {
                out.push(y * w + x);
            }
        }
    }
    out
}

/// Per-view gains from the border: each view's colour over the per-pixel
/// median of the border, twice (the second time against normalised views).
fn exposure_gains(thumbs: &[Rgb], idx: &[usize]) -> Vec<[f32; 3]> {
    let n = thumbs.len();
    let mut gains = vec![[1.0f32; 3]; n];
    for _ in 0..2 {
        let mut refs = vec![[0f32; 3]; idx.len()];
        let mut col = vec![0f32; n];
        for (r, &p) in refs.iter_mut().zip(idx) {
            for c in 0..3 {
                for k in 0..n {
                    col[k] = thumbs[k].data[p * 3 + c] as f32 / gains[k][c];
                }
                r[c] = median_f32(&mut col);
            }
        }
        for k in 0..n {
            for c in 0..3 {
                let mut ratios: Vec<f32> = idx
                    .iter()
                    .zip(&refs)
                    .filter(|(_, r)| r[c] > 8.0)
                    .map(|(&p, r)| thumbs[k].data[p * 3 + c] as f32 / r[c])
                    .collect();
                if ratios.len() > 10 {
                    gains[k][c] = median_f32(&mut ratios).clamp(0.5, 2.0);
                }
            }
        }
    }
    gains
}

/// Push-pull fill: values where `known`, a smooth continuation elsewhere.
fn push_pull(val: &[f32], known: &[bool], w: usize, h: usize) -> Vec<f32> {
    // Pyramid of (sum of values, weight).
    let mut levels: Vec<(Vec<f32>, Vec<f32>, usize, usize)> = Vec::new();
    let mut v: Vec<f32> = val.iter().enumerate().map(|(i, &x)| if known[i / 3] { x } else { 0.0 }).collect();
    let mut k: Vec<f32> = known.iter().map(|&b| b as u8 as f32).collect();
    let (mut lw, mut lh) = (w, h);
    levels.push((v.clone(), k.clone(), lw, lh));
    while lw > 2 || lh > 2 {
        let (nw, nh) = (lw.div_ceil(2), lh.div_ceil(2));
        let mut nv = vec![0f32; nw * nh * 3];
        let mut nk = vec![0f32; nw * nh];
        for y in 0..lh {
            for x in 0..lw {
                let (i, j) = (y * lw + x, (y / 2) * nw + x / 2);
                nk[j] += k[i];
                for c in 0..3 {
                    nv[j * 3 + c] += v[i * 3 + c];
                }
            }
        }
        v = nv;
        k = nk;
        lw = nw;
        lh = nh;
        levels.push((v.clone(), k.clone(), lw, lh));
    }
    let (v, k, lw, lh) = levels.pop().unwrap_or_default();
    let mut est: Vec<f32> = (0..lw * lh * 3).map(|i| if k[i / 3] > 0.0 { v[i] / k[i / 3] } else { 0.0 }).collect();
    let (mut ew, mut eh) = (lw, lh);
    while let Some((v, k, lw, lh)) = levels.pop() {
        let mut next = vec![0f32; lw * lh * 3];
        for y in 0..lh {
            for x in 0..lw {
                let i = y * lw + x;
                // Bilinear from the coarser estimate (its pixel centres at
                // (2x + 1) / 2 in this level's pixels).
                let fx = ((x as f32 + 0.5) / 2.0 - 0.5).clamp(0.0, (ew - 1) as f32);
                let fy = ((y as f32 + 0.5) / 2.0 - 0.5).clamp(0.0, (eh - 1) as f32);
                let (x0, y0) = (fx as usize, fy as usize);
                let (x1, y1) = ((x0 + 1).min(ew - 1), (y0 + 1).min(eh - 1));
                let (tx, ty) = (fx - x0 as f32, fy - y0 as f32);
                let wgt = k[i].min(1.0);
                for c in 0..3 {
                    let a = est[(y0 * ew + x0) * 3 + c] * (1.0 - tx) + est[(y0 * ew + x1) * 3 + c] * tx;
                    let b = est[(y1 * ew + x0) * 3 + c] * (1.0 - tx) + est[(y1 * ew + x1) * 3 + c] * tx;
                    let up = a * (1.0 - ty) + b * ty;
                    let own = if k[i] > 0.0 { v[i * 3 + c] / k[i] } else { 0.0 };
                    next[i * 3 + c] = own * wgt + up * (1.0 - wgt);
                }
            }
        }
        est = next;
        ew = lw;
        eh = lh;
    }
    est
}

/// 8-connected components of `mask` (w x h): the largest one.
fn largest_component(mask: &[bool], w: usize, h: usize) -> Vec<bool> {
    let mut label = vec![0u32; w * h];
    let mut best = (0usize, 0u32);
    let mut next = 0u32;
    let mut stack = Vec::new();
    for start in 0..w * h {
        if !mask[start] || label[start] != 0 {
            continue;
        }
        next += 1;
        label[start] = next;
        stack.push(start);
        let mut size = 0usize;
        while let Some(p) = stack.pop() {
            size += 1;
            let (x, y) = ((p % w) as isize, (p / w) as isize);
            for dy in -1..=1isize {
                for dx in -1..=1isize {
                    let (nx, ny) = (x + dx, y + dy);
                    if nx < 0 || ny < 0 || nx >= w as isize || ny >= h as isize {
                        continue;
                    }
                    let q = ny as usize * w + nx as usize;
                    if mask[q] && label[q] == 0 {
                        label[q] = next;
                        stack.push(q);
                    }
                }
            }
        }
        if size > best.0 {
            best = (size, next);
        }
    }
    label.iter().map(|&l| l != 0 && l == best.1).collect()
}

/// Fill the holes of a mask (background not 4-connected to the border).
pub(crate) fn fill_holes(mask: &[bool], w: usize, h: usize) -> Vec<bool> {
    let mut outside = vec![false; w * h];
    let mut stack: Vec<usize> = Vec::new();
    for x in 0..w {
        stack.push(x);
        stack.push((h - 1) * w + x);
    }
    for y in 0..h {
        stack.push(y * w);
        stack.push(y * w + w - 1);
    }
    while let Some(p) = stack.pop() {
        if mask[p] || outside[p] {
            continue;
        }
        outside[p] = true;
        let (x, y) = (p % w, p / w);
        if x > 0 {
            stack.push(p - 1);
        }
        if x + 1 < w {
            stack.push(p + 1);
        }
        if y > 0 {
            stack.push(p - w);
        }
        if y + 1 < h {
            stack.push(p + w);
        }
    }
    outside.iter().map(|&o| !o).collect()
}

/// For every pixel outside `region`, the nearest pixel of `region` (brute
/// force over the region's boundary within `reach`; the region is compact
/// and `reach` small). None beyond reach.
fn nearest_in(region: &[bool], w: usize, h: usize, reach: usize) -> Vec<Option<(usize, usize)>> {
    let mut boundary = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if !region[y * w + x] {
                continue;
            }
            let edge = (x == 0 || !region[y * w + x - 1])
                || (x + 1 == w || !region[y * w + x + 1])
                || (y == 0 || !region[(y - 1) * w + x])
                || (y + 1 == h || !region[(y + 1) * w + x]);
            if edge {
                boundary.push((x, y));
            }
        }
    }
    let mut out = vec![None; w * h];
    let r = reach as isize;
    let mut best = vec![f32::INFINITY; w * h];
    for &(bx, by) in &boundary {
        for dy in -r..=r {
            for dx in -r..=r {
                let (x, y) = (bx as isize + dx, by as isize + dy);
                if x < 0 || y < 0 || x >= w as isize || y >= h as isize {
                    continue;
                }
                let p = y as usize * w + x as usize;
                if region[p] {
                    continue;
                }
                let d = (dx * dx + dy * dy) as f32;
                if d < best[p] {
                    best[p] = d;
                    out[p] = Some((bx, by));
                }
            }
        }
    }
    out
}

/// Learn the background from every photo's thumbnail (one size, in photo
/// order, `factor` working pixels per thumbnail pixel). `names` name the
/// photos in errors.
pub fn learn(thumbs: &[Rgb], factor: usize, names: &[String]) -> Result<BackgroundModel> {
    let n = thumbs.len();
    if n < 3 {
        return Err(ReconError::reconstruction(messages::BACKGROUND_TOO_FEW.plain()));
    }
    let (w, h) = (thumbs[0].width, thumbs[0].height);
    for (k, t) in thumbs.iter().enumerate() {
        if (t.width, t.height) != (w, h) || t.data.len() != w * h * 3 {
            let name = names.get(k).map_or("a photo", |s| s.as_str());
            return Err(ReconError::input(name, messages::BACKGROUND_SIZE_DIFFERS.plain()));
        }
    }
    if w < 16 || h < 16 {
        return Err(ReconError::reconstruction(messages::BACKGROUND_TOO_SMALL.plain()));
    }
    let np = w * h;
    let bidx = border(w, h);
    let gains = exposure_gains(thumbs, &bidx);
    // Normalised samples, per pixel: n views x 3 channels.
    let mut samples = vec![0f32; np * n * 3];
    for (k, t) in thumbs.iter().enumerate() {
        for p in 0..np {
            for c in 0..3 {
                samples[(p * n + k) * 3 + c] = t.data[p * 3 + c] as f32 / gains[k][c];
            }
        }
    }
    // Noise: distances of border samples to their per-pixel median.
    let mut d = Vec::with_capacity(bidx.len() * n);
    let mut col = vec![0f32; n];
    for &p in bidx.iter().step_by(3) {
        let mut med = [0f32; 3];
        for (c, m) in med.iter_mut().enumerate() {
            for k in 0..n {
                col[k] = samples[(p * n + k) * 3 + c];
            }
            *m = median_f32(&mut col);
        }
        for k in 0..n {
            d.push(dist(&samples[(p * n + k) * 3..(p * n + k) * 3 + 3], &med));
        }
    }
    // A distance of three noisy channels to a median: about 1.6 sigma.
    let noise = (median_f32(&mut d) / 1.6).max(0.3);
    let tol = (4.5 * noise).max(4.0);
    // The densest colour cluster of every pixel and its share of the views.
    let mut mode = vec![0f32; np * 3];
    let mut support = vec![0f32; np];
    let cand: Vec<usize> = if n > 48 { (0..n).step_by(2).collect() } else { (0..n).collect() };
    for p in 0..np {
        let s = &samples[p * n * 3..(p + 1) * n * 3];
        let (mut best, mut best_j) = (0usize, 0usize);
        for &j in &cand {
            let sj = &s[j * 3..j * 3 + 3];
            let c = (0..n).filter(|&i| dist(&s[i * 3..i * 3 + 3], sj) < tol).count();
            if c > best {
                best = c;
                best_j = j;
            }
        }
        let sj = [s[best_j * 3], s[best_j * 3 + 1], s[best_j * 3 + 2]];
        let mut acc = [0f32; 3];
        let mut m = 0f32;
        for i in 0..n {
            if dist(&s[i * 3..i * 3 + 3], &sj) < tol {
                for c in 0..3 {
                    acc[c] += s[i * 3 + c];
                }
                m += 1.0;
            }
        }
        for c in 0..3 {
            mode[p * 3 + c] = acc[c] / m.max(1.0);
        }
        support[p] = best as f32 / n as f32;
    }
    // The model: the largest dynamic region, holes filled, grown over the
    // static pixels that differ from what lies beyond them.
    let dynamic: Vec<bool> = support.iter().map(|&s| (s as f64) < STATIC_SUPPORT).collect();
    let mut model = fill_holes(&largest_component(&dynamic, w, h), w, h);
    if !model.iter().any(|&m| m) {
        return Err(ReconError::reconstruction(messages::MODEL_DOES_NOT_TURN.plain()));
    }
    for _ in 0..GROW_STEPS {
        let near = nearest_in(&model, w, h, 1);
        let mut add = Vec::new();
        for p in 0..np {
            let Some((qx, qy)) = near[p] else { continue };
            let (x, y) = ((p % w) as f32, (p / w) as f32);
            let (nx, ny) = (x - qx as f32, y - qy as f32);
            let len = (nx * nx + ny * ny).sqrt();
            if len == 0.0 || len > 1.5 {
                continue;
            }
            let (nx, ny) = (nx / len, ny / len);
            // The background beyond, along the outward direction (or, where
            // the model curls round and the ray meets it again, turned
            // 45 and 90 degrees either way).
            let mut refs: Vec<[f32; 3]> = Vec::new();
            for turn in [0.0f32, 0.785, -0.785, 1.571, -1.571] {
                let (c, s) = (turn.cos(), turn.sin());
                let (dx, dy) = (nx * c - ny * s, nx * s + ny * c);
                refs.clear();
                for t in REF_FROM..=REF_TO + 6 {
                    let (rx, ry) = ((x + t as f32 * dx).round(), (y + t as f32 * dy).round());
                    if rx < 0.0 || ry < 0.0 || rx >= w as f32 || ry >= h as f32 {
                        break;
                    }
                    let q = ry as usize * w + rx as usize;
                    if !model[q] && !dynamic[q] {
                        refs.push([mode[q * 3], mode[q * 3 + 1], mode[q * 3 + 2]]);
                        if refs.len() == 4 {
                            break;
                        }
                    }
                }
                if refs.len() >= 2 {
                    break;
                }
            }
            if refs.len() < 2 {
                continue;
            }
            let mut r = [0f32; 3];
            for (c, rc) in r.iter_mut().enumerate() {
                let mut v: Vec<f32> = refs.iter().map(|x| x[c]).collect();
                *rc = median_f32(&mut v);
            }
            let mut spread: Vec<f32> = refs.iter().map(|x| dist(x, &r)).collect();
            let spread = median_f32(&mut spread);
            let limit = MIN_MODEL_CONTRAST.max(4.0 * spread).max(5.0 * noise);
            if dist(&mode[p * 3..p * 3 + 3], &r) >= limit {
                add.push(p);
            }
        }
        if add.is_empty() {
            break;
        }
        for p in add {
            model[p] = true;
        }
        model = fill_holes(&model, w, h);
    }
    // The background: the dense colour outside the model; inside it, the
    // colour seen where a pixel was uncovered, followed in from outside;
    // else the surroundings' continuation.
    let outside: Vec<bool> = model.iter().map(|&m| !m).collect();
    let min_count = ((0.08 * n as f32).ceil() as usize).max(2);
    let (colour, known) = uncovered(&samples, n, &mode, &outside, w, h, tol, (4.0 * noise).max(3.0), min_count);
    let fill = push_pull(&colour, &known, w, h);
    if let Ok(dir) = std::env::var("TOMOLIMB_DUMP") {
        let img: Vec<u8> = known.iter().map(|&k| k as u8 * 255).collect();
        let _ = std::fs::write(format!("{dir}/known-{w}x{h}.raw"), img);
        let f8: Vec<u8> = fill.iter().map(|v| v.round().clamp(0.0, 255.0) as u8).collect();
        let _ = std::fs::write(format!("{dir}/fill-{w}x{h}.raw"), f8);
        let m8: Vec<u8> = mode.iter().map(|v| v.round().clamp(0.0, 255.0) as u8).collect();
        let _ = std::fs::write(format!("{dir}/mode-{w}x{h}.raw"), m8);
        let s8: Vec<u8> = support.iter().map(|v| (v * 255.0) as u8).collect();
        let _ = std::fs::write(format!("{dir}/support-{w}x{h}.raw"), s8);
    }
    let mut rgb = vec![0f32; np * 3];
    for p in 0..np {
        let src = if known[p] { &colour } else { &fill };
        rgb[p * 3..p * 3 + 3].copy_from_slice(&src[p * 3..p * 3 + 3]);
    }
    // How the model stands out, and how busy the background is.
    let mut contrast = Vec::new();
    for p in (0..np).filter(|&p| model[p]).step_by(3) {
        for k in (0..n).step_by(2) {
            contrast.push(dist(&samples[(p * n + k) * 3..(p * n + k) * 3 + 3], &rgb[p * 3..p * 3 + 3]));
        }
    }
    let model_contrast = median_f32(&mut contrast);
    let mut texture = Vec::new();
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let p = y * w + x;
            if model[p] {
                continue;
            }
            // Difference from the 4-neighbour mean: fine texture only.
            let mut m = [0f32; 3];
            for q in [p - 1, p + 1, p - w, p + w] {
                for c in 0..3 {
                    m[c] += 0.25 * rgb[q * 3 + c];
                }
            }
            texture.push(dist(&rgb[p * 3..p * 3 + 3], &m));
        }
    }
    texture.sort_by(|a, b| a.total_cmp(b));
    let texture = texture.get(texture.len() * 9 / 10).copied().unwrap_or(0.0);
    let mut lumas: Vec<f32> = (0..np)
        .filter(|&p| !model[p])
        .map(|p| 0.299 * rgb[p * 3] + 0.587 * rgb[p * 3 + 1] + 0.114 * rgb[p * 3 + 2])
        .collect();
    lumas.sort_by(|a, b| a.total_cmp(b));
    let dark = lumas.get(lumas.len() * 99 / 100).is_some_and(|&l| l <= DARK_LUMA);
    let mut learned = BackgroundModel {
        meta: BackgroundMeta {
            width: w,
            height: h,
            factor,
            gains,
            dark,
            noise,
            model_contrast,
            texture,
            shadow_from_row: None,
            turntable_rgb: None,
            marks: Vec::new(),
        },
        rgb,
        // 2 where the photos never showed the background (filled in).
        model: model
            .iter()
            .zip(&known)
            .map(|(&m, &k)| {
                if !m {
                    0
                } else if k {
                    1
                } else {
                    2
                }
            })
            .collect(),
    };
    if !dark {
        if let Some((row, rgb)) = crate::calibrate::turntable::shadow_zone(&learned) {
            learned.meta.shadow_from_row = Some(row);
            learned.meta.turntable_rgb = Some(rgb);
        }
    }
    Ok(learned)
}

/// The background inside the model's region, where the photos saw it: grown
/// in from `known` (the static background around the model) a ring of
/// thumbnail pixels at a time. A pixel next to known ones takes, among its
/// samples over the views, the densest cluster (within `tol`) of those that
/// continue a known neighbour's colour (within `step`, or on the mix of two
/// neighbours across an edge of the background, the turntable's rim), if it
/// was seen in at least `min_count` views. The background is the same in
/// every view where the model uncovers it, so the views that show it agree;
/// the model's colours there change as it turns. Following the neighbours
/// rather than a fill interpolated across the model keeps a sharp edge of
/// the background sharp right up to the model's outline, where a wrong
/// background would move the outline. Returns the colours and where known.
#[allow(clippy::too_many_arguments, reason = "one pass over the learner's own arrays")]
fn uncovered(
    samples: &[f32],
    n: usize,
    mode: &[f32],
    known: &[bool],
    w: usize,
    h: usize,
    tol: f32,
    step: f32,
    min_count: usize,
) -> (Vec<f32>, Vec<bool>) {
    let mut colour = mode.to_vec();
    let mut known = known.to_vec();
    let mut near: Vec<[f32; 3]> = Vec::with_capacity(8);
    let mut cand: Vec<usize> = Vec::with_capacity(n);
    loop {
        let mut add: Vec<(usize, [f32; 3])> = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let p = y * w + x;
                if known[p] {
                    continue;
                }
                near.clear();
                for (dx, dy) in [(-1isize, -1isize), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)] {
                    let (qx, qy) = (x as isize + dx, y as isize + dy);
                    if qx < 0 || qy < 0 || qx >= w as isize || qy >= h as isize {
                        continue;
                    }
                    let q = qy as usize * w + qx as usize;
                    if known[q] {
                        near.push([colour[q * 3], colour[q * 3 + 1], colour[q * 3 + 2]]);
                    }
                }
                if near.is_empty() {
                    continue;
                }
                let s = &samples[p * n * 3..(p + 1) * n * 3];
                cand.clear();
                for i in 0..n {
                    let c = &s[i * 3..i * 3 + 3];
                    let mut d = f32::INFINITY;
                    for (a, na) in near.iter().enumerate() {
                        d = d.min(dist(c, na));
                        for nb in &near[a + 1..] {
                            if dist(na, nb) > STATIC_EDGE {
                                d = d.min(to_segment(c, na, nb));
                            }
                        }
                    }
                    if d < step {
                        cand.push(i);
                    }
                }
                if cand.len() < min_count {
                    continue;
                }
                let (mut best, mut best_j) = (0usize, 0usize);
                for &j in &cand {
                    let sj = &s[j * 3..j * 3 + 3];
                    let c = cand.iter().filter(|&&i| dist(&s[i * 3..i * 3 + 3], sj) < tol).count();
                    if c > best {
                        best = c;
                        best_j = j;
                    }
                }
                if best < min_count {
                    continue;
                }
                let sj = [s[best_j * 3], s[best_j * 3 + 1], s[best_j * 3 + 2]];
                let mut acc = [0f32; 3];
                let mut m = 0f32;
                for &i in &cand {
                    if dist(&s[i * 3..i * 3 + 3], &sj) < tol {
                        for c in 0..3 {
                            acc[c] += s[i * 3 + c];
                        }
                        m += 1.0;
                    }
                }
                add.push((p, [acc[0] / m, acc[1] / m, acc[2] / m]));
            }
        }
        if add.is_empty() {
            return (colour, known);
        }
        for (p, c) in add {
            colour[p * 3..p * 3 + 3].copy_from_slice(&c);
            known[p] = true;
        }
    }
}

/// The photo's difference from the background at working resolution, as a
/// grey image for the segmentation (colour distance, 0-255): the photo
/// normalised by its view's gain, against the background upsampled
/// (bilinear) from the thumbnail and, where that background has a sharp
/// edge of its own (the turntable's rim, a mark, a fold), against any
/// background colour within a thumbnail pixel: the smallest of those
/// distances. An upsampled sharp edge is blurred over a thumbnail pixel, and
/// the blur would otherwise outline every static edge in the difference,
/// which the segmentation's growth and hole filling turn into a filled
/// turntable. Across the model's own edge the background is one colour, so
/// the distance there stays linear in the pixel's coverage.
pub fn difference(rgb: &Rgb, model: &BackgroundModel, view: usize) -> Result<Grey> {
    let m = &model.meta;
    let f = m.factor.max(1) as f32;
    let gain =
        *m.gains.get(view).ok_or_else(|| ReconError::reconstruction("internal error: no gain for this photo"))?;
    if model.rgb.len() != m.width * m.height * 3 || m.width < 2 || m.height < 2 {
        return Err(ReconError::reconstruction("internal error: the background model is inconsistent"));
    }
    let mut out = Grey::new(rgb.width, rgb.height);
    let (tw, th) = (m.width, m.height);
    let b = |xx: usize, yy: usize| -> &[f32] { &model.rgb[(yy * tw + xx) * 3..(yy * tw + xx) * 3 + 3] };
    // How far the background's colour varies across each thumbnail pixel's
    // neighbourhood: only there is the neighbourhood searched.
    let mut edge = vec![false; tw * th];
    for yy in 0..th {
        for xx in 0..tw {
            let c = b(xx, yy);
            let mut v = 0f32;
            for (dx, dy) in [(-1isize, 0isize), (1, 0), (0, -1), (0, 1)] {
                let (nx, ny) = (xx as isize + dx, yy as isize + dy);
                if nx >= 0 && ny >= 0 && (nx as usize) < tw && (ny as usize) < th {
                    v = v.max(dist(c, b(nx as usize, ny as usize)));
                }
            }
            edge[yy * tw + xx] = v > STATIC_EDGE;
        }
    }
    // The pure colours of each thumbnail cell's neighbourhood, found once
    // for all the working pixels it covers.
    let mut pure_cells: Vec<Option<Vec<[f32; 3]>>> = vec![None; tw * th];
    for y in 0..rgb.height {
        let fy = ((y as f32 + 0.5) / f - 0.5).clamp(0.0, (th - 1) as f32);
        let y0 = (fy as usize).min(th - 2);
        let ty = fy - y0 as f32;
        for x in 0..rgb.width {
            let fx = ((x as f32 + 0.5) / f - 0.5).clamp(0.0, (tw - 1) as f32);
            let x0 = (fx as usize).min(tw - 2);
            let tx = fx - x0 as f32;
            let i = (y * rgb.width + x) * 3;
            let px = [rgb.data[i] as f32 / gain[0], rgb.data[i + 1] as f32 / gain[1], rgb.data[i + 2] as f32 / gain[2]];
            let mut bg = [0f32; 3];
            for c in 0..3 {
                let top = b(x0, y0)[c] * (1.0 - tx) + b(x0 + 1, y0)[c] * tx;
                let bot = b(x0, y0 + 1)[c] * (1.0 - tx) + b(x0 + 1, y0 + 1)[c] * tx;
                bg[c] = top * (1.0 - ty) + bot * ty;
            }
            let mut d = dist(&px, &bg);
            // The shadow is the turntable's own colour darkened; the wall
            // or cloth behind is not tested (a skin-coloured model in shade
            // is a beige cloth darkened to within a few units).
            let shadow_of = m.turntable_rgb.filter(|_| m.shadow_from_row.is_some_and(|r| y0 >= r));
            if let Some(t) = shadow_of {
                if let Some(s) = shadow_distance(&px, &t) {
                    d = d.min(s);
                }
            }
            let near_edge = edge[y0 * tw + x0]
                || edge[y0 * tw + x0 + 1]
                || edge[(y0 + 1) * tw + x0]
                || edge[(y0 + 1) * tw + x0 + 1];
            if near_edge && d > 0.0 {
                // Any background colour nearby, or any mix of two of them: a
                // pixel half over the turntable's rim is half each side.
                let mut cands: [[f32; 3]; 16] = [[0.0; 3]; 16];
                let mut m = 0;
                for yy in y0.saturating_sub(1)..=(y0 + 2).min(th - 1) {
                    for xx in x0.saturating_sub(1)..=(x0 + 2).min(tw - 1) {
                        let c = b(xx, yy);
                        cands[m] = [c[0], c[1], c[2]];
                        m += 1;
                    }
                }
                // Outside where the model stands in most views, a shadow may
                // also cross the edge (the turntable's far rim): a pixel
                // there mixes the darkened disc with what lies beyond.
                let rim_shadow = shadow_of.filter(|_| model.model[y0 * tw + x0] == 0);
                // Deep inside where no photo showed the background (every
                // candidate filled in), the model covers this pixel in
                // every photo; at that region's rim some photos show the
                // background, and a mix across its edges is real there.
                let mut guessed = true;
                for yy in y0.saturating_sub(1)..=(y0 + 2).min(th - 1) {
                    for xx in x0.saturating_sub(1)..=(x0 + 2).min(tw - 1) {
                        guessed &= model.model[yy * tw + xx] == 2;
                    }
                }
                if guessed {
                    // Filled in, an edge of the background (a shadow's, the
                    // turntable's rim) is blurred into mixes of its two
                    // sides, and a mix is not what lies behind the model:
                    // a bright disc top and a dark wall mix to a plaster
                    // model's own colour. Only the colours that are no mix
                    // of two others nearby are.
                    let cell = pure_cells[y0 * tw + x0].get_or_insert_with(|| pure_colours(&cands[..m]));
                    d = cell.iter().map(|c| dist(&px, c)).reduce(f32::min).unwrap_or(d);
                } else {
                    for i in 0..m {
                        d = d.min(dist(&px, &cands[i]));
                        if let Some(t) = rim_shadow {
                            if let Some(s) = shadow_across(&px, &t, &cands[i]) {
                                d = d.min(s);
                            }
                        }
                        for j in i + 1..m {
                            if dist(&cands[i], &cands[j]) > STATIC_EDGE {
                                d = d.min(to_segment(&px, &cands[i], &cands[j]));
                            }
                        }
                    }
                }
            }
            out.data[y * rgb.width + x] = d.round().min(255.0) as u8;
        }
    }
    apply_marks(&mut out, &m.marks, view);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What the user marked as background is background in every photo;
    /// what they marked as the model is the model in that photo only.
    #[test]
    fn marks_paint_the_difference() {
        let mut g = Grey::new(40, 30);
        g.data.fill(50);
        let marks = vec![
            SegmentMark { x: 10.0, y: 10.0, radius_px: 3.0, model: false, view: 4 },
            SegmentMark { x: 30.0, y: 20.0, radius_px: 2.0, model: true, view: 1 },
        ];
        let mut v1 = g.clone();
        apply_marks(&mut v1, &marks, 1);
        assert_eq!(v1.data[10 * 40 + 10], 0);
        assert_eq!(v1.data[10 * 40 + 14], 50, "outside the mark");
        assert_eq!(v1.data[20 * 40 + 30], 255);
        let mut v2 = g.clone();
        apply_marks(&mut v2, &marks, 2);
        assert_eq!(v2.data[10 * 40 + 10], 0, "background in every photo");
        assert_eq!(v2.data[20 * 40 + 30], 50, "the model's mark is its photo's");
        // A mark off the image or not a number is ignored, not a panic.
        let odd = [
            SegmentMark { x: -100.0, y: 1e9, radius_px: 5.0, model: false, view: 0 },
            SegmentMark { x: f64::NAN, y: 3.0, radius_px: 5.0, model: true, view: 0 },
        ];
        let mut v3 = g.clone();
        apply_marks(&mut v3, &odd, 0);
        assert_eq!(v3.data, g.data);
    }

    const WOOD: [f32; 3] = [115.0, 80.0, 46.0];

    /// The model's shadow on a wooden turntable is the wood darkened; the
    /// model in shade keeps its own colour (plaster, skin), tens of units
    /// from any darkened wood, and is never taken for a shadow.
    #[test]
    fn shadow_is_the_turntable_darkened_and_the_model_in_shade_is_not() {
        for depth in [0.25f32, 0.35, 0.6, 0.9] {
            let p = [WOOD[0] * depth + 1.0, WOOD[1] * depth - 1.0, WOOD[2] * depth + 0.5];
            let d = shadow_distance(&p, &WOOD).expect("a shadow");
            assert!(d < 3.0, "depth {depth}: {d}");
        }
        // Plaster and skin, lit, in half shade and in deep shade.
        for colour in [[1.0f32, 0.97, 0.90], [1.0, 0.80, 0.68]] {
            for light in [40.0f32, 90.0, 150.0, 220.0] {
                let p = [colour[0] * light, colour[1] * light, colour[2] * light];
                assert!(shadow_distance(&p, &WOOD).is_none(), "{colour:?} at {light} taken for a shadow");
            }
        }
        // Brighter than the turntable: not a shadow.
        assert!(shadow_distance(&[120.0, 84.0, 48.0], &WOOD).is_none());
    }

    /// A grey or white turntable's shadow cannot be told from a grey
    /// model's shading by colour: no shadow test there.
    #[test]
    fn no_shadow_test_on_a_grey_turntable() {
        assert!(shadow_distance(&[60.0, 60.0, 59.0], &[200.0, 200.0, 196.0]).is_none());
        assert!(shadow_distance(&[20.0, 20.0, 20.0], &[60.0, 60.0, 62.0]).is_none());
    }

    /// On the far rim the shadow ends where the wall begins: a pixel half
    /// darkened wood, half blue cloth, is that mix; half plaster, half
    /// cloth is not.
    #[test]
    fn shadow_across_the_rim_is_a_mix_of_shadow_and_wall() {
        let cloth = [60.0f32, 80.0, 130.0];
        let mix = |a: [f32; 3], b: [f32; 3], s: f32| {
            [s * a[0] + (1.0 - s) * b[0], s * a[1] + (1.0 - s) * b[1], s * a[2] + (1.0 - s) * b[2]]
        };
        let dark = [WOOD[0] * 0.35, WOOD[1] * 0.35, WOOD[2] * 0.35];
        for s in [0.25f32, 0.5, 0.75] {
            let d = shadow_across(&mix(dark, cloth, s), &WOOD, &cloth).expect("a shadow on the rim");
            assert!(d < 3.0, "share {s}: {d}");
        }
        for light in [60.0f32, 140.0] {
            let plaster = [light, 0.97 * light, 0.9 * light];
            assert!(shadow_across(&mix(plaster, cloth, 0.75), &WOOD, &cloth).is_none(), "plaster at {light}");
        }
    }

    /// The shaded side of a skin-coloured model where it crosses the far
    /// rim, in front of a beige cloth (as rendered): read as a quarter wall
    /// and three quarters of a very deep shadow, whose colour is too dark
    /// to tell; it is the model.
    #[test]
    fn a_dark_model_side_on_the_rim_is_not_a_shadow_mix() {
        let beige = [182.0f32, 163.0, 129.0];
        for p in [[60.0f32, 48.0, 42.0], [50.0, 41.0, 36.0], [70.0, 57.0, 49.0]] {
            assert!(shadow_across(&p, &WOOD, &beige).is_none(), "{p:?} taken for the rim's shadow");
        }
        // A real half shadow on the rim still is one.
        let s = 0.5f32;
        let p = [
            0.4 * WOOD[0] * s + (1.0 - s) * beige[0],
            0.4 * WOOD[1] * s + (1.0 - s) * beige[1],
            0.4 * WOOD[2] * s + (1.0 - s) * beige[2],
        ];
        assert!(shadow_across(&p, &WOOD, &beige).is_some());
    }

    /// A background with a sharp vertical edge (dark left, light right)
    /// behind a model region that covers it; each view's model (a bright
    /// band) sits elsewhere in the region, so every pixel is uncovered in
    /// some views. The edge must come back sharp at its column, not
    /// smeared across the region as a fill from the surroundings would.
    #[test]
    fn uncovered_background_keeps_its_edge_behind_the_model() {
        let (w, h, n) = (24usize, 12usize, 12usize);
        let edge = 12;
        let bg = |x: usize| if x < edge { [60.0f32, 60.0, 60.0] } else { [200.0, 200.0, 190.0] };
        let region = |x: usize, y: usize| (4..20).contains(&x) && (2..10).contains(&y);
        let mut samples = vec![0f32; w * h * n * 3];
        for y in 0..h {
            for x in 0..w {
                for k in 0..n {
                    // The model covers a band 6 px wide that moves with the view.
                    let lo = 4 + k;
                    let c = if region(x, y) && (lo..lo + 6).contains(&x) { [235.0, 225.0, 210.0] } else { bg(x) };
                    samples[((y * w + x) * n + k) * 3..((y * w + x) * n + k) * 3 + 3].copy_from_slice(&c);
                }
            }
        }
        // The per-pixel mode as the learner sees it: inside the region,
        // the model's colour where it is there most often.
        let mut mode = vec![0f32; w * h * 3];
        let mut known = vec![false; w * h];
        for y in 0..h {
            for x in 0..w {
                let p = y * w + x;
                let c = if region(x, y) { [235.0, 225.0, 210.0] } else { bg(x) };
                mode[p * 3..p * 3 + 3].copy_from_slice(&c);
                known[p] = !region(x, y);
            }
        }
        let (colour, got) = uncovered(&samples, n, &mode, &known, w, h, 8.0, 6.0, 2);
        for y in 2..10 {
            for x in 4..20 {
                let p = y * w + x;
                assert!(got[p], "({x}, {y}) was seen in views without the model and should be known");
                let d = dist(&colour[p * 3..p * 3 + 3], &bg(x));
                assert!(d < 1.0, "({x}, {y}): background {:?}, expected {:?}", &colour[p * 3..p * 3 + 3], bg(x));
            }
        }
    }

    /// Behind the model's middle, where no photo showed the background, the
    /// filled-in background blurs the turntable's far rim (a dark wall
    /// above, a white disc top below) into a row of mixes; a plaster model
    /// of that mix colour still differs from the background there. At the
    /// rim of that region, where photos do show the background, a pixel
    /// half over the rim is the mix and differs from nothing.
    #[test]
    fn a_filled_in_rim_is_no_background_colour_deep_behind_the_model() {
        let (tw, th, factor) = (16usize, 12usize, 4usize);
        let wall = [45.0f32, 44.0, 48.0];
        let disc = [180.0f32, 179.0, 176.0];
        let mix = [112.0f32, 111.5, 112.0];
        let mut rgb = vec![0f32; tw * th * 3];
        let mut model = vec![0u8; tw * th];
        for y in 0..th {
            for x in 0..tw {
                let p = y * tw + x;
                let c = match y.cmp(&6) {
                    std::cmp::Ordering::Less => wall,
                    std::cmp::Ordering::Equal => mix,
                    std::cmp::Ordering::Greater => disc,
                };
                rgb[p * 3..p * 3 + 3].copy_from_slice(&c);
                model[p] = if (2..14).contains(&x) && (1..11).contains(&y) { 2 } else { 0 };
            }
        }
        let meta = BackgroundMeta {
            width: tw,
            height: th,
            factor,
            gains: vec![[1.0; 3]],
            dark: false,
            noise: 0.6,
            model_contrast: 40.0,
            texture: 1.0,
            shadow_from_row: None,
            turntable_rgb: None,
            marks: Vec::new(),
        };
        let mut bg = BackgroundModel { meta, rgb, model };
        let (w, h) = (tw * factor, th * factor);
        let photo = Rgb { width: w, height: h, data: vec![112; w * h * 3] };
        // Thumbnail row 6's centres are working rows 25-26; the middle column.
        let at = |g: &Grey, x: usize| g.data[26 * w + x];
        let deep = difference(&photo, &bg, 0).unwrap();
        assert!(at(&deep, w / 2) > 60, "deep behind the model: {} (the mix is no background)", at(&deep, w / 2));
        // The same rim where photos saw it: a mix is the background.
        bg.model.iter_mut().for_each(|m| *m = (*m).min(1));
        let seen = difference(&photo, &bg, 0).unwrap();
        assert!(at(&seen, w / 2) < 5, "where the rim was seen: {}", at(&seen, w / 2));
    }

    /// A pixel the model never uncovers stays unknown (it is filled from
    /// the surroundings later), whatever the model's colour there.
    #[test]
    fn never_uncovered_stays_unknown() {
        let (w, h, n) = (9usize, 9usize, 6usize);
        let mut samples = vec![100f32; w * h * n * 3];
        let centre = 4 * w + 4;
        for k in 0..n {
            samples[(centre * n + k) * 3..(centre * n + k) * 3 + 3].copy_from_slice(&[230.0, 220.0, 200.0]);
        }
        let mode = vec![100f32; w * h * 3];
        let mut known = vec![true; w * h];
        known[centre] = false;
        let (_, got) = uncovered(&samples, n, &mode, &known, w, h, 8.0, 6.0, 2);
        assert!(!got[centre]);
    }
}
