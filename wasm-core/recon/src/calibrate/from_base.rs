//! What the object's base tells about the camera: its height above the
//! turntable and how far it looks down.
//!
//! The base stands on y = 0. Its near half is the bottom of every
//! silhouette: seen from a lens `h` above the table, a base point `D` mm
//! away appears `atan(h / D)` below the horizon, and a camera pitched down
//! by `phi` sees it `f tan(atan(h / D) - phi)` px below its principal point.
//! Across one silhouette `D` changes along the base (the near point is
//! closer than the sides), so the bottom contour's *curvature* gives `h`
//! and its *height in the image* then gives `phi`. With the base's outline
//! (the hull's sections just above the plane, carried down to it) every
//! view predicts its bottom contour for a given (h, phi); the pair that
//! matches the observed contours of all views, by robust least squares, is
//! the one the photos were taken from.
//!
//! A tape-measured height is only good to a millimetre or so, and an error
//! in it moves the whole reconstruction up or down: near a rounded tip, 0.3
//! mm of height is a percent of circumference. A tripod is never level to a
//! tenth of a degree, and a few degrees of pitch taken as level cost 7-21%
//! of circumference. So both are fitted whenever the base is flat and
//! clear, and kept as given (with a warning) when it is not.

use crate::axis::median;
use crate::camera::{Camera, Projection, Turn};
use crate::method::hull::{Bounds, Carver};
use crate::silhouette::Silhouette;

/// Heights of the two sections that stand in for the base outline, mm: the
/// first pass high enough to be above the base even if the height is 10 mm
/// off (below the true base the hull is a cone that shrinks fast), the
/// second near it, once the frame is right.
pub const PASSES_MM: [(f64, f64); 2] = [(12.0, 20.0), (3.0, 8.0)];
/// Largest change of the outline between the sections (scaled to 5 mm of
/// height) for a base to count as flat with near-vertical sides, mm.
const MAX_CHANGE_MM: f64 = 2.5;
/// The pitch's systematic error from the edge estimator: the sub-pixel edge
/// lies 0.1-0.2 px further out where the base's side is in shade than where
/// it faces the light, and that bends the bottom contour like a lower
/// camera looking further down (0.15-0.2 degrees on rendered photos).
/// Added to the statistical error in what is reported.
const PITCH_BIAS_RAD: f64 = 0.0031;
/// Rays that sample a section outline.
const RAYS: usize = 360;
/// Bottom-contour columns whose predicted slope is steeper than this
/// (dv/du) are left out: near the ends of the base the contour turns
/// vertical, where a horizontal error becomes a large vertical one.
const MAX_SLOPE: f64 = 0.4;
/// The same when only the height is fitted.
const MAX_SLOPE_HEIGHT: f64 = 0.12;

/// The base outline, on y = 0, in the turntable frame at view 0.
#[derive(Clone, Debug)]
pub struct BaseOutline {
    pub points: Vec<[f64; 3]>,
    /// Median change of the outline between the two sections, scaled to 5
    /// mm of height: small for a flat base with near-vertical sides.
    pub side_change_mm: f64,
}

impl BaseOutline {
    pub fn is_flat_base(&self) -> bool {
        self.side_change_mm <= MAX_CHANGE_MM
    }
}

/// The hull's sections at `y_low` and `y_high` along common rays from the
/// low section's centre, each ray's boundary carried down to y = 0 (limb
/// sides taper a little). None when a section is missing.
pub fn base_outline(carver: &Carver, bounds: &Bounds, y_low: f64, y_high: f64, step: f64) -> Option<BaseOutline> {
    let radius = bounds.radius_mm + 2.0;
    // Centre: centroid of the inside nodes of a coarse grid.
    let coarse = 4.0f64.max(step);
    let n = (2.0 * radius / coarse).ceil() as usize + 1;
    let (mut cx, mut cz, mut m) = (0.0, 0.0, 0.0);
    for j in 0..n {
        for i in 0..n {
            let (x, z) = (-radius + i as f64 * coarse, -radius + j as f64 * coarse);
            if carver.value([x, y_low, z], -1.0) >= 0.0 {
                cx += x;
                cz += z;
                m += 1.0;
            }
        }
    }
    if m == 0.0 {
        return None;
    }
    let (cx, cz) = (cx / m, cz / m);
    let reach = radius + cx.abs().max(cz.abs());
    let boundary = |y: f64, c: f64, s: f64| -> Option<f64> {
        let f = |t: f64| carver.value([cx + t * c, y, cz + t * s], -step);
        let mut out = reach;
        let mut t = reach - step;
        while t > 0.0 && f(t) < 0.0 {
            out = t;
            t -= step;
        }
        if t <= 0.0 {
            return None;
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
        Some(0.5 * (lo + hi))
    };
    let mut points = Vec::with_capacity(RAYS);
    let mut change = Vec::with_capacity(RAYS);
    for k in 0..RAYS {
        let (s, c) = (k as f64 * std::f64::consts::TAU / RAYS as f64).sin_cos();
        let (Some(a), Some(b)) = (boundary(y_low, c, s), boundary(y_high, c, s)) else { continue };
        let t0 = a + (a - b) * y_low / (y_high - y_low);
        change.push((a - b).abs() * 5.0 / (y_high - y_low));
        points.push([cx + t0 * c, 0.0, cz + t0 * s]);
    }
    if points.len() < RAYS / 2 {
        return None;
    }
    Some(BaseOutline { points: smooth_outline(&points, cx, cz), side_change_mm: median(&mut change) })
}

/// The hull's section is a polygon of tangent lines, outside the object
/// between the points where they touch it (by up to r (1 / cos(pi / 2N) - 1)
/// for N views). A low-pass filter on the outline's radius about its centre
/// (Fourier terms up to OUTLINE_ORDER) rounds those corners off, halving
/// the excess, while keeping any shape a limb's base has.
fn smooth_outline(points: &[[f64; 3]], cx: f64, cz: f64) -> Vec<[f64; 3]> {
    let polar: Vec<(f64, f64)> =
        points.iter().map(|p| ((p[2] - cz).atan2(p[0] - cx), (p[0] - cx).hypot(p[2] - cz))).collect();
    let m = polar.len() as f64;
    let mut coef = Vec::with_capacity(OUTLINE_ORDER + 1);
    for k in 0..=OUTLINE_ORDER {
        let (mut a, mut b) = (0.0, 0.0);
        for &(t, r) in &polar {
            a += r * (k as f64 * t).cos();
            b += r * (k as f64 * t).sin();
        }
        let norm = if k == 0 { 1.0 / m } else { 2.0 / m };
        coef.push((a * norm, b * norm));
    }
    polar
        .iter()
        .map(|&(t, _)| {
            let r: f64 =
                coef.iter().enumerate().map(|(k, &(a, b))| a * (k as f64 * t).cos() + b * (k as f64 * t).sin()).sum();
            [cx + r * t.cos(), 0.0, cz + r * t.sin()]
        })
        .collect()
}

/// Fourier terms kept in the base outline (a limb's base is smooth; the
/// hull's corners are at twice the number of views and above).
const OUTLINE_ORDER: usize = 12;

/// The observed bottom contour of a silhouette: for every column, the row
/// where the signed distance crosses zero below its lowest positive value
/// (sub-pixel). Columns whose object reaches the crop's bottom are left out
/// (the crop keeps a margin, so that is the frame edge, an error elsewhere).
pub fn bottom_contour(s: &Silhouette) -> Vec<(f64, f64)> {
    let (w, h) = (s.w, s.h);
    let mut out = Vec::new();
    for c in 0..w {
        let Some(r) = (0..h).rev().find(|&r| s.sdf[r * w + c] > 0.0) else { continue };
        if r + 1 >= h {
            continue;
        }
        let (a, b) = (s.sdf[r * w + c] as f64, s.sdf[(r + 1) * w + c] as f64);
        let t = if a - b > 1e-9 { a / (a - b) } else { 0.5 };
        out.push(((s.x0 + c) as f64 + 0.5, (s.y0 + r) as f64 + 0.5 + t.clamp(0.0, 1.0)));
    }
    out
}

/// Lower envelope (largest v) of a closed polygon at the integer column
/// centres x0 + 0.5 .. : per column, the lowest point of the projected base.
fn lower_envelope(poly: &[(f64, f64)], x0: i64, n: usize) -> Vec<f64> {
    let mut env = vec![f64::NEG_INFINITY; n];
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (lo, hi) = if a.0 <= b.0 { (a, b) } else { (b, a) };
        let c0 = ((lo.0 - 0.5).ceil() as i64).max(x0);
        let c1 = ((hi.0 - 0.5).floor() as i64).min(x0 + n as i64 - 1);
        for c in c0..=c1 {
            let u = c as f64 + 0.5;
            let t = if hi.0 - lo.0 > 1e-12 { (u - lo.0) / (hi.0 - lo.0) } else { 0.0 };
            let v = lo.1 + t * (hi.1 - lo.1);
            let k = (c - x0) as usize;
            if v > env[k] {
                env[k] = v;
            }
        }
    }
    env
}

/// One view's observed bottom contour, kept as (u, v) pairs.
struct ViewContour {
    view: usize,
    points: Vec<(f64, f64)>,
}

/// Residuals (observed - predicted row, px) of every contour point of
/// every view, in a fixed order; None where the prediction does not cover
/// the column (or its slope is too steep to trust).
fn residuals(
    contours: &[ViewContour],
    outline: &BaseOutline,
    camera: &Camera,
    turn: &Turn,
    max_slope: f64,
) -> Vec<Option<f64>> {
    let frame = camera.frame();
    let mut out = Vec::new();
    for vc in contours {
        let pose = turn.pose(vc.view);
        let poly: Vec<(f64, f64)> = outline
            .points
            .iter()
            .map(|p| {
                let q = frame.project(*p, &pose);
                (q.u, q.v)
            })
            .collect();
        let (umin, umax) = poly.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.0), a.1.max(p.0)));
        if !(umax - umin > 4.0) {
            out.extend(std::iter::repeat_n(None, vc.points.len()));
            continue;
        }
        let x0 = umin.floor() as i64 - 1;
        let n = (umax.ceil() as i64 - x0 + 2).max(1) as usize;
        let env = lower_envelope(&poly, x0, n);
        for &(u, v) in &vc.points {
            let k = (u - 0.5).round() as i64 - x0;
            let r = if k < 1 || k as usize + 1 >= n {
                None
            } else {
                let k = k as usize;
                let (a, b, c) = (env[k - 1], env[k], env[k + 1]);
                (a.is_finite() && b.is_finite() && c.is_finite() && (0.5 * (c - a)).abs() <= max_slope).then_some(v - b)
            };
            out.push(r);
        }
    }
    out
}

/// Residuals of the bottom contours against the base outline for a camera,
/// with each point's position along the contour (-1 at the left end of the
/// base's image, +1 at the right), for diagnostics.
pub fn contour_residuals(
    photos: &[Silhouette],
    camera: &Camera,
    turn: &Turn,
    outline: &BaseOutline,
) -> Vec<(usize, f64, f64)> {
    let contours: Vec<ViewContour> =
        photos.iter().enumerate().map(|(view, s)| ViewContour { view, points: bottom_contour(s) }).collect();
    let r = residuals(&contours, outline, camera, turn, MAX_SLOPE);
    let mut out = Vec::new();
    let mut i = 0;
    for vc in &contours {
        let used: Vec<(f64, f64)> =
            vc.points.iter().zip(&r[i..i + vc.points.len()]).filter_map(|(p, r)| r.map(|r| (p.0, r))).collect();
        i += vc.points.len();
        let (lo, hi) = used.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.0), a.1.max(p.0)));
        for (u, r) in used {
            out.push((vc.view, 2.0 * (u - lo) / (hi - lo).max(1.0) - 1.0, r));
        }
    }
    out
}

/// What the base said about the camera.
#[derive(Clone, Debug, PartialEq)]
pub struct BasePose {
    pub camera_height_mm: f64,
    pub pitch_rad: f64,
    /// Whether the pitch was fitted (else kept as given).
    pub pitch_fitted: bool,
    /// The pitch was fitted, found indistinguishable from zero and set to
    /// zero (the height then refitted alone).
    pub pitch_zeroed: bool,
    /// One standard error of the fitted height, mm, and pitch, radians,
    /// from the residuals.
    pub height_sigma_mm: f64,
    pub pitch_sigma_rad: f64,
    /// The statistical part of `pitch_sigma_rad` alone (what decides
    /// whether a pitch is there at all).
    pub pitch_noise_rad: f64,
    /// Robust spread (1.4826 MAD) of the per-view median residuals,
    /// converted to mm at the base: large when the views disagree about
    /// where the base is (no clear bottom, the turntable in the
    /// silhouettes, a shadow).
    pub spread_mm: f64,
    /// Robust residual of the contour points after the fit, px.
    pub residual_px: f64,
    pub views: usize,
    pub points: usize,
}

/// Fit the camera height (and, with `fit_pitch`, the pitch) of `camera`, a
/// camera of the photos `photos` (not rectified), to their bottom contours
/// and the base outline. None when too few views show a clear bottom.
pub fn fit_base_pose(
    photos: &[Silhouette],
    camera: &Camera,
    turn: &Turn,
    outline: &BaseOutline,
    fit_pitch: bool,
) -> Option<BasePose> {
    let Projection::Pinhole { focal_px, distance_mm } = camera.projection else { return None };
    let contours: Vec<ViewContour> =
        photos.iter().enumerate().map(|(view, s)| ViewContour { view, points: bottom_contour(s) }).collect();
    let n_params = if fit_pitch { 2 } else { 1 };
    // The height alone is best read where the contour is lowest and flat:
    // there the base's side faces the camera and its edge is the least
    // biased. The pitch needs the contour's curvature, so the whole of it.
    let max_slope = if fit_pitch { MAX_SLOPE } else { MAX_SLOPE_HEIGHT };
    let with = |p: &[f64]| -> Camera {
        let mut c = *camera;
        c.camera_height_mm = p[0];
        if fit_pitch {
            c.pitch_rad = p[1];
        }
        c
    };
    let mut p = vec![camera.camera_height_mm, camera.pitch_rad];
    p.truncate(n_params);
    let view_of: Vec<usize> = contours.iter().flat_map(|c| std::iter::repeat_n(c.view, c.points.len())).collect();
    let steps = [0.05, 1e-4];
    let mut sigma = 1.0;
    let mut cov = [[0.0; 2]; 2];
    for iter in 0..8 {
        let r0 = residuals(&contours, outline, &with(&p), turn, max_slope);
        let used: Vec<f64> = r0.iter().flatten().copied().collect();
        if used.len() < 20 {
            return None;
        }
        // Robust scale from the residuals about their median.
        let med = median(&mut used.clone());
        let mut abs: Vec<f64> = used.iter().map(|a| (a - med).abs()).collect();
        sigma = (1.4826 * median(&mut abs)).max(0.05);
        // Numeric Jacobian: the same points with each parameter nudged.
        let jac: Vec<Vec<Option<f64>>> = (0..n_params)
            .map(|k| {
                let mut q = p.clone();
                q[k] += steps[k];
                let r1 = residuals(&contours, outline, &with(&q), turn, max_slope);
                r0.iter().zip(&r1).map(|(a, b)| Some((b.as_ref()? - a.as_ref()?) / steps[k])).collect()
            })
            .collect();
        // Weighted normal equations (Tukey biweight: points beyond 3 sigma
        // from the current fit do not count).
        let mut a = [[0.0; 2]; 2];
        let mut g = [0.0; 2];
        for (i, r) in r0.iter().enumerate() {
            let Some(r) = *r else { continue };
            let Some(js): Option<Vec<f64>> = jac.iter().map(|j| j[i]).collect() else { continue };
            let z = (r - med) / sigma;
            let w = if z.abs() > 3.0 { 0.0 } else { (1.0 - (z / 3.0).powi(2)).powi(2) };
            for x in 0..n_params {
                g[x] += w * js[x] * r;
                for y in 0..n_params {
                    a[x][y] += w * js[x] * js[y];
                }
            }
        }
        let delta = if n_params == 1 {
            if a[0][0].abs() < 1e-12 {
                return None;
            }
            cov = [[1.0 / a[0][0], 0.0], [0.0, 0.0]];
            vec![-g[0] / a[0][0]]
        } else {
            let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
            if det.abs() < 1e-18 {
                return None;
            }
            cov = [[a[1][1] / det, -a[0][1] / det], [-a[1][0] / det, a[0][0] / det]];
            vec![-(cov[0][0] * g[0] + cov[0][1] * g[1]), -(cov[1][0] * g[0] + cov[1][1] * g[1])]
        };
        // Keep steps sane: no more than 20 mm or 3 degrees at once.
        let d0 = delta[0].clamp(-20.0, 20.0);
        p[0] += d0;
        let mut small = d0.abs() < 0.005;
        if n_params == 2 {
            let d1 = delta[1].clamp(-0.05, 0.05);
            p[1] += d1;
            small &= d1.abs() < 2e-6;
        }
        if small && iter > 0 {
            break;
        }
    }
    let last = residuals(&contours, outline, &with(&p), turn, max_slope);
    // Per-view agreement: median residual of each view, in mm at the base.
    let mut per_view: Vec<f64> = Vec::new();
    for k in 0..photos.len() {
        let mut rs: Vec<f64> =
            last.iter().zip(&view_of).filter(|(r, v)| r.is_some() && **v == k).filter_map(|(r, _)| *r).collect();
        if rs.len() >= 5 {
            per_view.push(median(&mut rs));
        }
    }
    let views = per_view.len();
    if views < (photos.len() / 2).max(3) {
        return None;
    }
    let points = last.iter().flatten().count();
    let mm_per_px = distance_mm / focal_px;
    let mpv = median(&mut per_view.clone());
    let mut dev: Vec<f64> = per_view.iter().map(|v| (v - mpv).abs()).collect();
    let spread_mm = 1.4826 * median(&mut dev) * mm_per_px;
    // Standard errors: the points of one view's contour are correlated (the
    // edge of a view moves as a whole), so count views, not points.
    let inflation = (points as f64 / views as f64).sqrt();
    let s2 = sigma * sigma;
    Some(BasePose {
        camera_height_mm: p[0],
        pitch_rad: if fit_pitch { p[1] } else { camera.pitch_rad },
        pitch_fitted: fit_pitch,
        pitch_zeroed: false,
        height_sigma_mm: (cov[0][0] * s2).max(0.0).sqrt() * inflation,
        pitch_noise_rad: if fit_pitch { (cov[1][1] * s2).max(0.0).sqrt() * inflation } else { 0.0 },
        pitch_sigma_rad: if fit_pitch {
            ((cov[1][1] * s2).max(0.0) * inflation * inflation + PITCH_BIAS_RAD * PITCH_BIAS_RAD).sqrt()
        } else {
            0.0
        },
        spread_mm,
        residual_px: sigma,
        views,
        points,
    })
}

/// A first guess of the pitch from the typed camera height: the lowest
/// silhouette row is the base's near edge, about one base radius in front
/// of the axis. Good to a few tenths of a degree, enough to start the fit.
pub fn pitch_guess(photos: &[Silhouette], camera: &Camera) -> Option<f64> {
    let Projection::Pinhole { focal_px, distance_mm } = camera.projection else { return None };
    let mut rows = Vec::new();
    let mut widths = Vec::new();
    for s in photos {
        let c = bottom_contour(s);
        let Some(&(_, v)) = c.iter().max_by(|a, b| a.1.total_cmp(&b.1)) else { continue };
        rows.push(v);
        let (l, r) = c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.0), a.1.max(p.0)));
        widths.push(r - l);
    }
    if rows.len() < 3 {
        return None;
    }
    let v = median(&mut rows);
    let r_base = 0.5 * median(&mut widths) * distance_mm / focal_px;
    let down = (camera.camera_height_mm / (distance_mm - r_base).max(1.0)).atan();
    Some(down - ((v - camera.cy()) / focal_px).atan())
}
