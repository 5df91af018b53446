//! From silhouettes to a measured mesh, one stage after another: input
//! checks, the camera as typed, the turntable axis, the direction, the
//! camera height from the base, the reconstruction (hull or fbp), the mesh,
//! the measurements and the report. Each stage lives in the module named
//! for it; this file is only their order.
//!
//! Photos are decoded and segmented one at a time elsewhere (in workers);
//! this stage receives their small silhouettes.

mod inputs;
mod remeasure;

pub use inputs::{check_photo_count, check_same_size, ACCURATE_VIEWS, MIN_VIEWS};
pub use remeasure::{aop_file, remeasure, Remeasure};

use crate::calibrate::{self, initial};
use crate::decode::{DecodePlan, PhotoInfo};
use crate::diagnostics;
use crate::error::Result;
use crate::grid::{Field, Mesh};
use crate::measure::{self, clinic, levels};
use crate::mesh::{self, Smoothing};
use crate::method::hull::{self, HullOptions};
use crate::report::{AxisReport, MeshReport, Report};
use crate::settings::{Method, Settings};
use crate::silhouette::Silhouette;
use std::collections::BTreeMap;

pub struct Output {
    pub mesh: Mesh,
    pub report: Report,
    /// Sections at the report's levels, as (x, z) outlines, for display.
    pub outlines: Vec<Vec<[f64; 2]>>,
    pub field: Field,
    /// Lines to draw on the photos (base line, turntable rim).
    pub overlays: crate::overlay::Overlays,
    /// For measuring again (`remeasure`).
    pub again: Remeasure,
}

/// Run the reconstruction. `now` is a millisecond clock (the WebAssembly
/// build has no `std::time`), used only for the report's timings.
pub fn reconstruct(
    sils: &[Silhouette],
    info: &PhotoInfo,
    plan: &DecodePlan,
    settings: &Settings,
    now: &dyn Fn() -> f64,
) -> Result<Output> {
    reconstruct_with(sils, info, plan, settings, &Scene::default(), now)
}

/// What the photos showed besides the silhouettes.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// The turntable disc's edges, combined over the photos (working px of
    /// the photo camera), when it was in view.
    pub turntable: Option<crate::calibrate::turntable::DiscEdges>,
    /// The photo check's flags (photo_check::check over the photos'
    /// measures), carried into the report.
    pub photo_check: Vec<crate::photo_check::PhotoFlag>,
}

/// `reconstruct`, with what else the photos showed (the turntable).
pub fn reconstruct_with(
    sils: &[Silhouette],
    info: &PhotoInfo,
    plan: &DecodePlan,
    settings: &Settings,
    scene: &Scene,
    now: &dyn Fn() -> f64,
) -> Result<Output> {
    let mut warnings = Vec::new();
    let mut timings = BTreeMap::new();
    let mut t = now();
    let mut lap = |name: &str, timings: &mut BTreeMap<String, f64>| {
        let n = now();
        timings.insert(name.to_string(), n - t);
        t = n;
    };
    inputs::check_inputs(sils, settings, &mut warnings)?;
    let (photo_camera, mut camera_report) = initial::initial_camera(sils, info, plan, settings, &mut warnings)?;
    let cal = calibrate::calibrate(sils, photo_camera, settings, scene, &mut camera_report, &mut warnings)?;
    let (camera, turn, est) = (cal.camera, &cal.turn, &cal.axis);
    let sils = &cal.silhouettes[..];
    diagnostics::axis_warnings(est, sils, &mut warnings);
    diagnostics::segmentation_warnings(sils, &mut warnings);
    lap("calibrate", &mut timings);

    let vox = settings.voxel_mm.unwrap_or_else(|| hull::default_voxel(&camera, &cal.bounds));
    let field = match settings.method {
        Method::Hull => hull::carve(sils, &camera, turn, &HullOptions { voxel_mm: vox, slack: true })?,
        Method::Fbp => crate::method::fbp::reconstruct_field(sils, &camera, turn, settings)?,
    };
    lap("reconstruct", &mut timings);
    let smoothing = Smoothing { iterations: settings.smoothing };
    let mesh = mesh::mesh_solid(&field, 0.0, &smoothing)?;
    let closed = mesh::check_closed(&mesh).is_ok();
    if !closed {
        warnings.push(crate::messages::MESH_NOT_CLOSED.plain());
    }
    lap("mesh", &mut timings);

    let height = measure::height_mm(&mesh, 0.0);
    let volume = measure::volume_mm3(&mesh);
    let unseen_above = levels::flat_top(&mesh, &camera, height, &mut warnings);
    let measured = clinic::measure(&mesh, height, volume, unseen_above, &settings.measuring)?;
    warnings.extend(measured.warnings.iter().cloned());
    lap("measure", &mut timings);

    let scale = plan.scale(info.width, info.height);
    let report = Report {
        tomolimb: env!("CARGO_PKG_VERSION"),
        method: settings.method.name(),
        views: sils.len(),
        direction: cal.direction.direction.name(),
        direction_source: cal.direction.source,
        height_mm: height,
        volume_ml: volume / 1000.0,
        measurements: measured.measurements,
        view_angles_deg: turn.degrees(),
        view_angles_source: cal.turn_report.source,
        view_angle_sigma_deg: cal.turn_report.sigma_deg.clone(),
        step_deg: cal.turn_report.step_deg,
        step_source: cal.turn_report.step_source,
        axis: AxisReport {
            column: crate::rectify::to_photo(&camera, &cal.photo_camera, est.column, camera.cy())
                .map_or(est.column, |p| p.0)
                * scale,
            tilt_deg: est.tilt_rad().to_degrees(),
            offset_mm: camera.axis_offset_mm,
            residual_px: est.residual_px,
        },
        mm_per_px: camera.mm_per_px_at_axis(),
        voxel_mm: vox,
        threshold_mode: match settings.threshold {
            crate::segment::ThresholdMode::Otsu => "otsu".to_string(),
            crate::segment::ThresholdMode::Auto => "auto".to_string(),
            crate::segment::ThresholdMode::Fixed(t) => t.to_string(),
        },
        thresholds: sils.iter().map(|s| s.threshold).collect(),
        photos: sils.iter().map(|s| s.name.clone()).collect(),
        rig: crate::rig::Rig {
            tomolimb_rig: Some(crate::rig::RIG_VERSION),
            name: settings.rig.as_ref().and_then(|r| r.name.clone()),
            turntable_diameter_mm: settings.turntable_diameter_mm,
            turntable_thickness_mm: settings.turntable_thickness_mm,
            distance_mm: cal.photo_camera.distance_mm(),
            camera_height_mm: cal.photo_camera.distance_mm().map(|_| cal.photo_camera.camera_height_mm),
            focal_px: camera_report.focal_px,
            focal_photo_width: camera_report.focal_px.map(|_| info.width as f64),
            focal_photo_height: camera_report.focal_px.map(|_| info.height as f64),
            // What was measured, not what was assumed: a k1 of 0 or a
            // direction kept only for want of evidence would hold the next
            // run to it, where the photos could have found it.
            k1: (camera_report.distortion_source != "none assumed").then_some(cal.photo_camera.k1),
            k2: (camera_report.distortion_source != "none assumed").then_some(cal.photo_camera.k2),
            pitch_deg: None,
            roll_deg: None,
            direction: (cal.direction.source != "assumed").then(|| cal.direction.direction.name().to_string()),
            step_deg: (cal.turn_report.step_source != "one turn").then_some(cal.turn_report.step_deg),
            background: settings.rig.as_ref().and_then(|r| r.background.clone()),
        },
        camera: camera_report,
        mesh: MeshReport { vertices: mesh.positions.len(), triangles: mesh.triangles.len(), closed },
        warnings: warnings.iter().map(ToString::to_string).collect(),
        messages: warnings,
        photo_check: scene.photo_check.clone(),
        timings_ms: timings,
    };
    let overlays = crate::overlay::overlays(&cal, scale);
    let again = Remeasure::new(unseen_above, volume, measured.warnings);
    Ok(Output { mesh, report, outlines: measured.outlines, field, overlays, again })
}
