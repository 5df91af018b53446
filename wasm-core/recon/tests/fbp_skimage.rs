//! Direct agreement with scikit-image: reference outputs of its radon and
//! iradon, written by tests/fixtures/skimage/generate.py, must be matched to
//! 1e-6 of their largest magnitude.

use recon::radon::{iradon, radon, FbpPlan, Filter, Interpolation, IradonOptions};
use std::collections::HashMap;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/skimage")
}

fn load(name: &str) -> Vec<f64> {
    let bytes = std::fs::read(dir().join(format!("{name}.f64"))).expect("fixture file");
    bytes.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().unwrap())).collect()
}

fn cases() -> Vec<HashMap<String, String>> {
    let text = std::fs::read_to_string(dir().join("cases.txt")).expect("cases.txt");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .filter_map(|kv| kv.split_once('='))
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect()
        })
        .collect()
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
