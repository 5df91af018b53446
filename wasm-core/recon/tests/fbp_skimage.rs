//! Direct agreement with scikit-image: reference outputs of its radon and
//! iradon, written by tests/fixtures/skimage/generate.py, must be matched to
//! 1e-6 of their largest magnitude.

use recon::radon::{iradon, radon, FbpPlan, Filter, Interpolation, IradonOptions};
use std::collections::HashMap;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// The fixtures, compiled in so the same tests run in WebAssembly (which
/// has no files). `every_fixture_file_is_embedded` keeps the list complete.
macro_rules! fixtures {
    ($($name:literal),* $(,)?) => {
        &[$(($name, include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/skimage/", $name, ".f64")))),*]
    };
}
const FIXTURES: &[(&str, &[u8])] = fixtures![
    "img_32_c",
    "img_32_n",
    "img_33_c",
    "img_33_n",
    "rec_32_c_cosine_linear",
    "rec_32_c_hamming_linear",
    "rec_32_c_hann_cubic",
    "rec_32_c_hann_linear",
    "rec_32_c_hann_nearest",
    "rec_32_c_none_linear",
    "rec_32_c_ramp_cubic",
    "rec_32_c_ramp_linear",
    "rec_32_c_ramp_nearest",
    "rec_32_c_shepp-logan_linear",
    "rec_32_n_cosine_linear",
    "rec_32_n_hamming_linear",
    "rec_32_n_hann_cubic",
    "rec_32_n_hann_linear",
    "rec_32_n_hann_nearest",
    "rec_32_n_none_linear",
    "rec_32_n_ramp_cubic",
    "rec_32_n_ramp_linear",
    "rec_32_n_ramp_nearest",
    "rec_32_n_shepp-logan_linear",
    "rec_33_c_ramp_cubic",
    "rec_33_c_ramp_linear",
    "rec_33_c_ramp_nearest",
    "rec_33_n_ramp_cubic",
    "rec_33_n_ramp_linear",
    "rec_33_n_ramp_nearest",
    "rec_360",
    "rec_cubic_360_0",
    "rec_cubic_360_1",
    "rec_thesis_rows",
    "rec_ties_0",
    "rec_ties_1",
    "sino_32_c",
    "sino_32_n",
    "sino_33_c",
    "sino_33_n",
    "sino_360",
    "sino_cubic_360",
    "sino_ties",
    "theta_32",
    "theta_33",
    "theta_360",
    "theta_ties",
];
const CASES: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/fixtures/skimage/cases.txt"));

fn load(name: &str) -> Vec<f64> {
    let (_, bytes) =
        FIXTURES.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("fixture {name}.f64 is not embedded"));
    bytes.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().unwrap())).collect()
}

fn cases() -> Vec<HashMap<String, String>> {
    CASES
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .filter_map(|kv| kv.split_once('='))
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

/// Every .f64 file generate.py wrote is in FIXTURES (natively: WebAssembly
/// cannot list the folder), so a new case cannot be left out unnoticed.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn every_fixture_file_is_embedded() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/skimage");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .expect("fixture folder")
        .filter_map(|e| e.ok()?.file_name().to_str()?.strip_suffix(".f64").map(str::to_string))
        .collect();
    on_disk.sort();
    let mut embedded: Vec<String> = FIXTURES.iter().map(|(n, _)| n.to_string()).collect();
    embedded.sort();
    assert_eq!(on_disk, embedded);
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Largest |a - b| relative to max |reference|.
fn rel_err(got: &[f64], reference: &[f64]) -> f64 {
    assert_eq!(got.len(), reference.len());
    let d = got.iter().zip(reference).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    d / max_abs(reference)
}

fn options(case: &HashMap<String, String>) -> IradonOptions {
    IradonOptions {
        filter: Filter::parse(&case["filter"]).unwrap(),
        interpolation: Interpolation::parse(&case["interpolation"]).unwrap(),
        circle: case["circle"] == "1",
        output_size: case.get("output_size").map(|s| s.parse().unwrap()),
    }
}

#[test]
fn radon_matches_skimage() {
    let (mut n, mut worst) = (0, 0.0f64);
    for case in cases().iter().filter(|c| c["kind"] == "radon") {
        let size: usize = case["size"].parse().unwrap();
        let (sino, n_det) = radon(&load(&case["input"]), size, &load(&case["theta"]), case["circle"] == "1").unwrap();
        assert_eq!(n_det.to_string(), case["n_out"], "{case:?}");
        let e = rel_err(&sino, &load(&case["output"]));
        assert!(e <= 1e-6, "{}: relative error {e:e}", case["output"]);
        worst = worst.max(e);
        n += 1;
    }
    eprintln!("radon: worst relative error {worst:e} over {n} cases");
    assert_eq!(n, 4);
}

#[test]
fn iradon_matches_skimage() {
    let (mut n, mut worst) = (0, 0.0f64);
    for case in cases().iter().filter(|c| c["kind"] == "iradon") {
        let n_det: usize = case["n_det"].parse().unwrap();
        let (rec, size) = iradon(&load(&case["input"]), n_det, &load(&case["theta"]), &options(case)).unwrap();
        assert_eq!(size.to_string(), case["n_out"], "{case:?}");
        let e = rel_err(&rec, &load(&case["output"]));
        assert!(e <= 1e-6, "{}: relative error {e:e}", case["output"]);
        worst = worst.max(e);
        n += 1;
    }
    eprintln!("iradon: worst relative error {worst:e} over {n} cases");
    assert!(n >= 20, "only {n} iradon cases");
}

/// The f32 plan agrees with skimage too, to f32 precision.
#[test]
fn plan_matches_skimage() {
    let mut worst = 0.0f64;
    for case in cases().iter().filter(|c| c["kind"] == "iradon") {
        let n_det: usize = case["n_det"].parse().unwrap();
        let mut plan = FbpPlan::new(n_det, &load(&case["theta"]), &options(case)).unwrap();
        let sino: Vec<f32> = load(&case["input"]).iter().map(|&v| v as f32).collect();
        let size = plan.output_size();
        let mut out = vec![0.0f32; size * size];
        plan.reconstruct(&sino, &mut out).unwrap();
        let got: Vec<f64> = out.iter().map(|&v| v as f64).collect();
        let e = rel_err(&got, &load(&case["output"]));
        assert!(e <= 1e-4, "{}: relative error {e:e}", case["output"]);
        worst = worst.max(e);
    }
    eprintln!("plan: worst relative error {worst:e}");
}

/// The thesis geometry (309 detectors, 36 views over 360 degrees, binary
/// silhouettes): f64 iradon and the f32 plan against skimage's output rows.
#[test]
fn thesis_slice_matches_skimage() {
    let case = cases().into_iter().find(|c| c["kind"] == "thesis").expect("thesis case");
    let (n_det, views, z, slices): (usize, usize, f64, f64) = (
        case["n_det"].parse().unwrap(),
        case["views"].parse().unwrap(),
        case["z"].parse().unwrap(),
        case["slices"].parse().unwrap(),
    );
    let step: usize = case["row_step"].parse().unwrap();
    let r = 40.0 + 60.0 * (z / slices);
    let thetas: Vec<f64> = (0..views).map(|k| k as f64 * 10.0).collect();
    let mut sino = vec![0.0; n_det * views];
    for (k, th) in thetas.iter().enumerate() {
        let th = th.to_radians();
        let p = 18.0 * th.cos() + -11.0 * th.sin() + (n_det / 2) as f64;
        for d in 0..n_det {
            if (d as f64 - p).abs() <= r {
                sino[d * views + k] = 1.0;
            }
        }
    }
    let want = load(&case["output"]);
    let rows = |img: &[f64]| -> Vec<f64> { img.chunks_exact(n_det).step_by(step).flatten().copied().collect() };
    let (rec, size) = iradon(&sino, n_det, &thetas, &IradonOptions::default()).unwrap();
    assert_eq!(size, n_det);
    let e = rel_err(&rows(&rec), &want);
    assert!(e <= 1e-6, "iradon: relative error {e:e}");
    let mut plan = FbpPlan::new(n_det, &thetas, &IradonOptions::default()).unwrap();
    let mut out = vec![0.0f32; size * size];
    plan.reconstruct(&sino.iter().map(|&v| v as f32).collect::<Vec<_>>(), &mut out).unwrap();
    let e32 = rel_err(&rows(&out.iter().map(|&v| v as f64).collect::<Vec<_>>()), &want);
    eprintln!("thesis slice: iradon {e:e}, plan {e32:e}");
    assert!(e32 <= 1e-4, "plan: relative error {e32:e}");
}
