//! The tomolimb-render command line: files, truth.json, exit codes.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tomolimb-render"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("render_cli_{}_{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn renders_a_cylinder_set_with_truth_and_natural_order_names() {
    let out = tmp("cyl");
    let o = bin()
        .args(["--shape", "cylinder:r=50,h=300", "--views", "12", "--width", "320", "--height", "240"])
        .args(["--focal-35mm", "28", "--axis-offset-mm", "5", "--tilt-deg", "0.5", "--light", "side", "--noise", "3"])
        .args(["--levels-mm", "50,150,400", "--format", "png", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut names: Vec<String> =
        std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names.len(), 13);
    assert_eq!(names[0], "truth.json");
    assert_eq!(names[1], "view_000.png");
    assert_eq!(names[12], "view_011.png");
    let t = std::fs::read_to_string(out.join("truth.json")).unwrap();
    for key in [
        "\"height_mm\": 300",
        "\"volume_ml\": 2356.19449",
        "\"circumference_mm\": 314.159265",
        "\"views\": 12",
        "\"direction\": \"ccw\"",
        "\"axis_offset_mm\": 5",
        "\"tilt_deg\": 0.5",
        "\"width\": 320",
        "\"exif_focal_35mm\": 28",
    ] {
        assert!(t.contains(key), "truth.json lacks {key}:\n{t}");
    }
    // Level 400 is above the top and left out.
    assert_eq!(t.matches("\"circumference_mm\"").count(), 2);
    let img = image::open(out.join("view_003.png")).unwrap();
    assert_eq!((img.width(), img.height()), (320, 240));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn plain_errors_and_exit_codes() {
    let cases: &[(&[&str], i32, &str)] = &[
        (&["--views", "3"], 2, "--out"),
        (&["--shape", "cube:a=1", "--out", "x"], 2, "unknown shape"),
        (&["--shape", "cylinder:r=50", "--out", "x"], 2, "needs h="),
        (&["--shape", "cylinder:r=-5,h=10", "--out", "x"], 2, "radius"),
        (&["--shape", "cylinder:r=5,h=10", "--views", "ten", "--out", "x"], 2, "--views"),
        (&["--shape", "cylinder:r=5,h=10", "--bogus", "1", "--out", "x"], 2, "--bogus"),
        (&["--shape", "cylinder:r=5,h=10", "--orientation", "3", "--out", "x"], 2, "orientation"),
        (&["--stl", "/nonexistent/limb.stl", "--scale-mm", "381", "--out", "x"], 3, "/nonexistent/limb.stl"),
    ];
    for (args, code, needle) in cases {
        let o = bin().args(*args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(*code), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
        assert!(!err.contains("panicked"));
    }
    // A file that is not an STL is unusable input (3).
    let dir = tmp("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("junk.stl");
    std::fs::write(&f, b"\x00\x01 definitely not a mesh").unwrap();
    let o = bin().arg("--stl").arg(&f).args(["--scale-mm", "1", "--out"]).arg(dir.join("o")).output().unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}

/// truth.json, parsed.
fn truth_of(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("truth.json")).unwrap()).unwrap()
}

const CLINIC: &[&str] = &[
    "--shape",
    "frustum:r0=55,r1=35,h=220,x=10",
    "--width",
    "320",
    "--height",
    "240",
    "--focal-35mm",
    "26.4",
    "--camera-height-mm",
    "240",
    "--pitch-deg",
    "6",
    "--roll-deg",
    "1.5",
    "--k1",
    "-0.04",
    "--k2",
    "0.01",
    "--vignette",
    "0.25",
    "--background",
    "90,110,150",
    "--background-gradient",
    "0.3",
    "--cloth",
    "1",
    "--disc-radius-mm",
    "160",
    "--disc-colour",
    "wood",
    "--disc-marks-deg",
    "10",
    "--light",
    "room",
    "--light-azimuth-deg",
    "40",
    "--light-elevation-deg",
    "50",
    "--light-size-deg",
    "10",
    "--ambient",
    "0.3",
    "--exposure",
    "0.1",
    "--white-balance",
    "0.03",
    "--colour",
    "0.9,0.8,0.7",
    "--noise",
    "2",
    "--blur",
    "0.6",
    "--format",
    "png",
];

#[test]
fn clinic_flags_make_rgb_photos_and_record_everything_in_truth() {
    let out = tmp("clinic");
    let o = bin().args(CLINIC).args(["--views", "6", "--turn-error-deg", "2", "--out"]).arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let t = truth_of(&out);
    let c = &t["calibration"];
    assert_eq!(c["pitch_deg"], 6.0);
    assert_eq!(c["roll_deg"], 1.5);
    assert_eq!((c["k1"].as_f64(), c["k2"].as_f64()), (Some(-0.04), Some(0.01)));
    assert_eq!(c["step_deg"], 60.0);
    assert_eq!(c["turn_error_deg"], 2.0);
    let angles: Vec<f64> = c["angles_deg"].as_array().unwrap().iter().map(|a| a.as_f64().unwrap()).collect();
    assert_eq!(angles.len(), 6);
    for (k, a) in angles.iter().enumerate() {
        assert!((a - 60.0 * k as f64).abs() <= 2.0, "view {k} at {a} degrees");
    }
    // focal_35mm is what was asked; EXIF holds the whole millimetres.
    assert!((c["focal_35mm"].as_f64().unwrap() - 26.4).abs() < 1e-6);
    assert_eq!(c["exif_focal_35mm"], 26);
    let r = &t["render"];
    assert_eq!(r["channels"], 3);
    assert_eq!(r["disc"]["radius_mm"], 160.0);
    assert_eq!(r["disc"]["marks_deg"], 10.0);
    assert_eq!(r["backdrop"]["colour"][2], 150.0);
    assert_eq!(r["shadows"], true);
    assert_eq!(r["light_size_deg"], 10.0);
    assert!((r["light_azimuth_deg"].as_f64().unwrap() - 40.0).abs() < 1e-9);
    let photos = t["photos"].as_array().unwrap();
    assert_eq!(photos.len(), 6);
    assert!(photos.iter().all(|p| (p["exposure_gain"].as_f64().unwrap() - 1.0).abs() <= 0.1));
    // The old fields are all still there.
    for key in ["height_mm", "volume_mm3", "volume_ml", "levels", "files"] {
        assert!(!t[key].is_null(), "{key}");
    }
    for key in [
        "projection",
        "distance_mm",
        "camera_height_mm",
        "focal_px",
        "focal_px_from_exif",
        "views",
        "direction",
        "axis_offset_mm",
        "tilt_deg",
        "width",
        "height",
        "mm_per_px",
    ] {
        assert!(!c[key].is_null(), "calibration.{key}");
    }
    // RGB PNG with its EXIF chunk.
    let png = std::fs::read(out.join("view_002.png")).unwrap();
    assert!(png.windows(4).any(|w| w == b"eXIf"));
    let img = image::load_from_memory(&png).unwrap();
    assert_eq!((img.width(), img.height(), img.color().channel_count()), (320, 240, 3));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn the_angles_in_truth_json_render_the_same_photos() {
    // A hand-turned set, then the same set told its angles from truth.json.
    let (a, b) = (tmp("turn_a"), tmp("turn_b"));
    let o = bin().args(CLINIC).args(["--views", "5", "--turn-error-deg", "2", "--out"]).arg(&a).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let angles: Vec<String> = truth_of(&a)["calibration"]["angles_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| format!("{}", v.as_f64().unwrap()))
        .collect();
    let o = bin().args(CLINIC).args(["--angles-deg", &angles.join(","), "--out"]).arg(&b).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for k in 0..5 {
        let name = format!("view_{k:03}.png");
        assert!(std::fs::read(a.join(&name)).unwrap() == std::fs::read(b.join(&name)).unwrap(), "{name} differs");
    }
    // 16 views 23.5 degrees apart turn 376 degrees in all.
    let c = tmp("turn_c");
    let o = bin()
        .args([
            "--shape",
            "cylinder:r=40,h=100",
            "--width",
            "64",
            "--height",
            "48",
            "--views",
            "16",
            "--step-deg",
            "23.5",
        ])
        .args(["--direction", "cw", "--format", "png", "--out"])
        .arg(&c)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let cal = &truth_of(&c)["calibration"];
    assert_eq!(cal["step_deg"], 23.5);
    assert_eq!(cal["direction"], "cw");
    assert_eq!(cal["angles_deg"][15], -352.5);
    for d in [a, b, c] {
        let _ = std::fs::remove_dir_all(&d);
    }
}

#[test]
fn clinic_flags_refuse_bad_values_in_one_sentence() {
    let base = ["--shape", "cylinder:r=40,h=100", "--width", "64", "--height", "48", "--out", "x"];
    let cases: &[(&[&str], &str)] = &[
        (&["--pitch-deg", "45"], "--pitch-deg"),
        (&["--roll-deg", "x"], "--roll-deg"),
        (&["--k1", "-0.45", "--focal-35mm", "12"], "--k1/--k2"),
        (&["--disc-colour", "wood"], "--disc-radius-mm"),
        (&["--disc-radius-mm", "150", "--disc-colour", "red"], "--disc-colour"),
        (&["--disc-radius-mm", "150", "--disc-marks-deg", "7"], "--disc-marks-deg"),
        (&["--background", "1,2"], "--background"),
        (&["--background", "10,20,300"], "--background"),
        (&["--light-azimuth-deg", "10"], "--light room"),
        (&["--light", "room", "--light-size-deg", "90"], "--light-size-deg"),
        (&["--views", "3", "--angles-deg", "0,10"], "--angles-deg"),
        (&["--angles-deg", "0,10", "--turn-error-deg", "1"], "--angles-deg"),
        (&["--step-deg", "0"], "--step-deg"),
        (&["--shadows", "maybe"], "--shadows"),
        (&["--exposure", "0.9"], "--exposure"),
        (&["--white-balance", "-1"], "--white-balance"),
        (&["--vignette", "1"], "--vignette"),
        (&["--colour", "0.5,0.5"], "--colour"),
        (&["--cloth", "-1"], "--cloth"),
        (&["--orthographic", "--mm-per-px", "1", "--k1", "-0.1"], "--k1"),
    ];
    for (extra, needle) in cases {
        let o = bin().args(base).args(*extra).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
        assert!(!err.contains("panicked"));
    }
}
