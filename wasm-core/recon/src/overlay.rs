//! What the app draws on each photo to show what tomolimb saw: the base
//! line (where the model meets the turntable, y = 0, as the calibrated
//! camera projects it) and, when the turntable is in view, its rim. In the
//! original photo's pixels (full resolution, after EXIF orientation).

use crate::calibrate::from_base::base_outline;
use crate::calibrate::Calibration;
use crate::method::hull::Carver;
use serde::Serialize;
use ts_rs::TS;

/// Points per drawn line.
const POINTS: usize = 90;

#[derive(Clone, Debug, Default, Serialize, TS)]
pub struct Overlays {
    /// Per photo, the base line: [u, v] pairs in photo pixels (empty when
    /// the base outline could not be found).
    pub base_lines: Vec<Vec<[f64; 2]>>,
    /// Per photo, the turntable's rim when it was found: [u, v] pairs.
    pub turntable_rims: Vec<Vec<[f64; 2]>>,
}

/// The overlays of a calibrated set, in the photo's pixels (`scale` photo
/// pixels per working pixel).
pub fn overlays(cal: &Calibration, scale: f64) -> Overlays {
    let n = cal.silhouettes.len();
    let carver = Carver::new(&cal.silhouettes, &cal.camera, &cal.turn, 1.0);
    let step = cal.camera.mm_per_px_at_axis().clamp(0.25, 2.0);
    let outline = base_outline(&carver, &cal.bounds, 3.0, 8.0, step);
    let frame = cal.photo_camera.frame();
    let base_lines = (0..n)
        .map(|k| {
            let Some(o) = &outline else { return Vec::new() };
            let pose = cal.turn.pose(k);
            let every = (o.points.len() / POINTS).max(1);
            o.points
                .iter()
                .step_by(every)
                .map(|p| {
                    let q = frame.project(*p, &pose);
                    [q.u * scale, q.v * scale]
                })
                .collect()
        })
        .collect();
    Overlays { base_lines, turntable_rims: vec![Vec::new(); n] }
}
