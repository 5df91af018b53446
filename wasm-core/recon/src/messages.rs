//! The core's words for the user, as keys with values, so that the app can
//! put every warning and error in the user's language. Each message's
//! English text is written once, here; report.json's `warnings` and the
//! command line print that English, and the app's catalogue
//! (web/i18n/messages/core.ts) has the same keys with the same placeholders
//! in every language (web/core/generated/coreMessages.ts lists them, and
//! tests/unit/i18n.test.ts fails when one is missing or differs).
//!
//! A template is plain text with placeholders: `{name}` (text, a whole
//! number, or another message, translated in its turn) and `{name:1}` (a
//! number with that many decimals, written in the user's language).

use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;
use ts_rs::TS;

/// One message's key and its English template.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Text {
    pub key: &'static str,
    pub en: &'static str,
}

/// A value a message fills in: text (a photo's name), a number, a list of
/// numbers (levels, written one after another with commas), or another
/// message (a part of a sentence chosen by the core).
#[derive(Clone, Debug, PartialEq, Serialize, TS)]
#[serde(untagged)]
#[ts(rename = "MessageValue")]
pub enum Value {
    Text(String),
    Number(f64),
    Numbers(Vec<f64>),
    Message(Box<Message>),
}

/// A message for the user: its key and values. `Display` gives the English.
#[derive(Clone, Debug, PartialEq, Serialize, TS)]
pub struct Message {
    pub key: String,
    pub values: BTreeMap<String, Value>,
}

impl Text {
    /// This message with its values.
    pub fn with<const N: usize>(self, values: [(&str, Value); N]) -> Message {
        Message { key: self.key.to_string(), values: values.into_iter().map(|(k, v)| (k.to_string(), v)).collect() }
    }
    /// This message, which has no values.
    pub fn plain(self) -> Message {
        self.with([])
    }
    /// Its placeholders' names, sorted, each with its `:digits` when it has them.
    pub fn placeholders(&self) -> Vec<String> {
        let mut names: Vec<String> =
            placeholder_spans(self.en).into_iter().map(|(_, _, spec)| spec.to_string()).collect();
        names.sort();
        names.dedup();
        names
    }
}

impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::Text(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::Text(v.to_string())
    }
}
impl From<&String> for Value {
    fn from(v: &String) -> Self {
        Value::Text(v.clone())
    }
}
impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Number(v)
    }
}
impl From<usize> for Value {
    fn from(v: usize) -> Self {
        Value::Number(v as f64)
    }
}
impl From<u32> for Value {
    fn from(v: u32) -> Self {
        Value::Number(v as f64)
    }
}
impl From<Vec<f64>> for Value {
    fn from(v: Vec<f64>) -> Self {
        Value::Numbers(v)
    }
}
impl From<Message> for Value {
    fn from(v: Message) -> Self {
        Value::Message(Box::new(v))
    }
}
impl From<Text> for Value {
    fn from(v: Text) -> Self {
        Value::Message(Box::new(v.plain()))
    }
}

/// A sentence the core has no key for yet: its English as it is.
impl From<String> for Message {
    fn from(text: String) -> Self {
        SENTENCE.with([("text", Value::Text(text))])
    }
}
impl From<&str> for Message {
    fn from(text: &str) -> Self {
        Message::from(text.to_string())
    }
}

/// `msg!(KEY, name = value, ...)`: the message `KEY` with its values.
#[macro_export]
macro_rules! msg {
    ($text:expr $(, $name:ident = $value:expr)* $(,)?) => {
        $text.with([$((stringify!($name), $crate::messages::Value::from($value))),*])
    };
}

/// Each placeholder in a template: its start, end and inside (`name` or `name:1`).
fn placeholder_spans(t: &str) -> Vec<(usize, usize, &str)> {
    let mut out = Vec::new();
    let mut rest = 0;
    while let Some(open) = t[rest..].find('{').map(|i| rest + i) {
        let Some(close) = t[open..].find('}').map(|i| open + i) else { break };
        let inside = &t[open + 1..close];
        if !inside.is_empty() && inside.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':') {
            out.push((open, close + 1, inside));
        }
        rest = close + 1;
    }
    out
}

/// A number in English: with `digits` decimals, or as a whole number when
/// it is one (otherwise up to two decimals).
fn english_number(x: f64, digits: Option<usize>) -> String {
    match digits {
        Some(d) => format!("{x:.d$}"),
        None if x.fract() == 0.0 && x.abs() < 1e15 => format!("{x:.0}"),
        None => {
            let s = format!("{x:.2}");
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        }
    }
}

impl Message {
    /// The English template of this message's key.
    fn template(&self) -> Option<&'static str> {
        ALL.iter().find(|t| t.key == self.key).map(|t| t.en)
    }
    /// Whether this message has the key of `text`.
    pub fn is(&self, text: Text) -> bool {
        self.key == text.key
    }
}

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Some(t) = self.template() else { return write!(f, "{}", self.key) };
        let mut at = 0;
        for (open, close, inside) in placeholder_spans(t) {
            f.write_str(&t[at..open])?;
            let (name, digits) = match inside.split_once(':') {
                Some((n, d)) => (n, d.parse::<usize>().ok()),
                None => (inside, None),
            };
            match self.values.get(name) {
                Some(Value::Text(s)) => f.write_str(s)?,
                Some(Value::Number(x)) => f.write_str(&english_number(*x, digits))?,
                Some(Value::Numbers(xs)) => {
                    let list: Vec<String> = xs.iter().map(|x| english_number(*x, digits)).collect();
                    f.write_str(&list.join(", "))?
                }
                Some(Value::Message(m)) => write!(f, "{m}")?,
                None => f.write_str(&t[open..close])?,
            }
            at = close;
        }
        f.write_str(&t[at..])
    }
}

macro_rules! messages {
    ($($(#[$doc:meta])* $name:ident = $key:literal : $en:literal;)*) => {
        $($(#[$doc])* pub const $name: Text = Text { key: $key, en: $en };)*
        /// Every message the core can send, for the app's catalogue test.
        pub const ALL: &[Text] = &[$($name),*];
    };
}

messages! {
    /// A sentence not yet given its own key: the English as it is.
    SENTENCE = "core.sentence": "{text}";

    // Warnings.
    TURNTABLE_MEASURE_DIAMETER = "core.warning.turntable_measure_diameter":
        "the turntable is in view and measures about {diameter_mm:0} mm across: measure its diameter once with a ruler and give it (or save it in the set-up), and the photos give the scale without the tape distance";
    TURNTABLE_EDGE_UNCLEAR = "core.warning.turntable_edge_unclear":
        "the turntable's edge could not be followed well in the photos (its outline fits them only to {residual_px:1} px), so the camera's pose and the scale come from the model and the numbers typed instead: a plain turntable with a clear edge against the background gives them better";
    TURNTABLE_FOCAL_LONGER = "core.warning.turntable_focal_longer":
        "the turntable's diameter ({diameter_mm:0} mm) and the {distance} ({distance_mm:0} mm) need a focal length {percent:1}% longer than the photos' own: check the diameter and the distance";
    TURNTABLE_FOCAL_SHORTER = "core.warning.turntable_focal_shorter":
        "the turntable's diameter ({diameter_mm:0} mm) and the {distance} ({distance_mm:0} mm) need a focal length {percent:1}% shorter than the photos' own: check the diameter and the distance";
    DISTANCE_TYPED = "core.part.distance_typed": "typed distance";
    DISTANCE_IMPLIED = "core.part.distance_implied": "distance it implies";
    TURN_NOT_360 = "core.warning.turn_not_360":
        "the photos turn about {total_deg:0} degrees in all, not 360: {step_deg:2} degrees between photos is used instead of {nominal_deg:2} (give the step if you know it)";
    PHOTOS_FAR_OFF_TURN = "core.warning.photos_far_off_turn":
        "some photos are far off their turn (degrees from an even step): {photos}; check the turntable marks, or retake those photos";
    OUTLINE_PARTS_LEFT_OUT = "core.warning.outline_parts_left_out":
        "parts of the outline in {photos} agree with no other photo and were left out (a shadow on the turntable, a reflection, or the background taken for the model): check those photos' outlines";
    BASE_DISAGREES = "core.warning.base_disagrees":
        "the photos do not agree on where the base of the object is (they suggest a camera {height_mm:0} mm above the turntable, looking down {pitch_deg:1} degrees, spread {spread_mm:1} mm, against {typed_mm:0} mm typed); {what}{level_cost}: check the tape measurement, and that the base is visible against the background";
    BASE_UNCLEAR = "core.warning.base_unclear":
        "the base of the object is not flat or not clear in the photos, so {what}{level_cost}";
    BASE_HEIGHT_TYPED_LEVEL = "core.part.height_typed_level":
        "the camera height is used as typed and the camera is taken as level";
    BASE_HEIGHT_TYPED = "core.part.height_typed": "the camera height is used as typed (it cannot be checked)";
    BASE_LEVEL = "core.part.level": "the camera is taken as level";
    BASE_HEIGHT_ROUGH = "core.part.height_rough": "the camera height is estimated roughly";
    BASE_LEVEL_COST = "core.part.level_cost":
        " (if the camera looked down, heights and circumferences can be several percent off: level the tripod, or give the pitch)";
    NOTHING = "core.part.nothing": "";
    CAMERA_HEIGHT_CORRECTED = "core.warning.camera_height_corrected":
        "the base of the object puts the camera {height_mm:1} mm above the turntable, not {typed_mm:1} mm as typed; {height_mm:1} mm is used (check the tape measurement)";
    CAMERA_HEIGHT_ESTIMATED = "core.warning.camera_height_estimated":
        "camera height not given; estimated {height_mm:0} mm from the base of the object (type the measured height for best accuracy)";
    CAMERA_HEIGHT_FROM_BASE = "core.warning.camera_height_from_base":
        "camera height not given; estimated {height_mm:1} mm from the base of the object (type the measured height to have it checked)";
    ORTHOGRAPHIC = "core.warning.orthographic":
        "no camera distance: the 2017 thesis's orthographic camera is used, scaled by the reference height, and a real camera's perspective puts its figures several percent off (on a limb 75 cm away, volume by up to 20%); type the tape distance, or the turntable's diameter with its edge in the photos, for the pinhole camera";
    DIRECTION_UNDECIDED = "core.warning.direction_undecided":
        "the photos cannot tell which way the turntable turned (both directions fit within {percent:1}%); counter-clockwise seen from above is assumed: give the direction (--direction cw) if it turned clockwise";
    DIRECTION_CCW_BETTER = "core.warning.direction_ccw_better":
        "the photos fit the turntable turning counter-clockwise better than clockwise as given (by {percent:1}% of volume): check the direction, or leave it to the photos (--direction auto)";
    DIRECTION_CW_BETTER = "core.warning.direction_cw_better":
        "the photos fit the turntable turning clockwise better than counter-clockwise as given (by {percent:1}% of volume): check the direction, or leave it to the photos (--direction auto)";
    FLAT_TOP_UNSEEN = "core.warning.flat_top_unseen":
        "the top of the object looks flat and is above the camera ({camera_height_mm:0} mm high), so no photo sees it: the top {unseen_mm:0} mm of the model and its height are not reliable; raise the camera to the top of the object, or measure the length with a tape";
    LEVELS_ABOVE_MODEL = "core.warning.levels_above_model":
        "levels {levels} mm are above the model ({height_mm:1} mm high) and were not measured";
    LEVELS_BELOW_MODEL = "core.warning.levels_below_model":
        "levels {levels} mm are below the model's lowest point ({base_mm:1} mm above the turntable) and were not measured";
    MODEL_FLOATS = "core.warning.model_floats":
        "the model's lowest point is {base_mm:1} mm above the turntable, where a model standing on it starts: the camera's height or pitch is probably off, so every height is too; check the tape measurement, or keep the turntable's rim in the photos";
    LEVELS_NEAR_TIP = "core.warning.levels_near_tip":
        "levels {levels} mm are within {tip_mm:0} mm of the tip, where the photos cannot resolve the rounded end well: expect errors of a few percent there";
    LEVELS_UNSEEN = "core.warning.levels_unseen":
        "levels {levels} mm are in the top part no photo sees and were not measured";
    REFERENCE_NEAR_END = "core.warning.reference_near_end":
        "the reference level is only {length_mm:1} mm from the distal end: check that it is the landmark you meant";
    FEW_VIEWS = "core.warning.few_views":
        "only {views} views: with fewer than {accurate_views} the volume and circumferences can be off by more than 1%; take 36 photos at 10 degree steps";
    MESH_NOT_CLOSED = "core.warning.mesh_not_closed": "the mesh is not closed; the volume may be wrong";
    SILHOUETTES_DISAGREE = "core.warning.silhouettes_disagree":
        "silhouettes disagree with the opposite views in {photos} (by more than {limit_px:1} px): the object may have moved on the turntable, or photos are missing or out of order";
    NOT_MIRRORED = "core.warning.not_mirrored":
        "opposite views are not mirror images (median disagreement {median_px:1} px): the turntable may have moved, or the photos do not cover one full turn";
    TOP_FADES = "core.warning.top_fades":
        "the top of the model is nearly the colour of the background in {photos}: the outline may stop short of its end, so the length, the volume and the top levels may come out too small; photograph it against a background that contrasts with it (a darker one behind a white model)";
    EVERY_PHOTO = "core.part.every_photo": "every photo";
    SEGMENTATION_JUMP = "core.warning.segmentation_jump":
        "segmentation changed a lot between {photo_a} and {photo_b} (area {area_a:0} vs {area_b:0} px, threshold {threshold_a:0} vs {threshold_b:0}): check those photos' outlines";

    // Errors about the photo set and each photo.
    NO_PHOTOS = "core.error.no_photos": "no photos were given";
    TOO_FEW_PHOTOS = "core.error.too_few_photos":
        "only {count} photos were given; tomolimb needs at least {min} views of a full turn (36 at 10 degree steps is best)";
    PHOTO_OTHER_SIZE = "core.error.photo_other_size":
        "is {width} x {height} pixels, unlike the first photo {first} ({first_width} x {first_height}); all photos must be the same size and orientation";
    PHOTO_OTHER_WORKING_SIZE = "core.error.photo_other_working_size":
        "is {width} x {height} after reduction, unlike the first photo ({first_width} x {first_height}); all photos must be the same size";
    VIEWS_MISMATCH = "core.error.views_mismatch": "says {views} views but {count} photos were given";
    OBJECT_CUT_LEFT = "core.error.object_cut_left":
        "the object touches the left edge of the photo, so part of it is cut off; move the camera back or centre the object";
    OBJECT_CUT_RIGHT = "core.error.object_cut_right":
        "the object touches the right edge of the photo, so part of it is cut off; move the camera back or centre the object";
    OBJECT_CUT_TOP = "core.error.object_cut_top":
        "the object touches the top edge of the photo, so part of it is cut off; move the camera back or centre the object";
    OBJECT_CUT_BOTTOM = "core.error.object_cut_bottom":
        "the object touches the bottom edge of the photo, so part of it is cut off; move the camera back or centre the object";
    FILE_EMPTY = "core.error.file_empty": "is empty (0 bytes)";
    HEIC = "core.error.heic":
        "is a HEIC/HEIF photo, which tomolimb cannot read; export it as JPEG (on iPhone: Settings > Camera > Formats > Most Compatible)";
    NOT_AN_IMAGE = "core.error.not_an_image": "is not a JPEG or PNG image";
    IMAGE_SIZE_ZERO = "core.error.image_size_zero": "has an image size of zero";
    TOO_MANY_PIXELS = "core.error.too_many_pixels": "is {width} x {height} pixels, more than the {limit} megapixel limit";
    JPEG_DAMAGED = "core.error.jpeg_damaged": "is a damaged JPEG ({detail})";
    JPEG_TRUNCATED = "core.error.jpeg_truncated": "is a truncated or damaged JPEG (the file ends before the image data does)";
    JPEG_NO_SIZE = "core.error.jpeg_no_size": "is a damaged JPEG (no image size)";
    JPEG_LAYOUT = "core.error.jpeg_layout": "is a JPEG tomolimb cannot read (unexpected colour layout)";
    PNG_DAMAGED = "core.error.png_damaged": "is a damaged PNG ({detail})";
    PNG_TRUNCATED = "core.error.png_truncated": "is a truncated or damaged PNG ({detail})";
    NO_OBJECT = "core.error.no_object": "no object found against the background";
    NO_OBJECT_ABOVE_THRESHOLD = "core.error.no_object_above_threshold":
        "no object found against the background (only {pixels} pixels brighter than the threshold {threshold})";
    NO_OBJECT_REGION_SMALL = "core.error.no_object_region_small":
        "no object found against the background (the largest bright region has only {pixels} of {total} pixels)";
    NO_OBJECT_OTSU_FEW = "core.error.no_object_otsu_few":
        "no object found against the background (only {pixels} of {total} pixels are brighter than the Otsu threshold {threshold})";
    NO_OBJECT_LOW_CONTRAST = "core.error.no_object_low_contrast":
        "no object found against the background (the bright pixels average grey {mean:0}, only {above:0} above the background {background:0}; at least {need:0} is needed)";
    BACKGROUND_TOO_FEW = "core.error.background_too_few": "at least three photos are needed to learn the background";
    BACKGROUND_SIZE_DIFFERS = "core.error.background_size_differs": "is not the same size as the other photos";
    BACKGROUND_TOO_SMALL = "core.error.background_too_small": "the photos are too small to learn the background from";
    MODEL_DOES_NOT_TURN = "core.error.model_does_not_turn":
        "the photos look the same from view to view: the model does not seem to turn on the turntable";
    OBJECT_TOO_SMALL = "core.error.object_too_small": "the object found is too small to measure";

    // Errors about the settings (named by the setting's key in front).
    FOCAL_NEEDED = "core.error.focal_needed":
        "is needed with --distance-mm: the photos carry no EXIF FocalLengthIn35mmFilm, so give the focal length in pixels";
    FOCAL_NEEDED_FOR_DIAMETER = "core.error.focal_needed_for_diameter":
        "is needed to measure the distance from the turntable's diameter: the photos carry no EXIF FocalLengthIn35mmFilm, so give the focal length in pixels (or the tape distance)";
    DISTANCE_NEEDED = "core.error.distance_needed":
        "is needed (with the camera height and a focal length), or give the turntable's diameter with its edge in the photos, or --reference-height-mm, the measured height of the object, for the orthographic model";
    DISTANCE_NEEDED_ORTHOGRAPHIC = "core.error.distance_needed_orthographic":
        "is needed (with the camera height and a focal length), or give --reference-height-mm, the measured height of the object, for the orthographic model";
    DISTANCE_NEEDED_NO_TURNTABLE = "core.error.distance_needed_no_turntable":
        "is needed: the turntable's edge could not be measured in the photos, so its diameter cannot give the distance (measure the distance with a tape, or keep the whole turntable in view against a plain background)";
    WORKING_WIDTH_TOO_WIDE = "core.error.working_width_too_wide": "{width} px is wider than the photos ({photo_width} px)";
    VOXEL_TOO_FINE = "core.error.voxel_too_fine":
        "{voxel_mm} mm makes a grid of {nodes} nodes, too many for this device; use a larger voxel";

    SETTINGS_INVALID = "core.error.settings_invalid": "are not valid ({detail})";
    SETTINGS_NOT_VALID = "core.error.settings_not_valid": "the settings are not valid ({detail})";
    MUST_BE_POSITIVE = "core.error.must_be_positive": "must be a positive {what}, not {value}";
    MUST_BE_BETWEEN = "core.error.must_be_between": "must be between {low} and {high} {unit}, not {value}";
    MUST_BE_WHOLE = "core.error.must_be_whole": "must be a whole number of at least {min}, not {value}";
    LEVELS_MUST_BE_POSITIVE = "core.error.levels_must_be_positive": "heights must be positive millimetres, not {value}";
    WHAT_DISTANCE_MM = "core.part.distance_mm": "distance in millimetres";
    WHAT_HEIGHT_MM = "core.part.height_mm": "height in millimetres";
    WHAT_FOCAL_PX = "core.part.focal_px": "focal length in pixels";
    WHAT_SIZE_MM = "core.part.size_mm": "size in millimetres";
    UNIT_DEGREES = "core.part.degrees": "degrees";
    UNIT_MILLIMETRES = "core.part.millimetres": "millimetres";
    UNIT_DISTORTION = "core.part.distortion": "(a distortion coefficient)";

    REFERENCE_ABOVE_MODEL = "core.error.reference_above_model":
        "is {reference_mm} mm above the turntable, but the model is only {height_mm:1} mm high";
    RIG_NOT_POSITIVE = "core.error.rig_not_positive": "{field} must be a positive number, not {value}";
    RIG_NEWER_VERSION = "core.error.rig_version":
        "is a version {version} profile; this tomolimb reads version {reads} (save the set-up again)";
    RIG_FOCAL_NEEDS_SIZE = "core.error.rig_focal_needs_size":
        "focal_px needs focal_photo_width and focal_photo_height, the size of the photos it was measured on";
    RIG_OTHER_SHAPE = "core.error.rig_other_shape":
        "its focal length was measured on {rig_width} x {rig_height} photos, but these are {width} x {height}: another camera or a cropped photo; measure the set-up again";

    // Errors of the reconstruction itself.
    FILLS_VIEW = "core.error.fills_view": "the object fills the whole field of view; move the camera back";
    TOO_CLOSE = "core.error.too_close": "the object is too close to the camera for the distance given";
    BELOW_TURNTABLE = "core.error.below_turntable": "the object appears below the turntable plane; check the camera height";
    NO_SILHOUETTE = "core.error.no_silhouette": "no silhouette was found in any photo";
    EMPTY_MODEL = "core.error.empty_model": "The reconstruction is empty: no part of the object lies above the turntable plane.";
    AXIS_TOO_FEW_VIEWS = "core.error.axis_too_few_views": "at least two views are needed to find the turntable axis";
    AXIS_ROWS_NOT_SHARED = "core.error.axis_rows_not_shared":
        "the silhouettes do not share enough image rows to find the turntable axis; check that every photo shows the whole object";
    AXIS_TOO_FEW_ROWS = "core.error.axis_too_few_rows": "too few usable image rows to find the turntable axis";
    AOP_CANNOT_WRITE = "core.error.aop_cannot_write": "the model cannot be written as an AOP file: {why}";

    // Errors of a comparison of two models (recon's compare).
    MODEL_NOT_CLOSED = "core.error.model_not_closed":
        "is not a closed surface (it has holes or loose edges), so its volume cannot be compared";
    MODELS_DO_NOT_OVERLAP = "core.error.models_do_not_overlap":
        "the models cannot be compared: they do not overlap in height";
    MODELS_NO_SPOKE = "core.error.models_no_spoke":
        "the models cannot be compared: no spoke from the first model's axis meets the second";
    MODELS_NO_VOLUME = "core.error.models_no_volume":
        "the models cannot be compared: a model has no volume (is it closed and facing outwards?)";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn english_fills_text_numbers_and_parts() {
        let m = msg!(BASE_UNCLEAR, what = BASE_LEVEL, level_cost = NOTHING);
        assert_eq!(
            m.to_string(),
            "the base of the object is not flat or not clear in the photos, so the camera is taken as level"
        );
        let m = msg!(CAMERA_HEIGHT_CORRECTED, height_mm = 121.44, typed_mm = 118.0);
        assert_eq!(
            m.to_string(),
            "the base of the object puts the camera 121.4 mm above the turntable, not 118.0 mm as typed; 121.4 mm is used (check the tape measurement)"
        );
        let m = msg!(LEVELS_UNSEEN, levels = vec![120.5, 140.0]);
        assert_eq!(m.to_string(), "levels 120.5, 140 mm are in the top part no photo sees and were not measured");
        let m = msg!(TOO_FEW_PHOTOS, count = 3usize, min = 8usize);
        assert!(m.to_string().starts_with("only 3 photos were given"));
        assert_eq!(Message::from("as it is").to_string(), "as it is");
    }

    #[test]
    fn every_key_is_unique_and_its_placeholders_well_formed() {
        let mut keys: Vec<&str> = ALL.iter().map(|t| t.key).collect();
        keys.sort();
        let n = keys.len();
        keys.dedup();
        assert_eq!(keys.len(), n, "a key is used twice");
        for t in ALL {
            assert!(t.key.starts_with("core."), "{}", t.key);
            for p in t.placeholders() {
                if let Some((_, d)) = p.split_once(':') {
                    assert!(d.parse::<usize>().is_ok(), "{}: {p}", t.key);
                }
            }
        }
    }

    #[test]
    fn the_json_form_is_key_and_values() {
        let m = msg!(BASE_UNCLEAR, what = BASE_LEVEL, level_cost = NOTHING);
        let j = serde_json::to_string(&m).unwrap_or_default();
        assert_eq!(
            j,
            r#"{"key":"core.warning.base_unclear","values":{"level_cost":{"key":"core.part.nothing","values":{}},"what":{"key":"core.part.level","values":{}}}}"#
        );
    }
}
