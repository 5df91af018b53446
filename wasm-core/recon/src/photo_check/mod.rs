//! The photo check: before anything is built, what in each photo will spoil
//! the model and what to do about it. Each photo is measured once, when it is
//! decoded and segmented ([`measure`], in the photo workers); the set is then
//! judged as a whole ([`check`]), since most problems show as one photo
//! unlike the others: softer edges, darker, a turn repeated or skipped,
//! another size or camera. The result is a list of flags, each a message key
//! with values (the app words it in the user's language; report.json keeps
//! the keys), never a reason to refuse the build.

mod camera;
mod exposure;
mod frame;
mod sequence;
mod sharpness;
mod texture;

use crate::decode::PhotoInfo;
use crate::grid::{Grey, Mask};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use ts_rs::TS;

/// What one photo's check measured (working pixels unless said).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, TS)]
pub struct PhotoMeasures {
    pub name: String,
    /// Full size after orientation, and the camera, from the headers.
    pub width: usize,
    pub height: usize,
    pub camera: Option<String>,
    pub focal_35mm: Option<f64>,
    /// Working size the rest was measured at.
    pub work_width: usize,
    pub work_height: usize,
    /// How wide the model's outline is, px: the median over its contrasted
    /// edge points of the contrast across the edge over the steepest
    /// gradient (about 2 for a sharp photo, 2.5 sigma for a blur of sigma).
    /// None when the outline has too little contrast to tell.
    pub edge_px: Option<f64>,
    /// The model's brightness: the 95th percentile of its luma (0-255).
    pub model_p95: f64,
    /// Share of the model's pixels at the top of the range (burnt out).
    pub model_clipped: f64,
    /// Share of the frame's border (left, right, top bands, away from the
    /// model) that is busy: a local luma change a plain wall or cloth does
    /// not have.
    pub background_busy: f64,
    /// The silhouette reaches the left, right, top, bottom edge of the frame.
    pub cut: [bool; 4],
    /// Per working row, the silhouette's left and right edge (px), -1 where
    /// the row is empty: the turn's sequence is judged from these.
    pub left: Vec<f32>,
    pub right: Vec<f32>,
}

/// A value in a flag's message: a number (formatted for the language) or text.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, TS)]
#[serde(untagged)]
pub enum FlagValue {
    Number(f64),
    Text(String),
}

/// One problem with one photo: its file, its place in the set (0-based), the
/// message key (`photo_check.blurred`) and the message's values (always
/// `number`, the photo's place counted from 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, TS)]
pub struct PhotoFlag {
    pub photo: String,
    pub view: usize,
    pub key: String,
    pub values: BTreeMap<String, FlagValue>,
}

/// Flags of a set, in photo order.
pub(crate) struct Flags {
    names: Vec<String>,
    out: Vec<PhotoFlag>,
}

impl Flags {
    fn new(names: Vec<String>) -> Self {
        Flags { names, out: Vec::new() }
    }
    /// Flag photo `view` with `key` (without the `photo_check.` prefix).
    pub(crate) fn add(&mut self, view: usize, key: &str, values: &[(&str, FlagValue)]) {
        let mut v: BTreeMap<String, FlagValue> = values.iter().map(|(k, x)| (k.to_string(), x.clone())).collect();
        v.insert("number".into(), FlagValue::Number((view + 1) as f64));
        self.out.push(PhotoFlag {
            photo: self.names[view].clone(),
            view,
            key: format!("photo_check.{key}"),
            values: v,
        });
    }
}

/// A number rounded to `digits` decimals, as a message value.
pub(crate) fn n(x: f64, digits: i32) -> FlagValue {
    let p = 10f64.powi(digits);
    FlagValue::Number((x * p).round() / p)
}

/// Measure one photo: its working luma, the silhouette found in it (the
/// full-size mask of the working image) and its headers.
pub fn measure(name: &str, info: &PhotoInfo, luma: &Grey, mask: &Mask) -> PhotoMeasures {
    let (left, right) = frame::extents(mask);
    let (model_p95, model_clipped) = exposure::model_light(luma, mask);
    PhotoMeasures {
        name: name.to_string(),
        width: info.width,
        height: info.height,
        camera: info.camera.clone(),
        focal_35mm: info.focal_35mm,
        work_width: luma.width,
        work_height: luma.height,
        edge_px: sharpness::edge_width(luma, mask),
        model_p95,
        model_clipped,
        background_busy: texture::busy_share(luma, mask),
        cut: frame::cut(mask),
        left,
        right,
    }
}

/// Judge a set of photos (in photo order) measured by [`measure`]; `None`
/// for a photo that could not be measured (its error is reported elsewhere).
pub fn check(photos: &[Option<PhotoMeasures>]) -> Vec<PhotoFlag> {
    let names = photos
        .iter()
        .enumerate()
        .map(|(i, p)| p.as_ref().map_or(format!("photo {}", i + 1), |p| p.name.clone()))
        .collect();
    let mut flags = Flags::new(names);
    camera::check(photos, &mut flags);
    sharpness::check(photos, &mut flags);
    exposure::check(photos, &mut flags);
    frame::check(photos, &mut flags);
    texture::check(photos, &mut flags);
    sequence::check(photos, &mut flags);
    let mut out = flags.out;
    // Photo order, then the order the checks ran in (stable).
    out.sort_by_key(|f| f.view);
    out
}

/// The median of some values (None when empty).
pub(crate) fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    Some(if v.len() % 2 == 1 { v[m] } else { 0.5 * (v[m - 1] + v[m]) })
}

#[cfg(test)]
pub(crate) mod testing {
    //! Synthetic photos: a bright rounded model on a dark plain background.
    use crate::grid::{Grey, Mask};

    /// A `w` x `h` scene: a model of half-width `r` (px) centred at column
    /// `cx`, from row `top` to row `bottom` (exclusive), at `level` on `bg`,
    /// its edge blurred by a Gaussian of `sigma` px.
    // A test scene reads best with its few numbers in a row at each call.
    #[allow(clippy::too_many_arguments)]
    pub fn scene(
        w: usize,
        h: usize,
        cx: f64,
        r: f64,
        top: usize,
        bottom: usize,
        level: f64,
        bg: f64,
        sigma: f64,
    ) -> (Grey, Mask) {
        let mut g = Grey::new(w, h);
        let mut m = Mask::new(w, h);
        for y in 0..h {
            let inside_rows = y >= top && y < bottom;
            // Coverage of an edge at signed distance d through a Gaussian: a smooth step.
            let step = |d: f64| {
                if sigma <= 0.0 {
                    d.clamp(-0.5, 0.5) + 0.5
                } else {
                    0.5 * (1.0 + erf(d / (sigma * std::f64::consts::SQRT_2)))
                }
            };
            let dy = ((y as f64 + 0.5) - top as f64).min(bottom as f64 - (y as f64 + 0.5));
            for x in 0..w {
                let d = r - ((x as f64 + 0.5) - cx).abs();
                let cover = step(d) * step(dy);
                // A gently shaded model: brighter in the middle.
                let shade = level * (0.8 + 0.2 * (1.0 - ((x as f64 - cx) / r).powi(2)).max(0.0));
                g.data[y * w + x] = (bg + (shade - bg) * cover).round().clamp(0.0, 255.0) as u8;
                m.data[y * w + x] = (inside_rows && d > 0.0) as u8;
            }
        }
        (g, m)
    }

    /// Abramowitz and Stegun 7.1.26 (|error| < 1.5e-7).
    pub fn erf(x: f64) -> f64 {
        let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
        let y = 1.0
            - (((((1.061_405_429 * t - 1.453_152_027) * t) + 1.421_413_741) * t - 0.284_496_736) * t + 0.254_829_592)
                * t
                * (-x * x).exp();
        y.copysign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::testing::scene;
    use super::*;
    use crate::decode::Format;

    fn info() -> PhotoInfo {
        PhotoInfo {
            format: Format::Jpeg,
            width: 640,
            height: 480,
            orientation: 1,
            focal_35mm: Some(28.0),
            camera: Some("Phone A".into()),
        }
    }

    /// A turntable set of an elliptical model: view k's half-width follows the ellipse's projected width.
    fn set(n: usize, angle: impl Fn(usize) -> f64) -> Vec<Option<PhotoMeasures>> {
        (0..n)
            .map(|k| {
                let a = angle(k).to_radians();
                let r = (60f64.powi(2) * a.cos().powi(2) + 35f64.powi(2) * a.sin().powi(2)).sqrt();
                let (g, m) = scene(640, 480, 320.0 + 15.0 * a.sin(), r, 80, 420, 200.0, 12.0, 0.6);
                Some(measure(&format!("view_{k:03}.jpg"), &info(), &g, &m))
            })
            .collect()
    }

    #[test]
    fn a_good_set_has_no_flag() {
        let flags = check(&set(36, |k| k as f64 * 10.0));
        assert!(flags.is_empty(), "{flags:?}");
    }

    #[test]
    fn flags_name_the_photo_and_its_number() {
        let mut s = set(12, |k| k as f64 * 30.0);
        let m = s[4].as_mut().unwrap();
        m.cut[0] = true;
        let flags = check(&s);
        assert_eq!(flags.len(), 1, "{flags:?}");
        assert_eq!(flags[0].photo, "view_004.jpg");
        assert_eq!(flags[0].key, "photo_check.cut_left");
        assert_eq!(flags[0].values["number"], FlagValue::Number(5.0));
    }

    #[test]
    fn an_unmeasured_photo_is_left_to_its_error() {
        let mut s = set(12, |k| k as f64 * 30.0);
        s[3] = None;
        // Its neighbours now look like a skipped turn, but a missing
        // measurement is not a missing photo: nothing is said about it.
        let flags = check(&s);
        assert!(flags.iter().all(|f| f.view != 3), "{flags:?}");
    }

    #[test]
    fn flags_serialise_as_key_and_values() {
        let mut s = set(12, |k| k as f64 * 30.0);
        s[2].as_mut().unwrap().cut[2] = true;
        let json = serde_json::to_value(check(&s)).unwrap();
        assert_eq!(json[0]["key"], "photo_check.cut_top");
        assert_eq!(json[0]["values"]["number"], 3.0);
    }
}
