//! The Fourier filters exactly as skimage's `_get_fourier_filter` builds them.

use super::Filter;
use rustfft::{num_complex::Complex, Fft, FftNum, FftPlanner};
use std::f64::consts::PI;
use std::sync::Arc;

/// The forward and inverse FFT of one length, planned once, with the
/// scratch both use: a projection is filtered by [`FftPair::apply`].
pub(crate) struct FftPair<T: FftNum> {
    fwd: Arc<dyn Fft<T>>,
    inv: Arc<dyn Fft<T>>,
    scratch: Vec<Complex<T>>,
}

impl<T: FftNum> FftPair<T> {
    pub fn new(len: usize) -> FftPair<T> {
        let mut planner = FftPlanner::new();
        let fwd = planner.plan_fft_forward(len);
        let inv = planner.plan_fft_inverse(len);
        let scratch =
            vec![Complex::new(T::zero(), T::zero()); fwd.get_inplace_scratch_len().max(inv.get_inplace_scratch_len())];
        FftPair { fwd, inv, scratch }
    }

    /// `buf` to the frequency domain, times `h` bin by bin, and back
    /// (unnormalised, as rustfft).
    pub fn apply(&mut self, buf: &mut [Complex<T>], h: &[T]) {
        self.fwd.process_with_scratch(buf, &mut self.scratch);
        for (b, &hk) in buf.iter_mut().zip(h) {
            *b = *b * hk;
        }
        self.inv.process_with_scratch(buf, &mut self.scratch);
    }

    /// Complex values the scratch holds (for a plan's memory figure).
    pub fn scratch_len(&self) -> usize {
        self.scratch.capacity()
    }
}

/// The frequency response of `filter` for an FFT of even length `size`
/// (bin k is frequency `fftfreq(size)[k]`). Ramp comes from the FFT of the
/// spatial-domain ramp kernel (Kak & Slaney eq. 61), which removes the DC
/// bias a sampled `|f|` would leave; the others are that ramp times a window.
pub fn fourier_filter(size: usize, filter: Filter) -> Vec<f64> {
    if filter == Filter::None {
        return vec![1.0; size];
    }
    // Spatial kernel: 1/4 at 0, -1/(pi n)^2 at odd n (n folded to min(k, size-k)).
    let mut f: Vec<Complex<f64>> = (0..size)
        .map(|k| {
            let v = if k == 0 {
                0.25
            } else if k % 2 == 1 {
                let n = k.min(size - k) as f64;
                -1.0 / (PI * n).powi(2)
            } else {
                0.0
            };
            Complex::new(v, 0.0)
        })
        .collect();
    FftPlanner::new().plan_fft_forward(size).process(&mut f);
    let mut h: Vec<f64> = f.iter().map(|c| 2.0 * c.re).collect();
    let m = size as f64;
    // fftshift for even sizes: bin k takes window sample (k + size/2) mod size.
    let shifted = |k: usize| ((k + size / 2) % size) as f64;
    match filter {
        Filter::Ramp | Filter::None => {}
        Filter::SheppLogan => {
            for (k, v) in h.iter_mut().enumerate().skip(1) {
                let freq = if k < size.div_ceil(2) { k as f64 } else { k as f64 - m } / m;
                let omega = PI * freq;
                *v *= omega.sin() / omega;
            }
        }
        Filter::Cosine => {
            for (k, v) in h.iter_mut().enumerate() {
                *v *= (PI * shifted(k) / m).sin();
            }
        }
        Filter::Hamming => {
            for (k, v) in h.iter_mut().enumerate() {
                *v *= 0.54 - 0.46 * (2.0 * PI * shifted(k) / (m - 1.0)).cos();
            }
        }
        Filter::Hann => {
            for (k, v) in h.iter_mut().enumerate() {
                *v *= 0.5 - 0.5 * (2.0 * PI * shifted(k) / (m - 1.0)).cos();
            }
        }
    }
    h
}

/// The filter with `H[k]` replaced by `(H[k] + H[-k]) / 2`. For real input,
/// `Re(ifft(X H)) == ifft(X Hs)` exactly (skimage keeps only the real part),
/// and a symmetric filter lets two real projections share one complex FFT.
/// Ramp, Shepp-Logan, cosine and none are already symmetric; skimage's
/// fftshifted Hamming and Hann windows are off by one bin.
pub(crate) fn symmetrised(h: &[f64]) -> Vec<f64> {
    let n = h.len();
    (0..n).map(|k| 0.5 * (h[k] + h[(n - k) % n])).collect()
}
