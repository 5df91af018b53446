//! skimage's `iradon`, in f64, written to follow its arithmetic step by step.
//! This is the reference the fast [`super::FbpPlan`] is tested against.

use super::filter::fourier_filter;
use super::plan::Real;
use super::{Geometry, Interpolation, IradonOptions};
use crate::error::Result;
use rustfft::{num_complex::Complex, FftPlanner};
use std::f64::consts::PI;

/// Inverse Radon transform by filtered back-projection of an `n_det x
/// n_angles` row-major sinogram. Returns the `output_size x output_size`
/// row-major image and `output_size`.
pub fn iradon(sinogram: &[f64], n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> Result<(Vec<f64>, usize)> {
    let g = Geometry::new(n_det, thetas_deg, opts)?;
    g.check_sinogram(sinogram.len())?;
    let filtered = filter_projections(sinogram, &g, opts);
    let size = g.output_size;
    let n_angles = g.angles_rad.len();
    let radius = (size / 2) as isize;
    let half = (g.n_rows / 2) as isize;
    let mut out = vec![0.0; size * size];
    let mut m = Vec::new();
    for (col, angle) in filtered.chunks_exact(g.n_rows).zip(&g.angles_rad) {
        if opts.interpolation == Interpolation::Cubic {
            spline_second_derivatives(col, &mut m);
        }
        let (s, c) = (angle.sin(), angle.cos());
        for i in 0..size {
            let xpr = (i as isize - radius) as f64;
            for j in 0..size {
                let ypr = (j as isize - radius) as f64;
                let t = ypr * c - xpr * s;
                out[i * size + j] += match opts.interpolation {
                    Interpolation::Linear => interp_linear(col, half, t),
                    Interpolation::Nearest => interp_nearest(col, half, t),
                    Interpolation::Cubic => interp_cubic(col, &m, half, t),
                };
            }
        }
    }
    let scale = PI / (2 * n_angles) as f64;
    for i in 0..size {
        let xpr = i as isize - radius;
        for j in 0..size {
            let ypr = j as isize - radius;
            let v = &mut out[i * size + j];
            *v = if opts.circle && xpr * xpr + ypr * ypr > radius * radius { 0.0 } else { *v * scale };
        }
    }
    Ok((out, size))
}

/// Pads each projection (circle padding, then zeros up to the FFT length),
/// filters it and keeps the first `n_rows` samples of the real part.
/// Returns angle-major columns of `n_rows` samples each.
fn filter_projections(sinogram: &[f64], g: &Geometry, opts: &IradonOptions) -> Vec<f64> {
    let n_angles = g.angles_rad.len();
    let h = fourier_filter(g.fft_len, opts.filter);
    let mut planner = FftPlanner::new();
    let fwd = planner.plan_fft_forward(g.fft_len);
    let inv = planner.plan_fft_inverse(g.fft_len);
    let mut buf = vec![Complex::new(0.0, 0.0); g.fft_len];
    let mut out = vec![0.0; g.n_rows * n_angles];
    let norm = 1.0 / g.fft_len as f64;
    for a in 0..n_angles {
        buf.fill(Complex::new(0.0, 0.0));
        for d in 0..g.n_det {
            buf[g.pad_before + d].re = sinogram[d * n_angles + a];
        }
        fwd.process(&mut buf);
        for (b, hk) in buf.iter_mut().zip(&h) {
            *b *= *hk;
        }
        inv.process(&mut buf);
        for (o, b) in out[a * g.n_rows..(a + 1) * g.n_rows].iter_mut().zip(&buf) {
            *o = b.re * norm;
        }
    }
    out
}

/// `np.interp(t, x, col, left=0, right=0)` with `x = k - half`. For f32
/// samples (FbpPlan's general mode) the difference is taken in f32.
#[inline]
pub(crate) fn interp_linear<T: Real>(col: &[T], half: isize, t: f64) -> f64 {
    let lo = -half as f64;
    let hi = (col.len() as isize - 1 - half) as f64;
    if !(t >= lo && t <= hi) {
        return 0.0;
    }
    let k0 = t.floor();
    let k = (k0 as isize + half) as usize;
    match col.get(k + 1) {
        Some(&next) => (next - col[k]).as_f64() * (t - k0) + col[k].as_f64(),
        None => col[k].as_f64(), // t == hi exactly
    }
}

/// `interp1d(x, col, kind="nearest", bounds_error=False, fill_value=0)`:
/// the neighbour whose cell `(x[i-1]+x[i])/2 < t <= (x[i]+x[i+1])/2` holds t.
#[inline]
pub(crate) fn interp_nearest<T: Real>(col: &[T], half: isize, t: f64) -> f64 {
    let lo = -half as f64;
    let hi = (col.len() as isize - 1 - half) as f64;
    if !(t >= lo && t <= hi) {
        return 0.0;
    }
    let k0 = t.floor();
    // Midpoints are exact half-integers, so this comparison is exact.
    let k = if t > k0 + 0.5 { k0 + 1.0 } else { k0 };
    col[(k as isize + half) as usize].as_f64()
}

/// Second derivatives of the not-a-knot cubic spline through `y` at unit
/// spacing (what `scipy.interpolate.make_interp_spline(k=3)`, behind
/// `interp1d(kind="cubic")`, builds). Not-a-knot makes the third derivative
/// continuous at the second and the last-but-one knot, M0 = 2 M1 - M2 and
/// M[n-1] = 2 M[n-2] - M[n-3]; substituted into the end equations that
/// gives M1 and M[n-2] directly, and the interior is tridiagonal
/// M[i-1] + 4 M[i] + M[i+1] = 6 (y[i+1] - 2 y[i] + y[i-1]) (Thomas).
/// Fewer than 4 points (which `Geometry` refuses, as scipy does): the
/// interpolating polynomial's (M = 0 for 2 points, constant M for 3).
pub(crate) fn spline_second_derivatives<T: Copy + Into<f64>>(y: &[T], m: &mut Vec<f64>) {
    let n = y.len();
    m.clear();
    m.resize(n, 0.0);
    if n < 3 {
        return;
    }
    let d = |i: usize| y[i + 1].into() - 2.0 * y[i].into() + y[i - 1].into();
    if n == 3 {
        m.fill(d(1));
        return;
    }
    m[1] = d(1);
    m[n - 2] = d(n - 2);
    // Interior unknowns M[2..=n-3]: forward sweep, then back substitution.
    if n > 4 {
        let k = n - 4; // number of interior unknowns
        let mut c = vec![0.0; k];
        let mut r = vec![0.0; k];
        for j in 0..k {
            let i = j + 2;
            let mut rhs = 6.0 * d(i);
            if j == 0 {
                rhs -= m[1];
            }
            if j == k - 1 {
                rhs -= m[n - 2];
            }
            let (prev_c, prev_r) = if j == 0 { (0.0, 0.0) } else { (c[j - 1], r[j - 1]) };
            let den = 4.0 - prev_c;
            c[j] = 1.0 / den;
            r[j] = (rhs - prev_r) / den;
        }
        for j in (0..k).rev() {
            let next = if j + 1 < k { m[j + 3] } else { 0.0 };
            m[j + 2] = r[j] - c[j] * next;
        }
    }
    m[0] = 2.0 * m[1] - m[2];
    m[n - 1] = 2.0 * m[n - 2] - m[n - 3];
}

/// `interp1d(x, col, kind="cubic", bounds_error=False, fill_value=0)` with
/// `x = k - half`, from the spline's second derivatives `m`.
#[inline]
pub(crate) fn interp_cubic<T: Copy + Into<f64>>(col: &[T], m: &[f64], half: isize, t: f64) -> f64 {
    let lo = -half as f64;
    let hi = (col.len() as isize - 1 - half) as f64;
    if !(t >= lo && t <= hi) {
        return 0.0;
    }
    if col.len() < 2 {
        return col.first().map_or(0.0, |&v| v.into());
    }
    let k0 = t.floor();
    let mut k = (k0 as isize + half) as usize;
    if k + 1 >= col.len() {
        k = col.len().saturating_sub(2); // t == hi: the last interval's end
    }
    let u = t - (k as isize - half) as f64;
    let v = 1.0 - u;
    let (y0, y1) = (col[k].into(), col[k + 1].into());
    v * y0 + u * y1 + ((v * v * v - v) * m[k] + (u * u * u - u) * m[k + 1]) / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn not_a_knot_spline_reproduces_cubics_and_stays_inside() {
        // A not-a-knot cubic spline is exact on any cubic polynomial (scipy's
        // make_interp_spline property); outside the knots it is 0.
        let p = |x: f64| 0.3 * x * x * x - 1.7 * x * x + 2.0 * x - 5.0;
        for n in [4usize, 5, 6, 9, 40] {
            let half = (n / 2) as isize;
            let y: Vec<f64> = (0..n).map(|k| p((k as isize - half) as f64)).collect();
            let mut m = Vec::new();
            spline_second_derivatives(&y, &mut m);
            let (lo, hi) = (-half as f64, (n as isize - 1 - half) as f64);
            let mut t = lo;
            while t <= hi {
                let got = interp_cubic(&y, &m, half, t);
                assert!((got - p(t)).abs() < 1e-9 * (1.0 + p(t).abs()), "n {n} t {t}: {got} vs {}", p(t));
                t += 0.37;
            }
            assert!((interp_cubic(&y, &m, half, hi) - p(hi)).abs() < 1e-9 * (1.0 + p(hi).abs()));
            assert_eq!(interp_cubic(&y, &m, half, lo - 1e-9), 0.0);
            assert_eq!(interp_cubic(&y, &m, half, hi + 1e-9), 0.0);
        }
    }
}
