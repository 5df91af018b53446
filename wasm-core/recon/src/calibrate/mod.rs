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

pub mod direction;
pub mod from_base;
pub mod initial;

use crate::axis::{self, AxisEstimate};
use crate::camera::{Camera, Projection, Turn};
use crate::error::Result;
use crate::method::hull::{self, Bounds, Carver};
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
    pub direction: DirectionCheck,
    /// What the base said, when it could say anything.
    pub base: Option<BasePose>,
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
    fn new(photos: &[Silhouette], mut camera: Camera) -> Result<View> {
        let mut level = camera.level_equivalent();
        let rect: Vec<Silhouette> = photos.iter().map(|s| rectify(s, &camera, &level)).collect();
        let est = axis::estimate(&rect, level.cy())?;
        est.apply(&mut level);
        // The axis is a property of the turntable, not of the camera's pose.
        camera.axis_offset_mm = level.axis_offset_mm;
        camera.axis_tilt_rad = level.axis_tilt_rad;
        let bounds = hull::bounds(&rect, &level)?;
        Ok(View { camera, level, rect, est, bounds })
    }

    /// Fit the camera height (and pitch) from the base a few times, each
    /// pass in the frame the previous one found. `far_start` begins with
    /// sections well above the base, for a height that may be 10 mm off.
    fn refine(&mut self, photos: &[Silhouette], turn: &Turn, fit_pitch: bool, far_start: bool) -> Result<Outcome> {
        let mut last = Outcome::Unclear;
        let first = if far_start { 0 } else { 1 };
        for pass in first..first + 4 {
            let (y_low, y_high) = PASSES_MM[pass.min(1)];
            let carver = Carver::new(&self.rect, &self.level, turn, 1.0);
            let step_mm = self.level.mm_per_px_at_axis().clamp(0.25, 2.0);
            let Some(outline) = from_base::base_outline(&carver, &self.bounds, y_low, y_high, step_mm) else {
                break;
            };
            if !outline.is_flat_base() {
                return Ok(Outcome::NotFlat);
            }
            let Some(fit) = from_base::fit_base_pose(photos, &self.camera, turn, &outline, fit_pitch) else { break };
            if !plausible(&fit, self.camera.camera_height_mm) {
                return Ok(Outcome::Implausible(fit));
            }
            let moved = (fit.camera_height_mm - self.camera.camera_height_mm).abs() > 0.02
                || (fit.pitch_rad - self.camera.pitch_rad).abs() > 0.002f64.to_radians();
            let mut c = self.camera;
            c.camera_height_mm = fit.camera_height_mm;
            c.pitch_rad = fit.pitch_rad;
            *self = View::new(photos, c)?;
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
    report: &mut CameraReport,
    warnings: &mut Vec<String>,
) -> Result<Calibration> {
    let n = photos.len();
    let pinhole = matches!(camera.projection, Projection::Pinhole { .. });
    let typed_height = camera.camera_height_mm;
    let height_typed = settings.camera_height_mm.is_some();
    let fit_pitch = pinhole && settings.pitch_deg.is_none();
    // Start the pitch from the base row when the height is typed (the
    // height then pins the base's direction below the horizon).
    if fit_pitch && height_typed {
        if let Some(p) = from_base::pitch_guess(photos, &camera) {
            if p.to_degrees().abs() <= MAX_PITCH_DEG {
                camera.pitch_rad = p;
            }
        }
    }
    let step = settings.step_deg.map(f64::to_radians).unwrap_or(std::f64::consts::TAU / n.max(1) as f64);

    let mut view = View::new(photos, camera)?;
    let vox = settings.voxel_mm.unwrap_or_else(|| hull::default_voxel(&view.level, &view.bounds));
    let check = direction::choose_direction(&view.rect, &view.level, settings, step, vox, warnings)?;
    let turn = Turn::with_step(n, step, check.direction);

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
                view = View::new(photos, view.camera)?;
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
                view = View::new(photos, c)?;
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
    Ok(Calibration {
        photo_camera: camera,
        camera: level,
        silhouettes: rect,
        axis: est,
        bounds,
        turn,
        direction: check,
        base,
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

fn explain_unfitted(outcome: &Outcome, typed: f64, height_typed: bool, fit_pitch: bool, warnings: &mut Vec<String>) {
    let what = match (height_typed, fit_pitch) {
        (true, true) => "the camera height is used as typed and the camera is taken as level",
        (true, false) => "the camera height is used as typed (it cannot be checked)",
        (false, true) => "the camera is taken as level",
        (false, false) => "the camera height is estimated roughly",
    };
    let level_cost = if fit_pitch {
        " (if the camera looked down, heights and circumferences can be several percent off: level the tripod, or give the pitch)"
    } else {
        ""
    };
    match outcome {
        Outcome::Implausible(f) | Outcome::Fitted(f) => {
            let h = f.camera_height_mm;
            warnings.push(format!(
                "the photos do not agree on where the base of the object is (they suggest a camera {h:.0} mm above the turntable, looking down {:.1} degrees, spread {:.1} mm, against {typed:.0} mm typed); {what}{level_cost}: check the tape measurement, and that the base is visible against the background",
                f.pitch_rad.to_degrees(),
                f.spread_mm
            ));
        }
        _ => warnings
            .push(format!("the base of the object is not flat or not clear in the photos, so {what}{level_cost}")),
    }
}

fn apply_base(fit: &BasePose, typed: f64, height_typed: bool, report: &mut CameraReport, warnings: &mut Vec<String>) {
    let h = fit.camera_height_mm;
    if height_typed {
        if (h - typed).abs() > HEIGHT_NOTE_MM {
            warnings.push(format!(
                "the base of the object puts the camera {h:.1} mm above the turntable, not {typed:.1} mm as typed; {h:.1} mm is used (check the tape measurement)"
            ));
        }
        report.camera_height_source = "refined from the base";
        report.camera_height_given_mm = Some(typed);
    } else {
        report.camera_height_source = "estimated from the base";
        if let Some(w) = warnings.iter_mut().find(|w| w.starts_with("camera height not given")) {
            *w = format!(
                "camera height not given; estimated {h:.1} mm from the base of the object (type the measured height to have it checked)"
            );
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
