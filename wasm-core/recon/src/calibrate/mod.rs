//! What the photos say about the set-up, before anything is reconstructed:
//! the camera's pose (pitch, and its height above the turntable, from the
//! object's base), the turntable axis, the turn direction and the views'
//! angles. The result is a level camera and silhouettes rectified into it,
//! which the reconstruction methods take as they are.
//!
//! The order matters and repeats: the base outline comes from a hull, the
//! hull needs the camera, so the camera is refined from the base and the
//! hull rebuilt, two or three times (each pass moves the estimate by a
//! fraction of the one before).

pub mod angles;
pub mod consistency;
pub mod direction;
pub mod from_base;
pub mod initial;
pub mod turntable;

use crate::axis::{self, AxisEstimate};
use crate::camera::{Camera, Direction, Projection, Turn};
use crate::error::Result;
use crate::messages::{self, Message};
use crate::method::hull::{self, Bounds, Carver, HullOptions};
use crate::msg;
use crate::pipeline::Scene;
use crate::rectify::rectify;
use crate::report::CameraReport;
use crate::settings::Settings;
use crate::silhouette::Silhouette;
use direction::DirectionCheck;
use from_base::{BasePose, PASSES_MM};

/// The calibrated set-up.
pub struct Calibration {
    /// The camera the photos were taken with, as calibrated.
    pub photo_camera: Camera,
    /// Its level, distortion-free equivalent, with the turntable axis: the
    /// camera every reconstruction method works with.
    pub camera: Camera,
    /// The silhouettes, rectified into `camera`.
    pub silhouettes: Vec<Silhouette>,
    pub axis: AxisEstimate,
    pub bounds: Bounds,
    pub turn: Turn,
    pub turn_report: TurnReport,
    pub direction: DirectionCheck,
    /// What the base said, when it could say anything.
    pub base: Option<BasePose>,
    /// What the turntable said, when it was in view.
    pub turntable: Option<turntable::DiscFit>,
}

/// Largest correction of a typed camera height accepted from the base, as
/// (mm, fraction of the height): beyond it the base is more likely unclear
/// than the tape that wrong.
const HEIGHT_LIMIT: (f64, f64) = (20.0, 0.2);
/// A correction larger than this is worth telling the user, mm.
const HEIGHT_NOTE_MM: f64 = 3.0;
/// The views must agree on the base to this, mm (robust spread).
const MAX_SPREAD_MM: f64 = 1.5;
/// Pitches beyond this are not a tripod a little off level, degrees.
const MAX_PITCH_DEG: f64 = 20.0;
/// A fitted pitch less certain than this is not used, degrees.
const MAX_PITCH_SIGMA_DEG: f64 = 0.5;

/// A step found from the hull replaces an even turn only when it differs
/// by more than this fraction and its hull is larger by more than
/// STEP_MIN_GAIN.
const STEP_MIN_CHANGE: f64 = 0.004;
const STEP_MIN_GAIN: f64 = 0.002;
/// A photo whose outline loses more than this share to the consistency
/// check is named.
const HEAVY_CUT: f64 = 0.03;
/// Views further than this from an even step are named, degrees.
const FAR_OFF_DEG: f64 = 3.0;

/// What calibration says about the turn, for the report.
#[derive(Clone, Debug, PartialEq)]
pub struct TurnReport {
    pub source: &'static str,
    pub step_source: &'static str,
    pub step_deg: f64,
    /// Standard error of each view's angle, degrees (-1 where undetermined).
    pub sigma_deg: Vec<f64>,
}

/// The least error claimed for a pose from the turntable, degrees (what the
/// rendered sets show, whatever the fit's own error says).
const TURNTABLE_POSE_FLOOR_DEG: f64 = 0.15;
/// A focal length from the turntable further than this from EXIF's (or the
/// one given) means a diameter or distance typed wrong.
const FOCAL_CHECK: f64 = 0.04;

/// The camera's pose from the turntable's edges: with its diameter known,
/// the focal length is fitted at the typed distance (or the distance at
/// the EXIF focal length, then the focal length there), which keeps the
/// distance over the focal length, the scale, right whatever EXIF's
/// rounding; without the diameter, the pose alone, and the diameter is
/// reported for the user to measure.
fn turntable_pose(
    edges: &turntable::DiscEdges,
    camera: &Camera,
    settings: &Settings,
    warnings: &mut Vec<Message>,
) -> Option<turntable::DiscFit> {
    use turntable::Scale;
    let Projection::Pinhole { focal_px, distance_mm } = camera.projection else { return None };
    let start = {
        let mut c = *camera;
        if settings.pitch_deg.is_none() && c.pitch_rad == 0.0 {
            // A level start lies on the right side of the fit's valleys
            // for the pitches a tripod has.
            c.pitch_rad = 3f64.to_radians();
        }
        c
    };
    // The lens's distortion, when not given, from the disc's rims (only
    // with the diameter known: the size then pins the scale, and what is
    // left of the rims' shape is the lens).
    let free_k1 = settings.k1.is_none();
    let Some(r) = settings.turntable_diameter_mm.map(|d| 0.5 * d) else {
        let f = turntable::fit(edges, &start, Scale::Radius, settings.turntable_thickness_mm, false)?;
        warnings.push(msg!(messages::TURNTABLE_MEASURE_DIAMETER, diameter_mm = 2.0 * f.radius_mm));
        return Some(f);
    };
    // The pose with the photos' focal length first, its distance free: the
    // disc's size then sits in one parameter and the fit settles where
    // pitch, height and scale would otherwise trade along a valley. From
    // there the focal length at the typed distance; a fit straight from
    // the start as well when the distance is typed, and the closer of the
    // two kept.
    let thickness = settings.turntable_thickness_mm;
    let d = turntable::fit(edges, &start, Scale::Distance { radius_mm: r }, thickness, false);
    let from_distance = d.and_then(|d| {
        let mut c = start;
        // The scene as the distance fit saw it, moved to the typed
        // distance: the focal length and the height scale with it.
        let k = if settings.distance_mm.is_some() { distance_mm / d.distance_mm } else { 1.0 };
        c.projection = Projection::Pinhole { focal_px: focal_px * k, distance_mm: d.distance_mm * k };
        c.pitch_rad = d.pitch_rad;
        c.roll_rad = d.roll_rad;
        c.camera_height_mm = d.camera_height_mm * k;
        c.axis_offset_mm = d.centre_x_mm * k;
        turntable::fit(edges, &c, Scale::Focal { radius_mm: r }, thickness, free_k1)
    });
    let direct = if settings.distance_mm.is_some() {
        turntable::fit(edges, &start, Scale::Focal { radius_mm: r }, thickness, free_k1)
    } else {
        None
    };
    let f = match (from_distance, direct) {
        (Some(a), Some(b)) => {
            if b.residual_px < a.residual_px {
                b
            } else {
                a
            }
        }
        (a, b) => a.or(b)?,
    };
    if f.residual_px > MAX_DISC_RESIDUAL_PX {
        warnings.push(msg!(messages::TURNTABLE_EDGE_UNCLEAR, residual_px = f.residual_px));
        return None;
    }
    let change = f.focal_px / focal_px - 1.0;
    if change.abs() > FOCAL_CHECK {
        warnings.push(msg!(
            if change > 0.0 { messages::TURNTABLE_FOCAL_LONGER } else { messages::TURNTABLE_FOCAL_SHORTER },
            diameter_mm = 2.0 * r,
            distance =
                if settings.distance_mm.is_some() { messages::DISTANCE_TYPED } else { messages::DISTANCE_IMPLIED },
            distance_mm = f.distance_mm,
            percent = 100.0 * change.abs()
        ));
    }
    let _ = distance_mm;
    Some(f)
}

/// The share of the hull's volume the per-view angles must keep beyond even
/// steps to be used: on the clinic sets, angles that kept less than this
/// were further from the truth than even steps.
const ANGLES_MIN_GAIN: f64 = 0.002;

/// A disc outline that fits its edge points worse than this (robust
/// scale, px) has followed something else: a cloth's folds, a shadow.
const MAX_DISC_RESIDUAL_PX: f64 = 1.5;

/// Pitches the base cannot tell from zero, degrees, are taken as zero.
const PITCH_ZERO_DEG: f64 = 0.1;

/// The photos seen through a camera: its level equivalent with the
/// turntable axis, the silhouettes rectified into it, where the object is.
struct View {
    camera: Camera,
    level: Camera,
    rect: Vec<Silhouette>,
    est: AxisEstimate,
    bounds: Bounds,
}

/// How a refinement from the base ended.
#[derive(Clone)]
enum Outcome {
    Fitted(BasePose),
    /// The fit was made but is not believable.
    Implausible(BasePose),
    /// The base is not flat with near-vertical sides.
    NotFlat,
    /// Too few views show a clear bottom.
    Unclear,
}

impl View {
    /// Rectify every photo's silhouette into the level equivalent of
    /// `camera` and find the turntable axis there.
    fn new(photos: &[Silhouette], mut camera: Camera, turn: &Turn) -> Result<View> {
        let mut level = camera.level_equivalent();
        let rect: Vec<Silhouette> = photos.iter().map(|s| rectify(s, &camera, &level)).collect();
        let est = axis::estimate(&rect, level.cy(), &turn.angles_rad)?;
        est.apply(&mut level);
        // The axis is a property of the turntable, not of the camera's pose.
        camera.axis_offset_mm = level.axis_offset_mm;
        camera.axis_tilt_rad = level.axis_tilt_rad;
        let bounds = hull::bounds(&rect, &level)?;
        Ok(View { camera, level, rect, est, bounds })
    }

    /// `View::new` in place, the old rectified silhouettes let go first: a
    /// set of them is a few MB a photo, and two at once are the model
    /// worker's peak.
    fn rebuild(&mut self, photos: &[Silhouette], camera: Camera, turn: &Turn) -> Result<()> {
        self.rect = Vec::new();
        *self = View::new(photos, camera, turn)?;
        Ok(())
    }

    /// Fit the camera height (and pitch) from the base a few times, each
    /// pass in the frame the previous one found. `far_start` begins with
    /// sections well above the base, for a height that may be 10 mm off.
    fn refine(&mut self, photos: &[Silhouette], turn: &Turn, fit_pitch: bool, far_start: bool) -> Result<Outcome> {
        let mut last = Outcome::Unclear;
        let first = if far_start { 0 } else { 1 };
        for pass in first..first + 4 {
            let (y_low, y_high) = PASSES_MM[pass.min(1)];
            let carver = Carver::new(&self.rect, &self.level, turn, 1.0).without_slack();
            let step_mm = self.level.mm_per_px_at_axis().clamp(0.25, 2.0);
            let Some(outline) = from_base::base_outline(&carver, &self.bounds, y_low, y_high, step_mm) else {
                break;
            };
            if !outline.is_flat_base() {
                return Ok(Outcome::NotFlat);
            }
            let Some(fit) = from_base::fit_base_pose(photos, &self.camera, turn, &outline, fit_pitch) else { break };
            if std::env::var("TOMOLIMB_DEBUG").is_ok() {
                eprintln!(
                    "pass {pass}: from h {:.2} pitch {:.3}: {fit:?}",
                    self.camera.camera_height_mm,
                    self.camera.pitch_rad.to_degrees()
                );
            }
            if !plausible(&fit, self.camera.camera_height_mm) {
                return Ok(Outcome::Implausible(fit));
            }
            let moved = (fit.camera_height_mm - self.camera.camera_height_mm).abs() > 0.02
                || (fit.pitch_rad - self.camera.pitch_rad).abs() > 0.002f64.to_radians();
            let mut c = self.camera;
            c.camera_height_mm = fit.camera_height_mm;
            c.pitch_rad = fit.pitch_rad;
            self.rebuild(photos, c, turn)?;
            last = Outcome::Fitted(fit);
            if pass > first && !moved {
                break;
            }
        }
        Ok(last)
    }
}

/// Calibrate from the photos' silhouettes (as taken, not rectified) and the
/// camera as the user described it.
pub fn calibrate(
    photos: &[Silhouette],
    mut camera: Camera,
    settings: &Settings,
    scene: &Scene,
    report: &mut CameraReport,
    warnings: &mut Vec<Message>,
) -> Result<Calibration> {
    let n = photos.len();
    let mut report_turn = TurnReport {
        source: "even steps",
        step_source: if settings.step_deg.is_some() { "given" } else { "one turn" },
        sigma_deg: Vec::new(),
        step_deg: 0.0,
    };
    let pinhole = matches!(camera.projection, Projection::Pinhole { .. });
    let typed_height = camera.camera_height_mm;
    let height_typed = settings.camera_height_mm.is_some();
    let mut fit_pitch = pinhole && settings.pitch_deg.is_none();
    // Start the pitch from the base row when the height is typed (the
    // height then pins the base's direction below the horizon).
    if fit_pitch && height_typed {
        if let Some(p) = from_base::pitch_guess(photos, &camera) {
            if p.to_degrees().abs() <= MAX_PITCH_DEG {
                camera.pitch_rad = p;
            }
        }
    }
    // The turntable, when it is in view: the camera's pose, and with its
    // diameter the scale.
    let mut disc = None;
    if let (true, Some(edges)) = (pinhole, &scene.turntable) {
        if let Some(f) = turntable_pose(edges, &camera, settings, warnings) {
            camera.pitch_rad = if settings.pitch_deg.is_some() { camera.pitch_rad } else { f.pitch_rad };
            camera.roll_rad = if settings.roll_deg.is_some() { camera.roll_rad } else { f.roll_rad };
            camera.camera_height_mm = f.camera_height_mm;
            camera.k1 = f.k1;
            camera.projection = Projection::Pinhole { focal_px: f.focal_px, distance_mm: f.distance_mm };
            fit_pitch = false;
            disc = Some(f);
        }
    }
    if disc.is_none() && settings.distance_mm.is_none() && settings.turntable_diameter_mm.is_some() {
        return Err(crate::error::ReconError::parameter("distance_mm", messages::DISTANCE_NEEDED_NO_TURNTABLE.plain()));
    }
    let nominal = std::f64::consts::TAU / n.max(1) as f64;
    let mut step = settings.step_deg.map(f64::to_radians).unwrap_or(nominal);
    let mut view = View::new(photos, camera, &Turn::with_step(n, step, Direction::Ccw))?;
    let vox = settings.voxel_mm.unwrap_or_else(|| hull::default_voxel(&view.level, &view.bounds));
    let coarse = (vox * 3.0).max(3.0);
    let mut said = Vec::new();
    let mut check = direction::choose_direction(&view.rect, &view.level, settings, step, vox, &mut said)?;
    // A set that turns more or less than once: the step whose hull is
    // largest, when it clearly beats an even turn.
    if settings.step_deg.is_none() {
        let y_min = 0.25 * view.bounds.top_mm;
        let (s, v, v0) = angles::step_from_hull(&view.rect, &view.level, check.direction, nominal, coarse, y_min)?;
        if (s / nominal - 1.0).abs() > STEP_MIN_CHANGE && v > v0 * (1.0 + STEP_MIN_GAIN) {
            step = s;
            said.clear();
            check = direction::choose_direction(&view.rect, &view.level, settings, step, vox, &mut said)?;
            warnings.push(msg!(
                messages::TURN_NOT_360,
                total_deg = step.to_degrees() * n as f64,
                step_deg = step.to_degrees(),
                nominal_deg = nominal.to_degrees()
            ));
            report_turn.step_source = "from the silhouettes";
        }
    }
    warnings.append(&mut said);
    report_turn.step_deg = step.to_degrees();
    // Each view's own angle (a hand-turned table is off by a degree or two).
    let sign = check.direction.sign();
    let mut turn = Turn::with_step(n, step, check.direction);
    if let Some(fit) = angles::estimate(&view.rect, Some(step)) {
        report_turn.sigma_deg =
            fit.sigma_rad.iter().map(|s| if s.is_finite() { s.to_degrees() } else { -1.0 }).collect();
        let mut found = turn.clone();
        for (k, a) in found.angles_rad.iter_mut().enumerate() {
            *a = sign * (k as f64 * step + fit.offsets_rad[k]);
        }
        // The angles stand only if the photos agree better with them: the
        // hull carved with the right angles keeps more (a wrong angle carves
        // the model away where the views disagree). An evenly turned set of
        // a nearly round limb can give offsets that pass the trajectories'
        // own test and carve 1% of the volume away.
        let agrees = fit.significant && {
            let opts = HullOptions { voxel_mm: coarse, slack: false };
            let y_min = 0.25 * view.bounds.top_mm;
            let v_even = hull::soft_volume_above(&hull::carve(&view.rect, &view.level, &turn, &opts)?, y_min);
            let v_found = hull::soft_volume_above(&hull::carve(&view.rect, &view.level, &found, &opts)?, y_min);
            v_found > v_even * (1.0 + ANGLES_MIN_GAIN)
        };
        if agrees {
            turn = found;
            report_turn.source = "from the silhouettes";
            let far: Vec<String> = (0..n)
                .filter(|&k| fit.offsets_rad[k].to_degrees().abs() > FAR_OFF_DEG)
                .map(|k| format!("{} ({:+.1})", photos[k].name, fit.offsets_rad[k].to_degrees()))
                .collect();
            if !far.is_empty() {
                warnings.push(msg!(messages::PHOTOS_FAR_OFF_TURN, photos = far.join(", ")));
            }
        }
    }
    view.rebuild(photos, view.camera, &turn)?;

    // What only one photo takes for the model (its shadow on the
    // turntable, a glint) goes, before the base is read.
    let (cleaned, cut) = consistency::clean(photos, &view.camera, &view.level, &view.rect, &turn)?;
    let photos = &cleaned[..];
    let heavy: Vec<String> = (0..n)
        .filter(|&k| cut[k] > HEAVY_CUT)
        .map(|k| format!("{} ({:.0}%)", photos[k].name, 100.0 * cut[k]))
        .collect();
    if !heavy.is_empty() {
        warnings.push(msg!(messages::OUTLINE_PARTS_LEFT_OUT, photos = heavy.join(", ")));
    }
    view.rebuild(photos, view.camera, &turn)?;

    let mut base = None;
    if pinhole {
        let start = view.camera;
        let mut outcome = view.refine(photos, &turn, fit_pitch, true)?;
        // A pitch the photos cannot tell from zero is taken as zero: the
        // base then gives the height alone, to a fraction of a millimetre
        // (with the pitch free, edge biases of a few tenths of a pixel
        // slide height and pitch together along a valley of equally good
        // fits, about a millimetre and 0.1 degree long).
        if let Outcome::Fitted(fit) = outcome.clone() {
            if fit.pitch_fitted && fit.pitch_rad.abs() < (3.0 * fit.pitch_noise_rad).max(PITCH_ZERO_DEG.to_radians()) {
                view.camera.pitch_rad = 0.0;
                view.rebuild(photos, view.camera, &turn)?;
                outcome = view.refine(photos, &turn, false, false)?;
                if let Outcome::Fitted(f) = &mut outcome {
                    f.pitch_sigma_rad = fit.pitch_sigma_rad;
                    f.pitch_zeroed = true;
                }
            }
        }
        match outcome {
            Outcome::Fitted(fit) => base = Some(fit),
            other => {
                // Back to what was given (or guessed), and say why.
                let mut c = start;
                if height_typed {
                    c.camera_height_mm = typed_height;
                }
                if fit_pitch {
                    c.pitch_rad = 0.0;
                }
                view.rebuild(photos, c, &turn)?;
                explain_unfitted(&other, typed_height, height_typed, fit_pitch, warnings);
            }
        }
    }
    let View { camera, level, rect, est, bounds } = view;
    if let Some(fit) = &base {
        apply_base(fit, typed_height, height_typed, report, warnings);
    }
    report.camera_height_mm = camera.camera_height_mm;
    report.pitch_deg = camera.pitch_rad.to_degrees();
    report.roll_deg = camera.roll_rad.to_degrees();
    if let Some(f) = &disc {
        if settings.pitch_deg.is_none() {
            report.pitch_source = "from the turntable";
            report.pitch_sigma_deg = Some(f.pitch_sigma_rad.to_degrees().max(TURNTABLE_POSE_FLOOR_DEG));
        }
        if settings.roll_deg.is_none() {
            report.roll_source = "from the turntable";
        }
        if f.k1_sigma > 0.0 {
            report.k1 = f.k1;
            report.distortion_source = "from the turntable";
        }
        if base.is_none() {
            report.camera_height_source = "from the turntable";
        }
        if settings.turntable_diameter_mm.is_some() {
            let full = report.photo_width as f64 / report.working_width.max(1) as f64;
            report.focal_px = Some(f.focal_px * full);
            report.focal_source = "from the turntable";
            report.distance_mm = Some(f.distance_mm);
        }
    }
    Ok(Calibration {
        photo_camera: camera,
        camera: level,
        silhouettes: rect,
        axis: est,
        bounds,
        turn,
        turn_report: report_turn,
        direction: check,
        base,
        turntable: disc,
    })
}

/// Whether a base fit can be believed, starting from a camera `from` mm
/// above the turntable.
fn plausible(fit: &BasePose, from: f64) -> bool {
    let h = fit.camera_height_mm;
    let limit = HEIGHT_LIMIT.0.max(HEIGHT_LIMIT.1 * from.abs());
    fit.spread_mm <= MAX_SPREAD_MM
        && h > 0.0
        && (h - from).abs() <= limit
        && (!fit.pitch_fitted
            || (fit.pitch_rad.to_degrees().abs() <= MAX_PITCH_DEG
                && fit.pitch_sigma_rad.to_degrees() <= MAX_PITCH_SIGMA_DEG))
}

fn explain_unfitted(outcome: &Outcome, typed: f64, height_typed: bool, fit_pitch: bool, warnings: &mut Vec<Message>) {
    let what = match (height_typed, fit_pitch) {
        (true, true) => messages::BASE_HEIGHT_TYPED_LEVEL,
        (true, false) => messages::BASE_HEIGHT_TYPED,
        (false, true) => messages::BASE_LEVEL,
        (false, false) => messages::BASE_HEIGHT_ROUGH,
    };
    let level_cost = if fit_pitch { messages::BASE_LEVEL_COST } else { messages::NOTHING };
    match outcome {
        Outcome::Implausible(f) | Outcome::Fitted(f) => {
            let h = f.camera_height_mm;
            warnings.push(msg!(
                messages::BASE_DISAGREES,
                height_mm = h,
                pitch_deg = f.pitch_rad.to_degrees(),
                spread_mm = f.spread_mm,
                typed_mm = typed,
                what = what,
                level_cost = level_cost
            ));
        }
        _ => warnings.push(msg!(messages::BASE_UNCLEAR, what = what, level_cost = level_cost)),
    }
}

fn apply_base(fit: &BasePose, typed: f64, height_typed: bool, report: &mut CameraReport, warnings: &mut Vec<Message>) {
    let h = fit.camera_height_mm;
    if height_typed {
        if (h - typed).abs() > HEIGHT_NOTE_MM {
            warnings.push(msg!(messages::CAMERA_HEIGHT_CORRECTED, height_mm = h, typed_mm = typed));
        }
        report.camera_height_source = "refined from the base";
        report.camera_height_given_mm = Some(typed);
    } else {
        report.camera_height_source = "estimated from the base";
        if let Some(w) = warnings.iter_mut().find(|w| w.is(messages::CAMERA_HEIGHT_ESTIMATED)) {
            *w = msg!(messages::CAMERA_HEIGHT_FROM_BASE, height_mm = h);
        }
    }
    report.camera_height_sigma_mm = Some(fit.height_sigma_mm);
    if fit.pitch_fitted {
        report.pitch_source = "from the base";
        report.pitch_sigma_deg = Some(fit.pitch_sigma_rad.to_degrees());
    }
    if fit.pitch_zeroed {
        report.pitch_source = "level (the base shows no pitch)";
        report.pitch_sigma_deg = Some(fit.pitch_sigma_rad.to_degrees());
    }
}
