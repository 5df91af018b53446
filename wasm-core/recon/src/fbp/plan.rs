//! Fast f32 filtered back-projection for stacks of slices sharing one
//! geometry (the thesis stack: 232 slices of 309 detectors, 36 views).
//! Everything that depends only on the geometry is computed once; a slice
//! costs one complex FFT pair per two projections and a back-projection that
//! touches only pixels inside the circle.

use super::filter::{fourier_filter, symmetrised};
use super::{Geometry, Interpolation, IradonOptions};
use crate::error::{ReconError, Result};
use rustfft::{num_complex::Complex, Fft, FftPlanner};
use std::f64::consts::PI;
use std::sync::Arc;

/// Zero samples kept on each side of a combined column so the fast loop may
/// read one neighbour past either end without a bounds branch.
const MARGIN: usize = 2;

/// Projections back-projected together: an angle and, when present, its
/// opposite (theta + 180 degrees), whose detector axis is the mirror image.
struct Group {
    cos: f32,
    sin: f32,
    /// (projection index, mirrored)
    members: Vec<(usize, bool)>,
}

/// How the per-pixel loop runs.
enum Mode {
    /// Linear interpolation, every pixel's detector position provably inside
    /// the projection, so no range test; opposite views share one column.
    Fast,
    /// The general case (nearest, or pixels that may fall off the detector):
    /// positions computed in f64 exactly as skimage, with its range rules.
    Exact,
}

pub struct FbpPlan {
    g: Geometry,
    interpolation: Interpolation,
    circle: bool,
    mode: Mode,
    fwd: Arc<dyn Fft<f32>>,
    inv: Arc<dyn Fft<f32>>,
    scratch: Vec<Complex<f32>>,
    buf: Vec<Complex<f32>>,
    /// Symmetrised filter divided by the FFT length (rustfft does not normalise).
    filter: Vec<f32>,
    /// Filtered projections, angle-major, `n_rows` each.
    filtered: Vec<f32>,
    groups: Vec<Group>,
    /// Combined columns, `stride` each, sample k at `MARGIN + k`.
    columns: Vec<f32>,
    /// Per combined column and sample interval, (b, s) with value `b + t s`.
    lines: Vec<[f32; 2]>,
    stride: usize,
    /// Per output row, the half-open range of columns to reconstruct.
    spans: Vec<(usize, usize)>,
}

impl FbpPlan {
    pub fn new(n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> Result<Self> {
        let g = Geometry::new(n_det, thetas_deg, opts)?;
        let size = g.output_size;
        let radius = (size / 2) as isize;
        let spans: Vec<(usize, usize)> = (0..size)
            .map(|i| {
                let x = i as isize - radius;
                if !opts.circle {
                    return (0, size);
                }
                let room = radius * radius - x * x;
                if room < 0 {
                    return (0, 0);
                }
                let mut w = (room as f64).sqrt() as isize;
                while w * w > room {
                    w -= 1;
                }
                while (w + 1) * (w + 1) <= room {
                    w += 1;
                }
                let lo = (radius - w).max(0) as usize;
                let hi = ((radius + w + 1) as usize).min(size);
                (lo, hi)
            })
            .collect();
        // Largest |t| any reconstructed pixel can see.
        let far = radius.max(size as isize - 1 - radius) as f64;
        let t_max = if opts.circle { radius as f64 } else { far * std::f64::consts::SQRT_2 };
        let half = (g.n_rows / 2) as f64;
        let top = (g.n_rows - 1) as f64 - half;
        // One sample of slack covers f32 rounding of the position.
        let fast = opts.interpolation == Interpolation::Linear && t_max + 1.0 < half.min(top);
        let mode = if fast { Mode::Fast } else { Mode::Exact };
        let groups = group_angles(&g.angles_rad, fast);
        let stride = g.n_rows + 2 * MARGIN;
        let norm = 1.0 / g.fft_len as f64;
        let filter = symmetrised(&fourier_filter(g.fft_len, opts.filter)).iter().map(|h| (h * norm) as f32).collect();
        let mut planner = FftPlanner::new();
        let fwd = planner.plan_fft_forward(g.fft_len);
        let inv = planner.plan_fft_inverse(g.fft_len);
        let scratch_len = fwd.get_inplace_scratch_len().max(inv.get_inplace_scratch_len());
        let n_angles = g.angles_rad.len();
        Ok(FbpPlan {
            interpolation: opts.interpolation,
            circle: opts.circle,
            mode,
            fwd,
            inv,
            scratch: vec![Complex::new(0.0, 0.0); scratch_len],
            buf: vec![Complex::new(0.0, 0.0); g.fft_len],
            filter,
            filtered: vec![0.0; g.n_rows * n_angles],
            columns: vec![0.0; stride * groups.len()],
            lines: vec![[0.0; 2]; stride * groups.len()],
            groups,
            stride,
            spans,
            g,
        })
    }

    pub fn output_size(&self) -> usize {
        self.g.output_size
    }

    /// Reconstructs one `n_det x n_angles` row-major sinogram into `out`
    /// (`output_size^2`, row-major), matching [`super::iradon`] to f32 precision.
    pub fn reconstruct(&mut self, sinogram: &[f32], out: &mut [f32]) -> Result<()> {
        self.g.check_sinogram(sinogram.len())?;
        let size = self.g.output_size;
        if out.len() != size * size {
            return Err(ReconError::parameter(
                "out",
                format!("the output buffer holds {} values, not {size} x {size}", out.len()),
            ));
        }
        self.filter_projections(sinogram);
        out.fill(0.0);
        match self.mode {
            Mode::Fast => {
                self.combine_columns();
                self.backproject_fast(out);
            }
            Mode::Exact => self.backproject_exact(out),
        }
        let scale = (PI / (2 * self.g.angles_rad.len()) as f64) as f32;
        for v in out.iter_mut() {
            *v *= scale;
        }
        Ok(())
    }

    /// Two real projections ride in one complex FFT (real and imaginary
    /// parts); exact because the filter is symmetric, see `symmetrised`.
    fn filter_projections(&mut self, sinogram: &[f32]) {
        let g = &self.g;
        let n_angles = g.angles_rad.len();
        let mut a = 0;
        while a < n_angles {
            let pair = a + 1 < n_angles;
            self.buf.fill(Complex::new(0.0, 0.0));
            for (d, row) in sinogram.chunks_exact(n_angles).enumerate() {
                let im = if pair { row[a + 1] } else { 0.0 };
                self.buf[g.pad_before + d] = Complex::new(row[a], im);
            }
            self.fwd.process_with_scratch(&mut self.buf, &mut self.scratch);
            for (b, h) in self.buf.iter_mut().zip(&self.filter) {
                *b *= *h;
            }
            self.inv.process_with_scratch(&mut self.buf, &mut self.scratch);
            let n = g.n_rows;
            let (first, rest) = self.filtered[a * n..].split_at_mut(n);
            for (o, b) in first.iter_mut().zip(&self.buf) {
                *o = b.re;
            }
            if pair {
                for (o, b) in rest[..n].iter_mut().zip(&self.buf) {
                    *o = b.im;
                }
            }
            a += 2;
        }
    }

    /// Sums each group's projections into one column on the first member's
    /// detector axis: sample k (x = k - half) of a mirrored member is its
    /// sample at -x, index 2 half - k.
    fn combine_columns(&mut self) {
        let n = self.g.n_rows;
        let twice_half = 2 * (n / 2);
        self.columns.fill(0.0);
        for (group, col) in self.groups.iter().zip(self.columns.chunks_exact_mut(self.stride)) {
            let col = &mut col[MARGIN..MARGIN + n];
            for &(a, mirrored) in &group.members {
                let p = &self.filtered[a * n..(a + 1) * n];
                if mirrored {
                    for (k, c) in col.iter_mut().enumerate() {
                        if let Some(v) = twice_half.checked_sub(k).and_then(|m| p.get(m)) {
                            *c += v;
                        }
                    }
                } else {
                    for (c, v) in col.iter_mut().zip(p) {
                        *c += v;
                    }
                }
            }
        }
        // Interval k spans [k, k+1] in column index u = t + centre.
        let centre = (n / 2 + MARGIN) as f64;
        for (col, lines) in self.columns.chunks_exact(self.stride).zip(self.lines.chunks_exact_mut(self.stride)) {
            for (k, line) in lines.iter_mut().enumerate() {
                let v0 = col[k] as f64;
                let slope = col.get(k + 1).map_or(0.0, |&v| v as f64) - v0;
                let tk = k as f64 - centre;
                *line = [(v0 - tk * slope) as f32, slope as f32];
            }
        }
    }

    /// Row outer, group middle, pixel inner: the output row and the column
    /// both stay in L1. Along a row t = y cos - x sin grows by cos per pixel;
    /// each sample interval k holds (b, s) with value b + t s on it, so a
    /// pixel costs one truncation, one paired load and one multiply-add.
    fn backproject_fast(&self, out: &mut [f32]) {
        let size = self.g.output_size;
        let radius = (size / 2) as f32;
        let centre = (self.g.n_rows / 2 + MARGIN) as f32;
        let lines: Vec<&[[f32; 2]]> = self.lines.chunks_exact(self.stride).collect();
        for (i, (row, &(j0, j1))) in out.chunks_exact_mut(size).zip(&self.spans).enumerate() {
            if j0 >= j1 {
                continue;
            }
            let x = i as f32 - radius;
            let y0 = j0 as f32 - radius;
            let row = &mut row[j0..j1];
            // Three groups per pass: the output row is loaded and stored a
            // third as often and the loop overhead is shared.
            let mut g = 0;
            while g + 3 <= self.groups.len() {
                let gs = [&self.groups[g], &self.groups[g + 1], &self.groups[g + 2]];
                let ls = [lines[g], lines[g + 1], lines[g + 2]];
                accumulate(row, gs.map(|q| y0 * q.cos - x * q.sin), gs.map(|q| q.cos), ls, centre);
                g += 3;
            }
            for (q, l) in self.groups[g..].iter().zip(&lines[g..]) {
                accumulate(row, [y0 * q.cos - x * q.sin], [q.cos], [*l], centre);
            }
        }
    }

    /// skimage's per-pixel arithmetic in f64 over the f32 filtered projections.
    fn backproject_exact(&self, out: &mut [f32]) {
        let size = self.g.output_size;
        let n = self.g.n_rows;
        let radius = (size / 2) as isize;
        let half = (n / 2) as isize;
        let lo = -half as f64;
        let hi = (n as isize - 1 - half) as f64;
        for (a, angle) in self.g.angles_rad.iter().enumerate() {
            let col = &self.filtered[a * n..(a + 1) * n];
            let (s, c) = (angle.sin(), angle.cos());
            for (i, (row, &(j0, j1))) in out.chunks_exact_mut(size).zip(&self.spans).enumerate() {
                let x = (i as isize - radius) as f64;
                for (j, acc) in row.iter_mut().enumerate().take(j1).skip(j0) {
                    let t = (j as isize - radius) as f64 * c - x * s;
                    if !(t >= lo && t <= hi) {
                        continue;
                    }
                    let k0 = t.floor();
                    let k = (k0 as isize + half) as usize;
                    let v = match self.interpolation {
                        Interpolation::Linear => match (col.get(k), col.get(k + 1)) {
                            (Some(&v0), Some(&v1)) => (v1 - v0) as f64 * (t - k0) + v0 as f64,
                            (Some(&v0), None) => v0 as f64,
                            _ => 0.0,
                        },
                        Interpolation::Nearest => {
                            let k = if t > k0 + 0.5 { k + 1 } else { k };
                            col.get(k).map_or(0.0, |&v| v as f64)
                        }
                    };
                    *acc += v as f32;
                }
            }
        }
        let _ = self.circle; // spans already exclude pixels outside the circle
    }
}

/// Pairs each angle with an unpaired opposite (theta + 180 degrees) when
/// `pair` is set; otherwise one group per angle.
fn group_angles(angles: &[f64], pair: bool) -> Vec<Group> {
    let mut used = vec![false; angles.len()];
    let mut groups = Vec::new();
    for a in 0..angles.len() {
        if used[a] {
            continue;
        }
        used[a] = true;
        let mut members = vec![(a, false)];
        if pair {
            let opposite = (a + 1..angles.len()).find(|&b| {
                let d = (angles[b] - angles[a] - PI).rem_euclid(2.0 * PI);
                !used[b] && (d < 1e-9 || 2.0 * PI - d < 1e-9)
            });
            if let Some(b) = opposite {
                used[b] = true;
                members.push((b, true));
            }
        }
        let (s, c) = angles[a].sin_cos();
        groups.push(Group { cos: c as f32, sin: s as f32, members });
    }
    groups
}


/// Adds N groups' interpolated values along one output row: pixel j of the
/// row sees t = t0 + j cos in each group.
#[inline(always)]
fn accumulate<const N: usize>(row: &mut [f32], t0: [f32; N], cos: [f32; N], lines: [&[[f32; 2]]; N], centre: f32) {
    // Adding 1.5 * 2^23 leaves round(u - 1/2) = floor(u) in the low mantissa
    // bits, cheaper than a saturating cast; at a knot it may pick the left
    // interval, which has the same value there. Two additions because
    // 1.5 * 2^23 + (centre - 1/2) is not representable in f32.
    const MAGIC: f32 = 12_582_912.0;
    let below = centre - 0.5;
    let mut jf = 0.0f32;
    for acc in row.iter_mut() {
        let mut sum = 0.0f32;
        for n in 0..N {
            let t = t0[n] + jf * cos[n];
            let k = ((t + below + MAGIC).to_bits() & 0x3f_ffff) as usize;
            let l = lines[n];
            let [b, s] = l[k.min(l.len() - 1)];
            sum += b + t * s;
        }
        *acc += sum;
        jf += 1.0;
    }
}
