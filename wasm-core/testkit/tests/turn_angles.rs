//! The turn angles of a hand-turned table, from the silhouettes: each view
//! off by a degree or two, and a set that turns more than once.

use recon::calibrate::angles;
use recon::camera::{Camera, Projection};
use recon::segment::ThresholdMode;
use recon::silhouette::{self, Silhouette};
use testkit::{self as render, Ellipsoid, RenderSettings, Solid};

/// Photos of an egg lying a little off the axis (elliptical sections, so
/// its silhouette changes with the angle), taken at whole degrees.
fn photos(degrees: &[i64]) -> Vec<Silhouette> {
    let cam = Camera::new(360, 480, Projection::Pinhole { focal_px: 900.0, distance_mm: 700.0 }, 120.0);
    let mut rs = RenderSettings::new(cam);
    rs.views = 360;
    rs.noise_sigma = 2.0;
    rs.blur_sigma_px = 0.6;
    let solid = Solid::Ellipsoid(Ellipsoid { rx: 55.0, ry: 110.0, rz: 35.0, centre_xz: [8.0, -5.0] });
    degrees
        .iter()
        .map(|&d| {
            let g = render::render_view(&solid, &rs, d.rem_euclid(360) as usize);
            silhouette::from_grey(&g, ThresholdMode::Auto, &format!("view_{d}.png")).expect("silhouette")
        })
        .collect()
}

#[test]
fn a_hand_turned_table_is_found_view_by_view() {
    // 36 views, each off by up to 2 degrees (not cumulative).
    let errors = [0i64, 1, -1, 2, 0, -2, 1, 0, -1, 2, 1, -2, 0, 1, -1, 0, 2, -1, 1, 0, -2, 1, 0, 2, -1, 0, 1, -2, 0, 1, -1, 2, 0, -1, 1, 0];
    let degrees: Vec<i64> = (0..36).map(|k| 10 * k as i64 + errors[k]).collect();
    let fit = angles::estimate(&photos(&degrees), None).expect("fit");
    let step = fit.step_rad.to_degrees();
    eprintln!("step {step:.3}, residual {:.3} -> {:.3} px", fit.residual_nominal_px, fit.residual_px);
    assert!((step - 10.0).abs() < 0.05, "step {step}");
    let mut worst: f64 = 0.0;
    for k in 0..36 {
        let got = fit.offsets_rad[k].to_degrees() + (step - 10.0) * k as f64;
        let e = got - errors[k] as f64;
        eprintln!("view {k}: true {:+} found {got:+.2} (+- {:.2}, {})", errors[k], fit.sigma_rad[k].to_degrees(), fit.determined[k]);
        assert!(fit.determined[k], "view {k} undetermined");
        worst = worst.max(e.abs());
    }
    assert!(worst < 0.35, "worst angle error {worst:.2} degrees");
}

#[test]
fn sixteen_photos_that_turn_376_degrees() {
    // 23.5 degrees a step: the last view is 15 degrees past where 360 / 16
    // would put it. Whole degrees here, so 23 and 24 alternately (23.5 on
    // average).
    let degrees: Vec<i64> = (0..16).map(|k| (235 * k as i64 + 5) / 10).collect();
    let fit = angles::estimate(&photos(&degrees), None).expect("fit");
    let step = fit.step_rad.to_degrees();
    eprintln!("step {step:.3}, residual {:.3} -> {:.3} px", fit.residual_nominal_px, fit.residual_px);
    assert!((step - 23.5).abs() < 0.15, "step {step}");
    for k in 0..16 {
        let got = k as f64 * step + fit.offsets_rad[k].to_degrees();
        eprintln!("view {k}: true {} found {got:.2}", degrees[k]);
        assert!((got - degrees[k] as f64).abs() < 0.6, "view {k}: {got:.2} vs {}", degrees[k]);
    }
}

#[test]
fn an_even_turn_stays_even() {
    let degrees: Vec<i64> = (0..36).map(|k| 10 * k as i64).collect();
    let fit = angles::estimate(&photos(&degrees), None).expect("fit");
    assert!((fit.step_rad.to_degrees() - 10.0).abs() < 0.05, "{}", fit.step_rad.to_degrees());
    for (k, o) in fit.offsets_rad.iter().enumerate() {
        assert!(o.to_degrees().abs() < 0.3, "view {k}: {:.2}", o.to_degrees());
    }
}
