//! A photo reduced to what reconstruction needs: the silhouette mask and its
//! signed distance map, cropped to the object plus a margin, with the crop's
//! place in the working image. This is what crosses from the photo workers
//! to the reconstruction, so it is kept small (a few hundred kB a photo).

use crate::error::{ReconError, Result};
use crate::faint_edges;
use crate::grid::{Grey, Mask};
use crate::messages;
use crate::segment::{self, Segmentation, ThresholdMode};

/// Background pixels kept around the object's bounding box. The signed
/// distance inside the crop is exact; beyond it, the sampler extrapolates.
pub const CROP_MARGIN: usize = 12;

/// Everything about a silhouette but its pixels, for crossing to
/// JavaScript as a plain object beside the typed arrays.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, ts_rs::TS)]
pub struct SilhouetteMeta {
    pub name: String,
    pub width: usize,
    pub height: usize,
    pub x0: usize,
    pub y0: usize,
    pub w: usize,
    pub h: usize,
    pub threshold: f64,
    pub low_threshold: Option<f64>,
    pub touches_edge: bool,
    pub area_px: usize,
    /// How the top of the outline stands out of the background, against the
    /// outline as a whole (see `top_contrast`); None when it cannot be told.
    #[serde(default)]
    pub top_contrast: Option<f32>,
    /// Per crop row, how far (px) the hull may carve outside the outline's
    /// left and right sides, interleaved (`faint_edges`); empty when it
    /// carves along the outline everywhere.
    #[serde(default)]
    pub slack_px: Vec<u16>,
}

#[derive(Clone, Debug)]
pub struct Silhouette {
    pub name: String,
    /// Working image size.
    pub width: usize,
    pub height: usize,
    /// Crop rectangle in the working image.
    pub x0: usize,
    pub y0: usize,
    pub w: usize,
    pub h: usize,
    /// Crop of the mask (0/1), row-major w x h.
    pub mask: Vec<u8>,
    /// Crop of the signed distance in pixels (positive inside), row-major.
    pub sdf: Vec<f32>,
    pub threshold: f64,
    pub low_threshold: Option<f64>,
    pub touches_edge: bool,
    pub area_px: usize,
    /// See `SilhouetteMeta::top_contrast`.
    pub top_contrast: Option<f32>,
    /// See `SilhouetteMeta::slack_px`.
    pub slack_px: Vec<u16>,
    /// The signed distance the hull carves with, where it differs from
    /// `sdf` (faint sides let out: `faint_edges`).
    pub carve: Option<Vec<f32>>,
}

impl Silhouette {
    pub fn meta(&self) -> SilhouetteMeta {
        SilhouetteMeta {
            name: self.name.clone(),
            width: self.width,
            height: self.height,
            x0: self.x0,
            y0: self.y0,
            w: self.w,
            h: self.h,
            threshold: self.threshold,
            low_threshold: self.low_threshold,
            touches_edge: self.touches_edge,
            area_px: self.area_px,
            top_contrast: self.top_contrast,
            slack_px: self.slack_px.clone(),
        }
    }

    /// Rebuild from parts (as received from a worker), checking sizes.
    pub fn from_parts(meta: SilhouetteMeta, mask: Vec<u8>, sdf: Vec<f32>) -> Result<Self> {
        let n = meta.w.saturating_mul(meta.h);
        if mask.len() != n
            || sdf.len() != n
            || meta.w < 2
            || meta.h < 2
            || meta.x0 + meta.w > meta.width
            || meta.y0 + meta.h > meta.height
            || !(meta.slack_px.is_empty() || meta.slack_px.len() == 2 * meta.h)
        {
            return Err(ReconError::input(
                &meta.name,
                "silhouette data is inconsistent (internal error; please reload)",
            ));
        }
        Ok(Silhouette {
            name: meta.name,
            width: meta.width,
            height: meta.height,
            x0: meta.x0,
            y0: meta.y0,
            w: meta.w,
            h: meta.h,
            mask,
            sdf,
            threshold: meta.threshold,
            low_threshold: meta.low_threshold,
            touches_edge: meta.touches_edge,
            area_px: meta.area_px,
            top_contrast: meta.top_contrast,
            carve: None,
            slack_px: meta.slack_px,
        }
        .with_carve())
    }

    /// The carving map rebuilt from `slack_px`.
    fn with_carve(mut self) -> Self {
        self.carve = faint_edges::loosened(&self.sdf, &self.mask, self.w, self.h, &self.slack_px);
        self
    }

    /// Give the bites in the outline (`faint_edges`) slack in the carving
    /// map. For outlines against a learned background only: on a black
    /// cloth the edge is clear all round.
    pub fn with_slack_for_bites(mut self) -> Self {
        self.slack_px = faint_edges::find(&self.mask, self.w, self.h);
        self.with_carve()
    }

    /// The signed distance the hull carves with, as [`Self::sample`].
    #[inline]
    pub fn sample_carve(&self, u: f64, v: f64) -> f64 {
        self.sample_map(self.carve.as_deref().unwrap_or(&self.sdf), u, v)
    }

    /// Signed distance (px) at a continuous image point (pixel centres at
    /// i + 0.5), bilinear inside the crop; outside it, the value at the
    /// nearest crop point minus the distance to the crop (1-Lipschitz, so the
    /// hull's pruning bound holds everywhere).
    #[inline]
    pub fn sample(&self, u: f64, v: f64) -> f64 {
        self.sample_map(&self.sdf, u, v)
    }

    #[inline]
    fn sample_map(&self, map: &[f32], u: f64, v: f64) -> f64 {
        let cu = u - self.x0 as f64 - 0.5;
        let cv = v - self.y0 as f64 - 0.5;
        let maxu = (self.w - 1) as f64;
        let maxv = (self.h - 1) as f64;
        let qu = cu.clamp(0.0, maxu);
        let qv = cv.clamp(0.0, maxv);
        let outside = ((cu - qu).powi(2) + (cv - qv).powi(2)).sqrt();
        let i = (qu as usize).min(self.w.saturating_sub(2));
        let j = (qv as usize).min(self.h.saturating_sub(2));
        let fu = qu - i as f64;
        let fv = qv - j as f64;
        let w = self.w;
        let i1 = (i + 1).min(self.w - 1);
        let j1 = (j + 1).min(self.h - 1);
        let a = map[j * w + i] as f64;
        let b = map[j * w + i1] as f64;
        let c = map[j1 * w + i] as f64;
        let d = map[j1 * w + i1] as f64;
        let top = a + (b - a) * fu;
        let bot = c + (d - c) * fu;
        top + (bot - top) * fv - outside
    }

    /// Whether the working pixel (x, y) is foreground.
    #[inline]
    pub fn inside(&self, x: usize, y: usize) -> bool {
        if x < self.x0 || y < self.y0 || x >= self.x0 + self.w || y >= self.y0 + self.h {
            return false;
        }
        self.mask[(y - self.y0) * self.w + (x - self.x0)] != 0
    }

    /// Sub-pixel left and right silhouette edges on working row `y`, from the
    /// outermost zero crossings of the signed distance along the row (the
    /// sub-pixel edge may lie a pixel or two outside the binary mask); None
    /// when the row is empty.
    pub fn row_extent(&self, y: usize) -> Option<(f64, f64)> {
        if y < self.y0 || y >= self.y0 + self.h {
            return None;
        }
        let r = y - self.y0;
        let row = &self.mask[r * self.w..(r + 1) * self.w];
        if !row.iter().any(|&m| m != 0) {
            return None;
        }
        let sd = &self.sdf[r * self.w..(r + 1) * self.w];
        let first = sd.iter().position(|&v| v > 0.0)?;
        let last = sd.iter().rposition(|&v| v > 0.0)?;
        let cross = |a: usize, b: usize| -> f64 {
            // zero crossing between pixel centres a and b (one step apart)
            let (fa, fb) = (sd[a] as f64, sd[b] as f64);
            let t = if (fa - fb).abs() > 1e-9 { fa / (fa - fb) } else { 0.5 };
            a as f64 + 0.5 + t.clamp(0.0, 1.0) * (b as f64 - a as f64)
        };
        let left = if first > 0 { cross(first - 1, first) } else { first as f64 };
        let right = if last + 1 < self.w { cross(last, last + 1) } else { (last + 1) as f64 };
        Some((left + self.x0 as f64, right + self.x0 as f64))
    }

    /// Top and bottom foreground rows (inclusive) in working coordinates.
    pub fn row_range(&self) -> (usize, usize) {
        let mut top = None;
        let mut bottom = 0;
        for r in 0..self.h {
            if self.mask[r * self.w..(r + 1) * self.w].iter().any(|&m| m != 0) {
                if top.is_none() {
                    top = Some(r);
                }
                bottom = r;
            }
        }
        (top.unwrap_or(0) + self.y0, bottom + self.y0)
    }

    /// The full working-size mask (for previews and the FBP sinograms).
    pub fn full_mask(&self) -> Mask {
        let mut m = Mask::new(self.width, self.height);
        for r in 0..self.h {
            let dst = (self.y0 + r) * self.width + self.x0;
            m.data[dst..dst + self.w].copy_from_slice(&self.mask[r * self.w..(r + 1) * self.w]);
        }
        m
    }
}

fn crop_rect(mask: &Mask) -> Option<(usize, usize, usize, usize)> {
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for y in 0..mask.height {
        let row = &mask.data[y * mask.width..(y + 1) * mask.width];
        if let (Some(a), Some(b)) = (row.iter().position(|&m| m != 0), row.iter().rposition(|&m| m != 0)) {
            x0 = x0.min(a);
            x1 = x1.max(b);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if x0 == usize::MAX {
        return None;
    }
    let x0 = x0.saturating_sub(CROP_MARGIN);
    let y0 = y0.saturating_sub(CROP_MARGIN);
    let x1 = (x1 + CROP_MARGIN).min(mask.width - 1);
    let y1 = (y1 + CROP_MARGIN).min(mask.height - 1);
    Some((x0, y0, x1 - x0 + 1, y1 - y0 + 1))
}

fn crop_grey(g: &Grey, x0: usize, y0: usize, w: usize, h: usize) -> Grey {
    let mut out = Grey::new(w, h);
    for r in 0..h {
        let src = (y0 + r) * g.width + x0;
        out.data[r * w..(r + 1) * w].copy_from_slice(&g.data[src..src + w]);
    }
    out
}

/// Segment a working-resolution grey photo and build its silhouette.
pub fn from_grey(grey: &Grey, mode: ThresholdMode, name: &str) -> Result<Silhouette> {
    let seg = segment::segment(grey, mode, name)?;
    from_segmentation(grey, &seg, name)
}

/// Build the silhouette from a segmentation already made (the app's live
/// threshold preview reuses it).
pub fn from_segmentation(grey: &Grey, seg: &Segmentation, name: &str) -> Result<Silhouette> {
    let (x0, y0, w, h) = crop_rect(seg.rim.as_ref().unwrap_or(&seg.mask))
        .ok_or_else(|| ReconError::input(name, messages::NO_OBJECT.plain()))?;
    if w < 2 || h < 2 {
        return Err(ReconError::input(name, messages::OBJECT_TOO_SMALL.plain()));
    }
    let gcrop = crop_grey(grey, x0, y0, w, h);
    let mcrop = crop_mask(&seg.mask, x0, y0, w, h);
    let rim = seg.rim.as_ref().map(|r| crop_mask(r, x0, y0, w, h));
    let seg_crop = Segmentation { mask: mcrop, rim, ..seg.clone() };
    let mut sdf = segment::signed_distance_subpixel(&gcrop, &seg_crop);
    smooth_along_edges(&mut sdf, w, h);
    let top_contrast = top_contrast(&gcrop, &sdf);
    Ok(Silhouette {
        name: name.to_string(),
        width: grey.width,
        height: grey.height,
        x0,
        y0,
        w,
        h,
        mask: seg_crop.mask.data,
        sdf,
        threshold: seg.threshold,
        low_threshold: seg.low_threshold,
        touches_edge: seg.touches_edge,
        area_px: seg.area_px,
        top_contrast,
        slack_px: Vec::new(),
        carve: None,
    })
}

/// The band inside the outline where its contrast is read (px from the edge).
const BAND_PX: (f32, f32) = (2.0, 4.0);
/// The top cap: this share of the outline's height, at least TOP_MIN_ROWS.
const TOP_SHARE: f64 = 0.05;
const TOP_MIN_ROWS: usize = 3;

/// How the top of the outline stands out of the background: the median of
/// the segmented image (the difference from the background, or the luma on
/// a black cloth) a few pixels inside the outline's top, over the same
/// median all round. A model whose end is the background's own colour (a
/// white dome lit to a pale wall's grey) fades into it: the segmentation
/// stops where the difference drops under its threshold, a little inside
/// the real end, and that band reads barely above the threshold instead of
/// the model's full contrast. None when the outline is too small to tell.
pub fn top_contrast(grey: &Grey, sdf: &[f32]) -> Option<f32> {
    let (w, h) = (grey.width, grey.height);
    if sdf.len() != w * h {
        return None;
    }
    let rows: Vec<usize> = (0..h).filter(|&y| (0..w).any(|x| sdf[y * w + x] > 0.0)).collect();
    let (top, bottom) = (*rows.first()?, *rows.last()?);
    let cap = top + TOP_MIN_ROWS.max((TOP_SHARE * (bottom - top) as f64).round() as usize);
    let (mut all, mut cap_v) = (Vec::new(), Vec::new());
    for y in top..=bottom {
        for x in 0..w {
            let d = sdf[y * w + x];
            if (BAND_PX.0..=BAND_PX.1).contains(&d) {
                let v = grey.data[y * w + x] as f64;
                all.push(v);
                if y <= cap {
                    cap_v.push(v);
                }
            }
        }
    }
    if cap_v.len() < 5 || all.len() < 20 {
        return None;
    }
    let m_all = crate::axis::median(&mut all);
    let m_top = crate::axis::median(&mut cap_v);
    (m_all > 0.0).then(|| (m_top / m_all) as f32)
}

fn crop_mask(m: &Mask, x0: usize, y0: usize, w: usize, h: usize) -> Mask {
    let mut out = Mask::new(w, h);
    for r in 0..h {
        let src = (y0 + r) * m.width + x0;
        out.data[r * w..(r + 1) * w].copy_from_slice(&m.data[src..src + w]);
    }
    out
}

/// Two passes of a separable 1-2-1 filter (about a Gaussian of 1 px). A
/// signed distance map is nearly linear across an edge, so the filter keeps
/// the edge where it is, but it averages the per-pixel jitter that sensor
/// noise puts on the edge. That matters because the hull takes the minimum
/// over views: uncorrelated jitter would otherwise bias every surface
/// inwards, more so the more views there are.
fn smooth_along_edges(sdf: &mut [f32], w: usize, h: usize) {
    if w < 3 || h < 3 {
        return;
    }
    let mut tmp = vec![0f32; w * h];
    for _ in 0..2 {
        for y in 0..h {
            let row = &sdf[y * w..(y + 1) * w];
            let out = &mut tmp[y * w..(y + 1) * w];
            out[0] = row[0];
            out[w - 1] = row[w - 1];
            for x in 1..w - 1 {
                out[x] = 0.25 * (row[x - 1] + row[x + 1]) + 0.5 * row[x];
            }
        }
        for y in 0..h {
            for x in 0..w {
                let up = if y > 0 { tmp[(y - 1) * w + x] } else { tmp[y * w + x] };
                let down = if y + 1 < h { tmp[(y + 1) * w + x] } else { tmp[y * w + x] };
                sdf[y * w + x] = 0.25 * (up + down) + 0.5 * tmp[y * w + x];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model standing on a dark background (rows 60-150), its rounded
    /// end either as bright as the rest or fading into the background over
    /// its last 30 rows, as a white dome does against a pale wall.
    fn model(fading: bool) -> Grey {
        let (w, h) = (140usize, 170usize);
        let mut g = Grey::new(w, h);
        for y in 0..h {
            for x in 0..w {
                let (dx, dy) = (x as f64 - 70.0, y as f64 - 60.0);
                let inside = if y >= 60 { (40..100).contains(&x) && y < 150 } else { dx * dx + dy * dy < 900.0 };
                let mut v = 10.0;
                if inside {
                    v = 120.0;
                    if fading && y < 60 {
                        // 120 at the dome's base down to the background's 10 at its top.
                        v = 10.0 + 110.0 * ((y as f64 - 30.0) / 30.0).clamp(0.0, 1.0);
                    }
                }
                g.data[y * w + x] = v as u8;
            }
        }
        g
    }

    #[test]
    fn the_top_of_the_outline_reads_its_contrast() {
        let sharp = from_grey(&model(false), ThresholdMode::Auto, "sharp.jpg").unwrap();
        let fading = from_grey(&model(true), ThresholdMode::Auto, "fading.jpg").unwrap();
        let (s, f) = (sharp.top_contrast.unwrap(), fading.top_contrast.unwrap());
        assert!(s > 0.8, "a sharp end: {s}");
        assert!(f < 0.35, "a fading end: {f}");
        // It crosses to the workers and back.
        let back = Silhouette::from_parts(fading.meta(), fading.mask.clone(), fading.sdf.clone()).unwrap();
        assert_eq!(back.top_contrast, fading.top_contrast);
    }

    /// A bite in the outline is let out in the map the hull carves with,
    /// not in the outline, and the slack crosses to the workers and back.
    #[test]
    fn a_bite_is_slack_for_the_hull_and_crosses_the_boundary() {
        let (w, h) = (140usize, 170usize);
        let mut g = Grey::new(w, h);
        for y in 20..150 {
            // The left side from row 100 down is the background's colour.
            let left = if y >= 100 { 58 } else { 40 };
            for x in left..100 {
                g.data[y * w + x] = 120;
            }
            for x in 0..w {
                if g.data[y * w + x] == 0 {
                    g.data[y * w + x] = 10;
                }
            }
        }
        let s = from_grey(&g, ThresholdMode::Auto, "bite.jpg").unwrap().with_slack_for_bites();
        assert_eq!(s.slack_px.len(), 2 * s.h);
        let (u, v) = (48.5, 120.5);
        assert!(s.sample(u, v) < 0.0, "the outline keeps the bite");
        assert!(s.sample_carve(u, v) > 0.0, "the hull does not carve it");
        assert!(s.sample_carve(30.5, 120.5) < 0.0, "beyond the slack it does");
        assert_eq!(s.sample_carve(60.5, 60.5), s.sample(60.5, 60.5), "above the bite nothing changes");
        let back = Silhouette::from_parts(s.meta(), s.mask.clone(), s.sdf.clone()).unwrap();
        assert_eq!(back.slack_px, s.slack_px);
        assert_eq!(back.sample_carve(u, v), s.sample_carve(u, v));
        // Slack that does not fit the crop is refused, not trusted.
        let mut bad = s.meta();
        bad.slack_px.pop();
        assert!(Silhouette::from_parts(bad, s.mask.clone(), s.sdf.clone()).is_err());
    }
}
