//! Helpers shared by the fbp test files (`mod fbp_common;`); a folder so
//! cargo does not build it as a test target of its own.
#![allow(dead_code)]

use recon::radon::{iradon, radon, Filter, Interpolation, IradonOptions};

pub fn linspace180(n: usize) -> Vec<f64> {
    (0..n).map(|k| 180.0 * k as f64 / n as f64).collect()
}

pub fn opts(filter: Filter, interpolation: Interpolation, circle: bool, output_size: Option<usize>) -> IradonOptions {
    IradonOptions { filter, interpolation, circle, output_size }
}

pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

pub fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// skimage's `_random_circle`, with our own deterministic generator.
pub fn random_circle(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed;
    let c = (n / 2) as f64;
    let radius = (n / 2) as f64;
    (0..n * n)
        .map(|p| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let v = (state >> 11) as f64 / (1u64 << 53) as f64;
            let (r, col) = ((p / n) as f64, (p % n) as f64);
            if ((r - c).powi(2) + (col - c).powi(2)).sqrt() > radius {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// The modified Shepp-Logan phantom (Toft), sampled 4x4 per pixel on a
/// `size` square spanning [-1, 1]; rows run top to bottom (y down), as the
/// image skimage ships.
pub fn shepp_logan(size: usize) -> Vec<f64> {
    const E: [[f64; 6]; 10] = [
        // value, a, b, x0, y0, phi (degrees)
        [1.0, 0.69, 0.92, 0.0, 0.0, 0.0],
        [-0.8, 0.6624, 0.874, 0.0, -0.0184, 0.0],
        [-0.2, 0.11, 0.31, 0.22, 0.0, -18.0],
        [-0.2, 0.16, 0.41, -0.22, 0.0, 18.0],
        [0.1, 0.21, 0.25, 0.0, 0.35, 0.0],
        [0.1, 0.046, 0.046, 0.0, 0.1, 0.0],
        [0.1, 0.046, 0.046, 0.0, -0.1, 0.0],
        [0.1, 0.046, 0.023, -0.08, -0.605, 0.0],
        [0.1, 0.023, 0.023, 0.0, -0.606, 0.0],
        [0.1, 0.023, 0.046, 0.06, -0.605, 0.0],
    ];
    let sub = 4;
    let mut img = vec![0.0; size * size];
    for r in 0..size {
        for c in 0..size {
            let mut acc = 0.0;
            for sr in 0..sub {
                for sc in 0..sub {
                    let x = ((c * sub + sc) as f64 + 0.5) / (size * sub) as f64 * 2.0 - 1.0;
                    let y = 1.0 - ((r * sub + sr) as f64 + 0.5) / (size * sub) as f64 * 2.0;
                    for [v, a, b, x0, y0, phi] in E {
                        let (s, co) = phi.to_radians().sin_cos();
                        let (dx, dy) = (x - x0, y - y0);
                        let (u, w) = (dx * co + dy * s, -dx * s + dy * co);
                        if (u / a).powi(2) + (w / b).powi(2) <= 1.0 {
                            acc += v;
                        }
                    }
                }
            }
            img[r * size + c] = acc / (sub * sub) as f64;
        }
    }
    img
}

pub fn round_trip(image: &[f64], size: usize, thetas: &[f64], o: &IradonOptions) -> Vec<f64> {
    let (sino, n) = radon(image, size, thetas, o.circle).unwrap();
    iradon(&sino, n, thetas, o).unwrap().0
}
