//! skimage's `iradon`, in f64, written to follow its arithmetic step by step.
//! This is the reference the fast [`super::FbpPlan`] is tested against.

use super::filter::fourier_filter;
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
    for (col, angle) in filtered.chunks_exact(g.n_rows).zip(&g.angles_rad) {
        let (s, c) = (angle.sin(), angle.cos());
        for i in 0..size {
            let xpr = (i as isize - radius) as f64;
            for j in 0..size {
                let ypr = (j as isize - radius) as f64;
                let t = ypr * c - xpr * s;
                out[i * size + j] += match opts.interpolation {
                    Interpolation::Linear => interp_linear(col, half, t),
                    Interpolation::Nearest => interp_nearest(col, half, t),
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

/// `np.interp(t, x, col, left=0, right=0)` with `x = k - half`.
#[inline]
pub(crate) fn interp_linear(col: &[f64], half: isize, t: f64) -> f64 {
    let lo = -half as f64;
    let hi = (col.len() as isize - 1 - half) as f64;
    if !(t >= lo && t <= hi) {
        return 0.0;
    }
    let k0 = t.floor();
    let k = (k0 as isize + half) as usize;
    match col.get(k + 1) {
        Some(next) => (next - col[k]) * (t - k0) + col[k],
        None => col[k], // t == hi exactly
    }
}

/// `interp1d(x, col, kind="nearest", bounds_error=False, fill_value=0)`:
/// the neighbour whose cell `(x[i-1]+x[i])/2 < t <= (x[i]+x[i+1])/2` holds t.
#[inline]
pub(crate) fn interp_nearest(col: &[f64], half: isize, t: f64) -> f64 {
    let lo = -half as f64;
    let hi = (col.len() as isize - 1 - half) as f64;
    if !(t >= lo && t <= hi) {
        return 0.0;
    }
    let k0 = t.floor();
    // Midpoints are exact half-integers, so this comparison is exact.
    let k = if t > k0 + 0.5 { k0 + 1.0 } else { k0 };
    col[(k as isize + half) as usize]
}
