//! The exact answer for a rendered solid: height, volume and, at each level,
//! circumference, cross-section area and two widths (`width_a` along x,
//! `width_b` along z, in the view-0 pose). Analytic solids use formulas; a
//! mesh is measured by `recon::measure` on the exact closed solid.

use super::Solid;
use recon::error::{ReconError, Result};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelTruth {
    pub height_mm: f64,
    pub circumference_mm: f64,
    /// What a tape pulled round the section reads: the perimeter of its
    /// convex hull (the circumference itself for the convex analytic solids).
    pub tape_circumference_mm: f64,
    pub area_mm2: f64,
    pub width_a_mm: f64,
    pub width_b_mm: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Truth {
    pub height_mm: f64,
    pub volume_mm3: f64,
    pub volume_ml: f64,
    /// One entry per requested level strictly inside (0, height); levels
    /// outside the solid are left out.
    pub levels: Vec<LevelTruth>,
}

/// Perimeter of an ellipse with semi-axes a, b: the trapezoid rule on a
/// periodic analytic integrand converges geometrically (exact to rounding).
pub fn ellipse_perimeter(a: f64, b: f64) -> f64 {
    let n = 4096;
    let h = std::f64::consts::TAU / n as f64;
    (0..n)
        .map(|i| {
            let t = i as f64 * h;
            (a * a * t.sin().powi(2) + b * b * t.cos().powi(2)).sqrt()
        })
        .sum::<f64>()
        * h
}

pub fn truth(solid: &Solid, levels_mm: &[f64]) -> Result<Truth> {
    if let Some(l) = levels_mm.iter().find(|l| !l.is_finite()) {
        return Err(ReconError::parameter("levels", format!("{l} is not a number of millimetres")));
    }
    let circle = |y: f64, r: f64| LevelTruth {
        height_mm: y,
        circumference_mm: std::f64::consts::TAU * r,
        tape_circumference_mm: std::f64::consts::TAU * r,
        area_mm2: std::f64::consts::PI * r * r,
        width_a_mm: 2.0 * r,
        width_b_mm: 2.0 * r,
    };
    let pi = std::f64::consts::PI;
    let (height, volume, levels): (f64, f64, Vec<LevelTruth>) = match solid {
        Solid::Cylinder(c) => {
            let lv = levels_mm.iter().filter(|&&y| y > 0.0 && y < c.height).map(|&y| circle(y, c.radius)).collect();
            (c.height, pi * c.radius * c.radius * c.height, lv)
        }
        Solid::Frustum(f) => {
            let (a, b) = (f.r_bottom, f.r_top);
            let lv =
                levels_mm.iter().filter(|&&y| y > 0.0 && y < f.height).map(|&y| circle(y, f.radius_at(y))).collect();
            (f.height, pi * f.height / 3.0 * (a * a + a * b + b * b), lv)
        }
        Solid::Ellipsoid(e) => {
            let h = 2.0 * e.ry;
            let lv = levels_mm
                .iter()
                .filter(|&&y| y > 0.0 && y < h)
                .map(|&y| {
                    let q = (y - e.ry) / e.ry;
                    let s = (1.0 - q * q).max(0.0).sqrt();
                    let (a, b) = (e.rx * s, e.rz * s);
                    LevelTruth {
                        height_mm: y,
                        circumference_mm: ellipse_perimeter(a, b),
                        tape_circumference_mm: ellipse_perimeter(a, b),
                        area_mm2: pi * a * b,
                        width_a_mm: 2.0 * a,
                        width_b_mm: 2.0 * b,
                    }
                })
                .collect();
            (h, 4.0 / 3.0 * pi * e.rx * e.ry * e.rz, lv)
        }
        Solid::Mesh(m) => {
            let h = recon::measure::height_mm(&m.mesh, 0.0);
            let v = recon::measure::volume_mm3(&m.mesh);
            let mut lv = Vec::new();
            for &y in levels_mm.iter().filter(|&&y| y > 0.0 && y < h) {
                if let Some(l) = mesh_level(&m.mesh, y) {
                    lv.push(l);
                }
            }
            (h, v, lv)
        }
    };
    Ok(Truth { height_mm: height, volume_mm3: volume, volume_ml: volume / 1000.0, levels })
}

/// A plane section of the closed mesh at height y, via `recon::measure`
/// (circumference: perimeter of the outer contour; tape: that of its convex
/// hull; area: outer minus holes).
fn mesh_level(mesh: &recon::grid::Mesh, y: f64) -> Option<LevelTruth> {
    recon::measure::section(mesh, y).map(|s| LevelTruth {
        height_mm: s.height_mm,
        circumference_mm: s.circumference_mm,
        tape_circumference_mm: s.tape_circumference_mm,
        area_mm2: s.area_mm2,
        width_a_mm: s.width_a_mm,
        width_b_mm: s.width_b_mm,
    })
}
