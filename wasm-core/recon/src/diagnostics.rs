//! Warnings about the photos themselves: views that disagree with their
//! opposite, segmentation that jumps between neighbouring photos.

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

pub fn segmentation_warnings(sils: &[Silhouette], warnings: &mut Vec<Message>) {
    let n = sils.len();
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
