//! The turn direction: the one whose silhouettes agree.
//!
//! Turned the wrong way, the views disagree and carve each other away, so
//! the direction with the larger hull is the one the table turned. Both are
//! always carved (coarsely): with `auto` (the default) the larger wins, and
//! when the two are too close to tell the user is told; a direction given
//! by the user is kept, but a clear contradiction from the photos is warned
//! about (a wrong direction costs about 5% of volume and must never pass
//! silently).

use crate::camera::{Camera, Direction, Turn};
use crate::error::Result;
use crate::messages::{self, Message};
use crate::method::hull::{self, HullOptions};
use crate::msg;
use crate::settings::{DirectionChoice, Settings};
use crate::silhouette::Silhouette;

/// Relative difference of the two hulls' volumes below which the photos
/// cannot tell the directions apart (a nearly round object looks the same
/// turned either way, and then the direction also matters little).
pub const UNDECIDED: f64 = 0.004;

/// What the silhouettes said about the direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectionCheck {
    pub direction: Direction,
    /// "user", "auto" (decided by the photos) or "assumed" (counter-
    /// clockwise, for want of evidence).
    pub source: &'static str,
    /// Coarse hull volumes, mm^3, turned counter-clockwise and clockwise.
    pub ccw_mm3: f64,
    pub cw_mm3: f64,
}

impl DirectionCheck {
    /// (larger - smaller) / larger.
    pub fn margin(&self) -> f64 {
        let big = self.ccw_mm3.max(self.cw_mm3);
        if big > 0.0 {
            (self.ccw_mm3 - self.cw_mm3).abs() / big
        } else {
            0.0
        }
    }
    /// The direction the silhouettes prefer.
    pub fn preferred(&self) -> Direction {
        if self.cw_mm3 > self.ccw_mm3 {
            Direction::Cw
        } else {
            Direction::Ccw
        }
    }
}

/// Carve both directions with views `step_rad` apart and choose, adding
/// the warnings the user needs.
pub fn choose_direction(
    sils: &[Silhouette],
    camera: &Camera,
    settings: &Settings,
    step_rad: f64,
    vox: f64,
    warnings: &mut Vec<Message>,
) -> Result<DirectionCheck> {
    let n = sils.len();
    let coarse = HullOptions { voxel_mm: (vox * 3.0).max(3.0), slack: false };
    // Above a quarter of the object's height: near the turntable a shadow
    // fixed to the camera agrees with the views in either direction.
    let y_min = 0.25 * hull::bounds(sils, camera)?.top_mm;
    let ccw = hull::soft_volume_above(
        &hull::carve(sils, camera, &Turn::with_step(n, step_rad, Direction::Ccw), &coarse)?,
        y_min,
    );
    let cw = hull::soft_volume_above(
        &hull::carve(sils, camera, &Turn::with_step(n, step_rad, Direction::Cw), &coarse)?,
        y_min,
    );
    let mut check = DirectionCheck { direction: Direction::Ccw, source: "auto", ccw_mm3: ccw, cw_mm3: cw };
    let margin = check.margin();
    match settings.direction {
        DirectionChoice::Auto => {
            check.direction = check.preferred();
            if margin < UNDECIDED {
                check.direction = Direction::Ccw;
                check.source = "assumed";
                warnings.push(msg!(messages::DIRECTION_UNDECIDED, percent = 100.0 * margin));
            }
        }
        DirectionChoice::Fixed(d) => {
            check.direction = d;
            check.source = "user";
            if margin >= UNDECIDED && check.preferred() != d {
                let better = match d {
                    Direction::Ccw => messages::DIRECTION_CW_BETTER,
                    Direction::Cw => messages::DIRECTION_CCW_BETTER,
                };
                warnings.push(msg!(better, percent = 100.0 * margin));
            }
        }
    }
    Ok(check)
}
