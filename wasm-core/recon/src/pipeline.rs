//! From silhouettes to a measured mesh: camera model, turntable axis,
//! direction, reconstruction (hull or fbp), mesh, measurements, warnings.
//!
//! Photos are decoded and segmented one at a time elsewhere (in workers);
//! this stage receives their small silhouettes.

use crate::axis::{self, AxisEstimate};
use crate::camera::{focal_px_from_35mm, Camera, Direction, Projection};
use crate::decode::{DecodePlan, PhotoInfo};
use crate::error::{ReconError, Result};
use crate::grid::{Field, Mesh};
use crate::hull::{self, HullOptions};
use crate::mesh::{self, Smoothing};
use crate::measure;
use crate::report::{AxisReport, CameraReport, Level, MeshReport, Report};
use crate::settings::{DirectionChoice, Method, Settings};
use crate::silhouette::Silhouette;
use std::collections::BTreeMap;

/// Fewest photos accepted: below this the hull is a crude polygon.
pub const MIN_VIEWS: usize = 8;
/// Below this many views the stated accuracy (1%) is not reached.
pub const ACCURATE_VIEWS: usize = 24;

/// Focal length in pixels of the original photo, and where it came from.
pub fn focal_full_px(info: &PhotoInfo, settings: &Settings) -> (Option<f64>, &'static str) {
    if let Some(f) = settings.focal_px {
        return (Some(f), "user");
    }
    match info.focal_35mm {
        Some(f35) => (Some(focal_px_from_35mm(f35, info.width, info.height)), "exif"),
        None => (None, "none"),
    }
}

/// Choose the working resolution: about `working_mm_per_px` at the axis
/// (0.5 mm by default, never coarser than 0.6 mm when calibrated), or the
/// exact width asked for.
pub fn plan_decode(info: &PhotoInfo, settings: &Settings) -> Result<DecodePlan> {
    if let Some(w) = settings.working_width {
        if w > info.width {
            return Err(ReconError::parameter(
                "working width",
                format!("{w} px is wider than the photos ({} px)", info.width),
            ));
        }
        return Ok(DecodePlan { factor: (info.width / w).max(1), exact_width: Some(w) });
    }
    let (focal, _) = focal_full_px(info, settings);
    // Calibration errors now, before any photo is decoded.
    if settings.distance_mm.is_some() && focal.is_none() {
        return Err(ReconError::parameter(
            "--focal-px",
            "is needed with --distance-mm: the photos carry no EXIF FocalLengthIn35mmFilm, so give the focal length in pixels",
        ));
    }
    if settings.distance_mm.is_none() && settings.reference_height_mm.is_none() {
        return Err(ReconError::parameter(
            "--distance-mm",
            "is needed (with the camera height and a focal length), or give --reference-height-mm, the measured height of the object, for the orthographic model",
        ));
    }
    let factor = match (settings.distance_mm, focal) {
        (Some(d), Some(f)) => {
            let full = d / f;
            // fbp reconstructs every image row: 1 mm per pixel keeps it to
            // seconds (the thesis itself worked at 309 px, about 3 mm).
            let target = match settings.method {
                Method::Fbp => settings.working_mm_per_px.max(1.0),
                Method::Hull => settings.working_mm_per_px.min(0.6),
            };
            ((target / full).floor() as usize).max(1)
        }
        _ => (info.width.max(info.height).div_ceil(1600)).max(1),
    };
    Ok(DecodePlan { factor, exact_width: None })
}

pub struct Output {
    pub mesh: Mesh,
    pub report: Report,
    /// Sections at the report's levels, as (x, z) outlines, for display.
    pub outlines: Vec<Vec<[f64; 2]>>,
    pub field: Field,
}

/// Edges of the working image the silhouette touches: (left, right, top, bottom).
fn touching(s: &Silhouette) -> (bool, bool, bool, bool) {
    let col = |c: usize| (0..s.h).any(|r| s.mask[r * s.w + c] != 0);
    let row = |r: usize| s.mask[r * s.w..(r + 1) * s.w].iter().any(|&m| m != 0);
    (
        s.x0 == 0 && col(0),
        s.x0 + s.w == s.width && col(s.w - 1),
        s.y0 == 0 && row(0),
        s.y0 + s.h == s.height && row(s.h - 1),
    )
}

fn check_inputs(sils: &[Silhouette], settings: &Settings, warnings: &mut Vec<String>) -> Result<()> {
    if sils.is_empty() {
        return Err(ReconError::reconstruction("no photos were given"));
    }
    if sils.len() < MIN_VIEWS {
        return Err(ReconError::reconstruction(format!(
            "only {} photos were given; tomolimb needs at least {MIN_VIEWS} views of a full turn (36 at 10 degree steps is best)",
            sils.len()
        )));
    }
    if let Some(v) = settings.views {
        if v != sils.len() {
            return Err(ReconError::parameter(
                "--views",
                format!("says {v} views but {} photos were given", sils.len()),
            ));
        }
    }
    let (w, h) = (sils[0].width, sils[0].height);
    for s in sils {
        if (s.width, s.height) != (w, h) {
            return Err(ReconError::input(
                &s.name,
                format!("is {} x {} after reduction, unlike the first photo ({w} x {h}); all photos must be the same size", s.width, s.height),
            ));
        }
        let (l, r, t, b) = touching(s);
        if l || r || t || b {
            let side = if t { "top" } else if l { "left" } else if r { "right" } else { "bottom" };
            return Err(ReconError::input(
                &s.name,
                format!("the object touches the {side} edge of the photo, so part of it is cut off; move the camera back or centre the object"),
            ));
        }
    }
    if sils.len() < ACCURATE_VIEWS {
        warnings.push(format!(
            "only {} views: with fewer than {ACCURATE_VIEWS} the volume and circumferences can be off by more than 1%; take 36 photos at 10 degree steps",
            sils.len()
        ));
    }
    Ok(())
}

/// Build the camera from the calibration; estimates what can be estimated.
fn build_camera(
    sils: &[Silhouette],
    info: &PhotoInfo,
    plan: &DecodePlan,
    settings: &Settings,
    warnings: &mut Vec<String>,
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
        photo_width: info.width,
        photo_height: info.height,
        working_width: w,
        working_height: h,
    };
    let camera = match settings.distance_mm {
        Some(d) => {
            let f_full = focal_full.ok_or_else(|| {
                ReconError::parameter(
                    "--focal-px",
                    "is needed with --distance-mm: the photos carry no EXIF FocalLengthIn35mmFilm, so give the focal length in pixels",
                )
            })?;
            let f = f_full / scale;
            let camera_height = match settings.camera_height_mm {
                Some(ch) => ch,
                None => {
                    // The near edge of the base is the lowest silhouette row;
                    // it sits about one base radius in front of the axis.
                    let mid = sils.iter().filter_map(|s| s.row_extent(bottom.saturating_sub(2))).map(|(l, r)| r - l).fold(0.0, f64::max);
                    let r_base = 0.5 * mid * d / f;
                    let est = (base_row - cy) * (d - r_base) / f;
                    report.camera_height_source = "estimated";
                    warnings.push(format!(
                        "camera height not given; estimated {est:.0} mm from the base of the object (type the measured height for best accuracy)"
                    ));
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
            }
        }
        None => {
            let r = settings.reference_height_mm.ok_or_else(|| {
                ReconError::parameter(
                    "--distance-mm",
                    "is needed (with the camera height and a focal length), or give --reference-height-mm, the measured height of the object, for the orthographic model",
                )
            })?;
            let px = base_row - top as f64;
            let mmpp = r / px;
            report.model = "orthographic";
            report.camera_height_source = "from the base row";
            Camera {
                width: w,
                height: h,
                projection: Projection::Orthographic { mm_per_px: mmpp },
                camera_height_mm: (base_row - cy) * mmpp,
                axis_offset_mm: 0.0,
                axis_tilt_rad: 0.0,
            }
        }
    };
    report.camera_height_mm = camera.camera_height_mm;
    Ok((camera, report))
}

/// Within this distance of the tip the photos cannot resolve a rounded end
/// well (its sections are small and seen nearly edge-on): default levels
/// stop there, and levels asked for there carry a warning.
pub const TIP_MM: f64 = 10.0;

/// Default measurement levels: every 20 mm from the base, up to TIP_MM
/// below the top.
pub fn default_levels(height_mm: f64) -> Vec<f64> {
    let mut v = Vec::new();
    let mut y = 20.0;
    while y <= height_mm - TIP_MM {
        v.push(y);
        y += 20.0;
    }
    v
}

/// Pick the voxel size: fine enough for sub-percent circumferences, coarse
/// enough to stay within the time budget on a modest laptop.
fn default_voxel(camera: &Camera, b: &hull::Bounds) -> f64 {
    let mmpp = camera.mm_per_px_at_axis();
    // Aim for ~2.5 million nodes: sub-voxel surfaces make 1-1.5 mm voxels
    // accurate to a fraction of a percent on limb-sized objects.
    let vol = (2.0 * b.radius_mm).powi(2) * b.top_mm.max(1.0);
    let by_budget = (vol / 2.5e6).cbrt();
    by_budget.max(mmpp * 1.5).max(0.5).min(2.0)
}

fn choose_direction(
    sils: &[Silhouette],
    camera: &Camera,
    settings: &Settings,
    vox: f64,
) -> Result<(Direction, &'static str)> {
    match settings.direction {
        DirectionChoice::Fixed(d) => Ok((d, "user")),
        DirectionChoice::Auto => {
            // The wrong direction makes the views disagree, so they carve
            // away more: the direction with the larger hull is the one whose
            // silhouettes agree.
            let coarse = HullOptions { voxel_mm: (vox * 3.0).max(3.0) };
            let ccw = hull::node_volume(&hull::carve(sils, camera, Direction::Ccw, &coarse)?);
            let cw = hull::node_volume(&hull::carve(sils, camera, Direction::Cw, &coarse)?);
            Ok((if cw > ccw { Direction::Cw } else { Direction::Ccw }, "auto"))
        }
    }
}

/// Let the photos correct the camera height: the base sits on y = 0, and
/// a tape-measured height is only good to a millimetre or so, which near a
/// rounded tip is a percent of circumference (see `base`). Kept as typed,
/// with a warning, when the views disagree about the base (no clear bottom,
/// the turntable itself in the silhouettes) or the correction is
/// implausibly large.
fn refine_camera_height(
    sils: &[Silhouette],
    camera: &mut Camera,
    report: &mut CameraReport,
    settings: &Settings,
    direction: Direction,
    b: &hull::Bounds,
    warnings: &mut Vec<String>,
) {
    if !matches!(camera.projection, Projection::Pinhole { .. }) {
        return;
    }
    let given = camera.camera_height_mm;
    let typed = settings.camera_height_mm.is_some();
    let Some(fit) = crate::base::fit_camera_height(sils, camera, direction, b) else {
        if typed {
            warnings.push("the base of the object is not flat or not clear in the photos, so the camera height is used as typed (it cannot be checked)".to_string());
        }
        return;
    };
    let h = fit.camera_height_mm;
    let limit = (0.2 * given.abs()).max(20.0);
    if fit.spread_mm > 1.5 || (typed && (h - given).abs() > limit) || h <= 0.0 {
        if typed {
            warnings.push(format!(
                "the photos do not agree on where the base of the object is (they suggest a camera height of {h:.0} mm, spread {:.1} mm, against {given:.0} mm typed); the typed height is used: check it, and that the base is visible against the background",
                fit.spread_mm
            ));
        }
        return;
    }
    if typed {
        if (h - given).abs() > 3.0 {
            warnings.push(format!(
                "the base of the object puts the camera {h:.1} mm above the turntable, not {given:.1} mm as typed; {h:.1} mm is used (check the tape measurement)"
            ));
        }
        report.camera_height_source = "refined from the base";
        report.camera_height_given_mm = Some(given);
    } else {
        report.camera_height_source = "estimated from the base";
        if let Some(w) = warnings.iter_mut().find(|w| w.starts_with("camera height not given")) {
            *w = format!("camera height not given; estimated {h:.1} mm from the base of the object (type the measured height to have it checked)");
        }
    }
    camera.camera_height_mm = h;
    report.camera_height_mm = h;
}

fn axis_warnings(est: &AxisEstimate, sils: &[Silhouette], warnings: &mut Vec<String>) {
    let n = sils.len();
    let mut sorted: Vec<f64> = est.pair_disagreement_px.iter().copied().filter(|v| v.is_finite()).collect();
    sorted.sort_by(|a, b| a.total_cmp(b));
    if sorted.is_empty() {
        return;
    }
    let median = sorted[sorted.len() / 2];
    // Perspective makes opposite views differ by a few pixels even on a
    // perfect turntable; only clear outliers mean a moved object.
    let limit = (4.0 * median).max(6.0);
    let bad: Vec<&str> = est
        .pair_disagreement_px
        .iter()
        .enumerate()
        .filter(|(_, v)| **v > limit)
        .map(|(k, _)| sils[k].name.as_str())
        .collect();
    if !bad.is_empty() && bad.len() < n {
        warnings.push(format!(
            "silhouettes disagree with the opposite views in {} (by more than {limit:.1} px): the object may have moved on the turntable, or photos are missing or out of order",
            bad.join(", ")
        ));
    }
    if median > 8.0 {
        warnings.push(format!(
            "opposite views are not mirror images (median disagreement {median:.1} px): the turntable may have moved, or the photos do not cover one full turn"
        ));
    }
}

fn segmentation_warnings(sils: &[Silhouette], warnings: &mut Vec<String>) {
    let n = sils.len();
    for k in 0..n {
        let a = sils[k].area_px as f64;
        let b = sils[(k + 1) % n].area_px as f64;
        let ta = sils[k].threshold;
        let tb = sils[(k + 1) % n].threshold;
        if a.max(b) > 1.35 * a.min(b) || (ta - tb).abs() > 40.0 {
            warnings.push(format!(
                "segmentation changed a lot between {} and {} (area {:.0} vs {:.0} px, threshold {ta:.0} vs {tb:.0}): check those photos' outlines",
                sils[k].name,
                sils[(k + 1) % n].name,
                a,
                b
            ));
        }
    }
}

/// A flat distal end above the camera is never seen: every photo looks at
/// it from below, so the hull closes it with a roof of the cameras' rays,
/// which rises only (top - h) r / (d - r) above the rim. A rounded end
/// closes over a depth comparable to its radius. So the top is flagged as
/// unseen when the hull's sections reach 90% of their radius within 1.5
/// roof heights of the top. Returns the height above which nothing is
/// measured.
fn flat_top(mesh: &Mesh, camera: &Camera, height: f64, warnings: &mut Vec<String>) -> Option<f64> {
    let Projection::Pinhole { distance_mm, .. } = camera.projection else { return None };
    let above = height - camera.camera_height_mm;
    if above <= 0.0 {
        return None;
    }
    let probe = (0.5 * above).min(40.0);
    // Only the top of the mesh matters here: cut it out once.
    let floor = (height - probe - 1.0) as f32;
    let top = Mesh {
        positions: mesh.positions.clone(),
        triangles: mesh
            .triangles
            .iter()
            .filter(|t| t.iter().any(|&i| mesh.positions[i as usize][1] >= floor))
            .copied()
            .collect(),
    };
    let radius_at = |depth: f64| -> f64 {
        measure::section(&top, height - depth).map(|s| (s.area_mm2 / std::f64::consts::PI).sqrt()).unwrap_or(0.0)
    };
    let r_ref = radius_at(probe);
    if r_ref <= 0.0 {
        return None;
    }
    let roof = above * r_ref / (distance_mm - r_ref).max(1.0);
    let mut depth = 0.5;
    while depth < probe && radius_at(depth) < 0.9 * r_ref {
        depth += 0.5;
    }
    if depth > 1.5 * roof {
        return None;
    }
    let rim = height - roof;
    warnings.push(format!(
        "the top of the object looks flat and is above the camera ({:.0} mm high), so no photo sees it: the top {:.0} mm of the model and its height are not reliable; raise the camera to the top of the object, or measure the length with a tape",
        camera.camera_height_mm, roof
    ));
    Some((rim - 1.0).max(0.0))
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
    let mut warnings = Vec::new();
    let mut timings = BTreeMap::new();
    let mut t = now();
    let mut lap = |name: &str, timings: &mut BTreeMap<String, f64>| {
        let n = now();
        timings.insert(name.to_string(), n - t);
        t = n;
    };
    check_inputs(sils, settings, &mut warnings)?;
    let (mut camera, mut camera_report) = build_camera(sils, info, plan, settings, &mut warnings)?;
    let est = axis::estimate(sils)?;
    est.apply(&mut camera);
    axis_warnings(&est, sils, &mut warnings);
    segmentation_warnings(sils, &mut warnings);
    lap("geometry", &mut timings);

    let b = hull::bounds(sils, &camera)?;
    let vox = settings.voxel_mm.unwrap_or_else(|| default_voxel(&camera, &b));
    let (direction, direction_source) = choose_direction(sils, &camera, settings, vox)?;
    lap("direction", &mut timings);
    refine_camera_height(sils, &mut camera, &mut camera_report, settings, direction, &b, &mut warnings);
    lap("base", &mut timings);

    let field = match settings.method {
        Method::Hull => hull::carve(sils, &camera, direction, &HullOptions { voxel_mm: vox })?,
        Method::Fbp => crate::fbp_method::reconstruct_field(sils, &camera, direction, settings)?,
    };
    lap("reconstruct", &mut timings);
    let smoothing = Smoothing { iterations: settings.smoothing };
    let mesh = mesh::mesh_solid(&field, 0.0, &smoothing)?;
    let closed = mesh::check_closed(&mesh).is_ok();
    if !closed {
        warnings.push("the mesh is not closed; the volume may be wrong".to_string());
    }
    lap("mesh", &mut timings);

    let height = measure::height_mm(&mesh, 0.0);
    let unseen_above = flat_top(&mesh, &camera, height, &mut warnings);
    let volume = measure::volume_mm3(&mesh);
    let levels_asked = settings.levels_mm.clone().unwrap_or_else(|| default_levels(height));
    let mut levels = Vec::new();
    let mut outlines = Vec::new();
    let mut above = Vec::new();
    let mut unseen = Vec::new();
    for &y in &levels_asked {
        if unseen_above.is_some_and(|u| y > u) {
            unseen.push(format!("{y}"));
            continue;
        }
        match measure::section(&mesh, y) {
            Some(s) if y < height => {
                levels.push(Level {
                    height_mm: y,
                    circumference_mm: s.circumference_mm,
                    area_mm2: s.area_mm2,
                    width_a_mm: s.width_a_mm,
                    width_b_mm: s.width_b_mm,
                });
                outlines.push(s.outline);
            }
            _ => above.push(format!("{y}")),
        }
    }
    if !above.is_empty() {
        warnings.push(format!(
            "levels {} mm are above the model ({height:.1} mm high) and were not measured",
            above.join(", ")
        ));
    }
    let near_tip: Vec<String> = levels.iter().filter(|l| l.height_mm > height - TIP_MM).map(|l| format!("{}", l.height_mm)).collect();
    if !near_tip.is_empty() {
        warnings.push(format!(
            "levels {} mm are within {TIP_MM:.0} mm of the tip, where the photos cannot resolve the rounded end well: expect errors of a few percent there",
            near_tip.join(", ")
        ));
    }
    if !unseen.is_empty() {
        warnings.push(format!(
            "levels {} mm are in the top part no photo sees and were not measured",
            unseen.join(", ")
        ));
    }
    lap("measure", &mut timings);

    let scale = plan.scale(info.width, info.height);
    let report = Report {
        tomolimb: env!("CARGO_PKG_VERSION"),
        method: settings.method.name(),
        views: sils.len(),
        direction: direction.name(),
        direction_source,
        height_mm: height,
        volume_ml: volume / 1000.0,
        levels,
        axis: AxisReport {
            column: est.column * scale,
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
        camera: camera_report,
        mesh: MeshReport { vertices: mesh.positions.len(), triangles: mesh.triangles.len(), closed },
        warnings,
        timings_ms: timings,
    };
    Ok(Output { mesh, report, outlines, field })
}
