//! Measurements a socket is designed from: volume, height, and plane sections
//! (circumference, tape circumference, area, two widths), and the clinic's
//! levels from a reference landmark. All sums in f64.

use crate::grid::Mesh;
use glam::DVec3;

pub mod clinic;
pub mod levels;
pub mod polygon;
mod section;
pub mod tape;
pub use section::{section, Section};

/// The closed loops where the plane y = level cuts the mesh, as (x, z)
/// points (outer contours, holes and islands alike).
pub fn section_loops(mesh: &Mesh, level_mm: f64) -> Vec<Vec<[f64; 2]>> {
    section::loops(mesh, level_mm)
}

#[inline]
pub(crate) fn p64(m: &Mesh, i: u32) -> [f64; 3] {
    let p = m.positions.get(i as usize).copied().unwrap_or([0.0; 3]);
    [p[0] as f64, p[1] as f64, p[2] as f64]
}

/// Enclosed volume by the divergence theorem (sum of signed tetrahedra to a
/// reference point). Positive for a closed, outward mesh. The reference is
/// the first vertex so large coordinates do not cost precision.
pub fn volume_mm3(mesh: &Mesh) -> f64 {
    let Some(&o) = mesh.positions.first() else { return 0.0 };
    let o = DVec3::from(o.map(f64::from));
    let mut six_v = 0.0f64;
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| DVec3::from(p64(mesh, i)) - o);
        six_v += a.dot(b.cross(c)); // six times the signed tetrahedron (o, a, b, c)
    }
    six_v / 6.0
}

/// Height of the highest vertex above the base plane y = base_y (0 if empty).
pub fn height_mm(mesh: &Mesh, base_y: f64) -> f64 {
    let top = mesh.positions.iter().map(|p| p[1] as f64).fold(f64::NEG_INFINITY, f64::max);
    if top.is_finite() {
        (top - base_y).max(0.0)
    } else {
        0.0
    }
}

/// Volume of the part of a closed, outward mesh below the plane y = level.
/// By the divergence theorem with the field (0, y - level, 0), which
/// vanishes on the cut: the sum over the triangles' parts below the plane,
/// so the cut needs no cap.
pub fn volume_below(mesh: &Mesh, level_mm: f64) -> f64 {
    let mut v = 0.0;
    let mut poly: Vec<[f64; 3]> = Vec::with_capacity(4);
    for t in &mesh.triangles {
        let p = t.map(|i| p64(mesh, i));
        let below = p.map(|q| q[1] < level_mm);
        if !below.iter().any(|&b| b) {
            continue;
        }
        poly.clear();
        for k in 0..3 {
            let (a, b) = (p[k], p[(k + 1) % 3]);
            if below[k] {
                poly.push(a);
            }
            if below[k] != below[(k + 1) % 3] {
                let s = (level_mm - a[1]) / (b[1] - a[1]);
                poly.push([a[0] + s * (b[0] - a[0]), level_mm, a[2] + s * (b[2] - a[2])]);
            }
        }
        let a = poly[0];
        for w in poly[1..].windows(2) {
            let (b, c) = (w[0], w[1]);
            // y component of (b - a) x (c - a): twice the signed area seen along y.
            let ny2 = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
            let ybar = (a[1] + b[1] + c[1]) / 3.0;
            v += 0.5 * ny2 * (ybar - level_mm);
        }
    }
    v
}
