//! The WebAssembly boundary, run in Node by wasm-bindgen-test-runner
//! (scripts/test.mjs): typed arrays in and out, errors as values, and one
//! whole reconstruction through the exported API.
#![cfg(target_arch = "wasm32")]

use tomolimb_bindings::*;
use wasm_bindgen_test::wasm_bindgen_test;

fn disk(size: usize, r: f64) -> Vec<f64> {
    let c = (size / 2) as f64;
    (0..size * size)
        .map(|i| {
            let (x, y) = ((i % size) as f64 - c, (i / size) as f64 - c);
            if x * x + y * y <= r * r {
                1.0
            } else {
                0.0
            }
        })
        .collect()
}

#[wasm_bindgen_test]
fn radon_then_iradon_recovers_a_disk() {
    let n = 64;
    let thetas: Vec<f64> = (0..90).map(|k| k as f64 * 2.0).collect();
    let img = disk(n, 20.0);
    let sino = radon(&img, n, &thetas, true).expect("radon");
    assert_eq!(sino.len(), n * thetas.len());
    let rec = iradon(&sino, n, &thetas, "ramp", "linear", true, 0).expect("iradon");
    let centre = rec[(n / 2) * n + n / 2];
    assert!((centre - 1.0).abs() < 0.05, "centre {centre}");
    // A sinogram whose columns do not match the angles is refused.
    assert!(iradon(&sino, n, &thetas[..10], "ramp", "linear", true, 0).is_err());
    assert!(iradon(&sino, n, &thetas, "sharpen", "linear", true, 0).is_err());
}

#[wasm_bindgen_test]
fn otsu_splits_two_levels() {
    let mut g = vec![10u8; 100];
    g.extend(vec![200u8; 50]);
    let t = otsu_threshold(&g);
    assert!((10.0..200.0).contains(&t), "{t}");
}

fn png_of(width: u32, height: u32, f: impl Fn(u32, u32) -> u8) -> Vec<u8> {
    let img = image::GrayImage::from_fn(width, height, |x, y| image::Luma([f(x, y)]));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png).expect("png");
    out
}

#[wasm_bindgen_test]
fn bad_photos_are_plain_errors() {
    assert!(probe_photo(b"not a photo", "notes.txt").is_err());
    let dark = png_of(64, 64, |_, _| 12);
    let plan = r#"{"factor":1,"exact_width":null}"#;
    assert!(prepare_photo(&dark, "dark.png", plan, "auto", false).is_err());
}

#[wasm_bindgen_test]
fn a_whole_reconstruction_through_the_boundary() {
    // An upright cylinder seen by an orthographic camera looks the same in
    // every view: a rectangle. 12 views carve a 12-sided prism around it
    // (6 directions of slabs), of area 12 r^2 tan(15 deg).
    let (w, h, r_px, top, bottom) = (160u32, 200u32, 30.0f64, 40u32, 180u32);
    let png = png_of(w, h, |x, y| {
        let dx = (x as f64 + 0.5 - w as f64 / 2.0).abs();
        if dx < r_px && y >= top && y < bottom {
            200
        } else {
            12
        }
    });
    let info = probe_photo(&png, "view.png").expect("probe");
    let plan = r#"{"factor":1,"exact_width":null}"#;
    let mut job = Job::new();
    for k in 0..12 {
        let p = prepare_photo(&png, &format!("view_{k:02}.png"), plan, "auto", false).expect("prepare");
        let meta: serde_json::Value = serde_json::from_str(&p.meta_json().expect("meta")).expect("json");
        job.add_silhouette(&meta["silhouette"].to_string(), p.mask(), p.sdf()).expect("add");
    }
    // 140 px tall = 140 mm: 1 mm per pixel.
    let settings = r#"{"reference_height_mm":140,"views":12,"levels_mm":[70],"voxel_mm":1}"#;
    let rec = job.reconstruct(&info, plan, settings).expect("reconstruct");
    let report: serde_json::Value = serde_json::from_str(&rec.report_json().expect("report")).expect("json");
    let volume = report["volume_ml"].as_f64().expect("volume") * 1000.0;
    let want = 12.0 * r_px * r_px * 15f64.to_radians().tan() * 140.0;
    assert!(((volume - want) / want).abs() < 0.03, "volume {volume} vs {want}");
    assert_eq!(rec.positions().len() % 3, 0);
    assert_eq!(rec.indices().len() % 3, 0);
    let stl = rec.stl();
    assert_eq!(stl.len(), 84 + 50 * (rec.indices().len() / 3));
    // Parameter errors are marked as usage errors for the command line.
    let bad = job.reconstruct(&info, plan, r#"{"reference_height_mm":-1}"#);
    assert!(bad.is_err());
}
