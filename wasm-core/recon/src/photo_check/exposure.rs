//! Too dark or burnt out, judged on the model itself: on a black cloth most
//! of a good photo is near black, and a white wall can be bright, but the
//! model's lit side must be well within the range.

use super::{median, n, Flags, PhotoMeasures};
use crate::grid::{Grey, Mask};

/// Luma at or above which a pixel has lost its detail.
const CLIPPED_LUMA: u8 = 250;
/// The model's bright side (its 95th percentile) below this is too dark.
const DARK_P95: f64 = 60.0;
/// Or below this share of the set's median: the exposure followed the light.
const DARKER_THAN_SET: f64 = 0.6;
/// A share of the model's pixels clipped above this is burnt out.
const BURNT_SHARE: f64 = 0.2;

/// The 95th percentile of the model's luma, and the share of it clipped.
pub(super) fn model_light(luma: &Grey, mask: &Mask) -> (f64, f64) {
    if luma.data.len() != mask.data.len() {
        return (0.0, 0.0);
    }
    let mut hist = [0u64; 256];
    let mut total = 0u64;
    for (&v, &m) in luma.data.iter().zip(&mask.data) {
        if m != 0 {
            hist[v as usize] += 1;
            total += 1;
        }
    }
    if total == 0 {
        return (0.0, 0.0);
    }
    let clipped: u64 = hist[CLIPPED_LUMA as usize..].iter().sum();
    let mut seen = 0;
    let mut p95 = 255.0;
    for (v, &c) in hist.iter().enumerate() {
        seen += c;
        if seen as f64 >= 0.95 * total as f64 {
            p95 = v as f64;
            break;
        }
    }
    (p95, clipped as f64 / total as f64)
}

pub(super) fn check(photos: &[Option<PhotoMeasures>], flags: &mut Flags) {
    let typical = median(photos.iter().flatten().map(|p| p.model_p95).collect()).unwrap_or(0.0);
    for (k, p) in photos.iter().enumerate() {
        let Some(p) = p else { continue };
        if p.model_clipped > BURNT_SHARE {
            flags.add(k, "burnt_out", &[("percent", n(100.0 * p.model_clipped, 0))]);
        } else if p.model_p95 < DARK_P95 || p.model_p95 < DARKER_THAN_SET * typical {
            flags.add(k, "too_dark", &[("level", n(p.model_p95, 0)), ("typical", n(typical, 0))]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::scene;
    use super::*;

    #[test]
    fn a_well_lit_model_is_neither() {
        let (g, m) = scene(200, 150, 100.0, 40.0, 20, 130, 200.0, 10.0, 0.5);
        let (p95, clipped) = model_light(&g, &m);
        assert!((190.0..=201.0).contains(&p95), "{p95}");
        assert_eq!(clipped, 0.0);
    }

    #[test]
    fn dark_and_burnt_models_are_measured_as_such() {
        let (g, m) = scene(200, 150, 100.0, 40.0, 20, 130, 40.0, 5.0, 0.5);
        assert!(model_light(&g, &m).0 < DARK_P95);
        let (g, m) = scene(200, 150, 100.0, 40.0, 20, 130, 400.0, 5.0, 0.5);
        assert!(model_light(&g, &m).1 > BURNT_SHARE);
    }
}
