//! The WebAssembly boundary, run in Node by wasm-bindgen-test-runner
//! (scripts/test.mjs): typed arrays and plain objects in and out, errors as
//! structured values, and one whole reconstruction through the exported API.
#![cfg(target_arch = "wasm32")]

use serde::Serialize;
use serde_json::{json, Value};
use tomolimb_bindings::*;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

/// A JavaScript object, as the TypeScript side would pass it.
fn js(v: Value) -> JsValue {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).expect("to js")
}

/// A value the core returned or threw, back as JSON for asserting.
fn back(v: JsValue) -> Value {
    serde_wasm_bindgen::from_value(v).expect("from js")
}

/// The error a call threw, checked field by field: its kind, the setting
/// (by key) or photo it names, and that the sentence is there.
fn assert_error(e: JsValue, kind: &str, setting: Option<&str>, photo: Option<&str>) -> Value {
    let e = back(e);
    assert_eq!(e["kind"], kind, "{e}");
    assert_eq!(e["setting"].as_str(), setting, "{e}");
    assert_eq!(e["photo"].as_str(), photo, "{e}");
    assert!(e["message"].as_str().is_some_and(|m| !m.is_empty()), "{e}");
    e
}

fn plan() -> JsValue {
    js(json!({ "factor": 1, "exact_width": null }))
}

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
    // A sinogram whose columns do not match the angles is refused, naming
    // the argument; so are an unknown filter, interpolation and a NaN angle.
    let e = assert_error(
        iradon(&sino, n, &thetas[..10], "ramp", "linear", true, 0).expect_err("10 angles"),
        "usage",
        Some("thetas"),
        None,
    );
    assert!(e["message"].as_str().expect("message").contains("do not match the sinogram"), "{e}");
    let e = assert_error(
        iradon(&sino, n, &thetas, "sharpen", "linear", true, 0).expect_err("no such filter"),
        "usage",
        Some("filter"),
        None,
    );
    assert!(e["message"].as_str().expect("message").contains("sharpen"), "{e}");
    assert_error(
        iradon(&sino, n, &thetas, "ramp", "spline", true, 0).expect_err("spline"),
        "usage",
        Some("interpolation"),
        None,
    );
    let mut nan = thetas.clone();
    nan[3] = f64::NAN;
    assert_error(radon(&img, n, &nan, true).expect_err("NaN angle"), "usage", Some("thetas"), None);
    assert_error(
        iradon_stack(&[0.0; 5], 2, n, &thetas, "ramp", "linear", true, 0).expect_err("short stack"),
        "usage",
        Some("sinograms"),
        None,
    );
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
    let e = back(probe_photo(b"not a photo", "notes.txt").expect_err("not a photo"));
    assert_eq!(
        e,
        json!({
            "kind": "input",
            "setting": null,
            "photo": "notes.txt",
            "message": "is not a JPEG or PNG image",
            // The same sentence as a message key, for the app to translate.
            "key": "core.error.not_an_image",
            "values": {}
        })
    );
    // A photo with nothing on it decodes, and its segmentation's error is
    // kept (the first pass expects failures on a coloured background).
    let dark = png_of(64, 64, |_, _| 12);
    let p = prepare_photo(&dark, "dark.png", plan(), "auto", false).expect("decodes");
    let e = assert_error(p.error(), "input", None, Some("dark.png"));
    assert!(e["message"].as_str().expect("message").starts_with("no object found"), "{e}");
    assert_error(p.silhouette().expect_err("no silhouette"), "input", None, Some("dark.png"));
    // A bad threshold is the setting's error.
    assert_error(
        prepare_photo(&dark, "dark.png", plan(), "bright", false).err().expect("bad threshold"),
        "usage",
        Some("threshold"),
        None,
    );
    let e = assert_error(
        segment_grey(&[0; 10], 4, 4, "preview.png", "auto").err().expect("wrong size"),
        "input",
        None,
        Some("preview.png"),
    );
    assert!(e["message"].as_str().expect("message").contains("4 x 4"), "{e}");
}

#[wasm_bindgen_test]
fn errors_name_the_setting_by_its_key() {
    let e = back(check_settings(js(json!({ "distance_mm": -700 }))).expect_err("negative distance"));
    assert_eq!(e["kind"], "usage");
    assert_eq!(e["setting"], "distance_mm");
    assert_eq!(e["photo"], Value::Null);
    assert!(e["message"].as_str().expect("message").starts_with("must be a positive distance"), "{e}");
    // A misspelt setting is a usage error of the settings as a whole (no
    // key of ours to name), its sentence naming the stranger.
    let e =
        assert_error(check_settings(js(json!({ "colour": "red" }))).expect_err("unknown setting"), "usage", None, None);
    assert!(e["message"].as_str().expect("message").contains("colour"), "{e}");
    assert_error(
        check_settings(js(json!({ "levels_mm": [20, -5] }))).expect_err("negative level"),
        "usage",
        Some("levels_mm"),
        None,
    );
    assert_error(
        check_settings(js(json!({ "threshold": "bright" }))).expect_err("bad threshold"),
        "usage",
        Some("threshold"),
        None,
    );
    assert!(check_settings(js(json!({ "distance_mm": 700, "levels_mm": [20, 40] }))).is_ok());
    // The photo set: too few is an input error about no single photo.
    let e = back(check_photo_count(3).expect_err("too few"));
    assert_eq!((e["kind"].as_str(), e["photo"].is_null(), e["setting"].is_null()), (Some("input"), true, true));
    assert!(e["message"].as_str().expect("message").starts_with("only 3 photos were given"), "{e}");
    assert!(check_photo_count(8).is_ok());
    let a = js(json!({ "format": "jpeg", "width": 640, "height": 480, "orientation": 1, "focal_35mm": 28 }));
    let b = js(json!({ "format": "jpeg", "width": 480, "height": 640, "orientation": 6, "focal_35mm": 28 }));
    assert_error(check_same_size("a.jpg", a.clone(), "b.jpg", b).expect_err("rotated"), "input", None, Some("b.jpg"));
    assert!(check_same_size("a.jpg", a.clone(), "c.jpg", a.clone()).is_ok());
    // The CIPA 43.27 mm diagonal, from the core.
    let f = exif_focal_px(a).expect("focal").expect("has EXIF");
    assert!((f - 28.0 / 43.266_615_305_567_87 * 800.0).abs() < 1e-9, "{f}");
    // A value the TypeScript side built wrongly is an internal error.
    assert_error(
        plan_decode(js(json!({ "width": "wide" })), js(json!({}))).expect_err("bad info"),
        "internal",
        None,
        None,
    );
    // Parts that do not fit are internal errors too (the TypeScript side made them).
    assert_error(
        learn_background(&[0; 10], 2, 2, 1, vec!["a.jpg".into()]).err().expect("bad thumbs"),
        "internal",
        None,
        None,
    );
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
    let mut job = Job::new();
    for k in 0..12 {
        let p = prepare_photo(&png, &format!("view_{k:02}.png"), plan(), "auto", false).expect("prepare");
        job.add_silhouette(p.silhouette().expect("meta"), p.mask().expect("mask"), p.sdf().expect("sdf")).expect("add");
    }
    // 140 px tall = 140 mm: 1 mm per pixel.
    let settings_again = || js(json!({ "reference_height_mm": 140, "views": 12, "levels_mm": [70], "voxel_mm": 1 }));
    let settings = settings_again();
    let rec = job.reconstruct(info.clone(), plan(), settings).expect("reconstruct");
    let report = back(rec.report().expect("report"));
    let volume = report["volume_ml"].as_f64().expect("volume") * 1000.0;
    let want = 12.0 * r_px * r_px * 15f64.to_radians().tan() * 140.0;
    assert!(((volume - want) / want).abs() < 0.03, "volume {volume} vs {want}");
    assert_eq!(rec.positions().len() % 3, 0);
    assert_eq!(rec.indices().len() % 3, 0);
    let stl = rec.stl();
    assert_eq!(stl.len(), 84 + 50 * (rec.indices().len() / 3));
    // None crosses as null, as in report.json.
    assert_eq!(report["camera"]["distance_mm"], Value::Null);
    let grid = back(rec.slice_grid().expect("grid"));
    assert_eq!(rec.slice(0).len() as u64, grid["nx"].as_u64().expect("nx") * grid["nz"].as_u64().expect("nz"));
    // Measured again from a reference level, without building again: the
    // levels from it towards the distal end (the top of a prism is as
    // narrow as its base: the top, by default), the length and volumes.
    let mut rec = rec;
    rec.remeasure(js(json!({ "reference_height_mm": 140, "views": 12, "voxel_mm": 1, "reference_mm": 20, "distal_end": "top", "side": "right" })))
        .expect("remeasure");
    let report = back(rec.report().expect("report"));
    assert_eq!((report["reference_mm"].as_f64(), report["distal_end"].as_str()), (Some(20.0), Some("top")));
    let length = report["length_mm"].as_f64().expect("length");
    assert!((length - (report["height_mm"].as_f64().expect("height") - 20.0)).abs() < 1e-9);
    assert_eq!(report["levels"][0]["below_reference_mm"].as_f64(), Some(0.0));
    assert!(report["levels"][0]["tape_circumference_mm"].as_f64().is_some());
    // A reference above the model is a usage error naming the setting.
    assert_error(
        rec.remeasure(js(json!({ "reference_mm": 500 }))).err().expect("too high"),
        "usage",
        Some("reference_mm"),
        None,
    );
    // As AOP and back.
    let aop = rec.aop(js(json!({ "side": "right", "aop_spokes": 120 }))).expect("aop");
    assert!(aop.starts_with("AAOP1\r\n"), "{aop}");
    assert!(aop.contains("\r\nRIGHT\r\n0\r\n120\r\n3\r\n"), "{aop}");
    let back_in = read_aop(aop.as_bytes(), "model.aop").expect("read back");
    assert!(back_in.closed());
    assert!(((back_in.volume_ml() * 1000.0 - want) / want).abs() < 0.05, "{} ml", back_in.volume_ml());
    // A file's error names the file (as a photo's does).
    assert_error(read_aop(b"AAOP2\n", "bad.aop").err().expect("bad aop"), "input", None, Some("bad.aop"));
    // Compared with itself: nothing changed.
    let cmp: Value =
        serde_json::from_str(&compare_models(&stl, "a.stl", &stl, "b.stl", None).expect("compare")).expect("json");
    assert_eq!(cmp["volume_change_ml"].as_f64(), Some(0.0));
    assert_error(
        compare_models(&stl, "a.stl", b"nothing", "b.stl", None).err().expect("bad stl"),
        "input",
        None,
        Some("b.stl"),
    );
    // Parameter errors are marked as usage errors, by the setting's key.
    assert_error(
        job.reconstruct(info.clone(), plan(), js(json!({ "reference_height_mm": -1 }))).err().expect("bad height"),
        "usage",
        Some("reference_height_mm"),
        None,
    );
    // Too few silhouettes: the photo set's error, naming no single photo.
    let mut short = Job::new();
    let p = prepare_photo(&png, "view_00.png", plan(), "auto", false).expect("prepare");
    short.add_silhouette(p.silhouette().expect("meta"), p.mask().expect("mask"), p.sdf().expect("sdf")).expect("add");
    assert_error(short.reconstruct(info, plan(), settings_again()).err().expect("one photo"), "input", None, None);
}
