//! Checks on the set of silhouettes before any geometry: enough photos, the
//! count the user said, one size, nothing cut off by the frame.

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

pub fn check_inputs(sils: &[Silhouette], settings: &Settings, warnings: &mut Vec<String>) -> Result<()> {
    if sils.is_empty() {
        return Err(ReconError::reconstruction("no photos were given"));
    }
    if sils.len() < MIN_VIEWS {
        return Err(ReconError::reconstruction(format!(
            "only {} photos were given; tomolimb needs at least {MIN_VIEWS} views of a full turn (36 at 10 degree steps is best)",
            sils.len()
        )));
    }
    if let Some(v) = settings.views {
        if v != sils.len() {
            return Err(ReconError::parameter(
                "--views",
                format!("says {v} views but {} photos were given", sils.len()),
            ));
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
