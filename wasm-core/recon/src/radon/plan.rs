//! Fast filtered back-projection for stacks of slices sharing one geometry
//! (the thesis stack: 232 slices of 309 detectors, 36 views), in f32 for
//! `iradonStack` and the thesis method, in f64 for the library's per-call
//! `iradon` (within 1e-12 of the reference; the reference's own summation
//! order is what this reorders). Everything that depends only on the
//! geometry is computed once; a slice costs one complex FFT pair per two
//! projections and a back-projection that touches only pixels inside the
//! circle.

use super::exact::{backproject_general, splines};
use super::filter::{fourier_filter, symmetrised, FftPair};
use super::{Geometry, Interpolation, IradonOptions};
use crate::error::{ReconError, Result};
use rustfft::{num_complex::Complex, FftNum};
use std::f64::consts::PI;
use std::ops::{AddAssign, MulAssign};

/// The float type a plan works in: f32 (stacks) or f64 (per-call iradon).
pub trait Real: FftNum + PartialOrd + AddAssign + MulAssign + Into<f64> {
    /// 1.5 * 2^(mantissa bits): adding it leaves round(u) in the low bits.
    const MAGIC: Self;
    fn of_f64(v: f64) -> Self;
    fn as_f64(self) -> f64;
    /// The low 22 bits of the representation: the index `MAGIC` left there.
    fn low_bits(self) -> usize;
    /// The first pixels of [`accumulate`] in whole SIMD vectors, the same
    /// operations per lane; returns how many it did (none without simd128:
    /// the plain build runs the scalar loop for all).
    #[inline(always)]
    fn lanes<const N: usize, const W: usize>(
        _outs: &mut [&mut [Self]; W],
        _pass: &Pass<'_, Self, [Self; 2], N, W>,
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

/// `Real` for one width: its `MAGIC`, its SIMD lanes (`simd::$lanes`), and
/// any further SIMD overrides.
macro_rules! real {
    ($t:ty, $magic:expr, $lanes:ident; $($extra:tt)*) => {
        #[allow(clippy::unnecessary_cast)]
        impl Real for $t {
            const MAGIC: $t = $magic;
            #[inline(always)]
            fn of_f64(v: f64) -> $t {
                v as $t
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
            fn lanes<const N: usize, const W: usize>(outs: &mut [&mut [$t]; W], pass: &Pass<'_, $t, [$t; 2], N, W>) -> usize {
                super::simd::$lanes(outs, pass)
            }
            $($extra)*
        }
    };
}

real!(f64, 6_755_399_441_055_744.0, lanes_f64;);
real!(
    f32,
    12_582_912.0,
    lanes_f32;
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
);

/// Slices back-projected together by [`FbpPlanOf::reconstruct_stack`]: the
/// slices of a stack share every position and table index, so these are
/// computed once for all of them, and each lane's value is one vector of
/// `BATCH` samples (four f32 in a SIMD register).
pub const BATCH: usize = 4;

/// N groups' part of one pass along a row span, for W outputs that share
/// each position: the span itself (W = 1); with its point mirror (-x, -y),
/// walked backwards (W = 2); and with the quarter turn, the span turned
/// and its mirror (W = 4, the turned ones kept in the span's order, see
/// `FbpPlanOf::backproject_fast`). Each group's table holds the W outputs'
/// entries side by side, so one index finds all W in one place: output w
/// reads `tables[n][k][w]`.
pub struct Pass<'a, T, L, const N: usize, const W: usize> {
    /// Position at the span's first pixel, per group; it grows by `cos` a pixel.
    pub t0: [T; N],
    pub cos: [T; N],
    pub tables: [&'a [[L; W]]; N],
    /// centre - 1/2: `t + below + MAGIC` leaves floor(t + centre) in the low bits.
    pub below: T,
}

/// What the fast loop accumulates per pixel: one slice's value (`T`), or
/// `BATCH` slices' values at the same pixel (`[T; BATCH]`), with each
/// table entry (b, s) per slice. Each lane gets the same operations in the
/// same order as the single slice, so a slice's bits do not depend on
/// whether it was back-projected alone or in a batch.
trait Pixel<T: Real>: Copy {
    type Line: Copy + 'static;
    fn zero() -> Self;
    fn add(&mut self, v: Self);
    /// b + t s, per slice.
    fn at(line: Self::Line, t: T) -> Self;
    /// The SIMD part of [`accumulate`] (see [`Real::lanes`]).
    #[inline(always)]
    fn lanes<const N: usize, const W: usize>(
        _outs: &mut [&mut [Self]; W],
        _pass: &Pass<'_, T, Self::Line, N, W>,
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
    fn lanes<const N: usize, const W: usize>(outs: &mut [&mut [T]; W], pass: &Pass<'_, T, [T; 2], N, W>) -> usize {
        T::lanes(outs, pass)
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
    ffts: FftPair<T>,
    buf: Vec<Complex<T>>,
    /// Symmetrised filter divided by the FFT length (rustfft does not
    /// normalise) and times skimage's final pi / (2 n_angles).
    filter: Vec<T>,
    /// Each group's filtered column, `n_rows` each (in the general mode a
    /// group is one projection, in angle order).
    filtered: Vec<T>,
    /// The general mode's cubic splines (see `exact::splines`).
    second: Vec<f64>,
    /// The general mode's (sin, cos) per angle.
    sin_cos: Vec<(f64, f64)>,
    groups: Vec<Group<T>>,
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
    /// The fast loop's quarter turn, when the angles and the pixels have
    /// it: per group, the group whose table the turned pixel reads (see
    /// [`quarter_turns`]).
    turns: Option<Vec<(usize, bool)>>,
    /// The fast loop's side-by-side tables and turned sums, one slice's
    /// and `BATCH` slices'.
    one: Scratch<T, [T; 2]>,
    batch: Scratch<[T; BATCH], [[T; BATCH]; 2]>,
    stride: usize,
    /// Per output row, the half-open range of columns to reconstruct.
    spans: Vec<(usize, usize)>,
}

impl<T: Real> FbpPlanOf<T> {
    pub fn new(n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> Result<Self> {
        let g = Geometry::new(n_det, thetas_deg, opts)?;
        let spans = g.spans(opts.circle);
        let fast = fast_geometry(&g, opts);
        let mode = if fast { Mode::Fast } else { Mode::Exact };
        let groups = group_angles::<T>(&g.angles_rad, fast);
        let turns = if fast && quarter_symmetric(&spans) { quarter_turns(&groups, &g.angles_rad) } else { None };
        let stride = g.n_rows + 2 * MARGIN;
        // rustfft does not normalise, and skimage scales the sum by pi / (2 n_angles): both go into the filter.
        let norm = PI / (2 * g.angles_rad.len()) as f64 / g.fft_len as f64;
        let filter = symmetrised(&fourier_filter(g.fft_len, opts.filter)).iter().map(|h| T::of_f64(h * norm)).collect();
        Ok(FbpPlanOf {
            interpolation: opts.interpolation,
            mode,
            ffts: FftPair::new(g.fft_len),
            buf: vec![Complex::new(T::zero(), T::zero()); g.fft_len],
            filter,
            filtered: vec![T::zero(); g.n_rows * groups.len()],
            second: Vec::new(),
            sin_cos: g.angles_rad.iter().map(|a| a.sin_cos()).collect(),
            lines: vec![[T::zero(); 2]; stride * groups.len()],
            mirror_lines: vec![[T::zero(); 2]; stride * groups.len()],
            batch_lines: Vec::new(),
            batch_mirror_lines: Vec::new(),
            batch_out: Vec::new(),
            turns,
            one: Scratch::default(),
            batch: Scratch::default(),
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
        self.g.check_output(out.len())?;
        self.filter_projections(sinogram);
        out.fill(T::zero());
        match self.mode {
            Mode::Fast => {
                self.line_tables();
                let mut one = std::mem::take(&mut self.one);
                self.backproject_fast(out, &self.lines, &self.mirror_lines, &mut one);
                self.one = one;
            }
            Mode::Exact => {
                if self.interpolation == Interpolation::Cubic {
                    splines(&self.filtered, self.g.n_rows, &mut self.second);
                }
                let (g, spans, filtered) = (&self.g, &self.spans, &self.filtered);
                backproject_general(g, spans, self.interpolation, &self.sin_cos, filtered, &self.second, out);
            }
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
            self.line_tables();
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
        let mut batch = std::mem::take(&mut self.batch);
        self.backproject_fast(&mut out, &self.batch_lines, &self.batch_mirror_lines, &mut batch);
        self.batch = batch;
        for (l, slice) in slices.chunks_exact_mut(area).enumerate() {
            for (o, p) in slice.iter_mut().zip(&out) {
                *o = p[l];
            }
        }
        self.batch_out = out;
    }

    /// Each group's projections summed on its first member's detector axis
    /// (sample k, x = k - half, of a mirrored member is its sample at -x,
    /// index 2 half - k), then filtered: the filter is linear and symmetric,
    /// so that is the sum of the filtered projections, for half the FFTs.
    /// Two groups ride in one complex FFT (real and imaginary parts); exact
    /// because the filter is symmetric, see `symmetrised`.
    fn filter_projections(&mut self, sinogram: &[T]) {
        let g = &self.g;
        let n_angles = g.angles_rad.len();
        let n = g.n_rows;
        let twice_half = 2 * (n / 2);
        for (pair, out) in self.groups.chunks(2).zip(self.filtered.chunks_mut(2 * n)) {
            self.buf.fill(Complex::new(T::zero(), T::zero()));
            for (part, group) in pair.iter().enumerate() {
                for &(a, mirrored) in &group.members {
                    for (d, row) in sinogram.chunks_exact(n_angles).enumerate() {
                        let k = g.pad_before + d;
                        let k = if mirrored { twice_half.checked_sub(k) } else { Some(k) };
                        if let Some(b) = k.and_then(|k| self.buf.get_mut(k)) {
                            *(if part == 0 { &mut b.re } else { &mut b.im }) += row[a];
                        }
                    }
                }
            }
            self.ffts.apply(&mut self.buf, &self.filter);
            let (first, second) = out.split_at_mut(n.min(out.len()));
            for (o, b) in first.iter_mut().zip(&self.buf) {
                *o = b.re;
            }
            for (o, b) in second.iter_mut().zip(&self.buf) {
                *o = b.im;
            }
        }
    }

    /// Each group's line tables from its filtered column; interval k spans
    /// [k, k+1] in column index u = t + centre, with `MARGIN` zero samples
    /// on either side of the column.
    fn line_tables(&mut self) {
        let n = self.g.n_rows;
        let centre = n / 2 + MARGIN;
        let sample = |col: &[T], u: usize| u.checked_sub(MARGIN).and_then(|k| col.get(k)).copied();
        let tables = self.lines.chunks_exact_mut(self.stride).zip(self.mirror_lines.chunks_exact_mut(self.stride));
        for (col, (lines, mirror)) in self.filtered.chunks_exact(n).zip(tables) {
            line_table(centre, lines, |u| sample(col, u));
            line_table(centre, mirror, |u| (2 * centre).checked_sub(u).and_then(|m| sample(col, m)));
        }
    }

    /// Row outer, group middle, pixel inner: the output rows and the tables
    /// stay in L1. Along a row t = y cos - x sin grows by cos per pixel; each
    /// sample interval k holds (b, s) with value b + t s on it, so a pixel
    /// costs one truncation, one paired load and one multiply-add, and its
    /// point mirror (-x, -y) reuses the truncation. With the quarter turn
    /// (see [`quarter_turns`]) the pixels (y, -x) and (-y, x) reuse it too:
    /// the span's quarter (x < 0, y >= 0) and its mirror are walked, the
    /// turned pixels' sums kept in `turned` at the pixel they turn from and
    /// moved to their place at the end. The tables the outputs read at one
    /// index are put side by side first (`Scratch`), one place for all.
    fn backproject_fast<P: Pixel<T>>(
        &self,
        out: &mut [P],
        lines: &[P::Line],
        mlines: &[P::Line],
        scratch: &mut Scratch<P, P::Line>,
    ) {
        let size = self.g.output_size;
        let r = size / 2;
        let stride = self.stride;
        let Some(turns) = &self.turns else {
            side_by_side(&mut scratch.pairs, self.groups.len(), stride, |g, k| {
                [lines[g * stride + k], mlines[g * stride + k]]
            });
            return self.backproject_paired(out, lines, &scratch.pairs);
        };
        side_by_side(&mut scratch.quads, self.groups.len(), stride, |g, k| {
            let (h, mirrored) = turns[g];
            let (a, b) = if mirrored { (mlines, lines) } else { (lines, mlines) };
            [lines[g * stride + k], mlines[g * stride + k], a[h * stride + k], b[h * stride + k]]
        });
        let quads = &scratch.quads;
        let turned = &mut scratch.turned;
        // All zero between calls: the move below zeroes what it takes.
        if turned.len() != size * size {
            turned.clear();
            turned.resize(size * size, P::zero());
        }
        {
            let (top, bottom) = out.split_at_mut(r * size);
            let (turned_top, turned_bottom) = turned.split_at_mut(r * size);
            for (i, ((row, turned_row), &(j0, j1))) in
                top.chunks_exact_mut(size).zip(turned_top.chunks_exact_mut(size)).zip(&self.spans).enumerate()
            {
                // The mirror row 2r - i, `r - i` rows into the bottom half.
                let m = (r - i) * size;
                let outs = [
                    &mut row[r..j1],
                    &mut bottom[m + j0..m + r + 1],
                    &mut turned_row[r..j1],
                    &mut turned_bottom[m + j0..m + r + 1],
                ];
                self.row(i, r, outs, |g| table(quads, g, stride));
            }
            self.row(r, r, [&mut bottom[r..r + 1]], |g| single(table(lines, g, stride)));
        }
        // Pixel (i, j) turns to (j, 2r - i); what the pass wrote is exactly
        // what is moved, so the buffer is left all zero for the next call.
        for (i, (turned_row, &(j0, j1))) in turned.chunks_exact_mut(size).zip(&self.spans).enumerate() {
            let (from, to) = if i < r {
                (r, j1)
            } else if i > r {
                (j0, r + 1)
            } else {
                continue;
            };
            for (j, v) in turned_row.iter_mut().enumerate().take(to).skip(from) {
                out[j * size + 2 * r - i] = std::mem::replace(v, P::zero());
            }
        }
    }

    /// [`Self::backproject_fast`] without the quarter turn: each row of the
    /// top half with its point mirror where their spans mirror each other.
    fn backproject_paired<P: Pixel<T>>(&self, out: &mut [P], lines: &[P::Line], pairs: &[[P::Line; 2]]) {
        let size = self.g.output_size;
        let r = size / 2;
        let stride = self.stride;
        let pair = |g: usize| table(pairs, g, stride);
        let single = |g: usize| single(table(lines, g, stride));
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
                let m = (r - i) * size;
                self.row(i, j0, [&mut row[j0..j1], &mut bottom[m + j0..m + j1]], pair);
            } else if j0 < j1 {
                self.row(i, j0, [&mut row[j0..j1]], single);
            }
        }
        for (m, row) in bottom.chunks_exact_mut(size).enumerate() {
            let i = m + r;
            let (j0, j1) = self.spans[i];
            let paired = i > r && i <= 2 * r && pairable(2 * r - i);
            if !paired && j0 < j1 {
                self.row(i, j0, [&mut row[j0..j1]], single);
            }
        }
    }

    /// Row `i` from column `j0` (see [`Pass`] for the W outputs), `PASS`
    /// groups per pass so the outputs are loaded and stored a third as often.
    fn row<'t, P: Pixel<T>, const W: usize>(
        &self,
        i: usize,
        j0: usize,
        mut outs: [&mut [P]; W],
        tables: impl Fn(usize) -> &'t [[P::Line; W]],
    ) {
        let radius = T::of_f64((self.g.output_size / 2) as f64);
        let centre = T::of_f64((self.g.n_rows / 2 + MARGIN) as f64);
        let below = centre - T::of_f64(0.5);
        let x = T::of_f64(i as f64) - radius;
        let y0 = T::of_f64(j0 as f64) - radius;
        let t0 = |q: &Group<T>| y0 * q.cos - x * q.sin;
        let groups = &self.groups;
        let mut g = 0;
        while g < groups.len() {
            if groups.len() - g >= PASS {
                let pass = Pass {
                    t0: std::array::from_fn(|k| t0(&groups[g + k])),
                    cos: std::array::from_fn(|k| groups[g + k].cos),
                    tables: std::array::from_fn(|k| tables(g + k)),
                    below,
                };
                accumulate::<T, P, PASS, W>(&mut outs, &pass);
                g += PASS;
            } else {
                let q = &groups[g];
                accumulate::<T, P, 1, W>(&mut outs, &Pass { t0: [t0(q)], cos: [q.cos], tables: [tables(g)], below });
                g += 1;
            }
        }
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

/// Whether the reconstructed pixels are the same set after a quarter turn
/// about the centre pixel (r, r), (i, j) -> (j, 2r - i), each row's span
/// centred on column r: an odd side, with the circle or without.
fn quarter_symmetric(spans: &[(usize, usize)]) -> bool {
    let size = spans.len();
    let r = size / 2;
    let inside = |i: usize, j: usize| spans.get(i).is_some_and(|&(j0, j1)| j0 <= j && j < j1);
    size % 2 == 1
        && spans
            .iter()
            .enumerate()
            .all(|(i, &(j0, j1))| j0 < j1 && j0 + j1 - 1 == 2 * r && (j0..j1).all(|j| inside(j, 2 * r - i)))
}

/// For each group g (base angle theta), the group h whose column gives the
/// pixel turned a quarter, (x, y) -> (y, -x), at g's position of the
/// untouched pixel: t_h(turned) = t_(h + 90)(pixel), so h at theta - 90
/// reads its table at that position, h at theta + 90 its mirrored table
/// (`true`). None unless every group has one (each used once).
fn quarter_turns<T>(groups: &[Group<T>], angles: &[f64]) -> Option<Vec<(usize, bool)>> {
    let base = |g: &Group<T>| angles[g.members[0].0];
    let near = |d: f64| d < 1e-9 || 2.0 * PI - d < 1e-9;
    let mut used = vec![false; groups.len()];
    let mut turns = Vec::with_capacity(groups.len());
    for g in groups {
        let want = base(g) - PI / 2.0;
        let found = groups.iter().enumerate().find_map(|(h, q)| {
            let d = (base(q) - want).rem_euclid(2.0 * PI);
            let d_opposite = (base(q) - want - PI).rem_euclid(2.0 * PI);
            (!used[h]).then_some(()).and_then(|_| {
                if near(d) {
                    Some((h, false))
                } else if near(d_opposite) {
                    Some((h, true))
                } else {
                    None
                }
            })
        })?;
        used[found.0] = true;
        turns.push(found);
    }
    Some(turns)
}

/// Adds a pass's interpolated values to its W outputs: pixel j of the span
/// sees t = t0 + j cos in each group; output w reads table w at the index
/// of that t (even outputs walk forwards, odd ones backwards).
#[inline(always)]
fn accumulate<T: Real, P: Pixel<T>, const N: usize, const W: usize>(
    outs: &mut [&mut [P]; W],
    pass: &Pass<'_, T, P::Line, N, W>,
) {
    let len = outs[0].len();
    debug_assert!(outs.iter().all(|o| o.len() == len));
    let done = P::lanes(outs, pass);
    let last: [usize; N] = std::array::from_fn(|n| pass.tables[n].len().saturating_sub(1));
    // Adding 1.5 * 2^23 (f32; 2^52 for f64) leaves round(u - 1/2) = floor(u)
    // in the low mantissa bits, cheaper than a saturating cast; at a knot it
    // may pick the left interval, which has the same value there. Two
    // additions because 1.5 * 2^23 + (centre - 1/2) is not representable in f32.
    let mut jf = T::of_f64(done as f64);
    for j in done..len {
        let mut sums = [P::zero(); W];
        for n in 0..N {
            let t = pass.t0[n] + jf * pass.cos[n];
            let k = (t + pass.below + T::MAGIC).low_bits();
            let entry = &pass.tables[n][k.min(last[n])];
            for (sum, &line) in sums.iter_mut().zip(entry) {
                sum.add(P::at(line, t));
            }
        }
        for (w, (out, sum)) in outs.iter_mut().zip(sums).enumerate() {
            out[if w % 2 == 0 { j } else { len - 1 - j }].add(sum);
        }
        jf += T::one();
    }
}

/// Group g's table in a table set of `stride` entries a group.
fn table<L>(v: &[L], g: usize, stride: usize) -> &[L] {
    &v[g * stride..(g + 1) * stride]
}

/// A table of one output's entries as a [`Pass`] reads it.
fn single<L>(v: &[L]) -> &[[L; 1]] {
    v.as_chunks::<1>().0
}

/// Fills `v` with `groups` tables of `stride` entries, entry k of group g
/// being `entry(g, k)`: the W tables a pass reads at one index, side by side.
fn side_by_side<L, const W: usize>(
    v: &mut Vec<[L; W]>,
    groups: usize,
    stride: usize,
    entry: impl Fn(usize, usize) -> [L; W],
) {
    v.clear();
    v.extend((0..groups).flat_map(|g| (0..stride).map(move |k| (g, k))).map(|(g, k)| entry(g, k)));
}

/// What the fast loop keeps between calls for one pixel type `P` with
/// table entries `L`: the side-by-side tables of the paired and the turned
/// pass, and the turned pixels' sums (all zero between calls).
struct Scratch<P, L> {
    pairs: Vec<[L; 2]>,
    quads: Vec<[L; 4]>,
    turned: Vec<P>,
}

impl<P, L> Default for Scratch<P, L> {
    fn default() -> Self {
        Scratch { pairs: Vec::new(), quads: Vec::new(), turned: Vec::new() }
    }
}

impl<P, L> Scratch<P, L> {
    fn bytes(&self) -> usize {
        std::mem::size_of::<[L; 2]>() * self.pairs.capacity()
            + std::mem::size_of::<[L; 4]>() * self.quads.capacity()
            + std::mem::size_of::<P>() * self.turned.capacity()
    }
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

impl<T: Real> super::cache::PlanBytes for FbpPlanOf<T> {
    fn bytes(&self) -> usize {
        let s = std::mem::size_of::<T>();
        s * (self.filter.capacity() + self.filtered.capacity())
            + 8 * self.second.capacity()
            + 2 * s
                * (self.ffts.scratch_len() + self.buf.capacity() + self.lines.capacity() + self.mirror_lines.capacity())
            + 2 * BATCH * s * (self.batch_lines.capacity() + self.batch_mirror_lines.capacity())
            + BATCH * s * self.batch_out.capacity()
            + self.one.bytes()
            + self.batch.bytes()
    }
}
