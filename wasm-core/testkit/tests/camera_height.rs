//! The camera height is refined from the photos (recon::calibrate::camera_height): the lowest
//! point of every silhouette is the near edge of the base on y = 0. A
//! tape-measured height a little off must come back to the true one, a
//! large correction must be said in the warnings, a rounded bottom (no flat
//! base) must leave the typed height alone, and with no height typed the
//! estimate must be as good.

use recon::camera::{Camera, Direction, Projection};
use recon::decode::DecodePlan;
use recon::pipeline::{self, Output};
use recon::settings::{RawSettings, Settings};
use recon::silhouette::Silhouette;
use testkit::fixtures;
use testkit::{Ellipsoid, Frustum, RenderSettings, Solid};

const W: usize = 480;
const H: usize = 1100;
const F: f64 = 1400.0; // 0.5 mm per px at the axis
const D: f64 = 700.0;
const TRUE_H: f64 = 118.7;

fn photos(solid: &Solid) -> Vec<Silhouette> {
    let cam = Camera {
        axis_offset_mm: -4.0,
        axis_tilt_rad: 0.4f64.to_radians(),
        ..Camera::new(W, H, Projection::Pinhole { focal_px: F, distance_mm: D }, TRUE_H)
    };
    let mut rs = RenderSettings::new(cam);
    rs.views = 24;
    rs.blur_sigma_px = 0.7;
    rs.noise_sigma = 2.0;
    fixtures::silhouettes(solid, &rs)
}

fn run(sils: &[Silhouette], typed: Option<f64>, levels: &[f64]) -> Output {
    let info = fixtures::png_info(W, H);
    let plan = DecodePlan { factor: 1, exact_width: None };
    let settings = Settings::from_raw(RawSettings {
        distance_mm: Some(D),
        camera_height_mm: typed,
        focal_px: Some(F),
        levels_mm: Some(levels.to_vec()),
        direction: Some(Direction::Ccw.name().to_string()),
        ..Default::default()
    })
    .expect("settings");
    pipeline::reconstruct(sils, &info, &plan, &settings, &|| 0.0).expect("reconstruct")
}

/// A limb-like frustum: flat base of radius 55 mm, tapering to 30 mm.
fn frustum() -> (Solid, f64, impl Fn(f64) -> f64) {
    let f = Frustum::new(55.0, 30.0, 250.0);
    (Solid::Frustum(f), 250.0, move |y: f64| std::f64::consts::TAU * f.radius_at(y))
}

#[test]
fn a_typed_height_a_little_off_is_corrected_from_the_base() {
    let (solid, _, circ) = frustum();
    let sils = photos(&solid);
    for typed in [TRUE_H - 2.0, TRUE_H + 0.6, TRUE_H + 6.0] {
        let out = run(&sils, Some(typed), &[20.0, 120.0, 230.0]);
        let c = &out.report.camera;
        let w = out.report.warnings.join(" | ");
        eprintln!(
            "typed {typed:.1}: refined {:.3} mm ({}), height {:.2} mm; warnings: {w}",
            c.camera_height_mm, c.camera_height_source, out.report.height_mm
        );
        assert!((c.camera_height_mm - TRUE_H).abs() < 0.15, "typed {typed}: refined to {}", c.camera_height_mm);
        assert_eq!(c.camera_height_source, "refined from the base");
        assert_eq!(c.camera_height_given_mm, Some(typed));
        assert_eq!(w.contains("as typed; "), (typed - TRUE_H).abs() > 3.0, "{w}");
        for l in &out.report.measurements.levels {
            let e = 100.0 * (l.circumference_mm / circ(l.height_mm) - 1.0);
            assert!(e.abs() < 0.5, "typed {typed}: circumference at {} mm off by {e:+.2}%", l.height_mm);
        }
    }
}

#[test]
fn no_height_typed_estimates_it_from_the_base() {
    let (solid, _, _) = frustum();
    let out = run(&photos(&solid), None, &[120.0]);
    let c = &out.report.camera;
    eprintln!("estimated {:.3} mm ({})", c.camera_height_mm, c.camera_height_source);
    assert_eq!(c.camera_height_source, "estimated from the base");
    assert!((c.camera_height_mm - TRUE_H).abs() < 0.15, "estimated {}", c.camera_height_mm);
    assert!(out.report.warnings.iter().any(|w| w.starts_with("camera height not given")));
}

#[test]
fn a_rounded_bottom_keeps_the_typed_height() {
    // An egg standing on its end touches the plane at one point: the
    // section above the plane says nothing about where that point is.
    let solid = Solid::Ellipsoid(Ellipsoid::new(45.0, 120.0, 50.0));
    let typed = TRUE_H + 1.0;
    let out = run(&photos(&solid), Some(typed), &[120.0]);
    let c = &out.report.camera;
    assert_eq!(c.camera_height_mm, typed);
    assert_eq!(c.camera_height_source, "user");
    assert!(out.report.warnings.iter().any(|w| w.contains("not flat")), "{:?}", out.report.warnings);
}
