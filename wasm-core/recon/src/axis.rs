//! The turntable axis, found from the photos: opposite views are mirror
//! images about the axis, so on every image row the left edge of view k and
//! the right edge of the view half a turn later average to the axis column.
//! Fitting those midpoints over the rows gives the axis as a line in the
//! image: its column at the principal row and its lean (tilt).
//!
//! For an odd number of views there is no exactly opposite photo; the right
//! edge half a turn later is interpolated between the two nearest views.

use crate::camera::{Camera, Projection};
use crate::error::{ReconError, Result};
use crate::messages;
use crate::silhouette::Silhouette;

#[derive(Clone, Debug, PartialEq)]
pub struct AxisEstimate {
    /// Axis column (working px, continuous) at the principal row v = cy.
    pub column: f64,
    /// du/dv of the axis line in the image.
    pub slope: f64,
    /// Rows that took part in the fit.
    pub rows_used: usize,
    /// Root-mean-square distance of the per-row midpoints from the line, px.
    pub residual_px: f64,
    /// Per view pair: mean absolute disagreement (px) between a view's left
    /// edges and the mirrored right edges of the opposite view, after the fit.
    /// Large values mean the object moved or a photo is out of order.
    pub pair_disagreement_px: Vec<f64>,
}

impl AxisEstimate {
    pub fn tilt_rad(&self) -> f64 {
        self.slope.atan()
    }

    /// Column of the axis line at row v.
    pub fn column_at(&self, v: f64, cy: f64) -> f64 {
        self.column + self.slope * (v - cy)
    }

    /// Put the estimate into a camera: the axis offset in mm at the base and
    /// the tilt, so that the turntable axis projects onto the fitted line.
    pub fn apply(&self, camera: &mut Camera) {
        let tilt = self.tilt_rad();
        camera.axis_tilt_rad = tilt;
        let h = camera.camera_height_mm;
        let scale = match camera.projection {
            Projection::Pinhole { focal_px, distance_mm } => distance_mm / focal_px,
            Projection::Orthographic { mm_per_px } => mm_per_px,
        };
        // The axis meets the principal row at height h / cos(tilt), where it
        // has moved by -h tan(tilt) from its base (see camera.rs).
        camera.axis_offset_mm = (self.column - camera.cx()) * scale + h * tilt.tan();
    }
}

/// Per view, the sub-pixel extents of every working row (None where empty).
pub fn extents(sils: &[Silhouette]) -> Vec<Vec<Option<(f64, f64)>>> {
    sils.iter().map(|s| (0..s.height).map(|y| s.row_extent(y)).collect()).collect()
}

/// Median (mean of the middle two for an even count); sorts `v`.
pub(crate) fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The view half a turn after each view: (k0, k1, w) such that it is view
/// k0 turned towards view k1 by the fraction w of the way (w = 0: exactly
/// view k0). From the views' turn angles, so a set that turns more or less
/// than once, or unevenly, pairs the right views.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Opposite {
    pub k0: usize,
    pub k1: usize,
    pub w: f64,
}

/// The opposite of every view from the turn angles (radians, any sign).
pub fn opposites(angles: &[f64]) -> Vec<Opposite> {
    let tau = std::f64::consts::TAU;
    let n = angles.len();
    let mut sorted: Vec<(f64, usize)> = angles.iter().enumerate().map(|(k, a)| (a.rem_euclid(tau), k)).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    (0..n)
        .map(|k| {
            let target = (angles[k] + std::f64::consts::PI).rem_euclid(tau);
            // The last sorted angle at or below the target (cyclically).
            let i = sorted.iter().rposition(|s| s.0 <= target + 1e-12).unwrap_or(n - 1);
            let (a0, k0) = sorted[i];
            let (a1, k1) = sorted[(i + 1) % n];
            let span = (a1 - a0).rem_euclid(tau);
            let into = (target - a0).rem_euclid(tau);
            let w = if span > 1e-12 { (into / span).clamp(0.0, 1.0) } else { 0.0 };
            Opposite { k0, k1, w }
        })
        .collect()
}

/// Right edge on row `y` of the view half a turn after, interpolated
/// linearly between its two neighbouring views.
fn right_at(ext: &[Vec<Option<(f64, f64)>>], o: Opposite, y: usize) -> Option<f64> {
    let r0 = ext[o.k0][y]?.1;
    if o.w < 1e-9 {
        return Some(r0);
    }
    let r1 = ext[o.k1][y]?.1;
    Some(r0 * (1.0 - o.w) + r1 * o.w)
}

/// Estimate the axis line from the silhouettes of N views at the turn
/// `angles` (radians), taken by a level camera whose principal row is `cy`.
pub fn estimate(sils: &[Silhouette], cy: f64, angles: &[f64]) -> Result<AxisEstimate> {
    let n = sils.len();
    if n < 2 {
        return Err(ReconError::reconstruction(messages::AXIS_TOO_FEW_VIEWS.plain()));
    }
    let ext = extents(sils);
    // Rows seen in every view, trimmed at top and bottom, where edges are
    // steep and the mirror relation is least reliable.
    let (mut top, mut bottom) = (0usize, usize::MAX);
    for s in sils {
        let (t, b) = s.row_range();
        top = top.max(t);
        bottom = bottom.min(b);
    }
    if bottom <= top + 4 {
        return Err(ReconError::reconstruction(messages::AXIS_ROWS_NOT_SHARED.plain()));
    }
    let span = bottom - top;
    let lo = top + span / 10;
    let hi = bottom - span / 10;
    if angles.len() != n {
        return Err(ReconError::reconstruction("internal error: one turn angle is needed per view"));
    }
    let opp = opposites(angles);
    let mut rows = Vec::new(); // (v, median midpoint)
    for y in lo..=hi {
        let mut mids = Vec::with_capacity(n);
        for k in 0..n {
            let Some((l, _)) = ext[k][y] else { continue };
            let Some(r) = right_at(&ext, opp[k], y) else { continue };
            mids.push(0.5 * (l + r));
        }
        // The mean, not the median: under perspective a single pair's
        // midpoint is biased by the object's offset from the axis, and that
        // bias cancels over a full turn only on average.
        if mids.len() == n {
            rows.push((y as f64 + 0.5, mids.iter().sum::<f64>() / n as f64));
        }
    }
    if rows.len() < 3 {
        return Err(ReconError::reconstruction(messages::AXIS_TOO_FEW_ROWS.plain()));
    }
    // Least squares line u = c + s (v - cy), twice, dropping rows beyond
    // three robust standard deviations the second time.
    let fit = |pts: &[(f64, f64)]| -> (f64, f64) {
        let m = pts.len() as f64;
        let (sv, su) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0 - cy, a.1 + p.1));
        let (mv, mu) = (sv / m, su / m);
        let (mut num, mut den) = (0.0, 0.0);
        for p in pts {
            num += (p.0 - cy - mv) * (p.1 - mu);
            den += (p.0 - cy - mv).powi(2);
        }
        let s = if den > 1e-9 { num / den } else { 0.0 };
        (mu - s * mv, s)
    };
    let (c, s) = fit(&rows);
    let mut res: Vec<f64> = rows.iter().map(|p| (p.1 - c - s * (p.0 - cy)).abs()).collect();
    let mad = median(&mut res.clone()).max(0.05);
    res = rows.iter().map(|p| (p.1 - c - s * (p.0 - cy)).abs()).collect();
    let kept: Vec<(f64, f64)> =
        rows.iter().zip(&res).filter(|(_, r)| **r <= 3.0 * 1.4826 * mad).map(|(p, _)| *p).collect();
    let (c, s) = if kept.len() >= 3 { fit(&kept) } else { (c, s) };
    let rms = (kept.iter().map(|p| (p.1 - c - s * (p.0 - cy)).powi(2)).sum::<f64>() / kept.len().max(1) as f64).sqrt();

    // Opposite views mirror each other about the axis line, not about a
    // vertical line: when the axis leans, a point's mirror lies on another
    // row. Refine by measuring the edges along lines perpendicular to the
    // current axis estimate, a few times.
    let (mut c, mut s) = (c, s);
    for _ in 0..3 {
        match refine(sils, &opp, c, s, cy, lo, hi) {
            Some((dc, ds)) => {
                c += dc;
                s += ds;
                if dc.abs() < 1e-3 && ds.abs() < 1e-6 {
                    break;
                }
            }
            None => break,
        }
    }

    // Disagreement of each view with its mirrored opposite, about the line.
    let mut pair = Vec::with_capacity(n);
    for k in 0..n {
        let (mut sum, mut cnt) = (0.0, 0usize);
        for y in (lo..=hi).step_by(2) {
            let Some((l, _)) = ext[k][y] else { continue };
            let Some(r) = right_at(&ext, opp[k], y) else { continue };
            let a = c + s * (y as f64 + 0.5 - cy);
            sum += (l + r - 2.0 * a).abs();
            cnt += 1;
        }
        pair.push(if cnt > 0 { sum / cnt as f64 } else { f64::NAN });
    }
    Ok(AxisEstimate { column: c, slope: s, rows_used: kept.len(), residual_px: rms, pair_disagreement_px: pair })
}

/// Least-squares line y = a + b x through `pts`, refitted twice without the
/// points beyond three robust standard deviations: rows where every view
/// shows the same shadow or glint on one side (a shadow on the turntable
/// falls on the same side of the model in every photo) would otherwise
/// lean the axis.
fn robust_line(pts: &[(f64, f64)]) -> (f64, f64) {
    let fit = |pts: &[&(f64, f64)]| -> (f64, f64) {
        let m = pts.len() as f64;
        let (mx, my) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
        let (mx, my) = (mx / m, my / m);
        let (mut num, mut den) = (0.0, 0.0);
        for p in pts {
            num += (p.0 - mx) * (p.1 - my);
            den += (p.0 - mx).powi(2);
        }
        let b = if den > 1e-9 { num / den } else { 0.0 };
        (my - b * mx, b)
    };
    let mut kept: Vec<&(f64, f64)> = pts.iter().collect();
    let mut line = fit(&kept);
    for _ in 0..2 {
        let mut res: Vec<f64> = pts.iter().map(|p| (p.1 - line.0 - line.1 * p.0).abs()).collect();
        let mad = median(&mut res).max(0.02);
        let next: Vec<&(f64, f64)> =
            pts.iter().filter(|p| (p.1 - line.0 - line.1 * p.0).abs() <= 3.0 * 1.4826 * mad).collect();
        if next.len() < 3 || next.len() == kept.len() {
            break;
        }
        kept = next;
        line = fit(&kept);
    }
    line
}

/// Outermost silhouette edge along the ray from `a` in direction `n`
/// (unit), as a distance in px; sphere tracing on the signed distance map
/// from `far` inwards.
fn edge_along(sil: &Silhouette, a: (f64, f64), n: (f64, f64), far: f64) -> Option<f64> {
    let mut lam = far;
    let at = |l: f64| sil.sample(a.0 + l * n.0, a.1 + l * n.1);
    let mut d = at(lam);
    if d >= 0.0 {
        return None;
    }
    let mut prev = (lam, d);
    while lam > 0.0 {
        let step = (-d).max(0.25);
        lam -= step;
        d = at(lam);
        if d >= 0.0 {
            // zero crossing between prev and here
            let t = prev.1 / (prev.1 - d);
            return Some(prev.0 + t * (lam - prev.0));
        }
        prev = (lam, d);
    }
    None
}

/// One refinement of the axis line (c, s): the mean over views of the
/// mirrored edge mismatch, measured perpendicular to the line, fitted
/// linearly along it. Returns (dc, ds).
fn refine(sils: &[Silhouette], opp: &[Opposite], c: f64, s: f64, cy: f64, lo: usize, hi: usize) -> Option<(f64, f64)> {
    let n = sils.len();
    let norm = (1.0 + s * s).sqrt();
    let nrm = (1.0 / norm, -s / norm); // towards +u
    let far = sils.iter().map(|x| (x.w + x.h) as f64).fold(0.0, f64::max);
    let mut pts = Vec::new();
    for y in (lo..=hi).step_by(2) {
        let v = y as f64 + 0.5;
        let a = (c + s * (v - cy), v);
        let mut lefts = Vec::with_capacity(n);
        let mut rights = Vec::with_capacity(n);
        for sil in sils {
            lefts.push(edge_along(sil, a, (-nrm.0, -nrm.1), far));
            rights.push(edge_along(sil, a, nrm, far));
        }
        let mut sum = 0.0;
        let mut cnt = 0usize;
        for k in 0..n {
            let o = opp[k];
            let (Some(l), Some(r0)) = (lefts[k], rights[o.k0]) else { continue };
            let r = if o.w < 1e-9 {
                r0
            } else {
                match rights[o.k1] {
                    Some(r1) => r0 * (1.0 - o.w) + r1 * o.w,
                    None => continue,
                }
            };
            // the axis should move by (r - l) / 2 along +normal
            sum += 0.5 * (r - l);
            cnt += 1;
        }
        if cnt == n {
            pts.push((v - cy, sum / n as f64));
        }
    }
    if pts.len() < 3 {
        return None;
    }
    let (a0, b) = robust_line(&pts);
    // A shift e(v) along the normal moves the column by e * norm at fixed v.
    Some((a0 * norm, b * norm))
}

#[cfg(test)]
mod tests {
    use super::robust_line;

    /// A shadow on the turntable moves the rows near the base the same way
    /// in every view: the line through the rest is found as if it were not
    /// there, where a plain least-squares fit leans.
    #[test]
    fn robust_line_ignores_rows_a_shadow_moves() {
        let mut pts: Vec<(f64, f64)> =
            (0..200).map(|i| (i as f64, 3.0 + 0.01 * i as f64 + 0.05 * ((i * 7919) % 13) as f64 / 13.0)).collect();
        for p in pts.iter_mut().skip(180) {
            p.1 += 6.0;
        }
        let (a, b) = robust_line(&pts);
        assert!((b - 0.01).abs() < 5e-4, "slope {b}");
        assert!((a - 3.025).abs() < 0.05, "intercept {a}");
    }

    #[test]
    fn robust_line_is_least_squares_without_outliers() {
        let pts: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, -1.0 + 0.2 * i as f64)).collect();
        let (a, b) = robust_line(&pts);
        assert!((a + 1.0).abs() < 1e-9 && (b - 0.2).abs() < 1e-12);
    }
}
