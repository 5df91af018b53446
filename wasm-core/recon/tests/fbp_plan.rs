//! FbpPlan (f32, reusable) and the library's per-call CallPlan (f64)
//! against the f64 reference iradon, and the API's handling of bad input:
//! errors, never panics.

mod fbp_common;
use fbp_common::*;
use recon::radon::{iradon, radon, CallPlan, FbpPlan, Filter, Interpolation, IradonOptions};

fn compare(n: usize, thetas: &[f64], o: &IradonOptions, seed: u64) -> f64 {
    let image = random_circle(n, seed);
    let (sino, n_det) = radon(&image, n, thetas, o.circle).unwrap();
    let (want, size) = iradon(&sino, n_det, thetas, o).unwrap();
    let mut plan = FbpPlan::new(n_det, thetas, o).unwrap();
    assert_eq!(plan.output_size(), size);
    let s32: Vec<f32> = sino.iter().map(|&v| v as f32).collect();
    let mut out = vec![f32::NAN; size * size];
    // Twice: the plan must not carry state from one slice to the next.
    for _ in 0..2 {
        plan.reconstruct(&s32, &mut out).unwrap();
    }
    let d = out.iter().zip(&want).fold(0.0f64, |m, (a, b)| m.max((*a as f64 - b).abs()));
    d / max_abs(&want)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn plan_agrees_with_iradon() {
    let turntable: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
    let odd: Vec<f64> = (0..23).map(|k| k as f64 * 360.0 / 23.0 + 1.5).collect();
    let cases: Vec<(usize, Vec<f64>, IradonOptions)> = vec![
        (41, turntable.clone(), IradonOptions::default()),
        (40, turntable.clone(), IradonOptions::default()),
        (40, turntable.clone(), opts(Filter::Hann, Interpolation::Linear, true, None)),
        (40, turntable.clone(), opts(Filter::Hamming, Interpolation::Linear, true, Some(31))),
        (33, turntable.clone(), opts(Filter::Ramp, Interpolation::Linear, false, None)),
        (32, turntable.clone(), opts(Filter::SheppLogan, Interpolation::Nearest, true, None)),
        (32, linspace180(45), opts(Filter::Cosine, Interpolation::Linear, true, Some(50))),
        (37, odd, opts(Filter::None, Interpolation::Linear, true, None)),
        (30, linspace180(17), opts(Filter::Ramp, Interpolation::Nearest, false, Some(25))),
    ];
    for (k, (n, thetas, o)) in cases.iter().enumerate() {
        let e = compare(*n, thetas, o, 100 + k as u64);
        assert!(e < 1e-4, "case {k} ({n}, {o:?}): relative error {e:e}");
    }
}

/// CallPlan against the reference: the largest difference relative to the
/// largest |reference| value, and whether it ran the fast loop.
fn compare_call(n: usize, thetas: &[f64], o: &IradonOptions, seed: u64) -> (f64, bool) {
    let image = random_circle(n, seed);
    let (sino, n_det) = radon(&image, n, thetas, o.circle).unwrap();
    let (want, size) = iradon(&sino, n_det, thetas, o).unwrap();
    let mut plan = CallPlan::new(n_det, thetas, o).unwrap();
    assert_eq!(plan.output_size(), size);
    let mut out = vec![f64::NAN; size * size];
    for _ in 0..2 {
        plan.reconstruct(&sino, &mut out).unwrap();
    }
    let d = out.iter().zip(&want).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    (d / max_abs(&want), plan.is_fast())
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn call_plan_is_the_reference_to_f64_precision() {
    // The fast loop sums in another order (opposite views first combined),
    // so it is not bit for bit; f64 rounding leaves it within 1e-12.
    let turntable: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
    let odd: Vec<f64> = (0..23).map(|k| k as f64 * 360.0 / 23.0 + 1.5).collect();
    let cases: Vec<(usize, Vec<f64>, IradonOptions, bool)> = vec![
        (309, turntable.clone(), IradonOptions::default(), true),
        (41, turntable.clone(), IradonOptions::default(), true),
        (40, turntable.clone(), IradonOptions::default(), true),
        (40, turntable.clone(), opts(Filter::Hann, Interpolation::Linear, true, None), true),
        (40, turntable.clone(), opts(Filter::Hamming, Interpolation::Linear, true, Some(31)), true),
        (33, turntable.clone(), opts(Filter::Ramp, Interpolation::Linear, false, None), false),
        (32, linspace180(45), opts(Filter::Cosine, Interpolation::Linear, true, Some(50)), false),
        (37, odd, opts(Filter::None, Interpolation::Linear, true, None), true),
        (32, turntable.clone(), opts(Filter::SheppLogan, Interpolation::Nearest, true, None), false),
        (30, linspace180(17), opts(Filter::Ramp, Interpolation::Cubic, false, Some(25)), false),
    ];
    for (k, (n, thetas, o, fast)) in cases.iter().enumerate() {
        let (e, was_fast) = compare_call(*n, thetas, o, 300 + k as u64);
        assert_eq!(was_fast, *fast, "case {k} ({n}, {o:?}): fast loop {was_fast}");
        assert!(e < 1e-12, "case {k} ({n}, {o:?}): relative error {e:e}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_stack_is_each_slice_alone_bit_for_bit() {
    // reconstruct_stack back-projects BATCH slices at a time in the fast
    // mode; a slice must come out the same whether it was in a batch or not
    // (iradonStack splits stacks over workers at any slice).
    let turntable: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
    let cases = [
        (41usize, turntable.clone(), IradonOptions::default()),
        (40, turntable.clone(), opts(Filter::Hann, Interpolation::Linear, true, Some(31))),
        (37, linspace180(23), IradonOptions::default()),
        (32, turntable.clone(), opts(Filter::Ramp, Interpolation::Nearest, true, None)),
    ];
    for (n, thetas, o) in &cases {
        let slices = 2 * recon::radon::BATCH + 3;
        let mut sinos = Vec::new();
        for z in 0..slices {
            let (sino, _) = radon(&random_circle(*n, 500 + z as u64), *n, thetas, true).unwrap();
            sinos.extend(sino.iter().map(|&v| v as f32));
        }
        let mut plan = FbpPlan::new(*n, thetas, o).unwrap();
        let area = plan.output_size() * plan.output_size();
        let mut stack = vec![f32::NAN; slices * area];
        plan.reconstruct_stack(&sinos, &mut stack).unwrap();
        let per = sinos.len() / slices;
        let mut one = vec![f32::NAN; area];
        for z in 0..slices {
            plan.reconstruct(&sinos[z * per..(z + 1) * per], &mut one).unwrap();
            let same = one.iter().zip(&stack[z * area..(z + 1) * area]).all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "n {n}, {o:?}: slice {z} differs from its stack's");
        }
        assert!(plan.reconstruct_stack(&sinos[1..], &mut stack).is_err());
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn parse_names() {
    assert_eq!(Filter::parse("ramp").unwrap(), Filter::Ramp);
    assert_eq!(Filter::parse("shepp-logan").unwrap(), Filter::SheppLogan);
    assert_eq!(Filter::parse("shepp_logan").unwrap(), Filter::SheppLogan);
    assert_eq!(Filter::parse("cosine").unwrap(), Filter::Cosine);
    assert_eq!(Filter::parse("hamming").unwrap(), Filter::Hamming);
    assert_eq!(Filter::parse("hann").unwrap(), Filter::Hann);
    assert_eq!(Filter::parse("none").unwrap(), Filter::None);
    assert!(Filter::parse("gauss").unwrap_err().is_usage());
    assert_eq!(Interpolation::parse("linear").unwrap(), Interpolation::Linear);
    assert_eq!(Interpolation::parse("nearest").unwrap(), Interpolation::Nearest);
    assert_eq!(Interpolation::parse("cubic").unwrap(), Interpolation::Cubic);
    assert!(Interpolation::parse("quintic").unwrap_err().is_usage());
    let d = IradonOptions::default();
    assert_eq!((d.filter, d.interpolation, d.circle, d.output_size), (Filter::Ramp, Interpolation::Linear, true, None));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_input_is_an_error_not_a_panic() {
    let o = IradonOptions::default();
    assert!(radon(&[], 0, &[0.0], true).is_err());
    assert!(radon(&[0.0; 8], 3, &[0.0], true).is_err());
    assert!(radon(&[0.0; 9], 3, &[], true).is_err());
    assert!(radon(&[0.0; 9], 3, &[f64::NAN], true).is_err());
    assert!(iradon(&[], 0, &[0.0], &o).is_err());
    assert!(iradon(&[0.0; 4], 4, &[], &o).is_err());
    assert!(iradon(&[0.0; 5], 4, &[0.0], &o).is_err());
    assert!(iradon(&[0.0; 4], 4, &[f64::INFINITY], &o).is_err());
    assert!(iradon(&[0.0; 4], 4, &[0.0], &IradonOptions { output_size: Some(0), ..o }).is_err());
    assert!(iradon(&[0.0; 4], 4, &[0.0], &IradonOptions { output_size: Some(usize::MAX), ..o }).is_err());
    assert!(iradon(&[0.0; 4], 4, &[0.0], &IradonOptions { circle: false, ..o }).is_ok()); // floor(4/sqrt2) = 2
                                                                                          // Cubic, like scipy's spline, needs 4 detector rows; a single row must
                                                                                          // not reach the spline at all.
    let cubic = IradonOptions { interpolation: Interpolation::Cubic, circle: false, output_size: Some(1), ..o };
    let e = iradon(&[1.0; 3], 3, &[0.0], &cubic).unwrap_err();
    assert!(e.is_usage() && e.to_string().contains("cubic needs at least 4"), "{e}");
    assert!(iradon(&[1.0; 1], 1, &[0.0], &cubic).is_err());
    assert!(iradon(&[1.0; 4], 4, &[0.0], &cubic).is_ok());
    assert!(FbpPlan::new(3, &[0.0], &cubic).is_err());
    assert!(iradon(&[0.0; 1], 1, &[0.0], &IradonOptions { circle: false, ..o }).is_err()); // floor(1/sqrt2) = 0
    assert!(FbpPlan::new(0, &[0.0], &o).is_err());
    let mut plan = FbpPlan::new(4, &[0.0, 90.0], &o).unwrap();
    assert!(plan.reconstruct(&[0.0; 8], &mut [0.0; 15]).is_err());
    assert!(plan.reconstruct(&[0.0; 7], &mut [0.0; 16]).is_err());
    assert!(plan.reconstruct(&[0.0; 8], &mut [0.0; 16]).is_ok());
    // Sizes 1 and 2 work like skimage's.
    for n in [1usize, 2] {
        let (s, nd) = radon(&vec![1.0; n * n], n, &[0.0, 45.0], true).unwrap();
        assert!(iradon(&s, nd, &[0.0, 45.0], &o).is_ok());
    }
}
