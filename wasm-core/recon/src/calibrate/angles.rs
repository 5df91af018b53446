//! The turn angle of every view, from the silhouettes.
//!
//! A hand-turned table is off by a degree or two per view, and a set may
//! turn more or less than once (16 photos that turn 376 degrees). As the
//! object turns, the silhouette's left and right edge on each image row
//! trace smooth periodic functions of the turn angle (for a convex section
//! in a parallel view they are its support function; perspective keeps them
//! smooth and periodic). So each edge trajectory is fitted with a short
//! Fourier series, and each view's angle is moved to where its edges sit on
//! the trajectories of the others: alternating least squares over the
//! angles and the series. A view's own sample pulls the series towards it,
//! so the angle updates are scaled by the leave-one-out factor 1 / (1 - p/n)
//! (p coefficients, n views). The step between views is chosen first, by the
//! same fit's residual over a range of steps.
//!
//! What this cannot see, it does not claim: a round section looks the same
//! at every angle, and then the angles do not matter for the hull either.
//! Views whose edges carry too little angle information keep their nominal
//! angle, and the report says how well each was determined. The direction
//! of the turn is not visible here (a mirrored trajectory is as smooth);
//! `direction` decides it, and the angles found here are signed with it.
//! View 0 defines the frame (width_a is left-right in the first photo), so
//! its offset is zero by definition.

use crate::axis::median;
use crate::camera::{Camera, Direction, Turn};
use crate::error::Result;
use crate::method::hull::{self, HullOptions};
use crate::silhouette::Silhouette;

/// Smallest share of the nominal step, per view, that the step search
/// explores around it (a 376-degree set of 16 is 4.4% off).
const STEP_RANGE: f64 = 0.08;
/// How much larger a view's angle error is than its tracks' residuals say
/// (they share the view's segmentation errors); measured on rendered sets.
const SHARED_ERROR: f64 = 10.0;
/// The offsets are used only when they stand out of their errors: a mean
/// square of offset / error above this (a well-turned table gives about 1).
const SIGNIFICANT_CHI2: f64 = 3.0;
/// The angle of a view is left at its nominal value when its standard
/// error (before the SHARED_ERROR allowance: 3.2 times this after it)
/// would exceed this, degrees.
const MAX_SIGMA_DEG: f64 = 0.75;

/// What the silhouettes say about the turn.
#[derive(Clone, Debug, PartialEq)]
pub struct TurnFit {
    /// Step between views, radians (positive; the direction is separate).
    pub step_rad: f64,
    /// Offset of each view from k * step, radians (view 0: 0), counter-
    /// clockwise positive for a counter-clockwise turn.
    pub offsets_rad: Vec<f64>,
    /// One standard error per view, radians (infinite where undetermined).
    pub sigma_rad: Vec<f64>,
    /// Whether each offset was determined (else kept at zero).
    pub determined: Vec<bool>,
    /// Whether the offsets as a whole stand out of their errors (a table
    /// turned evenly gives offsets within their errors: then even steps are
    /// the better estimate).
    pub significant: bool,
    /// Relative residual of the trajectory fit at the nominal step and at
    /// the chosen one (root mean square, px).
    pub residual_nominal_px: f64,
    pub residual_px: f64,
    /// Trajectories (row sides) that took part.
    pub tracks: usize,
}

/// Edge trajectories: per (row, side), the edge of every view, px.
struct Tracks {
    edges: Vec<Vec<f64>>,
}

fn tracks(sils: &[Silhouette]) -> Option<Tracks> {
    let (mut top, mut bottom) = (0usize, usize::MAX);
    for s in sils {
        let (t, b) = s.row_range();
        top = top.max(t);
        bottom = bottom.min(b);
    }
    if bottom <= top + 10 {
        return None;
    }
    // Rows seen in every view, trimmed as for the axis (steep edges and the
    // base's shadows live at the ends); every other row (neighbours share
    // their noise).
    let span = bottom - top;
    let (lo, hi) = (top + span / 10, bottom - span / 10);
    let mut edges = Vec::new();
    for y in (lo..=hi).step_by(2) {
        let ext: Option<Vec<(f64, f64)>> = sils.iter().map(|s| s.row_extent(y)).collect();
        let Some(ext) = ext else { continue };
        edges.push(ext.iter().map(|e| e.0).collect());
        edges.push(ext.iter().map(|e| e.1).collect());
    }
    (edges.len() >= 8).then_some(Tracks { edges })
}

/// Fourier design row at angle t for order m: [1, cos t, sin t, ..., cos mt, sin mt].
fn basis(t: f64, m: usize, out: &mut Vec<f64>) {
    out.clear();
    out.push(1.0);
    for k in 1..=m {
        let (s, c) = (k as f64 * t).sin_cos();
        out.push(c);
        out.push(s);
    }
}

/// Solve the normal equations `a x = b` (symmetric positive definite,
/// small) by Cholesky; None when singular.
fn solve_spd(mut a: Vec<f64>, mut b: Vec<f64>, n: usize) -> Option<Vec<f64>> {
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= a[j * n + k] * a[j * n + k];
        }
        if d <= 1e-12 {
            return None;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / d;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[i * n + k] * b[k];
        }
        b[i] = s / a[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[k * n + i] * b[k];
        }
        b[i] = s / a[i * n + i];
    }
    Some(b)
}

/// The fitted series of every track at the given angles: per track, the
/// coefficients. One design (the angles are shared), so one factorisation.
fn fit_series(t: &Tracks, angles: &[f64], m: usize) -> Option<Vec<Vec<f64>>> {
    let p = 2 * m + 1;
    let mut row = Vec::with_capacity(p);
    let mut ata = vec![0.0; p * p];
    for &a in angles {
        basis(a, m, &mut row);
        for i in 0..p {
            for j in 0..p {
                ata[i * p + j] += row[i] * row[j];
            }
        }
    }
    let mut out = Vec::with_capacity(t.edges.len());
    let rows: Vec<Vec<f64>> = angles
        .iter()
        .map(|&a| {
            let mut r = Vec::with_capacity(p);
            basis(a, m, &mut r);
            r
        })
        .collect();
    for e in &t.edges {
        let mut atb = vec![0.0; p];
        for (r, &v) in rows.iter().zip(e) {
            for i in 0..p {
                atb[i] += r[i] * v;
            }
        }
        out.push(solve_spd(ata.clone(), atb, p)?);
    }
    Some(out)
}

fn eval(c: &[f64], t: f64) -> (f64, f64) {
    // Value and derivative.
    let (mut v, mut d) = (c[0], 0.0);
    for k in 1..=(c.len() - 1) / 2 {
        let (s, co) = (k as f64 * t).sin_cos();
        let (a, b) = (c[2 * k - 1], c[2 * k]);
        v += a * co + b * s;
        d += k as f64 * (-a * s + b * co);
    }
    (v, d)
}

/// Root-mean-square residual of the trajectory fit at `angles`.
fn residual(t: &Tracks, angles: &[f64], m: usize) -> Option<f64> {
    let series = fit_series(t, angles, m)?;
    let (mut s, mut n) = (0.0, 0usize);
    for (c, e) in series.iter().zip(&t.edges) {
        for (&a, &v) in angles.iter().zip(e) {
            s += (v - eval(c, a).0).powi(2);
            n += 1;
        }
    }
    Some((s / n.max(1) as f64).sqrt())
}

/// Fourier order for n views: a limb's edges change slowly with the angle
/// (an elliptic section is the second harmonic, an offset one the first),
/// and a short series leaves each view's angle well constrained by the
/// others (at least three samples per coefficient).
fn order(n: usize) -> usize {
    ((n.saturating_sub(1)) / 4).clamp(1, 4)
}

/// The step between views from the hull: turned by the right step the views
/// agree and carve away the least, so the coarse hull's (smooth) volume is
/// largest. A scan over +-STEP_RANGE of `nominal`, then a parabola through
/// the best three. Returns (step, volume at the step, volume at nominal).
pub fn step_from_hull(
    sils: &[Silhouette],
    camera: &Camera,
    direction: Direction,
    nominal: f64,
    voxel_mm: f64,
    y_min: f64,
) -> Result<(f64, f64, f64)> {
    let n = sils.len();
    let opts = HullOptions { voxel_mm, slack: false };
    let volume = |step: f64| -> Result<f64> {
        Ok(hull::soft_volume_above(&hull::carve(sils, camera, &Turn::with_step(n, step, direction), &opts)?, y_min))
    };
    let k_max = 8i32;
    let at = |i: f64| nominal * (1.0 + STEP_RANGE * i / k_max as f64);
    let mut vols = Vec::with_capacity(2 * k_max as usize + 1);
    for i in -k_max..=k_max {
        vols.push(volume(at(i as f64))?);
    }
    let v_nominal = vols[k_max as usize];
    let (best, _) =
        vols.iter().enumerate().fold((0usize, f64::NEG_INFINITY), |b, (i, &v)| if v > b.1 { (i, v) } else { b });
    // Refine around the best of the coarse grid with a finer one.
    let centre = best as f64 - k_max as f64;
    let mut fine = Vec::new();
    for j in -4..=4 {
        let i = centre + j as f64 * 0.25;
        fine.push((i, if j == 0 { vols[best] } else { volume(at(i))? }));
    }
    let (bj, _) =
        fine.iter().enumerate().fold((0usize, f64::NEG_INFINITY), |b, (i, p)| if p.1 > b.1 { (i, p.1) } else { b });
    let mut i_best = fine[bj].0;
    if bj > 0 && bj + 1 < fine.len() {
        let (a, b, c) = (fine[bj - 1].1, fine[bj].1, fine[bj + 1].1);
        let den = a - 2.0 * b + c;
        if den < 0.0 {
            i_best += 0.25 * (0.5 * (a - c) / den).clamp(-0.5, 0.5);
        }
    }
    Ok((at(i_best), fine[bj].1, v_nominal))
}

/// Slow distortions of the angle sequence are invisible to the trajectory
/// fit: warping the angles smoothly around the turn warps the trajectories
/// into other smooth ones (the fit cannot tell a slightly different shape
/// from a slightly different turn). A hand-turned table's errors are view
/// by view, not slow, so the offsets' slowest components over the turn
/// (mean, once and twice per turn) are removed (least squares, over the
/// views' nominal angles), then view 0 set back to 0.
fn remove_slow_modes(off: &mut [f64], step: f64) {
    let n = off.len();
    let m = if n >= 12 { 2 } else { 1 };
    let p = 2 * m + 1;
    let mut ata = vec![0.0; p * p];
    let mut atb = vec![0.0; p];
    let mut row = Vec::with_capacity(p);
    for (k, &o) in off.iter().enumerate() {
        basis(k as f64 * step, m, &mut row);
        for i in 0..p {
            atb[i] += row[i] * o;
            for j in 0..p {
                ata[i * p + j] += row[i] * row[j];
            }
        }
    }
    if let Some(c) = solve_spd(ata, atb, p) {
        for (k, o) in off.iter_mut().enumerate() {
            *o -= eval(&c, k as f64 * step).0;
        }
    }
    let o0 = off[0];
    off.iter_mut().for_each(|o| *o -= o0);
}

/// Estimate the step and the per-view offsets. `step_given` fixes the step;
/// otherwise the nominal is one full turn over the views. None when the
/// silhouettes share too few rows.
pub fn estimate(sils: &[Silhouette], step_given: Option<f64>) -> Option<TurnFit> {
    let n = sils.len();
    if n < 6 {
        return None;
    }
    let t = tracks(sils)?;
    let m = order(n);
    let nominal = step_given.unwrap_or(std::f64::consts::TAU / n as f64);
    let at = |step: f64, off: &[f64]| -> Vec<f64> { (0..n).map(|k| k as f64 * step + off[k]).collect() };
    let zero = vec![0.0; n];
    let residual_nominal = residual(&t, &at(nominal, &zero), m)?;
    // The step: a scan of the residual over +-STEP_RANGE, then a parabola
    // through the best three. A set can also turn less than once.
    let mut step = nominal;
    if step_given.is_none() {
        let k_max = 40;
        let mut best = (residual_nominal, 0i32);
        let mut res = vec![f64::INFINITY; 2 * k_max + 1];
        for i in -(k_max as i32)..=(k_max as i32) {
            let s = nominal * (1.0 + STEP_RANGE * i as f64 / k_max as f64);
            if let Some(r) = residual(&t, &at(s, &zero), m) {
                res[(i + k_max as i32) as usize] = r;
                if r < best.0 {
                    best = (r, i);
                }
            }
        }
        let i = (best.1 + k_max as i32) as usize;
        let mut frac = 0.0;
        if i > 0 && i + 1 < res.len() && res[i - 1].is_finite() && res[i + 1].is_finite() {
            let (a, b, c) = (res[i - 1], res[i], res[i + 1]);
            let den = a - 2.0 * b + c;
            if den > 1e-12 {
                frac = (0.5 * (a - c) / den).clamp(-0.5, 0.5);
            }
        }
        step = nominal * (1.0 + STEP_RANGE * (best.1 as f64 + frac) / k_max as f64);
    }
    // Per-view angles, view by view (Gauss-Seidel): the series fitted to
    // the other views, then the angle at which this view's edges sit on it.
    // View 0 is the frame and stays at 0.
    let mut angles = at(step, &zero);
    let mut sigma = vec![f64::INFINITY; n];
    sigma[0] = 0.0;
    let others: Vec<Vec<usize>> = (0..n).map(|k| (0..n).filter(|&j| j != k).collect()).collect();
    for _sweep in 0..40 {
        let mut moved = 0.0f64;
        for k in 1..n {
            let idx = &others[k];
            let sub: Vec<f64> = idx.iter().map(|&j| angles[j]).collect();
            let sub_tracks = Tracks { edges: t.edges.iter().map(|e| idx.iter().map(|&j| e[j]).collect()).collect() };
            let Some(series) = fit_series(&sub_tracks, &sub, m) else { continue };
            // Robust scale: this view's residuals against the others' series.
            let res: Vec<(f64, f64)> = series
                .iter()
                .zip(&t.edges)
                .map(|(c, e)| {
                    let (v, d) = eval(c, angles[k]);
                    (e[k] - v, d)
                })
                .collect();
            let mut abs: Vec<f64> = res.iter().map(|r| r.0.abs()).collect();
            let scale = (1.4826 * median(&mut abs)).max(0.02);
            let (mut num, mut den) = (0.0, 0.0);
            for &(r, d) in &res {
                // Tukey weights: edges that do not follow (a shadow, a glint)
                // do not count.
                let z = r / (4.0 * scale);
                if z.abs() >= 1.0 {
                    continue;
                }
                let w = (1.0 - z * z).powi(2);
                num += w * r * d;
                den += w * d * d;
            }
            if den <= 1e-12 {
                continue;
            }
            // Neighbouring rows, and both sides of one view, share that
            // view's segmentation errors: on rendered photos the angle
            // errors are about ten times what independent tracks would
            // give.
            sigma[k] = scale / den.sqrt() * SHARED_ERROR;
            if sigma[k].to_degrees() <= MAX_SIGMA_DEG * SHARED_ERROR / 10f64.sqrt() {
                let d = (num / den).clamp(-0.05, 0.05);
                angles[k] += d;
                moved = moved.max(d.abs());
            }
        }
        if moved < 2e-5 {
            break;
        }
    }
    let mut off: Vec<f64> = (0..n).map(|k| angles[k] - k as f64 * step).collect();
    remove_slow_modes(&mut off, step);
    let determined: Vec<bool> =
        sigma.iter().map(|s| s.to_degrees() <= MAX_SIGMA_DEG * SHARED_ERROR / 10f64.sqrt()).collect();
    for k in 0..n {
        if !determined[k] {
            off[k] = 0.0;
        }
    }
    let final_res = residual(&t, &at(step, &off), m)?;
    let (mut chi2, mut cnt) = (0.0, 0usize);
    for k in 1..n {
        if determined[k] {
            chi2 += (off[k] / sigma[k]).powi(2);
            cnt += 1;
        }
    }
    let significant = cnt > 0 && chi2 / cnt as f64 > SIGNIFICANT_CHI2;
    Some(TurnFit {
        step_rad: step,
        offsets_rad: off,
        sigma_rad: sigma,
        determined,
        significant,
        residual_nominal_px: residual_nominal,
        residual_px: final_res,
        tracks: t.edges.len(),
    })
}
