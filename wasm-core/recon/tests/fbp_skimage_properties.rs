//! The properties scikit-image's test_radon_transform.py checks, with its
//! tolerances, run against our radon and iradon.

mod fbp_common;
use fbp_common::*;
use recon::radon::{iradon, radon, FbpPlan, Filter, Interpolation, IradonOptions};

const FILTERS: [Filter; 5] = [Filter::Ramp, Filter::SheppLogan, Filter::Cosine, Filter::Hamming, Filter::Hann];

/// test_iradon_bias_circular_phantom: a uniform disk has |mean error| < 5e-5.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn uniform_disk_has_small_bias() {
    let n = 128;
    let image: Vec<f64> = (0..n * n)
        .map(|p| {
            let x = (p % n) as f64 - n as f64 / 2.0 + 0.5;
            let y = (p / n) as f64 - n as f64 / 2.0 + 0.5;
            f64::from(x * x + y * y <= (n as f64 / 4.0).powi(2))
        })
        .collect();
    let thetas = linspace180(n);
    let (sino, n_det) = radon(&image, n, &thetas, true).unwrap();
    let (rec, _) = iradon(&sino, n_det, &thetas, &IradonOptions::default()).unwrap();
    let err: Vec<f64> = rec.iter().zip(&image).map(|(a, b)| a - b).collect();
    assert!(mean(&err).abs() < 5e-5, "bias {}", mean(&err));
    // The f32 plan keeps the bias small too.
    let mut plan = FbpPlan::new(n_det, &thetas, &IradonOptions::default()).unwrap();
    let mut out = vec![0.0f32; n * n];
    plan.reconstruct(&sino.iter().map(|&v| v as f32).collect::<Vec<_>>(), &mut out).unwrap();
    let bias = out.iter().zip(&image).map(|(a, b)| *a as f64 - b).sum::<f64>() / (n * n) as f64;
    assert!(bias.abs() < 5e-5, "plan bias {bias}");
}

/// test_radon_center: a single centre pixel projects to the same detector at every angle.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn radon_of_centre_pixel_is_a_straight_line() {
    for n in [16, 17] {
        for circle in [false, true] {
            let mut image = vec![0.0; n * n];
            image[(n / 2) * n + n / 2] = 1.0;
            let thetas = linspace180(n);
            let (sino, n_det) = radon(&image, n, &thetas, circle).unwrap();
            let argmax = |a: usize| (0..n_det).fold(0, |b, d| if sino[d * n + a] > sino[b * n + a] { d } else { b });
            let first = argmax(0);
            for a in 1..thetas.len() {
                assert_eq!(argmax(a), first, "n {n} circle {circle} angle {a}");
            }
        }
    }
}

/// test_iradon_center: a single projection at theta and at theta + 180 reconstruct alike.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn opposite_angles_reconstruct_alike() {
    for n in [16, 17] {
        for theta in [0.0, 90.0] {
            for circle in [false, true] {
                let n_det = if circle { n } else { (std::f64::consts::SQRT_2 * n as f64).ceil() as usize };
                let mut sino = vec![0.0; n_det];
                sino[n_det / 2] = 1.0;
                let o = IradonOptions { circle, ..Default::default() };
                let (a, _) = iradon(&sino, n_det, &[theta], &o).unwrap();
                let (b, _) = iradon(&sino, n_det, &[theta + 180.0], &o).unwrap();
                for (x, y) in a.iter().zip(&b) {
                    assert!((x - y).abs() <= 1e-8 + 1e-5 * y.abs(), "n {n} theta {theta} circle {circle}");
                }
            }
        }
    }
}

/// test_radon_iradon: the Shepp-Logan phantom (100 px) round trip, mean
/// error below 0.025 (ramp, shepp-logan; 0.03 with nearest) or 0.05.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn shepp_logan_error_per_filter() {
    let n = 100;
    let image = shepp_logan(n);
    let thetas: Vec<f64> = (0..180).map(f64::from).collect();
    for filter in FILTERS {
        for interpolation in [Interpolation::Linear, Interpolation::Nearest] {
            let rec = round_trip(&image, n, &thetas, &opts(filter, interpolation, false, None));
            assert_eq!(rec.len(), n * n);
            let delta = mean(&rec.iter().zip(&image).map(|(a, b)| (a - b).abs()).collect::<Vec<_>>());
            let allowed = match (filter, interpolation) {
                (Filter::Ramp | Filter::SheppLogan, Interpolation::Nearest) => 0.03,
                (Filter::Ramp | Filter::SheppLogan, _) => 0.025,
                _ => 0.05,
            };
            eprintln!("{filter:?} {interpolation:?}: mean error {delta:.4} (allowed {allowed})");
            assert!(delta < allowed, "{filter:?} {interpolation:?}: {delta}");
        }
    }
}

fn rescale(v: &[f64]) -> Vec<f64> {
    let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    v.iter().map(|x| (x - lo) / (hi - lo)).collect()
}

/// test_iradon_angles: 200 angles give mean error < 0.03; 80 give more error;
/// every projection carries the same mass (rtol 1%).
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn more_angles_give_less_error() {
    let n = 100;
    // np.tri(n) + np.tri(n)[::-1]
    let image: Vec<f64> = (0..n * n)
        .map(|p| {
            let (r, c) = (p / n, p % n);
            f64::from(c <= r) + f64::from(c <= n - 1 - r)
        })
        .collect();
    let o = opts(Filter::Ramp, Interpolation::Linear, false, None);
    let err_for = |k: usize| {
        let thetas = linspace180(k);
        let (sino, n_det) = radon(&image, n, &thetas, false).unwrap();
        let masses: Vec<f64> = (0..k).map(|a| (0..n_det).map(|d| sino[d * k + a]).sum()).collect();
        for m in &masses {
            assert!((m - masses[0]).abs() <= 0.01 * masses[0].abs(), "mass {m} vs {}", masses[0]);
        }
        let rec = iradon(&sino, n_det, &thetas, &o).unwrap().0;
        let (a, b) = (rescale(&image), rescale(&rec));
        mean(&a.iter().zip(&b).map(|(x, y)| (x - y).abs()).collect::<Vec<_>>())
    };
    let (d200, d80) = (err_for(200), err_for(80));
    assert!(d200 < 0.03, "{d200}");
    assert!(d80 > d200, "{d80} <= {d200}");
}

/// test_radon_iradon_minimal: a single pixel near the centre of 3..5 px images
/// reconstructs with its maximum in place.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn tiny_images_round_trip() {
    let thetas: Vec<f64> = (0..180).map(f64::from).collect();
    let o = opts(Filter::Ramp, Interpolation::Linear, false, None);
    for n in [3usize, 4, 5] {
        for dr in [-1isize, 0, 1] {
            for dc in [-1isize, 0, 1] {
                let p = ((n / 2) as isize + dr) as usize * n + ((n / 2) as isize + dc) as usize;
                let mut image = vec![0.0; n * n];
                image[p] = 1.0;
                let (sino, n_det) = radon(&image, n, &thetas, false).unwrap();
                let (rec, size) = iradon(&sino, n_det, &thetas, &o).unwrap();
                assert_eq!(size, n);
                let argmax = (0..rec.len()).fold(0, |b, i| if rec[i] > rec[b] { i } else { b });
                assert_eq!(argmax, p, "n {n} pixel {p}");
            }
        }
    }
}

/// test_reconstruct_with_wrong_angles: a mismatched number of angles is an error.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn mismatched_angles_rejected() {
    let (p, n) = radon(&[0.0; 9], 3, &[0.0, 1.0, 2.0], false).unwrap();
    let o = opts(Filter::Ramp, Interpolation::Linear, false, None);
    assert!(iradon(&p, n, &[0.0, 1.0, 2.0], &o).is_ok());
    let e = iradon(&p, n, &[0.0, 1.0, 2.0, 3.0], &IradonOptions::default()).unwrap_err();
    assert!(e.is_usage());
    assert!(e.to_string().contains("angles"), "{e}");
    let mut plan = FbpPlan::new(n, &[0.0, 1.0, 2.0, 3.0], &o).unwrap();
    let mut out = vec![0.0; plan.output_size().pow(2)];
    let p32: Vec<f32> = p.iter().map(|&v| v as f32).collect();
    assert!(plan.reconstruct(&p32, &mut out).unwrap_err().is_usage());
}

/// test_radon_circle: a circularly symmetric image has angle-independent
/// projections (std < 1e-2); random data inside the circle keeps its mass
/// per projection (relative error < 3.2e-3).
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn radon_circle_properties() {
    let n = 61;
    let c = (n / 2) as f64;
    let radius = c;
    let cone: Vec<f64> = (0..n * n)
        .map(|p| (radius - (((p / n) as f64 - c).powi(2) + ((p % n) as f64 - c).powi(2)).sqrt()).max(0.0))
        .collect();
    let cone: Vec<f64> = rescale(&cone);
    let thetas = linspace180(n);
    let (sino, n_det) = radon(&cone, n, &thetas, true).unwrap();
    for d in 0..n_det {
        let row = &sino[d * n..(d + 1) * n];
        let m = mean(row);
        let sd = (row.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n as f64).sqrt();
        assert!(sd < 1e-2, "detector {d}: std {sd}");
    }
    let (sino, n_det) = radon(&random_circle(n, 98312871), n, &thetas, true).unwrap();
    let mass: Vec<f64> = (0..n).map(|a| (0..n_det).map(|d| sino[d * n + a]).sum()).collect();
    let avg = mean(&mass);
    for m in mass {
        assert!((m - avg).abs() / avg < 3.2e-3);
    }
}

/// test_sinogram_circle_to_square: the circle sinogram, padded to the
/// diagonal as iradon pads it, peaks where the full-square sinogram peaks.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn circle_sinogram_pads_to_square_sinogram() {
    for n in [50usize, 51] {
        let image = random_circle(n, 7 + n as u64);
        let thetas = linspace180(n);
        let (circ, _) = radon(&image, n, &thetas, true).unwrap();
        let (square, n_sq) = radon(&image, n, &thetas, false).unwrap();
        let before = n_sq / 2 - n / 2;
        let argmax = |v: &[f64]| (0..v.len()).fold(0, |b, i| if v[i] > v[b] { i } else { b });
        let (sa, ca) = (argmax(&square), argmax(&circ));
        assert_eq!((sa / n, sa % n), (ca / n + before, ca % n), "n {n}");
    }
}

/// test_radon_iradon_circle, with an assertion (skimage's discards its
/// allclose): circle=False and circle=True agree inside the circle. Bound
/// measured on skimage itself for this case: 3.3e-3 of a ~1 signal.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn circle_true_and_false_agree() {
    let n = 61;
    let radius = (n / 2) as isize;
    let image = random_circle(n, 98312871);
    let thetas = linspace180(n);
    for interpolation in [Interpolation::Nearest, Interpolation::Linear] {
        for output_size in [None, Some(79), Some(97)] {
            let rect = round_trip(&image, n, &thetas, &opts(Filter::Ramp, interpolation, false, output_size));
            let circ = round_trip(&image, n, &thetas, &opts(Filter::Ramp, interpolation, true, output_size));
            let w = (circ.len() as f64).sqrt() as usize;
            let wr = (rect.len() as f64).sqrt() as usize;
            let excess = (wr - w).div_ceil(2);
            let mut worst = 0.0f64;
            for i in 0..w {
                for j in 0..w {
                    let (x, y) = (i as isize - (w / 2) as isize, j as isize - (w / 2) as isize);
                    if x * x + y * y <= radius * radius {
                        worst = worst.max((rect[(i + excess) * wr + j + excess] - circ[i * w + j]).abs());
                    }
                }
            }
            assert!(worst < 5e-3, "{interpolation:?} {output_size:?}: {worst}");
        }
    }
}
