//! The FFT-based filtering cross-checked against naive O(n^2) DFTs.

use recon::radon::{fourier_filter, iradon, Filter, Interpolation, IradonOptions};
use std::f64::consts::PI;

/// Naive DFT of a real sequence: (re, im).
fn dft(x: &[f64], sign: f64) -> Vec<(f64, f64)> {
    let n = x.len();
    (0..n)
        .map(|k| {
            x.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, &v)| {
                let a = sign * 2.0 * PI * ((j * k) % n) as f64 / n as f64;
                (re + v * a.cos(), im + v * a.sin())
            })
        })
        .collect()
}

/// skimage's `_get_fourier_filter` written straight from its definition,
/// with the DFT done naively.
fn naive_filter(size: usize, filter: Filter) -> Vec<f64> {
    let f: Vec<f64> = (0..size)
        .map(|k| match k {
            0 => 0.25,
            k if k % 2 == 1 => -1.0 / (PI * k.min(size - k) as f64).powi(2),
            _ => 0.0,
        })
        .collect();
    let ramp: Vec<f64> = dft(&f, -1.0).iter().map(|(re, _)| 2.0 * re).collect();
    let m = size as f64;
    let shifted = |k: usize| ((k + size / 2) % size) as f64;
    (0..size)
        .map(|k| {
            let w = match filter {
                Filter::Ramp => 1.0,
                Filter::None => return 1.0,
                Filter::SheppLogan if k == 0 => 1.0,
                Filter::SheppLogan => {
                    let freq = if k < size / 2 { k as f64 } else { k as f64 - m } / m;
                    (PI * freq).sin() / (PI * freq)
                }
                Filter::Cosine => (PI * shifted(k) / m).sin(),
                Filter::Hamming => 0.54 - 0.46 * (2.0 * PI * shifted(k) / (m - 1.0)).cos(),
                Filter::Hann => 0.5 - 0.5 * (2.0 * PI * shifted(k) / (m - 1.0)).cos(),
            };
            ramp[k] * w
        })
        .collect()
}

const ALL: [Filter; 6] =
    [Filter::Ramp, Filter::SheppLogan, Filter::Cosine, Filter::Hamming, Filter::Hann, Filter::None];

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn fourier_filter_matches_naive_dft() {
    for size in [64, 128, 256] {
        for filter in ALL {
            let (a, b) = (fourier_filter(size, filter), naive_filter(size, filter));
            for (k, (x, y)) in a.iter().zip(&b).enumerate() {
                assert!((x - y).abs() < 1e-12, "{filter:?} size {size} bin {k}: {x} vs {y}");
            }
        }
    }
}

/// The ramp filter is ~|f|, with the small DC term Kak & Slaney's spatial
/// definition gives, not zero.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ramp_is_close_to_abs_frequency() {
    let h = fourier_filter(128, Filter::Ramp);
    assert!(h[0] > 0.0 && h[0] < 0.01, "{}", h[0]);
    for (k, v) in h.iter().enumerate().skip(1) {
        let f = k.min(128 - k) as f64 / 128.0;
        assert!((v - 2.0 * f).abs() < 0.01, "bin {k}: {v} vs {}", 2.0 * f);
    }
}

/// A single projection at 0 degrees back-projects each detector row onto a
/// column, so iradon's output exposes the filtered projection: compare it to
/// a naive DFT -> filter -> inverse DFT on the zero-padded projection.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn filtered_projection_matches_naive_dft() {
    for (n, filter) in [
        (20usize, Filter::Ramp),
        (33, Filter::Hann),
        (40, Filter::SheppLogan),
        (31, Filter::Hamming),
        (32, Filter::Cosine),
    ] {
        let proj: Vec<f64> = (0..n).map(|k| ((k * 7919) % 13) as f64 / 13.0 + (k as f64 * 0.3).sin()).collect();
        let o = IradonOptions { filter, interpolation: Interpolation::Linear, circle: false, output_size: Some(n) };
        let (rec, size) = iradon(&proj, n, &[0.0], &o).unwrap();
        let p = (2 * n).next_power_of_two().max(64);
        let mut padded = proj.clone();
        padded.resize(p, 0.0);
        let h = fourier_filter(p, filter);
        let spec = dft(&padded, -1.0);
        // Real part of the inverse DFT of spec * h.
        let filtered: Vec<f64> = (0..n)
            .map(|j| {
                (0..p).fold(0.0, |acc, k| {
                    let a = 2.0 * PI * ((j * k) % p) as f64 / p as f64;
                    acc + h[k] * (spec[k].0 * a.cos() - spec[k].1 * a.sin())
                }) / p as f64
            })
            .collect();
        // t = y (pixel column j - radius) at theta 0; detector index j - radius + n/2 = j.
        for i in 0..size {
            for j in 0..size {
                let want = filtered[j] * PI / 2.0;
                let got = rec[i * size + j];
                assert!((got - want).abs() < 1e-10, "{filter:?} n {n} ({i},{j}): {got} vs {want}");
            }
        }
    }
}
