//! report.json: the measurements and everything needed to trust them.
//! Field names are part of tomolimb's stable interface (DESIGN.md).

use crate::messages::Message;
use crate::rig::Rig;
use serde::Serialize;
use std::collections::BTreeMap;
use ts_rs::TS;

#[derive(Clone, Debug, Serialize, PartialEq, TS)]
pub struct Level {
    /// Height above the turntable.
    pub height_mm: f64,
    /// The outline's perimeter, concavities followed in.
    pub circumference_mm: f64,
    pub area_mm2: f64,
    pub width_a_mm: f64,
    pub width_b_mm: f64,
    /// What a tape pulled round the section reads: the perimeter of its
    /// convex hull (a tape bridges concavities).
    pub tape_circumference_mm: f64,
    /// With a reference level: the distance from it towards the distal end.
    pub below_reference_mm: Option<f64>,
    /// For the levels at tenths of the length from the reference to the
    /// distal end: which tenth, in percent.
    pub percent_of_length: Option<f64>,
}

/// The part of the model between two levels, from the reference towards
/// the distal end (the last band ends at the distal end).
#[derive(Clone, Debug, Serialize, PartialEq, TS)]
pub struct Band {
    pub from_below_reference_mm: f64,
    pub to_below_reference_mm: f64,
    pub volume_ml: f64,
}

/// Where the model was measured and what was found there: the levels, and
/// with a reference level the clinic's length and volumes. It depends only
/// on the mesh and the measuring settings, so the app measures again (a new
/// reference, the other end distal) without building again and replaces
/// this part of the report whole. Its fields sit in report.json's top level.
#[derive(Clone, Debug, Serialize, PartialEq, TS)]
pub struct Measurements {
    pub levels: Vec<Level>,
    /// Which end is distal: "top" (the model stood on its proximal cut) or
    /// "bottom"; "given", or "from the shape" (the narrower end).
    pub distal_end: &'static str,
    pub distal_end_source: &'static str,
    /// The reference landmark (MPT unless named otherwise), mm above the
    /// turntable, when one was set.
    pub reference_name: Option<String>,
    pub reference_mm: Option<f64>,
    /// The step between the levels below the reference, mm.
    pub level_step_mm: Option<f64>,
    /// The residual limb length: from the reference to the distal end.
    pub length_mm: Option<f64>,
    pub volume_below_reference_ml: Option<f64>,
    /// The volume between consecutive levels below the reference.
    pub bands: Vec<Band>,
    /// The limb's side, as chosen ("left", "right", "none").
    pub side: &'static str,
}

#[derive(Clone, Debug, Serialize, TS)]
pub struct AxisReport {
    /// Axis column in the original photo's pixels, at the principal row.
    pub column: f64,
    pub tilt_deg: f64,
    /// Offset of the axis base from the optical axis, mm (+ is right).
    pub offset_mm: f64,
    pub residual_px: f64,
}

#[derive(Clone, Debug, Serialize, TS)]
pub struct CameraReport {
    pub model: &'static str,
    pub distance_mm: Option<f64>,
    pub camera_height_mm: f64,
    pub camera_height_source: &'static str,
    /// The camera height typed in, when the photos refined it.
    pub camera_height_given_mm: Option<f64>,
    /// Focal length in the original photo's pixels.
    pub focal_px: Option<f64>,
    pub focal_source: &'static str,
    /// The camera's downward pitch as used, degrees; where it came from
    /// ("given", "from the base", "from the turntable", "assumed level")
    /// and, when estimated, one standard error.
    pub pitch_deg: f64,
    pub pitch_source: &'static str,
    pub pitch_sigma_deg: Option<f64>,
    /// Roll about the optical axis as used, degrees, and its source.
    pub roll_deg: f64,
    pub roll_source: &'static str,
    /// Radial distortion as used, and its source.
    pub k1: f64,
    pub k2: f64,
    pub distortion_source: &'static str,
    /// One standard error of the camera height fitted from the base, mm.
    pub camera_height_sigma_mm: Option<f64>,
    pub photo_width: usize,
    pub photo_height: usize,
    pub working_width: usize,
    pub working_height: usize,
}

#[derive(Clone, Debug, Serialize, TS)]
pub struct MeshReport {
    pub vertices: usize,
    pub triangles: usize,
    pub closed: bool,
}

#[derive(Clone, Debug, Serialize, TS)]
pub struct Report {
    pub tomolimb: &'static str,
    pub method: &'static str,
    pub views: usize,
    pub direction: &'static str,
    pub direction_source: &'static str,
    pub height_mm: f64,
    pub volume_ml: f64,
    #[serde(flatten)]
    pub measurements: Measurements,
    /// The turn angle of each view as used, degrees (counter-clockwise seen
    /// from above positive), in photo order, and where they came from.
    pub view_angles_deg: Vec<f64>,
    pub view_angles_source: &'static str,
    /// One standard error of each view's angle from the silhouettes,
    /// degrees (-1 where they could not tell); empty when not estimated.
    pub view_angle_sigma_deg: Vec<f64>,
    /// The turn between photos, degrees, and where it came from ("one turn"
    /// over the photos, "given", "from the silhouettes").
    pub step_deg: f64,
    pub step_source: &'static str,
    pub axis: AxisReport,
    /// Working millimetres per pixel at the turntable axis.
    pub mm_per_px: f64,
    pub voxel_mm: f64,
    pub threshold_mode: String,
    /// Threshold used on each photo (grey 0-255), in photo order.
    pub thresholds: Vec<f64>,
    pub photos: Vec<String>,
    pub camera: CameraReport,
    /// The set-up as the photos calibrated it, to be saved as a rig profile
    /// (the app's "Save this set-up", the command line's `--save-rig`).
    pub rig: Rig,
    pub mesh: MeshReport,
    /// The warnings in English, as the command line prints them.
    pub warnings: Vec<String>,
    /// The same warnings, index for index, as message keys with values, for
    /// the app to put in the user's language (recon's messages.rs).
    pub messages: Vec<Message>,
    /// What the photo check found before the build, per flagged photo: its
    /// file, place, message key (`photo_check.blurred`) and values. Empty
    /// when every photo passed (or the check was not given).
    pub photo_check: Vec<crate::photo_check::PhotoFlag>,
    pub timings_ms: BTreeMap<String, f64>,
}
