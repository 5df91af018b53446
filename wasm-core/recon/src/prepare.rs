//! One photo made ready for reconstruction, in the two passes the
//! segmentation needs:
//!
//! 1. [`prepare`]: decode (luma and chroma), segment the luma as against a
//!    dark background, and keep a colour thumbnail for learning the
//!    background. Segmentation failures are kept, not raised: on a wall of
//!    any colour the grey segmentation is expected to fail, and the second
//!    pass is what counts.
//! 2. [`prepare_on`]: when the background learned from all the thumbnails
//!    is not the dark, plain one the grey segmentation expects, decode again
//!    and segment the photo's difference from that background.
//!
//! Decoding errors (a damaged file, a HEIC photo) are errors in both.

use crate::calibrate::turntable::{self, DiscEdges};
use crate::decode::{self, DecodePlan, PhotoInfo};
use crate::error::Result;
use crate::grid::{Grey, Rgb};
use crate::photo_check::{self, PhotoMeasures};
use crate::segment::background::{self, BackgroundModel};
use crate::segment::ThresholdMode;
use crate::silhouette::{self, Silhouette};

pub struct Prepared {
    pub info: PhotoInfo,
    /// The silhouette, or why the segmentation failed.
    pub silhouette: Result<Silhouette>,
    /// The image that was segmented (working grey, or the difference from
    /// the background), for the app's previews.
    pub grey: Grey,
    /// Colour thumbnail for learning the background (first pass only).
    pub thumbnail: Option<Rgb>,
    /// The turntable's edges as this photo shows them (second pass, when
    /// the background found the turntable): one entry per edge point of the
    /// learned background's, None where this photo does not show it.
    pub disc_points: Option<Vec<Option<[f64; 2]>>>,
    /// What the photo check measured in it (when the model was found).
    pub measures: Option<PhotoMeasures>,
}

/// The photo check's measures of a photo's luma and the silhouette found.
fn measures(name: &str, info: &PhotoInfo, luma: &Grey, silhouette: &Result<Silhouette>) -> Option<PhotoMeasures> {
    silhouette.as_ref().ok().map(|s| photo_check::measure(name, info, luma, &s.full_mask()))
}

/// The first pass: decode, segment the luma, keep a thumbnail.
pub fn prepare(bytes: &[u8], name: &str, plan: &DecodePlan, mode: ThresholdMode) -> Result<Prepared> {
    let (info, ycc) = decode::decode_planned_ycc(bytes, name, plan)?;
    let thumbnail = Some(background::thumbnail(&ycc));
    let grey = ycc.y;
    let silhouette = silhouette::from_grey(&grey, mode, name);
    let measures = measures(name, &info, &grey, &silhouette);
    Ok(Prepared { info, silhouette, grey, thumbnail, disc_points: None, measures })
}

/// The second pass: segment the photo's difference from the learned
/// background (view `view` of the set), and locate the turntable's edges
/// (`edges`, found in the background) in this photo.
pub fn prepare_on(
    bytes: &[u8],
    name: &str,
    plan: &DecodePlan,
    model: &BackgroundModel,
    view: usize,
    edges: Option<&DiscEdges>,
) -> Result<Prepared> {
    let (info, ycc) = decode::decode_planned_ycc(bytes, name, plan)?;
    let rgb = ycc.to_rgb();
    let luma = ycc.y;
    let grey = background::difference(&rgb, model, view)?;
    let silhouette = silhouette::from_grey(&grey, ThresholdMode::Auto, name).map(|s| s.with_slack_for_bites());
    let measures = measures(name, &info, &luma, &silhouette);
    drop(luma);
    let disc_points = edges.map(|e| {
        let mask = silhouette.as_ref().ok().map(|s| s.full_mask());
        turntable::refine_in_photo(e, &rgb, mask.as_ref())
    });
    Ok(Prepared { info, silhouette, grey, thumbnail: None, disc_points, measures })
}
