//! Warnings about the photos themselves: views that disagree with their
//! opposite, segmentation that jumps between neighbouring photos, a model
//! whose end fades into the background.

use crate::axis::AxisEstimate;
use crate::messages::{self, Message};
use crate::msg;
use crate::silhouette::Silhouette;

pub fn axis_warnings(est: &AxisEstimate, sils: &[Silhouette], warnings: &mut Vec<Message>) {
    let n = sils.len();
    let mut sorted: Vec<f64> = est.pair_disagreement_px.iter().copied().filter(|v| v.is_finite()).collect();
    sorted.sort_by(|a, b| a.total_cmp(b));
    if sorted.is_empty() {
        return;
    }
    let median = sorted[sorted.len() / 2];
    // Perspective makes opposite views differ by a few pixels even on a
    // perfect turntable; only clear outliers mean a moved object.
    let limit = (4.0 * median).max(6.0);
    let bad: Vec<&str> = est
        .pair_disagreement_px
        .iter()
        .enumerate()
        .filter(|(_, v)| **v > limit)
        .map(|(k, _)| sils[k].name.as_str())
        .collect();
    if !bad.is_empty() && bad.len() < n {
        warnings.push(msg!(messages::SILHOUETTES_DISAGREE, photos = bad.join(", "), limit_px = limit));
    }
    if median > 8.0 {
        warnings.push(msg!(messages::NOT_MIRRORED, median_px = median));
    }
}

/// Below this, the top of an outline stands out of the background less
/// than a third as much as the outline does all round (`top_contrast`):
/// measured 0.14-0.27 on a white dome lit to a pale wall's colour, whose
/// last 25 mm no photo separates, and 0.48 or more on every other rendered
/// set (walls, cloths, black; front, side and room light).
const FADING_TOP: f32 = 0.35;

pub fn segmentation_warnings(sils: &[Silhouette], warnings: &mut Vec<Message>) {
    let n = sils.len();
    let fading: Vec<&str> =
        sils.iter().filter(|s| s.top_contrast.is_some_and(|c| c < FADING_TOP)).map(|s| s.name.as_str()).collect();
    // One photo's top in a glare is that photo's; most photos fading is the
    // background's colour meeting the model's.
    if 2 * fading.len() >= n && n > 0 {
        let photos: messages::Value =
            if fading.len() == n { messages::EVERY_PHOTO.into() } else { fading.join(", ").into() };
        warnings.push(msg!(messages::TOP_FADES, photos = photos));
    }
    for k in 0..n {
        let a = sils[k].area_px as f64;
        let b = sils[(k + 1) % n].area_px as f64;
        let ta = sils[k].threshold;
        let tb = sils[(k + 1) % n].threshold;
        if a.max(b) > 1.35 * a.min(b) || (ta - tb).abs() > 40.0 {
            warnings.push(msg!(
                messages::SEGMENTATION_JUMP,
                photo_a = &sils[k].name,
                photo_b = &sils[(k + 1) % n].name,
                area_a = a,
                area_b = b,
                threshold_a = ta,
                threshold_b = tb
            ));
        }
    }
}
