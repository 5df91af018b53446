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
