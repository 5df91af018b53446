//! Silhouettes made consistent with each other: what one photo takes for
//! the model but no other photo agrees with is not the model.
//!
//! The model's shadow on the turntable, a glint, the turntable's edge where
//! the background is hard to tell from the model: each appears in some
//! photos, at a place fixed to the camera, while the model turns. The hull
//! carved from all the photos keeps only what every photo sees inside its
//! silhouette, so it carves those away (the other photos see the same
//! place, turned, as background); the model itself is inside the hull, so
//! the hull's image in a photo covers that photo's true silhouette. So each
//! silhouette is cut back to the hull's image (widened by a voxel, so no
//! true edge is touched), and the cut parts are what was not the model.

use crate::camera::{Camera, Turn};
use crate::error::Result;
use crate::method::hull::{self, HullOptions};
use crate::segment::background::fill_holes;
use crate::silhouette::Silhouette;

/// Voxel of the hull used, mm: fine enough to follow the model's edge to a
/// couple of pixels, coarse enough to be quick.
const VOXEL_MM: f64 = 2.0;
/// Extra margin beyond the projected voxel, px.
const MARGIN_PX: f64 = 2.0;
/// A silhouette changes only if the cut removes more than this share of it.
const MIN_CUT: f64 = 0.002;

/// The silhouettes `photos` (taken by `photo_camera`), cut back to the
/// image of the hull carved from `rect` (the same silhouettes rectified into
/// `level`). Returns the cleaned photos and, per photo, the share of its
/// silhouette that was cut.
pub fn clean(
    photos: &[Silhouette],
    photo_camera: &Camera,
    level: &Camera,
    rect: &[Silhouette],
    turn: &Turn,
) -> Result<(Vec<Silhouette>, Vec<f64>)> {
    let field = hull::carve(rect, level, turn, &HullOptions { voxel_mm: VOXEL_MM, slack: true })?;
    // The hull's surface nodes above the turntable: inside, with a
    // neighbour outside. Their splats outline the hull's image; filling
    // the outline's holes gives the rest.
    let inside = |i: usize, j: usize, k: usize| field.data[field.index(i, j, k)] > 0.0;
    let mut nodes = Vec::new();
    for k in 1..field.nz.saturating_sub(1) {
        for j in 1..field.ny.saturating_sub(1) {
            for i in 1..field.nx.saturating_sub(1) {
                let p = field.position(i, j, k);
                if p[1] <= 0.0 || !inside(i, j, k) {
                    continue;
                }
                let surface = !inside(i - 1, j, k)
                    || !inside(i + 1, j, k)
                    || !inside(i, j - 1, k)
                    || !inside(i, j + 1, k)
                    || !inside(i, j, k - 1)
                    || !inside(i, j, k + 1);
                if surface {
                    nodes.push(p);
                }
            }
        }
    }
    let frame = photo_camera.frame();
    let mut out = Vec::with_capacity(photos.len());
    let mut cut = Vec::with_capacity(photos.len());
    for (k, s) in photos.iter().enumerate() {
        let pose = turn.pose(k);
        // The hull's image in this photo's crop: every node splatted as a
        // square of its projected size plus the margin.
        let (w, h) = (s.w, s.h);
        let mut cover = vec![false; w * h];
        for p in &nodes {
            let q = frame.project(*p, &pose);
            if !(q.depth > 0.0) {
                continue;
            }
            let r = (0.75 * VOXEL_MM / photo_camera.mm_per_px_at(q.depth) + MARGIN_PX).ceil() as isize;
            let (cu, cv) = ((q.u - s.x0 as f64).floor() as isize, (q.v - s.y0 as f64).floor() as isize);
            for y in (cv - r).max(0)..=(cv + r).min(h as isize - 1) {
                for x in (cu - r).max(0)..=(cu + r).min(w as isize - 1) {
                    cover[y as usize * w + x as usize] = true;
                }
            }
        }
        let cover = fill_holes(&cover, w, h);
        let area = s.mask.iter().filter(|&&m| m != 0).count().max(1);
        let removed = s.mask.iter().zip(&cover).filter(|(&m, &c)| m != 0 && !c).count();
        let share = removed as f64 / area as f64;
        cut.push(share);
        if share < MIN_CUT {
            out.push(s.clone());
            continue;
        }
        let mut c = s.clone();
        for i in 0..w * h {
            if !cover[i] && c.mask[i] != 0 {
                c.mask[i] = 0;
            }
            if !cover[i] && c.sdf[i] > -1.0 {
                c.sdf[i] = -1.0;
            }
            if let Some(carve) = c.carve.as_mut() {
                if !cover[i] && carve[i] > -1.0 {
                    carve[i] = -1.0;
                }
            }
        }
        c.area_px = c.mask.iter().filter(|&&m| m != 0).count();
        out.push(c);
    }
    Ok((out, cut))
}
