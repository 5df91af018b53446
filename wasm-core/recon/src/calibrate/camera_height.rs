//! Camera height from the object's base.
//!
//! A camera height typed from a tape measure is good to a millimetre or so,
//! and an error in it moves the whole reconstruction up or down by the same
//! amount (a level pinhole maps a height error to a pure vertical shift).
//! Near a rounded tip the sections shrink by several millimetres of
//! circumference per millimetre of height, so 0.3 mm of rounding there is a
//! 1 % circumference error. The photos fix it: the lowest point of every
//! silhouette is the near edge of the base, which sits on the turntable
//! plane y = 0. With the base's outline (the hull's section just above the
//! plane) each view predicts that lowest row for a given camera height; the
//! height that matches the observed rows, median over views, is the one the
//! photos were taken from.

use crate::axis::median;
use crate::camera::{Camera, Projection, Turn};
use crate::method::hull::{Bounds, Carver};
use crate::report::CameraReport;
use crate::settings::Settings;
use crate::silhouette::Silhouette;

/// Height of the section that stands in for the base outline, mm: above a
/// height error of a few mm (below the true base the hull is a cone that
/// shrinks fast), and low enough that limb sides are still near vertical.
const SECTION_MM: f64 = 3.0;
/// A second section, to see how the sides run down to the base.
const CHECK_MM: f64 = 8.0;
/// Largest change of the near edge's depth between the two sections for a
/// base to count as flat with near-vertical sides, mm.
const MAX_CHANGE_MM: f64 = 2.5;
/// Rays that sample a section outline.
const RAYS: usize = 360;

/// What the photos say about the camera height.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseFit {
    /// Camera height that puts the base on y = 0, mm.
    pub camera_height_mm: f64,
    /// Median absolute deviation of the per-view estimates, mm.
    pub spread_mm: f64,
    /// Views that gave an estimate.
    pub views: usize,
}

/// Sub-pixel row of the lowest silhouette point: for every column the row
/// where the signed distance crosses zero below its lowest positive value,
/// then a parabola through the columns within 1.5 px of the lowest, so
/// per-column jitter averages out.
pub fn lowest_row(s: &Silhouette) -> Option<f64> {
    let (w, h) = (s.w, s.h);
    let mut rows: Vec<(f64, f64)> = Vec::new();
    for c in 0..w {
        let Some(r) = (0..h).rev().find(|&r| s.sdf[r * w + c] > 0.0) else { continue };
        if r + 1 >= h {
            // Touches the crop's bottom: the crop always keeps a margin, so
            // this is the frame edge, which is an error elsewhere.
            return None;
        }
        let (a, b) = (s.sdf[r * w + c] as f64, s.sdf[(r + 1) * w + c] as f64);
        let t = if a - b > 1e-9 { a / (a - b) } else { 0.5 };
        rows.push(((s.x0 + c) as f64 + 0.5, (s.y0 + r) as f64 + 0.5 + t.clamp(0.0, 1.0)));
    }
    let vmax = rows.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    if !vmax.is_finite() {
        return None;
    }
    let near: Vec<(f64, f64)> = rows.into_iter().filter(|p| p.1 >= vmax - 1.5).collect();
    if near.len() < 5 {
        return Some(vmax);
    }
    // Least squares v = a + b x + c x^2 about the mean column.
    let xm = near.iter().map(|p| p.0).sum::<f64>() / near.len() as f64;
    let (mut s0, mut s1, mut s2, mut s3, mut s4, mut t0, mut t1, mut t2) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for &(x, v) in &near {
        let x = x - xm;
        s0 += 1.0;
        s1 += x;
        s2 += x * x;
        s3 += x * x * x;
        s4 += x * x * x * x;
        t0 += v;
        t1 += x * v;
        t2 += x * x * v;
    }
    let m = [[s0, s1, s2], [s1, s2, s3], [s2, s3, s4]];
    let Some([a, b, c]) = solve3(m, [t0, t1, t2]) else { return Some(vmax) };
    // The peak of a downward parabola (v grows downwards, so c < 0), kept
    // within the columns used; otherwise the data are not a single bottom.
    let (lo, hi) = near.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(p.0 - xm), h.max(p.0 - xm)));
    if c < 0.0 {
        let x = -b / (2.0 * c);
        if x >= lo && x <= hi {
            return Some(a + b * x + c * x * x);
        }
    }
    Some(near.iter().map(|p| p.1).sum::<f64>() / near.len() as f64)
}

fn solve3(m: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    if d.abs() < 1e-12 {
        return None;
    }
    let mut out = [0.0; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let mut mi = m;
        for row in 0..3 {
            mi[row][i] = r[row];
        }
        *o = det(mi) / d;
    }
    Some(out)
}

/// Outline of the hull's section at `y`, as far as the camera height needs
/// it: the outermost boundary point along `RAYS` rays from an inside
/// point, which includes every point of the section's convex hull (the
/// lowest image point of a base is always one of those). Marching in from
/// outside keeps the cost low: an outside point usually fails its first
/// view.
fn section_outline(carver: &Carver, radius: f64, y: f64, step: f64) -> Vec<[f64; 3]> {
    // Centre: centroid of the inside nodes of a coarse grid.
    let coarse = 4.0f64.max(step);
    let n = (2.0 * radius / coarse).ceil() as usize + 1;
    let (mut cx, mut cz, mut m) = (0.0, 0.0, 0.0);
    for j in 0..n {
        for i in 0..n {
            let (x, z) = (-radius + i as f64 * coarse, -radius + j as f64 * coarse);
            if carver.value([x, y, z], -1.0) >= 0.0 {
                cx += x;
                cz += z;
                m += 1.0;
            }
        }
    }
    if m == 0.0 {
        return Vec::new();
    }
    let (cx, cz) = (cx / m, cz / m);
    let reach = radius + cx.abs().max(cz.abs());
    let mut pts = Vec::with_capacity(RAYS);
    for k in 0..RAYS {
        let (s, c) = (k as f64 * std::f64::consts::TAU / RAYS as f64).sin_cos();
        let at = |t: f64| [cx + t * c, y, cz + t * s];
        let f = |t: f64| carver.value(at(t), -step);
        let mut out = reach;
        let mut t = reach - step;
        while t > 0.0 && f(t) < 0.0 {
            out = t;
            t -= step;
        }
        if t <= 0.0 {
            continue;
        }
        let (mut lo, mut hi) = (t, out);
        for _ in 0..12 {
            let mid = 0.5 * (lo + hi);
            if f(mid) >= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let p = at(0.5 * (lo + hi));
        pts.push([p[0], 0.0, p[2]]);
    }
    pts
}

/// The camera height at which the base outline, seen through each view,
/// reaches down exactly to that view's lowest silhouette row. `None` for the
/// orthographic model (it has no camera height to find) or when too few
/// views have a clear bottom.
pub fn fit_camera_height(sils: &[Silhouette], camera: &Camera, turn: &Turn, bounds: &Bounds) -> Option<BaseFit> {
    let Projection::Pinhole { focal_px, .. } = camera.projection else { return None };
    let n = sils.len();
    let mut cam = *camera;
    let mut fit = None;
    // Twice: the outlines are taken in the frame of the current height.
    // The first pass uses sections high enough to be above the base even
    // if that height is 10 mm off (below the base the hull is a cone that
    // shrinks fast); the second, in the corrected frame, those near it.
    for (pass, (y_low, y_high)) in [(12.0, 20.0), (SECTION_MM, CHECK_MM)].into_iter().enumerate() {
        let carver = Carver::new(sils, &cam, turn, 1.0);
        let step = cam.mm_per_px_at_axis().clamp(0.25, 2.0);
        let low = section_outline(&carver, bounds.radius_mm + 2.0, y_low, step);
        let high = section_outline(&carver, bounds.radius_mm + 2.0, y_high, step);
        if low.len() < RAYS / 2 || high.len() < RAYS / 2 {
            return None;
        }
        let (mut est, mut change) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for (k, s) in sils.iter().enumerate() {
            let Some(v_obs) = lowest_row(s) else { continue };
            let pose = turn.pose(k);
            // The outline point nearest the camera in this view and its depth.
            let nearest = |o: &[[f64; 3]]| {
                o.iter().map(|p| cam.project(*p, &pose)).fold((f64::NEG_INFINITY, 0.0), |b, q| {
                    if q.v > b.0 {
                        (q.v, q.depth)
                    } else {
                        b
                    }
                })
            };
            let (v_low, depth_low) = nearest(&low);
            let (_, depth_high) = nearest(&high);
            // The base is at y = 0: carry the near edge's depth down from
            // the two sections (limb sides taper a little).
            let depth = depth_low + (depth_low - depth_high) * y_low / (y_high - y_low);
            change.push((depth_low - depth_high).abs() * (CHECK_MM - SECTION_MM) / (y_high - y_low));
            // v = cy - f (y - h) / depth: the predicted row of the base edge
            // for the current height, then the height that moves it to the
            // observed row.
            let v_pred = cam.cy() + (v_low - cam.cy()) * depth_low / depth;
            est.push(cam.camera_height_mm + (v_obs - v_pred) * depth / focal_px);
        }
        if est.len() < (n / 2).max(3) {
            return None;
        }
        // Not a flat base with near-vertical sides (a rounded bottom, an
        // object on a point): its lowest point is not the section's.
        if pass == 1 && median(&mut change) > MAX_CHANGE_MM {
            return None;
        }
        let med = median(&mut est.clone());
        let mut dev: Vec<f64> = est.iter().map(|e| (e - med).abs()).collect();
        let spread = median(&mut dev);
        cam.camera_height_mm = med;
        fit = Some(BaseFit { camera_height_mm: med, spread_mm: spread, views: est.len() });
    }
    fit
}

/// Let the photos correct the camera height: the base sits on y = 0, and
/// a tape-measured height is only good to a millimetre or so, which near a
/// rounded tip is a percent of circumference (see `base`). Kept as typed,
/// with a warning, when the views disagree about the base (no clear bottom,
/// the turntable itself in the silhouettes) or the correction is
/// implausibly large.
pub fn refine_camera_height(
    sils: &[Silhouette],
    camera: &mut Camera,
    report: &mut CameraReport,
    settings: &Settings,
    turn: &Turn,
    b: &Bounds,
    warnings: &mut Vec<String>,
) {
    if !matches!(camera.projection, Projection::Pinhole { .. }) {
        return;
    }
    let given = camera.camera_height_mm;
    let typed = settings.camera_height_mm.is_some();
    let Some(fit) = fit_camera_height(sils, camera, turn, b) else {
        if typed {
            warnings.push("the base of the object is not flat or not clear in the photos, so the camera height is used as typed (it cannot be checked)".to_string());
        }
        return;
    };
    let h = fit.camera_height_mm;
    let limit = (0.2 * given.abs()).max(20.0);
    if fit.spread_mm > 1.5 || (typed && (h - given).abs() > limit) || h <= 0.0 {
        if typed {
            warnings.push(format!(
                "the photos do not agree on where the base of the object is (they suggest a camera height of {h:.0} mm, spread {:.1} mm, against {given:.0} mm typed); the typed height is used: check it, and that the base is visible against the background",
                fit.spread_mm
            ));
        }
        return;
    }
    if typed {
        if (h - given).abs() > 3.0 {
            warnings.push(format!(
                "the base of the object puts the camera {h:.1} mm above the turntable, not {given:.1} mm as typed; {h:.1} mm is used (check the tape measurement)"
            ));
        }
        report.camera_height_source = "refined from the base";
        report.camera_height_given_mm = Some(given);
    } else {
        report.camera_height_source = "estimated from the base";
        if let Some(w) = warnings.iter_mut().find(|w| w.starts_with("camera height not given")) {
            *w = format!("camera height not given; estimated {h:.1} mm from the base of the object (type the measured height to have it checked)");
        }
    }
    camera.camera_height_mm = h;
    report.camera_height_mm = h;
}
