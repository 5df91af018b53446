//! Decode planning: the working resolution of a set, chosen from the first
//! photo's headers and the settings before any photo is decoded, so that
//! calibration errors come first.

use super::{DecodePlan, PhotoInfo};
use crate::camera::focal_px_from_35mm;
use crate::error::{ReconError, Result};
use crate::settings::{Method, Settings};

/// Focal length in pixels of the original photo, and where it came from:
/// given, the rig profile's (scaled to the photos' size), or EXIF.
pub fn focal_full_px(info: &PhotoInfo, settings: &Settings) -> (Option<f64>, &'static str) {
    if let Some(f) = settings.focal_px {
        return (Some(f), "user");
    }
    if let Some(Ok(Some(f))) = settings.rig.as_ref().map(|r| r.focal_for(info.width, info.height)) {
        return (Some(f), "rig");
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
    // A rig measured on other photos is an error now, not a silent EXIF.
    if let Some(r) = &settings.rig {
        r.focal_for(info.width, info.height)?;
    }
    if let Some(w) = settings.working_width {
        if w > info.width {
            return Err(ReconError::parameter(
                "working_width",
                crate::msg!(crate::messages::WORKING_WIDTH_TOO_WIDE, width = w, photo_width = info.width),
            ));
        }
        return Ok(DecodePlan { factor: (info.width / w).max(1), exact_width: Some(w) });
    }
    let (focal, _) = focal_full_px(info, settings);
    // Calibration errors now, before any photo is decoded.
    if settings.distance_mm.is_some() && focal.is_none() {
        return Err(ReconError::parameter("focal_px", crate::messages::FOCAL_NEEDED.plain()));
    }
    if settings.distance_mm.is_none() && settings.turntable_diameter_mm.is_some() && focal.is_none() {
        return Err(ReconError::parameter("focal_px", crate::messages::FOCAL_NEEDED_FOR_DIAMETER.plain()));
    }
    if settings.distance_mm.is_none()
        && settings.turntable_diameter_mm.is_none()
        && settings.reference_height_mm.is_none()
    {
        return Err(ReconError::parameter("distance_mm", crate::messages::DISTANCE_NEEDED.plain()));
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
