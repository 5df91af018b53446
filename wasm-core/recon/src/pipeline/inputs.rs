//! Checks on the set of silhouettes before any geometry: enough photos, the
//! count the user said, one size, nothing cut off by the frame.

use crate::decode::PhotoInfo;
use crate::error::{ReconError, Result};
use crate::messages::{self, Message};
use crate::msg;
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
        return Err(ReconError::photos(messages::NO_PHOTOS.plain()));
    }
    if n < MIN_VIEWS {
        return Err(ReconError::photos(msg!(messages::TOO_FEW_PHOTOS, count = n, min = MIN_VIEWS)));
    }
    Ok(())
}

/// Every photo of a set has the first one's size (from the headers, before
/// anything is decoded).
pub fn check_same_size(first_name: &str, first: &PhotoInfo, name: &str, info: &PhotoInfo) -> Result<()> {
    if (info.width, info.height) != (first.width, first.height) {
        return Err(ReconError::input(
            name,
            msg!(
                messages::PHOTO_OTHER_SIZE,
                width = info.width,
                height = info.height,
                first = first_name,
                first_width = first.width,
                first_height = first.height
            ),
        ));
    }
    Ok(())
}

pub fn check_inputs(sils: &[Silhouette], settings: &Settings, warnings: &mut Vec<Message>) -> Result<()> {
    check_photo_count(sils.len())?;
    if let Some(v) = settings.views {
        if v != sils.len() {
            return Err(ReconError::parameter("views", msg!(messages::VIEWS_MISMATCH, views = v, count = sils.len())));
        }
    }
    let (w, h) = (sils[0].width, sils[0].height);
    for s in sils {
        if (s.width, s.height) != (w, h) {
            return Err(ReconError::input(
                &s.name,
                msg!(
                    messages::PHOTO_OTHER_WORKING_SIZE,
                    width = s.width,
                    height = s.height,
                    first_width = w,
                    first_height = h
                ),
            ));
        }
        let (l, r, t, b) = touching(s);
        if l || r || t || b {
            let cut = if t {
                messages::OBJECT_CUT_TOP
            } else if l {
                messages::OBJECT_CUT_LEFT
            } else if r {
                messages::OBJECT_CUT_RIGHT
            } else {
                messages::OBJECT_CUT_BOTTOM
            };
            return Err(ReconError::input(&s.name, cut.plain()));
        }
    }
    if sils.len() < ACCURATE_VIEWS {
        warnings.push(msg!(messages::FEW_VIEWS, views = sils.len(), accurate_views = ACCURATE_VIEWS));
    }
    Ok(())
}
