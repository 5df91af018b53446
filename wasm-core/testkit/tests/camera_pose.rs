//! A camera pitched down (no tripod is level to a tenth of a degree): the
//! pitch and the camera height come from the object's base, the photos are
//! rectified into a level camera, and the measurements hold. Taken as level,
//! a few degrees of pitch used to cost 7-21% of circumference.

use recon::camera::{Camera, Direction, Projection};
use recon::decode::DecodePlan;
use recon::pipeline::{self, Output};
use recon::settings::{RawSettings, Settings};
use recon::silhouette::Silhouette;
use testkit::fixtures;
use testkit::{Frustum, RenderSettings, Solid};

const W: usize = 480;
const H: usize = 1000;
const F: f64 = 1400.0; // 0.5 mm per px at the axis
const D: f64 = 700.0;
const TRUE_H: f64 = 131.4;

fn photos(solid: &Solid, pitch_deg: f64) -> Vec<Silhouette> {
    let cam = Camera {
        axis_offset_mm: 3.0,
        axis_tilt_rad: 0.3f64.to_radians(),
        pitch_rad: pitch_deg.to_radians(),
        ..Camera::new(W, H, Projection::Pinhole { focal_px: F, distance_mm: D }, TRUE_H)
    };
    let mut rs = RenderSettings::new(cam);
    rs.views = 24;
    rs.blur_sigma_px = 0.7;
    rs.noise_sigma = 2.0;
    fixtures::silhouettes(solid, &rs)
}

fn run(sils: &[Silhouette], typed_h: f64, pitch: Option<f64>, levels: &[f64]) -> Output {
    let info = fixtures::png_info(W, H);
    let plan = DecodePlan { factor: 1, exact_width: None };
    let settings = Settings::from_raw(RawSettings {
        distance_mm: Some(D),
        camera_height_mm: Some(typed_h),
        focal_px: Some(F),
        levels_mm: Some(levels.to_vec()),
        direction: Some(Direction::Ccw.name().to_string()),
        pitch_deg: pitch,
        ..Default::default()
    })
    .expect("settings");
    pipeline::reconstruct(sils, &info, &plan, &settings, &|| 0.0).expect("reconstruct")
}

#[test]
fn a_pitched_camera_is_found_from_the_base_and_measures_as_a_level_one() {
    let f = Frustum::new(55.0, 30.0, 250.0);
    let solid = Solid::Frustum(f);
    let circ = |y: f64| std::f64::consts::TAU * f.radius_at(y);
    for pitch in [3.0, 7.0] {
        let sils = photos(&solid, pitch);
        // The tape: 2 mm off.
        let out = run(&sils, TRUE_H + 2.0, None, &[20.0, 120.0, 230.0]);
        let c = &out.report.camera;
        eprintln!(
            "pitch {pitch}: found {:.3} deg (+- {:?}, {}), camera {:.2} mm; height {:.2} mm; warnings {:?}",
            c.pitch_deg,
            c.pitch_sigma_deg,
            c.pitch_source,
            c.camera_height_mm,
            out.report.height_mm,
            out.report.warnings
        );
        assert_eq!(c.pitch_source, "from the base");
        // The base fixes the pitch to about 0.2 degrees: the sub-pixel edge
        // is a little further out where the base's side is in shade than
        // where it faces the light, which slides height and pitch together
        // (see calibrate/from_base.rs); the model hardly moves along that
        // valley.
        assert!((c.pitch_deg - pitch).abs() < 0.3, "pitch {pitch}: found {}", c.pitch_deg);
        assert!((c.camera_height_mm - TRUE_H).abs() < 4.0, "pitch {pitch}: camera {}", c.camera_height_mm);

        for l in &out.report.measurements.levels {
            let e = 100.0 * (l.circumference_mm / circ(l.height_mm) - 1.0);
            eprintln!("  {} mm: circumference {e:+.2}%", l.height_mm);
            assert!(e.abs() < 0.5, "pitch {pitch}: circumference at {} mm off by {e:+.2}%", l.height_mm);
        }
        // Given, the pitch is used as it is and only the height is fitted.
        let given = run(&sils, TRUE_H + 2.0, Some(pitch), &[20.0, 120.0, 230.0]);
        for l in &given.report.measurements.levels {
            let e = 100.0 * (l.circumference_mm / circ(l.height_mm) - 1.0);
            eprintln!("  given pitch: {} mm: circumference {e:+.2}%", l.height_mm);
            assert!(e.abs() < 0.5, "pitch {pitch} given: circumference at {} mm off by {e:+.2}%", l.height_mm);
        }
        assert_eq!(given.report.camera.pitch_source, "given");
        assert!(
            (given.report.camera.camera_height_mm - TRUE_H).abs() < 0.3,
            "{}",
            given.report.camera.camera_height_mm
        );
    }
}

#[test]
fn a_level_camera_stays_level() {
    let solid = Solid::Frustum(Frustum::new(55.0, 30.0, 250.0));
    let out = run(&photos(&solid, 0.0), TRUE_H - 1.5, None, &[120.0]);
    let c = &out.report.camera;
    eprintln!("level: {:.3} deg ({}), camera {:.3} mm", c.pitch_deg, c.pitch_source, c.camera_height_mm);
    assert_eq!(c.pitch_deg, 0.0);
    assert!((c.camera_height_mm - TRUE_H).abs() < 0.15, "{}", c.camera_height_mm);
}
