//! A photo of another size or from another camera than the rest of the set:
//! another phone, the zoom or a portrait photo among landscape ones, an
//! edited copy. The set's size, camera and focal length are what most of its
//! photos have; a photo unlike them is named.

use super::{n, FlagValue, Flags, PhotoMeasures};

/// The most common value (the first of equals), None when there is none.
fn most_common<T: PartialEq + Clone>(values: impl Iterator<Item = T>) -> Option<T> {
    let mut counts: Vec<(T, usize)> = Vec::new();
    for v in values {
        match counts.iter_mut().find(|(x, _)| *x == v) {
            Some((_, c)) => *c += 1,
            None => counts.push((v, 1)),
        }
    }
    let best = counts.iter().map(|(_, c)| *c).max()?;
    counts.into_iter().find(|(_, c)| *c == best).map(|(v, _)| v)
}

pub(super) fn check(photos: &[Option<PhotoMeasures>], flags: &mut Flags) {
    let ms = || photos.iter().enumerate().filter_map(|(k, p)| p.as_ref().map(|p| (k, p)));
    if ms().count() < 2 {
        return;
    }
    let size = most_common(ms().map(|(_, p)| (p.width, p.height)));
    let camera = most_common(ms().filter_map(|(_, p)| p.camera.clone()));
    // Whole millimetres: EXIF stores an integer.
    let focal = most_common(ms().filter_map(|(_, p)| p.focal_35mm.map(|f| f.round() as i64)));
    for (k, p) in ms() {
        if let Some((w, h)) = size {
            if (p.width, p.height) != (w, h) {
                flags.add(
                    k,
                    "other_size",
                    &[
                        ("width", n(p.width as f64, 0)),
                        ("height", n(p.height as f64, 0)),
                        ("set_width", n(w as f64, 0)),
                        ("set_height", n(h as f64, 0)),
                    ],
                );
                continue;
            }
        }
        if let (Some(c), Some(set)) = (&p.camera, &camera) {
            if c != set {
                flags.add(
                    k,
                    "other_camera",
                    &[("camera", FlagValue::Text(c.clone())), ("set_camera", FlagValue::Text(set.clone()))],
                );
                continue;
            }
        }
        if let (Some(f), Some(set)) = (p.focal_35mm, focal) {
            if f.round() as i64 != set {
                flags.add(k, "other_zoom", &[("focal_mm", n(f, 0)), ("set_focal_mm", n(set as f64, 0))]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::scene;
    use super::super::{check as check_set, measure, FlagValue};
    use crate::decode::{Format, PhotoInfo};

    fn set(infos: &[PhotoInfo]) -> Vec<(usize, String, Option<FlagValue>)> {
        let (g, m) = scene(200, 150, 100.0, 40.0, 20, 130, 200.0, 10.0, 0.5);
        let s: Vec<_> = infos.iter().enumerate().map(|(k, i)| Some(measure(&format!("p{k}"), i, &g, &m))).collect();
        check_set(&s).into_iter().map(|f| (f.view, f.key, f.values.get("set_camera").cloned())).collect()
    }

    fn info(w: usize, h: usize, camera: Option<&str>, f: Option<f64>) -> PhotoInfo {
        PhotoInfo {
            format: Format::Jpeg,
            width: w,
            height: h,
            orientation: 1,
            focal_35mm: f,
            camera: camera.map(String::from),
        }
    }

    #[test]
    fn one_camera_one_size_is_quiet() {
        let i = info(4000, 3000, Some("Phone A"), Some(26.0));
        assert!(set(&[i.clone(), i.clone(), i]).is_empty());
    }

    #[test]
    fn the_odd_photo_out_is_named() {
        let a = info(4000, 3000, Some("Phone A"), Some(26.0));
        let got = set(&[
            a.clone(),
            info(3000, 4000, Some("Phone A"), Some(26.0)),
            a.clone(),
            info(4000, 3000, Some("Phone B"), Some(26.0)),
            a.clone(),
            info(4000, 3000, Some("Phone A"), Some(52.0)),
        ]);
        assert_eq!(
            got,
            vec![
                (1, "photo_check.other_size".into(), None),
                (3, "photo_check.other_camera".into(), Some(FlagValue::Text("Phone A".into()))),
                (5, "photo_check.other_zoom".into(), None),
            ]
        );
    }

    #[test]
    fn photos_without_exif_are_not_another_camera() {
        let a = info(4000, 3000, Some("Phone A"), Some(26.0));
        assert!(set(&[a.clone(), info(4000, 3000, None, None), a]).is_empty());
    }
}
