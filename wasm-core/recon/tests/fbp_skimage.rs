//! Direct agreement with scikit-image: reference outputs of its radon and
//! iradon, written by tests/fixtures/skimage/generate.py, must be matched to
//! 1e-6 of their largest magnitude.

use recon::fbp::{iradon, radon, FbpPlan, Filter, Interpolation, IradonOptions};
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
