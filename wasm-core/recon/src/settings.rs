//! What the user asks for (command-line flags, the app's form), validated
//! into plain values with one-sentence errors naming the setting by its key
//! (the `RawSettings` field name).

use crate::camera::Direction;
use crate::error::{ReconError, Result};
use crate::rig::Rig;
use crate::segment::ThresholdMode;
use serde::Deserialize;
use ts_rs::TS;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Hull,
    Fbp,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Hull => "hull",
            Method::Fbp => "fbp",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DirectionChoice {
    Fixed(Direction),
    Auto,
}

/// Raw settings as the command line and the app send them (the same
/// object). Every field is optional. Each field is a flag of the command
/// line (`--distance-mm`) and a `data-setting` field of the app's form;
/// errors name it by its key. Run `npm run generate:types` after a change.
#[derive(Clone, Debug, Default, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
#[ts(optional_fields)]
pub struct RawSettings {
    pub distance_mm: Option<f64>,
    pub camera_height_mm: Option<f64>,
    /// Focal length in pixels of the original photo.
    pub focal_px: Option<f64>,
    pub reference_height_mm: Option<f64>,
    pub views: Option<f64>,
    pub direction: Option<String>,
    pub method: Option<String>,
    pub voxel_mm: Option<f64>,
    pub levels_mm: Option<Vec<f64>>,
    pub threshold: Option<String>,
    /// Reduce photos to exactly this width (the thesis used 309 x 232).
    pub working_width: Option<f64>,
    /// Target millimetres per pixel at the axis for the working images.
    pub working_mm_per_px: Option<f64>,
    /// FBP filter (ramp by default, as the thesis).
    pub filter: Option<String>,
    /// Taubin smoothing passes over the mesh (0 = off).
    pub smoothing: Option<f64>,
    /// The camera's downward pitch, degrees, when known (a rig profile, a
    /// level on the phone); estimated from the photos otherwise.
    pub pitch_deg: Option<f64>,
    /// The camera's roll about its optical axis, degrees, when known.
    pub roll_deg: Option<f64>,
    /// Radial lens distortion on normalised coordinates (barrel < 0).
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    /// The turn between photos, degrees, when it is not 360 / N.
    pub step_deg: Option<f64>,
    /// Diameter of the turntable's top, mm (measured once, with a ruler):
    /// the scale when the turntable is in view.
    pub turntable_diameter_mm: Option<f64>,
    /// Thickness of the turntable disc, mm (its side shows below its top;
    /// known, it steadies the pose from a disc whose top and side look
    /// alike).
    pub turntable_thickness_mm: Option<f64>,
    /// A saved set-up (`--rig <file.json>`); values given here win over it.
    pub rig: Option<Rig>,
}

#[derive(Clone, Debug)]
pub struct Settings {
    pub distance_mm: Option<f64>,
    pub camera_height_mm: Option<f64>,
    pub focal_px: Option<f64>,
    pub reference_height_mm: Option<f64>,
    pub views: Option<usize>,
    pub direction: DirectionChoice,
    pub method: Method,
    pub voxel_mm: Option<f64>,
    pub levels_mm: Option<Vec<f64>>,
    pub threshold: ThresholdMode,
    pub working_width: Option<usize>,
    pub working_mm_per_px: f64,
    pub filter: String,
    pub smoothing: usize,
    pub pitch_deg: Option<f64>,
    pub roll_deg: Option<f64>,
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    pub step_deg: Option<f64>,
    pub turntable_diameter_mm: Option<f64>,
    pub turntable_thickness_mm: Option<f64>,
    /// The rig's focal length, resolved for the photos' size by
    /// `decode::focal_full_px` (a focal given here wins over it).
    pub rig: Option<Rig>,
}

fn positive(name: &str, v: Option<f64>, what: &str) -> Result<Option<f64>> {
    match v {
        None => Ok(None),
        Some(x) if x.is_finite() && x > 0.0 => Ok(Some(x)),
        Some(x) => Err(ReconError::parameter(name, format!("must be a positive {what}, not {x}"))),
    }
}

fn within(name: &str, v: Option<f64>, lo: f64, hi: f64, unit: &str) -> Result<Option<f64>> {
    match v {
        None => Ok(None),
        Some(x) if x.is_finite() && (lo..=hi).contains(&x) => Ok(Some(x)),
        Some(x) => Err(ReconError::parameter(name, format!("must be between {lo} and {hi} {unit}, not {x}"))),
    }
}

fn count(name: &str, v: Option<f64>, min: usize) -> Result<Option<usize>> {
    match v {
        None => Ok(None),
        Some(x) if x.is_finite() && x.fract() == 0.0 && x >= min as f64 && x <= 100_000.0 => Ok(Some(x as usize)),
        Some(x) => Err(ReconError::parameter(name, format!("must be a whole number of at least {min}, not {x}"))),
    }
}

impl Settings {
    pub fn from_json(json: &str) -> Result<Self> {
        let raw: RawSettings = serde_json::from_str(json)
            .map_err(|e| ReconError::parameter("settings", format!("are not valid ({e})")))?;
        Settings::from_raw(raw)
    }

    pub fn from_raw(mut raw: RawSettings) -> Result<Self> {
        // A rig fills in what the run does not say.
        let rig = raw.rig.take();
        if let Some(r) = &rig {
            r.validate()?;
            raw.distance_mm = raw.distance_mm.or(r.distance_mm);
            raw.camera_height_mm = raw.camera_height_mm.or(r.camera_height_mm);
            raw.k1 = raw.k1.or(r.k1);
            raw.k2 = raw.k2.or(r.k2);
            raw.pitch_deg = raw.pitch_deg.or(r.pitch_deg);
            raw.roll_deg = raw.roll_deg.or(r.roll_deg);
            raw.step_deg = raw.step_deg.or(r.step_deg);
            raw.turntable_diameter_mm = raw.turntable_diameter_mm.or(r.turntable_diameter_mm);
            raw.turntable_thickness_mm = raw.turntable_thickness_mm.or(r.turntable_thickness_mm);
            if raw.direction.is_none() {
                raw.direction = r.direction.clone();
            }
        }
        let direction = match raw.direction.as_deref().unwrap_or("auto") {
            "ccw" => DirectionChoice::Fixed(Direction::Ccw),
            "cw" => DirectionChoice::Fixed(Direction::Cw),
            "auto" => DirectionChoice::Auto,
            other => return Err(ReconError::parameter("direction", format!("must be ccw, cw or auto, not '{other}'"))),
        };
        let method = match raw.method.as_deref().unwrap_or("hull") {
            "hull" => Method::Hull,
            "fbp" => Method::Fbp,
            other => return Err(ReconError::parameter("method", format!("must be hull or fbp, not '{other}'"))),
        };
        let threshold = ThresholdMode::parse(raw.threshold.as_deref().unwrap_or("auto"))?;
        let levels = match raw.levels_mm {
            None => None,
            Some(v) => {
                if let Some(bad) = v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                    return Err(ReconError::parameter(
                        "levels_mm",
                        format!("heights must be positive millimetres, not {bad}"),
                    ));
                }
                Some(v)
            }
        };
        let filter = raw.filter.unwrap_or_else(|| "ramp".to_string());
        crate::radon::Filter::parse(&filter)?;
        Ok(Settings {
            distance_mm: positive("distance_mm", raw.distance_mm, "distance in millimetres")?,
            camera_height_mm: positive("camera_height_mm", raw.camera_height_mm, "height in millimetres")?,
            focal_px: positive("focal_px", raw.focal_px, "focal length in pixels")?,
            reference_height_mm: positive("reference_height_mm", raw.reference_height_mm, "height in millimetres")?,
            views: count("views", raw.views, 1)?,
            direction,
            method,
            voxel_mm: positive("voxel_mm", raw.voxel_mm, "size in millimetres")?,
            levels_mm: levels,
            threshold,
            working_width: count("working_width", raw.working_width, 16)?,
            working_mm_per_px: positive("working_mm_per_px", raw.working_mm_per_px, "size in millimetres")?
                .unwrap_or(0.5),
            filter,
            smoothing: count("smoothing", raw.smoothing, 0)?.unwrap_or(2),
            pitch_deg: within("pitch_deg", raw.pitch_deg, -30.0, 30.0, "degrees")?,
            roll_deg: within("roll_deg", raw.roll_deg, -10.0, 10.0, "degrees")?,
            k1: within("k1", raw.k1, -1.0, 1.0, "(a distortion coefficient)")?,
            k2: within("k2", raw.k2, -1.0, 1.0, "(a distortion coefficient)")?,
            step_deg: within("step_deg", raw.step_deg, 0.5, 180.0, "degrees")?,
            turntable_diameter_mm: within(
                "turntable_diameter_mm",
                raw.turntable_diameter_mm,
                50.0,
                2000.0,
                "millimetres",
            )?,
            turntable_thickness_mm: within(
                "turntable_thickness_mm",
                raw.turntable_thickness_mm,
                0.0,
                200.0,
                "millimetres",
            )?,
            rig,
        })
    }
}
