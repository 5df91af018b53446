//! The turn direction: given, or the one whose silhouettes agree.

use crate::camera::{Camera, Direction};
use crate::error::Result;
use crate::method::hull::{self, HullOptions};
use crate::settings::{DirectionChoice, Settings};
use crate::silhouette::Silhouette;

pub fn choose_direction(
    sils: &[Silhouette],
    camera: &Camera,
    settings: &Settings,
    vox: f64,
) -> Result<(Direction, &'static str)> {
    match settings.direction {
        DirectionChoice::Fixed(d) => Ok((d, "user")),
        DirectionChoice::Auto => {
            // The wrong direction makes the views disagree, so they carve
            // away more: the direction with the larger hull is the one whose
            // silhouettes agree.
            let coarse = HullOptions { voxel_mm: (vox * 3.0).max(3.0) };
            let ccw = hull::node_volume(&hull::carve(sils, camera, Direction::Ccw, &coarse)?);
            let cw = hull::node_volume(&hull::carve(sils, camera, Direction::Cw, &coarse)?);
            Ok((if cw > ccw { Direction::Cw } else { Direction::Ccw }, "auto"))
        }
    }
}
