//! A photo that repeats or skips a turn, from the silhouettes' outlines over
//! the sequence. Seen from a fixed camera, the model's left and right edge at
//! each height change smoothly as the table turns, by about as much from one
//! photo to the next as between their neighbours. A photo taken twice
//! without turning looks like the one before it (a step near zero); a turn
//! skipped, or the table turned twice, is a step about twice its neighbours'.
//! The sequence is a loop (the last photo is a step before the first), so an
//! extra photo after a full turn is a repeat of the first.

use super::{median, Flags, PhotoMeasures};

/// Heights the outlines are compared at, spread over the model's middle.
const ROWS: usize = 40;
/// The share of the model's height left out at the base and at the tip
/// (the turntable, the rounded end).
const TRIM: f64 = 0.1;
/// Photos needed for a sequence with neighbours on both sides.
const MIN_PHOTOS: usize = 8;
/// Steps smaller than this (px, mean over the outline) are too small to
/// compare: a model that looks the same from every side tells nothing.
const MIN_STEP_PX: f64 = 1.0;
/// A step below this share of the smaller of its neighbours' is a repeat...
const REPEAT: f64 = 0.25;
/// ...and above this multiple of the median of the four around it, a skip.
const SKIP: f64 = 1.7;
/// And by this many pixels at least: outlines are whole pixels, and steps
/// of one or two pixels double by rounding alone.
const SKIP_EXCESS_PX: f64 = 1.5;

pub(super) fn check(photos: &[Option<PhotoMeasures>], flags: &mut Flags) {
    let n = photos.len();
    if n < MIN_PHOTOS {
        return;
    }
    // Every photo measured, at one working size: else another flag or an
    // error says what is wrong, and the sequence is not judged.
    let Some(ms) = photos.iter().map(|p| p.as_ref()).collect::<Option<Vec<_>>>() else { return };
    let (w, h) = (ms[0].work_width, ms[0].work_height);
    if ms.iter().any(|m| m.work_width != w || m.work_height != h || m.left.len() != h || m.right.len() != h) {
        return;
    }
    // The rows every photo shows the model in.
    let shown: Vec<usize> = (0..h).filter(|&y| ms.iter().all(|m| m.left[y] >= 0.0)).collect();
    let (Some(&top), Some(&bottom)) = (shown.first(), shown.last()) else { return };
    let span = (bottom - top) as f64;
    let rows: Vec<usize> = (0..ROWS)
        .map(|i| top + (span * (TRIM + (1.0 - 2.0 * TRIM) * i as f64 / (ROWS - 1) as f64)).round() as usize)
        .filter(|&y| ms.iter().all(|m| m.left[y] >= 0.0))
        .collect();
    if rows.len() < ROWS / 2 {
        return;
    }
    let dist = |a: &PhotoMeasures, b: &PhotoMeasures| {
        rows.iter().map(|&y| ((a.left[y] - b.left[y]).abs() + (a.right[y] - b.right[y]).abs()) as f64).sum::<f64>()
            / (2 * rows.len()) as f64
    };
    // step[k]: from photo k to photo k + 1 (the last to the first).
    let step: Vec<f64> = (0..n).map(|k| dist(ms[k], ms[(k + 1) % n])).collect();
    for k in 0..n {
        let (this, next) = (k, (k + 1) % n);
        let other = super::FlagValue::Number((this + 1) as f64);
        let other_name = super::FlagValue::Text(ms[this].name.clone());
        // A repeat is one still step between two that move: where the
        // model's outline turns back (an extreme of its sway), two steps in
        // a row are small, and that is no repeat.
        let beside = step[(k + n - 1) % n].min(step[(k + 1) % n]);
        if beside >= MIN_STEP_PX && step[k] < REPEAT * beside {
            flags.add(next, "repeats", &[("other", other), ("other_name", other_name)]);
            continue;
        }
        // A skip is one step as large as two of those around it.
        let around = median([n - 2, n - 1, 1, 2].iter().map(|d| step[(k + d) % n]).collect()).unwrap_or(0.0);
        if around >= MIN_STEP_PX && step[k] > SKIP * around && step[k] > around + SKIP_EXCESS_PX && next != 0 {
            // (A big step back to the first photo is a set that does not
            // close its turn: the turn angles say so, not a missing photo.)
            flags.add(next, "skips", &[("other", other), ("other_name", other_name)]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::scene;
    use super::super::{check as check_set, measure, PhotoMeasures};
    use crate::decode::{Format, PhotoInfo};
    use crate::grid::{Grey, Mask};

    /// View at `deg` of a model whose elliptical sections turn and move off
    /// the axis with height, as a residual limb's do.
    fn view(k: usize, deg: f64) -> Option<PhotoMeasures> {
        let info =
            PhotoInfo { format: Format::Png, width: 400, height: 300, orientation: 1, focal_35mm: None, camera: None };
        let (mut g, mut m) = (Grey::new(400, 300), Mask::new(400, 300));
        for y in 40..270 {
            let a = deg.to_radians() + y as f64 / 90.0;
            let r = (55f64.powi(2) * a.cos().powi(2) + 30f64.powi(2) * a.sin().powi(2)).sqrt();
            let c = 200.0 + 20.0 * (deg.to_radians() + y as f64 / 60.0).sin();
            for x in 0..400 {
                let inside = ((x as f64 + 0.5) - c).abs() < r;
                m.data[y * 400 + x] = inside as u8;
                g.data[y * 400 + x] = if inside { 200 } else { 12 };
            }
        }
        Some(measure(&format!("p{k:02}.png"), &info, &g, &m))
    }

    fn keys(angles: &[f64]) -> Vec<(usize, String)> {
        let set: Vec<_> = angles.iter().enumerate().map(|(k, &a)| view(k, a)).collect();
        check_set(&set).into_iter().map(|f| (f.view, f.key)).collect()
    }

    #[test]
    fn an_even_turn_is_quiet() {
        let a: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
        assert!(keys(&a).is_empty(), "{:?}", keys(&a));
        // A hand-turned table, a degree or two off per view.
        let a: Vec<f64> = (0..36).map(|k| k as f64 * 10.0 + [0.0, 1.5, -1.8, 0.7, -0.4, 1.9][k % 6]).collect();
        assert!(keys(&a).is_empty(), "{:?}", keys(&a));
    }

    #[test]
    fn a_photo_taken_twice_repeats() {
        let mut a: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
        for x in &mut a[13..] {
            *x -= 10.0;
        }
        assert_eq!(keys(&a), vec![(13, "photo_check.repeats".to_string())]);
    }

    #[test]
    fn a_turn_skipped_is_named() {
        let mut a: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
        for x in &mut a[20..] {
            *x += 10.0;
        }
        // The photo after the skip; and the last photo, a full turn after
        // the first, repeats it.
        assert_eq!(keys(&a), vec![(0, "photo_check.repeats".to_string()), (20, "photo_check.skips".to_string())]);
    }

    #[test]
    fn one_more_photo_after_a_full_turn_repeats_the_first() {
        let a: Vec<f64> = (0..37).map(|k| k as f64 * 10.0).collect();
        assert_eq!(keys(&a), vec![(0, "photo_check.repeats".to_string())]);
    }

    #[test]
    fn where_the_outline_turns_back_is_no_repeat() {
        // An off-axis round model sways from side to side: at each end of
        // its sway two steps in a row are small.
        let info =
            PhotoInfo { format: Format::Png, width: 400, height: 300, orientation: 1, focal_35mm: None, camera: None };
        let set: Vec<_> = (0..36)
            .map(|k| {
                let (g, m) = scene(
                    400,
                    300,
                    200.0 + 30.0 * (k as f64 * 10f64.to_radians()).cos(),
                    40.0,
                    40,
                    270,
                    200.0,
                    12.0,
                    0.5,
                );
                Some(measure(&format!("p{k}"), &info, &g, &m))
            })
            .collect();
        assert!(check_set(&set).is_empty(), "{:?}", check_set(&set));
    }

    #[test]
    fn a_round_model_tells_nothing() {
        let info =
            PhotoInfo { format: Format::Png, width: 400, height: 300, orientation: 1, focal_35mm: None, camera: None };
        let set: Vec<_> = (0..36)
            .map(|k| {
                let (g, m) = scene(400, 300, 200.0, 50.0, 40, 270, 200.0, 12.0, 0.5);
                Some(measure(&format!("p{k}"), &info, &g, &m))
            })
            .collect();
        assert!(check_set(&set).is_empty());
    }
}
