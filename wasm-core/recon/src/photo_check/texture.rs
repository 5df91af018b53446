//! The background not plain: a bookshelf, a poster, a patterned curtain or
//! a person behind the model. The background learner copes with shading and
//! a cloth's folds, but every edge in the background is one more place the
//! outline can go wrong. Measured in the frame's border bands (left, right,
//! top), away from the model, as the share of pixels with a sharp local
//! change a plain wall or cloth does not have.

use super::{n, Flags, PhotoMeasures};
use crate::grid::{Grey, Mask};

/// The share of the width (left, right) and height (top) the bands take.
const BAND: f64 = 0.12;
/// Pixels this close to the model are not background.
const CLEAR_PX: usize = 6;
/// A luma change over 2 px larger than this is an edge, not noise or a fold.
const EDGE_LUMA: f64 = 16.0;
/// A background with more of its border busy than this is not plain.
const BUSY_SHARE: f64 = 0.04;

/// The share of the border bands' pixels, away from the model, at an edge.
pub(super) fn busy_share(luma: &Grey, mask: &Mask) -> f64 {
    let (w, h) = (luma.width, luma.height);
    if mask.width != w || mask.height != h || w < 8 || h < 8 {
        return 0.0;
    }
    let bx = ((BAND * w as f64).round() as usize).max(2);
    let by = ((BAND * h as f64).round() as usize).max(2);
    // Columns and rows near the model: its bounding box grown by CLEAR_PX
    // per row is enough, the bands being at the frame's edge.
    let (el, er) = super::frame::extents(mask);
    let near = |x: usize, y: usize| {
        let (y0, y1) = (y.saturating_sub(CLEAR_PX), (y + CLEAR_PX).min(h - 1));
        (y0..=y1).any(|yy| el[yy] >= 0.0 && x + CLEAR_PX >= el[yy] as usize && x <= er[yy] as usize + CLEAR_PX)
    };
    let l = |x: usize, y: usize| luma.data[y * w + x] as f64;
    let (mut busy, mut total) = (0usize, 0usize);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let in_band = x < bx || x >= w - bx || y < by;
            if !in_band || near(x, y) {
                continue;
            }
            total += 1;
            let gx = l(x + 1, y) - l(x - 1, y);
            let gy = l(x, y + 1) - l(x, y - 1);
            if gx.hypot(gy) > EDGE_LUMA {
                busy += 1;
            }
        }
    }
    if total == 0 {
        0.0
    } else {
        busy as f64 / total as f64
    }
}

pub(super) fn check(photos: &[Option<PhotoMeasures>], flags: &mut Flags) {
    for (k, p) in photos.iter().enumerate() {
        let Some(p) = p else { continue };
        if p.background_busy > BUSY_SHARE {
            flags.add(k, "background_busy", &[("percent", n(100.0 * p.background_busy, 0))]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::scene;
    use super::*;

    #[test]
    fn a_plain_or_shaded_background_is_plain() {
        let (mut g, m) = scene(320, 240, 160.0, 50.0, 30, 210, 200.0, 20.0, 0.5);
        assert_eq!(busy_share(&g, &m), 0.0);
        // A smooth light gradient and mild noise, as on a wall.
        for (i, v) in g.data.iter_mut().enumerate() {
            if m.data[i] == 0 {
                let (x, y) = (i % 320, i / 320);
                *v = (20.0 + 0.2 * y as f64 + ((x * 7 + y * 13) % 5) as f64) as u8;
            }
        }
        assert!(busy_share(&g, &m) < BUSY_SHARE, "{}", busy_share(&g, &m));
    }

    #[test]
    fn a_shelf_behind_the_model_is_busy() {
        let (mut g, m) = scene(320, 240, 160.0, 50.0, 30, 210, 200.0, 20.0, 0.5);
        // Books: vertical stripes of other shades across the top and sides.
        for (i, v) in g.data.iter_mut().enumerate() {
            let x = i % 320;
            if m.data[i] == 0 && (x / 6) % 2 == 0 {
                *v = 120;
            }
        }
        assert!(busy_share(&g, &m) > BUSY_SHARE, "{}", busy_share(&g, &m));
    }

    #[test]
    fn the_model_itself_is_not_background() {
        // A model that fills the bands does not make them busy.
        let (g, m) = scene(320, 240, 160.0, 150.0, 0, 240, 200.0, 20.0, 0.5);
        assert!(busy_share(&g, &m) < BUSY_SHARE);
    }
}
