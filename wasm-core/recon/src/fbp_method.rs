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

use crate::camera::{Camera, Direction};
use crate::error::{ReconError, Result};
use crate::fbp::{FbpPlan, Filter, Interpolation, IradonOptions};
use crate::grid::{Field, Mask};
use crate::segment;
use crate::settings::Settings;
use crate::silhouette::Silhouette;

/// scikit-image's threshold_otsu on a float image: 256 bins over
/// [min, max], bin centres, argmax of the between-class variance.
pub fn otsu_float(values: &[f32]) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        lo = lo.min(v as f64);
        hi = hi.max(v as f64);
    }
    if !(hi > lo) {
        return lo;
    }
    const NB: usize = 256;
    let mut hist = [0f64; NB];
    let width = (hi - lo) / NB as f64;
    for &v in values {
        // numpy.histogram: the last bin is closed on the right.
        let b = (((v as f64 - lo) / width) as usize).min(NB - 1);
        hist[b] += 1.0;
    }
    let centres: Vec<f64> = (0..NB).map(|i| lo + width * (i as f64 + 0.5)).collect();
    let mut w1 = [0f64; NB];
    let mut m1 = [0f64; NB];
    let (mut cw, mut cm) = (0.0, 0.0);
    for i in 0..NB {
        cw += hist[i];
        cm += hist[i] * centres[i];
        w1[i] = cw;
        m1[i] = if cw > 0.0 { cm / cw } else { 0.0 };
    }
    let mut w2 = [0f64; NB];
    let mut m2 = [0f64; NB];
    let (mut cw, mut cm) = (0.0, 0.0);
    for i in (0..NB).rev() {
        cw += hist[i];
        cm += hist[i] * centres[i];
        w2[i] = cw;
        m2[i] = if cw > 0.0 { cm / cw } else { 0.0 };
    }
    let mut best = (f64::NEG_INFINITY, 0usize);
    for i in 0..NB - 1 {
        let v = w1[i] * w2[i + 1] * (m1[i] - m2[i + 1]).powi(2);
        if v > best.0 {
            best = (v, i);
        }
    }
    centres[best.1]
}

/// The stacked, thresholded slices as a field: positive inside the kept
/// component of each slice, with the slice grey level giving the sub-voxel
/// position of the boundary.
pub fn reconstruct_field(sils: &[Silhouette], camera: &Camera, direction: Direction, settings: &Settings) -> Result<Field> {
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
    let thetas: Vec<f64> = (0..n_views).map(|k| direction.sign() * k as f64 * 360.0 / n_views as f64).collect();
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
    let origin = [
        -((o / 2) as f64) * s,
        camera.camera_height_mm + (cy - v_bottom - 0.5) * s,
        -((o - 1 - o / 2) as f64) * s,
    ];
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
        v.extend(std::iter::repeat(0.9f32).take(300));
        let t = otsu_float(&v);
        assert!(t > 0.1 && t < 0.9, "{t}");
    }
}
