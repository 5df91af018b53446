//! The `fbp` method, the 2017 thesis's as published: for each image row the
//! binary silhouette rows of all views form a sinogram (parallel beam); the
//! inverse Radon transform (scikit-image's `iradon`, ramp filter by default)
//! gives a cross-section; Otsu on the slice, the largest component, holes
//! filled. The only addition is centring each sinogram on the turntable axis
//! found from the photos (the thesis placed the object on the image centre).
//!
//! Slice orientation follows scikit-image: a point at column offset X and
//! row offset Y projects to detector t = X cos(theta) - Y sin(theta). A
//! turntable point (x, z) seen in view k lands at x cos(theta) + z sin(theta),
//! so columns are +x and rows run towards -z, with theta the turn angle.

use crate::camera::{Camera, Turn};
use crate::error::{ReconError, Result};
use crate::grid::{Field, Mask};
use crate::radon::{FbpPlan, Filter, Interpolation, IradonOptions};
use crate::segment::{self, otsu_float};
use crate::settings::Settings;
use crate::silhouette::Silhouette;

/// The stacked, thresholded slices as a field: positive inside the kept
/// component of each slice, with the slice grey level giving the sub-voxel
/// position of the boundary.
pub fn reconstruct_field(sils: &[Silhouette], camera: &Camera, turn: &Turn, settings: &Settings) -> Result<Field> {
    let n_views = sils.len();
    let w = sils[0].width;
    let cy = camera.cy();
    let slope = camera.axis_tilt_rad.tan();
    let s = camera.mm_per_px_at_axis();
    let col0 = camera.cx() + (camera.axis_offset_mm - camera.camera_height_mm * slope) / s;
    let axis_at = |v: f64| col0 + slope * (v - cy);

    // Rows holding the object in any view, and its largest reach from the axis.
    let (mut top, mut bottom) = (usize::MAX, 0usize);
    let mut reach: f64 = 0.0;
    for sil in sils {
        let (t, b) = sil.row_range();
        top = top.min(t);
        bottom = bottom.max(b);
        for y in t..=b {
            if let Some((l, r)) = sil.row_extent(y) {
                let a = axis_at(y as f64 + 0.5);
                reach = reach.max(a - l).max(r - a);
            }
        }
    }
    // Detectors: the thesis used the whole image row; at working resolution
    // we keep the object's reach (same reconstruction, much less work).
    let n_det = ((2.0 * reach).ceil() as usize + 8).min(w.max(16));
    let thetas: Vec<f64> = turn.degrees();
    let opts = IradonOptions {
        filter: Filter::parse(&settings.filter)?,
        interpolation: Interpolation::Linear,
        circle: true,
        output_size: None,
    };
    let mut plan = FbpPlan::new(n_det, &thetas, &opts)?;
    let o = plan.output_size();
    let c_det = (n_det / 2) as f64;
    let masks: Vec<Mask> = sils.iter().map(|s| s.full_mask()).collect();

    // Grid: ix = column, iz = o-1-row (so z increases with iz), iy = rows up.
    let rows = bottom + 1 - top;
    let ny = rows + 2;
    let v_bottom = bottom as f64 + 1.0; // a padding slice below the object
    let origin =
        [-((o / 2) as f64) * s, camera.camera_height_mm + (cy - v_bottom - 0.5) * s, -((o - 1 - o / 2) as f64) * s];
    let mut field = Field::new(o, ny, o, origin, s, -1.0);
    let mut sino = vec![0f32; n_det * n_views];
    let mut slice = vec![0f32; o * o];
    for v in top..=bottom {
        let a = axis_at(v as f64 + 0.5);
        for (k, m) in masks.iter().enumerate() {
            let row = &m.data[v * w..(v + 1) * w];
            for i in 0..n_det {
                // detector i looks along the ray (i - c) px from the axis
                let p = a + (i as f64 - c_det) - 0.5;
                let j = p.floor();
                let f = (p - j) as f32;
                let at = |q: f64| -> f32 {
                    if q < 0.0 || q >= w as f64 {
                        0.0
                    } else {
                        row[q as usize] as f32
                    }
                };
                sino[i * n_views + k] = at(j) * (1.0 - f) + at(j + 1.0) * f;
            }
        }
        plan.reconstruct(&sino, &mut slice)?;
        let t = otsu_float(&slice) as f32;
        let mut mask = Mask::new(o, o);
        for (m, &val) in mask.data.iter_mut().zip(&slice) {
            *m = (val > t) as u8;
        }
        let kept = segment::fill_holes(&segment::largest_component(&mask));
        let iy = bottom - v + 1;
        for row in 0..o {
            let iz = o - 1 - row;
            for col in 0..o {
                let val = slice[row * o + col] - t;
                let inside = kept.data[row * o + col] != 0;
                let fv = if inside { val.max(1e-4) } else { val.min(-1e-4) };
                let idx = field.index(col, iy, iz);
                field.data[idx] = fv;
            }
        }
    }
    if bottom < top {
        return Err(ReconError::reconstruction("no silhouette rows to reconstruct"));
    }
    Ok(field)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn float_otsu_splits_two_levels() {
        let mut v = vec![0.1f32; 500];
        v.extend(std::iter::repeat_n(0.9f32, 300));
        let t = otsu_float(&v);
        assert!(t > 0.1 && t < 0.9, "{t}");
    }
}
