//! The camera as the user described it (distance, camera height, focal
//! length), before the photos refine it; or the orthographic camera of the
//! thesis, scaled by a reference height.

use crate::camera::{Camera, Projection};
use crate::decode::{focal_full_px, DecodePlan, PhotoInfo};
use crate::error::{ReconError, Result};
use crate::messages::{self, Message};
use crate::msg;
use crate::report::CameraReport;
use crate::settings::Settings;
use crate::silhouette::Silhouette;

/// Where the camera is assumed to stand until the turntable says, mm (a
/// tripod's usual distance).
pub const PROVISIONAL_DISTANCE_MM: f64 = 750.0;

/// Build the camera from the calibration; estimates what can be estimated.
pub fn initial_camera(
    sils: &[Silhouette],
    info: &PhotoInfo,
    plan: &DecodePlan,
    settings: &Settings,
    warnings: &mut Vec<Message>,
) -> Result<(Camera, CameraReport)> {
    let (w, h) = (sils[0].width, sils[0].height);
    let scale = plan.scale(info.width, info.height);
    let (focal_full, focal_source) = focal_full_px(info, settings);
    // Vertical extent of the object over all views (continuous rows).
    let (mut top, mut bottom) = (usize::MAX, 0usize);
    for s in sils {
        let (t, b) = s.row_range();
        top = top.min(t);
        bottom = bottom.max(b);
    }
    let base_row = bottom as f64 + 1.0;
    let cy = h as f64 / 2.0;
    let mut report = CameraReport {
        model: "pinhole",
        distance_mm: settings.distance_mm,
        camera_height_mm: 0.0,
        camera_height_source: "user",
        camera_height_given_mm: None,
        focal_px: focal_full,
        focal_source,
        pitch_deg: 0.0,
        pitch_source: "assumed level",
        pitch_sigma_deg: None,
        roll_deg: 0.0,
        roll_source: "assumed level",
        k1: 0.0,
        k2: 0.0,
        distortion_source: "none assumed",
        camera_height_sigma_mm: None,
        photo_width: info.width,
        photo_height: info.height,
        working_width: w,
        working_height: h,
    };
    // Without the tape distance, the turntable's diameter gives it (the
    // disc's fit moves the distance from this start; see calibrate).
    let distance = settings.distance_mm.or(settings.turntable_diameter_mm.map(|_| PROVISIONAL_DISTANCE_MM));
    let camera = match distance {
        Some(d) => {
            let f_full = focal_full.ok_or_else(|| ReconError::parameter("focal_px", messages::FOCAL_NEEDED.plain()))?;
            let f = f_full / scale;
            let camera_height = match settings.camera_height_mm {
                Some(ch) => ch,
                None => {
                    // The near edge of the base is the lowest silhouette row;
                    // it sits about one base radius in front of the axis.
                    let mid = sils
                        .iter()
                        .filter_map(|s| s.row_extent(bottom.saturating_sub(2)))
                        .map(|(l, r)| r - l)
                        .fold(0.0, f64::max);
                    let r_base = 0.5 * mid * d / f;
                    let est = (base_row - cy) * (d - r_base) / f;
                    report.camera_height_source = "estimated";
                    warnings.push(msg!(messages::CAMERA_HEIGHT_ESTIMATED, height_mm = est));
                    est
                }
            };
            Camera {
                width: w,
                height: h,
                projection: Projection::Pinhole { focal_px: f, distance_mm: d },
                camera_height_mm: camera_height,
                axis_offset_mm: 0.0,
                axis_tilt_rad: 0.0,
                pitch_rad: settings.pitch_deg.unwrap_or(0.0).to_radians(),
                roll_rad: settings.roll_deg.unwrap_or(0.0).to_radians(),
                k1: settings.k1.unwrap_or(0.0),
                k2: settings.k2.unwrap_or(0.0),
                principal: [w as f64 / 2.0, h as f64 / 2.0],
            }
        }
        None => {
            let r = settings
                .reference_height_mm
                .ok_or_else(|| ReconError::parameter("distance_mm", messages::DISTANCE_NEEDED_ORTHOGRAPHIC.plain()))?;
            let px = base_row - top as f64;
            let mmpp = r / px;
            report.model = "orthographic";
            report.camera_height_source = "from the base row";
            warnings.push(messages::ORTHOGRAPHIC.plain());
            Camera::new(w, h, Projection::Orthographic { mm_per_px: mmpp }, (base_row - cy) * mmpp)
        }
    };
    report.camera_height_mm = camera.camera_height_mm;
    report.pitch_deg = camera.pitch_rad.to_degrees();
    report.roll_deg = camera.roll_rad.to_degrees();
    report.k1 = camera.k1;
    report.k2 = camera.k2;
    if settings.pitch_deg.is_some() {
        report.pitch_source = "given";
    }
    if settings.roll_deg.is_some() {
        report.roll_source = "given";
    }
    if settings.k1.is_some() || settings.k2.is_some() {
        report.distortion_source = "given";
    }
    Ok((camera, report))
}
