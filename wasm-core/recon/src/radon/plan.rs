//! Fast filtered back-projection for stacks of slices sharing one geometry
//! (the thesis stack: 232 slices of 309 detectors, 36 views), in f32 for
//! `iradonStack` and the thesis method, in f64 for the library's per-call
//! `iradon` (within 1e-12 of the reference; the reference's own summation
//! order is what this reorders). Everything that depends only on the
//! geometry is computed once; a slice costs one complex FFT pair per two
//! projections and a back-projection that touches only pixels inside the
//! circle.

use super::filter::{fourier_filter, symmetrised};
use super::{Geometry, Interpolation, IradonOptions};
use crate::error::{ReconError, Result};
use rustfft::{num_complex::Complex, Fft, FftNum, FftPlanner};
use std::f64::consts::PI;
use std::ops::{AddAssign, MulAssign};
use std::sync::Arc;

/// The float type a plan works in: f32 (stacks) or f64 (per-call iradon).
pub trait Real: FftNum + PartialOrd + AddAssign + MulAssign {
    /// 1.5 * 2^(mantissa bits): adding it leaves round(u) in the low bits.
    const MAGIC: Self;
    fn of_f64(v: f64) -> Self;
    fn as_f64(self) -> f64;
    /// The low 22 bits of the representation: the index `MAGIC` left there.
    fn low_bits(self) -> usize;
    /// The first pixels of [`accumulate_pair`] in whole SIMD vectors, the
    /// same operations per lane; returns how many it did (none without
    /// simd128: the plain build runs the scalar loop for all).
    #[inline(always)]
    fn pair_lanes<const N: usize>(
        _row: &mut [Self],
        _mirror: &mut [Self],
        _t0: [Self; N],
        _cos: [Self; N],
        _lines: [&[[Self; 2]]; N],
        _mirror_lines: [&[[Self; 2]]; N],
        _below: Self,
    ) -> usize {
        0
    }
    /// b + t s for each of `BATCH` slices (one SIMD multiply-add for f32).
    #[inline(always)]
    fn batch_at([b, s]: [[Self; BATCH]; 2], t: Self) -> [Self; BATCH] {
        std::array::from_fn(|l| b[l] + t * s[l])
    }
    #[inline(always)]
    fn batch_add(a: &mut [Self; BATCH], v: [Self; BATCH]) {
        for (a, v) in a.iter_mut().zip(v) {
            *a += v;
        }
    }
}

impl Real for f32 {
    const MAGIC: f32 = 12_582_912.0;
    #[inline(always)]
    fn of_f64(v: f64) -> f32 {
        v as f32
    }
    #[inline(always)]
    fn as_f64(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn low_bits(self) -> usize {
        (self.to_bits() & 0x3f_ffff) as usize
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    fn pair_lanes<const N: usize>(
        row: &mut [f32],
        mirror: &mut [f32],
        t0: [f32; N],
        cos: [f32; N],
        lines: [&[[f32; 2]]; N],
        mirror_lines: [&[[f32; 2]]; N],
        below: f32,
    ) -> usize {
        super::simd::pair_f32(row, mirror, t0, cos, lines, mirror_lines, below)
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    fn batch_at(line: [[f32; BATCH]; 2], t: f32) -> [f32; BATCH] {
        super::simd::batch_at_f32(line, t)
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    fn batch_add(a: &mut [f32; BATCH], v: [f32; BATCH]) {
        super::simd::batch_add_f32(a, v)
    }
}

impl Real for f64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    #[inline(always)]
    fn of_f64(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn as_f64(self) -> f64 {
        self
    }
    #[inline(always)]
    fn low_bits(self) -> usize {
        (self.to_bits() & 0x3f_ffff) as usize
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    fn pair_lanes<const N: usize>(
        row: &mut [f64],
        mirror: &mut [f64],
        t0: [f64; N],
        cos: [f64; N],
        lines: [&[[f64; 2]]; N],
        mirror_lines: [&[[f64; 2]]; N],
        below: f64,
    ) -> usize {
        super::simd::pair_f64(row, mirror, t0, cos, lines, mirror_lines, below)
    }
}

/// Slices back-projected together by [`FbpPlanOf::reconstruct_stack`]: the
/// slices of a stack share every position and table index, so these are
/// computed once for all of them, and each lane's value is one vector of
/// `BATCH` samples (four f32 in a SIMD register).
pub const BATCH: usize = 4;

/// What the fast loop accumulates per pixel: one slice's value (`T`), or
/// `BATCH` slices' values at the same pixel (`[T; BATCH]`), with each
/// table entry (b, s) per slice. Each lane gets the same operations in the
/// same order as the single slice, so a slice's bits do not depend on
/// whether it was back-projected alone or in a batch.
trait Pixel<T: Real>: Copy {
    type Line: Copy;
    fn zero() -> Self;
    fn add(&mut self, v: Self);
    /// b + t s, per slice.
    fn at(line: Self::Line, t: T) -> Self;
    /// The SIMD part of [`accumulate_pair`] (see [`Real::pair_lanes`]).
    #[inline(always)]
    fn pair_lanes<const N: usize>(
        _row: &mut [Self],
        _mirror: &mut [Self],
        _t0: [T; N],
        _cos: [T; N],
        _lines: [&[Self::Line]; N],
        _mirror_lines: [&[Self::Line]; N],
        _below: T,
    ) -> usize {
        0
    }
}

impl<T: Real> Pixel<T> for T {
    type Line = [T; 2];
    #[inline(always)]
    fn zero() -> T {
        T::zero()
    }
    #[inline(always)]
    fn add(&mut self, v: T) {
        *self += v;
    }
    #[inline(always)]
    fn at([b, s]: [T; 2], t: T) -> T {
        b + t * s
    }
    #[inline(always)]
    fn pair_lanes<const N: usize>(
        row: &mut [T],
        mirror: &mut [T],
        t0: [T; N],
        cos: [T; N],
        lines: [&[[T; 2]]; N],
        mirror_lines: [&[[T; 2]]; N],
        below: T,
    ) -> usize {
        T::pair_lanes(row, mirror, t0, cos, lines, mirror_lines, below)
    }
}

impl<T: Real> Pixel<T> for [T; BATCH] {
    type Line = [[T; BATCH]; 2];
    #[inline(always)]
    fn zero() -> [T; BATCH] {
        [T::zero(); BATCH]
    }
    #[inline(always)]
    fn add(&mut self, v: [T; BATCH]) {
        T::batch_add(self, v)
    }
    #[inline(always)]
    fn at(line: [[T; BATCH]; 2], t: T) -> [T; BATCH] {
        T::batch_at(line, t)
    }
}

/// Groups accumulated per pass over an output row.
const PASS: usize = 3;

/// Zero samples kept on each side of a combined column so the fast loop may
/// read one neighbour past either end without a bounds branch.
const MARGIN: usize = 2;

/// Projections back-projected together: an angle and, when present, its
/// opposite (theta + 180 degrees), whose detector axis is the mirror image.
struct Group<T> {
    cos: T,
    sin: T,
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

/// The f32 plan of `iradonStack` and the thesis method.
pub type FbpPlan = FbpPlanOf<f32>;

pub struct FbpPlanOf<T: Real> {
    g: Geometry,
    interpolation: Interpolation,
    mode: Mode,
    fwd: Arc<dyn Fft<T>>,
    inv: Arc<dyn Fft<T>>,
    scratch: Vec<Complex<T>>,
    buf: Vec<Complex<T>>,
    /// Symmetrised filter divided by the FFT length (rustfft does not normalise).
    filter: Vec<T>,
    /// Filtered projections, angle-major, `n_rows` each.
    filtered: Vec<T>,
    groups: Vec<Group<T>>,
    /// Combined columns, `stride` each, sample k at `MARGIN + k`.
    columns: Vec<T>,
    /// Per combined column and sample interval, (b, s) with value `b + t s`.
    lines: Vec<[T; 2]>,
    /// The same for each combined column mirrored about t = 0, so the pixel
    /// at (-x, -y), which sees -t, reuses the index computed at (x, y).
    mirror_lines: Vec<[T; 2]>,
    /// `lines` and `mirror_lines` of `BATCH` slices side by side (stacks).
    batch_lines: Vec<[[T; BATCH]; 2]>,
    batch_mirror_lines: Vec<[[T; BATCH]; 2]>,
    /// `BATCH` slices' output, pixel by pixel.
    batch_out: Vec<[T; BATCH]>,
    stride: usize,
    /// Per output row, the half-open range of columns to reconstruct.
    spans: Vec<(usize, usize)>,
}

impl<T: Real> FbpPlanOf<T> {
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
        let fast = fast_geometry(&g, opts);
        let mode = if fast { Mode::Fast } else { Mode::Exact };
        let groups = group_angles::<T>(&g.angles_rad, fast);
        let stride = g.n_rows + 2 * MARGIN;
        let norm = 1.0 / g.fft_len as f64;
        let filter = symmetrised(&fourier_filter(g.fft_len, opts.filter)).iter().map(|h| T::of_f64(h * norm)).collect();
        let mut planner = FftPlanner::new();
        let fwd = planner.plan_fft_forward(g.fft_len);
        let inv = planner.plan_fft_inverse(g.fft_len);
        let scratch_len = fwd.get_inplace_scratch_len().max(inv.get_inplace_scratch_len());
        let n_angles = g.angles_rad.len();
        Ok(FbpPlanOf {
            interpolation: opts.interpolation,
            mode,
            fwd,
            inv,
            scratch: vec![Complex::new(T::zero(), T::zero()); scratch_len],
            buf: vec![Complex::new(T::zero(), T::zero()); g.fft_len],
            filter,
            filtered: vec![T::zero(); g.n_rows * n_angles],
            columns: vec![T::zero(); stride * groups.len()],
            lines: vec![[T::zero(); 2]; stride * groups.len()],
            mirror_lines: vec![[T::zero(); 2]; stride * groups.len()],
            batch_lines: Vec::new(),
            batch_mirror_lines: Vec::new(),
            batch_out: Vec::new(),
            groups,
            stride,
            spans,
            g,
        })
    }

    pub fn output_size(&self) -> usize {
        self.g.output_size
    }

    /// Linear interpolation with every pixel's detector position inside the
    /// projection (the thesis geometry): the paired, mirrored fast loop.
    pub fn is_fast(&self) -> bool {
        matches!(self.mode, Mode::Fast)
    }

    /// Reconstructs one `n_det x n_angles` row-major sinogram into `out`
    /// (`output_size^2`, row-major), matching [`super::iradon`] to the
    /// precision of `T`.
    pub fn reconstruct(&mut self, sinogram: &[T], out: &mut [T]) -> Result<()> {
        self.g.check_sinogram(sinogram.len())?;
        let size = self.g.output_size;
        if out.len() != size * size {
            return Err(ReconError::parameter(
                "out",
                format!("the output buffer holds {} values, not {size} x {size}", out.len()),
            ));
        }
        self.filter_projections(sinogram);
        out.fill(T::zero());
        match self.mode {
            Mode::Fast => {
                self.combine_columns();
                self.backproject_fast(out, &self.lines, &self.mirror_lines);
            }
            Mode::Exact => self.backproject_exact(out),
        }
        let scale = T::of_f64(PI / (2 * self.g.angles_rad.len()) as f64);
        for v in out.iter_mut() {
            *v *= scale;
        }
        Ok(())
    }

    /// `n` sinograms one after the other into `n` slices one after the
    /// other, the same bits as [`Self::reconstruct`] on each: in the fast
    /// mode `BATCH` slices at a time share the positions and table indices.
    pub fn reconstruct_stack(&mut self, sinograms: &[T], out: &mut [T]) -> Result<()> {
        let per = self.g.n_det * self.g.angles_rad.len();
        let area = self.g.output_size * self.g.output_size;
        let n = sinograms.len() / per.max(1);
        if sinograms.len() != n * per || out.len() != n * area {
            return Err(ReconError::parameter(
                "sinograms",
                format!(
                    "{} values in and {} out do not make whole sinograms of {per} and slices of {area}",
                    sinograms.len(),
                    out.len()
                ),
            ));
        }
        let whole = if self.is_fast() { n - n % BATCH } else { 0 };
        for (sinos, slices) in
            sinograms[..whole * per].chunks_exact(BATCH * per).zip(out.chunks_exact_mut(BATCH * area))
        {
            self.reconstruct_batch(sinos, slices);
        }
        for (sino, slice) in sinograms[whole * per..].chunks_exact(per).zip(out[whole * area..].chunks_exact_mut(area))
        {
            self.reconstruct(sino, slice)?;
        }
        Ok(())
    }

    /// `BATCH` sinograms (checked by the caller) in the fast mode.
    fn reconstruct_batch(&mut self, sinos: &[T], slices: &mut [T]) {
        let per = sinos.len() / BATCH;
        let area = slices.len() / BATCH;
        let entries = self.lines.len();
        self.batch_lines.resize(entries, [[T::zero(); BATCH]; 2]);
        self.batch_mirror_lines.resize(entries, [[T::zero(); BATCH]; 2]);
        for (l, sino) in sinos.chunks_exact(per).enumerate() {
            self.filter_projections(sino);
            self.combine_columns();
            for (b, &[v, s]) in self.batch_lines.iter_mut().zip(&self.lines) {
                b[0][l] = v;
                b[1][l] = s;
            }
            for (b, &[v, s]) in self.batch_mirror_lines.iter_mut().zip(&self.mirror_lines) {
                b[0][l] = v;
                b[1][l] = s;
            }
        }
        let mut out = std::mem::take(&mut self.batch_out);
        out.clear();
        out.resize(area, [T::zero(); BATCH]);
        self.backproject_fast(&mut out, &self.batch_lines, &self.batch_mirror_lines);
        let scale = T::of_f64(PI / (2 * self.g.angles_rad.len()) as f64);
        for (l, slice) in slices.chunks_exact_mut(area).enumerate() {
            for (o, p) in slice.iter_mut().zip(&out) {
                *o = p[l] * scale;
            }
        }
        self.batch_out = out;
    }

    /// Two real projections ride in one complex FFT (real and imaginary
    /// parts); exact because the filter is symmetric, see `symmetrised`.
    fn filter_projections(&mut self, sinogram: &[T]) {
        let g = &self.g;
        let n_angles = g.angles_rad.len();
        let mut a = 0;
        while a < n_angles {
            let pair = a + 1 < n_angles;
            self.buf.fill(Complex::new(T::zero(), T::zero()));
            for (d, row) in sinogram.chunks_exact(n_angles).enumerate() {
                let im = if pair { row[a + 1] } else { T::zero() };
                self.buf[g.pad_before + d] = Complex::new(row[a], im);
            }
            self.fwd.process_with_scratch(&mut self.buf, &mut self.scratch);
            for (b, h) in self.buf.iter_mut().zip(&self.filter) {
                *b = *b * *h;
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
        self.columns.fill(T::zero());
        for (group, col) in self.groups.iter().zip(self.columns.chunks_exact_mut(self.stride)) {
            let col = &mut col[MARGIN..MARGIN + n];
            for &(a, mirrored) in &group.members {
                let p = &self.filtered[a * n..(a + 1) * n];
                if mirrored {
                    for (k, c) in col.iter_mut().enumerate() {
                        if let Some(&v) = twice_half.checked_sub(k).and_then(|m| p.get(m)) {
                            *c += v;
                        }
                    }
                } else {
                    for (c, &v) in col.iter_mut().zip(p) {
                        *c += v;
                    }
                }
            }
        }
        // Interval k spans [k, k+1] in column index u = t + centre.
        let centre = n / 2 + MARGIN;
        let stride = self.stride;
        let tables = self.lines.chunks_exact_mut(stride).zip(self.mirror_lines.chunks_exact_mut(stride));
        for (col, (lines, mirror)) in self.columns.chunks_exact(stride).zip(tables) {
            line_table(centre, lines, |u| col.get(u).copied());
            line_table(centre, mirror, |u| (2 * centre).checked_sub(u).and_then(|m| col.get(m)).copied());
        }
    }

    /// Row outer, group middle, pixel inner: the output rows and the tables
    /// stay in L1. Along a row t = y cos - x sin grows by cos per pixel; each
    /// sample interval k holds (b, s) with value b + t s on it, so a pixel
    /// costs one truncation, one paired load and one multiply-add, and its
    /// point mirror (-x, -y) reuses the truncation.
    fn backproject_fast<P: Pixel<T>>(&self, out: &mut [P], lines: &[P::Line], mlines: &[P::Line]) {
        let size = self.g.output_size;
        let r = size / 2;
        // Row i pairs with row 2r - i (x -> -x) when their spans mirror each
        // other about column r, as they do inside the circle.
        let pairable = |i: usize| {
            let m = 2 * r - i;
            let (j0, j1) = self.spans[i];
            i < r && m < size && j0 < j1 && self.spans[m] == (j0, j1) && j0 + j1 - 1 == 2 * r
        };
        let (top, bottom) = out.split_at_mut(r * size);
        for (i, row) in top.chunks_exact_mut(size).enumerate() {
            let (j0, j1) = self.spans[i];
            if pairable(i) {
                let m = 2 * r - i - r;
                let mrow = &mut bottom[m * size..(m + 1) * size];
                self.row(i, &mut row[j0..j1], Some(&mut mrow[j0..j1]), lines, mlines);
            } else if j0 < j1 {
                self.row(i, &mut row[j0..j1], None, lines, mlines);
            }
        }
        for (m, row) in bottom.chunks_exact_mut(size).enumerate() {
            let i = m + r;
            let (j0, j1) = self.spans[i];
            let paired = i > r && i <= 2 * r && pairable(2 * r - i);
            if !paired && j0 < j1 {
                self.row(i, &mut row[j0..j1], None, lines, mlines);
            }
        }
    }

    /// One output row's span (and its point mirror, written in reverse),
    /// three groups per pass so the rows are loaded and stored a third as often.
    fn row<P: Pixel<T>>(
        &self,
        i: usize,
        row: &mut [P],
        mut mirror: Option<&mut [P]>,
        lines: &[P::Line],
        mlines: &[P::Line],
    ) {
        let radius = T::of_f64((self.g.output_size / 2) as f64);
        let centre = T::of_f64((self.g.n_rows / 2 + MARGIN) as f64);
        let j0 = self.spans[i].0;
        let x = T::of_f64(i as f64) - radius;
        let y0 = T::of_f64(j0 as f64) - radius;
        let stride = self.stride;
        let mut g = 0;
        while g < self.groups.len() {
            let n = (self.groups.len() - g).min(PASS);
            let gs = &self.groups[g..g + n];
            let t0 = |q: &Group<T>| y0 * q.cos - x * q.sin;
            let ts: [T; PASS] = std::array::from_fn(|k| gs.get(k).map_or(T::zero(), t0));
            let cs: [T; PASS] = std::array::from_fn(|k| gs.get(k).map_or(T::zero(), |q| q.cos));
            match (n, mirror.as_deref_mut()) {
                (PASS, Some(m)) => accumulate_pair(
                    row,
                    m,
                    ts,
                    cs,
                    std::array::from_fn(|k| table(lines, g + k, stride)),
                    std::array::from_fn(|k| table(mlines, g + k, stride)),
                    centre,
                ),
                (PASS, None) => accumulate(row, ts, cs, std::array::from_fn(|k| table(lines, g + k, stride)), centre),
                (_, mut m) => {
                    for (k, q) in gs.iter().enumerate() {
                        accumulate(row, [t0(q)], [q.cos], [table(lines, g + k, stride)], centre);
                        if let Some(m) = m.as_deref_mut() {
                            mirror_only(m, t0(q), q.cos, table(mlines, g + k, stride), centre);
                        }
                    }
                }
            }
            g += n;
        }
    }

    /// skimage's per-pixel arithmetic in f64 over the f32 filtered projections.
    fn backproject_exact(&self, out: &mut [T]) {
        let size = self.g.output_size;
        let n = self.g.n_rows;
        let radius = (size / 2) as isize;
        let half = (n / 2) as isize;
        let lo = -half as f64;
        let hi = (n as isize - 1 - half) as f64;
        // Cubic: each projection (in f64) and its spline second derivatives.
        let mut m = Vec::new();
        let mut col_f64: Vec<f64> = Vec::new();
        for (a, angle) in self.g.angles_rad.iter().enumerate() {
            let col = &self.filtered[a * n..(a + 1) * n];
            if self.interpolation == Interpolation::Cubic {
                col_f64.clear();
                col_f64.extend(col.iter().map(|v| v.as_f64()));
                super::iradon::spline_second_derivatives(&col_f64, &mut m);
            }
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
                            (Some(&v0), Some(&v1)) => (v1 - v0).as_f64() * (t - k0) + v0.as_f64(),
                            (Some(&v0), None) => v0.as_f64(),
                            _ => 0.0,
                        },
                        Interpolation::Nearest => {
                            let k = if t > k0 + 0.5 { k + 1 } else { k };
                            col.get(k).map_or(0.0, |&v| v.as_f64())
                        }
                        Interpolation::Cubic => super::iradon::interp_cubic(&col_f64, &m, half, t),
                    };
                    *acc += T::of_f64(v);
                }
            }
        }
        // Pixels outside the circle are outside every span: they stay zero.
    }
}

/// Linear, and every reconstructed pixel's detector position inside the
/// projection: the fast loop needs no range test.
pub(crate) fn fast_geometry(g: &Geometry, opts: &IradonOptions) -> bool {
    let size = g.output_size;
    let radius = (size / 2) as isize;
    // Largest |t| any reconstructed pixel can see.
    let far = radius.max(size as isize - 1 - radius) as f64;
    let t_max = if opts.circle { radius as f64 } else { far * std::f64::consts::SQRT_2 };
    let half = (g.n_rows / 2) as f64;
    let top = (g.n_rows - 1) as f64 - half;
    // One sample of slack covers f32 rounding of the position.
    opts.interpolation == Interpolation::Linear && t_max + 1.0 < half.min(top)
}

/// Pairs each angle with an unpaired opposite (theta + 180 degrees) when
/// `pair` is set; otherwise one group per angle.
fn group_angles<T: Real>(angles: &[f64], pair: bool) -> Vec<Group<T>> {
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
        groups.push(Group { cos: T::of_f64(c), sin: T::of_f64(s), members });
    }
    groups
}

/// Adds N groups' interpolated values along one output row: pixel j of the
/// row sees t = t0 + j cos in each group.
#[inline(always)]
fn accumulate<T: Real, P: Pixel<T>, const N: usize>(
    row: &mut [P],
    t0: [T; N],
    cos: [T; N],
    lines: [&[P::Line]; N],
    centre: T,
) {
    // Adding 1.5 * 2^23 (f32; 2^52 for f64) leaves round(u - 1/2) = floor(u)
    // in the low mantissa bits, cheaper than a saturating cast; at a knot it
    // may pick the left interval, which has the same value there. Two
    // additions because 1.5 * 2^23 + (centre - 1/2) is not representable in f32.
    let below = centre - T::of_f64(0.5);
    let mut jf = T::zero();
    for acc in row.iter_mut() {
        let mut sum = P::zero();
        for n in 0..N {
            let t = t0[n] + jf * cos[n];
            let k = (t + below + T::MAGIC).low_bits();
            let l = lines[n];
            sum.add(P::at(l[k.min(l.len() - 1)], t));
        }
        acc.add(sum);
        jf += T::one();
    }
}

fn table<L>(v: &[L], g: usize, stride: usize) -> &[L] {
    &v[g * stride..(g + 1) * stride]
}

/// Fills `lines[k]` with (b, s) such that `b + t s` interpolates the samples
/// `value(k)`, `value(k + 1)` for t = u - centre in [k, k + 1] (u = k + frac).
fn line_table<T: Real>(centre: usize, lines: &mut [[T; 2]], value: impl Fn(usize) -> Option<T>) {
    for (k, line) in lines.iter_mut().enumerate() {
        let v0 = value(k).map_or(0.0, T::as_f64);
        let slope = value(k + 1).map_or(0.0, T::as_f64) - v0;
        let tk = k as f64 - centre as f64;
        *line = [T::of_f64(v0 - tk * slope), T::of_f64(slope)];
    }
}

/// As [`accumulate`], and also adds to the point-mirrored row (`mirror`,
/// walked backwards): it sees -t, read from the mirrored table at the same index.
#[inline(always)]
fn accumulate_pair<T: Real, P: Pixel<T>, const N: usize>(
    row: &mut [P],
    mirror: &mut [P],
    t0: [T; N],
    cos: [T; N],
    lines: [&[P::Line]; N],
    mirror_lines: [&[P::Line]; N],
    centre: T,
) {
    let below = centre - T::of_f64(0.5);
    let done = P::pair_lanes(row, mirror, t0, cos, lines, mirror_lines, below);
    // Pixel j pairs with mirror[len - 1 - j]: the SIMD part did both ends.
    let rest = &mut row[done..];
    let mirror_len = mirror.len();
    let mirror = &mut mirror[..mirror_len - done];
    let mut jf = T::of_f64(done as f64);
    for (acc, macc) in rest.iter_mut().zip(mirror.iter_mut().rev()) {
        let mut sum = P::zero();
        let mut msum = P::zero();
        for n in 0..N {
            let t = t0[n] + jf * cos[n];
            let k = (t + below + T::MAGIC).low_bits();
            let (l, m) = (lines[n], mirror_lines[n]);
            sum.add(P::at(l[k.min(l.len() - 1)], t));
            msum.add(P::at(m[k.min(m.len() - 1)], t));
        }
        acc.add(sum);
        macc.add(msum);
        jf += T::one();
    }
}

/// The mirrored half of [`accumulate_pair`] alone, for leftover groups.
fn mirror_only<T: Real, P: Pixel<T>>(mirror: &mut [P], t0: T, cos: T, mirror_lines: &[P::Line], centre: T) {
    let below = centre - T::of_f64(0.5);
    let mut jf = T::zero();
    for macc in mirror.iter_mut().rev() {
        let t = t0 + jf * cos;
        let k = (t + below + T::MAGIC).low_bits();
        macc.add(P::at(mirror_lines[k.min(mirror_lines.len() - 1)], t));
        jf += T::one();
    }
}

impl<T: Real> super::cache::PlanBytes for FbpPlanOf<T> {
    fn bytes(&self) -> usize {
        let s = std::mem::size_of::<T>();
        s * (self.filter.capacity() + self.filtered.capacity() + self.columns.capacity())
            + 2 * s
                * (self.scratch.capacity() + self.buf.capacity() + self.lines.capacity() + self.mirror_lines.capacity())
            + 2 * BATCH * s * (self.batch_lines.capacity() + self.batch_mirror_lines.capacity())
            + BATCH * s * self.batch_out.capacity()
    }
}
