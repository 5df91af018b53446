//! Silhouettes seen by a pitched, rolled or distorting camera, re-drawn as
//! its level, distortion-free equivalent would have seen them.
//!
//! Both cameras share the lens centre, so the map between their images is
//! a pure rotation of the rays (plus the lens distortion): it does not
//! depend on how far away anything is. After this every later stage (the
//! turntable axis, the camera height from the base, the hull, the thesis's
//! per-row sinograms) works on level images, where image rows are
//! horizontal planes and opposite views are mirror images.
//!
//! The signed distance map is resampled (bilinear, through
//! [`Silhouette::sample`]), so its zero level set, the silhouette edge, maps
//! exactly; its values stay in the source camera's pixels, which differ
//! from the level camera's by the map's local scale (within a few percent
//! for the pitches and distortions a clinic meets). Nothing downstream
//! depends on that scale: the hull keeps the minimum over views, and the
//! minimum of functions with the right zero sets has the right zero set.

use crate::camera::{reproject, Camera};
use crate::silhouette::{Silhouette, CROP_MARGIN};

/// Spacing of the exactly mapped grid, px.
const GRID: usize = 8;

/// The silhouette `sil` taken by `from`, as the camera `to` (same lens
/// centre, normally `from.level_equivalent()`) would have seen it.
pub fn rectify(sil: &Silhouette, from: &Camera, to: &Camera) -> Silhouette {
    if from == to {
        return sil.clone();
    }
    let (ff, tf) = (from.frame(), to.frame());
    // The crop's border, mapped into the level image, bounds the new crop.
    let (x0, y0) = (sil.x0 as f64, sil.y0 as f64);
    let (x1, y1) = ((sil.x0 + sil.w) as f64, (sil.y0 + sil.h) as f64);
    let (mut u0, mut u1, mut v0, mut v1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    let steps = 64;
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let (a, b) = (x0 + t * (x1 - x0), y0 + t * (y1 - y0));
        for (u, v) in [(a, y0), (a, y1), (x0, b), (x1, b)] {
            if let Some((p, q)) = reproject(&ff, &tf, u, v) {
                u0 = u0.min(p);
                u1 = u1.max(p);
                v0 = v0.min(q);
                v1 = v1.max(q);
            }
        }
    }
    let clip = |x: f64, n: usize| x.max(0.0).min(n as f64) as usize;
    let nx0 = clip(u0.floor() - 1.0, to.width);
    let ny0 = clip(v0.floor() - 1.0, to.height);
    let nx1 = clip(u1.ceil() + 1.0, to.width).max(nx0 + 2).min(to.width);
    let ny1 = clip(v1.ceil() + 1.0, to.height).max(ny0 + 2).min(to.height);
    let (w, h) = (nx1.saturating_sub(nx0).max(2), ny1.saturating_sub(ny0).max(2));
    // The map is smooth (a rotation of the rays and a mild radial
    // distortion), so it is evaluated on a grid every GRID px and
    // interpolated bilinearly: well under 0.001 px from the exact map.
    let (gw, gh) = (w.div_ceil(GRID) + 1, h.div_ceil(GRID) + 1);
    let mut grid = vec![(f64::NAN, f64::NAN); gw * gh];
    for gj in 0..gh {
        for gi in 0..gw {
            let (u, v) = ((nx0 + gi * GRID) as f64 + 0.5, (ny0 + gj * GRID) as f64 + 0.5);
            if let Some(p) = reproject(&tf, &ff, u, v) {
                grid[gj * gw + gi] = p;
            }
        }
    }
    let mut sdf = vec![0f32; w * h];
    let mut mask = vec![0u8; w * h];
    let mut carve = sil.carve.as_ref().map(|_| vec![0f32; w * h]);
    for j in 0..h {
        let (gj, fj) = (j / GRID, (j % GRID) as f64 / GRID as f64);
        for i in 0..w {
            let (gi, fi) = (i / GRID, (i % GRID) as f64 / GRID as f64);
            let c = |a: usize, b: usize| grid[b * gw + a];
            let (p00, p10, p01, p11) = (c(gi, gj), c(gi + 1, gj), c(gi, gj + 1), c(gi + 1, gj + 1));
            let lerp = |a: f64, b: f64, t: f64| a + (b - a) * t;
            let us = lerp(lerp(p00.0, p10.0, fi), lerp(p01.0, p11.0, fi), fj);
            let vs = lerp(lerp(p00.1, p10.1, fi), lerp(p01.1, p11.1, fi), fj);
            let d = if us.is_finite() && vs.is_finite() { sil.sample(us, vs) } else { -(CROP_MARGIN as f64) };
            sdf[j * w + i] = d as f32;
            mask[j * w + i] = (d > 0.0) as u8;
            if let Some(c) = carve.as_mut() {
                let d = if us.is_finite() && vs.is_finite() { sil.sample_carve(us, vs) } else { -(CROP_MARGIN as f64) };
                c[j * w + i] = d as f32;
            }
        }
    }
    let area_px = mask.iter().filter(|&&m| m != 0).count();
    Silhouette {
        name: sil.name.clone(),
        width: to.width,
        height: to.height,
        x0: nx0,
        y0: ny0,
        w,
        h,
        mask,
        sdf,
        threshold: sil.threshold,
        top_contrast: sil.top_contrast,
        // Rows of the photo are not rows here: the carving map carries them.
        slack_px: Vec::new(),
        carve,
        low_threshold: sil.low_threshold,
        touches_edge: sil.touches_edge,
        area_px,
    }
}

/// A point of the level camera's image back in the photo (for reports and
/// for drawing on the photos). None when it is not in front of the camera.
pub fn to_photo(level: &Camera, photo: &Camera, u: f64, v: f64) -> Option<(f64, f64)> {
    if level == photo {
        return Some((u, v));
    }
    reproject(&level.frame(), &photo.frame(), u, v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Projection, ViewPose};

    /// A silhouette of a disc of `r` px around (cu, cv) in a `w` x `h`
    /// image, with an exact signed distance.
    fn disc(w: usize, h: usize, cu: f64, cv: f64, r: f64) -> Silhouette {
        let mut sdf = vec![0f32; w * h];
        let mut mask = vec![0u8; w * h];
        for j in 0..h {
            for i in 0..w {
                let d = r - ((i as f64 + 0.5 - cu).powi(2) + (j as f64 + 0.5 - cv).powi(2)).sqrt();
                sdf[j * w + i] = d as f32;
                mask[j * w + i] = (d > 0.0) as u8;
            }
        }
        let area_px = mask.iter().filter(|&&m| m != 0).count();
        Silhouette {
            name: "disc".into(),
            width: w,
            height: h,
            x0: 0,
            y0: 0,
            w,
            h,
            mask,
            sdf,
            threshold: 0.0,
            low_threshold: None,
            touches_edge: false,
            area_px,
            top_contrast: None,
            slack_px: Vec::new(),
            carve: None,
        }
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn edges_land_where_the_level_camera_sees_them() {
        let level0 = Camera::new(400, 300, Projection::Pinhole { focal_px: 500.0, distance_mm: 700.0 }, 150.0);
        let photo = Camera { pitch_rad: 7f64.to_radians(), roll_rad: -1.2f64.to_radians(), k1: -0.06, ..level0 };
        let level = photo.level_equivalent();
        let sil = disc(400, 300, 210.0, 160.0, 60.0);
        let out = rectify(&sil, &photo, &level);
        // Points on the photo's edge circle map to the zero crossing of the
        // rectified distance map.
        let (pf, lf) = (photo.frame(), level.frame());
        for k in 0..24 {
            let a = k as f64 * std::f64::consts::TAU / 24.0;
            let (u, v) = (210.0 + 60.0 * a.cos(), 160.0 + 60.0 * a.sin());
            let (p, q) = reproject(&pf, &lf, u, v).expect("in front");
            let d = out.sample(p, q);
            assert!(d.abs() < 0.02, "edge point {k}: {d}");
        }
        // And a world point seen by both.
        let w = [30.0, 160.0, 10.0];
        let pose = ViewPose::from_angle(0.0);
        let a = photo.project(w, &pose);
        let b = level.project(w, &pose);
        let (p, q) = to_photo(&level, &photo, b.u, b.v).expect("in front");
        assert!((p - a.u).abs() < 1e-6 && (q - a.v).abs() < 1e-6);
    }
}
