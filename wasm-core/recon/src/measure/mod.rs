//! Measurements a socket is designed from: volume, height, and plane sections
//! (circumference, area, two widths). All sums in f64.

use crate::grid::Mesh;

pub mod levels;
mod section;
pub use section::{section, Section};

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
    let o = [o[0] as f64, o[1] as f64, o[2] as f64];
    let mut six_v = 0.0f64;
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| {
            let p = p64(mesh, i);
            [p[0] - o[0], p[1] - o[1], p[2] - o[2]]
        });
        six_v += a[0] * (b[1] * c[2] - b[2] * c[1])
            + a[1] * (b[2] * c[0] - b[0] * c[2])
            + a[2] * (b[0] * c[1] - b[1] * c[0]);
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
