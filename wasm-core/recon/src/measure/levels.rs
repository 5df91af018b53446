//! Where the model is measured: the default levels, the flat-top check, and
//! the sections at the levels asked for, with the warnings about them.

use crate::camera::{Camera, Projection};
use crate::grid::Mesh;
use crate::measure;
use crate::messages::{self, Message};
use crate::msg;
use crate::report::Level;

/// Within this distance of the tip the photos cannot resolve a rounded end
/// well (its sections are small and seen nearly edge-on): default levels
/// stop there, and levels asked for there carry a warning.
pub const TIP_MM: f64 = 10.0;

/// Default measurement levels: every `step` mm (20 unless chosen) from the
/// base, up to TIP_MM below the top.
pub fn default_levels(height_mm: f64, step: f64) -> Vec<f64> {
    let mut v = Vec::new();
    let mut k = 1.0;
    while k * step <= height_mm - TIP_MM {
        v.push(k * step);
        k += 1.0;
    }
    v
}

/// A level to measure: its height above the turntable and, with a
/// reference, where it lies below it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planned {
    pub height_mm: f64,
    pub below_reference_mm: Option<f64>,
    pub percent_of_length: Option<f64>,
}

impl Planned {
    pub fn at(height_mm: f64) -> Self {
        Planned { height_mm, below_reference_mm: None, percent_of_length: None }
    }
}

/// A flat distal end above the camera is never seen: every photo looks at
/// it from below, so the hull closes it with a roof of the cameras' rays,
/// which rises only (top - h) r / (d - r) above the rim. A rounded end
/// closes over a depth comparable to its radius. So the top is flagged as
/// unseen when the hull's sections reach 90% of their radius within 1.5
/// roof heights of the top. Returns the height above which nothing is
/// measured.
pub fn flat_top(mesh: &Mesh, camera: &Camera, height: f64, warnings: &mut Vec<Message>) -> Option<f64> {
    let Projection::Pinhole { distance_mm, .. } = camera.projection else { return None };
    let above = height - camera.camera_height_mm;
    if above <= 0.0 {
        return None;
    }
    let probe = (0.5 * above).min(40.0);
    // Only the top of the mesh matters here: cut it out once.
    let floor = (height - probe - 1.0) as f32;
    let top = Mesh {
        positions: mesh.positions.clone(),
        triangles: mesh
            .triangles
            .iter()
            .filter(|t| t.iter().any(|&i| mesh.positions[i as usize][1] >= floor))
            .copied()
            .collect(),
    };
    let radius_at = |depth: f64| -> f64 {
        measure::section(&top, height - depth).map(|s| (s.area_mm2 / std::f64::consts::PI).sqrt()).unwrap_or(0.0)
    };
    let r_ref = radius_at(probe);
    if r_ref <= 0.0 {
        return None;
    }
    let roof = above * r_ref / (distance_mm - r_ref).max(1.0);
    let mut depth = 0.5;
    while depth < probe && radius_at(depth) < 0.9 * r_ref {
        depth += 0.5;
    }
    if depth > 1.5 * roof {
        return None;
    }
    let rim = height - roof;
    warnings.push(msg!(messages::FLAT_TOP_UNSEEN, camera_height_mm = camera.camera_height_mm, unseen_mm = roof));
    Some((rim - 1.0).max(0.0))
}

/// The sections at the levels asked for (the default levels when none), in
/// the report's form, with their outlines for display.
pub struct Measured {
    pub levels: Vec<Level>,
    pub outlines: Vec<Vec<[f64; 2]>>,
}

/// A model standing on the turntable starts at y = 0 (within a voxel or
/// two of the hull); one whose lowest point is higher than this (mm) floats,
/// and its heights are wrong with it: the camera's height or pitch is off.
const FLOAT_MM: f64 = 5.0;

/// The mesh's lowest point (mm above the turntable); None for no mesh.
fn lowest(mesh: &Mesh) -> Option<f64> {
    mesh.positions.iter().map(|p| p[1] as f64).reduce(f64::min)
}

/// Measure `mesh` (of height `height` above y = 0) at the planned levels;
/// levels above the model, in a part no photo sees, or near the tip are
/// warned about. `unseen_above` is `flat_top`'s answer.
pub fn measure_levels(
    mesh: &Mesh,
    height: f64,
    planned: &[Planned],
    unseen_above: Option<f64>,
    warnings: &mut Vec<Message>,
) -> Measured {
    let mut levels = Vec::new();
    let mut outlines = Vec::new();
    let base = lowest(mesh);
    let mut above = Vec::new();
    let mut below = Vec::new();
    let mut unseen = Vec::new();
    for p in planned {
        let y = p.height_mm;
        if unseen_above.is_some_and(|u| y > u) {
            unseen.push(round_mm(y));
            continue;
        }
        match measure::section(mesh, y) {
            Some(s) if y < height => {
                levels.push(Level {
                    height_mm: y,
                    circumference_mm: s.circumference_mm,
                    area_mm2: s.area_mm2,
                    width_a_mm: s.width_a_mm,
                    width_b_mm: s.width_b_mm,
                    tape_circumference_mm: s.tape_circumference_mm,
                    below_reference_mm: p.below_reference_mm,
                    percent_of_length: p.percent_of_length,
                });
                outlines.push(s.outline);
            }
            _ if base.is_some_and(|b| y < b) => below.push(round_mm(y)),
            _ => above.push(round_mm(y)),
        }
    }
    if let Some(b) = base.filter(|&b| b > FLOAT_MM) {
        warnings.push(msg!(messages::MODEL_FLOATS, base_mm = b));
    }
    if !below.is_empty() {
        warnings.push(msg!(messages::LEVELS_BELOW_MODEL, levels = below, base_mm = base.unwrap_or(0.0)));
    }
    if !above.is_empty() {
        warnings.push(msg!(messages::LEVELS_ABOVE_MODEL, levels = above, height_mm = height));
    }
    let near_tip: Vec<f64> =
        levels.iter().filter(|l| l.height_mm > height - TIP_MM).map(|l| round_mm(l.height_mm)).collect();
    if !near_tip.is_empty() {
        warnings.push(msg!(messages::LEVELS_NEAR_TIP, levels = near_tip, tip_mm = TIP_MM));
    }
    if !unseen.is_empty() {
        warnings.push(msg!(messages::LEVELS_UNSEEN, levels = unseen));
    }
    Measured { levels, outlines }
}

/// Heights in warnings, to a tenth of a millimetre (levels at tenths of a
/// length are not whole millimetres).
fn round_mm(y: f64) -> f64 {
    (y * 10.0).round() / 10.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::tube_at;

    fn cylinder(from: f64, to: f64) -> Mesh {
        let heights: Vec<f64> = (0..=8).map(|i| from + (to - from) * i as f64 / 8.0).collect();
        tube_at(&heights, 48, &|_, k| {
            let t = std::f64::consts::TAU * k as f64 / 48.0;
            [40.0 * t.cos(), 40.0 * t.sin()]
        })
    }

    fn keys(w: &[Message]) -> Vec<&str> {
        w.iter().map(|m| m.key.as_str()).collect()
    }

    /// A model whose lowest point is 30 mm above the turntable floats: it
    /// says so, and the levels under it are below the model, not above it.
    #[test]
    fn a_floating_model_is_said_to_float_and_its_low_levels_to_be_below_it() {
        let planned: Vec<Planned> = [10.0, 20.0, 40.0, 60.0, 150.0].into_iter().map(Planned::at).collect();
        let mut warnings = Vec::new();
        let m = measure_levels(&cylinder(30.0, 120.0), 120.0, &planned, None, &mut warnings);
        assert_eq!(m.levels.iter().map(|l| l.height_mm).collect::<Vec<_>>(), vec![40.0, 60.0]);
        assert_eq!(
            keys(&warnings),
            vec!["core.warning.model_floats", "core.warning.levels_below_model", "core.warning.levels_above_model"]
        );
        let below = warnings[1].to_string();
        assert!(below.contains("10, 20 mm") && below.contains("30.0 mm above"), "{below}");
        assert!(warnings[2].to_string().contains("150 mm"), "{}", warnings[2]);
    }

    /// Standing on the turntable (its base a voxel up, as a hull's is),
    /// nothing floats.
    #[test]
    fn a_model_on_the_turntable_does_not_float() {
        let planned: Vec<Planned> = [20.0, 40.0].into_iter().map(Planned::at).collect();
        let mut warnings = Vec::new();
        let m = measure_levels(&cylinder(1.5, 120.0), 120.0, &planned, None, &mut warnings);
        assert_eq!(m.levels.len(), 2);
        assert!(warnings.is_empty(), "{:?}", keys(&warnings));
    }
}
