//! Checks on the set of silhouettes before any geometry: enough photos, the
//! count the user said, one size, nothing cut off by the frame.

use crate::decode::PhotoInfo;
use crate::error::{ReconError, Result};
use crate::settings::Settings;
use crate::silhouette::Silhouette;

/// Fewest photos accepted: below this the hull is a crude polygon.
pub const MIN_VIEWS: usize = 8;
/// Below this many views the stated accuracy (1%) is not reached.
pub const ACCURATE_VIEWS: usize = 24;

/// Edges of the working image the silhouette touches: (left, right, top, bottom).
fn touching(s: &Silhouette) -> (bool, bool, bool, bool) {
    let col = |c: usize| (0..s.h).any(|r| s.mask[r * s.w + c] != 0);
    let row = |r: usize| s.mask[r * s.w..(r + 1) * s.w].iter().any(|&m| m != 0);
    (
        s.x0 == 0 && col(0),
        s.x0 + s.w == s.width && col(s.w - 1),
        s.y0 == 0 && row(0),
        s.y0 + s.h == s.height && row(s.h - 1),
    )
}

/// Enough photos for a hull: checked again here, and first by the app and
/// the command line before any photo is read.
pub fn check_photo_count(n: usize) -> Result<()> {
    if n == 0 {
        return Err(ReconError::photos("no photos were given"));
    }
    if n < MIN_VIEWS {
        return Err(ReconError::photos(format!(
            "only {n} photos were given; tomolimb needs at least {MIN_VIEWS} views of a full turn (36 at 10 degree steps is best)"
        )));
    }
    Ok(())
}

/// Every photo of a set has the first one's size (from the headers, before
/// anything is decoded).
pub fn check_same_size(first_name: &str, first: &PhotoInfo, name: &str, info: &PhotoInfo) -> Result<()> {
    if (info.width, info.height) != (first.width, first.height) {
        return Err(ReconError::input(
            name,
            format!(
                "is {} x {} pixels, unlike the first photo {first_name} ({} x {}); all photos must be the same size and orientation",
                info.width, info.height, first.width, first.height
            ),
        ));
    }
    Ok(())
}

pub fn check_inputs(sils: &[Silhouette], settings: &Settings, warnings: &mut Vec<String>) -> Result<()> {
    check_photo_count(sils.len())?;
    if let Some(v) = settings.views {
        if v != sils.len() {
            return Err(ReconError::parameter("views", format!("says {v} views but {} photos were given", sils.len())));
        }
    }
    let (w, h) = (sils[0].width, sils[0].height);
    for s in sils {
        if (s.width, s.height) != (w, h) {
            return Err(ReconError::input(
                &s.name,
                format!(
                    "is {} x {} after reduction, unlike the first photo ({w} x {h}); all photos must be the same size",
                    s.width, s.height
                ),
            ));
        }
        let (l, r, t, b) = touching(s);
        if l || r || t || b {
            let side = if t {
                "top"
            } else if l {
                "left"
            } else if r {
                "right"
            } else {
                "bottom"
            };
            return Err(ReconError::input(
                &s.name,
                format!("the object touches the {side} edge of the photo, so part of it is cut off; move the camera back or centre the object"),
            ));
        }
    }
    if sils.len() < ACCURATE_VIEWS {
        warnings.push(format!(
            "only {} views: with fewer than {ACCURATE_VIEWS} the volume and circumferences can be off by more than 1%; take 36 photos at 10 degree steps",
            sils.len()
        ));
    }
    Ok(())
}
