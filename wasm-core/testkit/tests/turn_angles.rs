//! The turn angles of a hand-turned table, from the silhouettes: each view
//! off by a degree or two, and a set that turns more than once.

use recon::calibrate::angles;
use recon::camera::{Camera, Direction, Projection};
use recon::segment::ThresholdMode;
use recon::silhouette::{self, Silhouette};
use testkit::turn::from_degrees;
use testkit::{self as render, Ellipsoid, RenderSettings, Solid};

fn camera() -> Camera {
    Camera::new(360, 480, Projection::Pinhole { focal_px: 900.0, distance_mm: 700.0 }, 120.0)
}

/// Photos of an egg lying a little off the axis (sections about as oval
/// as a limb's, so its silhouette changes with the angle), at `degrees`.
fn photos(degrees: &[f64]) -> Vec<Silhouette> {
    let mut rs = RenderSettings::new(camera());
    rs.views = degrees.len();
    rs.turn = Some(from_degrees(degrees));
    rs.noise_sigma = 2.0;
    rs.blur_sigma_px = 0.6;
    let solid = Solid::Ellipsoid(Ellipsoid { rx: 50.0, ry: 110.0, rz: 38.0, centre_xz: [6.0, -4.0] });
    (0..degrees.len())
        .map(|k| {
            let g = render::render_view(&solid, &rs, k);
            silhouette::from_grey(&g, ThresholdMode::Auto, &format!("view_{k:03}.png")).expect("silhouette")
        })
        .collect()
}

/// A seeded error of up to `max` degrees per view, view 0 exact.
fn errors(n: usize, max: f64) -> Vec<f64> {
    let mut rng = render::Rng::new(42);
    (0..n).map(|k| if k == 0 { 0.0 } else { max * (2.0 * rng.uniform() - 1.0) }).collect()
}

#[test]
fn a_hand_turned_table_is_found_view_by_view() {
    let err = errors(36, 2.0);
    let degrees: Vec<f64> = (0..36).map(|k| 10.0 * k as f64 + err[k]).collect();
    let fit = angles::estimate(&photos(&degrees), None).expect("fit");
    let (mut sum, mut worst, mut before) = (0.0, 0.0f64, 0.0);
    for k in 0..36 {
        let e = fit.offsets_rad[k].to_degrees() - err[k];
        eprintln!(
            "view {k}: true {:+.2} found {:+.2} (+- {:.2})",
            err[k],
            fit.offsets_rad[k].to_degrees(),
            fit.sigma_rad[k].to_degrees()
        );
        sum += e * e;
        before += err[k] * err[k];
        worst = worst.max(e.abs());
    }
    let (rms, rms_before) = ((sum / 36.0).sqrt(), (before / 36.0).sqrt());
    eprintln!("angle error: rms {rms_before:.2} -> {rms:.2} degrees, worst {worst:.2}");
    assert!(fit.determined.iter().all(|&d| d));
    assert!(fit.significant);
    assert!(rms < 0.45 && worst < 1.0, "rms {rms:.2}, worst {worst:.2}");
}

#[test]
fn an_even_turn_stays_even() {
    let degrees: Vec<f64> = (0..36).map(|k| 10.0 * k as f64).collect();
    let fit = angles::estimate(&photos(&degrees), None).expect("fit");
    // Within their errors: even steps are kept.
    assert!(!fit.significant);
    for (k, o) in fit.offsets_rad.iter().enumerate() {
        assert!(o.to_degrees().abs() < 1.0, "view {k}: {:.2}", o.to_degrees());
    }
}

#[test]
fn sixteen_photos_that_turn_376_degrees() {
    // 23.5 degrees a step, a degree of hand-turning on top: the last view
    // is 15 degrees past where 360 / 16 would put it.
    let err = errors(16, 1.0);
    let degrees: Vec<f64> = (0..16).map(|k| 23.5 * k as f64 + err[k]).collect();
    let sils = photos(&degrees);
    let (step, v, v0) =
        angles::step_from_hull(&sils, &camera(), Direction::Ccw, 22.5f64.to_radians(), 2.0, 0.0).expect("step");
    eprintln!("step {:.3} (volume {v:.0} vs {v0:.0} at 22.5)", step.to_degrees());
    assert!((step.to_degrees() - 23.5).abs() < 0.2, "step {}", step.to_degrees());
    assert!(v > v0 * 1.005);
    let fit = angles::estimate(&sils, Some(step)).expect("fit");
    for k in 0..16 {
        let got = k as f64 * step.to_degrees() + fit.offsets_rad[k].to_degrees();
        eprintln!("view {k}: true {:.2} found {got:.2}", degrees[k]);
        assert!((got - degrees[k]).abs() < 1.5, "view {k}: {got:.2} vs {:.2}", degrees[k]);
    }
}
