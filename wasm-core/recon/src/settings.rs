//! What the user asks for (command-line flags, the app's form), validated
//! into plain values with one-sentence errors naming the setting by its key
//! (the `RawSettings` field name).

use crate::camera::Direction;
use crate::error::{ReconError, Result};
use crate::messages::{self, Text};
use crate::msg;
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
    /// The reference level (the mid-patellar tendon, or another landmark),
    /// mm above the turntable: levels then run from it towards the distal end.
    pub reference_mm: Option<f64>,
    /// The reference's name ("MPT" when not given).
    pub reference_name: Option<String>,
    /// The step between levels, 20, 30 or 40 mm (30 from a reference, 20
    /// from the turntable, by default).
    pub level_step_mm: Option<f64>,
    /// Which end of the model is distal: "top" (it stood on its proximal
    /// cut), "bottom", or "auto" (from the shape, the default).
    pub distal_end: Option<String>,
    /// The limb's side, for the AOP file: "left", "right" or "none".
    pub side: Option<String>,
    /// Spokes per AOP slice: 72 (every 5 degrees, the default) or 120.
    pub aop_spokes: Option<f64>,
    /// Millimetres between AOP slices: 3 (the default) or 5.
    pub aop_slice_mm: Option<f64>,
}

/// Which end of the model is distal (the residual limb's end).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DistalEnd {
    /// Highest above the turntable: the model stood on its proximal cut.
    Top,
    Bottom,
}

impl DistalEnd {
    pub fn name(self) -> &'static str {
        match self {
            DistalEnd::Top => "top",
            DistalEnd::Bottom => "bottom",
        }
    }
}

/// The limb's side as an AOP file states it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
    None,
}

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
            Side::None => "none",
        }
    }
    pub fn parse(s: &str) -> Option<Side> {
        match s.trim().to_ascii_lowercase().as_str() {
            "left" => Some(Side::Left),
            "right" => Some(Side::Right),
            "none" => Some(Side::None),
            _ => None,
        }
    }
}

/// Where and how the model is measured and exported: what can change
/// without building it again (the app measures again on the kept model).
#[derive(Clone, Debug, PartialEq)]
pub struct Measuring {
    pub levels_mm: Option<Vec<f64>>,
    pub reference_mm: Option<f64>,
    pub reference_name: String,
    pub level_step_mm: Option<f64>,
    /// None: found from the shape.
    pub distal_end: Option<DistalEnd>,
    pub side: Side,
    pub aop_spokes: usize,
    pub aop_slice_mm: f64,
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
    pub measuring: Measuring,
}

fn positive(name: &str, v: Option<f64>, what: Text) -> Result<Option<f64>> {
    match v {
        None => Ok(None),
        Some(x) if x.is_finite() && x > 0.0 => Ok(Some(x)),
        Some(x) => Err(ReconError::parameter(name, msg!(messages::MUST_BE_POSITIVE, what = what, value = x))),
    }
}

fn within(name: &str, v: Option<f64>, lo: f64, hi: f64, unit: Text) -> Result<Option<f64>> {
    match v {
        None => Ok(None),
        Some(x) if x.is_finite() && (lo..=hi).contains(&x) => Ok(Some(x)),
        Some(x) => Err(ReconError::parameter(
            name,
            msg!(messages::MUST_BE_BETWEEN, low = lo, high = hi, unit = unit, value = x),
        )),
    }
}

fn count(name: &str, v: Option<f64>, min: usize) -> Result<Option<usize>> {
    match v {
        None => Ok(None),
        Some(x) if x.is_finite() && x.fract() == 0.0 && x >= min as f64 && x <= 100_000.0 => Ok(Some(x as usize)),
        Some(x) => Err(ReconError::parameter(name, msg!(messages::MUST_BE_WHOLE, min = min, value = x))),
    }
}

impl Settings {
    pub fn from_json(json: &str) -> Result<Self> {
        let raw: RawSettings = serde_json::from_str(json)
            .map_err(|e| ReconError::parameter("settings", msg!(messages::SETTINGS_INVALID, detail = e.to_string())))?;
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
        let levels = match raw.levels_mm.take() {
            None => None,
            Some(v) => {
                if let Some(bad) = v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                    return Err(ReconError::parameter(
                        "levels_mm",
                        msg!(messages::LEVELS_MUST_BE_POSITIVE, value = *bad),
                    ));
                }
                Some(v)
            }
        };
        let measuring = Measuring::from_raw(&raw, levels.clone())?;
        let filter = raw.filter.unwrap_or_else(|| "ramp".to_string());
        crate::radon::Filter::parse(&filter)?;
        Ok(Settings {
            distance_mm: positive("distance_mm", raw.distance_mm, messages::WHAT_DISTANCE_MM)?,
            camera_height_mm: positive("camera_height_mm", raw.camera_height_mm, messages::WHAT_HEIGHT_MM)?,
            focal_px: positive("focal_px", raw.focal_px, messages::WHAT_FOCAL_PX)?,
            reference_height_mm: positive("reference_height_mm", raw.reference_height_mm, messages::WHAT_HEIGHT_MM)?,
            views: count("views", raw.views, 1)?,
            direction,
            method,
            voxel_mm: positive("voxel_mm", raw.voxel_mm, messages::WHAT_SIZE_MM)?,
            levels_mm: levels,
            threshold,
            working_width: count("working_width", raw.working_width, 16)?,
            working_mm_per_px: positive("working_mm_per_px", raw.working_mm_per_px, messages::WHAT_SIZE_MM)?
                .unwrap_or(0.5),
            filter,
            smoothing: count("smoothing", raw.smoothing, 0)?.unwrap_or(2),
            pitch_deg: within("pitch_deg", raw.pitch_deg, -30.0, 30.0, messages::UNIT_DEGREES)?,
            roll_deg: within("roll_deg", raw.roll_deg, -10.0, 10.0, messages::UNIT_DEGREES)?,
            k1: within("k1", raw.k1, -1.0, 1.0, messages::UNIT_DISTORTION)?,
            k2: within("k2", raw.k2, -1.0, 1.0, messages::UNIT_DISTORTION)?,
            step_deg: within("step_deg", raw.step_deg, 0.5, 180.0, messages::UNIT_DEGREES)?,
            turntable_diameter_mm: within(
                "turntable_diameter_mm",
                raw.turntable_diameter_mm,
                50.0,
                2000.0,
                messages::UNIT_MILLIMETRES,
            )?,
            turntable_thickness_mm: within(
                "turntable_thickness_mm",
                raw.turntable_thickness_mm,
                0.0,
                200.0,
                messages::UNIT_MILLIMETRES,
            )?,
            rig,
            measuring,
        })
    }
}

impl Measuring {
    fn from_raw(raw: &RawSettings, levels_mm: Option<Vec<f64>>) -> Result<Self> {
        let one_of = |key: &str, v: Option<f64>, allowed: &[f64], unit: &str| -> Result<Option<f64>> {
            match v {
                None => Ok(None),
                Some(x) if allowed.contains(&x) => Ok(Some(x)),
                Some(x) => {
                    let list: Vec<String> = allowed.iter().map(|a| a.to_string()).collect();
                    let (last, rest) = list.split_last().map_or(("", &[][..]), |(l, r)| (l.as_str(), r));
                    Err(ReconError::parameter(key, format!("must be {} or {last}{unit}, not {x}", rest.join(", "))))
                }
            }
        };
        let reference_name = match raw.reference_name.as_deref().map(str::trim) {
            None | Some("") => "MPT".to_string(),
            Some(n) if n.chars().count() > 40 || n.chars().any(char::is_control) => {
                return Err(ReconError::parameter(
                    "reference_name",
                    "must be a short name on one line (at most 40 characters), such as MPT",
                ))
            }
            Some(n) => n.to_string(),
        };
        let distal_end = match raw.distal_end.as_deref().map(str::trim) {
            None | Some("auto") => None,
            Some("top") => Some(DistalEnd::Top),
            Some("bottom") => Some(DistalEnd::Bottom),
            Some(other) => {
                return Err(ReconError::parameter("distal_end", format!("must be top, bottom or auto, not '{other}'")))
            }
        };
        let side = match raw.side.as_deref() {
            None => Side::None,
            Some(s) => Side::parse(s).ok_or_else(|| {
                ReconError::parameter("side", format!("must be left, right or none, not '{}'", s.trim()))
            })?,
        };
        Ok(Measuring {
            levels_mm,
            reference_mm: positive("reference_mm", raw.reference_mm, messages::WHAT_HEIGHT_MM)?,
            reference_name,
            level_step_mm: one_of("level_step_mm", raw.level_step_mm, &[20.0, 30.0, 40.0], " mm")?,
            distal_end,
            side,
            aop_spokes: one_of("aop_spokes", raw.aop_spokes, &[72.0, 120.0], " spokes")?.map_or(72, |n| n as usize),
            aop_slice_mm: one_of("aop_slice_mm", raw.aop_slice_mm, &[3.0, 5.0], " mm")?.unwrap_or(3.0),
        })
    }

    /// The measuring settings alone (the app measuring again, an export).
    pub fn from_json(json: &str) -> Result<Self> {
        let raw: RawSettings = serde_json::from_str(json)
            .map_err(|e| ReconError::parameter("settings", msg!(messages::SETTINGS_INVALID, detail = e.to_string())))?;
        Settings::from_raw(raw).map(|s| s.measuring)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn measuring(json: &str) -> Result<Measuring> {
        Measuring::from_json(json)
    }

    #[test]
    fn measuring_defaults_and_choices() {
        let m = measuring("{}").unwrap();
        assert_eq!((m.reference_mm, m.reference_name.as_str(), m.level_step_mm), (None, "MPT", None));
        assert_eq!((m.distal_end, m.side, m.aop_spokes, m.aop_slice_mm), (None, Side::None, 72, 3.0));
        let m = measuring(r#"{"reference_mm": 40, "reference_name": " TT ", "level_step_mm": 40, "distal_end": "bottom", "side": "LEFT", "aop_spokes": 120, "aop_slice_mm": 5}"#).unwrap();
        assert_eq!((m.reference_mm, m.reference_name.as_str(), m.level_step_mm), (Some(40.0), "TT", Some(40.0)));
        assert_eq!(
            (m.distal_end, m.side, m.aop_spokes, m.aop_slice_mm),
            (Some(DistalEnd::Bottom), Side::Left, 120, 5.0)
        );
    }

    #[test]
    fn measuring_errors_name_the_setting() {
        let e = |json: &str| measuring(json).unwrap_err().to_string();
        assert_eq!(e(r#"{"level_step_mm": 25}"#), "level_step_mm: must be 20, 30 or 40 mm, not 25");
        assert_eq!(e(r#"{"aop_spokes": 36}"#), "aop_spokes: must be 72 or 120 spokes, not 36");
        assert_eq!(e(r#"{"aop_slice_mm": 1}"#), "aop_slice_mm: must be 3 or 5 mm, not 1");
        assert_eq!(e(r#"{"side": "up"}"#), "side: must be left, right or none, not 'up'");
        assert_eq!(e(r#"{"distal_end": "tip"}"#), "distal_end: must be top, bottom or auto, not 'tip'");
        assert_eq!(e(r#"{"reference_mm": -3}"#), "reference_mm: must be a positive height in millimetres, not -3");
        assert!(e(r#"{"reference_name": "a\nb"}"#).starts_with("reference_name: must be a short name"));
    }
}
