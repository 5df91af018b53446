//! otsu_threshold against scikit-image 0.26's threshold_otsu: exact equality
//! on the fixture written by tests/fixtures/segment/gen_otsu.py, plus the
//! properties of skimage's own tests (filters/tests/test_thresholding.py).

use recon::segment::{histogram, otsu_threshold, otsu_threshold_counts};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

struct Case {
    name: String,
    expected: f64,
    counts: [u64; 256],
    pixels: Option<Vec<u8>>,
}

fn cases() -> Vec<Case> {
    // Compiled in, so the same test runs in WebAssembly (which has no files).
    let text = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/segment/otsu_cases.txt"));
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let mut it = line.split_whitespace();
        let name = it.next().unwrap().to_string();
        let expected: f64 = it.next().unwrap().parse().unwrap();
        match it.next().unwrap() {
            "pixels" => {
                let w: usize = it.next().unwrap().parse().unwrap();
                let h: usize = it.next().unwrap().parse().unwrap();
                let px: Vec<u8> = it.map(|v| v.parse().unwrap()).collect();
                assert_eq!(px.len(), w * h, "{name}");
                out.push(Case { name, expected, counts: histogram(&px), pixels: Some(px) });
            }
            "hist" => {
                let c: Vec<u64> = it.map(|v| v.parse().unwrap()).collect();
                let mut counts = [0u64; 256];
                counts.copy_from_slice(&c);
                out.push(Case { name, expected, counts, pixels: None });
            }
            k => panic!("unknown kind {k}"),
        }
    }
    out
}

/// Some arrangement of the pixels of a histogram (Otsu sees only counts).
fn expand(counts: &[u64; 256]) -> Vec<u8> {
    let mut v = Vec::with_capacity(counts.iter().sum::<u64>() as usize);
    // Interleave levels so the image is not sorted (first pixel matters for
    // the constant-image shortcut only).
    for (g, &c) in counts.iter().enumerate().rev() {
        v.extend(std::iter::repeat_n(g as u8, c as usize));
    }
    v
}

#[test]
fn otsu_equals_skimage_on_fixture() {
    let cases = cases();
    assert!(cases.len() >= 20);
    for c in &cases {
        assert_eq!(otsu_threshold_counts(&c.counts), c.expected, "{} (histogram)", c.name);
        let px = match &c.pixels {
            Some(p) => p.clone(),
            None if c.counts.iter().sum::<u64>() <= 4_000_000 => expand(&c.counts),
            None => continue,
        };
        assert_eq!(otsu_threshold(&px), c.expected, "{} (pixels)", c.name);
    }
}

#[test]
fn float32_semantics_decide_ties_as_skimage() {
    // These histograms tie in exact arithmetic; skimage's float32 weights
    // pick the fixture's value. The float64 answer would differ.
    let cases = cases();
    let ties: Vec<_> = cases.iter().filter(|c| c.name.starts_with("float32_tie")).collect();
    assert_eq!(ties.len(), 3);
    for c in ties {
        assert_eq!(otsu_threshold_counts(&c.counts), c.expected, "{}", c.name);
    }
}

fn case(name: &str) -> Case {
    cases().into_iter().find(|c| c.name == name).unwrap()
}

#[test]
fn skimage_test_properties() {
    // test_otsu_camera_image / _histogram / _counts: 101 < t < 103.
    let t = otsu_threshold_counts(&case("camera").counts);
    assert!(101.0 < t && t < 103.0, "camera {t}");
    // test_otsu_coins_image: 106 < t < 108.
    let t = otsu_threshold_counts(&case("coins").counts);
    assert!(106.0 < t && t < 108.0, "coins {t}");
    // test_otsu_astro_image (RGB flattened): 109 < t < 111.
    let t = otsu_threshold_counts(&case("astronaut_rgb_flat").counts);
    assert!(109.0 < t && t < 111.0, "astronaut {t}");
    // TestSimpleImage.test_otsu: == 2.
    let simple: [u8; 25] = [0, 0, 1, 3, 5, 0, 1, 4, 3, 4, 1, 2, 5, 4, 1, 2, 4, 5, 2, 1, 4, 5, 1, 0, 0];
    assert_eq!(otsu_threshold(&simple), 2.0);
    // test_otsu_one_color_image: == 1 (a constant image returns its value).
    assert_eq!(otsu_threshold(&[1u8; 100]), 1.0);
    assert_eq!(otsu_threshold(&[0u8; 7]), 0.0);
    assert_eq!(otsu_threshold(&[255u8; 7]), 255.0);
    // test_otsu_zero_count_histogram (#5497): image and histogram agree.
    let x = [1u8, 2];
    assert_eq!(otsu_threshold(&x), otsu_threshold_counts(&histogram(&x)));
    assert_eq!(otsu_threshold(&x), 1.0);
}

#[test]
fn otsu_basic_properties() {
    // Two well separated values: the threshold is the lower one (grey > t
    // is the bright class).
    assert_eq!(otsu_threshold(&[20, 20, 200, 200, 20]), 20.0);
    // Invariant to pixel order.
    let mut v: Vec<u8> = (0..1000u32).map(|i| ((i * 7919) % 256) as u8).collect();
    let t = otsu_threshold(&v);
    v.reverse();
    assert_eq!(otsu_threshold(&v), t);
    // Shifting the image shifts the threshold.
    let a: Vec<u8> = case("bimodal").pixels.unwrap();
    let ta = otsu_threshold(&a);
    let lo = *a.iter().min().unwrap();
    let shifted: Vec<u8> = a.iter().map(|&g| g - lo).collect();
    assert_eq!(otsu_threshold(&shifted), ta - lo as f64);
    assert_eq!(otsu_threshold(&[]), 0.0);
}
