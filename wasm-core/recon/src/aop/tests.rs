use super::*;
use crate::grid::Mesh;
use crate::measure;
use crate::settings::DistalEnd;
use crate::test_shapes::{tube, tube_at};
use std::f64::consts::{PI, TAU};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// A small file: 4 spokes 90 degrees apart, 3 slices 10 mm apart, one
/// landmark; `eol` ends its lines.
fn small(eol: &str, spokes: &str, slices: &str) -> String {
    let mut l = vec!["AAOP1", "a comment", "END COMMENTS", "CYLINDRICAL", "LEFT", "1", "MPT ", "1", "1.5", "-2", "30"];
    l.extend(spokes.split(' '));
    l.extend(slices.split(' '));
    l.extend(["10", "11", "12", "13", "20", "21", "22", "23", "30", "31", "32", "33"]);
    l.join(eol) + eol
}

const REGULAR: (&str, &str) = ("4 90", "3 10");
const LISTED: (&str, &str) = ("4 0 90 180 270 360", "3 0 0 10 20");

fn read_str(s: &str) -> crate::Result<Aop> {
    read(s.as_bytes(), "test.aop")
}

fn err(s: &str) -> String {
    read_str(s).unwrap_err().to_string()
}

#[test]
fn lines_may_end_in_cr_lf_or_crlf() {
    let want = read_str(&small("\n", REGULAR.0, REGULAR.1)).unwrap();
    for eol in ["\r", "\r\n"] {
        assert_eq!(read_str(&small(eol, REGULAR.0, REGULAR.1)).unwrap(), want, "{eol:?}");
    }
    // Mixed, as the CAD/CAM sample is, and no line end at the end.
    let mixed = small("\r", REGULAR.0, REGULAR.1).replacen('\r', "\n", 3);
    assert_eq!(read_str(mixed.trim_end()).unwrap(), want);
    assert_eq!(want.comments, ["a comment"]);
    assert_eq!(want.side, Side::Left);
    assert_eq!(want.landmarks, [Landmark { name: "MPT".into(), points: vec![[1.5, -2.0, 30.0]] }]);
    assert_eq!((want.spokes(), want.slices()), (4, 3));
    assert_eq!(want.spoke_angles_deg, [90.0, 180.0, 270.0, 360.0]);
    assert_eq!(want.slice_heights_mm, [0.0, 10.0, 20.0]);
    assert_eq!(want.radius(1, 2), 22.0);
}

#[test]
fn listed_angles_and_heights_read_as_the_regular_ones() {
    let regular = read_str(&small("\n", REGULAR.0, REGULAR.1)).unwrap();
    let listed = read_str(&small("\n", LISTED.0, LISTED.1)).unwrap();
    assert_eq!(listed.spoke_spacing_deg, None);
    assert_eq!(listed.slice_heights_mm, regular.slice_heights_mm);
    // The same points, the same mesh.
    for k in 0..3 {
        assert_eq!(listed.slice_outline(k), regular.slice_outline(k));
    }
    assert_eq!(to_mesh(&listed).positions, to_mesh(&regular).positions);
    // ampscan's angles: radius j of 72 is at 270 - (j+1) 5 degrees.
    let a = Aop { spoke_angles_deg: regular_angles(72), ..regular };
    assert!((a.spoke_angle_rad(0).to_degrees() - 265.0).abs() < 1e-12);
    assert!((a.spoke_angle_rad(71).to_degrees() + 90.0).abs() < 1e-12);
}

#[test]
fn a_malformed_file_is_one_sentence_naming_the_line() {
    let ok = small("\n", REGULAR.0, REGULAR.1);
    assert_eq!(
        err(&ok.replacen("AAOP1", "AAOP2", 1)),
        "test.aop: is not a valid AOP file: line 1 should be AAOP1, the first line of an AOP file, but it is 'AAOP2'"
    );
    assert_eq!(
        err("AAOP1\nno end\n"),
        "test.aop: is not a valid AOP file: line 3 should be END COMMENTS after the comment lines, but it is past the end of the file"
    );
    assert!(err(&ok.replace("CYLINDRICAL", "SPHERICAL")).contains("line 4 should be CYLINDRICAL (only cylindrical"));
    assert!(err(&ok.replace("LEFT", "UP")).contains("line 5 should be the side: LEFT, RIGHT or NONE, but it is 'UP'"));
    // The number of spokes (line 12) is not a number.
    let bad = ok.replacen("\n4\n", "\nfour\n", 1);
    assert_eq!(
        err(&bad),
        "test.aop: is not a valid AOP file: line 12 should be the number of spokes (a whole number), but it is 'four'"
    );
    assert!(err(&ok.replacen("\n4\n90\n", "\n4\n80\n", 1))
        .contains("line 13 should be the spokes' spacing: 4 spokes go once round every 90 degrees, but it is '80'"));
    // A radius missing at the end.
    let short = ok.trim_end().rsplit_once('\n').unwrap().0.to_string() + "\n";
    assert!(err(&short).contains("should be the radius of spoke 4 of slice 3 in mm (a number, 0 or more), but it is past the end of the file"), "{}", err(&short));
    assert!(err(&ok.replace("\n21\n", "\n-21\n")).contains("line 21 should be the radius of spoke 2 of slice 2"));
    assert!(err(&ok.replace("\n21\n", "\n\n"))
        .contains("line 21 should be the radius of spoke 2 of slice 2 in mm (a number, 0 or more), but it is empty"));
    assert!(err(&(ok.clone() + "34\n"))
        .contains("line 28 should be the end of the file after its 12 radii, but it is '34'"));
    assert!(err(&small("\n", "4 0 90 180 270 90", REGULAR.1)).contains("two of its spokes have the same angle"));
    assert!(err(&small("\n", REGULAR.0, "3 0 0 10 10"))
        .contains("line 18 should be a slice's height, above the one before, but it is '10'"));
    assert!(err("").contains("line 1 should be AAOP1"));
    assert!(err("\u{0}\u{1}binary").contains("line 1 should be AAOP1"));
}

#[test]
fn written_files_read_back() {
    let a = read_str(&small("\n", REGULAR.0, REGULAR.1)).unwrap();
    let text = write(&a);
    assert!(text.starts_with("AAOP1\r\na comment\r\nEND COMMENTS\r\nCYLINDRICAL\r\nLEFT\r\n1\r\nMPT\r\n"), "{text}");
    assert_eq!(read_str(&text).unwrap(), a);
    let listed = read_str(&small("\n", LISTED.0, LISTED.1)).unwrap();
    assert_eq!(read_str(&write(&listed)).unwrap(), listed);
}

fn cylinder_aop(n: usize, r: f64, heights: &[f64]) -> Aop {
    Aop {
        comments: vec![],
        side: Side::None,
        landmarks: vec![],
        spoke_angles_deg: regular_angles(n),
        spoke_spacing_deg: Some(360.0 / n as f64),
        slice_heights_mm: heights.to_vec(),
        radii: vec![r; n * heights.len()],
    }
}

#[test]
fn the_mesh_is_closed_outward_and_capped_at_both_ends() {
    let a = cylinder_aop(72, 40.0, &[0.0, 3.0, 6.0, 9.0, 120.0]);
    let m = to_mesh(&a);
    crate::mesh::check_closed(&m).unwrap();
    // A prism over the 72-gon: its area times its height.
    let exact = 0.5 * 72.0 * 1600.0 * (TAU / 72.0).sin() * 120.0;
    assert!((measure::volume_mm3(&m) / exact - 1.0).abs() < 1e-6);
    // The distal end at the bottom, height along y.
    let s = measure::section(&m, 60.0).unwrap();
    assert!((s.area_mm2 / (exact / 120.0) - 1.0).abs() < 1e-6);
    // A closed first slice (all radii 0) is a point: a cone to it.
    let mut closed = a.clone();
    for r in &mut closed.radii[..72] {
        *r = 0.0;
    }
    let m = to_mesh(&closed);
    crate::mesh::check_closed(&m).unwrap();
    let cone = exact / 120.0 * 3.0 / 3.0;
    assert!((measure::volume_mm3(&m) - (exact - exact / 120.0 * 3.0 + cone)).abs() < 1e-3 * exact);
}

/// A limb-like tube: elliptic sections (45 x 55 mm, rounded off towards the
/// top) centred on a leaning line; `at` gives its exact boundary.
struct Leaning;

impl Leaning {
    const H: f64 = 220.0;
    fn scale(y: f64) -> f64 {
        (1.0 - (y / Self::H).powi(4)).max(0.0).sqrt()
    }
    fn centre(y: f64) -> [f64; 2] {
        [6.0 + 0.04 * y, -4.0 - 0.03 * y]
    }
    /// > 1 outside, < 1 inside.
    fn norm(p: [f64; 3]) -> f64 {
        let s = Self::scale(p[1]).max(1e-9);
        let c = Self::centre(p[1]);
        (((p[0] - c[0]) / (45.0 * s)).powi(2) + ((p[2] - c[1]) / (55.0 * s)).powi(2)).sqrt()
    }
    fn mesh() -> Mesh {
        // Rings closer together towards the rounded end.
        let heights: Vec<f64> = (0..=880).map(|i| Self::H * (1.0 - (1.0 - i as f64 / 880.0).powi(2))).collect();
        tube_at(&heights, 720, &|y, k| {
            let t = TAU * k as f64 / 720.0;
            let (c, s) = (Self::centre(y), Self::scale(y));
            [c[0] + 45.0 * s * t.cos(), c[1] + 55.0 * s * t.sin()]
        })
    }
}

fn options(spokes: usize) -> ExportOptions {
    ExportOptions {
        spokes,
        slice_mm: 3.0,
        side: Side::Right,
        distal: DistalEnd::Top,
        reference: Some(("MPT".into(), 30.0)),
    }
}

#[test]
fn an_exported_shape_reads_back_with_its_radii_within_0_05_mm() {
    let mesh = Leaning::mesh();
    for spokes in [72, 120] {
        let ex = from_mesh(&mesh, &options(spokes)).unwrap();
        let back = read(write(&ex.aop).as_bytes(), "model.aop").unwrap();
        assert_eq!((back.spokes(), back.side), (spokes, Side::Right));
        assert!(back.slice_heights_mm.windows(2).all(|w| (w[1] - w[0] - 3.0).abs() < 1e-9));
        // The fitted axis is the line the sections are centred on.
        let lean = (0.04f64.hypot(0.03)).atan().to_degrees();
        assert!((ex.tilt_deg - lean).abs() < 0.01, "tilt {} vs {lean}", ex.tilt_deg);
        // It covers the model but for the trimmed ends.
        // (A slice leaning 3 degrees spans 5 mm in height at the base.)
        assert!(
            ex.trimmed_distal_mm < 3.0 && ex.trimmed_proximal_mm < 10.0,
            "{} {}",
            ex.trimmed_distal_mm,
            ex.trimmed_proximal_mm
        );
        let f = ex.frame;
        let mut worst: f64 = 0.0;
        for k in 0..back.slices() {
            for j in 0..spokes {
                let (t, h) = (back.spoke_angle_rad(j), back.slice_heights_mm[k]);
                // The spoke in the model: from the axis, along x cos t - z sin t.
                let at = |r: f64| {
                    let (u, v, w) = (r * t.cos(), h + f.start, -r * t.sin());
                    [0, 1, 2].map(|i| f.origin[i] + u * f.x[i] + v * f.axis[i] + w * f.z[i])
                };
                // Where it crosses the exact surface, by bisection.
                let (mut lo, mut hi) = (0.0, 200.0);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if Leaning::norm(at(mid)) < 1.0 {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                worst = worst.max((back.radius(k, j) - lo).abs());
            }
        }
        eprintln!("{spokes} spokes: worst radius error {worst:.4} mm over {} slices", back.slices());
        assert!(worst < 0.05, "{spokes} spokes: worst radius error {worst} mm");
        assert!(ex.aop.comments.iter().any(|c| c.contains("reference MPT: 30.0 mm above the turntable")));
        assert!(ex.aop.landmarks.is_empty());
    }
}

#[test]
fn exported_and_read_back_the_volume_is_the_shapes_over_its_length() {
    // A body of revolution standing on its distal end... or on its cut.
    let r = |y: f64| 50.0 * (1.0 - (y / 200.0).powi(2)).max(0.0).sqrt();
    let mesh = crate::test_shapes::revolution(800, 720, 200.0, &r);
    for (distal, m) in [(DistalEnd::Top, mesh.clone()), (DistalEnd::Bottom, flip(&mesh))] {
        let ex = from_mesh(&m, &ExportOptions { distal, ..options(72) }).unwrap();
        let back = to_mesh(&read(write(&ex.aop).as_bytes(), "model.aop").unwrap());
        crate::mesh::check_closed(&back).unwrap();
        // The model in the file's frame, between its first and last slice.
        let local = ex.frame.transform(&m);
        let top = *ex.aop.slice_heights_mm.last().unwrap();
        let want = measure::volume_below(&local, top) - measure::volume_below(&local, 0.0);
        let got = measure::volume_mm3(&back);
        // The 72-gon's area is 0.13% under the circle's.
        let polygon = 72.0 / TAU * (TAU / 72.0).sin();
        assert!((got / (want * polygon) - 1.0).abs() < 2e-3, "{distal:?}: {got} vs {}", want * polygon);
        let _ = PI;
    }
}

/// Upside down: (x, y, z) -> (x, H - y, -z), a turn about x.
fn flip(m: &Mesh) -> Mesh {
    let h = measure::height_mm(m, 0.0) as f32;
    Mesh { positions: m.positions.iter().map(|p| [p[0], h - p[1], -p[2]]).collect(), triangles: m.triangles.clone() }
}

#[test]
fn a_spoke_that_misses_the_surface_is_an_error() {
    // A banana: the centre line bends 60 mm off a straight axis.
    let mesh = tube(400, 360, 200.0, &|y, k| {
        let t = TAU * k as f64 / 360.0;
        let c = 60.0 * (PI * y / 200.0).sin();
        [c + 20.0 * t.cos(), 20.0 * t.sin()]
    });
    let e = from_mesh(&mesh, &options(72)).err().expect("an error").to_string();
    assert!(e.starts_with("the model cannot be written as an AOP file: "), "{e}");
}
