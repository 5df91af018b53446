//! [`IradonPlan`]: the f64 [`super::iradon`] with everything that depends
//! only on the sizes and options prepared once (filter spectrum, FFT plans,
//! angles, the circle's row spans, buffers), for many calls with one
//! geometry (the library's `iradon`, called once per slice).
//!
//! Its output is bit for bit the reference's: every pixel receives the same
//! floating-point operations in the same order. The loops are only
//! reordered (row outer, angle middle, pixel inner, four angles accumulated
//! in a register per pass), pixels outside the circle, which the reference
//! computes and then zeroes, are skipped, and out-of-range tests that the
//! geometry proves never fail are left out.

use super::filter::{fourier_filter, FftPair};
use super::iradon::{interp_cubic, interp_linear, interp_nearest, spline_second_derivatives};
use super::plan::Real;
use super::{Geometry, Interpolation, IradonOptions};
use crate::error::Result;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;

/// Angles accumulated per pass over a row.
const PASS: usize = 4;

pub struct IradonPlan {
    g: Geometry,
    interpolation: Interpolation,
    /// Linear, and every reconstructed pixel's detector position provably
    /// strictly inside the projection: no range test needed.
    fast: bool,
    ffts: FftPair<f64>,
    /// skimage's filter, unnormalised (the reference divides after the inverse FFT).
    filter: Vec<f64>,
    buf: Vec<Complex<f64>>,
    /// Filtered projections, angle-major, `n_rows` each.
    filtered: Vec<f64>,
    /// Fast path: per angle and sample k, (value, next value - value).
    lines: Vec<[f64; 2]>,
    /// Cubic: per angle, the spline's second derivatives.
    second: Vec<f64>,
    sin_cos: Vec<(f64, f64)>,
    /// Per output row, the half-open range of columns inside the circle.
    spans: Vec<(usize, usize)>,
}

impl IradonPlan {
    pub fn new(n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> Result<IradonPlan> {
        let g = Geometry::new(n_det, thetas_deg, opts)?;
        let radius = (g.output_size / 2) as isize;
        let spans = g.spans(opts.circle);
        // Largest |t| a reconstructed pixel sees is its distance from the
        // centre, at most radius with the circle; the slack covers rounding.
        let half = (g.n_rows / 2) as f64;
        let top = (g.n_rows - 1) as f64 - half;
        let fast = opts.circle && opts.interpolation == Interpolation::Linear && radius as f64 + 1e-6 < half.min(top);
        let n_angles = g.angles_rad.len();
        Ok(IradonPlan {
            interpolation: opts.interpolation,
            fast,
            filter: fourier_filter(g.fft_len, opts.filter),
            buf: vec![Complex::new(0.0, 0.0); g.fft_len],
            ffts: FftPair::new(g.fft_len),
            filtered: vec![0.0; if fast { g.n_rows } else { g.n_rows * n_angles }],
            lines: if fast { vec![[0.0; 2]; g.n_rows * n_angles] } else { Vec::new() },
            second: Vec::new(),
            sin_cos: g.angles_rad.iter().map(|a| a.sin_cos()).collect(),
            spans,
            g,
        })
    }

    pub fn output_size(&self) -> usize {
        self.g.output_size
    }

    /// Reconstructs one `n_det x n_angles` row-major sinogram into `out`
    /// (`output_size^2`, row-major), exactly as [`super::iradon`].
    pub fn reconstruct(&mut self, sinogram: &[f64], out: &mut [f64]) -> Result<()> {
        self.g.check_sinogram(sinogram.len())?;
        self.g.check_output(out.len())?;
        self.filter_projections(sinogram);
        out.fill(0.0);
        if self.fast {
            self.backproject_fast(out);
        } else {
            self.backproject_general(out);
        }
        // The reference scales every pixel and zeroes those outside the
        // circle; here they were never touched and stay 0.
        let scale = PI / (2 * self.g.angles_rad.len()) as f64;
        for (row, &(j0, j1)) in out.chunks_exact_mut(self.g.output_size).zip(&self.spans) {
            for v in &mut row[j0..j1] {
                *v *= scale;
            }
        }
        Ok(())
    }

    /// The reference's filtering, on the cached filter and FFT plans. The
    /// fast path keeps each projection only as its line table.
    fn filter_projections(&mut self, sinogram: &[f64]) {
        let g = &self.g;
        let n = g.n_rows;
        let n_angles = g.angles_rad.len();
        let norm = 1.0 / g.fft_len as f64;
        for a in 0..n_angles {
            self.buf.fill(Complex::new(0.0, 0.0));
            for (b, row) in self.buf[g.pad_before..].iter_mut().zip(sinogram.chunks_exact(n_angles)) {
                b.re = row[a];
            }
            self.ffts.apply(&mut self.buf, &self.filter);
            let col = if self.fast { &mut self.filtered[..n] } else { &mut self.filtered[a * n..(a + 1) * n] };
            for (o, b) in col.iter_mut().zip(&self.buf) {
                *o = b.re * norm;
            }
            if self.fast {
                // Sample k holds (v, next - v): `(next - v) * (t - k0) + v`
                // is np.interp's arithmetic. At the last sample the slope
                // is 0 and `0 * 0 + v` is `v`, the reference's value there.
                for (k, line) in self.lines[a * n..(a + 1) * n].iter_mut().enumerate() {
                    let next = if k + 1 < n { col[k + 1] - col[k] } else { 0.0 };
                    *line = [col[k], next];
                }
            }
        }
        if self.interpolation == Interpolation::Cubic {
            splines(&self.filtered, n, &mut self.second);
        }
    }

    /// Linear without range tests, on the line tables.
    fn backproject_fast(&self, out: &mut [f64]) {
        let n = self.g.n_rows;
        let size = self.g.output_size;
        let radius = (size / 2) as isize;
        let half = (n / 2) as isize;
        let n_angles = self.sin_cos.len();
        for (i, row) in out.chunks_exact_mut(size).enumerate() {
            let (j0, j1) = self.spans[i];
            if j0 >= j1 {
                continue;
            }
            let xpr = (i as isize - radius) as f64;
            let row = &mut row[j0..j1];
            let y0 = j0 as isize - radius;
            let mut a = 0;
            while a < n_angles {
                let m = (n_angles - a).min(PASS);
                let mut c = [0.0; PASS];
                let mut xs = [0.0; PASS];
                let mut tables: [&[[f64; 2]]; PASS] = [&[]; PASS];
                for q in 0..m {
                    let (s, cos) = self.sin_cos[a + q];
                    c[q] = cos;
                    xs[q] = xpr * s;
                    tables[q] = &self.lines[(a + q) * n..(a + q + 1) * n];
                }
                match m {
                    4 => accumulate::<4>(row, y0, half, c, xs, tables),
                    3 => accumulate::<3>(row, y0, half, c, xs, tables),
                    2 => accumulate::<2>(row, y0, half, c, xs, tables),
                    _ => accumulate::<1>(row, y0, half, c, xs, tables),
                }
                a += m;
            }
        }
    }

    fn backproject_general(&self, out: &mut [f64]) {
        let sin_cos = &self.sin_cos;
        backproject_general(&self.g, &self.spans, self.interpolation, sin_cos, &self.filtered, &self.second, out);
    }
}

/// The second derivatives of each `n`-sample column's cubic spline, one after the other.
pub(crate) fn splines<T: Real>(filtered: &[T], n: usize, second: &mut Vec<f64>) {
    let mut m = Vec::new();
    second.clear();
    for col in filtered.chunks_exact(n) {
        spline_second_derivatives(col, &mut m);
        second.extend_from_slice(&m);
    }
}

/// Any interpolation and range: the reference's per-sample functions, in
/// f64 on `T` samples, each pixel summed in `T` over the angles in order
/// (bit for bit the reference for f64). `second`: [`splines`] for cubic.
pub(crate) fn backproject_general<T: Real>(
    g: &Geometry,
    spans: &[(usize, usize)],
    interpolation: Interpolation,
    sin_cos: &[(f64, f64)],
    filtered: &[T],
    second: &[f64],
    out: &mut [T],
) {
    let n = g.n_rows;
    let size = g.output_size;
    let radius = (size / 2) as isize;
    let half = (n / 2) as isize;
    for (i, row) in out.chunks_exact_mut(size).enumerate() {
        let (j0, j1) = spans[i];
        let xpr = (i as isize - radius) as f64;
        for (a, (col, &(s, c))) in filtered.chunks_exact(n).zip(sin_cos).enumerate() {
            let xs = xpr * s;
            for (j, acc) in row.iter_mut().enumerate().take(j1).skip(j0) {
                let t = (j as isize - radius) as f64 * c - xs;
                *acc += T::of_f64(match interpolation {
                    Interpolation::Linear => interp_linear(col, half, t),
                    Interpolation::Nearest => interp_nearest(col, half, t),
                    Interpolation::Cubic => interp_cubic(col, &second[a * n..(a + 1) * n], half, t),
                });
            }
        }
    }
}

/// Adds N angles' samples to each pixel of a row span, in angle order, the
/// running sum kept in a register: the same additions in the same order as
/// one pass per angle.
#[inline(always)]
fn accumulate<const N: usize>(
    row: &mut [f64],
    y0: isize,
    half: isize,
    c: [f64; PASS],
    xs: [f64; PASS],
    tables: [&[[f64; 2]]; PASS],
) {
    for (j, acc) in row.iter_mut().enumerate() {
        let ypr = (y0 + j as isize) as f64;
        let mut sum = *acc;
        for q in 0..N {
            let t = ypr * c[q] - xs[q];
            // floor(t) without a call to floor (a library call on baseline
            // x86-64): truncate, one down for negatives with a fraction.
            // t is within the projection, far inside i32, so both are exact.
            let mut ki = t as i32;
            ki -= ((ki as f64) > t) as i32;
            let k0 = ki as f64;
            let l = tables[q];
            // In range by construction; the clamp only keeps a bug from
            // becoming an out-of-bounds read.
            let k = ((ki as isize + half) as usize).min(l.len() - 1);
            let [v, d] = l[k];
            sum += d * (t - k0) + v;
        }
        *acc = sum;
    }
}

impl super::cache::PlanBytes for IradonPlan {
    fn bytes(&self) -> usize {
        8 * (self.filtered.capacity() + self.second.capacity() + self.filter.capacity())
            + 16 * (self.lines.capacity() + self.buf.capacity() + self.ffts.scratch_len())
    }
}
