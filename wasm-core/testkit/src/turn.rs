//! How far the table turned before each photo. A motorised table turns by
//! exactly 360/N; a hand-turned lazy Susan lands a degree or two off each
//! time (not cumulatively: the user aims at the next mark), and some sets
//! turn more or less than once in all (16 views 23.5 degrees apart turn 376
//! degrees). The exact angles go into truth.json.

use super::Rng;
use recon::camera::{Direction, Turn};

/// `views` photos `step_deg` apart in `direction`, each off by a seeded
/// error uniform in [-max_error_deg, max_error_deg]; view 0 defines the
/// frame, so it has no error.
pub fn hand_turned(views: usize, step_deg: f64, direction: Direction, max_error_deg: f64, seed: u64) -> Turn {
    from_degrees(&hand_turned_deg(views, step_deg, direction, max_error_deg, seed))
}

/// The angles of [`hand_turned`] in degrees, as made (truth.json records
/// these, so `--angles-deg` with them gives the very same radians).
pub fn hand_turned_deg(views: usize, step_deg: f64, direction: Direction, max_error_deg: f64, seed: u64) -> Vec<f64> {
    let mut rng = Rng::new(seed ^ 0x7475_726E_5F65_7272); // "turn_err"
    (0..views)
        .map(|k| {
            let error = if k == 0 { 0.0 } else { max_error_deg * (2.0 * rng.uniform() - 1.0) };
            direction.sign() * step_deg * k as f64 + error
        })
        .collect()
}

/// An explicit list of turn angles, degrees (counter-clockwise from above).
pub fn from_degrees(degrees: &[f64]) -> Turn {
    Turn { angles_rad: degrees.iter().map(|d| d.to_radians()).collect() }
}
