//! Rig profiles: a clinic's set-up, measured once and kept (a file for the
//! command line's `--rig`, a saved profile in the app), so the next patient
//! needs no tape. Every value is optional; a value given for the run itself
//! wins over the rig's. After a build, `report.rig` holds the set-up as the
//! photos calibrated it, ready to be saved as a profile.
//!
//! The turntable's diameter is the one length a clinic can measure well
//! once (a ruler across a rigid disc, to half a millimetre): seen as an
//! ellipse in every photo it gives the scale without any tape distance.

use crate::error::{ReconError, Result};
use crate::messages::{self, Message};
use crate::msg;
use serde::{Deserialize, Serialize};
use ts_rs::TS;

/// The version this build writes and reads.
pub const RIG_VERSION: f64 = 1.0;

#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq, TS)]
#[serde(default, deny_unknown_fields)]
#[ts(optional_fields)]
pub struct Rig {
    /// Format version (1).
    pub tomolimb_rig: Option<f64>,
    /// What the user calls this set-up ("Room 2, white lazy Susan").
    pub name: Option<String>,
    /// Diameter of the turntable's top, mm.
    pub turntable_diameter_mm: Option<f64>,
    /// Thickness of the turntable disc, mm (its side shows below the top).
    pub turntable_thickness_mm: Option<f64>,
    /// Lens to turntable axis, mm.
    pub distance_mm: Option<f64>,
    /// Lens above the turntable top, mm.
    pub camera_height_mm: Option<f64>,
    /// Focal length in pixels for photos `focal_photo_width` x
    /// `focal_photo_height` (scaled for photos of the same shape at another
    /// size).
    pub focal_px: Option<f64>,
    pub focal_photo_width: Option<f64>,
    pub focal_photo_height: Option<f64>,
    /// Radial lens distortion on normalised coordinates.
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    /// The tripod's pitch and roll, degrees, if it stays put.
    pub pitch_deg: Option<f64>,
    pub roll_deg: Option<f64>,
    /// ccw, cw or auto.
    pub direction: Option<String>,
    /// Turn between photos, degrees.
    pub step_deg: Option<f64>,
    /// A note on the background ("black cloth", "grey wall").
    pub background: Option<String>,
}

fn bad(problem: Message) -> ReconError {
    ReconError::parameter("rig", problem)
}

fn positive(field: &str, v: Option<f64>) -> Result<()> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(bad(msg!(messages::RIG_NOT_POSITIVE, field = field, value = x))),
        _ => Ok(()),
    }
}

impl Rig {
    /// Check what the rig says before it is used.
    pub fn validate(&self) -> Result<()> {
        if let Some(v) = self.tomolimb_rig {
            if v != RIG_VERSION {
                return Err(bad(msg!(messages::RIG_NEWER_VERSION, version = v, reads = RIG_VERSION)));
            }
        }
        for (field, v) in [
            ("turntable_diameter_mm", self.turntable_diameter_mm),
            ("turntable_thickness_mm", self.turntable_thickness_mm),
            ("distance_mm", self.distance_mm),
            ("camera_height_mm", self.camera_height_mm),
            ("focal_px", self.focal_px),
            ("focal_photo_width", self.focal_photo_width),
            ("focal_photo_height", self.focal_photo_height),
            ("step_deg", self.step_deg),
        ] {
            positive(field, v)?;
        }
        if self.focal_px.is_some() && (self.focal_photo_width.is_none() || self.focal_photo_height.is_none()) {
            return Err(bad(messages::RIG_FOCAL_NEEDS_SIZE.plain()));
        }
        Ok(())
    }

    /// The rig's focal length for photos of `width` x `height` px: scaled
    /// when they are the same shape at another size, an error when they
    /// are another shape (another camera, or cropped).
    pub fn focal_for(&self, width: usize, height: usize) -> Result<Option<f64>> {
        let (Some(f), Some(w), Some(h)) = (self.focal_px, self.focal_photo_width, self.focal_photo_height) else {
            return Ok(None);
        };
        let (pw, ph) = (width as f64, height as f64);
        // A portrait photo from the same camera is the landscape one turned.
        let (w, h) = if (pw > ph) != (w > h) { (h, w) } else { (w, h) };
        if ((pw / ph) / (w / h) - 1.0).abs() > 0.01 {
            return Err(bad(msg!(
                messages::RIG_OTHER_SHAPE,
                rig_width = w.round(),
                rig_height = h.round(),
                width = width,
                height = height
            )));
        }
        Ok(Some(f * pw / w))
    }
}
