//! truth.json for a rendered photo set: the exact answer (height, volume,
//! levels), the calibration the photos were taken with (everything a
//! validation compares estimates against: camera pose and lens, the exact
//! turn of every view), the render settings, and per photo its file, turn
//! angle and exposure and white-balance gains.
//!
//! Fields of before issue 8 keep their names, places and meanings (and six
//! decimals); the new ones are written in full precision, so reading them
//! back gives the very numbers the renderer used (`angles_rad` are the
//! radians it turned the model by; `angles_deg` the same in degrees).

use super::encode::focal_35mm_from_px;
use super::truth::Truth;
use super::{disc, RenderSettings};
use recon::camera::focal_px_from_35mm;

/// What the command line knows about a set beyond its settings.
pub struct SetInfo<'a> {
    pub truth: &'a Truth,
    pub settings: &'a RenderSettings,
    /// "shape ..." or "stl FILE scale S".
    pub source: &'a str,
    /// The axis tilt as typed, degrees (printed as given).
    pub tilt_deg: f64,
    /// The step the table was turned by between photos, degrees (None for
    /// an explicit list of angles: their mean step).
    pub step_deg: Option<f64>,
    /// The turn angles in degrees as the set was made from them (a list
    /// given or made in degrees); None: the settings' radians converted.
    pub angles_deg: Option<&'a [f64]>,
    /// The largest per-view turn error asked for, degrees.
    pub turn_error_deg: f64,
    /// EXIF FocalLengthIn35mmFilm written into the photos (whole mm).
    pub exif_focal_35mm: Option<u16>,
    pub light: &'a str,
    pub colour: &'a str,
    pub format: &'a str,
    pub quality: usize,
    pub orientation: usize,
    pub files: &'a [String],
}

/// `decimals` decimals, trailing zeros trimmed, `-0` as `0`, and `null`
/// for what JSON cannot hold.
fn trimmed(x: f64, decimals: usize) -> String {
    if !x.is_finite() {
        return "null".into();
    }
    let s = format!("{x:.decimals$}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// Six decimals, trailing zeros trimmed (the fields of before issue 8).
pub fn jnum(x: f64) -> String {
    trimmed(x, 6)
}

/// Twelve decimals, trailing zeros trimmed: degrees converted from the
/// radians the renderer used (6.000000000000001 reads 6).
pub fn jdeg(x: f64) -> String {
    trimmed(x, 12)
}

/// Shortest text that reads back as the same f64.
pub fn jexact(x: f64) -> String {
    if x.is_finite() {
        if x == 0.0 {
            "0".into()
        } else {
            format!("{x}")
        }
    } else {
        "null".into()
    }
}

pub fn jstr(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

fn jlist(v: &[f64], f: fn(f64) -> String) -> String {
    format!("[{}]", v.iter().map(|&x| f(x)).collect::<Vec<_>>().join(", "))
}

pub fn json(info: &SetInfo<'_>) -> String {
    let (t, s) = (info.truth, info.settings);
    let c = &s.camera;
    let opt = |v: Option<f64>| v.map_or("null".to_string(), jnum);
    let levels: Vec<String> = t
        .levels
        .iter()
        .map(|l| {
            format!(
                "    {{\"height_mm\": {}, \"circumference_mm\": {}, \"tape_circumference_mm\": {}, \"area_mm2\": {}, \"width_a_mm\": {}, \"width_b_mm\": {}}}",
                jnum(l.height_mm),
                jnum(l.circumference_mm),
                jnum(l.tape_circumference_mm),
                jnum(l.area_mm2),
                jnum(l.width_a_mm),
                jnum(l.width_b_mm)
            )
        })
        .collect();
    let focal_px = c.focal_px();
    let focal_35 = focal_px.map(|f| focal_35mm_from_px(f, c.width, c.height));
    let focal_exif = info.exif_focal_35mm.map(|f| focal_px_from_35mm(f as f64, c.width, c.height));
    let angles_deg: Vec<f64> =
        info.angles_deg.map_or_else(|| s.angles_rad().iter().map(|a| a.to_degrees()).collect(), <[f64]>::to_vec);
    let direction = s.turn.as_ref().map_or(s.direction, |t| t.direction());
    // The nominal step, and each view's error against it.
    let step_deg = match (info.step_deg, &s.turn, angles_deg.len()) {
        (Some(step), _, _) => step,
        (None, None, n) => 360.0 / n.max(1) as f64,
        (None, Some(_), n) if n >= 2 => (angles_deg[n - 1] - angles_deg[0]).abs() / (n - 1) as f64,
        _ => 0.0,
    };
    let turn_errors: Vec<f64> =
        angles_deg.iter().enumerate().map(|(k, a)| a - direction.sign() * step_deg * k as f64).collect();
    let calibration = format!(
        "{{\n    \"projection\": {},\n    \"distance_mm\": {},\n    \"camera_height_mm\": {},\n    \"focal_px\": {},\n    \
\"focal_35mm\": {},\n    \"exif_focal_35mm\": {},\n    \"focal_px_from_exif\": {},\n    \"views\": {},\n    \"direction\": {},\n    \
\"axis_offset_mm\": {},\n    \"tilt_deg\": {},\n    \"width\": {},\n    \"height\": {},\n    \"mm_per_px\": {},\n    \
\"pitch_deg\": {},\n    \"roll_deg\": {},\n    \"pitch_rad\": {},\n    \"roll_rad\": {},\n    \"k1\": {},\n    \"k2\": {},\n    \"principal_px\": {},\n    \
\"step_deg\": {},\n    \"turn_error_deg\": {},\n    \"angles_deg\": {},\n    \"angles_rad\": {}\n  }}",
        jstr(if focal_px.is_some() { "pinhole" } else { "orthographic" }),
        opt(c.distance_mm()),
        jnum(c.camera_height_mm),
        opt(focal_px),
        opt(focal_35),
        info.exif_focal_35mm.map_or("null".into(), |v| v.to_string()),
        opt(focal_exif),
        s.views,
        jstr(direction.name()),
        jnum(c.axis_offset_mm),
        jnum(info.tilt_deg),
        c.width,
        c.height,
        jnum(c.mm_per_px_at_axis()),
        jdeg(c.pitch_rad.to_degrees()),
        jdeg(c.roll_rad.to_degrees()),
        jexact(c.pitch_rad),
        jexact(c.roll_rad),
        jexact(c.k1),
        jexact(c.k2),
        jlist(&c.principal, jexact),
        jexact(step_deg),
        jexact(info.turn_error_deg),
        jlist(&angles_deg, jexact),
        jlist(&s.angles_rad(), jexact),
    );
    let backdrop = match &s.backdrop {
        None => "null".to_string(),
        Some(b) => format!(
            "{{\"colour\": {}, \"gradient\": {}, \"cloth\": {}}}",
            jlist(&b.colour, jexact),
            jexact(b.gradient),
            jexact(b.cloth)
        ),
    };
    let background_grey = match &s.backdrop {
        None => s.background,
        Some(b) => 0.299 * b.colour[0] + 0.587 * b.colour[1] + 0.114 * b.colour[2],
    };
    let table = match &s.disc {
        None => "null".to_string(),
        Some(d) => format!(
            "{{\"radius_mm\": {}, \"thickness_mm\": {}, \"colour\": {}, \"marks_deg\": {}, \"tick_width_mm\": {}, \"tick_length_mm\": {}, \"tick_colour\": {}, \"zero_colour\": {}}}",
            jexact(d.radius_mm),
            jexact(d.thickness_mm),
            jlist(&d.colour, jexact),
            jexact(d.marks_deg),
            jexact(disc::TICK_WIDTH_MM),
            jexact(disc::TICK_LENGTH_MM),
            jlist(&d.tick_colour(), jexact),
            jlist(&disc::ZERO_COLOUR, jexact),
        ),
    };
    let (az, el) = s.light.azimuth_elevation_deg();
    let render = format!(
        "{{\"light\": {}, \"colour\": {}, \"ambient\": {}, \"albedo\": {}, \"background\": {}, \"noise\": {}, \"blur_px\": {}, \"supersample\": {}, \
\"seed\": {}, \"format\": {}, \"quality\": {}, \"orientation\": {},\n    \
\"channels\": {}, \"model_colour\": {}, \"backdrop\": {}, \"vignette\": {},\n    \
\"disc\": {},\n    \
\"light_towards\": {}, \"light_azimuth_deg\": {}, \"light_elevation_deg\": {}, \"light_size_deg\": {}, \"shadows\": {},\n    \
\"exposure\": {{\"gain\": {}, \"white_balance\": {}}}}}",
        jstr(info.light),
        jstr(info.colour),
        jnum(s.ambient),
        jnum(s.albedo),
        jnum(background_grey),
        jnum(s.noise_sigma),
        jnum(s.blur_sigma_px),
        s.supersample,
        s.seed,
        jstr(info.format),
        info.quality,
        info.orientation,
        if s.photo_has_colour() { 3 } else { 1 },
        jlist(&s.model_colour, jexact),
        backdrop,
        jexact(s.vignette),
        table,
        jlist(&s.light.towards, jexact),
        jdeg(az),
        jdeg(el),
        jdeg(s.light.size_rad.to_degrees()),
        s.shadows && s.disc.is_some(),
        jexact(s.exposure.gain),
        jexact(s.exposure.white_balance),
    );
    let photos: Vec<String> = info
        .files
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let g = s.photo_gains(k);
            format!(
                "    {{\"file\": {}, \"angle_deg\": {}, \"turn_error_deg\": {}, \"exposure_gain\": {}, \"white_balance\": {}}}",
                jstr(f),
                angles_deg.get(k).map_or("null".into(), |&a| jexact(a)),
                turn_errors.get(k).map_or("null".into(), |&e| jexact(e)),
                jexact(g.exposure),
                jlist(&g.white_balance, jexact)
            )
        })
        .collect();
    let files: Vec<String> = info.files.iter().map(|n| jstr(n)).collect();
    format!(
        "{{\n  \"source\": {},\n  \"height_mm\": {},\n  \"volume_mm3\": {},\n  \"volume_ml\": {},\n  \"levels\": [\n{}\n  ],\n  \
\"calibration\": {},\n  \"render\": {},\n  \"photos\": [\n{}\n  ],\n  \"files\": [{}]\n}}\n",
        jstr(info.source),
        jnum(t.height_mm),
        jnum(t.volume_mm3),
        jnum(t.volume_ml),
        levels.join(",\n"),
        calibration,
        render,
        photos.join(",\n"),
        files.join(", ")
    )
}
