//! End-to-end accuracy on analytic solids (issue: the reconstruction core).
//! Photos are rendered by exact ray casting through the level pinhole camera
//! at 700 mm, 36 views, the turntable axis 5 mm off the image centre, about
//! 0.5 mm per pixel at the axis; `hull` must give volume, height and every
//! circumference within 1% of the analytic truth. `fbp` must run and report
//! its (larger) errors.

use recon::camera::{Camera, Direction, Projection};
use recon::decode::DecodePlan;
use recon::pipeline::{self, Output};
use recon::settings::{RawSettings, Settings};
use testkit::fixtures;
use testkit::{self as render, Cylinder, Ellipsoid, Frustum, RenderSettings, Solid};

const W: usize = 480;
const H: usize = 1400;
const F: f64 = 1400.0; // 700 mm / 1400 px = 0.5 mm per px at the axis
const D: f64 = 700.0;

fn camera(height_mm: f64) -> Camera {
    Camera {
        axis_offset_mm: 5.0,
        axis_tilt_rad: 0.0,
        ..Camera::new(W, H, Projection::Pinhole { focal_px: F, distance_mm: D }, height_mm)
    }
}

fn run(solid: &Solid, cam_h: f64, method: &str, levels: &[f64], direction: Direction, direction_auto: bool) -> Output {
    let mut rs = RenderSettings::new(camera(cam_h));
    rs.direction = direction;
    rs.views = 36;
    let sils: Vec<_> = fixtures::silhouettes(solid, &rs);
    let info = fixtures::png_info(W, H);
    let plan = DecodePlan { factor: 1, exact_width: None };
    let settings = Settings::from_raw(RawSettings {
        distance_mm: Some(D),
        camera_height_mm: Some(cam_h),
        focal_px: Some(F),
        method: Some(method.to_string()),
        levels_mm: Some(levels.to_vec()),
        direction: Some(if direction_auto { "auto".to_string() } else { direction.name().to_string() }),
        ..Default::default()
    })
    .expect("settings");
    let t0 = std::time::Instant::now();
    let out = pipeline::reconstruct(&sils, &info, &plan, &settings, &|| t0.elapsed().as_secs_f64() * 1000.0)
        .expect("reconstruct");
    eprintln!(
        "  {method}: axis offset {:.2} mm tilt {:.3} deg, voxel {:.2} mm, timings {:?}",
        out.report.axis.offset_mm, out.report.axis.tilt_deg, out.report.voxel_mm, out.report.timings_ms
    );
    for l in &out.report.measurements.levels {
        eprintln!(
            "    level {:.0}: circ {:.2} area {:.0} a {:.2} b {:.2}",
            l.height_mm, l.circumference_mm, l.area_mm2, l.width_a_mm, l.width_b_mm
        );
    }
    if direction_auto {
        assert_eq!(out.report.direction, direction.name(), "auto direction");
    }
    out
}

fn pct(got: f64, want: f64) -> f64 {
    100.0 * (got - want) / want
}

struct Errors {
    volume: f64,
    height: f64,
    circ_max: f64,
}

fn errors(out: &Output, volume: f64, height: f64, circ: &dyn Fn(f64) -> f64) -> Errors {
    let r = &out.report;
    let mut circ_max: f64 = 0.0;
    for l in &r.measurements.levels {
        circ_max = circ_max.max(pct(l.circumference_mm, circ(l.height_mm)).abs());
    }
    Errors { volume: pct(r.volume_ml * 1000.0, volume), height: pct(r.height_mm, height), circ_max }
}

fn check_hull(name: &str, e: &Errors) {
    eprintln!(
        "{name}: hull volume {:+.2}%, height {:+.2}%, worst circumference {:.2}%",
        e.volume, e.height, e.circ_max
    );
    assert!(e.volume.abs() < 1.0, "{name} volume {:+.2}%", e.volume);
    assert!(e.height.abs() < 1.0, "{name} height {:+.2}%", e.height);
    assert!(e.circ_max < 1.0, "{name} circumference {:.2}%", e.circ_max);
}

#[test]
fn cylinder_hull_within_one_percent() {
    let (r, h) = (50.0, 300.0);
    let solid = Solid::Cylinder(Cylinder::new(r, h));
    let levels = [20.0, 80.0, 150.0, 220.0, 280.0];
    // A flat top is only seen edge-on or from above: the camera is level with it.
    let out = run(&solid, h, "hull", &levels, Direction::Ccw, false);
    assert!(out.report.mesh.closed);
    let e = errors(&out, std::f64::consts::PI * r * r * h, h, &|_| std::f64::consts::TAU * r);
    check_hull("cylinder", &e);
    // The axis offset was found.
    assert!((out.report.axis.offset_mm - 5.0).abs() < 0.5, "axis offset {}", out.report.axis.offset_mm);
}

#[test]
fn frustum_hull_within_one_percent() {
    let (r0, r1, h) = (55.0, 30.0, 280.0);
    let solid = Solid::Frustum(Frustum::new(r0, r1, h));
    let levels = [20.0, 100.0, 180.0, 260.0];
    let out = run(&solid, h, "hull", &levels, Direction::Cw, false);
    let vol = std::f64::consts::PI * h / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1);
    let e = errors(&out, vol, h, &|y| std::f64::consts::TAU * (r0 + (r1 - r0) * y / h));
    check_hull("frustum", &e);
}

#[test]
fn ellipsoid_hull_within_one_percent() {
    let (rx, ry, rz) = (45.0, 140.0, 60.0);
    // Off the axis, so the turn direction matters and `auto` must find it.
    let solid = Solid::Ellipsoid(Ellipsoid { centre_xz: [12.0, -7.0], ..Ellipsoid::new(rx, ry, rz) });
    let levels = [60.0, 140.0, 220.0];
    let out = run(&solid, 140.0, "hull", &levels, Direction::Cw, true);
    let vol = 4.0 / 3.0 * std::f64::consts::PI * rx * ry * rz;
    let circ = |y: f64| {
        let s = (1.0 - ((y - ry) / ry).powi(2)).max(0.0).sqrt();
        render::truth::ellipse_perimeter(rx * s, rz * s)
    };
    let e = errors(&out, vol, 2.0 * ry, &circ);
    check_hull("ellipsoid", &e);
    // Widths: a along x, b along z.
    let mid = out.report.measurements.levels.iter().find(|l| l.height_mm == 140.0).expect("mid level");
    assert!(pct(mid.width_a_mm, 2.0 * rx).abs() < 1.5, "width_a {}", mid.width_a_mm);
    assert!(pct(mid.width_b_mm, 2.0 * rz).abs() < 1.5, "width_b {}", mid.width_b_mm);
}

#[test]
fn fbp_runs_and_reports_its_errors() {
    let (r, h) = (50.0, 300.0);
    let solid = Solid::Cylinder(Cylinder::new(r, h));
    let levels = [80.0, 150.0, 220.0];
    let out = run(&solid, h, "fbp", &levels, Direction::Ccw, false);
    let e = errors(&out, std::f64::consts::PI * r * r * h, h, &|_| std::f64::consts::TAU * r);
    eprintln!(
        "cylinder: fbp volume {:+.2}%, height {:+.2}%, worst circumference {:.2}%",
        e.volume, e.height, e.circ_max
    );
    assert!(out.report.mesh.closed);
    assert!(e.volume.is_finite() && e.volume.abs() < 60.0);
}

#[test]
fn flat_top_above_the_camera_is_flagged_and_not_measured() {
    let (r, h) = (50.0, 300.0);
    let solid = Solid::Cylinder(Cylinder::new(r, h));
    let out = run(&solid, 150.0, "hull", &[100.0, 200.0, 296.0, 305.0], Direction::Ccw, false);
    let w = out.report.warnings.join(" | ");
    assert!(w.contains("top of the object looks flat"), "{w}");
    let measured: Vec<f64> = out.report.measurements.levels.iter().map(|l| l.height_mm).collect();
    // 296 mm is below the rim (300 mm) and seen from the side; 305 mm is in the roof.
    assert_eq!(measured, vec![100.0, 200.0, 296.0], "{w}");
    // A rounded top is seen and raises no such warning.
    let solid = Solid::Ellipsoid(Ellipsoid::new(45.0, 140.0, 60.0));
    let out = run(&solid, 140.0, "hull", &[100.0], Direction::Ccw, false);
    assert!(
        !out.report.warnings.iter().any(|w| w.contains("top of the object looks flat")),
        "{:?}",
        out.report.warnings
    );
}
