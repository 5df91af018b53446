//! Blur: how wide the model's outline is. At each point of the outline with
//! enough contrast, the luma range around it over the steepest luma change
//! at it is the width of the edge in pixels (about 2 when sharp, 2.5 sigma
//! for a Gaussian blur of sigma); the photo's is that of the sharper part of
//! its outline. It does not depend on the light, so a set
//! can be judged against a fixed limit as well as against its own median.

use super::{median, n, Flags, PhotoMeasures};
use crate::grid::{Grey, Mask};

/// Half-size of the window the contrast across the edge is taken in.
const REACH: usize = 5;
/// Half-size of the window the steepest change is looked for in: the
/// outline found may lie a pixel or two off the photo's edge (a shadow, a
/// learned background), and the edge itself is what is measured.
const GRADIENT_REACH: usize = 3;
/// Luma range below which an edge point says nothing about blur.
const MIN_CONTRAST: f64 = 24.0;
/// The share of the outline, from its sharpest, whose width is the photo's.
const SHARP_SHARE: f64 = 0.3;
/// Outline points needed for a measure.
const MIN_POINTS: usize = 24;
/// Outline points used at most (spread evenly): enough for a stable median.
const MAX_POINTS: usize = 4000;
/// Softer than this in any photo is blurred, whatever the others are.
const ABSOLUTE_PX: f64 = 6.0;
/// Softer than the set's median by this factor, and by this many pixels, is
/// one photo that moved or lost its focus.
const RELATIVE: f64 = 1.5;
const RELATIVE_PX: f64 = 1.0;

/// The edge width, px, of the sharper part of the mask's outline.
pub(super) fn edge_width(luma: &Grey, mask: &Mask) -> Option<f64> {
    let (w, h) = (mask.width, mask.height);
    if luma.width != w || luma.height != h || w <= 2 * REACH + 2 || h <= 2 * REACH + 2 {
        return None;
    }
    let m = |x: usize, y: usize| mask.data[y * w + x] != 0;
    let mut outline = Vec::new();
    for y in REACH + 1..h - REACH - 1 {
        for x in REACH + 1..w - REACH - 1 {
            if m(x, y) && (!m(x - 1, y) || !m(x + 1, y) || !m(x, y - 1) || !m(x, y + 1)) {
                outline.push((x, y));
            }
        }
    }
    let step = outline.len().div_ceil(MAX_POINTS).max(1);
    let l = |x: usize, y: usize| luma.data[y * w + x] as f64;
    let widths: Vec<f64> = outline
        .iter()
        .step_by(step)
        .filter_map(|&(x, y)| {
            let (mut lo, mut hi) = (255.0f64, 0.0f64);
            for yy in y - REACH..=y + REACH {
                for xx in x - REACH..=x + REACH {
                    lo = lo.min(l(xx, yy));
                    hi = hi.max(l(xx, yy));
                }
            }
            let contrast = hi - lo;
            if contrast < MIN_CONTRAST {
                return None;
            }
            let mut steepest = 0.0f64;
            for yy in y - GRADIENT_REACH..=y + GRADIENT_REACH {
                for xx in x - GRADIENT_REACH..=x + GRADIENT_REACH {
                    let gx = 0.5 * (l(xx + 1, yy) - l(xx - 1, yy));
                    let gy = 0.5 * (l(xx, yy + 1) - l(xx, yy - 1));
                    steepest = steepest.max(gx.hypot(gy));
                }
            }
            (steepest > 0.0).then(|| contrast / steepest)
        })
        .collect();
    if widths.len() < MIN_POINTS {
        return None;
    }
    // The sharper part of the outline: shading softens a round model's
    // outline where it turns away from the light, but a blur softens all
    // of it.
    let mut widths = widths;
    widths.sort_by(f64::total_cmp);
    Some(widths[((widths.len() - 1) as f64 * SHARP_SHARE).round() as usize])
}

pub(super) fn check(photos: &[Option<PhotoMeasures>], flags: &mut Flags) {
    let typical = median(photos.iter().flatten().filter_map(|p| p.edge_px).collect());
    let Some(typical) = typical else { return };
    for (k, p) in photos.iter().enumerate() {
        let Some(e) = p.as_ref().and_then(|p| p.edge_px) else { continue };
        if e > ABSOLUTE_PX || (e > RELATIVE * typical && e > typical + RELATIVE_PX) {
            flags.add(k, "blurred", &[("edge_px", n(e, 1)), ("typical_px", n(typical, 1))]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::scene;
    use super::*;

    fn width_at(sigma: f64) -> f64 {
        let (g, m) = scene(320, 240, 160.0, 60.0, 30, 210, 200.0, 15.0, sigma);
        edge_width(&g, &m).unwrap()
    }

    #[test]
    fn a_sharp_edge_is_about_two_pixels_wide() {
        let w = width_at(0.0);
        assert!((1.5..=2.6).contains(&w), "{w}");
    }

    #[test]
    fn the_width_grows_with_the_blur() {
        let ws: Vec<f64> = [0.5, 1.0, 2.0, 3.0].iter().map(|&s| width_at(s)).collect();
        assert!(ws.windows(2).all(|p| p[1] > p[0] + 0.3), "{ws:?}");
        // About 2.5 sigma while the window still spans the edge.
        assert!((3.5..=6.5).contains(&ws[2]), "{ws:?}");
    }

    #[test]
    fn the_light_does_not_change_it() {
        let (g1, m1) = scene(320, 240, 160.0, 60.0, 30, 210, 220.0, 10.0, 1.5);
        let (g2, m2) = scene(320, 240, 160.0, 60.0, 30, 210, 90.0, 10.0, 1.5);
        let (a, b) = (edge_width(&g1, &m1).unwrap(), edge_width(&g2, &m2).unwrap());
        assert!((a - b).abs() < 0.4, "{a} {b}");
    }

    #[test]
    fn no_contrast_no_measure() {
        let (g, m) = scene(320, 240, 160.0, 60.0, 30, 210, 20.0, 12.0, 0.0);
        assert_eq!(edge_width(&g, &m), None);
    }
}
